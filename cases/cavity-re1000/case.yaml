# Lid-driven cavity at Re = 1000 (lid speed 1 m/s, side 1 m, nu = 0.001 m^2/s), 129 x 129
# cells, compared with Ghia, Ghia & Shin (1982). See README.md.
case: cavity-re1000
mesh:
  type: box
  min: [0, 0, 0]
  max: [1, 1, 0.1]
  cells: [129, 129, 1]
  two_d: true
  patches:
    xmin: {name: walls, type: wall}
    xmax: {name: walls, type: wall}
    ymin: {name: walls, type: wall}
    ymax: {name: lid, type: wall}
    zmin: {name: frontAndBack, type: empty}
    zmax: {name: frontAndBack, type: empty}
fluid:
  density: 1
  kinematic_viscosity: 0.001
  gravity: [0, 0, 0]
solver:
  algorithm: simplec
  max_iterations: 10000
  tolerance: 1e-7
  relaxation: {U: 0.9, p: 1}
  non_orthogonal_correctors: 0
schemes:
  convection: linear_upwind
  gradient: least_squares
boundary:
  lid: {type: wall, velocity: [1, 0, 0]}
  walls: {type: wall}
forces:
  - name: lid
    patches: [lid]
    reference: {area: 0.1, length: 1, speed: 1}
output:
  lines:
    - {name: u_vertical, start: [0.5, 0, 0.05], end: [0.5, 1, 0.05], points: 257}
    - {name: v_horizontal, start: [0, 0.5, 0.05], end: [1, 0.5, 0.05], points: 257}
