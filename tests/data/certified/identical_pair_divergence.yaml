# Two identical propellers on soft pitch mounts: their symmetric and antisymmetric mount divergence
# (157.21 and 158.55 m/s) cross zero inside one interval of the 146-point grid, so det A keeps its sign.
flight: {altitude: 2440, speed_range: [0, 350], speed_points: 146}
wing: {semi_span: 5.7, elements: 5, chord: [1.25, 0.8], mass_per_length: 20.0, radius_of_gyration: 0.25,
       bending_stiffness: 7.0e+6, torsional_stiffness: 2.0e+6, chordwise_bending_stiffness: 3.5e+7}
propellers:
  - &p {span_position: 0.31, blades: 3, diameter: 1.524, blade_chord: 0.0924, advance_ratio: 1.96,
        rotor_mass: 8.0, nacelle_mass: 35.0, rotor_cg: 1.16, nacelle_cg: 0.86,
        pitch_frequency: 2.0, yaw_frequency: 7.0, pitch_damping: 0.005, yaw_damping: 0.005}
  - {<<: *p, span_position: 0.7}
