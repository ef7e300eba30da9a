# A decaying vortex in a closed box: the Taylor-Green field u = -A cos(kx) sin(ky),
# v = A sin(kx) cos(ky) on the square [pi/2k, 3pi/2k]^2, whose sides are free-slip walls.
# There the field has no normal velocity, no normal gradient of the tangential velocity and
# of the pressure, so it is an exact solution of the Navier-Stokes equations in the box:
# U decays as exp(-2 nu k^2 t), the kinetic energy as exp(-4 nu k^2 t) (Taylor & Green 1937).
# With an adaptive step (time.max_courant) the step grows as the vortex decays.
case: vortex-box
mesh:
  type: box
  min: [1.5707963267948966, 1.5707963267948966, 0]
  max: [4.71238898038469, 4.71238898038469, 0.1]
  cells: [32, 32, 1]
  two_d: true
  patches:
    xmin: {name: walls, type: wall}
    xmax: {name: walls, type: wall}
    ymin: {name: walls, type: wall}
    ymax: {name: walls, type: wall}
    zmin: {name: frontAndBack, type: empty}
    zmax: {name: frontAndBack, type: empty}
fluid:
  density: 1
  kinematic_viscosity: 0.1
  gravity: [0, 0, 0]
solver:
  algorithm: pimple
  outer_correctors: 1
  inner_correctors: 2
  non_orthogonal_correctors: 0
  linear:
    U: {tolerance: 1e-13, relative_tolerance: 0}
    p: {tolerance: 1e-13, relative_tolerance: 0}
schemes:
  convection: linear
  time: bdf2
time:
  step: 0.05
  end: 5
initial:
  field: taylor_green
  wavenumber: 1
  amplitude: 1
boundary:
  walls: {type: slip}
output:
  lines:
    - {name: diagonal, start: [1.6198837120072371, 1.6198837120072371, 0.05], end: [4.663301063590566, 4.663301063590566, 0.05], points: 32}
