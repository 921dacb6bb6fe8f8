name: 'fast-search regression (s51_00008_p2006t, modified strip): a root beyond 20
  tracked modes (2708 Hz) flutters at 73.8 m/s; the full sweep''s basis choice widened
  the tracked modes once, to 20, and did not check again (full order needed no search),
  so it reported 102.9 m/s with a warning'
flight:
  altitude: 6050.760117652302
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
  center_of_gravity: 0.6271999456633252
  aerodynamic_center: 0.25
  thickness_to_chord: 0.15
  mass_per_length: 6.571636459557864
  radius_of_gyration: 0.15011304584007149
  torsional_inertia: null
  bending_stiffness: 2078001.8482987564
  chordwise_bending_stiffness: 15294870.956160465
  torsional_stiffness: 475412.65816002764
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
  aerodynamic_model: modified-strip
  point_masses: []
propellers:
- span_position: 0.09099355676207625
  blades: 3
  diameter: 1.2443407893338547
  blade_chord: 0.0754442840777219
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 1.9001994812124354
  nacelle_mass: 17.208516837898586
  rotor_cg: 1.16
  nacelle_cg: 0.86
  pitch_frequency: 2.2966093363903397
  yaw_frequency: 2.5838275761989564
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: -0.4396230718291969
  pivot_offset_up: 0.2657138518048148
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.5654613440090313
  blades: 3
  diameter: 1.2443407893338547
  blade_chord: 0.0754442840777219
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 1.1170885577419096
  nacelle_mass: 5.189372981030354
  rotor_cg: 1.16
  nacelle_cg: 0.86
  pitch_frequency: 20.045604000868355
  yaw_frequency: 12.36778515179056
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: 0.3438032487124768
  pivot_offset_up: 0.29521697825187715
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.842479451320792
  blades: 3
  diameter: 1.2443407893338547
  blade_chord: 0.0754442840777219
  rpm: null
  advance_ratio: 1.398142423149176
  rotor_mass: 1.7745477401587417
  nacelle_mass: 5.350272866507928
  rotor_cg: 1.16
  nacelle_cg: 0.86
  pitch_frequency: 9.947174943529047
  yaw_frequency: 15.527761403961433
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: ccw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: 0.2602456104591171
  pivot_offset_up: 0.22636861476139497
  blade_lift_curve_slope: 6.283185307179586
analysis:
  tracked_modes: 10
  reduced_modes: auto
  speed_tolerance: 0.01
clearance: null
