"""Derivative of one eigenvalue and crossings located by Newton's method, against closed forms."""

import numpy as np
import pytest

from dpflutter.sensitivity.roots import crossing_point, eigentriple
from dpflutter.solve.parametric import ParametricMatrix, Power


def test_eigenvalue_derivative_matches_eigenvalues_of_perturbed_matrices():
    """ds = psi^H dA phi / psi^H phi against central differences of numpy's eigenvalues.

    Truth: eigenvalues of A +- h B from LAPACK (independent of inverse iteration). A random
    non-symmetric matrix has simple, well-separated eigenvalues; central differences with h = 1e-6
    have error ~h^2 |s''| + eps/h, below 1e-8 of |ds| here.
    """
    rng = np.random.default_rng(3)
    a, b = rng.normal(size=(8, 8)), rng.normal(size=(8, 8))
    for s in np.linalg.eigvals(a):
        root = eigentriple(a, s + 1e-3)
        assert root is not None and abs(root.value - s) < 1e-12 * abs(s)
        h = 1e-6
        plus = np.linalg.eigvals(a + h * b)
        minus = np.linalg.eigvals(a - h * b)
        numeric = (plus[np.argmin(abs(plus - s))] - minus[np.argmin(abs(minus - s))]) / (2 * h)
        assert abs(root.derivative(b) - numeric) < 1e-7 * max(abs(numeric), 1.0)
        stacked = root.derivative(np.stack([b, 2 * b]))
        assert np.allclose(stacked, [root.derivative(b), 2 * root.derivative(b)], rtol=1e-13)


def oscillator(omega: float = 3.0, p: float = 0.0) -> ParametricMatrix:
    """A(U) = [[U - 1, -(omega + p U)], [omega + p U, U - 1]]: roots (U - 1) +- i (omega + p U).

    Flutter at U* = 1 whatever p; there the frequency is (omega + p) / 2 pi.
    """
    rotate = np.array([[0.0, -1.0], [1.0, 0.0]])
    return ParametricMatrix((Power(0), Power(1)), np.stack([-np.eye(2) + omega * rotate, np.eye(2) + p * rotate]))


def test_crossing_located_exactly_and_its_derivatives():
    matrix = oscillator(p=0.5)
    point = crossing_point(matrix, 1.004, 0.004 + 3.502j, window=0.01, precision=1e-12)
    assert point is not None and abs(point.speed - 1.0) < 1e-12
    assert abs(point.speed_slope - (1 + 0.5j)) < 1e-9  # ds/dU = 1 + i p
    rotate = np.array([[0.0, -1.0], [1.0, 0.0]])
    # dA/dp = U rotate: moves only the frequency, so U* does not change and df/dp = U* / 2 pi
    ds = point.root.derivative(point.speed * rotate)
    assert abs(point.speed_derivative(ds)) < 1e-12
    assert abs(point.frequency_derivative(ds) - 1 / (2 * np.pi)) < 1e-10
    # dA/dp = -I lowers the real part by 1 per unit p: U* rises by 1 / (dRe s/dU) = 1
    assert abs(point.speed_derivative(point.root.derivative(-np.eye(2))) - 1.0) < 1e-10


def test_one_newton_step_from_a_tolerance_bracket_is_enough():
    """Quadratic convergence: from 4e-3 off, one step leaves |Re s''|/|Re s'| x step^2 (here 0: Re s is
    linear in U), and the default precision (the window) stops after it."""
    point = crossing_point(oscillator(), 1.004, 0.004 + 3j, window=0.01)
    assert abs(point.speed - 1.0) < 1e-12


def test_onset_above_zero_by_the_rounding_level_is_found_from_a_tight_window():
    """A search puts an onset where Re s exceeds the rounding level (relative_growth), which lies
    rounding / (d Re s/dU) above Re s = 0: with a speed tolerance below that offset, Newton's step
    to Re s = 0 must still be taken. Regression: a full-order Goland variant at a 1e-6 m/s
    tolerance, where the offset was 7e-6 m/s, had "no derivative" (benchmarks/sensitivities_vs_differences.py).

    The oscillator (flutter at U = 1, d Re s/dU = 1) beside a decoupled stiff root -1e12 1/s,
    which raises the rounding level to eps 1e12 = 2.2e-4 1/s without moving the oscillator's roots
    (the blocks share no entry): the search's onset is at U = 1 + 2.2e-4.
    """
    base, slope = np.zeros((3, 3)), np.zeros((3, 3))
    rotate = np.array([[0.0, -1.0], [1.0, 0.0]])
    base[:2, :2], slope[:2, :2], base[2, 2] = -np.eye(2) + 3.0 * rotate, np.eye(2), -1e12
    matrix = ParametricMatrix((Power(0), Power(1)), np.stack([base, slope]))
    rounding = float(matrix.rounding(1.0))
    onset = 1.0 + rounding  # Re s = rounding there
    point = crossing_point(matrix, onset, rounding + 3j, window=1e-6)
    assert point is not None and abs(point.speed - 1.0) < 1e-9
    assert crossing_point(matrix, onset + 1e-2, 1e-2 + 3j, window=1e-6) is None  # still refused far outside


def test_real_root_through_zero_and_refusals():
    """Divergence-like: a real root U - 2 through zero at U = 2; a crossing outside the window is refused."""
    matrix = ParametricMatrix((Power(0), Power(1)), np.stack([np.diag([-2.0, -5.0]), np.diag([1.0, 1.0])]))
    point = crossing_point(matrix, 1.999, -0.001, window=0.01)
    assert abs(point.speed - 2.0) < 1e-12 and point.root.value.imag == pytest.approx(0.0, abs=1e-12)
    assert crossing_point(matrix, 1.9, -0.1, window=0.01) is None
    flat = ParametricMatrix((Power(0), Power(1)), np.stack([np.diag([-2.0, -5.0]), np.zeros((2, 2))]))
    assert crossing_point(flat, 2.0, -2.0, window=0.01) is None  # Re s does not change with U


def test_speed_slope_exact_for_powers():
    rng = np.random.default_rng(0)
    mats = rng.normal(size=(3, 4, 4))
    matrix = ParametricMatrix((Power(0), Power(1), Power(2)), mats)
    u = 123.4
    assert np.allclose(matrix.slope(u), mats[1] + 2 * u * mats[2], rtol=1e-9, atol=1e-9)
