"""The full sweep behind ``dpflutter flutter``: track every mode from 0 m/s, find and refine every crossing."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from dpflutter.analysis.basis import prepare
from dpflutter.analysis.grid import sweep_speeds, tracking_grid
from dpflutter.analysis.problem import Problem
from dpflutter.analysis.result import FlutterResult, from_crossings
from dpflutter.analysis.threads import small_problem_threads
from dpflutter.model.schema import Model
from dpflutter.solve.certified import Certified
from dpflutter.solve.critical import Crossing, divergence_crossings, flutter_crossings
from dpflutter.solve.search import certified_onsets, crossing
from dpflutter.solve.tracking import spectra, track


def analyze(model: Model, case: str = "coupled", speeds: np.ndarray | None = None, progress=None) -> FlutterResult:
    """Sweep the airspeed, track the modes and find every flutter and divergence crossing.

    speeds: m/s, ascending; default the model's ``flight.speed_range`` and ``speed_points``.
    Crossings are searched from 0 m/s whatever the range: the critical speed is the lowest
    instability, and one below the range is reported (and warned about), never dropped. The
    structure is projected on the in-vacuo modes that ``analysis.reduced_modes`` asks for
    (by default a basis grown until the critical speeds converge: :mod:`dpflutter.analysis.basis`).
    progress: called as ``progress(done, total)`` with the speeds solved so far (a progress bar).
    """
    problem, choice, _ = prepare(model, case, speeds=speeds)
    return replace(solve(problem, speeds, progress), basis=choice)


@small_problem_threads
def solve(problem: Problem, speeds: np.ndarray | None = None, progress=None) -> FlutterResult:
    """:func:`analyze` on a prepared :class:`Problem` (reuses its matrices).

    The first onset of each kind is the certified search's (:mod:`dpflutter.solve.certified`), the
    same as :func:`dpflutter.analysis.fast.search` gives; the tracked roots' crossings above it are
    every later onset and recovery the sweep sees, located to the speed tolerance.
    """
    model = problem.model
    speeds = sweep_speeds(model) if speeds is None else np.asarray(speeds, dtype=float)
    grid, requested = tracking_grid(speeds)
    start = problem.start
    done = [0]

    def advance(count: int) -> None:
        done[0] += count
        progress(done[0], grid.size - 1)

    certified = problem.certified.get(float(speeds[-1]))
    if certified is None:
        _, certified, _ = certified_onsets(problem.matrix, grid, model.analysis.speed_tolerance,
                                           problem.frequency_limit, solved=problem.solved_spectra)
    reused = dict(problem.solved_spectra)  # a fast search's, taken: not kept with the result (result.problem)
    problem.solved_spectra.clear()
    known = spectra(problem.matrix, grid[1:], advance if progress is not None else None, known=reused)
    tracked = track(problem.matrix, grid, start.roots, start.vectors, known=known)
    tol = model.analysis.speed_tolerance
    every = np.stack([start.every] + [s.every for s in known])
    found = flutter_crossings(problem.matrix, grid, tracked.roots, tol, tracked.vectors)
    found += divergence_crossings(problem.matrix, grid, every, tol)
    found = certified_first(found, certified, grid, tracked, problem.frequency_limit, tol)
    return from_crossings(problem, speeds, tracked.roots[requested], found, certified=certified)


def certified_first(found: list[Crossing], certified: Certified, grid: np.ndarray, tracked, limit: float,
                    tolerance: float) -> list[Crossing]:
    """The sweep's crossings with the certified first onsets in charge: of each kind, the crossings
    below its certified first onset and the sweep's onsets within the tolerance of it give way to
    the certified onset (so that every command gives the same number), and flutter crossings above
    the frequency limit (rad/s) are dropped (outside the aerodynamic model)."""
    found = [c for c in found if not (c.kind == "flutter" and 2 * np.pi * c.frequency_hz > limit)]
    for kind in ("flutter", "divergence"):
        onset = getattr(certified, kind)
        first = onset.speed if onset is not None else np.inf
        # the sweep's own view of the first onset (within the tolerance) and anything below it give way
        found = [c for c in found if c.kind != kind or c.speed > first + tolerance or (c.speed >= first and not c.onset)]
        if onset is not None:
            found.append(crossing(onset, grid, tracked))
    return sorted(found, key=lambda c: c.speed)
