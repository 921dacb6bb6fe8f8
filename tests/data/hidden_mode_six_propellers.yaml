name: 'hidden-mode regression (s45_00041_p2006t, six propellers): the ten lowest roots
  are mostly mount modes; a flutter of the first torsion with two propellers'' pitch
  at 137.5 m/s lay beyond them, below the divergence at 168.1 m/s that was reported
  as critical'
flight:
  altitude: 2615.6252769643734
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
  elastic_axis: 0.5231298940889881
  center_of_gravity: 0.6572501338074682
  aerodynamic_center: 0.25
  thickness_to_chord: 0.15
  mass_per_length: 10.321247322895715
  radius_of_gyration: 0.24818918774270457
  torsional_inertia: null
  bending_stiffness: 1039545.3504266837
  chordwise_bending_stiffness: 35000000.0
  torsional_stiffness: 313845.7735838947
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
- span_position: 0.057712442025347886
  blades: 3
  diameter: 0.8798818102449898
  blade_chord: 0.053347164873121425
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 0.6093061641968115
  nacelle_mass: 10.116961623867056
  rotor_cg: 1.16
  nacelle_cg: 0.86
  pitch_frequency: 8.167339006931694
  yaw_frequency: 5.523145065387844
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: -0.3314462885983598
  pivot_offset_up: -0.07971176455315526
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.14534623158376964
  blades: 3
  diameter: 0.8798818102449898
  blade_chord: 0.053347164873121425
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 0.4571049873434222
  nacelle_mass: 1.793434159728994
  rotor_cg: 1.16
  nacelle_cg: 0.86
  pitch_frequency: 10.195577791292823
  yaw_frequency: 20.053768767239816
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: 0.0
  pivot_offset_up: 0.0
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.558411616518066
  blades: 3
  diameter: 0.8798818102449898
  blade_chord: 0.053347164873121425
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 0.6272404890126108
  nacelle_mass: 12.532895157621725
  rotor_cg: 1.0316216474378004
  nacelle_cg: 1.1223788995820922
  pitch_frequency: 7.2613691148670565
  yaw_frequency: 4.170089501998771
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: ccw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: 0.0
  pivot_offset_up: 0.0
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.6623887822307593
  blades: 3
  diameter: 0.8798818102449898
  blade_chord: 0.053347164873121425
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 3.3028209193562192
  nacelle_mass: 4.904171574687262
  rotor_cg: 1.16
  nacelle_cg: 0.86
  pitch_frequency: 16.543623606241187
  yaw_frequency: 18.202627512292906
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: -0.29182934314996
  pivot_offset_up: -0.27656514151233985
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.8713889698049807
  blades: 3
  diameter: 0.8798818102449898
  blade_chord: 0.053347164873121425
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 3.8201818078840093
  nacelle_mass: 2.0300605324597147
  rotor_cg: 0.8320237599930604
  nacelle_cg: 1.2566997777357292
  pitch_frequency: 2.9099123937415574
  yaw_frequency: 8.39574552047517
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: 0.45176759951386125
  pivot_offset_up: -0.2912286457232543
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.9013481751870626
  blades: 3
  diameter: 0.8798818102449898
  blade_chord: 0.053347164873121425
  rpm: null
  advance_ratio: 2.9526350850596192
  rotor_mass: 1.0387649965133163
  nacelle_mass: 12.676905840929976
  rotor_cg: 0.721545552224313
  nacelle_cg: 0.7729221156964315
  pitch_frequency: 4.487293604684869
  yaw_frequency: 6.474261286620253
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: 0.2859585557001626
  pivot_offset_up: 0.2320818050175924
  blade_lift_curve_slope: 6.283185307179586
analysis:
  tracked_modes: 10
  reduced_modes: auto
  speed_tolerance: 0.01
clearance: null
