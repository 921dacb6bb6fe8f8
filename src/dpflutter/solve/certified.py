"""The first onset of an instability, certified by counting: no growing root missed between speeds.

One principle (docs/theory.md, sec. 6, "The certified onset"). At every speed the search evaluates,
every eigenvalue of the state matrix A(U) is computed, each with its own rounding error, and the
roots that grow beyond that error are counted, a real root one by one, a conjugate pair once.
Before the first onset of a kind that count is zero at every evaluated speed, so the first
evaluated speed where it is not zero closes a bracket of the onset. Between two evaluated speeds
each root's damping r(U) = Re s(U) is bounded from its values, slopes r' and curvatures r'' at
both ends (first- and second-order eigenvalue perturbation theory): with |r''| <= K on the
interval,

    r(u0 + d) <= min(r0 + r0' d + K d^2 / 2,  r1 - r1' (h - d) + K (h - d)^2 / 2),

and an interval where that bound can reach the growth threshold is bisected, down to the speed
tolerance. K is CURVATURE_SAFETY times the largest curvature seen at the ends, of the root
itself and of the cubic Hermite interpolant through the end values and slopes: an interval over
which the curvature grows beyond that (a hump far narrower than the interval, away from both
ends) is not bounded; that, and humps narrower than the speed tolerance, is what the count does
not guarantee.

A conjugate pair complex at both ends may meet the real axis inside, diverge and part again:
(Im s)^2 is smooth through the meeting point and is bounded the same way (:class:`Bounds`). The
first growth of any root, of either kind, is searched on its own: it is the critical speed.

Rounding: each root has its own error bound, LAPACK's (:func:`rounding_errors`): the backward
error of the balanced matrix times the root's condition number. A huge stand-in stiffness then
raises the error of the roots it acts on, not that of the low roots.

Roots above a frequency limit (the aerodynamic model's range of validity) are not counted: their
growth is reported as outside the model, never as an onset. Nothing here knows about wings.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from dpflutter.solve.bracket import bracketed_root
from dpflutter.solve.inverse import nearest_eigenpair, nearest_eigenvalue
from dpflutter.solve.parametric import ParametricMatrix
from dpflutter.solve.rounding import growth_margins, overlapping, rounding_errors

#: K, the curvature bound of a root's damping between two evaluated speeds, is this many times the
#: largest curvature at the ends (the root's own and the Hermite interpolant's): room for the
#: curvature to grow across the interval without the bound failing.
CURVATURE_SAFETY = 2.0
#: Speeds per batched eigen solve (memory: chunk x N^2 complex numbers).
CHUNK = 32
KINDS = ("flutter", "divergence")
#: Any root that grows, of either kind: the critical speed's own search.
ANY = "any"


@dataclass(frozen=True)
class Snapshot:
    """Every eigenvalue of A(U) at one speed (m/s) with what the certification needs.

    values (N,), 1/s; right (N, N): unit right eigenvectors (columns); left (N, N): rows y_i of
    X^-1 (y_i A = s_i y_i, y_i x_i = 1); slopes, curvatures (N,): ds/dU (1/s per m/s) and
    d^2s/dU^2 (1/s per (m/s)^2); errors (N,): each root's rounding error bound, 1/s.
    """

    speed: float
    values: np.ndarray
    right: np.ndarray
    left: np.ndarray
    slopes: np.ndarray
    curvatures: np.ndarray
    errors: np.ndarray

    def growing(self, kind: str, limit: float) -> np.ndarray:
        """Mask (N,) of the roots of ``kind`` ('flutter': complex, upper half; 'divergence': real;
        'any': either) that certainly grow (their error disks' cluster in Re s > 0), at or below ``limit`` (rad/s)."""
        return self.of_kind(kind, limit) & (self.margins > 0)

    @cached_property
    def margins(self) -> np.ndarray:
        """How certainly each root grows, 1/s (> 0: it does): :func:`growth_margins`."""
        return growth_margins(self.values, self.errors)

    def of_kind(self, kind: str, limit: float) -> np.ndarray:
        """Mask (N,) of the roots of ``kind`` within the frequency limit (rad/s)."""
        real = self.real
        if kind == "divergence":
            return real
        flutter = ~real & (self.values.imag > 0) & (self.values.imag <= limit)
        return flutter | real if kind == ANY else flutter

    def kind_of(self, i: int) -> str:
        """'divergence' for a real root i, else 'flutter'."""
        return "divergence" if self.real[i] else "flutter"

    @cached_property
    def real_tolerance(self) -> np.ndarray:
        """The |Im s| (1/s) below which each root cannot be told from real (:attr:`real`)."""
        e = self.errors
        return np.sqrt(e * np.abs(self.values)) + e

    @cached_property
    def real(self) -> np.ndarray:
        """Roots that cannot be told from real: |Im| <= sqrt(e |s|) + e, e the root's error (a real
        double root splits into +-sqrt(e |s|) i under a perturbation e)."""
        return np.abs(self.values.imag) <= self.real_tolerance

    @cached_property
    def upper(self) -> np.ndarray:
        """One root of each conjugate pair (Im > 0) and every real root."""
        return self.real | (self.values.imag > 0)

    def unit_left(self, i: int) -> np.ndarray:
        """The unit left eigenvector y of root i in the convention y^H A = s y^H."""
        y = np.conj(self.left[i])
        return y / np.linalg.norm(y)


def snapshots(matrix: ParametricMatrix, speeds: np.ndarray) -> list[Snapshot]:
    """:class:`Snapshot` of ``matrix`` at each of ``speeds`` (m/s), batched LAPACK calls.

    Slopes s_i' = y_i A' x_i and curvatures s_i'' = y_i A'' x_i + 2 sum_{j != i} (y_i A' x_j)(y_j A' x_i)
    / (s_i - s_j) (Wilkinson, *The Algebraic Eigenvalue Problem*, 1965, sec. 2.8-2.10; second-order
    perturbation), over the roots j the solve can tell from i; errors: :func:`rounding_errors`.
    A root whose eigenvector matrix is singular (defective) gets infinite slope, curvature and error:
    it is neither counted as growing nor trusted in a bound.
    """
    speeds = np.atleast_1d(np.asarray(speeds, dtype=float))
    out = []
    for start in range(0, speeds.size, CHUNK):
        u = speeds[start : start + CHUNK]
        a = matrix.at(u)
        values, right = np.linalg.eig(a)
        out.extend(_snapshots(u, a, values, right, matrix.slope(u), matrix.curvature(u)))
    return out


def _snapshots(speeds, a, values, right, first, second) -> list[Snapshot]:
    """The snapshots of one batch: stacks (K, N, N) of A, its eigenvectors, A' and A'' and the (K, N)
    eigenvalues, every product on the whole stack at once."""
    left, solved = _inverses(right)
    if solved.all():
        errors = rounding_errors(a, right, left)
    else:
        errors = np.full(values.shape, np.inf)
        if solved.any():
            errors[solved] = rounding_errors(a[solved], right[solved], left[solved])
    coupling = left @ _times(first, right)  # P_ij = y_i A' x_j
    slopes = np.diagonal(coupling, axis1=1, axis2=2).copy()
    gaps = values[:, :, None] - values[:, None, :]
    degenerate = overlapping(values, errors)
    diagonal = np.eye(values.shape[1], dtype=bool)
    degenerate &= ~diagonal
    gaps[degenerate | diagonal] = np.inf
    curvatures = np.einsum("kij,kji->ki", left, _times(second, right)) + 2 * np.sum(coupling * np.swapaxes(coupling, 1, 2) / gaps, axis=2)
    out = []
    for k, speed in enumerate(speeds.tolist()):
        if not solved[k]:  # defective: neither counted as growing nor trusted in a bound
            slopes[k] = curvatures[k] = np.inf
        elif degenerate[k].any():
            _degenerate(degenerate[k], slopes[k], curvatures[k])
        out.append(Snapshot(speed, values[k], right[k], left[k], slopes[k], curvatures[k], errors[k]))
    return out


def _times(m: np.ndarray, x: np.ndarray) -> np.ndarray:
    """m @ x, as real products where m is real and x complex (a quarter of the flops)."""
    if np.iscomplexobj(m) or not np.iscomplexobj(x):
        return m @ x
    x = np.ascontiguousarray(x)
    return (m @ x.view(float)).view(complex)


def _inverses(right: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """X^-1 of each eigenvector matrix of the stack (K, N, N), and a mask (K,) of those that are
    invertible (NaN for the others: a defective solve)."""
    try:
        return np.linalg.inv(right), np.ones(right.shape[0], dtype=bool)
    except np.linalg.LinAlgError:
        left = np.full_like(right, np.nan)
        solved = np.zeros(right.shape[0], dtype=bool)
        for k, x in enumerate(right):
            try:
                left[k], solved[k] = np.linalg.inv(x), True
            except np.linalg.LinAlgError:
                pass
        return left, solved


def _degenerate(degenerate: np.ndarray, slopes: np.ndarray, curvatures: np.ndarray) -> None:
    """Roots that the solve cannot tell apart (a cluster: identical strips' lag roots, identical
    propellers at 0 m/s) have eigenvectors that are any basis of the cluster's space, so y_i A' x_i
    is not the slope of any one branch (those are the eigenvalues of the cluster's block of
    Y A' X: degenerate perturbation theory) and which branch continues which root is known only
    from the next speed. Their slopes are left unknown (NaN: the bound takes the secant of the
    matched roots) and their curvatures to the interpolant: in place."""
    members = degenerate.any(axis=1)
    slopes[members] = np.nan
    curvatures[members] = 0.0


@dataclass(frozen=True)
class Onset:
    """The first onset of one kind, located to the speed tolerance.

    bracket: (u0, u1), m/s, with no root of the kind growing at u0 and ``root`` (1/s) growing at
    u1; speed: its middle (within half the tolerance of the onset); vector, left: the root's unit
    right and left state eigenvectors at u1 (left: y^H A = s y^H).
    """

    kind: str
    bracket: tuple[float, float]
    root: complex
    vector: np.ndarray = field(repr=False)
    left: np.ndarray = field(repr=False)

    @property
    def speed(self) -> float:
        return 0.5 * (self.bracket[0] + self.bracket[1])

    @property
    def frequency_hz(self) -> float:
        return 0.0 if self.kind == "divergence" else abs(self.root.imag) / (2 * np.pi)


@dataclass(frozen=True)
class Outside:
    """A root above the frequency limit that grows at ``speed`` (m/s): outside the aerodynamic model."""

    speed: float
    frequency_hz: float


@dataclass
class Certified:
    """The first flutter and divergence onsets (None: none up to the top speed), the growth seen
    beyond the frequency limit (the lowest), and every snapshot evaluated, by speed (m/s)."""

    flutter: Onset | None
    divergence: Onset | None
    outside: Outside | None
    evaluated: dict[float, Snapshot]


class CertifiedSearch:
    """The certified first onsets of ``matrix`` over ``grid`` (m/s, ascending, from 0).

    tolerance: the speed tolerance, m/s (the width to which onsets are bracketed and below which
    an interval is not bisected further); limit: the frequency limit, rad/s (inf: none).
    known: snapshots already evaluated, by speed.
    """

    def __init__(self, matrix: ParametricMatrix, grid: np.ndarray, tolerance: float, limit: float = np.inf,
                 known: dict[float, Snapshot] | None = None):
        self.matrix, self.tolerance, self.limit = matrix, float(tolerance), float(limit)
        self.grid = np.asarray(grid, dtype=float)
        self.evaluated: dict[float, Snapshot] = dict(known or {})
        self._bounds: dict[tuple, Bounds] = {}
        self._crossings: dict[tuple, Onset | None] = {}  # each kind's search locates the same crossing
        self._at_many(self.grid)

    def _at_many(self, speeds: np.ndarray) -> None:
        missing = np.array([u for u in speeds if float(u) not in self.evaluated])
        if missing.size:
            for s in snapshots(self.matrix, missing):
                self.evaluated[s.speed] = s

    def at(self, speed: float) -> Snapshot:
        speed = float(speed)
        if speed not in self.evaluated:
            self.evaluated[speed] = snapshots(self.matrix, np.array([speed]))[0]
        return self.evaluated[speed]

    def run(self) -> Certified:
        """Both kinds' first onsets, and the lowest growth beyond the frequency limit.

        The first growth of any root is searched first, on its own: it is the critical speed,
        whatever the kinds do inside an interval (a conjugate pair that meets the real axis and
        diverges before it parts again is complex at both ends). It is then the first onset of its
        root's kind, unless that kind's own search found one lower."""
        first = self.first(ANY)
        onsets = {kind: self.first(kind) for kind in KINDS}
        if first is not None:
            own = onsets[first.kind]
            if own is None or own.speed > first.speed:
                onsets[first.kind] = first
        return Certified(onsets["flutter"], onsets["divergence"], self.outside(), self.evaluated)

    def first(self, kind: str) -> Onset | None:
        """The first onset of ``kind`` over the grid, bracketed to the tolerance (module docstring)."""
        if self.at(self.grid[0]).growing(kind, self.limit).any():
            return self._onset(kind, self.grid[0], self.grid[0])
        for u0, u1 in zip(self.grid[:-1], self.grid[1:]):
            found = self._visit(kind, float(u0), float(u1))
            if found is not None:
                return found
        return None

    def _visit(self, kind: str, u0: float, u1: float) -> Onset | None:
        """The first onset of ``kind`` in (u0, u1], where none grows at u0; None if the count and
        the damping bounds show none."""
        end = self.at(u1)
        wide = u1 - u0 > self.tolerance
        if end.growing(kind, self.limit).any():
            if not wide:
                return self._onset(kind, u0, u1)
            located = self._located(kind, u0, u1)
            if located is not None:
                return located
        elif not (wide and self.suspect(kind, u0, u1)):
            return None
        middle = 0.5 * (u0 + u1)
        return self._visit(kind, u0, middle) or self._visit(kind, middle, u1)

    def _located(self, kind: str, u0: float, u1: float) -> Onset | None:
        """The onset in (u0, u1] from one root's crossing: of the roots that grow at u1, are of
        ``kind`` at both ends and rise monotonically across the interval (the slope stays positive
        within the curvature bound), the one whose damping's secant crosses zero first is located
        by Brent's method, to (lo, hi]. Nothing grows in (u0, lo] if the damping bounds over it show
        no other root reaching growth; else that interval is visited in turn (count and bounds),
        and an onset found there comes first. None where no root qualifies: the caller bisects.
        Many roots growing at once (identical propellers) thus cost one crossing, not one each."""
        a, b = self.at(u0), self.at(u1)
        growing = np.flatnonzero(b.growing(kind, self.limit))
        bounds = self.bounds(u0, u1).of(kind)
        h = u1 - u0
        rising = (np.isin(bounds.right, growing) & a.of_kind(kind, self.limit)[bounds.left]
                  & (np.minimum(bounds.slopes0, bounds.slopes1) - bounds.curvature * h > 0))
        at = np.flatnonzero(rising)
        if at.size == 0:
            return None
        r0, r1 = a.values.real[bounds.left], b.values.real[bounds.right]
        with np.errstate(divide="ignore", invalid="ignore"):
            m = at[np.argmin(np.nan_to_num(-r0[at] / (r1[at] - r0[at]), nan=np.inf))]  # the secant's first zero
        found = self.crossing(a, b, bounds.left[m], bounds.right[m], bounds.threshold[m])
        if found is None:
            return None
        lo = found.bracket[0]
        if lo <= u0:
            return found
        others = np.ones(bounds.left.size, dtype=bool)
        others[m] = False
        below = (_two_sided(r0[others], r1[others], bounds.slopes0[others], bounds.slopes1[others],
                            bounds.curvature[others], h, lo - u0) - bounds.threshold[others] + bounds.parting[others])
        if np.all(_finite(below) <= 0) and not np.any(bounds.lone > 0):
            return found
        return self._visit(kind, u0, lo) or found

    def crossing(self, a: Snapshot, b: Snapshot, i: int, j: int, threshold: float) -> Onset | None:
        """:meth:`_crossing`, once per root and interval."""
        key = (a.speed, b.speed, int(i), int(j))
        if key not in self._crossings:
            self._crossings[key] = self._crossing(a, b, i, j, threshold)
        return self._crossings[key]

    def _crossing(self, a: Snapshot, b: Snapshot, i: int, j: int, threshold: float) -> Onset | None:
        """Where root i of ``a`` (root j of ``b``) crosses zero damping, by Brent's method on its
        damping followed by inverse iteration (one LU a speed); None where inverse iteration loses it."""
        u0, u1 = a.speed, b.speed
        r0, r1 = a.values[i], b.values[j]
        matrix, start = self.matrix, a.right[:, i]

        def root_at(u: float) -> complex:
            found = nearest_eigenvalue(matrix.at(u), r0 + (r1 - r0) * (u - u0) / (u1 - u0), start, threshold)
            if found is None:
                raise _Lost
            return found[0]

        # zero damping, or where growth becomes certain for a root that is neutral within its error at
        # u0 (its damping there, when above the threshold: the interval's threshold is the smaller
        # end error, and the root does not grow at u0 by its own)
        level = 0.0 if r0.real < 0 else max(threshold, r0.real)
        if not r1.real > level:
            return None  # no crossing of that level to locate: the caller bisects
        try:
            speed = bracketed_root(lambda u: root_at(u).real - level, u0, u1, 0.25 * self.tolerance,
                                   r0.real - level, r1.real - level)
            pair = nearest_eigenpair(matrix.at(speed), root_at(speed), start)
        except _Lost:
            return None
        if pair is None:
            return None
        half = 0.5 * self.tolerance
        return Onset(b.kind_of(j), (max(u0, speed - half), min(u1, speed + half)), complex(pair[0]), pair[1], pair[2])

    def _onset(self, kind: str, u0: float, u1: float) -> Onset:
        end = self.at(u1)
        growing = np.flatnonzero(end.growing(kind, self.limit))
        i = growing[np.argmax(end.values.real[growing] / np.abs(end.values[growing]))]
        right = end.right[:, i] / np.linalg.norm(end.right[:, i])
        return Onset(end.kind_of(i), (u0, u1), complex(end.values[i]), right, end.unit_left(i))

    def suspect(self, kind: str, u0: float, u1: float) -> bool:
        """Whether a root of ``kind`` may grow somewhere inside (u0, u1) by the damping bound."""
        return self.bounds(u0, u1).of(kind).any()

    def bounds(self, u0: float, u1: float) -> "Bounds":
        """The damping bounds over (u0, u1), computed once per interval."""
        key = (u0, u1)
        if key not in self._bounds:
            self._bounds[key] = Bounds(self.at(u0), self.at(u1), self.limit)
        return self._bounds[key]

    def outside(self) -> Outside | None:
        """The lowest evaluated speed at which a complex root above the frequency limit grows."""
        if not np.isfinite(self.limit):
            return None
        for speed in sorted(self.evaluated):
            s = self.evaluated[speed]
            beyond = ~s.real & (s.values.imag > self.limit) & (s.margins > 0)
            if beyond.any():
                return Outside(speed, float(s.values.imag[beyond].min()) / (2 * np.pi))
        return None


def match(a: Snapshot, b: Snapshot) -> tuple[np.ndarray, np.ndarray]:
    """Indices (i, j) pairing the upper roots of ``a`` with those of ``b``, greedily by the distance of
    b's roots from a's first-order prediction s + s' h (nearest pairs first). A wrong pair only costs
    a bisection: its values and slopes disagree, so its curvature bound is large."""
    ia, ib = np.flatnonzero(a.upper), np.flatnonzero(b.upper)
    h = b.speed - a.speed
    slopes = np.where(np.isfinite(a.slopes[ia]), a.slopes[ia], 0.0)
    cost = np.abs((a.values[ia] + slopes * h)[:, None] - b.values[ib][None, :])
    rows, cols = _greedy(cost)
    return ia[rows], ib[cols]


def _greedy(cost: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Rows and columns of a greedy matching of the (r, c) ``cost``: pairs taken cheapest first,
    each row and column once, until min(r, c) pairs are made."""
    best = np.argmin(cost, axis=1) if cost.shape[0] <= cost.shape[1] else None
    if best is not None and np.unique(best).size == best.size:  # the usual case: no row wants another's column
        return np.arange(cost.shape[0]), best
    rows, cols = np.unravel_index(np.argsort(cost, axis=None), cost.shape)
    used_rows, used_cols, pairs = set(), set(), []
    for r, c in zip(rows.tolist(), cols.tolist()):
        if r not in used_rows and c not in used_cols:
            used_rows.add(r)
            used_cols.add(c)
            pairs.append((r, c))
            if len(pairs) == min(cost.shape):
                break
    pairs.sort()
    index = np.array(pairs, dtype=np.intp).reshape(-1, 2)
    return index[:, 0], index[:, 1]


class Bounds:
    """For each root at either end of the interval a.speed..b.speed: the most its damping Re s can
    exceed its growth threshold inside the interval (1/s; > 0: it may grow there), and of which
    kinds it may be there; :meth:`of` selects one kind.

    Matched roots (:func:`match`; ``left``, ``right``: their indices at a and b) are bounded by the
    two one-sided quadratic bounds of the module docstring (``growth``, with their ``threshold``,
    end slopes of the damping and curvature bound K). A conjugate pair may also meet the real axis
    inside and part into two real roots m +- sqrt(-q): q = (Im s)^2 is smooth through the meeting
    point (it is -(s1 - s2)^2 / 4, where Im s has a square-root branch), so its lower bound q_min by
    the same quadratic bound says whether it can, and the real roots' damping is then at most the
    pair's bound plus sqrt(-q_min) (``parting``). A root left unmatched (a pair meeting or leaving the
    real axis between the snapshots' roots) is bounded by its own end's bound alone, over the whole
    interval (``lone``). A defective root (infinite slope) is unbounded.
    """

    def __init__(self, a: Snapshot, b: Snapshot, limit: float):
        self.a, self.b, self.limit = a, b, limit
        h = b.speed - a.speed
        self.left, self.right = i, j = match(a, b)
        s0, s1 = a.values[i], b.values[j]
        secant = (s1 - s0) / h
        # the slopes of a degenerate root (NaN) are taken as the secant's
        d0 = np.where(np.isnan(a.slopes[i]), secant, a.slopes[i])
        d1 = np.where(np.isnan(b.slopes[j]), secant, b.slopes[j])
        c0, c1 = a.curvatures[i], b.curvatures[j]
        self.slopes0, self.slopes1 = d0.real, d1.real
        upper, self.curvature = _upper_bound(s0.real, s1.real, d0.real, d1.real, c0.real, c1.real, h)
        # growth inside is Re s > e there, e unknown between the ends: the smaller end's
        self.threshold = np.minimum(a.errors[i], b.errors[j])
        self.growth = _finite(upper - self.threshold)
        # q = (Im s)^2, its slope 2 Im Im' and curvature 2 (Im'^2 + Im Im''): the least q inside
        q_min = -_upper_bound(-s0.imag**2, -s1.imag**2, -2 * s0.imag * d0.imag, -2 * s1.imag * d1.imag,
                              -2 * (d0.imag**2 + s0.imag * c0.imag), -2 * (d1.imag**2 + s1.imag * c1.imag), h)[0]
        q_min = np.where(np.isnan(q_min), -np.inf, q_min)
        tolerance = np.maximum(a.real_tolerance[i], b.real_tolerance[j])
        self.meets_axis = ~a.real[i] & ~b.real[j] & (q_min <= tolerance**2)
        self.parting = np.sqrt(np.maximum(0.0, -q_min))  # what parting into m +- sqrt(-q) adds
        self.in_range = q_min <= limit**2  # its frequency may fall within the limit inside
        self.lone = {}
        for end, s, used in (("a", a, i), ("b", b, j)):
            alone = s.upper.copy()
            alone[used] = False
            index = np.flatnonzero(alone)
            self.lone[end] = (s, index, _finite(_one_sided(s, index, h)))

    def of(self, kind: str) -> "KindBounds":
        """The bounds of the roots that may be of ``kind`` inside the interval."""
        a, b, i, j, limit = self.a, self.b, self.left, self.right, self.limit
        at_ends = a.of_kind(kind, limit)[i] | b.of_kind(kind, limit)[j]
        complex_inside = ~a.real[i] & ~b.real[j] & self.in_range
        if kind == "divergence":
            relevant = at_ends | self.meets_axis
        elif kind == "flutter":
            relevant = at_ends | complex_inside
        else:
            relevant = at_ends | complex_inside | self.meets_axis
        extra = np.where(self.meets_axis & (kind != "flutter"), self.parting, 0.0)  # a pair may part into real roots
        lone = [bound[s.of_kind(kind, limit)[index]] for s, index, bound in self.lone.values()]
        return KindBounds(i[relevant], j[relevant], self.slopes0[relevant], self.slopes1[relevant],
                          self.curvature[relevant], self.threshold[relevant], (self.growth + extra)[relevant],
                          extra[relevant], np.concatenate(lone))


@dataclass(frozen=True)
class KindBounds:
    """:class:`Bounds` of the roots that may be of one kind inside an interval: matched roots'
    indices at both ends, end slopes of the damping (1/s per m/s), curvature bound K, growth
    threshold (1/s) and bound above it (``paired``), of which ``parting`` (1/s) is what a pair that
    may part into two real roots inside adds (sqrt(-q_min), else 0), and the unmatched roots'
    bounds (``lone``)."""

    left: np.ndarray
    right: np.ndarray
    slopes0: np.ndarray
    slopes1: np.ndarray
    curvature: np.ndarray
    threshold: np.ndarray
    paired: np.ndarray
    parting: np.ndarray
    lone: np.ndarray

    def any(self) -> bool:
        """Whether any root may grow inside."""
        return bool(np.any(self.paired > 0) or np.any(self.lone > 0))


def _upper_bound(v0, v1, d0, d1, c0, c1, h) -> tuple[np.ndarray, np.ndarray]:
    """The most a function with end values v, slopes d and curvatures c can reach over an interval h,
    and its curvature bound K: CURVATURE_SAFETY times the largest of the end curvatures and of the
    cubic Hermite interpolant's through the end values and slopes."""
    secant = (v1 - v0) / h
    hermite0 = (6 * secant - 4 * d0 - 2 * d1) / h
    hermite1 = (-6 * secant + 2 * d0 + 4 * d1) / h
    k = CURVATURE_SAFETY * np.maximum(np.maximum(np.abs(c0), np.abs(c1)), np.maximum(np.abs(hermite0), np.abs(hermite1)))
    return _two_sided(v0, v1, d0, d1, k, h), k


def _finite(bounds: np.ndarray) -> np.ndarray:
    """NaN bounds (a defective root's) are unbounded: inf."""
    return np.where(np.isnan(bounds), np.inf, bounds)


class _Lost(Exception):
    """Inverse iteration did not settle on the root being located."""


def _two_sided(r0, r1, d0, d1, k, h, width=None) -> np.ndarray:
    """max over d in [0, w] of min(P0(d), P1(d)), P0 = r0 + d0 d + k d^2/2, P1 = r1 - d1 (h - d) + k (h - d)^2/2,
    w = ``width`` (default h: the whole interval).

    Both are convex in d and P0 - P1 is linear in d, so the maximum of their minimum is at an end
    or where they cross (an exact maximum, no sampling)."""
    w = h if width is None else width
    def p0(d):
        return r0 + d0 * d + 0.5 * k * d * d

    def p1(d):
        return r1 - d1 * (h - d) + 0.5 * k * (h - d) ** 2

    ends = np.maximum(np.minimum(p0(0.0), p1(0.0)), np.minimum(p0(w), p1(w)))
    # P0 - P1 = c + m d
    c = r0 - r1 + d1 * h - 0.5 * k * h * h
    m = d0 - d1 + k * h
    with np.errstate(divide="ignore", invalid="ignore"):
        cross = np.clip(np.where(m != 0, -c / m, 0.0), 0.0, w)
    return np.maximum(ends, np.minimum(p0(cross), p1(cross)))


def _one_sided(s: Snapshot, index: np.ndarray, h: float) -> np.ndarray:
    """The bound of roots ``index`` of ``s`` over an interval of length h from their own end only:
    r + |r'| h + CURVATURE_SAFETY |r''| h^2 / 2 less the threshold (forward or backward alike)."""
    r = s.values.real[index]
    return r + np.abs(s.slopes.real[index]) * h + 0.5 * CURVATURE_SAFETY * np.abs(s.curvatures.real[index]) * h * h - s.errors[index]
