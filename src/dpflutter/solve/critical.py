"""Critical speeds: zero crossings of stability "events", bracketed on a grid, refined by root finding.

Like the events of ``scipy.integrate.solve_ivp``: each event is a scalar function of the speed
whose sign change marks an instability; it is located on the sweep grid and refined with
Brent's method to the requested speed tolerance.

- flutter: the real part of a tracked oscillatory root crosses zero (onset when it rises through
  zero, recovery when it falls back: hump modes give both);
- divergence: a real root crosses zero. det A(U) is the product of the eigenvalues and changes
  sign exactly when a real root does, so the number of real positive roots changes there.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from dpflutter.solve.bracket import bracketed_root
from dpflutter.solve.parametric import ParametricMatrix
from dpflutter.solve.inverse import left_eigenvector, nearest_eigenpair, nearest_eigenvalue
from dpflutter.solve.tracking import nearest_root

#: Trial speeds per batched determinant evaluation when refining a divergence bracket.
SECTIONS = 16


@dataclass(frozen=True)
class Crossing:
    """One stability change: kind 'flutter' or 'divergence', onset (True) or recovery.

    vector, left: the unit right and left eigenvectors (state space) of the root that crosses, at
    the crossing speed (left: y^H A = s y^H).
    """

    kind: str
    speed: float  # m/s
    frequency_hz: float  # 0 for divergence
    mode: int | None  # tracked-mode index (flutter), None for divergence
    onset: bool
    vector: np.ndarray | None = field(default=None, compare=False, repr=False)
    left: np.ndarray | None = field(default=None, compare=False, repr=False)

    def as_dict(self, names: list[str] | None = None) -> dict:
        """JSON-ready; ``mode`` is numbered from 1 like every mode number a user sees."""
        return {
            "type": self.kind,
            "speed": self.speed,
            "frequency_hz": self.frequency_hz,
            "mode": None if self.mode is None else self.mode + 1,
            "mode_name": names[self.mode] if (names and self.mode is not None) else None,
            "onset": self.onset,
        }


def is_real(roots: np.ndarray, rounding: np.ndarray | float = 0.0) -> np.ndarray:
    """Roots that cannot be told from real: |Im| <= sqrt(r |root|) + r, r the rounding level (1/s).

    A real double root (two roots meeting on the real axis) splits under a perturbation r into a
    pair +-sqrt(r |root|) i: that, not r itself, is how far rounding can move a root off the axis.
    """
    roots = np.asarray(roots)
    return np.abs(roots.imag) <= np.sqrt(rounding * np.abs(roots)) + rounding


def positive_real_count(roots: np.ndarray, rounding: np.ndarray | float = 0.0) -> np.ndarray:
    """Number of real roots with a real part above rounding, per row of ``roots`` (s, N); rounding (s,)."""
    r = np.asarray(rounding)[..., None] if np.ndim(rounding) else rounding
    return np.sum(is_real(roots, r) & (roots.real > r), axis=-1)


def relative_growth(roots: np.ndarray | complex, rounding: np.ndarray | float = 0.0) -> np.ndarray:
    """(Re(root) - rounding)/|root|: positive means growing by more than rounding can explain."""
    roots = np.asarray(roots)
    return (roots.real - rounding) / np.maximum(np.abs(roots), 1e-300)


def flutter_crossings(
    matrix: ParametricMatrix, speeds: np.ndarray, tracked: np.ndarray, tolerance: float,
    vectors: np.ndarray | None = None,
) -> list[Crossing]:
    """Every sign change of Re(root) of every tracked root that is complex where it crosses,
    refined to ``tolerance`` m/s.

    A root that is real at one end of the interval is refined too, and the crossing decides: a
    pair can grow and then turn into two real roots before the next speed (flutter), or a real
    root pass through zero (divergence, found from det A: :func:`flutter_crossing` returns None).
    vectors: the tracked roots' unit eigenvectors (s, N, m), if known: the refinement's trial
    roots are then found by inverse iteration from them (one LU each), not by dense solves.
    """
    out = []
    rounding = matrix.rounding(speeds)
    growth = relative_growth(tracked, rounding[:, None])
    for mode in range(tracked.shape[1]):
        signs = growth[:, mode] > 0
        for k in np.flatnonzero(signs[1:] != signs[:-1]):
            u0, u1 = speeds[k], speeds[k + 1]
            r0, r1 = tracked[k, mode], tracked[k + 1, mode]
            start = None if vectors is None else vectors[k, :, mode]
            root_at = interpolated_root(matrix, (u0, u1), (r0, r1), start)
            bracket = (u0, u1, growth[k, mode], growth[k + 1, mode])
            crossing = flutter_crossing(matrix, root_at, bracket, mode, bool(signs[k + 1]), tolerance)
            if crossing is not None:
                out.append(crossing)
    return out


def interpolated_root(
    matrix: ParametricMatrix, speeds: tuple[float, float], roots: tuple[complex, complex], start: np.ndarray | None
) -> Callable[[float], complex]:
    """The root at speed u (m/s) between ``speeds`` that continues ``roots`` (its values there): the
    eigenvalue nearest their linear interpolation, by inverse iteration from ``start`` (a unit
    eigenvector nearby; None: the whole spectrum), or from the whole spectrum when that fails."""
    (u0, u1), (r0, r1) = speeds, roots

    def root_at(u: float) -> complex:
        guess = r0 + (r1 - r0) * (u - u0) / (u1 - u0)
        found = None if start is None else nearest_eigenvalue(matrix.at(u), guess, start)
        return found[0] if found is not None else nearest_root(matrix, u, guess)

    return root_at


def flutter_crossing(
    matrix: ParametricMatrix, root_at: Callable[[float], complex], bracket: tuple, mode: int, onset: bool,
    tolerance: float,
) -> Crossing | None:
    """Refine one flutter crossing: root of the growth of ``root_at(u)`` (the tracked root at u).

    bracket: (u0, u1, growth at u0, growth at u1), speeds in m/s, growths of opposite sign.
    None when the root is real where its growth changes sign: a tracked mode that turned real
    between grid points crosses zero as a real root, which is a divergence (found from det A).
    """
    u0, u1, g0, g1 = bracket
    speed = _refine(lambda u: float(relative_growth(root_at(u), matrix.rounding(u))), u0, u1, g0, g1, tolerance)
    root = root_at(speed)
    if is_real(root, matrix.rounding(speed)):
        return None
    a = matrix.at(speed)
    vector, left = _vectors(a, root)
    return Crossing("flutter", speed, abs(root.imag) / (2 * np.pi), mode, onset, vector, left)


def determinant_sign(roots: np.ndarray) -> np.ndarray:
    """Sign of det A = prod(roots), per row: conjugate pairs contribute |root|^2 > 0."""
    phase = np.prod(roots / np.where(roots == 0, 1.0, np.abs(roots)), axis=-1).real
    return np.where(np.any(roots == 0, axis=-1), 0.0, np.sign(phase))


def divergence_crossings(
    matrix: ParametricMatrix, speeds: np.ndarray, roots: np.ndarray, tolerance: float
) -> list[Crossing]:
    """Every speed where a real root crosses zero (det A changes sign), refined by bisection."""
    signs = determinant_sign(roots)
    counts = positive_real_count(roots, matrix.rounding(speeds))
    return [
        divergence_crossing(matrix, (speeds[k], speeds[k + 1], signs[k], signs[k + 1]), bool(counts[k + 1] >= counts[k]), tolerance)
        for k in np.flatnonzero(signs[1:] * signs[:-1] < 0)
    ]


def divergence_crossing(matrix: ParametricMatrix, bracket: tuple, onset: bool, tolerance: float) -> Crossing:
    """Refine one sign change of det A(U) to ``tolerance``; bracket: (u0, u1, sign at u0, sign at u1), m/s.

    Multisection: each round evaluates the sign at SECTIONS interior speeds in one batched LU
    and keeps the first sub-interval where it changes, so a 2 m/s bracket needs two rounds.
    """
    u0, u1, s0, _ = bracket
    while u1 - u0 > tolerance:
        trial = np.linspace(u0, u1, SECTIONS + 2)[1:-1]
        changed = np.flatnonzero(matrix.determinant_sign(trial) != s0)
        j = changed[0] if changed.size else SECTIONS
        u0, u1 = (trial[j - 1] if j > 0 else u0), (trial[j] if j < SECTIONS else u1)
    speed = float(0.5 * (u0 + u1))
    a = matrix.at(speed)
    vector, left = _vectors(a, 0.0)  # of the real root passing through zero
    return Crossing("divergence", speed, 0.0, None, onset, vector, left)


def _vectors(a: np.ndarray, root: complex) -> tuple[np.ndarray | None, np.ndarray | None]:
    """Unit right and left eigenvectors of the eigenvalue of ``a`` nearest ``root`` (one LU for
    both), or None for one inverse iteration could not single out."""
    found = nearest_eigenpair(a, root)
    return (found[1], found[2]) if found is not None else (None, left_eigenvector(a, root))


def _refine(f, u0: float, u1: float, f0: float, f1: float, tolerance: float) -> float:
    if f0 == 0:
        return float(u0)
    if f1 == 0 or f0 * f1 > 0:
        return float(u1)
    return bracketed_root(f, u0, u1, 0.5 * tolerance, f0, f1)


def first_onset(crossings: list[Crossing], kind: str | None = None) -> Crossing | None:
    """The lowest-speed onset (of ``kind`` if given)."""
    onsets = [c for c in crossings if c.onset and (kind is None or c.kind == kind)]
    return min(onsets, key=lambda c: c.speed) if onsets else None
