# 3D lid-driven cavity, Re = 100 (lid 1 m/s, unit cube, nu = 0.01 m^2/s), 60^3 cells: the
# case of bench/cavity3d_vs_openfoam.sh and bench/strong_scaling.sh, which set the size
# and the AMG setup reuse with --set / sed.
case: cavity3d
mesh:
  type: box
  min: [0, 0, 0]
  max: [1, 1, 1]
  cells: [60, 60, 60]
  patches:
    xmin: {name: walls, type: wall}
    xmax: {name: walls, type: wall}
    ymin: {name: walls, type: wall}
    ymax: {name: lid, type: wall}
    zmin: {name: walls, type: wall}
    zmax: {name: walls, type: wall}
fluid:
  density: 1
  kinematic_viscosity: 0.01
  gravity: [0, 0, 0]
solver:
  algorithm: simplec
  max_iterations: 5000
  tolerance: 1e-5
  relaxation: {U: 0.9, p: 1}
  non_orthogonal_correctors: 0
  linear:
    U: {solver: bicgstab, preconditioner: ilu, tolerance: 1e-12, relative_tolerance: 0.01}
    p: {solver: cg, preconditioner: amg, tolerance: 1e-12, relative_tolerance: 0.01, amg_reuse: 10}
schemes:
  convection: linear_upwind
  gradient: least_squares
boundary:
  lid: {type: wall, velocity: [1, 0, 0]}
  walls: {type: wall}
