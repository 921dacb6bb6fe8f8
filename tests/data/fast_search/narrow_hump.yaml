name: 'fast-search regression (w1_00203_hale): a flutter hump 41.2-44.1 m/s inside
  one 5 m/s coarse interval that the Hermite interpolant flattens'
flight:
  altitude: null
  density: 0.03192957422354684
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
  elastic_axis: 0.4084772398955894
  center_of_gravity: 0.5
  aerodynamic_center: 0.25
  thickness_to_chord: 0.15
  mass_per_length: 1.9774646759621486
  radius_of_gyration: null
  torsional_inertia: 0.03832494021705281
  bending_stiffness: 33354.17317525488
  chordwise_bending_stiffness: 3988960.440034668
  torsional_stiffness: 4090.32152417239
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
