# Laminar vortex shedding behind a circular cylinder at Re = U D / nu = 100 (D = 1 m,
# U = 1 m/s, nu = 0.01 m^2/s): the O-grid of cases/cylinder-re40 (128 x 96 cells, far field
# 20 D upstream, 40 D downstream, 20 D to the sides), PIMPLE with BDF2. The initial
# cross-flow component (0.2 m/s) breaks the symmetry, so the shedding starts within a few
# periods; it is periodic after t = 70 s. See README.md.
case: cylinder-re100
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
  kinematic_viscosity: 0.01
  gravity: [0, 0, 0]
solver:
  algorithm: pimple
  outer_correctors: 1
  inner_correctors: 2
  non_orthogonal_correctors: 1
schemes:
  convection: linear_upwind
  gradient: least_squares
  time: bdf2
time:
  step: 0.025
  end: 150
  write_interval: 10
initial:
  U: [1, 0.2, 0]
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
