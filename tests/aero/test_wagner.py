"""Wagner strip aerodynamics against Theodorsen's exact frequency-domain theory."""

import numpy as np
import pytest
from scipy.special import hankel2

from dpflutter.aero.wagner import JONES_A, JONES_BETA, StripGeometry, strip_aerodynamics

RHO, U, B = 1.1, 80.0, 0.6


def strip(elastic_axis=0.35):
    geometry = StripGeometry(np.array([B]), np.array([1.0]), elastic_axis, 0.25, 2 * np.pi)
    return strip_aerodynamics(geometry, RHO), geometry


def harmonic_loads(aero, omega, q_hat):
    """Lift (up) and moment (nose up) per unit span for h, alpha = q_hat exp(i omega t)."""
    s = 1j * omega
    z = (s * aero.w_rate[0] + U * aero.w_angle[0]) @ q_hat / (s + U * aero.decay[0])
    left = (s**2 * aero.mass[0] + s * U * aero.c1[0] + U**2 * aero.k2[0]) @ q_hat - U**2 * aero.lag2[0] @ z
    return left[0], -left[1]  # left side = (L, -M)


def theodorsen(k):
    """Theodorsen's function C(k) = H1(k) / (H1(k) + i H0(k)), Hankel functions of the 2nd kind."""
    return hankel2(1, k) / (hankel2(1, k) + 1j * hankel2(0, k))


def jones(k):
    return 1 - JONES_A.sum() + np.sum(JONES_A * JONES_BETA / (1j * k + JONES_BETA))


def implied_c(aero, geometry, omega, q_hat):
    """C(k) implied by the state-space loads: remove the apparent-mass part, divide by 2 pi rho U b w."""
    a = geometry.a[0]
    s = 1j * omega
    h, alpha = q_hat
    lift, moment = harmonic_loads(aero, omega, q_hat)
    lift_nc = np.pi * RHO * B**2 * (s**2 * h + U * s * alpha - B * a * s**2 * alpha)
    moment_nc = np.pi * RHO * B**2 * (B * a * s**2 * h - U * B * (0.5 - a) * s * alpha - B**2 * (1 / 8 + a**2) * s**2 * alpha)
    w = s * h + U * alpha + B * (0.5 - a) * s * alpha
    c_lift = (lift - lift_nc) / (2 * np.pi * RHO * U * B * w)
    c_moment = (moment - moment_nc) / (2 * np.pi * RHO * U * B**2 * (a + 0.5) * w)
    return c_lift, c_moment


@pytest.mark.parametrize("k", np.logspace(-2, np.log10(3.0), 9))
@pytest.mark.parametrize("q_hat", [np.array([B, 0.0]), np.array([0.0, 1.0]), np.array([0.3 * B, 1.0 + 0.5j])])
def test_harmonic_loads_follow_theodorsen_within_the_jones_error(k, q_hat):
    # Truth: Theodorsen's exact theory (Bisplinghoff, Ashley & Halfman, Aeroelasticity, 5-6;
    # Hodges & Pierce Eq. 5.x): L and M with the apparent-mass terms plus C(k) times the
    # quasi-steady circulatory loads. The state space must (a) reproduce R. T. Jones' rational
    # C(k) to round-off, which proves the matrices implement the theory, and (b) be within
    # Jones' own approximation error of the exact C(k): 0.0146 at most for 1e-3 <= k <= 10
    # (computed over 400 frequencies), so the tolerance is 0.015.
    aero, geometry = strip()
    omega = k * U / B
    c_lift, c_moment = implied_c(aero, geometry, omega, q_hat)
    assert abs(c_lift - jones(k)) < 1e-10 and abs(c_moment - jones(k)) < 1e-10
    assert abs(c_lift - theodorsen(k)) < 0.015


def test_steady_lift_is_the_lift_curve_slope_times_dynamic_pressure():
    # Limit k -> 0: the lag states settle, Q = w = U alpha, L = a0 q c alpha (per unit span),
    # moment about the elastic axis = lift times the arm from the aerodynamic centre.
    aero, geometry = strip()
    z = -np.linalg.solve(np.diag(-U * aero.decay[0]), U * aero.w_angle[0] @ np.array([0.0, 1.0]))
    left = U**2 * aero.k2[0] @ np.array([0.0, 1.0]) - U**2 * aero.lag2[0] @ z
    lift, moment = left[0], -left[1]
    q = 0.5 * RHO * U**2
    assert np.isclose(lift, 2 * np.pi * q * 2 * B, rtol=1e-12)
    assert np.isclose(moment, lift * geometry.lift_arm[0], rtol=1e-12)


def test_apparent_mass_matrix_is_symmetric_positive_definite():
    aero, _ = strip()
    m = aero.mass[0]
    assert np.allclose(m, m.T) and np.linalg.eigvalsh(m).min() > 0
