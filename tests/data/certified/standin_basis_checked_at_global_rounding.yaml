# benchmarks/certified_vs_brute.py --seed 91 --family stand-in, variant 13: a 14-mode basis answered 196.576 m/s
# (whirl flutter), the full order's onset is 196.428 m/s. Checked on the full order with the global rounding level
# eps ||A|| (raised by the stand-in), the full order's root, growing by 0.0016 1/s at 196.476 m/s, was not seen.
name: Tecnam P2006T wing with one propeller (paper Tables 1-2)
flight:
  altitude: 5249.37402493737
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
  elastic_axis: 0.23049789908557697
  center_of_gravity: 0.3022195835087065
  aerodynamic_center: 0.25
  thickness_to_chord: 0.15
  mass_per_length: 55.03765094882187
  radius_of_gyration: 0.2651568882752577
  torsional_inertia: null
  bending_stiffness: 320313.07376578194
  chordwise_bending_stiffness: 22970466.414130975
  torsional_stiffness: 156840.09241632203
  axial_stiffness: 31841476676943.133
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
- span_position: 0.11649390932610436
  blades: 3
  diameter: 1.0776307345282983
  blade_chord: 0.06533666658163698
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 1.1644981885755155
  nacelle_mass: 3.8241330688976998
  rotor_cg: 1.0159956927462304
  nacelle_cg: 0.5677838767693232
  pitch_frequency: 9.298189351393123
  yaw_frequency: 8.462468820742592
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: -0.3754613820927948
  pivot_offset_up: -0.2009490413884154
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.37444627086069515
  blades: 3
  diameter: 1.0776307345282983
  blade_chord: 0.06533666658163698
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 3.1074374278329753
  nacelle_mass: 2.881311678813604
  rotor_cg: 1.3550347740643094
  nacelle_cg: 1.6986569341020787
  pitch_frequency: 9.49076844937991
  yaw_frequency: 12.752044804097302
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: ccw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: 0.0
  pivot_offset_up: 0.0
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.6930003737440441
  blades: 3
  diameter: 1.0776307345282983
  blade_chord: 0.06533666658163698
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 2.0984847345043565
  nacelle_mass: 11.748248549268224
  rotor_cg: 1.16
  nacelle_cg: 0.86
  pitch_frequency: 5.846927303592311
  yaw_frequency: 14.025441275945111
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: 0.0
  pivot_offset_up: 0.0
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.8602951129090575
  blades: 3
  diameter: 1.0776307345282983
  blade_chord: 0.06533666658163698
  rpm: null
  advance_ratio: 2.4800671069540385
  rotor_mass: 1.8268388016006354
  nacelle_mass: 24.538357191707334
  rotor_cg: 1.7740002035359241
  nacelle_cg: 0.7236670537880259
  pitch_frequency: 16.781179175232584
  yaw_frequency: 6.14909731315298
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: -0.1979375990209321
  pivot_offset_up: 0.14354996417709098
  blade_lift_curve_slope: 6.283185307179586
analysis:
  tracked_modes: 10
  reduced_modes: auto
  speed_tolerance: 0.01
  frequency_limit: null
clearance: null
