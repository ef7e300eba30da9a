# Bollard pull of a ducted thruster (issue 17): a T200-like propeller in its duct, turning
# in still water (J = 0), the steady rotating-zone (MRF) solution with SST k-omega at
# 3800 rpm; `freerun sweep` over rotating_zones.0.rpm gives the thrust-vs-rpm curve of
# README.md beside seed 004's fit T = 3e-6 w^2 + 0.0014 w + 0.1525 N (w in rpm).
#   freerun run cases/thruster-bollard/case.yaml --threads 2
# The geometry is ours (seed 004 gives the thruster's size, not its blades): D = 76 mm,
# three B-series blades B3-65 at P/D 1.0, hub 0.18 D, and a duct of 80 mm inner diameter
# (2 mm tip clearance), 38 mm long (L/D 0.5), NACA 0012 section.
# The thruster pushes along +x (the water leaves at -x). The duct is a stationary wall in
# the rotating zone (a surface of revolution, so MRF treats it exactly).
case: thruster-bollard
mesh:
  type: propeller
  propeller:
    diameter: 0.076         # m
    blades: 3
    hub_ratio: 0.18
    hub: {forward: 0.016, aft: 0.02}               # m from the propeller plane
    blade: {type: bseries, pitch_ratio: 1.0, area_ratio: 0.65}
    duct: {inner_diameter: 0.080, length: 0.038, thickness_ratio: 0.12}   # m
  cad: {sections: 13, chord_points: 16}
  domain: {diameter: 0.6, upstream: 0.3, downstream: 0.6}                 # m: 7.9 D, 3.9 D, 7.9 D
  sizes: {blade: 0.003, edge: 0.00076, region: 0.006, far: 0.04, curvature_points: 6}   # m
fluid:
  density: 997.0                   # kg/m^3, fresh water at 25 degC
  kinematic_viscosity: 0.8927e-6   # m^2/s, seed 004 section 2.5
  gravity: [0, 0, 0]
turbulence:
  model: sst
  # still water: the ambient turbulence of a speed of the jet's order (sqrt(2 T / (rho A)))
  freestream: {intensity: 0.01, viscosity_ratio: 10, speed: 1.0}
solver:
  algorithm: simple
  max_iterations: 600
  tolerance: 1e-6
  relaxation: {U: 0.5, p: 0.2, turbulence: 0.5}
schemes: {gradient_limiter: venkatakrishnan}
initial:
  U: [0, 0, 0]
cell_sets:
  - {type: zone, name: rotor, zone: rotating}
rotating_zones:
  - {name: propeller, cell_set: rotor, origin: [0, 0, 0], axis: [1, 0, 0], rpm: 3800,
     stationary: [duct]}
boundary:
  blades: {type: wall}
  hub: {type: wall}
  duct: {type: wall}
  # still water all round: fixed static pressure, inflow normal to the boundary
  inlet: {type: pressure_outlet}
  outlet: {type: pressure_outlet}
  farfield: {type: pressure_outlet}
forces:
  - {name: blades, patches: [blades], reference: {point: [0, 0, 0]}}
  - {name: hub, patches: [hub], reference: {point: [0, 0, 0]}}
  - {name: duct, patches: [duct], reference: {point: [0, 0, 0]}}
  - {name: thruster, patches: [blades, hub, duct], reference: {point: [0, 0, 0]}}
output:
  directory: results
