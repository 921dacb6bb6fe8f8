# benchmarks/certified_vs_brute.py --seed 33 --family stand-in, variant 323: with axial and shear stand-ins (3e12, 4e13)
# a 201 Hz pair grows by 0.07 1/s from 0+ m/s; at 0 m/s its error bound was 27 1/s (the lag states' zero columns
# in the balancing), so nothing was removed at rest and the answer was 255.69 m/s against growth from 0.001 m/s.
name: Tecnam P2006T wing with one propeller (paper Tables 1-2)
flight:
  altitude: 9048.267549814509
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
  elastic_axis: 0.2635372106548129
  center_of_gravity: 0.3436500736489788
  aerodynamic_center: 0.25
  thickness_to_chord: 0.15
  mass_per_length: 16.651298449441363
  radius_of_gyration: 0.2610256333641793
  torsional_inertia: null
  bending_stiffness: 755496.9728137561
  chordwise_bending_stiffness: 85367527.74559483
  torsional_stiffness: 141399.94125653853
  axial_stiffness: 3091145067686.697
  shear_stiffness: 41671318434313.21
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
- span_position: 0.3943833828587861
  blades: 3
  diameter: 1.524
  blade_chord: 0.0924
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 5.7023919933100045
  nacelle_mass: 30.582315961868378
  rotor_cg: 1.16
  nacelle_cg: 0.86
  pitch_frequency: 16.49107349704314
  yaw_frequency: 2.6294079736475324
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
