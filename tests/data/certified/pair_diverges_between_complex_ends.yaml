# benchmarks/certified_vs_brute.py --seed 4 --family hump, variant 24: a conjugate pair meets the real axis,
# diverges (brute force 145.86 m/s) and parts again inside one coarse interval where it is complex at both ends.
name: 'fast-search regression (w1_01250_p2006t): divergence 148.8, recovery 150.9
  and a 0.09 Hz flutter at 151.3 m/s in one coarse interval'
flight:
  altitude: 3231.2508265982897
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
  elastic_axis: 0.3283043829357514
  center_of_gravity: 0.5
  aerodynamic_center: 0.25
  thickness_to_chord: 0.15
  mass_per_length: 25.2162573821396
  radius_of_gyration: 0.27441145353520086
  torsional_inertia: null
  bending_stiffness: 1436883.415228391
  chordwise_bending_stiffness: 35000000.0
  torsional_stiffness: 76946.48917014677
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
  lattice:
    spanwise: 3
    chordwise: 8
  point_masses: []
propellers:
- span_position: 0.31895113468812614
  blades: 3
  diameter: 1.2443407893338547
  blade_chord: 0.0754442840777219
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 4.124867391327991
  nacelle_mass: 6.978348754184099
  rotor_cg: 1.16
  nacelle_cg: 0.86
  pitch_frequency: 14.552868859982508
  yaw_frequency: 2.916727705458799
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: 0.23773174201650482
  pivot_offset_up: -0.2439851574472376
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.3526636353441921
  blades: 3
  diameter: 1.2443407893338547
  blade_chord: 0.0754442840777219
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 7.763032247195437
  nacelle_mass: 4.22222891222962
  rotor_cg: 1.16
  nacelle_cg: 0.86
  pitch_frequency: 10.425274537555229
  yaw_frequency: 11.314841785488962
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: -0.4032056187741728
  pivot_offset_up: 0.2482460111859625
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.9563481741421492
  blades: 3
  diameter: 1.2443407893338547
  blade_chord: 0.0754442840777219
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 4.120514614328635
  nacelle_mass: 15.01349523732559
  rotor_cg: 1.0360681272672507
  nacelle_cg: 1.6964130575211531
  pitch_frequency: 14.214499145574562
  yaw_frequency: 8.680528676714477
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: 0.10179749139119276
  pivot_offset_up: -0.23852142772194757
  blade_lift_curve_slope: 6.283185307179586
analysis:
  tracked_modes: 10
  reduced_modes: auto
  speed_tolerance: 0.01
  frequency_limit: null
clearance: null
