"""The fast critical-speed search against exact crossings of a system built to have them.

Two uncoupled DOFs (unit masses), so the truth is known in closed form:
- an oscillator x'' + (c0 - c1 U) x' + k x = 0: Re(root) = -(c0 - c1 U)/2, flutter exactly at
  U = c0 / c1, frequency sqrt(k - (c0 - c1 U)^2 / 4) / (2 pi) there = sqrt(k) / (2 pi);
- a static DOF y'' + d y' + (k0 - k1 U^2) y = 0: a real root crosses zero at U = sqrt(k0 / k1).
"""

import numpy as np
import pytest

from dpflutter.solve.critical import divergence_crossings, flutter_crossings
from dpflutter.solve.parametric import Power, SecondOrderSystem
from dpflutter.solve.search import coarse_grid, first_onsets
from dpflutter.solve.tracking import eigenvalues, track, upper

K, C0, C1 = 400.0, 2.0, 0.02  # flutter at 100 m/s, 20/(2 pi) Hz
K0, K1, D = 900.0, 0.037, 30.0  # divergence at 155.96 m/s (not on a grid speed)
TOLERANCE = 0.01  # m/s


def system() -> SecondOrderSystem:
    s = SecondOrderSystem(np.eye(2), 0, ["x", "y"])
    s.add(Power(0), stiffness=np.diag([K, K0]), damping=np.diag([C0, D]))
    s.add(Power(1), damping=np.diag([-C1, 0.0]))
    s.add(Power(2), stiffness=np.diag([0.0, -K1]))
    return s


@pytest.fixture(scope="module")
def searched():
    matrix = system().state_matrix()
    speeds = np.concatenate([[0.0], np.linspace(10.0, 300.0, 146)])  # tracked from 0 m/s
    roots0 = eigenvalues(matrix, np.array([0.0]))[0]
    start = upper(roots0)[0]
    start = start[start.imag > 0]
    return matrix, speeds, first_onsets(matrix, speeds, start, None, TOLERANCE)


def test_coarse_grid_keeps_ends():
    speeds = np.linspace(10.0, 300.0, 146)
    grid = coarse_grid(speeds, 10)
    assert grid[0] == speeds[0] and grid[-1] == speeds[-1] and grid.size == 16


def test_flutter_onset_is_exact_within_tolerance(searched):
    _, _, (_, _, onsets, _) = searched
    flutter = [c for c in onsets if c.kind == "flutter"]
    assert len(flutter) == 1 and flutter[0].onset
    assert abs(flutter[0].speed - C0 / C1) <= TOLERANCE
    assert flutter[0].frequency_hz == pytest.approx(np.sqrt(K) / (2 * np.pi), rel=1e-6)


def test_divergence_onset_is_exact_within_tolerance(searched):
    _, _, (_, _, onsets, _) = searched
    divergence = [c for c in onsets if c.kind == "divergence"]
    assert len(divergence) == 1 and divergence[0].onset
    assert abs(divergence[0].speed - np.sqrt(K0 / K1)) <= TOLERANCE


def test_search_agrees_with_the_full_grid(searched):
    """Same onsets as tracking every speed of the grid and refining every crossing."""
    matrix, speeds, (_, _, onsets, _) = searched
    grid = speeds
    roots = eigenvalues(matrix, grid)
    start = upper(roots[0])[0]
    tracked = track(matrix, grid, start[start.imag > 0]).roots
    full = flutter_crossings(matrix, grid, tracked, TOLERANCE) + divergence_crossings(matrix, grid, roots, TOLERANCE)
    for kind in ("flutter", "divergence"):
        fast = min(c.speed for c in onsets if c.kind == kind)
        slow = min(c.speed for c in full if c.kind == kind and c.onset)
        assert abs(fast - slow) <= TOLERANCE


def test_a_hump_inside_one_coarse_interval_is_found():
    # zeta(U) = c (U - 44)(U - 50), omega = 10 rad/s: unstable exactly from 44 to 50 m/s, inside the
    # coarse interval 40-60 m/s of a 2 m/s grid (every 10th speed), whose ends are both stable: no
    # sign change on the coarse grid. Truth: onset at 44 m/s, as the full sweep on the grid sees it.
    # Re(root) = -zeta omega is a quadratic in U: its curvature is known at both ends, and the
    # damping bound sends the search into the interval; a second, stable oscillator is counted too.
    c, omega = 1e-4, 10.0
    damping = [2 * omega * c * 44.0 * 50.0, -2 * omega * c * 94.0, 2 * omega * c]
    s = SecondOrderSystem(np.eye(2), 0, ["x", "y"])
    s.add(Power(0), stiffness=np.diag([omega**2, 625.0]), damping=np.diag([damping[0], 2.5]))
    s.add(Power(1), damping=np.diag([damping[1], 0.0]))
    s.add(Power(2), damping=np.diag([damping[2], 0.0]))
    matrix = s.state_matrix()
    speeds = np.linspace(0.0, 300.0, 151)  # 2 m/s: coarse grid 0, 20, 40, 60, ...
    roots0 = eigenvalues(matrix, np.array([0.0]))[0]
    start = upper(roots0)[0]
    start = start[start.imag > 0]
    grid, tracked, onsets, _ = first_onsets(matrix, speeds, start, None, TOLERANCE)
    assert 40.0 in grid and 60.0 in grid and not np.any((grid > 40.0) & (grid < 60.0))
    assert np.all(tracked.roots[[2, 3]].real < 0)  # stable at both ends of the coarse interval
    flutter = [c for c in onsets if c.kind == "flutter"]
    assert len(flutter) == 1 and abs(flutter[0].speed - 44.0) <= TOLERANCE
    assert flutter[0].frequency_hz == pytest.approx(omega / (2 * np.pi), rel=1e-6)  # zeta = 0 at the onset
    # the full sweep on the same grid sees the same onset
    full_tracked = track(matrix, speeds, start).roots
    full = [x for x in flutter_crossings(matrix, speeds, full_tracked, TOLERANCE) if x.onset]
    assert abs(min(x.speed for x in full) - flutter[0].speed) <= TOLERANCE


def test_a_defective_root_on_the_coarse_grid_leaves_the_search_working():
    # x'' + c(U) x' + k x = 0 with c(U) = 2 sqrt(k) (1 - U / 100): critically damped (a double,
    # defective root whose eigenvectors coincide) exactly at U = 0, a coarse speed, then lightly
    # damped, and unstable from U = 100 m/s (c < 0). LAPACK returns two parallel eigenvectors
    # there (condition 1e16): the slopes at that speed are meaningless, and the search must still
    # find the onset at 100 m/s.
    k = 400.0
    s = SecondOrderSystem(np.eye(1), 0, ["x"])
    s.add(Power(0), stiffness=np.array([[k]]), damping=np.array([[2 * np.sqrt(k)]]))
    s.add(Power(1), damping=np.array([[-2 * np.sqrt(k) / 100.0]]))
    matrix = s.state_matrix()
    speeds = np.linspace(0.0, 200.0, 101)
    roots0 = eigenvalues(matrix, np.array([1.0]))[0]  # start just off the double root
    start = upper(roots0)[0][:1]
    _, _, onsets, _ = first_onsets(matrix, speeds, start, None, TOLERANCE)
    flutter = [c for c in onsets if c.kind == "flutter"]
    assert len(flutter) == 1 and abs(flutter[0].speed - 100.0) <= TOLERANCE
