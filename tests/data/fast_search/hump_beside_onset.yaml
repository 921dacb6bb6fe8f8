name: 'fast-search regression (w2_02155_p2006t): a flutter hump 149.0-152.2 m/s of
  one root in the coarse interval where another root''s onset (149.2 m/s) is found'
flight:
  altitude: 6589.449113061405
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
  center_of_gravity: 0.6658859184304061
  aerodynamic_center: 0.25
  thickness_to_chord: 0.15
  mass_per_length: 12.251263303202816
  radius_of_gyration: 0.2577794475594124
  torsional_inertia: null
  bending_stiffness: 265670.563276099
  chordwise_bending_stiffness: 35000000.0
  torsional_stiffness: 128843.55371921883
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
- span_position: 0.07220711915043797
  blades: 3
  diameter: 1.0776307345282983
  blade_chord: 0.06533666658163698
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 1.9798086506036792
  nacelle_mass: 4.103514434442991
  rotor_cg: 0.836661959395549
  nacelle_cg: 1.406079225103449
  pitch_frequency: 10.903841177319295
  yaw_frequency: 8.70886610181122
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: -0.17512751084885914
  pivot_offset_up: 0.1364788839609717
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.3710684883679445
  blades: 3
  diameter: 1.0776307345282983
  blade_chord: 0.06533666658163698
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 3.1671091197365113
  nacelle_mass: 9.524609875253812
  rotor_cg: 1.0642237606827045
  nacelle_cg: 0.9767681822607469
  pitch_frequency: 2.4637860560809473
  yaw_frequency: 3.062037998668178
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: ccw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: -0.07629120757141572
  pivot_offset_up: -0.28724802522971465
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.6186732620398167
  blades: 3
  diameter: 1.0776307345282983
  blade_chord: 0.06533666658163698
  rpm: null
  advance_ratio: 2.0310064174194182
  rotor_mass: 1.2165589713874498
  nacelle_mass: 5.203124600083455
  rotor_cg: 1.16
  nacelle_cg: 0.86
  pitch_frequency: 5.516304743211562
  yaw_frequency: 3.5696849902858308
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: 0.0
  pivot_offset_up: 0.0
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.6536083917077807
  blades: 3
  diameter: 1.0776307345282983
  blade_chord: 0.06533666658163698
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 0.6355824758459387
  nacelle_mass: 12.121369383992556
  rotor_cg: 1.16
  nacelle_cg: 0.86
  pitch_frequency: 3.722941696314382
  yaw_frequency: 2.6825023233896452
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: -0.16262100240557698
  pivot_offset_up: 0.10356680570564769
  blade_lift_curve_slope: 6.283185307179586
analysis:
  tracked_modes: 10
  reduced_modes: auto
  speed_tolerance: 0.01
clearance: null
