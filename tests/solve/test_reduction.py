"""Reduced basis: exactness with a complete basis, and measured truncation error on P2006T."""

from pathlib import Path

import numpy as np
import pytest

import dpflutter
from dpflutter.analysis import Problem, search, solve
from dpflutter.solve.parametric import Power, SecondOrderSystem
from dpflutter.solve.reduction import lag_basis, modal_reduction, on_lag_basis
from random_systems import random_system

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "p2006t.yaml"


def test_complete_basis_keeps_every_eigenvalue():
    """With an invertible square basis the reduced state matrix is similar to the full one."""
    full = random_system()
    basis = np.random.default_rng(1).standard_normal((full.n, full.n))
    reduced = modal_reduction(full, basis, full.n)
    for u in (0.0, 3.0, 10.0):
        a = np.linalg.eigvals(full.state_matrix().at(u))
        b = np.linalg.eigvals(reduced.state_matrix().at(u))
        distance = np.abs(a[:, None] - b[None, :])
        assert distance.min(axis=0).max() <= 1e-8 * np.abs(a).max()
        assert distance.min(axis=1).max() <= 1e-8 * np.abs(a).max()


def test_reduced_dimension_and_labels():
    reduced = modal_reduction(random_system(), np.eye(5), 2)
    assert reduced.n == 2 and reduced.n_lag == 3 and reduced.labels == ["mode1", "mode2"]
    assert reduced.state_matrix().size == 2 * 2 + 3


def test_basis_size_is_checked():
    with pytest.raises(ValueError):
        modal_reduction(random_system(), np.eye(5), 6)


@pytest.fixture(scope="module")
def p2006t():
    model = dpflutter.load_model(EXAMPLE)
    return model, solve(Problem(model, "coupled")).summary()


@pytest.mark.parametrize("modes", [10, 16])
def test_p2006t_truncation_error_is_bounded(p2006t, modes):
    """Measured errors (docs/performance.md): 10 modes 0.007 m/s flutter, 0.000 m/s divergence.

    Bound 0.05 m/s = five speed tolerances: room for round-off on another BLAS while a wrong
    projection (wrong side, wrong blocks) or a basis of 6 modes (0.16 m/s) fails it.
    """
    model, full = p2006t
    reduced_model = model.model_copy(update={"analysis": model.analysis.model_copy(update={"reduced_modes": modes})})
    problem = Problem(reduced_model, "coupled")
    assert problem.matrix.size == 2 * modes + 20
    reduced = search(problem).summary()
    for key in ("flutter_speed", "divergence_speed"):
        assert abs(reduced[key] - full[key]) <= 0.05, key
    assert reduced["flutter_mode"] == full["flutter_mode"]


def lag_rich_system(seed: int = 3, n: int = 4, lags_per_pole: int = 7, poles=(0.3, 1.1)) -> SecondOrderSystem:
    """Lag vectors bigger than the motion that drives them (the doublet lattice's on a reduced
    basis): per pole z_l' = R q' + P q U - pole U z_l, R, P of rank 2 < lags_per_pole."""
    rng = np.random.default_rng(seed)
    m = lags_per_pole * len(poles)
    a = rng.standard_normal((n, n))
    s = SecondOrderSystem(a @ a.T + n * np.eye(n), m, [f"q{i}" for i in range(n)])
    rate = np.vstack([rng.standard_normal((lags_per_pole, 2)) @ rng.standard_normal((2, n)) for _ in poles])
    disp = np.vstack([rng.standard_normal((lags_per_pole, 1)) @ rng.standard_normal((1, n)) for _ in poles])
    s.add(Power(0), stiffness=10 * np.eye(n) + rng.standard_normal((n, n)), lag_from_rate=rate)
    s.add(Power(1), damping=rng.standard_normal((n, n)), lag_from_q=disp, lag_decay=-np.diag(np.repeat(poles, lags_per_pole)))
    s.add(Power(2), stiffness=0.1 * rng.standard_normal((n, n)), lag_coupling=rng.standard_normal((n, m)))
    return s


def test_undriven_lag_states_are_dropped_exactly():
    """Block-triangular invariant: the compressed system's eigenvalues plus the dropped lag roots
    -pole U (7 - 3 of each pole: its inputs have rank 3) are the full system's, and an
    eigenvector of the compressed system, its lag part expanded, is one of the full system
    (1e-9 of ||A||: rounding of two eigen-solves of a 22-state matrix)."""
    full = lag_rich_system()
    basis = lag_basis(full)
    assert basis.shape == (14, 6)
    np.testing.assert_allclose(basis.T @ basis, np.eye(6), atol=1e-12)
    small = on_lag_basis(full, basis)
    assert small.n_lag == 6 and np.array_equal(small.lag_expansion, basis)
    for u in (0.5, 7.0, 40.0):
        a, b = full.state_matrix().at(u), small.state_matrix().at(u)
        scale = np.linalg.norm(a, 2)
        values, vectors = np.linalg.eig(b)
        expected = np.sort_complex(np.linalg.eigvals(a))
        got = np.sort_complex(np.concatenate([values, np.repeat(-np.array([0.3, 1.1]) * u, 4)]))
        assert np.abs(got - expected).max() <= 1e-9 * scale
        n = full.n
        lifted = np.vstack([vectors[: 2 * n], basis @ vectors[2 * n :]])
        residual = np.linalg.norm(a @ lifted - lifted * values, axis=0) / np.linalg.norm(lifted, axis=0)
        assert residual.max() <= 1e-9 * scale


def test_lag_states_that_might_grow_or_couple_are_all_kept():
    """A lag decay that is positive somewhere (its dropped roots would grow), couples lag states,
    or has a coefficient that is not a power of U (its sign unknown) keeps every lag state."""
    for change in ("growing", "coupled", "coefficient"):
        system = lag_rich_system()
        term = next(t for t in system.terms if t.lag_decay is not None)
        if change == "growing":
            term.lag_decay = term.lag_decay.copy()
            term.lag_decay[0, 0] = 0.2
        elif change == "coupled":
            term.lag_decay = term.lag_decay.copy()
            term.lag_decay[0, 1] = 1e-3
        else:
            class Offset:
                def __call__(self, u):
                    return np.asarray(u, dtype=float) - 1.0
            term.coefficient = Offset()
        assert lag_basis(system) is None, change


def test_fully_driven_lag_states_are_kept():
    """Strip theory's lag states on 14 modes: 20 of them, driven by 2 x 14 inputs; nothing dropped."""
    model = dpflutter.load_model(EXAMPLE)
    problem = Problem(model.model_copy(update={"analysis": model.analysis.model_copy(update={"reduced_modes": 14})}), "coupled")
    assert problem.lag_basis is None and problem.solver_system.n_lag == 20
