"""An independent truth for the critical speed: a brute-force sweep of the full-order state matrix.

Nothing of the certified search is used, only the definitions it certifies: the model's full-order
state matrix A(U) (:attr:`dpflutter.analysis.Problem.full_matrix`), a root grows when its real
part exceeds its own rounding error bound (:func:`dpflutter.solve.rounding.rounding_errors`), and
that of every root whose error disk overlaps its own (:func:`dpflutter.solve.rounding.growth_margins`), and
roots above the frequency limit are outside the model. Every eigenvalue is computed at every
speed of a uniform grid from 0 m/s; the lowest onset is the first grid speed where a root grows,
bisected (every eigenvalue at each trial speed) against the grid speed before it. A hump
narrower than the grid step can be missed by this reference (never by a wider one), so the
reference can only be above the truth, never below: a search answer below it is no failure.
"""

from __future__ import annotations

import numpy as np

from dpflutter.analysis import Problem
from dpflutter.solve.rounding import growth_margins, rounding_errors


#: Speeds per batched solve (memory: CHUNK x N^2).
CHUNK = 16


def growing(matrix, speeds: np.ndarray, limit: float) -> np.ndarray:
    """Whether any root grows (within the frequency limit, rad/s) at each of ``speeds`` (m/s).

    A root grows when Re s > e >= 0, so a speed where every eigenvalue (without vectors, the
    cheaper solve) has Re s <= 0 has none; only the others are solved with vectors and errors."""
    out = np.zeros(speeds.size, dtype=bool)
    a_all = matrix.at(speeds)
    values = np.linalg.eigvals(a_all)
    screened = np.any((values.real > 0) & (np.abs(values.imag) <= limit), axis=1)
    for k in np.flatnonzero(screened):
        a = a_all[k]
        values, right = np.linalg.eig(a)
        errors = rounding_errors(a, right, np.linalg.inv(right))
        inside = np.abs(values.imag) <= limit
        out[k] = np.any(inside & (growth_margins(values, errors) > 0))
    return out


def lowest_onset(problem: Problem, top: float, step: float, precision: float = 1e-3) -> float | None:
    """The lowest speed (m/s) in [0, top] where a root of ``problem``'s full-order matrix grows, on a
    grid of ``step`` m/s bisected to ``precision`` m/s (the upper end of the last bracket), or None."""
    matrix, limit = problem.full_matrix, problem.frequency_limit
    speeds = np.linspace(0.0, top, int(np.ceil(top / step)) + 1)
    for start in range(0, speeds.size, CHUNK):
        grows = growing(matrix, speeds[start : start + CHUNK], limit)
        if grows.any():
            break
    else:
        return None
    k = start + int(np.argmax(grows))
    if k == 0:
        return 0.0
    lo, hi = float(speeds[k - 1]), float(speeds[k])
    while hi - lo > precision:
        mid = 0.5 * (lo + hi)
        if growing(matrix, np.array([mid]), limit)[0]:
            hi = mid
        else:
            lo = mid
    return hi
