name: 'Goland variant, modified strip (sensitivities_vs_differences --seed 9 --modified-strip,
  variant 35): a 17th-bending root grows from 0 m/s; at a 1e-6 m/s tolerance the search''s
  onset lies 1e-4 m/s above it'
flight:
  altitude: null
  density: 0.5275178969500232
  speed_range:
  - 0.0
  - 200.0
  speed_points: 201
  compressibility: incompressible
  speed_of_sound: null
wing:
  semi_span: 6.096
  elements: 10
  chord: 1.8288
  elastic_axis: 0.4698766432418245
  center_of_gravity: 0.6817723830400163
  aerodynamic_center: 0.25
  thickness_to_chord: 0.15
  mass_per_length: 82.36770219361654
  radius_of_gyration: null
  torsional_inertia: 18.602425561603688
  bending_stiffness: 4122375.107800377
  chordwise_bending_stiffness: null
  torsional_stiffness: 756646.9573108816
  axial_stiffness: null
  shear_stiffness: null
  stiffness_matrix: null
  material_frame:
    rotation_rad:
    - 0.0
    - 0.0
    - 0.0
    offset_aft: 0.0
    offset_up: 0.0
  structural_damping: 0.0
  lift_curve_slope: 6.283185307179586
  # strip theory: with Yates' published modified strip (collocation c_la/2pi semi-chords behind the
  # aerodynamic centre) this variant's 19.7 Hz mode is damped negatively from 0+ m/s (c.g. 21 % chord
  # aft of the elastic axis), which is the method's, not the at-rest artefact this model is kept for
  aerodynamic_model: strip
  point_masses: []
propellers: []
analysis:
  tracked_modes: 10
  reduced_modes: auto
  speed_tolerance: 1.0e-06
clearance: null
