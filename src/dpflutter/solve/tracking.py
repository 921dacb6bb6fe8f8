"""Eigenvalue sweep over a parameter and mode tracking by continuation, with eigenvector correlation.

Roots are followed from speed to speed. Each step predicts every root by linear extrapolation
of its last two values and assigns the computed roots by an optimal assignment (Hungarian
algorithm) on a cost that combines the two independent pieces of evidence:

    cost_ij = (|predicted_i - root_j| / R_i)^2 + (1 - MAC_ij)

with R_i the distance from prediction i to its second-nearest root (so the nearest root costs at
most 1 and, when the prediction is clear-cut, much less) and MAC_ij = |v_i^H w_j|^2 the modal
assurance criterion between the tracked root's unit eigenvector at the last speed and the
candidate's. Where the predictions are clear the eigenvalue term decides; where several roots
are about equally near (near-degenerate roots of identical propellers, which stay so however
small the step) their eigenvectors tell them apart. An assignment is ambiguous when some
root's next-best candidate costs less than MARGIN more than its chosen one (the two pieces of
evidence disagree, or neither decides) and the dispute matters (it could lose a tracked root or
make or hide a sign change of the damping: :func:`_assign`); only then is the step halved,
recursively, within a budget of extra solves. Nothing here knows about wings.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from dpflutter.solve.assignment import assignment
from dpflutter.solve.parametric import ParametricMatrix

#: Largest number of step halvings when an assignment is ambiguous, and the most extra
#: eigen solves one grid step may spend on them (a true double root stays ambiguous).
MAX_REFINEMENT = 8
STEP_BUDGET = 24
#: The most extra solves a whole track may spend, as a share of its grid size (plus one step's
#: budget): a pathological spectrum must not multiply the cost of a sweep.
TRACK_BUDGET_SHARE = 0.25
#: An assignment is clear when every root's next-best candidate costs at least this much more
#: than the chosen one: half a unit of MAC (the next-best shares at most half its shape with the
#: tracked root), or a nearest root at most 0.7 of the distance to the next.
MARGIN = 0.5
#: Speeds per batched eigen solve (bounds memory: chunk x N^2 complex numbers), and fewer for
#: large matrices: about CHUNK_WORK / N^3 (64 speeds of N = 150, one of N >= 600), a few tenths
#: of a second per batch.
CHUNK = 64
CHUNK_WORK = 64 * 150**3


def eigenvalues(matrix: ParametricMatrix, speeds: np.ndarray) -> np.ndarray:
    """All eigenvalues (s, N) of the state matrix at ``speeds``, batched LAPACK calls."""
    speeds = np.atleast_1d(np.asarray(speeds, dtype=float))
    out = np.empty((speeds.size, matrix.size), dtype=complex)
    for start in range(0, speeds.size, CHUNK):
        part = slice(start, start + CHUNK)
        out[part] = np.linalg.eigvals(matrix.at(speeds[part]))
    return out


def upper(values: np.ndarray, vectors: np.ndarray | None = None, rounding: float = 0.0):
    """Roots with Im >= 0 (one of each conjugate pair, and the real roots) and their vectors.

    rounding: the absolute rounding level of the roots (1/s), so that a real root computed with
    a tiny negative imaginary part is kept.
    """
    keep = _upper_mask(values, rounding)
    return (values[keep], None) if vectors is None else (values[keep], vectors[:, keep])


def _upper_mask(values: np.ndarray, rounding: float = 0.0) -> np.ndarray:
    """Which of ``values`` :func:`upper` keeps."""
    return values.imag >= -(rounding + 1e-9 * np.maximum(np.abs(values), 1.0))


def _assign(
    predicted: np.ndarray, previous: np.ndarray, values: np.ndarray, vectors: np.ndarray, rounding: float = 0.0
) -> tuple[np.ndarray, bool]:
    """Indices into ``values`` for each predicted root, and whether the match is clear (module docstring).

    previous: (N, m) unit eigenvectors of the tracked roots at the last speed; vectors: (N, c).
    A row whose next-best candidate is within MARGIN is harmless, and counts as clear, when all
    the candidates it cannot rule out are tracked (taken by some row) and grow or decay alike
    (Re beyond ``rounding``, 1/s, of one sign): whichever of them the row takes, no tracked root
    is lost and no sign change of the damping, hence no crossing, is made or hidden. This is
    the case of near-degenerate roots (identical propellers) that no step halving separates.
    """
    distance = np.abs(predicted[:, None] - values[None, :])
    if values.size > 1:
        second = np.partition(distance, 1, axis=1)[:, 1]
    else:
        second = np.full(predicted.size, np.inf)
    scale = np.where(second > 0, second, 1.0)
    mac = np.abs(previous.conj().T @ vectors) ** 2
    cost = (distance / scale[:, None]) ** 2 + (1.0 - mac)
    rows, cols = assignment(cost)
    order = np.argsort(rows)
    cols = cols[order]
    chosen = cost[np.arange(predicted.size), cols]
    close = cost < chosen[:, None] + MARGIN  # the candidates each row cannot rule out (its own included)
    taken = np.zeros(values.size, dtype=bool)
    taken[cols] = True
    growing = values.real > rounding
    alike = np.all(~close | (growing[None, :] == growing[cols][:, None]), axis=1)
    clear = bool(not np.any(close[:, ~taken]) and np.all(alike))
    return cols, clear


@dataclass
class Spectrum:
    """Upper-half eigenvalues (c,) and unit eigenvectors (N, c) of the state matrix at one speed,
    all its eigenvalues (N,) and their rounding level (1/s, :meth:`ParametricMatrix.rounding`)."""

    values: np.ndarray
    vectors: np.ndarray
    every: np.ndarray
    rounding: float = 0.0


def spectra(
    matrix: ParametricMatrix, speeds: np.ndarray, progress: Callable[[int], None] | None = None,
    known: dict[float, Spectrum] | None = None,
) -> list[Spectrum]:
    """Eigenvalues and eigenvectors at ``speeds`` (batched), upper half only.

    known: spectra of ``matrix`` already solved, by speed (m/s): taken as they are at the speeds
    they hold, and only the other speeds are solved.

    progress: called with the number of speeds just solved after each batch (batches hold about
    CHUNK_WORK flops, so that a large model reports every few speeds).
    """
    speeds = np.atleast_1d(np.asarray(speeds, dtype=float))
    if known:
        found = [known.get(float(u)) for u in speeds]
        if progress is not None:  # the speeds already solved count as done from the start
            progress(sum(f is not None for f in found))
        solved = iter(spectra(matrix, speeds[[f is None for f in found]], progress))
        return [f if f is not None else next(solved) for f in found]
    chunk = max(1, min(CHUNK, int(CHUNK_WORK / matrix.size**3)))
    out = []
    for start in range(0, speeds.size, chunk):
        part = speeds[start : start + chunk]
        values, vectors = np.linalg.eig(matrix.at(part))
        rounding = matrix.rounding(part)
        keep = [_upper_mask(v, r) for v, r in zip(values, rounding)]
        out += [
            Spectrum(v[k], w[:, k], v, float(r))
            for i, (v, w, r, k) in enumerate(zip(values, vectors, rounding, keep))
        ]
        if progress is not None:
            progress(part.size)
    return out


@dataclass
class Tracked:
    """Roots (s, m) and unit eigenvectors (s, N, m) of the tracked modes over the speeds, and the
    extra eigen solves spent on step halvings (beyond one per speed)."""

    roots: np.ndarray
    vectors: np.ndarray
    extra_solves: int


def step(
    matrix: ParametricMatrix,
    u0: float,
    u1: float,
    roots0: np.ndarray,
    vectors0: np.ndarray,
    slope: np.ndarray,
    candidates: Spectrum,
    depth: int,
    budget: list[int],
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Roots at u1 continued from u0; returns (roots, vectors at u1, slope d(root)/dU at u1).

    roots0, vectors0: the tracked roots and their unit eigenvectors (N, m) at u0; slope their
    predicted d(root)/dU (1/s per m/s); candidates: the spectrum at u1. Ambiguous assignments
    halve the step (``depth`` levels so far, ``budget[0]`` extra solves left, decremented in place).
    """
    predicted = roots0 + slope * (u1 - u0)
    cols, clear = _assign(predicted, vectors0, candidates.values, candidates.vectors, candidates.rounding)
    if not clear and depth < MAX_REFINEMENT and budget[0] > 0:
        budget[0] -= 1
        um = 0.5 * (u0 + u1)
        mid = spectra(matrix, np.array([um]))[0]
        roots_m, vectors_m, slope_m = step(matrix, u0, um, roots0, vectors0, slope, mid, depth + 1, budget)
        return step(matrix, um, u1, roots_m, vectors_m, slope_m, candidates, depth + 1, budget)
    roots1 = candidates.values[cols]
    return roots1, candidates.vectors[:, cols], (roots1 - roots0) / (u1 - u0)


def track_arrays(
    matrix: ParametricMatrix, speeds: np.ndarray, start: np.ndarray, start_vectors: np.ndarray | None
) -> tuple[np.ndarray, np.ndarray]:
    """Roots (s, m) and unit eigenvectors (s, N, m) of a track over ``speeds``, filled at speeds[0]
    with ``start`` and ``start_vectors`` (None: the eigenvectors of the roots nearest ``start``)."""
    if start_vectors is None:
        first = spectra(matrix, speeds[:1])[0]
        start_vectors = first.vectors[:, np.argmin(np.abs(start[:, None] - first.values[None, :]), axis=1)]
    roots = np.empty((speeds.size, start.size), dtype=complex)
    vectors = np.empty((speeds.size, matrix.size, start.size), dtype=complex)
    roots[0], vectors[0] = start, start_vectors
    return roots, vectors


def track(
    matrix: ParametricMatrix,
    speeds: np.ndarray,
    start: np.ndarray,
    start_vectors: np.ndarray | None = None,
    budget: int = STEP_BUDGET,
    known: list[Spectrum] | None = None,
) -> Tracked:
    """Follow the roots ``start`` (m,) with unit eigenvectors ``start_vectors`` (N, m), given at
    ``speeds[0]``, over ``speeds``.

    start_vectors: default the eigenvectors of the roots nearest ``start`` at speeds[0].
    known: the spectra at ``speeds[1:]`` if already computed. budget: the most extra eigen
    solves one step may spend on halving.
    """
    speeds = np.asarray(speeds, dtype=float)
    roots, vectors = track_arrays(matrix, speeds, start, start_vectors)
    slope = np.zeros(start.size, dtype=complex)
    total = int(TRACK_BUDGET_SHARE * speeds.size) + budget
    spent = 0
    for first in range(1, speeds.size, CHUNK):
        chunk = slice(first, min(first + CHUNK, speeds.size))
        here = known[chunk.start - 1 : chunk.stop - 1] if known is not None else spectra(matrix, speeds[chunk])
        for k, candidates in zip(range(chunk.start, chunk.stop), here):
            left = [min(budget, total - spent)]
            roots[k], vectors[k], slope = step(
                matrix, speeds[k - 1], speeds[k], roots[k - 1], vectors[k - 1], slope, candidates, 0, left
            )
            spent += min(budget, total - spent) - left[0]
    return Tracked(roots, vectors, spent)


def nearest_root(matrix: ParametricMatrix, speed: float, guess: complex) -> complex:
    """The eigenvalue of the state matrix at ``speed`` closest to ``guess``."""
    roots = eigenvalues(matrix, np.array([speed]))[0]
    return roots[np.argmin(np.abs(roots - guess))]
