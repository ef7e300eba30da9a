# Issue 14: seed 004's 0.8 m AUV free-running in surge. The hull of cases/auv-drag with the
# disk of cases/auv-self-propulsion (B4-55, P/D 1.0, D = 0.08 m, Hough-Ordway, disk-average
# inflow) turning at a FIXED 1040.05 rpm (the captive self-propulsion point at 1.5 m/s on
# the 104 448-cell mesh), no controller: released from rest in still water, it accelerates
# until the thrust balances the resistance. Compared with the captive point at the same
# rpm on the same mesh (README.md). Assumptions: surge free, the other five DOFs fixed;
# gravity off and the mass rho V of the closed hull surface (neutrally buoyant; V from
# `freerun check` on this mesh); the coarse mesh of the tests (16 x 32 x 32 = 17 408
# cells), on which the captive runs of the comparison were made too (README.md).
case: auv-free-running
mesh:
  type: hull
  profile: myring
  # nose a = 0.15 m (elliptic, n = 2), mid-body b = 0.40 m, tail c = 0.27 m truncated by
  # 0.02 m (a flat tail face of radius 9 mm): L = 0.8 m; nose at x = 0, forward is -x
  myring: {a: 0.15, a_offset: 0, b: 0.40, c: 0.27, c_offset: 0.02, d: 0.12, n: 2, theta: 0.436}
  cells_around: 16
  cells_along: 32
  cells_normal: 32
  target_yplus: 1
  speed: 1.5
  growth_ratio: 1.2
  farfield: {shape: sphere, radius: 5}   # 5 L about the mid-length point, moving with the body
fluid:
  density: 997.0                   # kg/m^3, fresh water at 25 degC
  kinematic_viscosity: 0.8927e-6   # m^2/s, seed 004 section 2.5
  gravity: [0, 0, 0]               # neutrally buoyant with the CG at the centre of buoyancy
turbulence:
  model: sst
  freestream: {intensity: 0.01, viscosity_ratio: 10, speed: 1.5}   # as the captive case
solver:
  algorithm: pimple
  outer_correctors: 20
  outer_tolerance: 1e-4
  # relaxed outer iterations: unrelaxed (the default with a body) the first step diverged
  # within its outer iterations (Courant numbers of 1e3-1e4 in the wall layers at the tail)
  relaxation: {U: 0.7, p: 0.3}
time: {step: 0.05, end: 16, write_interval: 16}
initial:
  U: [0, 0, 0]                     # still water
boundary:
  hull: {type: wall}
  # the water at rest in the earth frame on the far-field sphere, which moves with the mesh
  farfield: {type: velocity_inlet, velocity: [0, 0, 0]}
forces:
  - name: hull
    patches: [hull]
    reference: {area: 0.0113097, length: 0.8, speed: 1.5}
bodies:
  - name: auv
    patches: [hull]
    mass: 7.0841                   # kg: rho V, V = 0.00710545 m^3 of the closed hull surface on this mesh
    centre_of_gravity: [0.37518, 0, 0]       # m: the centre of buoyancy
    inertia: [0.013, 0.38, 0.38, 0, 0, 0]    # kg m^2 (immaterial: only surge is free)
    orientation: [0, 0, 180]       # body x forward = mesh -x: the surge velocity u > 0
    dof: {sway: fixed, heave: fixed, roll: fixed, pitch: fixed, yaw: fixed}
    # the added mass in surge is a few per cent of m: 1/(1 + m_a/m) ~ 0.95; Aitken's factor
    # collapsed to ~0 once the relaxed flow crept on within a step, so a constant factor
    coupling: {relaxation: constant, initial_factor: 0.95}
sources:
  - type: actuator_disk
    name: propeller
    body: auv
    centre: [0.815, 0, 0]
    direction: [-1, 0, 0]          # thrust forward (-x)
    hub_radius: 0.01
    tip_radius: 0.04
    thickness: 0.012
    sampling: 4
    loading: hough_ordway
    mode: open_water
    rpm: 1040.05                   # fixed: no controller
    b_series: {blades: 4, pitch_ratio: 1.0, area_ratio: 0.55}
    inflow: {method: disk_average}
output:
  reference_speed: 1.5
