# The material of the smoke test (tests/test_demcalibrate.py) and of its
# reference (this folder): the blind-test grains' contact law, 4 mm spheres
# with a 10 % size spread (3.6, 4.0 and 4.4 mm in equal masses: a
# monodisperse layer crystallises in a small periodic box and slides on its
# layers), a time step at 20 % of the Rayleigh time (the largest the
# material check allows) to keep the test short.
name: smoke4mmSpread
species:
  a: {diameter: 3.6e-3, density: 2100, massFraction: 0.333333333333}
  b: {diameter: 4.0e-3, density: 2100, massFraction: 0.333333333333}
  c: {diameter: 4.4e-3, density: 2100, massFraction: 0.333333333334}
contact: {model: hertz, youngsModulus: 5.0e6, poissonsRatio: 0.3, restitution: 0.5,
          friction: 0.5, rollingFriction: 0.1, rollingModel: cdt}
wall: {youngsModulus: 5.0e6, poissonsRatio: 0.3, restitution: 0.5, friction: 0.5}
timeStep: 4.0e-5
