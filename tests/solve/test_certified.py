"""The certified onset search against exact onsets of systems built to have them.

Truths in closed form: uncoupled DOFs with unit masses, so every root is known; LAPACK's error
bound against roots whose real part is exactly zero.
"""

import numpy as np
import pytest

from dpflutter.solve.certified import CertifiedSearch, snapshots
from dpflutter.solve.parametric import Power, SecondOrderSystem, dissipative_at_rest
from dpflutter.solve.rounding import rounding_errors

TOLERANCE = 0.01  # m/s


def static_pair(k0: tuple[float, float], k1: float = 0.037, damping: float = 30.0) -> SecondOrderSystem:
    """Two static DOFs y'' + d y' + (k0_i - k1 U^2) y = 0: a real root crosses zero at sqrt(k0_i / k1)."""
    s = SecondOrderSystem(np.eye(2), 0, ["a", "b"])
    s.add(Power(0), stiffness=np.diag(k0), damping=damping * np.eye(2))
    s.add(Power(2), stiffness=-k1 * np.eye(2))
    return s


def test_two_real_roots_crossing_zero_inside_one_interval_are_both_counted():
    # det A keeps its sign when two real roots cross zero between two speeds: the count does not.
    # Truth: divergence at sqrt(900 / 0.037) = 155.96 m/s, the second at 156.52 m/s, both inside
    # the coarse interval 150-160 m/s.
    k1 = 0.037
    matrix = static_pair((900.0, 906.5), k1).state_matrix()
    grid = np.arange(0.0, 310.0, 10.0)
    found = CertifiedSearch(matrix, grid, TOLERANCE).run()
    assert found.flutter is None
    assert abs(found.divergence.speed - np.sqrt(900.0 / k1)) <= TOLERANCE
    assert np.sign(np.linalg.det(matrix.at(150.0))) == np.sign(np.linalg.det(matrix.at(160.0)))


def test_a_root_crossing_below_the_located_one_comes_first():
    # y'' + d y' + k(U) y = 0 on two DOFs, each with a real root crossing zero exactly where its k
    # does: k_a = -3 (U - 46) rises straight through 46 m/s (its secant over 40-60 m/s crosses
    # first, and it is the root located), k_b = 0.3 (U - 44)(U - 76) levels off (slope 0 at 60 m/s,
    # so it is not located) yet crosses at 44 m/s. The bounds cannot clear b below 46 m/s, and the
    # interval below is searched in turn: divergence at 44 m/s, not 46.
    s = SecondOrderSystem(np.eye(2), 0, ["a", "b"])
    s.add(Power(0), stiffness=np.diag([3.0 * 46.0, 0.3 * 44.0 * 76.0]), damping=30.0 * np.eye(2))
    s.add(Power(1), stiffness=np.diag([-3.0, -0.3 * 120.0]))
    s.add(Power(2), stiffness=np.diag([0.0, 0.3]))
    found = CertifiedSearch(s.state_matrix(), np.arange(0.0, 201.0, 20.0), TOLERANCE).run()
    assert abs(found.divergence.speed - 44.0) <= TOLERANCE
    assert found.flutter is None


def test_a_hump_between_evaluated_speeds_is_bounded_and_found():
    # zeta(U) = c (U - 44)(U - 45), omega = 10 rad/s: unstable only from 44 to 45 m/s, inside the
    # interval 40-60 m/s whose ends are both stable. The damping's curvature, known exactly
    # at both ends) makes the bound reach zero there, and the search finds the onset at 44 m/s.
    c, omega = 1e-3, 10.0
    s = SecondOrderSystem(np.eye(1), 0, ["x"])
    s.add(Power(0), stiffness=np.array([[omega**2]]), damping=np.array([[2 * omega * c * 44.0 * 45.0]]))
    s.add(Power(1), damping=np.array([[-2 * omega * c * 89.0]]))
    s.add(Power(2), damping=np.array([[2 * omega * c]]))
    found = CertifiedSearch(s.state_matrix(), np.arange(0.0, 201.0, 20.0), TOLERANCE).run()
    assert abs(found.flutter.speed - 44.0) <= TOLERANCE
    assert found.flutter.frequency_hz == pytest.approx(omega / (2 * np.pi), rel=1e-6)


def test_a_pair_that_meets_the_real_axis_and_diverges_inside_one_interval_is_found():
    # x'' + 2 x' + q (U - 45)(U - 47) x = 0, q = 0.1: roots -1 +- sqrt(1 - k(U)). A stable complex
    # pair at 40 and 60 m/s (Re s = -1 at both ends, slope 0), real from 44.8 to 47.2 m/s, and one
    # real root positive from 45 to 47 m/s (k < 0): divergence at 45 m/s. Im s has a square-root
    # branch where the pair meets the axis; (Im s)^2 = k - 1 is a parabola and is bounded exactly.
    q = 0.1
    s = SecondOrderSystem(np.eye(1), 0, ["x"])
    s.add(Power(0), stiffness=np.array([[q * 45.0 * 47.0]]), damping=np.array([[2.0]]))
    s.add(Power(1), stiffness=np.array([[-q * 92.0]]))
    s.add(Power(2), stiffness=np.array([[q]]))
    search = CertifiedSearch(s.state_matrix(), np.arange(0.0, 201.0, 20.0), TOLERANCE)
    assert abs(search.first("divergence").speed - 45.0) <= TOLERANCE  # the divergence search alone
    found = search.run()
    assert found.flutter is None
    assert abs(found.divergence.speed - 45.0) <= TOLERANCE


def test_a_pair_that_diverges_below_the_located_root_comes_first():
    # The pair of the test above (divergence at 45 m/s, complex and stable at 40 and 60 m/s) beside
    # a real root rising straight through 50 m/s (k = -3 (U - 50), damping 30): only the real root
    # grows at 60 m/s and is located; the pair's damping bound below 50 m/s is -1, but it may meet
    # the real axis there and part into m +- sqrt(-(Im s)^2): its bound plus sqrt(-q_min) does not
    # clear it, and the interval below is searched: divergence at 45 m/s, not 50.
    q = 0.1
    s = SecondOrderSystem(np.eye(2), 0, ["x", "y"])
    s.add(Power(0), stiffness=np.diag([q * 45.0 * 47.0, 3.0 * 50.0]), damping=np.diag([2.0, 30.0]))
    s.add(Power(1), stiffness=np.diag([-q * 92.0, -3.0]))
    s.add(Power(2), stiffness=np.diag([q, 0.0]))
    found = CertifiedSearch(s.state_matrix(), np.arange(0.0, 201.0, 20.0), TOLERANCE).run()
    assert abs(found.divergence.speed - 45.0) <= TOLERANCE


def test_a_root_above_the_frequency_limit_is_outside_the_model():
    # x'' + (c0 - c1 U) x' + k x = 0 at 100 rad/s flutters at 100 m/s; with a limit of 50 rad/s it
    # is not an onset, and its growth is reported as outside the model.
    s = SecondOrderSystem(np.eye(1), 0, ["x"])
    s.add(Power(0), stiffness=np.array([[1e4]]), damping=np.array([[2.0]]))
    s.add(Power(1), damping=np.array([[-0.02]]))
    grid = np.arange(0.0, 201.0, 10.0)
    assert abs(CertifiedSearch(s.state_matrix(), grid, TOLERANCE).run().flutter.speed - 100.0) <= TOLERANCE
    limited = CertifiedSearch(s.state_matrix(), grid, TOLERANCE, limit=50.0).run()
    assert limited.flutter is None and limited.outside is not None and 100.0 < limited.outside.speed <= 110.0


def test_rounding_error_bound_covers_roots_whose_damping_is_exactly_zero():
    # An undamped oscillator chain with one stiff stand-in DOF (1e12): every root is exactly
    # imaginary, so the computed Re s is all error; LAPACK's bound must cover it, and must stay
    # small for the low roots whatever the stand-in (not eps ||A||, which the stand-in dominates).
    n = 6
    k = np.diag(np.r_[np.linspace(10.0, 400.0, n - 1), 1e12])
    k[0, 1] = k[1, 0] = -3.0
    s = SecondOrderSystem(np.eye(n), 0, [str(i) for i in range(n)])
    s.add(Power(0), stiffness=k)
    a = s.state_matrix().at(0.0)
    values, right = np.linalg.eig(a)
    errors = rounding_errors(a, right, np.linalg.inv(right))
    assert np.all(np.abs(values.real) <= errors)
    low = np.abs(values) < 30.0
    assert np.all(errors[low] < 1e-9 * np.linalg.norm(a))


def test_growth_at_rest_is_removed_in_the_eigenbasis_and_nothing_else_changes():
    # A non-symmetric mass couples two nearly coincident modes into a growing pair with damping;
    # the change puts that pair on the imaginary axis and leaves the other roots exactly.
    m = np.array([[1.0, 0.2, 0.0], [-0.2, 1.0, 0.0], [0.0, 0.0, 1.0]])
    s = SecondOrderSystem(m, 0, ["a", "b", "c"])
    s.add(Power(0), stiffness=np.diag([100.0, 100.5, 400.0]), damping=np.diag([0.5, 0.0, 0.3]))
    a = s.state_matrix().at(0.0)
    before = np.linalg.eigvals(a)
    assert before.real.max() > 1e-6  # it grows as built
    after = np.linalg.eigvals(a + dissipative_at_rest(a))
    errors = snapshots(s.state_matrix().dissipative_at_rest(), np.array([0.0]))[0].errors
    assert after.real.max() <= errors.max()
    kept = before[before.real < 0]
    assert np.min(np.abs(kept[:, None] - after[None, :]), axis=1).max() < 1e-10
    symmetric = SecondOrderSystem(np.eye(2), 0, ["a", "b"])
    symmetric.add(Power(0), stiffness=np.diag([100.0, 100.5]), damping=np.diag([0.5, 0.2]))
    assert not dissipative_at_rest(symmetric.state_matrix().at(0.0)).any()


def test_balancing_is_scipys():
    # the direct xGEBAL call and its transformation are scipy.linalg.matrix_balance's, bit for bit,
    # on matrices with zero rows and columns (permutations) and entries spanning 14 decades (scaling)
    import scipy.linalg

    from dpflutter.solve.rounding import _balance

    rng = np.random.default_rng(3)
    for n in (3, 8, 30, 61):
        a = rng.standard_normal((n, n)) * np.exp(rng.uniform(-16, 16, n))[:, None]
        a[rng.random((n, n)) < 0.6] = 0.0
        expected, transform = scipy.linalg.matrix_balance(a, permute=True, scale=True)
        got, order, scale = _balance(a)
        mine = np.zeros((n, n))
        mine[order, np.arange(n)] = scale
        assert np.array_equal(got, expected) and np.array_equal(mine, transform)


def test_growth_at_rest_is_found_beside_states_that_nothing_depends_on():
    # A(0) = [[S, 0], [W, 0]]: a growing pair of S (Re 0.05) beside two states with zero columns (lag
    # states at rest). The correction removes the pair's growth and leaves the zero roots and W alone.
    s = np.array([[0.05, 10.0], [-10.0, 0.05]])
    a = np.zeros((4, 4))
    a[:2, :2] = s
    a[2:, :2] = [[1.0, 0.5], [0.0, 2.0]]
    corrected = a + dissipative_at_rest(a)
    values = np.linalg.eigvals(corrected)
    assert np.max(values.real) <= 1e-12
    assert np.allclose(np.sort(np.abs(values)), [0.0, 0.0, 10.0, 10.0], atol=1e-12)
    assert np.array_equal(corrected[2:], a[2:])


def test_growth_is_certain_only_when_the_whole_cluster_of_error_disks_grows():
    from dpflutter.solve.rounding import growth_margins

    # a lone root: its own margin; two overlapping disks: the least of both; a chain spreads
    values = np.array([5.0 + 0j, 10.0, 10.5, 11.2, -3.0])
    errors = np.array([1.0, 0.3, 0.3, 0.5, 0.1])
    margins = growth_margins(values, errors)
    assert margins[0] == 4.0 and margins[4] == -3.1
    assert np.allclose(margins[1:4], 9.7)  # 10 +- 0.3 touches 10.5 +- 0.3, which touches 11.2 +- 0.5
    errors[2] = 12.0  # one disk reaching into Re s < 0 makes the whole chain uncertain, 5 included
    assert np.all(growth_margins(values, errors)[:4] < 0)
