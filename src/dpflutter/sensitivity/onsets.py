"""The onsets of a design located exactly, and their derivatives with respect to a model field.

An onset is the first flutter or the first divergence crossing of the search
(:func:`dpflutter.analysis.search`), put on Re s = 0 by Newton's method
(:func:`~dpflutter.sensitivity.roots.crossing_point`), plus every other root whose real part
rises through zero within the speed tolerance of it: two onsets "at the same speed" make the
flutter or critical speed a minimum of two smooth functions of p, with a kink there, and the
derivative is then one-sided (docs/theory.md, sec. 8).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dpflutter.analysis.problem import Problem
from dpflutter.analysis.result import FlutterResult
from dpflutter.sensitivity.fields import MatrixSlope
from dpflutter.sensitivity.roots import CrossingPoint, crossing_point, known_triple
from dpflutter.solve.assignment import assignment
from dpflutter.solve.critical import Crossing, is_real, relative_growth
from dpflutter.solve.tracking import eigenvalues

#: One-sided derivatives of a crossing speed that differ by more than this share of the larger
#: are a kink of the field's effect (a propeller or mass exactly on an element boundary, where the
#: shape functions are only C0, changes the slope by O(1)). Smooth fields differ by the relative
#: step times their curvature, at most 2e-4 measured (:data:`dpflutter.sensitivity.fields.STEP`;
#: a forward difference, where no kink can be, gives both sides alike):
#: 1e-2 is 50 x that, and a kink below it moves a derivative by less than 1 %.
KINK = 1e-2
#: ... and whose jump, as an elasticity (% of the speed per % of the field, the field taken at
#: least one SI unit: :func:`dpflutter.sensitivity.fields.field_step`), exceeds this: 100 x the rounding noise of one-sided differences measured on the
#: examples (1e-7), so that a derivative that is zero (EI on the divergence of a strip-theory
#: wing) does not show a "kink" made of rounding.
KINK_FLOOR = 1e-5


@dataclass(frozen=True)
class Onset:
    """A located onset: kind ("flutter"/"divergence"), tracked mode (0-based, None if not tracked),
    the crossing point and the mode's name."""

    kind: str
    mode: int | None
    point: CrossingPoint
    name: str | None

    @property
    def speed(self) -> float:
        return self.point.speed

    @property
    def frequency_hz(self) -> float:
        return abs(self.point.root.value.imag) / (2 * np.pi) if self.kind == "flutter" else 0.0

    @property
    def label(self) -> str:
        mode = f" mode {self.mode + 1}" if self.mode is not None else ""
        return f"{self.kind}{mode} ({self.name})" if self.name else f"{self.kind}{mode}"


def rising_roots(problem: Problem, speeds: np.ndarray, window: float) -> list[np.ndarray]:
    """For each of ``speeds`` (m/s), the roots (Im >= 0, midway) whose real part rises through the
    rounding level between ``speed - window`` and ``speed + window``; the roots at the two ends are
    matched by least total distance. One batched eigenvalue solve for all speeds."""
    matrix = problem.matrix
    ends = np.column_stack([np.maximum(speeds - window, 0.0), speeds + window]).ravel()
    roots = eigenvalues(matrix, ends).reshape(len(speeds), 2, -1)
    rounding = matrix.rounding(ends).reshape(len(speeds), 2)
    out = []
    for (lo, hi), (r_lo, r_hi) in zip(roots, rounding):
        rows, cols = assignment(np.abs(lo[:, None] - hi[None, :]))
        lo, hi = lo[rows], hi[cols]
        rising = (relative_growth(lo, r_lo) <= 0) & (relative_growth(hi, r_hi) > 0)
        middle = 0.5 * (lo + hi)
        out.append(middle[rising & (middle.imag >= 0)])
    return out


def design_onsets(problem: Problem, result: FlutterResult, every: bool = False) -> tuple[list[Onset], list[str]]:
    """The first flutter and divergence onsets of ``result`` located exactly, with every other onset
    within the speed tolerance of each, and warnings for onsets that have no derivative.

    every: locate every onset of ``result`` instead (a full sweep's, :func:`dpflutter.analysis.solve`,
    which holds every crossing: no tie can be missing then).
    """
    tolerance = problem.model.analysis.speed_tolerance
    matrix = problem.matrix
    onsets, warnings = [], []
    if every:
        crossings = [c for c in result.crossings if c.onset]
    else:
        crossings = [c for c in (result.flutter, result.divergence) if c is not None]
    for crossing in [c for c in crossings if c.speed <= tolerance]:
        warnings.append(f"{crossing.kind} at 0 m/s ({result.crossing_name(crossing)}): an instability without "
                        "airflow has no derivative with respect to the model's fields")
    crossings = [c for c in crossings if c.speed > tolerance]
    suspect = [] if every else [c for c in crossings if _tie_suspected(problem, result, c)]
    rising = dict(zip(suspect, rising_roots(problem, np.array([c.speed for c in suspect]), tolerance))) if suspect else {}
    for crossing in crossings:
        others = rising.get(crossing, [])
        a = matrix.at(crossing.speed)
        known = known_triple(a, crossing.vector, crossing.left)  # the search's vectors: no solve
        rounding = matrix.rounding(crossing.speed) if len(others) else None
        found = [(known.value if known is not None else _main_guess(a, crossing), crossing.vector)] + [
            (root, None) for root in others if bool(is_real(root, rounding)) == (crossing.kind == "divergence")
        ]
        for k, (guess, start) in enumerate(found):
            point = crossing_point(matrix, crossing.speed, guess, tolerance, start, first=known if k == 0 else None)
            if point is None:
                if k == 0:
                    warnings.append(f"{crossing.kind} at {crossing.speed:.2f} m/s: the crossing root could not be "
                                    "followed to Re s = 0 (a tangency or a defective root); no derivative")
                continue
            if point.speed <= tolerance:  # the search's onset lay above 0 m/s by its rounding offset only
                if k == 0:
                    warnings.append(f"{crossing.kind} at 0 m/s ({result.crossing_name(crossing)}): an instability without "
                                    "airflow has no derivative with respect to the model's fields")
                continue
            if any(_same_root(point, o.point) for o in onsets):
                continue  # the search's own crossing, found again among the rising roots
            tracked = k == 0
            name = result.crossing_name(crossing) if tracked else problem.participation(point.root.right, point.root.left).name
            onsets.append(Onset(crossing.kind, crossing.mode if tracked else None, point, name))
    return onsets, warnings


def _tie_suspected(problem: Problem, result: FlutterResult, crossing: Crossing) -> bool:
    """Whether another onset may lie within the speed tolerance of a flutter ``crossing``: another
    tracked mode starts to grow in a grid interval of the search (``result``'s speeds) that reaches
    within the tolerance of it, or the crossing lies below the range (no grid there to tell).

    The check costs nothing (the search's roots); only a suspect pays for :func:`rising_roots`.
    A divergence tie (two real roots through zero at once) leaves det A's sign unchanged and is
    not seen by the search either: it is not looked for.
    """
    if crossing.kind != "flutter":
        return False
    speeds, roots = result.speeds, result.roots
    if crossing.speed < speeds[0]:
        return True
    tolerance = problem.model.analysis.speed_tolerance
    growing = relative_growth(roots, problem.matrix.rounding(speeds)[:, None]) > 0
    rising = ~growing[:-1] & growing[1:]
    near = (speeds[:-1] <= crossing.speed + tolerance) & (speeds[1:] >= crossing.speed - tolerance)
    others = np.arange(roots.shape[1]) != crossing.mode
    return bool(np.any(rising[near][:, others]))


#: Two located crossings whose unit eigenvectors share more than this (MAC) are one root found
#: twice: eigenvectors of distinct eigenvalues are independent, and a pair sharing 99 % is so
#: nearly defective that first-order derivatives would not hold anyway.
SAME_ROOT_MAC = 0.99


def _same_root(a: CrossingPoint, b: CrossingPoint) -> bool:
    return abs(np.vdot(a.root.right, b.root.right)) ** 2 > SAME_ROOT_MAC


def _main_guess(a: np.ndarray, crossing: Crossing) -> complex:
    """The crossing root's value at the crossing, where the search left no pair of vectors (``a``:
    the matrix there): the Rayleigh quotient of its unit right eigenvector (flutter), zero
    (divergence: a real root through zero), i 2 pi f without a vector."""
    if crossing.kind == "divergence" or crossing.vector is None:
        return 0.0 if crossing.kind == "divergence" else complex(1j * 2 * np.pi * crossing.frequency_hz)
    v = crossing.vector
    return complex(np.vdot(v, a @ v))


@dataclass(frozen=True)
class OnsetSlope:
    """Derivatives of one onset with respect to one field: of its speed (m/s per unit) and
    frequency (Hz per unit), central and for increasing / decreasing p (None outside the range)."""

    speed: float
    frequency_hz: float
    speed_sides: tuple[float | None, float | None]
    frequency_sides: tuple[float | None, float | None]
    kink: bool = False


def is_kink(plus: float | None, minus: float | None, scale: float, speed: float) -> bool:
    """One-sided speed derivatives (m/s per unit) that disagree by more than KINK of the larger one
    and by more than KINK_FLOOR as elasticities (``scale``: the field's value, or its unit at 0)."""
    if plus is None or minus is None:
        return False
    jump = abs(plus - minus)
    return jump > KINK * max(abs(plus), abs(minus)) and jump * scale / speed > KINK_FLOOR


def onset_slope(onset: Onset, slope: MatrixSlope) -> OnsetSlope:
    """dU*/dp and df/dp of ``onset`` for the field whose dA/dp is ``slope``."""
    u, point = onset.speed, onset.point
    da, da_sides = slope.at(u)
    central = point.root.derivative(da)
    # a forward (or from-the-inside) difference is its own side(s): the same matrix, not differentiated again
    sides = [None if d is None else central if d is da else point.root.derivative(d) for d in da_sides]

    def freq(ds):
        return float(point.frequency_derivative(ds)) if onset.kind == "flutter" else 0.0

    speed_sides = tuple(None if d is None else float(point.speed_derivative(d)) for d in sides)
    scale = max(abs(slope.value), 1.0)  # the field's value, at least one SI unit (as field_step)
    return OnsetSlope(
        float(point.speed_derivative(central)), freq(central), speed_sides,
        tuple(None if d is None else freq(d) for d in sides), is_kink(*speed_sides, scale, u),
    )


@dataclass(frozen=True)
class Slope:
    """Derivative of one quantity with respect to one field.

    value: the derivative (None where there is none: a kink, or no onset); increase / decrease:
    the one-sided derivatives for increasing and decreasing p, and the onset that is the quantity
    on that side (``active_*``); reason: why value is None ("no onset", "switch", "kink") or None.
    """

    value: float | None
    increase: float | None = None
    decrease: float | None = None
    active_increase: str | None = None
    active_decrease: str | None = None
    reason: str | None = None

    def as_dict(self) -> dict:
        return {
            "increase": self.increase, "decrease": self.decrease,
            "active_increase": self.active_increase, "active_decrease": self.active_decrease, "reason": self.reason,
        }


def combine(candidates: list[tuple[Onset, OnsetSlope]], quantity: str) -> Slope:
    """The derivative of the lowest of ``candidates``' speeds (quantity "speed") or of its
    frequency ("frequency_hz"), the candidates being onsets tied within the speed tolerance.

    For small dp > 0 the lowest onset is the one whose speed falls fastest (least dU/dp|_+), for
    dp < 0 the one with the largest dU/dp|_-: those are the active onsets of each side.
    """
    if not candidates:
        return Slope(None, reason="no onset")
    if len(candidates) == 1 and not candidates[0][1].kink:
        onset, s = candidates[0]
        value = getattr(s, quantity)
        return Slope(value, value, value, onset.label, onset.label)

    def sided(s: OnsetSlope, k: int, what: str) -> float:
        """An onset's derivative on side k: its central one where it is smooth (more accurate)."""
        if not s.kink:
            return s.speed if what == "speed" else s.frequency_hz
        return s.speed_sides[k] if what == "speed" else s.frequency_sides[k]

    def side(k: int, pick):
        usable = [(o, s) for o, s in candidates if s.speed_sides[k] is not None]
        if not usable:
            return None, None
        onset, s = pick(usable, key=lambda c: sided(c[1], k, "speed"))
        return sided(s, k, quantity), onset.label

    increase, up = side(0, min)
    decrease, down = side(1, max)
    reason = "switch" if len(candidates) > 1 else "kink"
    return Slope(None, increase, decrease, up, down, reason)


def smooth_minimum(speeds: np.ndarray, rho: float) -> tuple[float, np.ndarray]:
    """-ln(sum exp(-rho V_k)) / rho of onset speeds V_k (m/s; rho in s/m) and its weights dS/dV_k.

    min V - ln(n) / rho <= S <= min V: a smooth, conservative minimum (Kreisselmeier-Steinhauser).
    """
    low = float(np.min(speeds))
    e = np.exp(-rho * (np.asarray(speeds) - low))
    return low - float(np.log(e.sum())) / rho, e / e.sum()
