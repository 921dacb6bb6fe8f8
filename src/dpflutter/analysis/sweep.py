"""The full sweep behind ``dpflutter flutter``: track every mode from 0 m/s, find and refine every crossing."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from dpflutter.analysis.basis import prepare
from dpflutter.analysis.findings import findings
from dpflutter.analysis.problem import Problem
from dpflutter.analysis.result import FlutterResult
from dpflutter.analysis.threads import small_problem_threads
from dpflutter.coupling.system import air_density
from dpflutter.model.schema import Model
from dpflutter.solve.certified import Certified
from dpflutter.solve.critical import Crossing, divergence_crossings, flutter_crossings
from dpflutter.solve.search import certified_onsets, crossing
from dpflutter.solve.tracking import spectra, track

#: The tracking grid has at least this many uniform speeds from 0 m/s to the top speed: a
#: coarse requested grid (it only says where to tabulate) must not hide an instability.
MIN_TRACKING = 101


def sweep_speeds(model: Model) -> np.ndarray:
    """The model's sweep grid, m/s: ``flight.speed_points`` uniform speeds over ``speed_range``."""
    lo, hi = model.flight.speed_range
    return np.linspace(lo, hi, model.flight.speed_points)


def tracking_grid(speeds: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The speeds the modes are tracked on, from 0 m/s, and the indices of ``speeds`` in it.

    The requested speeds, plus a uniform grid of MIN_TRACKING speeds from 0 to the top speed
    wherever the requested grid is coarser than that (below the range, and between its points).
    """
    speeds = np.asarray(speeds, dtype=float)
    uniform = np.linspace(0.0, float(speeds[-1]), MIN_TRACKING)
    spacing = uniform[1] - uniform[0]
    gaps = np.diff(np.concatenate([[0.0], speeds]))
    coarse = np.concatenate([[0.0], speeds])[np.flatnonzero(gaps > spacing)]  # starts of the coarse gaps
    fill = uniform[np.any((uniform[:, None] > coarse[None, :]) & (uniform[:, None] < coarse[None, :] + gaps[gaps > spacing][None, :]), axis=1)]
    grid = np.unique(np.concatenate([[0.0], fill, speeds]))
    return grid, np.searchsorted(grid, speeds)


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
    return result(problem, speeds, tracked.roots[requested], found, certified=certified)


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


def result(problem: Problem, speeds: np.ndarray, roots: np.ndarray, found: list, name_modes: bool = True,
           certified: Certified | None = None) -> FlutterResult:
    """Assemble the result: names of the tracked modes and of each crossing from their shapes, warnings.

    name_modes: False leaves the tracked modes numbered only (the fast search of design studies
    reports the crossings' modes, which are still named from their shapes); certified: the
    certified search's result (growth beyond the frequency limit is warned about). roots with
    no column: no mode was tracked (nor is one listed, nor are the roots at 0 m/s solved for it).
    """
    model = problem.model
    if roots.shape[1] == 0:
        modes, names, start_frequencies = [], [], np.zeros(0)
    else:
        start = problem.start
        modes = [problem.participation(start.vectors[:, k], start.left_of(k)) for k in range(start.roots.size)] if name_modes else []
        names = [p.name for p in modes] if name_modes else [f"mode {k + 1}" for k in range(start.roots.size)]
        start_frequencies = np.abs(start.roots.imag) / (2 * np.pi)
    crossings, warnings = findings(problem, found, speeds, certified)
    return FlutterResult(
        name=model.name,
        case=problem.case,
        density=air_density(model),
        speeds=speeds,
        roots=roots,
        mode_names=names,
        natural_frequencies_hz=problem.vacuum_modes.frequencies_hz,
        start_frequencies_hz=start_frequencies,
        crossings=crossings,
        participations=[problem.participation(c.vector, c.left) if c.vector is not None else None for c in crossings],
        mode_participations=modes,
        warnings=warnings,
        problem=problem,
    )
