name: 'fast-search regression (fast_vs_full seed 22, variant 625): a flutter hump
  191.4-198.2 m/s, the critical speed, in the coarse interval where another root''s
  onset (194.7 m/s) is found'
flight:
  altitude: 11242.688190219787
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
  elastic_axis: 0.48112350022178957
  center_of_gravity: 0.7169170258144478
  aerodynamic_center: 0.25
  thickness_to_chord: 0.15
  mass_per_length: 34.550795318183624
  radius_of_gyration: 0.3493905356705206
  torsional_inertia: null
  bending_stiffness: 1780119.47768563
  chordwise_bending_stiffness: 35000000.0
  torsional_stiffness: 333539.192761725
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
- span_position: 0.05179106138654274
  blades: 3
  diameter: 1.0776307345282983
  blade_chord: 0.06533666658163698
  rpm: null
  advance_ratio: 3.356758209886075
  rotor_mass: 1.0962001566367747
  nacelle_mass: 7.642325963394252
  rotor_cg: 1.9963419713462616
  nacelle_cg: 1.5601866388860943
  pitch_frequency: 3.7145986579501944
  yaw_frequency: 17.075553260433086
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: ccw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: 0.0
  pivot_offset_up: 0.0
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.17963261687276272
  blades: 3
  diameter: 1.0776307345282983
  blade_chord: 0.06533666658163698
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 2.11678079459189
  nacelle_mass: 9.233892563227602
  rotor_cg: 0.6031437668742979
  nacelle_cg: 1.0598277622692627
  pitch_frequency: 14.236583679007955
  yaw_frequency: 5.676375612446521
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: 0.0
  pivot_offset_up: 0.0
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.19252153625583274
  blades: 3
  diameter: 1.0776307345282983
  blade_chord: 0.06533666658163698
  rpm: null
  advance_ratio: 2.4730313499992578
  rotor_mass: 1.6286013359840894
  nacelle_mass: 7.284191825289585
  rotor_cg: 1.16
  nacelle_cg: 0.86
  pitch_frequency: 8.782341227799916
  yaw_frequency: 8.536773277758117
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: -0.43474685010684755
  pivot_offset_up: 0.01687979836391651
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.25256813226226144
  blades: 3
  diameter: 1.0776307345282983
  blade_chord: 0.06533666658163698
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 4.315480614827655
  nacelle_mass: 4.942633011145156
  rotor_cg: 1.16
  nacelle_cg: 0.86
  pitch_frequency: 20.599032560076324
  yaw_frequency: 7.086445491947247
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: -0.3667873493140351
  pivot_offset_up: 0.1939873937602165
  blade_lift_curve_slope: 6.283185307179586
analysis:
  tracked_modes: 10
  reduced_modes: auto
  speed_tolerance: 0.01
clearance: null
