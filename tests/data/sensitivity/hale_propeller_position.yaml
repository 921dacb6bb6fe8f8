name: "HALE variant, four propellers (sensitivities_vs_differences --seed 2, variant 5): flutter derivative in a propeller position"
flight:
  altitude: null
  density: 0.06134747652469334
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
  elastic_axis: 0.5419582762595883
  center_of_gravity: 0.5
  aerodynamic_center: 0.25
  thickness_to_chord: 0.15
  mass_per_length: 1.4881041345027197
  radius_of_gyration: null
  torsional_inertia: 0.1294066262377845
  bending_stiffness: 19593.959699010236
  chordwise_bending_stiffness: 4000000.0
  torsional_stiffness: 14277.473698615722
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
propellers:
- span_position: 0.10660321687632447
  blades: 3
  diameter: 1.0776307345282983
  blade_chord: 0.06533666658163698
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 0.39344933997777115
  nacelle_mass: 2.648524016301132
  rotor_cg: 1.16
  nacelle_cg: 0.86
  pitch_frequency: 2.454037839439272
  yaw_frequency: 3.3261930183474924
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: 0.4676476915128246
  pivot_offset_up: 0.19587342619172382
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.42333033802886166
  blades: 3
  diameter: 1.0776307345282983
  blade_chord: 0.06533666658163698
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 0.5606740860702016
  nacelle_mass: 1.9220940796685837
  rotor_cg: 0.6422585130680738
  nacelle_cg: 0.9893860308948044
  pitch_frequency: 5.48386675393344
  yaw_frequency: 1.261991077804843
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: 0.0
  pivot_offset_up: 0.0
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.5716986425854814
  blades: 3
  diameter: 1.0776307345282983
  blade_chord: 0.06533666658163698
  rpm: null
  advance_ratio: 1.3247743445253648
  rotor_mass: 0.30467186375437855
  nacelle_mass: 3.57308710724648
  rotor_cg: 1.16
  nacelle_cg: 0.86
  pitch_frequency: 2.354454524350097
  yaw_frequency: 9.144920433545972
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: 0.32260588094738474
  pivot_offset_up: 0.23982471728348015
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.9931273486598506
  blades: 3
  diameter: 1.0776307345282983
  blade_chord: 0.06533666658163698
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 0.47673884474460765
  nacelle_mass: 3.964365961173963
  rotor_cg: 1.16
  nacelle_cg: 0.86
  pitch_frequency: 2.870752291054525
  yaw_frequency: 5.5585466989658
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
  speed_tolerance: 1.0e-06
clearance: null
