name: 'fast-search regression (s43_00016_goland): flutter at 173.9 m/s above the critical
  divergence (92.2 m/s), of a root the coarse tracking no longer held; the growing-root
  count rises with the real roots unchanged in 170-180 m/s'
flight:
  altitude: null
  density: 0.4168619595069481
  speed_range:
  - 0.0
  - 200.0
  speed_points: 201
  compressibility: incompressible
  speed_of_sound: null
wing:
  semi_span: 6.096
  elements: 10
  chord: 1.8288
  elastic_axis: 0.4574126761546505
  center_of_gravity: 0.38695464681300074
  aerodynamic_center: 0.25
  thickness_to_chord: 0.15
  mass_per_length: 32.26682032851495
  radius_of_gyration: null
  torsional_inertia: 23.857305608186447
  bending_stiffness: 14314196.196936416
  chordwise_bending_stiffness: null
  torsional_stiffness: 432866.5075749745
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
- span_position: 0.12644472469316165
  blades: 3
  diameter: 1.2443407893338547
  blade_chord: 0.0754442840777219
  rpm: null
  advance_ratio: 1.9214114282316388
  rotor_mass: 1.676837267441675
  nacelle_mass: 6.9818343133514205
  rotor_cg: 1.16
  nacelle_cg: 0.86
  pitch_frequency: 13.617950614306451
  yaw_frequency: 2.627443169640835
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: 0.4048008799827125
  pivot_offset_up: 0.02814044197660176
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.555530814123074
  blades: 3
  diameter: 1.2443407893338547
  blade_chord: 0.0754442840777219
  rpm: null
  advance_ratio: 1.8373460643195365
  rotor_mass: 2.5281301291299108
  nacelle_mass: 12.643958683432363
  rotor_cg: 1.3862518074201942
  nacelle_cg: 0.4912263624696626
  pitch_frequency: 4.07666466232088
  yaw_frequency: 1.5196904748326119
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: 0.0
  pivot_offset_up: 0.0
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.5737149976182374
  blades: 3
  diameter: 1.2443407893338547
  blade_chord: 0.0754442840777219
  rpm: null
  advance_ratio: 1.1764791826742433
  rotor_mass: 1.8196244590837694
  nacelle_mass: 12.087611492499523
  rotor_cg: 1.16
  nacelle_cg: 0.86
  pitch_frequency: 7.929109007931827
  yaw_frequency: 3.334602605491939
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: 0.27190910721129624
  pivot_offset_up: 0.18955249135854924
  blade_lift_curve_slope: 6.283185307179586
analysis:
  tracked_modes: 10
  reduced_modes: auto
  speed_tolerance: 0.01
clearance: null
