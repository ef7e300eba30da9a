# The captive tests of captive-ellipsoid.yaml (a 5:1 prolate spheroid, L = 1 m, D = 0.2 m,
# laminar at Re = 100) on three grids, for the GCI of each derivative (test_captive_cli,
# docs/rotating-frames.md "Grid convergence of the derivatives"). Grid 1 is that deck's
# mesh; grids 2 and 3 divide the cell counts in every direction by 4/3 and by 2, and raise
# the wall-normal growth ratio to 1.2^(4/3) and 1.2^2, so the layers keep their shape.
# The first cell stays 0.01 m on all three: the hull generator allows no more than a tenth
# of the hull's radius. The arm radii are 20 and 10 m: at R = 5 m the runs on grid 2 do
# not converge (the residuals wander near 0.1 for 800 iterations), and loads that are not
# converged would make the GCI meaningless.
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
  tolerance: 1e-4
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
    radii: [20, 10]
    drift_angles: [0, 4]
  grids:
    - []
    - ["mesh.cells_around=12", "mesh.cells_along=18", "mesh.cells_normal=12",
       "mesh.growth_ratio=1.2752"]
    - ["mesh.cells_around=8", "mesh.cells_along=12", "mesh.cells_normal=8",
       "mesh.growth_ratio=1.44"]
