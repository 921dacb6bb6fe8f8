name: 'fast-search regression (w2_00113_p2006t): a pair grows at 72 m/s and splits
  on the real axis; the coarse tracking continues on the decaying real root'
flight:
  altitude: 722.6825192993799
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
  center_of_gravity: 0.7106178951165693
  aerodynamic_center: 0.25
  thickness_to_chord: 0.15
  mass_per_length: 7.385606254910395
  radius_of_gyration: 0.3338246973741762
  torsional_inertia: null
  bending_stiffness: 420099.0464371833
  chordwise_bending_stiffness: 35000000.0
  torsional_stiffness: 60617.29109640173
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
  structural_damping: 0.034488708377003754
  lift_curve_slope: 6.283185
  aerodynamic_model: strip
  point_masses: []
propellers:
- span_position: 0.15246387224391517
  blades: 3
  diameter: 1.0776307345282983
  blade_chord: 0.06533666658163698
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 1.0756833645616268
  nacelle_mass: 3.395917171750212
  rotor_cg: 1.16
  nacelle_cg: 0.86
  pitch_frequency: 3.8360012841842868
  yaw_frequency: 2.142104395965179
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: 0.44448554987140376
  pivot_offset_up: -0.2994769643633186
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.1982227815563134
  blades: 3
  diameter: 1.0776307345282983
  blade_chord: 0.06533666658163698
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 2.357028467077236
  nacelle_mass: 20.32453705525801
  rotor_cg: 1.16
  nacelle_cg: 0.86
  pitch_frequency: 2.822548269137306
  yaw_frequency: 2.969967409047955
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: -0.04113788864190582
  pivot_offset_up: 0.29107868758089067
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.5394549015210192
  blades: 3
  diameter: 1.0776307345282983
  blade_chord: 0.06533666658163698
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 1.030687020853487
  nacelle_mass: 5.453228474034483
  rotor_cg: 1.16
  nacelle_cg: 0.86
  pitch_frequency: 8.290598015555734
  yaw_frequency: 4.282829871956638
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: 0.0
  pivot_offset_up: 0.0
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.8023323573778098
  blades: 3
  diameter: 1.0776307345282983
  blade_chord: 0.06533666658163698
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 0.6276834631082945
  nacelle_mass: 2.950049495611736
  rotor_cg: 1.16
  nacelle_cg: 0.86
  pitch_frequency: 8.152978883129299
  yaw_frequency: 6.531802057104594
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
