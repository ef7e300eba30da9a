# 2D Taylor-Green vortex (Taylor & Green 1937) on a doubly periodic square of side
# 2 pi / k: u = -A cos(kx) sin(ky) e^{-2 nu k^2 t}, v = A sin(kx) cos(ky) e^{-2 nu k^2 t};
# the kinetic energy decays as exp(-4 nu k^2 t). PIMPLE, BDF2. See README.md.
case: taylor-green
mesh:
  type: box
  min: [0, 0, 0]
  max: [6.283185307179586, 6.283185307179586, 0.1]
  cells: [64, 64, 1]
  two_d: true
  patches:
    xmin: {name: left, type: cyclic}
    xmax: {name: right, type: cyclic}
    ymin: {name: bottom, type: cyclic}
    ymax: {name: top, type: cyclic}
    zmin: {name: frontAndBack, type: empty}
    zmax: {name: frontAndBack, type: empty}
fluid:
  density: 1
  kinematic_viscosity: 0.1
  gravity: [0, 0, 0]
solver:
  algorithm: pimple
  outer_correctors: 2
  inner_correctors: 2
  non_orthogonal_correctors: 0
  relaxation: {U: 1, p: 1}
  linear:
    U: {tolerance: 1e-12, relative_tolerance: 0}
    p: {tolerance: 1e-12, relative_tolerance: 0}
schemes:
  convection: linear
  gradient: least_squares
  time: bdf2
time:
  step: 0.02
  end: 1.7
initial:
  field: taylor_green
  wavenumber: 1
  amplitude: 1
boundary:
  left: {type: cyclic}
  right: {type: cyclic}
  top: {type: cyclic}
  bottom: {type: cyclic}
