"""Unsteady strip aerodynamics: Theodorsen's theory in the time domain with Wagner's function.

Replaces the damaged paper Eq. 16 (derivation in docs/theory.md, after Hodges & Pierce,
*Introduction to Structural Dynamics and Aeroelasticity*, 2nd ed., sec. 5.5, and Leishman,
*Principles of Helicopter Aerodynamics*, ch. 8). Per strip, with semi-chord b, plunge h (positive
down), pitch alpha (positive nose up) about the elastic axis, airspeed U:

    w  = h' + U alpha + d alpha'                      downwash at the rear neutral point
    Q  = (1 - A1 - A2) w + sum_j A_j beta_j (U/b) z_j Wagner-filtered downwash
    z_j' = w - beta_j (U/b) z_j                       two lag states (R. T. Jones' approximation)
    L  = pi rho b^2 (h'' + U alpha' - b a alpha'') + a0 rho U b Q
    M  = pi rho b^2 (b a h'' - U b (1/2 - a) alpha' - b^2 (1/8 + a^2) alpha'') + e a0 rho U b Q

with a = 2 x_ea / c - 1 (elastic axis aft of mid-chord, in semi-chords), e = x_ea - x_ac (lift
arm, m, positive when the aerodynamic centre is ahead), d = x_ac + c/2 - x_ea (collocation point
half a chord behind the aerodynamic centre: the three-quarter chord when x_ac = c/4). With
a0 = 2 pi and x_ac = c/4 this is exactly Theodorsen's theory with Jones' Wagner function
phi(s) = 1 - A1 exp(-beta_1 s) - A2 exp(-beta_2 s).

Generalised forces on (h, alpha) are (-L, M); every coefficient is a monomial in U, so the
aerodynamic matrices are returned split by their power of U, and the circulatory terms (those
proportional to a0) apart from the apparent-mass ones.

Modified strip analysis (Yates; docs/theory.md sec. 3.1) gives every strip its own a0 and x_ac,
and Theodorsen's 1/2 becomes c_la / 2 pi + a_c (a_c = 2 x_ac / c - 1) wherever it appears: the
collocation point and the pitch-rate apparent moment (``StripGeometry.collocation``). All
geometry may be per strip.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: R. T. Jones' approximation of Wagner's function (paper Eq. 16: c1..c4).
JONES_A = np.array([0.165, 0.335])
JONES_BETA = np.array([0.0455, 0.3])


@dataclass(frozen=True)
class StripGeometry:
    """Strips (vectorised, leading axis s): semi-chord b (m), width (m), and chordwise points.

    elastic_axis, aerodynamic_center: chord fractions from the leading edge; lift_curve_slope:
    a0, 1/rad; collocation: None for Theodorsen's collocation point, half a chord behind the
    aerodynamic centre, and pitch-rate apparent moment arm b (1/2 - a); else Yates' (modified
    strip, NASA LAR-10199): the point ``collocation`` = c_la / 2 pi semi-chords behind the
    aerodynamic centre, and the same arm d = b (c_la / 2 pi + a_c - a) for the pitch-rate
    apparent moment. Each is one number for all strips or one per strip (s,).
    """

    semi_chord: np.ndarray
    width: np.ndarray
    elastic_axis: float | np.ndarray
    aerodynamic_center: float | np.ndarray
    lift_curve_slope: float | np.ndarray
    collocation: float | np.ndarray | None = None

    @property
    def a(self) -> np.ndarray:
        """Elastic axis aft of mid-chord in semi-chords (Theodorsen's a)."""
        return np.broadcast_to(2.0 * np.asarray(self.elastic_axis, dtype=float) - 1.0, self.semi_chord.shape)

    @property
    def lift_arm(self) -> np.ndarray:
        """e: aerodynamic centre ahead of the elastic axis, m."""
        return 2.0 * self.semi_chord * (self.elastic_axis - self.aerodynamic_center)

    @property
    def collocation_arm(self) -> np.ndarray:
        """d: collocation (rear neutral) point aft of the elastic axis, m."""
        behind = 1.0 if self.collocation is None else self.collocation  # semi-chords aft of the aerodynamic centre
        return self.semi_chord * (2.0 * (self.aerodynamic_center - self.elastic_axis) + behind)

    @property
    def pitch_rate_arm(self) -> np.ndarray:
        """Arm of the non-circulatory pitch-rate moment -pi rho b^2 U arm alpha', m: b (1/2 - a)
        (Theodorsen), or the collocation arm d (Yates)."""
        return self.semi_chord * (0.5 - self.a) if self.collocation is None else self.collocation_arm


@dataclass(frozen=True)
class StripAerodynamics:
    """Aerodynamic matrices of all strips, per power of U, integrated over the strip width.

    Structural coordinates per strip: (h, alpha); lag states per strip: (z1, z2). Equations:
      mass  @ [h'', a''] + U c1 @ [h', a'] + U^2 k2 @ [h, a] - U^2 lag2 @ z = 0   (left side of the EoM)
      z' = w_rate @ [h', a'] + U w_angle @ [h, a] - U decay * z
    """

    mass: np.ndarray  # (s, 2, 2) kg, kg m, kg m^2 per strip
    c1_apparent: np.ndarray  # (s, 2, 2) coefficient of U, apparent-mass (non-circulatory) part
    c1_circulatory: np.ndarray  # (s, 2, 2) coefficient of U, circulatory part (proportional to a0)
    k2: np.ndarray  # (s, 2, 2) coefficient of U^2 (circulatory)
    lag2: np.ndarray  # (s, 2, 2) coefficient of U^2, columns z1, z2
    w_rate: np.ndarray  # (s, 2, 2) rows z1, z2; columns h', alpha'
    w_angle: np.ndarray  # (s, 2, 2) rows z1, z2; columns h, alpha (times U)
    decay: np.ndarray  # (s, 2) beta_j / b, 1/m (times U)

    @property
    def c1(self) -> np.ndarray:
        """Whole coefficient of U (apparent mass and circulatory)."""
        return self.c1_circulatory + self.c1_apparent


def strip_aerodynamics(strips: StripGeometry, density: float) -> StripAerodynamics:
    """Build the strip matrices of the module docstring at air density ``density`` (kg/m^3)."""
    b, a, width = strips.semi_chord, strips.a, strips.width
    e, d, a0 = strips.lift_arm, strips.collocation_arm, strips.lift_curve_slope
    rho = density
    n = b.size
    apparent = np.pi * rho * b**2 * width
    mass = np.zeros((n, 2, 2))
    mass[:, 0, 0] = apparent
    mass[:, 0, 1] = mass[:, 1, 0] = -apparent * b * a
    mass[:, 1, 1] = apparent * b**2 * (1.0 / 8.0 + a**2)

    circ = a0 * rho * b * width  # circulatory lift per unit Q per unit U
    direct = 1.0 - JONES_A.sum()  # Q's direct share of w
    # circulatory lift moved to the left side: +L_c on the h row, -e L_c on the alpha row
    lift_row = np.stack([np.ones(n), -e], axis=1)
    w_rate_row = np.stack([np.ones(n), d], axis=1)  # w from (h', alpha')
    w_angle_row = np.stack([np.zeros(n), np.ones(n)], axis=1)  # w from (h, alpha), times U

    c1 = direct * circ[:, None, None] * lift_row[:, :, None] * w_rate_row[:, None, :]
    c1_apparent = np.zeros((n, 2, 2))
    c1_apparent[:, 0, 1] = apparent  # -L: pi rho b^2 U alpha'
    c1_apparent[:, 1, 1] = apparent * strips.pitch_rate_arm  # M: -pi rho b^3 U (1/2 - a) alpha'
    k2 = direct * circ[:, None, None] * lift_row[:, :, None] * w_angle_row[:, None, :]
    # lag part of Q: sum_j A_j beta_j (U/b) z_j; it enters the left side as -U^2 lag2 @ z
    lag2 = -(circ / b)[:, None, None] * lift_row[:, :, None] * (JONES_A * JONES_BETA)[None, None, :]
    w_rate = np.broadcast_to(w_rate_row[:, None, :], (n, 2, 2)).copy()
    w_angle = np.broadcast_to(w_angle_row[:, None, :], (n, 2, 2)).copy()
    decay = JONES_BETA[None, :] / b[:, None]
    return StripAerodynamics(mass, c1_apparent, c1, k2, lag2, w_rate, w_angle, decay)
