"""Roger's rational-function approximation: exact where it must be, and its error reported."""

import numpy as np
import pytest
from scipy.special import hankel2

from dpflutter.aero.rational import lag_poles, roger_fit

K = np.array([2.0 * (n / 9) ** 2 for n in range(10)])
POLES = lag_poles(2.0, 3)


def rational(k, matrices, poles):
    p = 1j * np.asarray(k)[:, None, None]
    out = matrices[0] + matrices[1] * p + matrices[2] * p**2
    for lag, gamma in zip(matrices[3:], poles):
        out = out + lag * p / (p + gamma)
    return out


def test_a_rational_function_of_the_same_poles_is_recovered():
    """Truth: Q built in Roger's form with these poles and a symmetric A2: the fit returns its
    matrices to rounding (1e-9 of their size: the design matrix's condition number is ~1e4)."""
    rng = np.random.default_rng(7)
    matrices = rng.normal(size=(6, 4, 4))
    matrices[2] = matrices[2] + matrices[2].T
    skew = matrices[1] - matrices[1].T
    matrices[1] = skew - matrices[1] @ matrices[1].T  # dissipative: symmetric part negative definite
    fit = roger_fit(K, rational(K, matrices, POLES), POLES, dissipative=True)
    np.testing.assert_allclose(fit.matrices, matrices, atol=1e-9 * np.abs(matrices).max())
    assert fit.error < 1e-10
    np.testing.assert_allclose(fit.at(K), rational(K, matrices, POLES), atol=1e-9)


def test_steady_term_is_exact_the_mass_symmetric_and_the_damping_dissipative():
    """A0 = Q(0) bit for bit whatever the data; A2 symmetric; sym(A1) negative semi-definite (air
    at rest takes energy from a vibrating wing, never gives it); the error is the largest relative one."""
    rng = np.random.default_rng(8)
    q = rng.normal(size=(10, 3, 3)) + 1j * rng.normal(size=(10, 3, 3))
    q[0] = q[0].real
    fit = roger_fit(K, q, POLES, dissipative=True)
    np.testing.assert_array_equal(fit.matrices[0], q[0].real)
    np.testing.assert_array_equal(fit.matrices[2], fit.matrices[2].T)
    assert np.linalg.eigvalsh(0.5 * (fit.matrices[1] + fit.matrices[1].T)).max() <= 1e-12 * np.abs(fit.matrices[1]).max()
    relative = np.linalg.norm(fit.at(K[1:]) - q[1:], axis=(1, 2)) / np.linalg.norm(q[1:], axis=(1, 2))
    assert fit.error == pytest.approx(relative.max(), rel=1e-12)


def test_theodorsen_function_is_fitted_to_its_known_accuracy():
    """Truth: Theodorsen's C(k) (Hankel functions). R. T. Jones' two lags (poles 0.0455, 0.3) are
    within 2 % of it; three poles around those (0.05, 0.3, 1.0) fit it to 1.4 % on these samples,
    held to 2 %. The 2-D wake's lag is slow: the default poles (0.22, 0.89, 2), chosen for 3-D
    lattices, fit it only to 9.5 % (held to 12 %), which is why the sampling study of
    docs/validation.md checks the lattice's fit and flutter speeds, not this function."""
    k = K[1:]
    c = hankel2(1, k) / (hankel2(1, k) + 1j * hankel2(0, k))
    q = np.concatenate([[1.0], c])[:, None, None]
    fit = roger_fit(K, q, (0.05, 0.3, 1.0))
    assert fit.matrices[0, 0, 0] == 1.0
    assert fit.error < 0.02
    assert roger_fit(K, q, POLES).error < 0.12


def test_frequencies_must_start_at_zero():
    with pytest.raises(ValueError, match="rise from 0"):
        roger_fit(K[1:], np.ones((9, 1, 1)), POLES)
