"""dA for a change of a second-order system's matrices, exact in the inverse mass.

Truth: central differences of the state matrix itself, A(S + t dS) for t = +-h, whose error is
O(h^2) (h = 1e-4 here: about 1e-8 of the derivative for these O(1) systems), against the O(h)
error of a forward difference of whole state matrices, which carries the curvature of M^-1.
"""

import numpy as np
import pytest

from dpflutter.solve.parametric import Power, SecondOrderSystem

from random_systems import random_system


def _change(system: SecondOrderSystem, seed: int) -> SecondOrderSystem:
    """A change dS of every matrix of ``system`` (mass included), on the same terms."""
    rng = np.random.default_rng(seed)
    n, m = system.n, system.n_lag
    change = SecondOrderSystem(rng.standard_normal((n, n)), m, system.labels)
    shapes = {"stiffness": (n, n), "damping": (n, n), "lag_coupling": (n, m), "lag_from_q": (m, n),
              "lag_from_rate": (m, n), "lag_decay": (m, m)}
    for term in system.terms:
        change.add(term.coefficient, **{name: rng.standard_normal(shapes[name])
                                        for name in shapes if getattr(term, name) is not None})
    change.add(Power(3), stiffness=rng.standard_normal((n, n)))  # a coefficient the system lacks
    return change


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_state_derivative_matches_central_differences(seed):
    system, h = random_system(seed=seed), 1e-4
    change = _change(system, seed + 10)
    speeds = np.array([0.0, 0.7, 2.5])
    plus = system.plus(change.scaled(h)).state_matrix().at(speeds)
    minus = system.plus(change.scaled(-h)).state_matrix().at(speeds)
    central = (plus - minus) / (2 * h)
    derivative = system.state_derivative(change).at(speeds)
    assert np.linalg.norm(derivative - central) <= 1e-6 * np.linalg.norm(central)
    # the forward difference of whole state matrices is off by O(h) |A''|: 1e4 x more here
    forward = (plus - system.state_matrix().at(speeds)) / h
    assert np.linalg.norm(forward - central) > 100 * np.linalg.norm(derivative - central)


def test_state_derivative_has_no_identity_block_and_is_linear():
    system = random_system()
    change = _change(system, 5)
    n = system.n
    derivative = system.state_derivative(change)
    assert derivative.second_order is None  # a derivative, not a state matrix
    np.testing.assert_array_equal(derivative.at(1.3)[:n], 0.0)  # d[0, I, 0] = 0
    twice = system.state_derivative(change.scaled(2.0)).at(1.3)
    np.testing.assert_allclose(twice, 2 * derivative.at(1.3), rtol=1e-13, atol=1e-13)


def test_minus_is_the_difference_of_every_matrix():
    a, b = random_system(seed=3), random_system(seed=4)
    d = a.minus(b)
    np.testing.assert_array_equal(d.mass, a.mass - b.mass)
    for name in ("stiffness", "damping", "lag_coupling", "lag_from_q", "lag_from_rate", "lag_decay"):
        for u in (0.0, 1.7):
            np.testing.assert_allclose(d.matrix(name, u), a.matrix(name, u) - b.matrix(name, u), rtol=1e-14, atol=1e-12)
