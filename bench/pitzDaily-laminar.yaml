# Laminar pitzDaily (nu = 1e-3 m^2/s, inlet 10 m/s: Re = 254 on the 25.4 mm step, steady)
# on OpenFOAM's own blockMesh polyMesh; run by bench/pitzdaily_vs_openfoam.sh side by side
# with simpleFoam. The mesh path is set by the script (--set mesh.path=...).
case: pitzDaily-laminar
mesh:
  type: openfoam
  path: pitzDaily
  scale: 1
fluid:
  density: 1
  kinematic_viscosity: 1e-3
  gravity: [0, 0, 0]
solver:
  algorithm: simplec
  max_iterations: 5000
  tolerance: 1e-5
  relaxation: {U: 0.9, p: 1}
  non_orthogonal_correctors: 0
  linear:
    p: {amg_reuse: 10}   # one BoomerAMG setup per 10 solves (GAMG keeps its agglomeration)
schemes:
  convection: linear_upwind
  gradient: least_squares
initial:
  U: [0, 0, 0]
boundary:
  inlet: {type: velocity_inlet, velocity: [10, 0, 0]}
  outlet: {type: pressure_outlet, pressure: 0}
  upperWall: {type: wall}
  lowerWall: {type: wall}
output:
  directory: results-pitzDaily
