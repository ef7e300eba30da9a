# Stokes' first problem: a plate started impulsively at U = 1 m/s under fluid at rest
# (nu = 0.01 m^2/s). The exact solution is u(y, t) = U erfc(y / (2 sqrt(nu t))) (Stokes
# 1851; Schlichting, Boundary-Layer Theory, ch. 5): a transient that is not periodic in
# space. The layer is 2 sqrt(nu t) = 0.2 m thick at t = 1 s, so the slip top at 1 m (erfc(5)
# = 1.5e-12) does not see it. A slab two cells long in x (cyclic), one thick (2D).
case: stokes-first-problem
mesh:
  type: box
  min: [0, 0, 0]
  max: [0.1, 1, 0.1]
  cells: [2, 200, 1]
  two_d: true
  patches:
    xmin: {name: left, type: cyclic}
    xmax: {name: right, type: cyclic}
    ymin: {name: plate, type: wall}
    ymax: {name: top, type: patch}
    zmin: {name: frontAndBack, type: empty}
    zmax: {name: frontAndBack, type: empty}
fluid:
  density: 1
  kinematic_viscosity: 0.01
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
  convection: linear_upwind
  time: bdf2
time:
  step: 0.05
  end: 1
initial:
  U: [0, 0, 0]
boundary:
  left: {type: cyclic}
  right: {type: cyclic}
  plate: {type: wall, velocity: [1, 0, 0]}
  top: {type: slip}
forces:
  - name: plate
    patches: [plate]
    reference: {area: 0.01, length: 0.1, speed: 1}
output:
  lines:
    # the cell centres of the first column (x = dx/2), bottom to top
    - {name: profile, start: [0.025, 0.0025, 0.05], end: [0.025, 0.9975, 0.05], points: 200}
