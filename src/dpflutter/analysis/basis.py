"""The reduced basis with a guarantee: in-vacuo modes enough for the critical speeds to be converged.

``analysis.reduced_modes: auto`` (the default) analyses on the first n in-vacuo modes of the
structure (Petrov-Galerkin projection on the right and left modes, :mod:`dpflutter.solve.reduction`;
the lag states that the modes drive are kept). n starts at the tracked modes plus MARGIN_MODES and is
doubled, up to full order, until the first flutter and divergence onsets of a size are
confirmed on the next size within BASIS_SHARE of ``analysis.speed_tolerance`` (:func:`confirmed`: each onset
refined again on the larger basis, and no growing root of the larger basis below the first
onset), or failing that until a full search on the next size agrees; the smaller of the two is
then used, and the estimate reported is that largest change (m/s): the measured error of the
basis used against one twice as large (docs/theory.md, sec. 6). ``full`` and a number skip
the choice.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from dpflutter.analysis.problem import Problem
from dpflutter.solve.bracket import bracketed_root
from dpflutter.solve.critical import divergence_crossing, relative_growth
from dpflutter.solve.inverse import nearest_eigenvalue
from dpflutter.solve.tracking import eigenvalues
from dpflutter.model.schema import Model

#: The first basis has this many modes more than analysis.tracked_modes (so that no tracked mode
#: is the basis's last); each further size doubles it.
MARGIN_MODES = 4
#: Share of analysis.speed_tolerance that the basis may spend: an onset is reported within half the
#: tolerance of the basis's own (the middle of a bracket one tolerance wide), so that the basis's
#: error, measured against one twice as large, may take the other half for the answer to stay
#: within the tolerance of the full order. (With the whole tolerance a random variant answered
#: 209.281 m/s against the full order's 209.2705 m/s at tolerance 0.01 m/s.)
BASIS_SHARE = 0.5
#: Precision of the onset refined on the larger basis, in speed tolerances: fine beside BASIS_SHARE.
CONFIRM_PRECISION = 0.1


@dataclass(frozen=True)
class BasisChoice:
    """The basis an analysis used: modes (None: full order), the full order's modes, the estimate
    (m/s, the largest change of the critical speeds from the previous size; None if not checked)."""

    modes: int | None
    full_modes: int
    estimate: float | None
    tried: tuple[int | None, ...] = ()

    def as_dict(self) -> dict:
        return {"modes": self.modes if self.modes is not None else self.full_modes, "full_modes": self.full_modes,
                "reduced": self.modes is not None, "estimate_m_s": self.estimate,
                "tried": [m if m is not None else self.full_modes for m in self.tried]}

    def describe(self) -> str:
        if self.modes is None and self.estimate is None:
            return f"full order ({self.full_modes} structural coordinates)"
        size = f"{self.modes} of {self.full_modes} in-vacuo modes" if self.modes is not None else f"full order ({self.full_modes})"
        check = f", critical speeds converged to {self.estimate:.3g} m/s" if self.estimate is not None else ""
        return f"{size}{check}"


def _speeds(summary: dict) -> tuple:
    return summary["critical_type"], summary["critical_speed"], summary["flutter_speed"], summary["divergence_speed"]


def _change(a: tuple, b: tuple) -> float:
    """Largest change between two (type, critical, flutter, divergence) tuples, m/s; inf if a kind appears or goes."""
    if a[0] != b[0]:
        return float("inf")
    change = 0.0
    for x, y in zip(a[1:], b[1:]):
        if (x is None) != (y is None):
            return float("inf")
        if x is not None:
            change = max(change, abs(x - y))
    return change


def prepare(model: Model, case: str, search=None, searched: bool = False):
    """The problem to solve for ``model`` and ``case`` with its basis chosen, the choice, and the
    fast search's result on it (None when no search was needed: 'full' or a fixed size, or a basis
    that only the full order could check; searched: run the search there too, for a caller that
    needs its result anyway).

    search: the critical-speed search used to compare sizes (default :func:`dpflutter.analysis.fast.search`).
    """
    if search is None:
        from dpflutter.analysis.fast import search
    problem, choice, result = _choose_basis(model, case, search)
    if result is None and searched:
        result = search(problem)
    return problem, choice, result


def _choose_basis(model: Model, case: str, search):
    """:func:`prepare` for the model's own tracked modes."""
    full = Problem(model, case, None)
    n_full = full.system.n
    setting = model.analysis.reduced_modes
    if setting == "full":
        return full, BasisChoice(None, n_full, None), None
    if isinstance(setting, int):
        problem = full.reduced(setting)
        return problem, BasisChoice(problem.basis_size, n_full, None), None
    tolerance = model.analysis.speed_tolerance
    allowed = BASIS_SHARE * tolerance
    size = model.analysis.tracked_modes + MARGIN_MODES
    previous, tried = None, []
    while True:
        problem = full.reduced(size if size < n_full else None)
        if previous is None and (problem.basis_size is None or 2 * problem.basis_size >= n_full):
            # checking this basis would take the full order anyway: use it, no choice to make
            return full, BasisChoice(None, n_full, None, (None,)), None
        tried.append(problem.basis_size)
        if previous is not None:
            change = confirmed(previous[0], problem, previous[1], tolerance)
            if change <= allowed:
                return previous[0], BasisChoice(previous[0].basis_size, n_full, change, tuple(tried)), previous[1]
        result = search(problem)
        if previous is not None:
            change = _change(_speeds(previous[1].summary()), _speeds(result.summary()))
            if change <= allowed:
                return previous[0], BasisChoice(previous[0].basis_size, n_full, change, tuple(tried)), previous[1]
        if problem.basis_size is None:
            return problem, BasisChoice(None, n_full, None, tuple(tried)), result
        previous = (problem, result)
        size = 2 * problem.basis_size


def lift(small: Problem, large: Problem, vector: np.ndarray) -> np.ndarray:
    """A state vector of the small basis in the coordinates of the large one (same in-vacuo modes).

    States are [q, q', z]: the small basis's first n modes are the large one's first n; the full
    order's coordinates are the modes' shapes times their amplitudes; compressed lag states
    (:func:`dpflutter.solve.reduction.lag_basis`) are expanded to the assembled system's and
    taken to the large basis's (whose driven lag states include the small one's).
    """
    ns, nl = small.solver_system.n, large.solver_system.n
    eta, rate, lag = vector[:ns], vector[ns : 2 * ns], vector[2 * ns :]
    if small.solver_system.lag_expansion is not None:
        lag = small.solver_system.lag_expansion @ lag
    if large.solver_system.lag_expansion is not None:
        lag = large.solver_system.lag_expansion.T @ lag
    if large.basis_size is None:
        shapes = large.vacuum_modes.shapes[:, :ns]
        return np.concatenate([shapes @ eta, shapes @ rate, lag])
    pad = np.zeros(nl - ns, dtype=vector.dtype)
    return np.concatenate([eta, pad, rate, pad, lag])


def confirmed(small: Problem, large: Problem, result, tolerance: float) -> float:
    """How far the small basis's first onsets move on the large basis, m/s (inf: not confirmed).

    Each first onset (flutter and divergence) is refined again on the large basis from the small
    basis's root and vector, in a bracket of CONFIRM_BRACKET tolerances around it; and the large
    basis must have no growing root below the first onset (checked at CONFIRM_SPEEDS of it, with
    dense spectra), else a root it has and the small one lacks could come first. inf sends the
    caller to a full search on the large basis. A few inverse iterations and two dense solves: a
    fraction of a search.
    """
    matrix = large.matrix
    onsets = [c for c in (result.flutter, result.divergence) if c is not None]
    if any(c.speed <= CONFIRM_BRACKET * tolerance for c in onsets):
        return float("inf")  # an instability at 0 m/s: the large basis's own start decides (full search)
    half = CONFIRM_BRACKET * tolerance
    change = 0.0
    for c in onsets:
        bracket_speeds = np.array([c.speed - half, c.speed + half])
        if c.kind == "flutter":
            if c.vector is None:
                return float("inf")
            start = lift(small, large, c.vector)
            guess = complex(0.0, 2 * np.pi * c.frequency_hz)

            def growth(u: float) -> float:
                found = nearest_eigenvalue(matrix.at(u), guess, start)
                if found is None:
                    raise _Unconfirmed
                return float(relative_growth(found[0], matrix.rounding(u)))

            try:
                lo, hi = growth(bracket_speeds[0]), growth(bracket_speeds[1])
                if not lo < 0 < hi:
                    return float("inf")
                speed = bracketed_root(growth, *bracket_speeds, CONFIRM_PRECISION * tolerance, lo, hi)
            except _Unconfirmed:
                return float("inf")
        else:
            signs = matrix.determinant_sign(bracket_speeds)
            if signs[0] * signs[1] >= 0:
                return float("inf")
            speed = divergence_crossing(matrix, (*bracket_speeds, *signs), True, CONFIRM_PRECISION * tolerance).speed
        change = max(change, abs(speed - c.speed))
    first = min((c.speed for c in onsets), default=float(result.speeds[-1]))
    check = CONFIRM_SPEEDS * (first - half)
    if np.any(eigenvalues(matrix, check).real > matrix.rounding(check)[:, None]):
        return float("inf")
    return change


class _Unconfirmed(Exception):
    """Inverse iteration did not settle on one root: the onset is not confirmed."""


#: Half-width of the bracket, in speed tolerances, in which an onset is refined on the larger basis.
CONFIRM_BRACKET = 10
#: Shares of the first onset's speed at which the larger basis must have no growing root.
CONFIRM_SPEEDS = np.array([0.5, 1.0])
