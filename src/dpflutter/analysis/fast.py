"""The fast critical-speed search: first onsets only, on a coarse grid (behind the basis choice and design studies)."""

from __future__ import annotations

import numpy as np

from dpflutter.analysis.grid import sweep_speeds, tracking_grid
from dpflutter.analysis.problem import Problem
from dpflutter.analysis.result import FlutterResult, from_crossings
from dpflutter.analysis.threads import small_problem_threads
from dpflutter.solve.search import certified_crossings, certified_onsets, first_onsets


@small_problem_threads
def search(problem: Problem, speeds: np.ndarray | None = None, curves: bool = True) -> FlutterResult:
    """The certified first flutter and divergence onsets only, on a coarse grid (:mod:`dpflutter.solve.search`).

    The coarse grid covers 0 m/s to the top speed like :func:`dpflutter.analysis.solve`'s; the
    result's speeds and roots are the coarse grid's within the requested range; its crossings
    are the first onset of each kind, located to the model's speed tolerance. curves: False
    leaves the roots out (no tracking: shape (speeds, 0)) and the crossings' modes unnumbered;
    the onsets, their shapes and names are the same (a design study's critical speeds).
    """
    model = problem.model
    speeds = sweep_speeds(model) if speeds is None else np.asarray(speeds, dtype=float)
    grid_speeds, tolerance = tracking_grid(speeds)[0], model.analysis.speed_tolerance
    if curves:
        start = problem.start
        grid, tracked, onsets, certified = first_onsets(
            problem.matrix, grid_speeds, start.roots, start.vectors, tolerance, problem.frequency_limit,
            solved=problem.solved_spectra,
        )
        roots = tracked.roots
    else:
        grid, certified, _ = certified_onsets(problem.matrix, grid_speeds, tolerance, problem.frequency_limit,
                                              solved=problem.solved_spectra)
        onsets = certified_crossings(certified, grid, None)
        roots = np.zeros((grid.size, 0), dtype=complex)
    problem.certified[float(speeds[-1])] = certified  # for a full sweep of the same problem to take
    inside = grid >= speeds[0]
    return from_crossings(problem, grid[inside], roots[inside], onsets, name_modes=False, certified=certified)
