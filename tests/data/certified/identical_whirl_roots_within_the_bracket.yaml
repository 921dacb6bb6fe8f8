# benchmarks/run.py's dp6 case (6 scaled copies of the example's propeller, 15-90 % of the semi-span): a
# 16-mode basis answered 103.649 m/s (whirl flutter at 5.798 Hz), confirmed on the full order for that root; the
# full order's first onset is another whirl root's, 5.783 Hz, at 103.628 m/s, inside the 10 tolerances below
# the answer that the check for other growing roots then skipped.
name: Tecnam P2006T wing with one propeller (paper Tables 1-2)
flight:
  altitude: 2440.0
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
  center_of_gravity: 0.5
  aerodynamic_center: 0.25
  thickness_to_chord: 0.15
  mass_per_length: 20.0
  radius_of_gyration: 0.25
  torsional_inertia: null
  bending_stiffness: 700000.0
  chordwise_bending_stiffness: 35000000.0
  torsional_stiffness: 200000.0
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
- span_position: 0.15
  blades: 3
  diameter: 0.6221703946669273
  blade_chord: 0.03772214203886094
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 1.3333333333333333
  nacelle_mass: 5.833333333333333
  rotor_cg: 0.4735680169380811
  nacelle_cg: 0.35109352979892217
  pitch_frequency: 7.0
  yaw_frequency: 7.0
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: 0.0
  pivot_offset_up: 0.0
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.3
  blades: 3
  diameter: 0.6221703946669273
  blade_chord: 0.03772214203886094
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 1.3333333333333333
  nacelle_mass: 5.833333333333333
  rotor_cg: 0.4735680169380811
  nacelle_cg: 0.35109352979892217
  pitch_frequency: 7.0
  yaw_frequency: 7.0
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: 0.0
  pivot_offset_up: 0.0
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.44999999999999996
  blades: 3
  diameter: 0.6221703946669273
  blade_chord: 0.03772214203886094
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 1.3333333333333333
  nacelle_mass: 5.833333333333333
  rotor_cg: 0.4735680169380811
  nacelle_cg: 0.35109352979892217
  pitch_frequency: 7.0
  yaw_frequency: 7.0
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: 0.0
  pivot_offset_up: 0.0
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.6
  blades: 3
  diameter: 0.6221703946669273
  blade_chord: 0.03772214203886094
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 1.3333333333333333
  nacelle_mass: 5.833333333333333
  rotor_cg: 0.4735680169380811
  nacelle_cg: 0.35109352979892217
  pitch_frequency: 7.0
  yaw_frequency: 7.0
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: 0.0
  pivot_offset_up: 0.0
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.75
  blades: 3
  diameter: 0.6221703946669273
  blade_chord: 0.03772214203886094
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 1.3333333333333333
  nacelle_mass: 5.833333333333333
  rotor_cg: 0.4735680169380811
  nacelle_cg: 0.35109352979892217
  pitch_frequency: 7.0
  yaw_frequency: 7.0
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: 0.0
  pivot_offset_up: 0.0
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.9
  blades: 3
  diameter: 0.6221703946669273
  blade_chord: 0.03772214203886094
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 1.3333333333333333
  nacelle_mass: 5.833333333333333
  rotor_cg: 0.4735680169380811
  nacelle_cg: 0.35109352979892217
  pitch_frequency: 7.0
  yaw_frequency: 7.0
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
  frequency_limit: null
clearance: null
