name: 'fast-search regression (w2_00092_p2006t): divergence at 96.6 m/s and its recovery
  at 100.7 m/s inside one 20 m/s coarse interval'
flight:
  altitude: 3990.9715491209217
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
  elastic_axis: 0.5
  center_of_gravity: 0.38433685060161005
  aerodynamic_center: 0.25
  thickness_to_chord: 0.15
  mass_per_length: 7.272627527080085
  radius_of_gyration: 0.3038744103525893
  torsional_inertia: null
  bending_stiffness: 253583.7644777942
  chordwise_bending_stiffness: 36686602.3966051
  torsional_stiffness: 73892.87935359063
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
- span_position: 0.0817380908867239
  blades: 3
  diameter: 1.0776307345282983
  blade_chord: 0.06533666658163698
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 0.62275981362361
  nacelle_mass: 2.963931454102646
  rotor_cg: 1.6016973333539501
  nacelle_cg: 1.2558358544474584
  pitch_frequency: 10.530624358862053
  yaw_frequency: 2.356570555583575
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: 0.0
  pivot_offset_up: 0.0
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.2344553288782873
  blades: 3
  diameter: 1.0776307345282983
  blade_chord: 0.06533666658163698
  rpm: null
  advance_ratio: 0.9956002355056871
  rotor_mass: 0.6397039875852116
  nacelle_mass: 9.510952010101413
  rotor_cg: 1.16
  nacelle_cg: 0.86
  pitch_frequency: 8.99966813420501
  yaw_frequency: 12.836585034748282
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: 0.4340860850150129
  pivot_offset_up: 0.02216998048028912
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.3018726351867545
  blades: 3
  diameter: 1.0776307345282983
  blade_chord: 0.06533666658163698
  rpm: null
  advance_ratio: 2.44091888801422
  rotor_mass: 1.9618912280017784
  nacelle_mass: 25.668689905911496
  rotor_cg: 0.6630887148590284
  nacelle_cg: 1.3015223527776845
  pitch_frequency: 9.839842231019981
  yaw_frequency: 4.440875310757204
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: ccw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: -0.24911907205724204
  pivot_offset_up: 0.056013089321708454
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.4307961979691842
  blades: 3
  diameter: 1.0776307345282983
  blade_chord: 0.06533666658163698
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 0.8318298149775857
  nacelle_mass: 23.421297237784785
  rotor_cg: 1.16
  nacelle_cg: 0.86
  pitch_frequency: 16.670036562230827
  yaw_frequency: 4.383993901631735
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: 0.0
  pivot_offset_up: 0.0
  blade_lift_curve_slope: 6.283185307179586
analysis:
  tracked_modes: 10
  reduced_modes: auto
  speed_tolerance: 0.01
clearance: null
