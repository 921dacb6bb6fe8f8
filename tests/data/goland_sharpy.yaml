# The Goland wing as SHARPy 2.4 models it (ImperialCollegeLondon/sharpy,
# tests/linear/goland_wing/test_goland_flutter.py and its case generator): EI 9.77221e6 N m^2,
# GJ 0.987581e6 N m^2, EA = GA = 1e9 N, edgewise EI = 100 EI, 35.71 kg/m, 8.64 kg m, elastic axis
# 33 %, c.g. 43 % chord, rho 1.02 kg/m^3. SHARPy's linear UVLM (16 x 32 panels, wake 10 chords):
# flutter at 166 m/s.
name: Goland wing, SHARPy data (rho 1.02)

flight:
  density: 1.02             # kg/m^3 (SHARPy's case)
  speed_range: [100, 220]   # m/s
  speed_points: 121

wing:
  semi_span: 6.096          # m
  elements: 10
  chord: 1.8288             # m
  elastic_axis: 0.33
  center_of_gravity: 0.43
  mass_per_length: 35.71    # kg/m
  torsional_inertia: 8.64   # kg m
  bending_stiffness: 9.77221e6        # N m^2
  torsional_stiffness: 0.987581e6     # N m^2
  chordwise_bending_stiffness: 9.77221e8  # N m^2, 100 x EI
  axial_stiffness: 1.0e9    # N
  shear_stiffness: 1.0e9    # N
  aerodynamic_model: doublet-lattice
