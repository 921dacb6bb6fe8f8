name: 'fast-search regression (w1_00502_p2006t): low-frequency flutter at 185.8 m/s,
  2 m/s before the split pair''s other root diverges'
flight:
  altitude: 862.1866683338742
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
  center_of_gravity: 0.6058774599495859
  aerodynamic_center: 0.25
  thickness_to_chord: 0.15
  mass_per_length: 29.88997291476416
  radius_of_gyration: 0.17964300056172794
  torsional_inertia: null
  bending_stiffness: 1125602.9829900088
  chordwise_bending_stiffness: 24865417.3907668
  torsional_stiffness: 539159.8401666943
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
  structural_damping: 0.017818602269566153
  lift_curve_slope: 6.283185
  aerodynamic_model: strip
  point_masses: []
propellers:
- span_position: 0.4358593217533018
  blades: 3
  diameter: 1.2443407893338547
  blade_chord: 0.0754442840777219
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 2.3471137759605263
  nacelle_mass: 9.543963650508948
  rotor_cg: 0.620980357434894
  nacelle_cg: 1.4377276791538374
  pitch_frequency: 9.609287994341912
  yaw_frequency: 16.27709810476
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: 0.0
  pivot_offset_up: 0.0
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.5893631826068706
  blades: 3
  diameter: 1.2443407893338547
  blade_chord: 0.0754442840777219
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 6.7992604069362
  nacelle_mass: 28.275348997347155
  rotor_cg: 1.16
  nacelle_cg: 0.86
  pitch_frequency: 19.775393578078894
  yaw_frequency: 15.669243863512914
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: -0.2967740679619675
  pivot_offset_up: -0.20901413360929383
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.739010313326322
  blades: 3
  diameter: 1.2443407893338547
  blade_chord: 0.0754442840777219
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 6.392609354371371
  nacelle_mass: 9.822823849052472
  rotor_cg: 1.16
  nacelle_cg: 0.86
  pitch_frequency: 15.291862291929874
  yaw_frequency: 3.2607609774053934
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
