# Seed 004 sub-project 3.3: the 0.8 m ellipsoid AUV released from rest in still water, all
# six DOFs free, pushed by a virtual disk at its tail giving 100 N after a ramp, under its
# weight, its buoyancy and the fluid's forces, 20 m deep in the hydrostatic far field of the
# sub-project (its reference, 297525 Pa absolute at 20 m depth for rho = 1000: the body's
# centre here). Seed 004: m = 2 kg, I_long = 0.439,
# I_trans = 3.210 kg m^2; release 0.01 s, ramp 0.02 s, dt 0.001 s (sec. 2.4). Assumed:
# diameter 0.12 m (the seed gives the length only), the CG at the centre of buoyancy. With
# these the body is light (buoyancy 58 N against a weight of 19.6 N), so it rises as it
# accelerates. README.md has the trajectory.
case: free-running-seed004
mesh:
  type: hull
  profile: ellipsoid
  length: 0.8
  diameter: 0.12
  cells_around: 24
  cells_along: 48
  cells_normal: 24
  target_yplus: 30
  speed: 5.0
  growth_ratio: 1.2
  farfield: {shape: sphere, radius: 3}
fluid:
  density: 1000.0
  kinematic_viscosity: 0.8927e-6   # m^2/s, seed 004 section 2.5
  reference_point: [0.4, 0, 0]
  reference_depth: 20
turbulence:
  model: sst
  freestream: {intensity: 0.01, viscosity_ratio: 10, speed: 5.0}
solver:
  algorithm: pimple
  outer_correctors: 8
  outer_tolerance: 1e-4
time: {step: 0.001, end: 0.3, write_interval: 0.05}
boundary:
  hull: {type: wall}
  farfield: {type: hydrostatic}
bodies:
  - name: auv
    patches: [hull]
    mass: 2.0
    centre_of_gravity: [0.4, 0, 0]
    inertia: [0.439, 3.210, 3.210, 0, 0, 0]
    release: {time: 0.01, ramp: 0.02}
sources:
  - type: actuator_disk
    name: disk
    body: auv
    centre: [0.83, 0, 0]
    direction: [1, 0, 0]
    tip_radius: 0.05
    thickness: 0.02
    sampling: 4
    loading: uniform
    mode: thrust
    thrust: 100
    ramp: {start: 0.01, duration: 0.02}
