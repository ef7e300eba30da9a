# A 5:1 prolate spheroid (L = 1 m, D = 0.2 m), laminar at Re = U L / nu = 100, on a coarse
# body-fitted mesh in a box far field: the virtual captive tests of test_captive_cli
# (straight drift and rotating arm through `freerun captive`).
mesh:
  type: hull
  profile: ellipsoid
  length: 1
  diameter: 0.2
  cells_around: 16
  cells_along: 24
  cells_normal: 16
  first_cell_height: 0.01
  farfield: {shape: box, upstream: 3, downstream: 6, half_width: 3}
fluid:
  density: 1000
  kinematic_viscosity: 1e-2
  gravity: [0, 0, 0]
solver:
  algorithm: simplec
  max_iterations: 800
  tolerance: 1e-4   # the arm runs stall near 1e-5 in w (the forces are steady by then)
  relaxation: {U: 0.9, p: 1}
initial:
  U: [1, 0, 0]
boundary:
  hull: {type: wall}
  inlet: {type: velocity_inlet, velocity: [1, 0, 0]}
  farfield: {type: velocity_inlet, velocity: [1, 0, 0]}
  outlet: {type: pressure_outlet, pressure: 0}
forces:
  - name: hull
    patches: [hull]
    reference: {point: [0.5, 0, 0], area: 0.0314159, length: 1, speed: 1}
captive:
  force_group: hull
  speed: 1
  far_field: [inlet, farfield]
  drift_angles: [0, 4, 8]
  arm:
    radii: [20, 10]   # at 5 m (r' = 0.2) some arm runs stall near residual 1e-2
    drift_angles: [0, 4]
