# benchmarks/certified_vs_brute.py --seed 43 --family stand-in, variant 394 (axial 1.2e12, shear 4.2e14): at full order a
# cluster of real roots at +6 to +14 1/s with error bounds of 4 to 1.4e4 1/s, which a per-root test called growth at 199.3 m/s.
name: Tecnam P2006T wing with one propeller (paper Tables 1-2)
flight:
  altitude: 2154.3141106070393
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
  elastic_axis: 0.41307066153875527
  center_of_gravity: 0.5
  aerodynamic_center: 0.25
  thickness_to_chord: 0.15
  mass_per_length: 18.975477987660337
  radius_of_gyration: 0.169838793099245
  torsional_inertia: null
  bending_stiffness: 306063.8865573701
  chordwise_bending_stiffness: 43243186.550379805
  torsional_stiffness: 190008.14893933153
  axial_stiffness: 1194862262836.2239
  shear_stiffness: 421912982098522.44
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
- span_position: 0.35487839138230776
  blades: 3
  diameter: 0.8798818102449898
  blade_chord: 0.053347164873121425
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 1.507507211684521
  nacelle_mass: 2.3210612876843437
  rotor_cg: 1.16
  nacelle_cg: 0.86
  pitch_frequency: 4.045043606805245
  yaw_frequency: 9.180519010426803
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: 0.30183667164290073
  pivot_offset_up: -0.05855613139502111
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.45184653006828024
  blades: 3
  diameter: 0.8798818102449898
  blade_chord: 0.053347164873121425
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 1.0585569132220736
  nacelle_mass: 2.1518616722033888
  rotor_cg: 1.16
  nacelle_cg: 0.86
  pitch_frequency: 9.883574152164822
  yaw_frequency: 7.536647742380606
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: -0.12052662559715244
  pivot_offset_up: 0.07050614650997866
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.6538123922272242
  blades: 3
  diameter: 0.8798818102449898
  blade_chord: 0.053347164873121425
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 2.1468959436897723
  nacelle_mass: 3.791616406184693
  rotor_cg: 1.7428642769637184
  nacelle_cg: 1.5488918126892175
  pitch_frequency: 2.4962703618732
  yaw_frequency: 9.343184744603832
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: 0.0
  pivot_offset_up: 0.0
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.6614877742566643
  blades: 3
  diameter: 0.8798818102449898
  blade_chord: 0.053347164873121425
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 2.6406617723181003
  nacelle_mass: 2.626972717165892
  rotor_cg: 1.16
  nacelle_cg: 0.86
  pitch_frequency: 3.160167622570256
  yaw_frequency: 20.405864274110723
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: 0.18885330886242602
  pivot_offset_up: 0.1883100367007347
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.6783208647638594
  blades: 3
  diameter: 0.8798818102449898
  blade_chord: 0.053347164873121425
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 1.822329266909807
  nacelle_mass: 3.8974326309440364
  rotor_cg: 1.16
  nacelle_cg: 0.86
  pitch_frequency: 12.049304059316993
  yaw_frequency: 16.04283379276073
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: ccw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: -0.2966105546349995
  pivot_offset_up: -0.2257516085043621
  blade_lift_curve_slope: 6.283185307179586
- span_position: 0.6930700247697312
  blades: 3
  diameter: 0.8798818102449898
  blade_chord: 0.053347164873121425
  rpm: null
  advance_ratio: 1.96
  rotor_mass: 1.0279068388712076
  nacelle_mass: 7.671342640312666
  rotor_cg: 1.16
  nacelle_cg: 0.86
  pitch_frequency: 16.849938124463144
  yaw_frequency: 18.548287165878918
  pitch_damping: 0.005
  yaw_damping: 0.005
  rotation: cw
  rotor_polar_inertia: null
  nacelle_inertia: null
  pivot_offset_aft: 0.0370026078327762
  pivot_offset_up: 0.24217969220827523
  blade_lift_curve_slope: 6.283185307179586
analysis:
  tracked_modes: 10
  reduced_modes: auto
  speed_tolerance: 0.01
  frequency_limit: null
clearance: null
