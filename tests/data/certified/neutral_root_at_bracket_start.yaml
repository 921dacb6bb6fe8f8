# benchmarks/certified_vs_brute.py --seed 43 --family stand-in, variant 434: a root neutral within its error at a
# bracket's start, above the interval's growth threshold there; locating its crossing raised 'no bracket'.
name: Tecnam P2006T wing with one propeller (paper Tables 1-2)
flight:
  altitude: 2520.1263958370682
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
  center_of_gravity: 0.7107546375946749
  aerodynamic_center: 0.25
  thickness_to_chord: 0.15
  mass_per_length: 49.244374362006695
  radius_of_gyration: 0.22075463759467495
  torsional_inertia: null
  bending_stiffness: 668237.4636932423
  chordwise_bending_stiffness: 35000000.0
  torsional_stiffness: 259574.08468257458
  axial_stiffness: 13926825898318.049
  shear_stiffness: 17611852408492.766
  stiffness_matrix: null
  material_frame:
    rotation_rad:
    - 0.0
    - 0.0
    - 0.0
    offset_aft: 0.0
    offset_up: 0.0
  structural_damping: 0.008640150138828519
  lift_curve_slope: 6.283185
  aerodynamic_model: strip
  lattice:
    spanwise: 3
    chordwise: 8
  point_masses: []
propellers:
- span_position: 0.17779184684335164
  blades: 3
  diameter: 1.2443407893338547
  blade_chord: 0.0754442840777219
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 1.1588523770626717
  nacelle_mass: 7.5779052268875216
  rotor_cg: 1.16
  nacelle_cg: 0.86
  pitch_frequency: 2.5182849498738666
  yaw_frequency: 17.57249793378175
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: ccw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: -0.1687786853413843
  pivot_offset_up: -0.12091786314428496
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.4333809986252311
  blades: 3
  diameter: 1.2443407893338547
  blade_chord: 0.0754442840777219
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 1.7638314260561958
  nacelle_mass: 31.417625229385376
  rotor_cg: 1.16
  nacelle_cg: 0.86
  pitch_frequency: 13.261208583479535
  yaw_frequency: 6.402592491401967
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: 0.011941917072921138
  pivot_offset_up: -0.22840655968402251
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.8555379984341253
  blades: 3
  diameter: 1.2443407893338547
  blade_chord: 0.0754442840777219
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 2.309034945138773
  nacelle_mass: 25.23947222271205
  rotor_cg: 1.9084911445869028
  nacelle_cg: 0.7767511989934016
  pitch_frequency: 14.822808750081242
  yaw_frequency: 16.291089730887478
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: -0.03861767803742855
  pivot_offset_up: 0.01815882360377058
  blade_lift_curve_slope: 6.283185307179586
analysis:
  tracked_modes: 10
  reduced_modes: auto
  speed_tolerance: 0.01
  frequency_limit: null
clearance: null
