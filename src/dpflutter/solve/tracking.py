"""Eigenvalue sweep over a parameter and mode tracking by continuation.

Roots are followed from speed to speed by a predictor (linear extrapolation of each root from
its last two values) and an optimal assignment (Hungarian algorithm) of predicted to computed
roots. Where an assignment is ambiguous (a root's prediction is about as close to another root
as to its own), the step is halved and the roots at the midpoint computed, recursively: the
prediction error falls with the square of the step, so crossings and near-coalescences resolve.
Only eigenvalues are needed (no eigenvectors), so the batched LAPACK eigenvalue solve is the
whole cost. Nothing here knows about wings.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import linear_sum_assignment

from dpflutter.solve.parametric import ParametricMatrix

#: Largest number of step halvings when an assignment is ambiguous, and the most extra
#: eigenvalue solves one grid step may spend on them (a true double root stays ambiguous).
MAX_REFINEMENT = 8
STEP_BUDGET = 24
#: The most extra solves a whole track may spend, as a share of its grid size (plus one step's
#: budget): near-degenerate roots (identical propellers) stay ambiguous however small the step,
#: and without this cap they multiply the cost of a sweep (38x the floor with 16 propellers).
TRACK_BUDGET_SHARE = 0.25
#: An assignment is ambiguous when the distance to the chosen root exceeds this share of the
#: distance to the nearest other root.
AMBIGUITY = 0.4
#: Speeds per batched eigenvalue call (bounds memory: chunk x N^2 complex numbers).
CHUNK = 64


def eigenvalues(matrix: ParametricMatrix, speeds: np.ndarray) -> np.ndarray:
    """All eigenvalues (s, N) of the state matrix at ``speeds``, batched LAPACK calls."""
    speeds = np.atleast_1d(np.asarray(speeds, dtype=float))
    out = np.empty((speeds.size, matrix.size), dtype=complex)
    for start in range(0, speeds.size, CHUNK):
        part = slice(start, start + CHUNK)
        out[part] = np.linalg.eigvals(matrix.at(speeds[part]))
    return out


def upper_half(roots: np.ndarray) -> np.ndarray:
    """Roots with Im >= 0: one of each conjugate pair, and the real roots."""
    scale = np.maximum(np.abs(roots), 1.0)
    return roots[roots.imag >= -1e-9 * scale]


def _assign(predicted: np.ndarray, candidates: np.ndarray) -> tuple[np.ndarray, bool]:
    """Indices into ``candidates`` for each predicted root, and whether the match is clear."""
    distance = np.abs(predicted[:, None] - candidates[None, :])
    rows, cols = linear_sum_assignment(distance**2)
    chosen = distance[rows, cols]
    others = distance.copy()
    others[rows, cols] = np.inf
    nearest_other = others.min(axis=1) if candidates.size > 1 else np.full(predicted.size, np.inf)
    clear = bool(np.all(chosen <= AMBIGUITY * nearest_other + 1e-12))
    return cols[np.argsort(rows)], clear


def step(
    matrix: ParametricMatrix,
    u0: float,
    u1: float,
    roots0: np.ndarray,
    slope: np.ndarray,
    candidates1: np.ndarray,
    depth: int,
    budget: list[int],
) -> tuple[np.ndarray, np.ndarray]:
    """Roots at u1 continued from u0; returns (roots at u1, slope d(root)/dU at u1).

    roots0: the roots at u0 and slope their predicted d(root)/dU (1/s per m/s); candidates1: the
    upper-half eigenvalues at u1. Ambiguous assignments halve the step (``depth`` levels so far,
    ``budget[0]`` extra eigenvalue solves left, decremented in place).
    """
    predicted = roots0 + slope * (u1 - u0)
    cols, clear = _assign(predicted, candidates1)
    if not clear and depth < MAX_REFINEMENT and budget[0] > 0:
        budget[0] -= 1
        um = 0.5 * (u0 + u1)
        mid = upper_half(eigenvalues(matrix, np.array([um]))[0])
        roots_m, slope_m = step(matrix, u0, um, roots0, slope, mid, depth + 1, budget)
        return step(matrix, um, u1, roots_m, slope_m, candidates1, depth + 1, budget)
    roots1 = candidates1[cols]
    return roots1, (roots1 - roots0) / (u1 - u0)


def track(
    matrix: ParametricMatrix,
    speeds: np.ndarray,
    start: np.ndarray,
    all_roots: np.ndarray | None = None,
    budget: int = STEP_BUDGET,
) -> np.ndarray:
    """Follow the roots ``start`` (m,), given at ``speeds[0]``, over ``speeds``; returns (s, m).

    all_roots: the eigenvalues at ``speeds`` if already computed (s, N). budget: the most extra
    eigenvalue solves one step may spend on halving.
    """
    speeds = np.asarray(speeds, dtype=float)
    if all_roots is None:
        all_roots = eigenvalues(matrix, speeds)
    out = np.empty((speeds.size, start.size), dtype=complex)
    out[0] = start
    slope = np.zeros(start.size, dtype=complex)
    total = int(TRACK_BUDGET_SHARE * speeds.size) + budget
    for k in range(1, speeds.size):
        left = [min(budget, total)]
        out[k], slope = step(matrix, speeds[k - 1], speeds[k], out[k - 1], slope, upper_half(all_roots[k]), 0, left)
        total -= min(budget, total) - left[0]
    return out


def nearest_root(matrix: ParametricMatrix, speed: float, guess: complex) -> complex:
    """The eigenvalue of the state matrix at ``speed`` closest to ``guess``."""
    roots = eigenvalues(matrix, np.array([speed]))[0]
    return roots[np.argmin(np.abs(roots - guess))]
