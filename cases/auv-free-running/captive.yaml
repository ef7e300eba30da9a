# The captive (towed, steady) counterpart of case.yaml: the same hull, coarse mesh, fluid,
# turbulence and disk at the same fixed 1040.05 rpm, towed at a given speed (1.5 m/s here;
# other speeds with --set boundary.farfield.velocity=[U,0,0] --set initial.U=[U,0,0]: the
# mesh and the free-stream turbulence keep their 1.5 m/s). Thrust minus resistance at two
# speeds gives the captive self-propulsion speed at this rpm (README.md).
case: auv-free-running-captive
mesh:
  type: hull
  profile: myring
  # nose a = 0.15 m (elliptic, n = 2), mid-body b = 0.40 m, tail c = 0.27 m truncated by
  # 0.02 m (a flat tail face of radius 9 mm): L = 0.8 m
  myring: {a: 0.15, a_offset: 0, b: 0.40, c: 0.27, c_offset: 0.02, d: 0.12, n: 2, theta: 0.436}
  cells_around: 16
  cells_along: 32
  cells_normal: 32
  target_yplus: 1
  speed: 1.5
  growth_ratio: 1.2
  farfield: {shape: sphere, radius: 5}   # 5 L about the mid-length point
fluid:
  density: 997.0                   # kg/m^3, fresh water at 25 degC
  kinematic_viscosity: 0.8927e-6   # m^2/s, seed 004 section 2.5
  gravity: [0, 0, 0]
turbulence:
  model: sst
  freestream: {intensity: 0.01, viscosity_ratio: 10, speed: 1.5}   # towing-tank values
solver:
  algorithm: simplec
  max_iterations: 3000
  tolerance: 1e-6
  relaxation: {U: 0.9, p: 1, turbulence: 0.7}
initial:
  U: [1.5, 0, 0]
boundary:
  hull: {type: wall}
  # the free stream on the whole sphere; the turbulence fields leave by a zero gradient
  # where the flow leaves the sphere
  farfield: {type: velocity_inlet, velocity: [1.5, 0, 0]}
forces:
  # C on the frontal area pi D^2 / 4 (summary.json also gives the wetted area)
  - name: hull
    patches: [hull]
    reference: {area: 0.0113097, length: 0.8, speed: 1.5}
sources:
  - type: actuator_disk
    name: propeller
    centre: [0.815, 0, 0]
    direction: [-1, 0, 0]          # the hull moves along -x through the stream
    hub_radius: 0.01
    tip_radius: 0.04
    thickness: 0.012
    sampling: 4
    loading: hough_ordway
    mode: open_water
    b_series: {blades: 4, pitch_ratio: 1.0, area_ratio: 0.55}
    inflow: {method: disk_average}
    rpm: 1040.05
output:
  reference_speed: 1.5
