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
