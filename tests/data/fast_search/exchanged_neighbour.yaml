name: 'fast-search regression (w12_00762_p2006t): flutter at 110.5 m/s, 1.6 m/s above
  the critical divergence, of a root the coarse tracking exchanged with a neighbour
  0.4 Hz away'
flight:
  altitude: 2290.472284861155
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
  elastic_axis: 0.3727553470757051
  center_of_gravity: 0.5
  aerodynamic_center: 0.25
  thickness_to_chord: 0.15
  mass_per_length: 7.236018604563633
  radius_of_gyration: 0.4530364608018826
  torsional_inertia: null
  bending_stiffness: 907905.637231798
  chordwise_bending_stiffness: 11226174.450516507
  torsional_stiffness: 75524.55861623085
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
- span_position: 0.20936175039381566
  blades: 3
  diameter: 0.8798818102449898
  blade_chord: 0.053347164873121425
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 1.3434775723159968
  nacelle_mass: 2.8347488120699618
  rotor_cg: 0.5891038905564613
  nacelle_cg: 0.8086738950412099
  pitch_frequency: 15.747622913369005
  yaw_frequency: 11.063517554862788
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: 0.42452964806446625
  pivot_offset_up: 0.29706309421179194
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.21153297834048496
  blades: 3
  diameter: 0.8798818102449898
  blade_chord: 0.053347164873121425
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 0.6144916713249886
  nacelle_mass: 13.784811935654684
  rotor_cg: 1.102594124845563
  nacelle_cg: 0.7853277504065722
  pitch_frequency: 8.20144251597698
  yaw_frequency: 4.524455146836268
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: 0.04103947340312508
  pivot_offset_up: 0.018902728790631762
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.2533403260140977
  blades: 3
  diameter: 0.8798818102449898
  blade_chord: 0.053347164873121425
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 0.980413796590892
  nacelle_mass: 17.24315362022709
  rotor_cg: 1.497685525137576
  nacelle_cg: 0.5080300734446346
  pitch_frequency: 10.855360742074815
  yaw_frequency: 8.05488219830531
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: 0.0
  pivot_offset_up: 0.0
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.41877694882477057
  blades: 3
  diameter: 0.8798818102449898
  blade_chord: 0.053347164873121425
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 0.5585458897805655
  nacelle_mass: 11.838768983853802
  rotor_cg: 1.16
  nacelle_cg: 0.86
  pitch_frequency: 10.669809642344067
  yaw_frequency: 11.54311757955532
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: 0.26456585924522447
  pivot_offset_up: -0.23466298559692922
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.6667619142797372
  blades: 3
  diameter: 0.8798818102449898
  blade_chord: 0.053347164873121425
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 0.4526088820235541
  nacelle_mass: 2.1420804192790444
  rotor_cg: 1.16
  nacelle_cg: 0.86
  pitch_frequency: 20.395241884903168
  yaw_frequency: 10.625976001724393
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: -0.17684128718335057
  pivot_offset_up: -0.2847840754333606
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.8105948121803188
  blades: 3
  diameter: 0.8798818102449898
  blade_chord: 0.053347164873121425
  rpm: null
  advance_ratio: 2.382270219852678
  rotor_mass: 1.3927474032849108
  nacelle_mass: 4.907513416114828
  rotor_cg: 2.1681477479169096
  nacelle_cg: 0.4677276942114836
  pitch_frequency: 4.458428009772089
  yaw_frequency: 13.048126176097051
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
