name: 'fast-search regression (w1_00635_hale): the root grazes zero (+0.0016 1/s at the sweep''s
  29.5 m/s, 29.5-29.9 m/s) just before its onset at 30.2 m/s, in a coarse interval stable at both ends'
flight:
  altitude: null
  density: 0.03674345522944526
  speed_range:
  - 0.0
  - 50.0
  speed_points: 101
  compressibility: incompressible
  speed_of_sound: null
wing:
  semi_span: 16.0
  elements: 10
  chord: 1.0
  elastic_axis: 0.5
  center_of_gravity: 0.557163858355929
  aerodynamic_center: 0.25
  thickness_to_chord: 0.15
  mass_per_length: 0.6881801058782318
  radius_of_gyration: null
  torsional_inertia: 0.03850466770363829
  bending_stiffness: 20549.610227155958
  chordwise_bending_stiffness: 4000000.0
  torsional_stiffness: 3032.45526810139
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
  aerodynamic_model: strip
  point_masses: []
propellers: []
analysis:
  tracked_modes: 10
  reduced_modes: auto
  speed_tolerance: 0.01
clearance: null
