# The blind-prediction material of issue 14: glass-like spheres of 2 and 4 mm.
name: blindHopper2mm4mm
species:
  fines:  {diameter: 2.0e-3, density: 2100, massFraction: 0.6}
  coarse: {diameter: 4.0e-3, density: 2100, massFraction: 0.4}
contact:
  model: hertz
  youngsModulus: 5.0e6     # Pa
  poissonsRatio: 0.3
  restitution: 0.5
  friction: 0.5            # sliding, particle-particle
  rollingFriction: 0.1
  rollingModel: cdt        # constant directional torque
wall:
  youngsModulus: 5.0e6
  poissonsRatio: 0.3
  restitution: 0.5
  friction: 0.5            # sliding, particle-wall
timeStep: auto
