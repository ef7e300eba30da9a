# Steady flow past a circular cylinder at Re = U D / nu = 40 (D = 1 m, U = 1 m/s,
# nu = 0.025 m^2/s), 2D O-grid in a rectangular far field. See README.md.
case: cylinder-re40
mesh:
  type: cylinder
  diameter: 1
  upstream: 20
  downstream: 40
  half_height: 20
  cells_around: 128
  cells_radial: 96
  first_cell_height: 0.01
  thickness: 0.1
fluid:
  density: 1
  kinematic_viscosity: 0.025
  gravity: [0, 0, 0]
solver:
  algorithm: simplec
  max_iterations: 4000
  tolerance: 1e-7
  relaxation: {U: 0.9, p: 1}
  non_orthogonal_correctors: 1
schemes:
  convection: linear_upwind
  gradient: least_squares
initial:
  U: [1, 0, 0]
boundary:
  cylinder: {type: wall}
  inlet: {type: velocity_inlet, velocity: [1, 0, 0]}
  outlet: {type: pressure_outlet, pressure: 0}
  top: {type: slip}
  bottom: {type: slip}
forces:
  - name: cylinder
    patches: [cylinder]
    reference: {area: 0.1, length: 1, speed: 1}
output:
  lines:
    - {name: wake, start: [0.5, 0, 0.05], end: [10.5, 0, 0.05], points: 2001}
