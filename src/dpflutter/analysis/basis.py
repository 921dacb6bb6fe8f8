"""The reduced basis with a guarantee: in-vacuo modes enough for the critical speeds to be converged.

``analysis.reduced_modes: auto`` (the default) analyses on the first n in-vacuo modes of the
structure (Petrov-Galerkin projection on the right and left modes, :mod:`dpflutter.solve.reduction`;
the lag states that the modes drive are kept). n starts at the tracked modes (whole clusters) plus MARGIN_MODES and
grows by GROWTH until the first flutter and divergence onsets of a size are confirmed on the full
order within BASIS_SHARE of ``analysis.speed_tolerance`` (:func:`confirmed`: each onset refined
again on the full order from the basis's root and vector, and no growing root of the full order
below the first onset); a size that reaches the full order is the full order. The estimate
reported is the largest of those differences (m/s): the basis's measured error against the full
order at its onsets (docs/theory.md, sec. 6). ``full`` and a number skip the choice.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from dpflutter.analysis.fast import search as fast_search
from dpflutter.analysis.problem import Problem
from dpflutter.solve.bracket import bracketed_root
from dpflutter.solve.certified import ANY, snapshots
from dpflutter.solve.critical import divergence_crossing, relative_growth
from dpflutter.solve.inverse import nearest_eigenvalue
from dpflutter.solve.tracking import eigenvalues
from dpflutter.model.resources import MARGIN_MODES
from dpflutter.model.schema import Model

# MARGIN_MODES (model.resources, whose memory estimate counts it): the first basis has this many
# modes more than analysis.tracked_modes, counted from the end of the cluster the last tracked mode
# belongs to (so that no tracked mode is the basis's last: 16 identical propellers put 30 modes
# within 1 % of 7 Hz, and the first basis is 36 modes, not 32).

#: Each further size has this many times the modes of the last (rounded up). Every size tried is
#: checked against the full order, so the factor only trades the searches of sizes that fail (their
#: cost summed over the sizes is about 1 / (1 - GROWTH^-3) times the last one's) against the
#: overshoot of the size kept (a sweep's cost grows as its cube, up to GROWTH^3). Measured on the
#: benchmark's 4-propeller wing (default over floor, three runs): 1.01-1.02 with 1.5 (14, 21 modes
#: tried), 1.34-1.47 with 1.25 (14, 18, 23); the 6- and 16-propeller wings the same within the noise.
GROWTH = 1.5
#: Share of analysis.speed_tolerance that the basis may spend: an onset is reported within half the
#: tolerance of the basis's own (the middle of a bracket one tolerance wide), so that the basis's
#: error, measured against the full order, may take the other half for the answer to stay
#: within the tolerance of the full order. (With the whole tolerance a random variant answered
#: 209.281 m/s against the full order's 209.2705 m/s at tolerance 0.01 m/s.)
BASIS_SHARE = 0.5
#: Precision of the onset refined on the full order, in speed tolerances: fine beside BASIS_SHARE.
CONFIRM_PRECISION = 0.1


@dataclass(frozen=True)
class BasisChoice:
    """The basis an analysis used: modes (None: full order), the full order's modes, the estimate
    (m/s, the largest difference of its first onsets from the full order's; None if not checked)
    and the sizes tried (None: full order)."""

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
        check = f", onsets within {self.estimate:.3g} m/s of full order" if self.estimate is not None else ""
        return f"{size}{check}"


def prepare(model: Model, case: str, search=None, searched: bool = False, speeds: np.ndarray | None = None):
    """The problem to solve for ``model`` and ``case`` with its basis chosen, the choice, and the
    fast search's result on it (None when no search was needed: 'full', a fixed size, or the full
    order reached by the choice; searched: run the search there too, for a caller that needs its
    result anyway).

    search: the critical-speed search run on each size tried (default :func:`dpflutter.analysis.fast.search`),
    called as ``search(problem, speeds)``; speeds: the speeds the problem will be analysed at, m/s
    (default the model's sweep): the basis is confirmed over the same range, from 0 m/s to their top.
    """
    search = fast_search if search is None else search
    problem, choice, result = _choose_basis(model, case, search, speeds)
    if result is None and searched:
        result = search(problem, speeds)
    return problem, choice, result


def _choose_basis(model: Model, case: str, search, speeds: np.ndarray | None):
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
    tracked = full.reduced(model.analysis.tracked_modes).basis_size  # the tracked modes, clusters whole
    size, tried = (n_full if tracked is None else tracked) + MARGIN_MODES, []
    while True:
        problem = full.reduced(size if size < n_full else None)
        if problem.basis_size is None:
            return full, BasisChoice(None, n_full, None, (*tried, None)), None
        tried.append(problem.basis_size)
        result = search(problem, speeds)
        if near_rest(result, tolerance):
            size = n_full  # an instability from about 0 m/s: no basis is checked there, the full order decides
            continue
        error = confirmed(problem, full, result, tolerance)
        if error <= BASIS_SHARE * tolerance:
            return problem, BasisChoice(problem.basis_size, n_full, float(error), tuple(tried)), result
        size = math.ceil(GROWTH * problem.basis_size)


def near_rest(result, tolerance: float) -> bool:
    """Whether a first onset of ``result`` lies within CONFIRM_BRACKET speed tolerances (m/s) of
    0 m/s, where :func:`confirmed`'s bracket around it would reach below 0 m/s."""
    return any(c.speed <= CONFIRM_BRACKET * tolerance for c in (result.flutter, result.divergence) if c is not None)


def lift(basis: Problem, vector: np.ndarray) -> np.ndarray:
    """A state vector of the reduced ``basis`` in the full order's coordinates, [q, q', z].

    q and q' are the modes' shapes times their amplitudes; compressed lag states
    (:func:`dpflutter.solve.reduction.lag_basis`) are expanded to the assembled system's.
    """
    n = basis.solver_system.n
    eta, rate, lag = vector[:n], vector[n : 2 * n], vector[2 * n :]
    if basis.solver_system.lag_expansion is not None:
        lag = basis.solver_system.lag_expansion @ lag
    shapes = basis.vacuum_modes.shapes[:, :n]
    return np.concatenate([shapes @ eta, shapes @ rate, lag])


def confirmed(basis: Problem, full: Problem, result, tolerance: float) -> float:
    """How far the reduced basis's first onsets move on the full order, m/s (inf: not confirmed).

    Each first onset (flutter and divergence) of ``result`` (the basis's search, none of its onsets
    :func:`near_rest`) is refined again on the full order from the basis's root and vector, in a
    bracket of CONFIRM_BRACKET tolerances around it; and the full order must have no growing root
    below the first onset (checked at CONFIRM_SPEEDS of it less one tolerance), else a root it has
    and the basis lacks, or puts later, could come first. inf sends the caller to a larger basis.
    A few inverse iterations and two dense solves: a fraction of a search.
    """
    matrix = full.matrix
    onsets = [c for c in (result.flutter, result.divergence) if c is not None]
    half = CONFIRM_BRACKET * tolerance
    change = 0.0
    for c in onsets:
        bracket_speeds = np.array([c.speed - half, c.speed + half])
        if c.kind == "flutter":
            if c.vector is None:
                return float("inf")
            start, predicted = lift(basis, c.vector), _predicted_root(basis.matrix, c)

            def growth(u: float) -> float:
                found = nearest_eigenvalue(matrix.at(u), predicted(u), start)
                if found is None:
                    raise _Unconfirmed
                return float(relative_growth(found[0]))  # its zero, as the certified search locates an onset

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
    if grows_at(full, CONFIRM_SPEEDS * (first - tolerance)):
        return float("inf")
    return change


def grows_at(problem: Problem, speeds: np.ndarray) -> bool:
    """Whether a root of ``problem`` within its frequency limit certainly grows at one of ``speeds``
    (m/s): its cluster of error disks in Re s > 0, each root with its own error bound, as the
    certified search counts (:meth:`dpflutter.solve.certified.Snapshot.growing`; a stand-in
    stiffness raises a global rounding level far above a low root's own error). Eigenvalues alone
    first: a root that can be counted as growing has Re s > e >= 0 and lies within the limit, or is
    real, |Im s| <= sqrt(e |s|) + e < sqrt(Re s |s|) + Re s; where none may be, no eigenvectors are
    needed for the bounds (roots beyond the limit, neutral within rounding, often have Re s > 0)."""
    matrix = problem.matrix
    values = eigenvalues(matrix, speeds)
    re, im = values.real, np.abs(values.imag)
    if not np.any((re > 0) & ((im <= problem.frequency_limit) | (im <= np.sqrt(np.maximum(re, 0) * np.abs(values)) + re))):
        return False
    return any(s.growing(ANY, problem.frequency_limit).any() for s in snapshots(matrix, speeds))


def _predicted_root(matrix, onset):
    """The reduced basis's flutter root near its onset as a function of speed (m/s -> 1/s): the
    two-sided Rayleigh quotient of the onset's right and left vectors, extended by its first-order
    slope y^H A' x / y^H x (Wilkinson, *The Algebraic Eigenvalue Problem*, sec. 2.8). The shift for
    the full order's inverse iteration: nearer its root than a cluster's other roots are (identical
    propellers' whirl roots lie within 1 % of each other), where i 2 pi f alone lies among them.
    Without a left vector: i 2 pi f."""
    x, y = onset.vector, onset.left
    if y is None:
        return lambda u: complex(0.0, 2 * np.pi * onset.frequency_hz)
    scale = np.vdot(y, x)
    root = np.vdot(y, matrix.at(onset.speed) @ x) / scale
    slope = np.vdot(y, matrix.slope(onset.speed) @ x) / scale
    return lambda u: complex(root + slope * (u - onset.speed))


class _Unconfirmed(Exception):
    """Inverse iteration did not settle on one root: the onset is not confirmed."""


#: Half-width of the bracket, in speed tolerances, in which an onset is refined on the full order.
CONFIRM_BRACKET = 10
#: Shares of (the first onset's speed less one speed tolerance) at which the full order must have
#: no growing root: one tolerance below, a root that the basis lacks or puts later than the full
#: order does, and which grows first there, is seen unless it is within the tolerance of the
#: answer (the 6-propeller wing on 16 modes answered 103.649 m/s, its other whirl root starting
#: at 103.628 m/s on the full order); at half of it, one that grows far below.
CONFIRM_SPEEDS = np.array([0.5, 1.0])
