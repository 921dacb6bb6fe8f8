"""Inverse iteration: the eigenvalue nearest a shift, and None when the nearest is not clear-cut."""

import numpy as np
import pytest

from dpflutter.solve.inverse import left_eigenvector, nearest_eigenvalue


def matrix_with(eigenvalues: np.ndarray, seed: int = 0) -> np.ndarray:
    """A real non-normal matrix with the given (real or conjugate-pair) eigenvalues."""
    rng = np.random.default_rng(seed)
    blocks = np.zeros((eigenvalues.size, eigenvalues.size))
    i = 0
    for value in eigenvalues:
        if value.imag > 0:
            blocks[i : i + 2, i : i + 2] = [[value.real, value.imag], [-value.imag, value.real]]
            i += 2
        elif value.imag == 0:
            blocks[i, i] = value.real
            i += 1
    v = rng.standard_normal(blocks.shape) + 3 * np.eye(blocks.shape[0])
    return v @ blocks @ np.linalg.inv(v)


def test_finds_the_nearest_eigenvalue_and_its_vector():
    a = matrix_with(np.array([-1 + 20j, -1 - 20j, -3 + 50j, -3 - 50j, -7.0]))
    value, vector = nearest_eigenvalue(a, -0.5 + 21j)
    assert abs(value - (-1 + 20j)) < 1e-9
    assert np.linalg.norm(a @ vector - value * vector) < 1e-8 * np.linalg.norm(a)


def test_unclear_nearest_gives_none():
    """Shift halfway between two eigenvalues: the rate is 1, nothing converges."""
    a = matrix_with(np.array([-1 + 20j, -1 - 20j, -1 + 22j, -1 - 22j]))
    assert nearest_eigenvalue(a, -1 + 21j) is None


def test_a_shift_exactly_on_an_eigenvalue_still_gives_its_vectors():
    # a refined root is often an eigenvalue to the last bit: A - s I is then exactly singular (a
    # zero pivot, seen with scipy 1.17 on the P2006T's isolated whirl root); the pivot is perturbed
    # at the rounding level of A, as LAPACK's xLAEIN does, and the vectors come out exact
    a = np.array([[2.0, 1.0, 0.0], [0.0, 3.0, 0.0], [0.0, 0.0, 5.0]])
    value, right = nearest_eigenvalue(a, 3.0)
    assert value == pytest.approx(3.0, abs=1e-14)
    assert np.linalg.norm(a @ right - 3.0 * right) < 1e-14
    left = left_eigenvector(a, 3.0)
    assert np.linalg.norm(left.conj() @ a - 3.0 * left.conj()) < 1e-14



def test_left_vector_of_a_circular_mode():
    """A circular (whirl-like) mode: the rotation block [[0, -w], [w, 0]] has phi = (1, -i)/sqrt 2
    for s = i w, so phi^T phi = 0 exactly, and conj(phi) is the other root's vector, orthogonal to
    the wanted left one. The left iteration must start from phi itself (component 1 / phi^H psi,
    never zero) and find psi = phi (a normal block), s = i w."""
    from dpflutter.solve.inverse import nearest_eigenpair

    w = 3.0
    a = np.zeros((4, 4))
    a[:2, :2] = [[0.0, -w], [w, 0.0]]
    a[2, 2], a[3, 3] = -1.0, -2.0  # uncoupled: phi^T phi = 0 exactly (coupling would add to it)
    value, right, left = nearest_eigenpair(a, 1.02j * w)
    # the iteration stops on the eigenvalue (1e-12 relative), whose error is second order in the
    # vector's: residuals of unit vectors to 1e-6 of ||A|| are converged; a wrong vector gives O(1)
    assert abs(value - 1j * w) < 1e-10
    assert np.linalg.norm(a @ right - value * right) < 1e-6 * w
    assert np.linalg.norm(left.conj() @ a - value * left.conj()) < 1e-6 * w


def test_left_vector_of_a_whirl_crossing_from_the_shared_lu():
    """Regression (a 4000-point span-position sweep, the Ctrl-C test): at 10.72 % of the span the
    whirl crossing's vector is near-circular, and a left iteration started from conj(phi) divided
    by mu = 0 exactly (seen with one OpenBLAS thread, the study's setting; the rounding of other
    thread counts can hide it). The search must run without a floating-point warning, and the
    shared-LU left vector equal one from an inverse iteration of its own on A^H (|cos| = 1 to 1e-10)."""
    import warnings

    import dpflutter
    from dpflutter.analysis.basis import prepare
    from dpflutter.solve.threads import one_blas_thread
    from dpflutter.solve.inverse import left_eigenvector, nearest_eigenpair
    from dpflutter.studies.paths import with_values

    data = dpflutter.load_model("examples/p2006t.yaml").model_dump(mode="json")
    model = with_values(data, {"propellers[0].span_position": 0.10720180045011253})
    with warnings.catch_warnings(), one_blas_thread():
        warnings.simplefilter("error", RuntimeWarning)
        problem, _, result = prepare(model, "coupled")  # the study's path: basis chosen, fast search
        crossing = result.flutter
        a = problem.matrix.at(crossing.speed)
        shift = complex(np.vdot(crossing.vector, a @ crossing.vector))
        value, right, left = nearest_eigenpair(a, shift)
    own = left_eigenvector(a, shift)
    assert abs(abs(np.vdot(left, own)) - 1.0) < 1e-10
    assert np.linalg.norm(left.conj() @ a - value * left.conj()) < 1e-8 * np.linalg.norm(a)
