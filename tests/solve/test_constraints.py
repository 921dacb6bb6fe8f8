"""Selection-like bases of constraint null spaces, and putting one basis in another's selection.

Truth: the defining properties (C Z = 0, Z[kept] = I, full column rank; W^T G = 0) and the
span: two bases of one null space differ by a regular m x m matrix.
"""

import numpy as np
import pytest

from dpflutter.solve.constraints import constraint_basis


def _tied(seed: int):
    """Constraints with exactly tied columns (two identical copies of each column), as a regular
    mesh makes them; c and g differ (non-symmetric reactions)."""
    rng = np.random.default_rng(seed)
    half_c, half_g = rng.standard_normal((3, 4)), rng.standard_normal((3, 4))
    return np.hstack([half_c, half_c]), np.hstack([half_g, half_g]).T


@pytest.mark.parametrize("seed", [0, 1])
def test_reselected_puts_a_basis_in_another_selection(seed):
    c, g = _tied(seed)
    a = constraint_basis(c, g)
    b = constraint_basis(c[:, ::-1], g[::-1])  # the columns reversed: ties fall on the other copy
    last = c.shape[1] - 1  # b in c's column order: rows back, and columns so that kept ascends
    other = type(a)(b.right[::-1, ::-1], b.left[::-1, ::-1], np.sort(last - b.kept), np.sort(last - b.left_kept))
    assert not a.same_selection(other)
    u, t = a.reselected(other)
    z, w = a.right @ t, a.left @ u
    np.testing.assert_allclose(z[other.kept], np.eye(z.shape[1]), atol=1e-12)
    np.testing.assert_allclose(w[other.left_kept], np.eye(w.shape[1]), atol=1e-12)
    np.testing.assert_allclose(c @ z, 0.0, atol=1e-12)
    np.testing.assert_allclose(g.T @ w, 0.0, atol=1e-12)
    np.testing.assert_allclose(z, other.right, atol=1e-12)  # the selection basis is unique
    np.testing.assert_allclose(w, other.left, atol=1e-12)
    assert a.same_selection(a) and np.allclose(a.reselected(a)[1], np.eye(z.shape[1]))


def test_reselected_refuses_another_rank():
    c, g = _tied(0)
    a = constraint_basis(c, g)
    smaller = constraint_basis(c[:2], g[:, :2])
    with pytest.raises(np.linalg.LinAlgError):
        a.reselected(smaller)


@pytest.mark.parametrize("shape", [(3, 8), (30, 60), (12, 5), (6, 6)])
def test_pivoted_qr_is_scipys_to_the_bit(shape):
    """The direct LAPACK call gives scipy.linalg.qr's R and pivots exactly: the kept coordinates are
    chosen at ties of the pivoting, so another rounding could choose other ones."""
    import scipy.linalg

    from dpflutter.solve.constraints import _upper_solve, pivoted_qr

    rng = np.random.default_rng(sum(shape))
    c = rng.standard_normal(shape)
    c[:, 1::2] = c[:, ::2][:, : c[:, 1::2].shape[1]]  # tied columns, as a regular mesh makes them
    _, r_ref, perm_ref = scipy.linalg.qr(c, mode="economic", pivoting=True)
    r, perm = pivoted_qr(c)
    np.testing.assert_array_equal(r, r_ref)
    np.testing.assert_array_equal(perm, perm_ref)
    k = min(shape) // 2  # a regular leading triangle (the tied columns follow the pivots)
    b = rng.standard_normal((k, 3))
    np.testing.assert_array_equal(_upper_solve(r[:k, :k], b), scipy.linalg.solve_triangular(r[:k, :k], b))


def test_upper_solve_refuses_a_singular_factor():
    from dpflutter.solve.constraints import _upper_solve

    with pytest.raises(np.linalg.LinAlgError):
        _upper_solve(np.array([[1.0, 2.0], [0.0, 0.0]]), np.ones((2, 1)))
