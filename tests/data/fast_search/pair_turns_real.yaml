name: 'fast-search regression (w1_00441_p2006t): a prop-yaw pair grows (178 m/s, 0.17
  Hz), then turns into two growing real roots before the next coarse speed'
flight:
  altitude: -317.96214896505455
  density: null
  speed_range:
  - 10.0
  - 300.0
  speed_points: 146
  compressibility: incompressible
  speed_of_sound: null
wing:
  semi_span: 5.7
  elements: 5
  chord:
  - 1.25
  - 0.8
  elastic_axis: 0.5423233563691765
  center_of_gravity: 0.4927128721938175
  aerodynamic_center: 0.25
  thickness_to_chord: 0.15
  mass_per_length: 11.988403439793998
  radius_of_gyration: 0.21672866115330552
  torsional_inertia: null
  bending_stiffness: 549966.568614463
  chordwise_bending_stiffness: 35000000.0
  torsional_stiffness: 504094.76493528445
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
  lift_curve_slope: 6.283185
  aerodynamic_model: strip
  point_masses: []
propellers:
- span_position: 0.3767603385814661
  blades: 3
  diameter: 1.524
  blade_chord: 0.0924
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 3.1205389563482555
  nacelle_mass: 67.05943510589324
  rotor_cg: 1.887085186682637
  nacelle_cg: 0.9582188615568025
  pitch_frequency: 12.893301654685564
  yaw_frequency: 2.2978014740633403
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: ccw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: 0.1223722240275148
  pivot_offset_up: -0.16493789700290548
  blade_lift_curve_slope: 6.283185307179586
analysis:
  tracked_modes: 10
  reduced_modes: auto
  speed_tolerance: 0.01
clearance: null
