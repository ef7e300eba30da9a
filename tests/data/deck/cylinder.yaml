# Transient flow past a cylinder with the generated O-grid and all its defaults.
case: cylinder-re100
mesh:
  type: cylinder
fluid:
  density: 1
  kinematic_viscosity: 0.01
solver:
  algorithm: pimple
  outer_correctors: 2
time:
  step: 0.01
  end: 10
boundary:
  cylinder: {type: wall}
  inlet: {type: velocity_inlet, velocity: [1, 0, 0]}
  outlet: {type: pressure_outlet}
  top: {type: symmetry}
  bottom: {type: slip}
  frontAndBack: {type: empty}
