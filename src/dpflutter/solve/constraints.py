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
    _, r, perm = scipy.linalg.qr(c, mode="economic", pivoting=True)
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
    z[dependent] = -scipy.linalg.solve_triangular(r11, r12)
    return z, kept


def constraint_basis(c: np.ndarray, g: np.ndarray) -> ConstraintBasis:
    """Bases for eliminating C q = 0 with reactions G lambda (module docstring). c: (k, n), g: (n, k)."""
    right, kept = selection_null_space(c)
    left, left_kept = selection_null_space(g.T)
    if left.shape[1] != right.shape[1]:
        raise ValueError(f"constraints and reactions have different ranks ({c.shape[1] - right.shape[1]} and "
                         f"{c.shape[1] - left.shape[1]})")
    return ConstraintBasis(right, left, kept, left_kept)
