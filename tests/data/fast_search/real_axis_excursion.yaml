name: 'fast-search regression (w2_00934_hale): a pair leaves and rejoins the real
  axis between coarse speeds; its flutter at 32.3 m/s'
flight:
  altitude: null
  density: 0.10383916452648773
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
  elastic_axis: 0.3913841262666473
  center_of_gravity: 0.5
  aerodynamic_center: 0.25
  thickness_to_chord: 0.15
  mass_per_length: 2.2462023835086855
  radius_of_gyration: null
  torsional_inertia: 0.06050117683574172
  bending_stiffness: 12991.333594579875
  chordwise_bending_stiffness: 4000000.0
  torsional_stiffness: 7374.482893935009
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
propellers: []
analysis:
  tracked_modes: 10
  reduced_modes: auto
  speed_tolerance: 0.01
clearance: null
