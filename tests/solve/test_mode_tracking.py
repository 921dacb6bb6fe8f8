"""Mode tracking and crossing refinement on systems with known analytic roots (no wing)."""

import numpy as np

from dpflutter.solve.critical import divergence_crossings, flutter_crossings
from dpflutter.solve.parametric import ParametricMatrix, Power
from dpflutter.solve.tracking import eigenvalues, spectra, track


def oscillators(polys):
    """Uncoupled oscillators x'' + c(U) x' + k(U) x = 0; polys: [(k coeffs, c coeffs)] in powers of U."""
    n = len(polys)
    degree = max(max(len(k), len(c)) for k, c in polys)
    mats = np.zeros((degree, 2 * n, 2 * n))
    for i, (k, c) in enumerate(polys):
        mats[0, 2 * i, 2 * i + 1] = 1.0
        for p, v in enumerate(k):
            mats[p, 2 * i + 1, 2 * i] = -v
        for p, v in enumerate(c):
            mats[p, 2 * i + 1, 2 * i + 1] = -v
    return ParametricMatrix(tuple(Power(p) for p in range(degree)), mats)


def oscillator(omega0, omega1, zeta0, zeta1):
    """omega(U) = omega0 + omega1 U (rad/s), zeta(U) = zeta0 + zeta1 U: k = omega^2, c = 2 zeta omega."""
    k = [omega0**2, 2 * omega0 * omega1, omega1**2]
    c = [2 * zeta0 * omega0, 2 * (zeta0 * omega1 + zeta1 * omega0), 2 * zeta1 * omega1]
    return k, c


def exact_root(u, omega0, omega1, zeta0, zeta1):
    w, z = omega0 + omega1 * u, zeta0 + zeta1 * u
    return -z * w + 1j * w * np.sqrt(1 - z**2 + 0j)


def test_tracking_follows_two_modes_through_a_frequency_crossing():
    # Truth: closed-form roots of two uncoupled oscillators whose frequencies cross at U = 50
    # while their damping differs slowly: the curves must not swap there.
    a, b = (10.0, 0.2, 0.01, 0.0002), (30.0, -0.2, 0.03, 0.0)
    matrix = oscillators([oscillator(*a), oscillator(*b)])
    speeds = np.linspace(0.0, 100.0, 23)
    start = np.array([exact_root(0.0, *a), exact_root(0.0, *b)])
    tracked = track(matrix, speeds, start).roots
    np.testing.assert_allclose(tracked[:, 0], exact_root(speeds, *a), atol=1e-9)
    np.testing.assert_allclose(tracked[:, 1], exact_root(speeds, *b), atol=1e-9)


def test_tracking_survives_an_exact_double_root_at_the_crossing():
    # Same damping ratio for both: at U = 50 the two roots coincide exactly (worst case for an
    # eigenvalue-only tracker); the linear predictor carries each curve straight through.
    a, b = (10.0, 0.2, 0.02, 0.0), (30.0, -0.2, 0.02, 0.0)
    matrix = oscillators([oscillator(*a), oscillator(*b)])
    speeds = np.linspace(0.0, 100.0, 21)  # U = 50 is a grid point
    tracked = track(matrix, speeds, np.array([exact_root(0.0, *a), exact_root(0.0, *b)])).roots
    np.testing.assert_allclose(tracked[:, 0], exact_root(speeds, *a), atol=1e-6)
    np.testing.assert_allclose(tracked[:, 1], exact_root(speeds, *b), atol=1e-6)


def test_flutter_crossing_is_refined_to_the_tolerance_and_hump_modes_give_onset_and_recovery():
    # zeta(U) = c (U - 40)(U - 60) with c > 0 is negative (unstable) between 40 and 60 m/s:
    # a hump mode. omega = 10 rad/s constant, so c(U) = 2 zeta omega is a quadratic.
    c = 1e-4
    damping = [2 * 10.0 * c * 2400.0, -2 * 10.0 * c * 100.0, 2 * 10.0 * c]
    matrix = oscillators([([100.0], damping), oscillator(25.0, 0.0, 0.05, 0.0)])
    speeds = np.linspace(0.0, 100.0, 15)  # no grid point on 40 or 60
    roots = eigenvalues(matrix, speeds)
    start = roots[0][roots[0].imag > 0]
    start = start[np.argsort(start.imag)]
    tracked = track(matrix, speeds, start).roots
    crossings = flutter_crossings(matrix, speeds, tracked, tolerance=0.01)
    assert [(round(x.speed, 1), x.onset, x.mode) for x in crossings] == [(40.0, True, 0), (60.0, False, 0)]
    assert abs(crossings[0].speed - 40.0) < 0.01 and abs(crossings[1].speed - 60.0) < 0.01
    assert abs(crossings[0].frequency_hz - 10.0 / (2 * np.pi)) < 1e-3


def test_divergence_is_a_real_root_through_zero():
    # x'' + 0.4 x' + (100 - 0.04 U^2) x = 0 diverges at U = sqrt(100 / 0.04) = 50 m/s.
    matrix = oscillators([([100.0, 0.0, -0.04], [0.4])])
    speeds = np.linspace(1.0, 80.0, 12)
    roots = eigenvalues(matrix, speeds)
    crossings = divergence_crossings(matrix, speeds, roots, tolerance=0.01)
    assert len(crossings) == 1 and crossings[0].onset
    assert abs(crossings[0].speed - 50.0) < 0.01


def test_near_degenerate_roots_are_told_apart_by_their_eigenvectors_without_halving():
    # Two oscillators of the same frequency (to 1e-9), one of which loses damping and flutters at
    # U = 100: their roots stay about as close to each other as each moves in a step, so the
    # eigenvalue prediction alone is ambiguous at any step size; their eigenvectors (different
    # DOFs, MAC 0 between them) tell them apart at once. Truth: the closed-form roots.
    a, b = (10.0, 0.0, 0.02, -0.0002), (10.0 * (1 + 1e-9), 0.0, 0.02, 0.0)
    matrix = oscillators([oscillator(*a), oscillator(*b)])
    speeds = np.linspace(0.0, 150.0, 31)
    start = np.array([exact_root(0.0, *a), exact_root(0.0, *b)])
    vectors = np.zeros((4, 2), dtype=complex)
    vectors[0:2, 0] = [1.0, start[0]]
    vectors[2:4, 1] = [1.0, start[1]]
    tracked = track(matrix, speeds, start, vectors / np.linalg.norm(vectors, axis=0))
    assert tracked.extra_solves == 0
    np.testing.assert_allclose(tracked.roots[:, 0], exact_root(speeds, *a), atol=1e-9)
    np.testing.assert_allclose(tracked.roots[:, 1], exact_root(speeds, *b), atol=1e-9)
    crossings = flutter_crossings(matrix, speeds, tracked.roots, tolerance=0.01)
    assert len(crossings) == 1 and crossings[0].mode == 0 and abs(crossings[0].speed - 100.0) < 0.01


def test_known_spectra_are_taken_and_only_the_other_speeds_solved(monkeypatch):
    """spectra(known=...) returns the given Spectrum objects where it has them, solves the rest
    (one batched call for them alone), equal to a solve of every speed, and counts every speed in
    the progress it reports."""
    matrix = oscillators([oscillator(2.0, 0.1, 0.01, 0.002), oscillator(5.0, -0.2, 0.02, -0.001)])
    speeds = np.linspace(1.0, 10.0, 10)
    every = spectra(matrix, speeds)
    known = {float(speeds[k]): every[k] for k in (0, 3, 9)}
    solved = []
    real_eig = np.linalg.eig
    monkeypatch.setattr(np.linalg, "eig", lambda a: (solved.append(len(a)), real_eig(a))[1])
    progress = []
    out = spectra(matrix, speeds, progress.append, known=known)
    assert solved == [7]
    assert sum(progress) == speeds.size
    assert all(out[k] is every[k] for k in (0, 3, 9))
    for a, b in zip(out, every):
        np.testing.assert_array_equal(a.values, b.values)
        np.testing.assert_array_equal(a.vectors, b.vectors)


