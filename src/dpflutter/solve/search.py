"""Fast critical-speed search: the certified first flutter and divergence onsets on a coarse grid.

The onsets are those of :class:`dpflutter.solve.certified.CertifiedSearch` over a coarse subset of
the tracking grid (every ``stride``-th speed): every root counted at every speed it evaluates,
sub-grid humps bounded by each root's slope and curvature, onsets bracketed and located to the
speed tolerance. The roots are tracked over the coarse grid from the spectra it solved (no further
solves) only to draw the result's curves and to number the crossing modes. Nothing here knows
about wings.
"""

from __future__ import annotations

import numpy as np

from dpflutter.solve.certified import Certified, CertifiedSearch, Onset, Snapshot
from dpflutter.solve.critical import Crossing
from dpflutter.solve.parametric import ParametricMatrix
from dpflutter.solve.tracking import Spectrum, Tracked, _upper_mask, track

#: Every COARSE_STRIDE-th speed of the tracking grid is on the coarse grid (150 points: 16 coarse).
COARSE_STRIDE = 10
#: Extra eigenvalue solves one coarse step may spend on halving ambiguous assignments of the
#: tracked roots (curves only: the onsets do not depend on the tracking).
SEARCH_BUDGET = 4
#: A certified flutter root is numbered as the tracked mode nearest it when within this share of
#: its modulus (else it is a root beyond the tracked ones, unnumbered).
SAME_MODE = 0.1


def coarse_grid(speeds: np.ndarray, stride: int = COARSE_STRIDE) -> np.ndarray:
    """Every ``stride``-th speed of ``speeds`` (m/s), the last one always included."""
    index = np.unique(np.append(np.arange(0, speeds.size, stride), speeds.size - 1))
    return speeds[index]


def first_onsets(
    matrix: ParametricMatrix,
    speeds: np.ndarray,
    start: np.ndarray,
    start_vectors: np.ndarray | None,
    tolerance: float,
    limit: float = np.inf,
    stride: int = COARSE_STRIDE,
    solved: dict[float, Spectrum] | None = None,
) -> tuple[np.ndarray, Tracked, list[Crossing], Certified]:
    """The first flutter and divergence onsets over ``speeds`` (m/s, ascending, from 0).

    start, start_vectors: the roots (m,) tracked from speeds[0] and their unit eigenvectors (N, m;
    None: found from the roots); limit: the frequency limit, rad/s (roots above it are not counted).
    Returns the coarse grid, the tracked roots on it, the onsets as crossings (at most one flutter,
    one divergence, located to ``tolerance`` m/s) and the certified search's result. solved: filled
    with the spectra at the coarse speeds, by speed (m/s), for a sweep of the same matrix to take.
    """
    grid, certified, known = certified_onsets(matrix, speeds, tolerance, limit, stride, solved)
    tracked = track(matrix, grid, start, start_vectors, budget=SEARCH_BUDGET, known=known)
    return grid, tracked, certified_crossings(certified, grid, tracked), certified


def certified_onsets(
    matrix: ParametricMatrix,
    speeds: np.ndarray,
    tolerance: float,
    limit: float = np.inf,
    stride: int = COARSE_STRIDE,
    solved: dict[float, Spectrum] | None = None,
) -> tuple[np.ndarray, Certified, list[Spectrum]]:
    """The coarse grid of ``speeds`` (m/s), the certified search's result over it and the
    tracking's spectra at the coarse speeds after the first, from its snapshots (also put into
    ``solved``, when given); no tracking (:func:`first_onsets`' arguments)."""
    grid = coarse_grid(np.asarray(speeds, dtype=float), stride)
    certified = CertifiedSearch(matrix, grid, tolerance, limit).run()
    known = [spectrum(certified.evaluated[float(u)], float(r)) for u, r in zip(grid[1:], matrix.rounding(grid[1:]))]
    if solved is not None:
        solved.update(zip(grid[1:].tolist(), known))
    return grid, certified, known


def spectrum(snapshot: Snapshot, rounding: float) -> Spectrum:
    """The tracking's view of a snapshot: its upper-half roots and their vectors."""
    keep = _upper_mask(snapshot.values, rounding)
    return Spectrum(snapshot.values[keep], snapshot.right[:, keep], snapshot.values, rounding)


def certified_crossings(certified: Certified, grid: np.ndarray, tracked: Tracked | None) -> list[Crossing]:
    """The certified first onsets (flutter, then divergence, those found) as crossings (:func:`crossing`)."""
    return [crossing(o, grid, tracked) for o in (certified.flutter, certified.divergence) if o is not None]


def crossing(onset: Onset, grid: np.ndarray, tracked: Tracked | None) -> Crossing:
    """A certified onset as a crossing; a flutter root numbered as the tracked mode nearest it at
    the onset speed (the tracked roots interpolated between the coarse speeds around it; None:
    not tracked, not numbered)."""
    mode = None
    if onset.kind == "flutter" and tracked is not None and tracked.roots.shape[1]:
        k = int(np.clip(np.searchsorted(grid, onset.speed) - 1, 0, grid.size - 2))
        t = (onset.speed - grid[k]) / (grid[k + 1] - grid[k])
        here = (1 - t) * tracked.roots[k] + t * tracked.roots[k + 1]
        distance = np.abs(here - onset.root)
        nearest = int(np.argmin(distance))
        if distance[nearest] <= SAME_MODE * abs(onset.root):
            mode = nearest
    return Crossing(onset.kind, onset.speed, onset.frequency_hz, mode, True, onset.vector, onset.left)
