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

from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from dpflutter.solve.parametric import ParametricMatrix
from dpflutter.solve.tracking import eigenvalues

#: A root counts as real when |Im| <= this share of |root| (plus an absolute floor, rad/s).
REAL_TOLERANCE, REAL_FLOOR = 1e-7, 1e-9
#: A root counts as growing when Re(root)/|root| exceeds this: rounding noise on undamped
#: roots (about 1e-13 here) must not read as flutter.
GROWTH_THRESHOLD = 1e-9


@dataclass(frozen=True)
class Crossing:
    """One stability change: kind 'flutter' or 'divergence', onset (True) or recovery."""

    kind: str
    speed: float  # m/s
    frequency_hz: float  # 0 for divergence
    mode: int | None  # tracked-mode index (flutter), None for divergence
    onset: bool

    def as_dict(self, names: list[str] | None = None) -> dict:
        return {
            "type": self.kind,
            "speed": self.speed,
            "frequency_hz": self.frequency_hz,
            "mode": self.mode,
            "mode_name": names[self.mode] if (names and self.mode is not None) else None,
            "onset": self.onset,
        }


def is_real(roots: np.ndarray) -> np.ndarray:
    return np.abs(roots.imag) <= REAL_TOLERANCE * np.abs(roots) + REAL_FLOOR


def positive_real_count(roots: np.ndarray) -> np.ndarray:
    """Number of real roots with positive real part, per row of ``roots`` (s, N)."""
    return np.sum(is_real(roots) & (roots.real > 0), axis=-1)


def _growth(roots: np.ndarray | complex) -> np.ndarray:
    """Re(root)/|root| less the noise threshold: positive means growing."""
    roots = np.asarray(roots)
    return roots.real / np.maximum(np.abs(roots), 1e-300) - GROWTH_THRESHOLD


def _tracked_root(matrix: ParametricMatrix, u: float, u0: float, u1: float, r0: complex, r1: complex) -> complex:
    guess = r0 + (r1 - r0) * (u - u0) / (u1 - u0)
    roots = eigenvalues(matrix, np.array([u]))[0]
    return roots[np.argmin(np.abs(roots - guess))]


def flutter_crossings(
    matrix: ParametricMatrix, speeds: np.ndarray, tracked: np.ndarray, tolerance: float
) -> list[Crossing]:
    """Every sign change of Re(root) of every oscillatory tracked root, refined to ``tolerance`` m/s."""
    out = []
    growth = _growth(tracked)
    for mode in range(tracked.shape[1]):
        signs = growth[:, mode] > 0
        for k in np.flatnonzero(signs[1:] != signs[:-1]):
            u0, u1 = speeds[k], speeds[k + 1]
            r0, r1 = tracked[k, mode], tracked[k + 1, mode]
            if is_real(np.array([r0, r1])).any():
                continue  # a real root crossing is a divergence, found below

            def growth_at(u: float) -> float:
                return float(_growth(_tracked_root(matrix, u, u0, u1, r0, r1)))

            speed = _refine(growth_at, u0, u1, growth[k, mode], growth[k + 1, mode], tolerance)
            root = _tracked_root(matrix, speed, u0, u1, r0, r1)
            out.append(Crossing("flutter", speed, abs(root.imag) / (2 * np.pi), mode, bool(signs[k + 1])))
    return out


def determinant_sign(roots: np.ndarray) -> np.ndarray:
    """Sign of det A = prod(roots), per row: conjugate pairs contribute |root|^2 > 0."""
    phase = np.prod(roots / np.where(roots == 0, 1.0, np.abs(roots)), axis=-1).real
    return np.where(np.any(roots == 0, axis=-1), 0.0, np.sign(phase))


def divergence_crossings(
    matrix: ParametricMatrix, speeds: np.ndarray, roots: np.ndarray, tolerance: float
) -> list[Crossing]:
    """Every speed where a real root crosses zero (det A changes sign), refined by bisection."""
    signs = determinant_sign(roots)
    counts = positive_real_count(roots)
    out = []
    for k in np.flatnonzero(signs[1:] * signs[:-1] < 0):

        def sign_at(u: float) -> float:
            return float(determinant_sign(eigenvalues(matrix, np.array([u])))[0])

        speed = _refine(sign_at, speeds[k], speeds[k + 1], signs[k], signs[k + 1], tolerance)
        out.append(Crossing("divergence", speed, 0.0, None, bool(counts[k + 1] >= counts[k])))
    return out


def _refine(f, u0: float, u1: float, f0: float, f1: float, tolerance: float) -> float:
    if f0 == 0:
        return float(u0)
    if f1 == 0 or f0 * f1 > 0:
        return float(u1)
    return float(brentq(f, u0, u1, xtol=0.5 * tolerance))


def first_onset(crossings: list[Crossing], kind: str | None = None) -> Crossing | None:
    """The lowest-speed onset (of ``kind`` if given)."""
    onsets = [c for c in crossings if c.onset and (kind is None or c.kind == kind)]
    return min(onsets, key=lambda c: c.speed) if onsets else None
