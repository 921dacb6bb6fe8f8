"""Exact elimination of linear constraints with non-symmetric reactions (Petrov-Galerkin bases).

A system K q + G lambda = F with constraints C q = 0 (lambda: the constraint reactions) is, for
any bases Z of null(C) and W of null(G^T) (C Z = 0, W^T G = 0, both full column rank),

    q = Z r,    W^T K Z r = W^T F,

exactly: W^T removes the reactions, Z keeps the constraints. When G = C^T (a variational
system) one may take W = Z; otherwise the two differ. Z is built "selection-like": r is a subset
of q (Z has an identity on those rows), so the reduced coordinates keep their names. Nothing
here knows about wings.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
import scipy.linalg


@dataclass(frozen=True)
class ConstraintBasis:
    """right Z (n, m) with q = Z r; left W (n, m) with W^T G = 0; kept: the indices of q that are r
    (Z[kept] = I); left_kept: the rows where W is the identity (W[left_kept] = I)."""

    right: np.ndarray
    left: np.ndarray
    kept: np.ndarray
    left_kept: np.ndarray

    def same_selection(self, other: "ConstraintBasis") -> bool:
        """Whether ``other`` keeps the same coordinates and equations."""
        return np.array_equal(self.kept, other.kept) and np.array_equal(self.left_kept, other.left_kept)

    def reselected(self, other: "ConstraintBasis") -> tuple[np.ndarray, np.ndarray]:
        """(U, T), both (m, m), that put these bases in ``other``'s selection: Z T and W U are the
        bases of the same null spaces with (Z T)[other.kept] = I and (W U)[other.left_kept] = I,
        T = Z[other.kept]^-1 and U = W[other.left_kept]^-1 (a system W^T X Z becomes U^T W^T X Z T).

        The selection is a choice of the pivoted QR, whose ties (equal column norms, common in a
        regular mesh) may fall otherwise for a slightly changed matrix; the null spaces then move
        smoothly and only this choice jumps. Raises numpy.linalg.LinAlgError when ``other``'s
        selection is singular here (ranks differ: no common coordinates).
        """
        if self.right.shape != other.right.shape or self.left.shape != other.left.shape:
            raise np.linalg.LinAlgError("the constraints have another rank or size")
        return np.linalg.inv(self.left[other.left_kept]), np.linalg.inv(self.right[other.kept])


def selection_null_space(c: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Basis Z (n, n - rank) of null(c) with Z[kept] = I, and ``kept``.

    QR with column pivoting, c P = Q [R11 R12], chooses the best-conditioned set of dependent
    columns (R11 square, regular); the others are kept: q_dependent = -R11^-1 R12 q_kept.
    """
    n = c.shape[1]
    r, perm = pivoted_qr(c)
    diag = np.abs(np.diag(r))
    rank = int(np.sum(diag > max(c.shape) * np.finfo(float).eps * diag.max())) if diag.size else 0
    dependent, kept = perm[:rank], np.sort(perm[rank:])
    z = np.zeros((n, n - rank))
    z[kept, np.arange(kept.size)] = 1.0
    r11 = r[:rank, :rank]
    # R[:, j] belongs to column perm[j]; take R12's columns in the order of ``kept``
    position = np.empty(n, dtype=int)
    position[perm] = np.arange(n)
    r12 = r[:rank, position[kept]]
    z[dependent] = -_upper_solve(r11, r12)
    return z, kept


def pivoted_qr(c: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """R (min(k, n), n) and the permutation ``perm`` of c P = Q R (c: (k, n)), by LAPACK's
    column-pivoted QR (geqp3) with its optimal workspace: what ``scipy.linalg.qr(c,
    mode="economic", pivoting=True)`` returns (the same routine and workspace, so the same bits:
    the pivots' ties must break alike), without its argument checks, which cost 3 x the
    factorisation of a 30 x 60 wing constraint matrix (0.09 ms against 0.03 ms, measured)."""
    geqp3 = _lapack("geqp3", c.dtype.char)
    lwork = int(geqp3(c, lwork=-1)[-2][0].real)
    qr, jpvt, _tau, _work, info = geqp3(c, lwork=lwork)
    if info < 0:
        raise ValueError(f"illegal value in argument {-info} of LAPACK geqp3")
    return np.triu(qr[: min(c.shape)]), jpvt - 1


def _upper_solve(r: np.ndarray, b: np.ndarray) -> np.ndarray:
    """R^-1 B for an upper triangular R (LAPACK trtrs, as ``scipy.linalg.solve_triangular``)."""
    x, info = _lapack("trtrs", r.dtype.char)(r, b, lower=0)
    if info > 0:
        raise np.linalg.LinAlgError(f"singular triangular factor: zero on diagonal {info}")
    if info < 0:
        raise ValueError(f"illegal value in argument {-info} of LAPACK trtrs")
    return x


@functools.lru_cache(maxsize=None)
def _lapack(name: str, dtype: str):
    """The LAPACK routine ``name`` for arrays of type ``dtype`` (scipy.linalg.get_lapack_funcs,
    whose lookup costs 15 us: found once)."""
    return scipy.linalg.get_lapack_funcs((name,), dtype=np.dtype(dtype))[0]


def constraint_basis(c: np.ndarray, g: np.ndarray) -> ConstraintBasis:
    """Bases for eliminating C q = 0 with reactions G lambda (module docstring). c: (k, n), g: (n, k)."""
    right, kept = selection_null_space(c)
    left, left_kept = selection_null_space(g.T)
    if left.shape[1] != right.shape[1]:
        raise ValueError(f"constraints and reactions have different ranks ({c.shape[1] - right.shape[1]} and "
                         f"{c.shape[1] - left.shape[1]})")
    return ConstraintBasis(right, left, kept, left_kept)
