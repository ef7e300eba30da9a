# Plane Poiseuille flow: a 2D channel of height h = 1 m and length 10 h between no-slip
# walls, uniform inflow U = 1 m/s, nu = 0.1 m^2/s (Re = U h / nu = 10). Downstream of the
# entrance the profile is u(y) = 6 U y (h - y) / h^2 and dp/dx = -12 rho nu U / h^2.
case: channel-poiseuille
mesh:
  type: box
  min: [0, 0, 0]
  max: [10, 1, 0.1]
  cells: [100, 40, 1]
  two_d: true
  patches:
    xmin: {name: inlet, type: patch}
    xmax: {name: outlet, type: patch}
    ymin: {name: walls, type: wall}
    ymax: {name: walls, type: wall}
    zmin: {name: frontAndBack, type: empty}
    zmax: {name: frontAndBack, type: empty}
fluid:
  density: 1
  kinematic_viscosity: 0.1
  gravity: [0, 0, 0]
solver:
  algorithm: simplec
  max_iterations: 3000
  tolerance: 1e-8
  relaxation: {U: 0.9, p: 1}
  non_orthogonal_correctors: 0
schemes:
  convection: linear_upwind
initial:
  U: [1, 0, 0]
boundary:
  inlet: {type: velocity_inlet, velocity: [1, 0, 0]}
  outlet: {type: pressure_outlet, pressure: 0}
  walls: {type: wall}
forces:
  - name: walls
    patches: [walls]
    reference: {area: 2, length: 10, speed: 1}
output:
  lines:
    - {name: profile, start: [8, 0, 0.05], end: [8, 1, 0.05], points: 41}
    - {name: centreline, start: [0, 0.5, 0.05], end: [10, 0.5, 0.05], points: 201}
