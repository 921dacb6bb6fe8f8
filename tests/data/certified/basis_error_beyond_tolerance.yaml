# benchmarks/certified_vs_brute.py --seed 31 --family distinct, variant 340: the reduced basis (14 modes, confirmed
# within the whole tolerance on 28) answered 209.281 m/s, the full order's onset is 209.2705 m/s (tolerance 0.01).
name: Tecnam P2006T wing with one propeller (paper Tables 1-2)
flight:
  altitude: 10754.145127309237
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
  elastic_axis: 0.3163257961929443
  center_of_gravity: 0.4627999179992095
  aerodynamic_center: 0.25
  thickness_to_chord: 0.15
  mass_per_length: 18.605443220507304
  radius_of_gyration: 0.19746799505799048
  torsional_inertia: null
  bending_stiffness: 1054881.7262348607
  chordwise_bending_stiffness: 35000000.0
  torsional_stiffness: 481177.561668092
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
  structural_damping: 0.019117208194443038
  lift_curve_slope: 6.283185
  aerodynamic_model: strip
  lattice:
    spanwise: 3
    chordwise: 8
  point_masses: []
propellers:
- span_position: 0.25264372835694343
  blades: 3
  diameter: 1.524
  blade_chord: 0.0924
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 22.617567514027748
  nacelle_mass: 34.69021203543569
  rotor_cg: 0.6185066068125545
  nacelle_cg: 0.44434955579082164
  pitch_frequency: 4.169633245000254
  yaw_frequency: 12.624338762886607
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: -0.34883803815471626
  pivot_offset_up: -0.10875486813604987
  blade_lift_curve_slope: 6.283185307179586
analysis:
  tracked_modes: 10
  reduced_modes: auto
  speed_tolerance: 0.01
  frequency_limit: null
clearance: null
