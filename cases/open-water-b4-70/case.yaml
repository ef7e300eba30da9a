# Open-water test of the Wageningen B4-70 propeller, P/D = 1.0 (issue 17), at one advance
# ratio: J = V / (n D) = 0.5 with n = 38 rev/s (2280 rpm), D = 0.25 m, V = 4.75 m/s; the
# steady rotating-zone (MRF) solution with SST k-omega. The rate makes the Reynolds number
# at 0.7 R, c07 |u_rel| / nu = 0.09367 m x 21.43 m/s / 1e-6 m^2/s = 2.0e6, the one the
# B-series polynomials are given at (Oosterveld & van Oossanen 1975).
#   freerun run cases/open-water-b4-70/case.yaml
# KT = T / (rho n^2 D^4), KQ = Q / (rho n^2 D^5) with rho n^2 D^4 = 5630.5 N: the force
# group `blades` gives T = Fx and Q = -Mx (the water turns the propeller backwards).
# This is the coarse mesh (about 55 800 tetrahedra and 54 400 prisms in 8 layers on the
# walls); README.md has what it gives, beside the B-series polynomials and OpenFOAM.
case: open-water-b4-70
mesh:
  type: propeller
  propeller:
    diameter: 0.25          # m
    blades: 4
    hub_ratio: 0.167
    hub: {forward: 0.05, aft: 0.06}    # m from the propeller plane
    # the series' own sections (flat face, parabolic back outside 0.6 R, sharp edges): the
    # NACA 66 / a = 0.8 equivalent gave KT +7.6 % at J = 0.8 (README.md)
    blade: {type: bseries, pitch_ratio: 1.0, area_ratio: 0.70, section_form: series}
  cad: {sections: 13, chord_points: 24}
  domain: {diameter: 1.25, upstream: 1.0, downstream: 2.0}            # m: 5 D, 4 D, 8 D
  sizes: {blade: 0.006, edge: 0.0025, region: 0.02, far: 0.12, curvature_points: 6}   # m
  # prisms on the blades and hub: the first layer at y+ 60 on a flat plate at the section's
  # speed at 0.7 R, sqrt(4.75^2 + (0.7 pi 38 0.25)^2) = 21.43 m/s (6.8e-5 m)
  layers: {count: 8, growth_ratio: 1.35, target_yplus: 60, speed: 21.43}
fluid:
  density: 998.2                  # kg/m^3, fresh water at 20 degC
  kinematic_viscosity: 1.0e-6     # m^2/s
  gravity: [0, 0, 0]
turbulence:
  model: sst
  freestream: {intensity: 0.01, viscosity_ratio: 10, speed: 4.75}
solver:
  algorithm: simple
  max_iterations: 450
  tolerance: 1e-6
  relaxation: {U: 0.5, p: 0.2, turbulence: 0.5}
schemes: {gradient_limiter: venkatakrishnan}
initial:
  U: [-4.75, 0, 0]               # m/s: the water comes from +x, against the thrust
cell_sets:
  - {type: zone, name: rotor, zone: rotating}
rotating_zones:
  - {name: propeller, cell_set: rotor, origin: [0, 0, 0], axis: [1, 0, 0], rpm: 2280}
boundary:
  blades: {type: wall}
  hub: {type: wall}
  inlet: {type: velocity_inlet, velocity: [-4.75, 0, 0]}
  outlet: {type: pressure_outlet}
  farfield: {type: slip}
forces:
  - {name: blades, patches: [blades], reference: {point: [0, 0, 0]}}
  - {name: hub, patches: [hub], reference: {point: [0, 0, 0]}}
output:
  directory: results
