# Lid-driven cavity, Re = 100: a full deck exercising most sections.
mesh:
  type: box
  min: [0, 0, 0]
  max: [1, 1, 0.1]
  cells: [32, 32, 1]
  two_d: true
  patches:
    ymax: {name: lid, type: wall}
fluid:
  density: 1000
  kinematic_viscosity: 0.01
solver:
  algorithm: simple
  max_iterations: 2000
  relaxation:
    p: 0.2
  linear:
    p: {solver: cg, preconditioner: ic, tolerance: 1e-10}
schemes:
  convection: limited_linear
boundary:
  lid:
    type: wall
    velocity: [1, 0, 0]
  xmin: {type: wall}
  xmax: {type: wall}
  ymin: {type: wall}
  zmin: {type: empty}
  zmax: {type: empty}
forces:
  - name: lid
    patches: [lid]
    reference: {area: 0.1, speed: 1}
output:
  surfaces: [lid]
