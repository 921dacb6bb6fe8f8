"""Each eigenvalue's own rounding error: LAPACK's error bound, from the balanced matrix.

Nothing here knows about wings.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg

EPS = np.finfo(float).eps


def rounding_errors(a: np.ndarray, right: np.ndarray, left: np.ndarray) -> np.ndarray:
    """LAPACK's error bound of each computed eigenvalue of ``a``: eps ||A_b||_F / rcond_i, 1/s.

    The solver (xGEEV) balances A first, A_b = T^-1 A T (xGEBAL, permutation and scaling), and is
    backward stable for A_b: each root is exact for A_b + E, ||E|| ~ eps ||A_b||. Root i then moves
    by at most ||E|| kappa_i, kappa_i = ||T^-1 x_i|| ||y_i T|| / |y_i x_i| its condition number in
    the balanced coordinates (LAPACK Users' Guide, 3rd ed., sec. 4.8.1: EERRBD = EPSMCH ABNRM / RCONDE).
    Balancing divides out a stand-in stiffness's scale (||A_b|| ~ its frequency, not its square),
    and kappa_i is large only for the roots that the stiff coordinates act on: the low roots keep
    their accuracy. Measured at 0 m/s on undamped models (true damping exactly 0), the computed
    |Re s| is at most 0.48 of this bound (docs/reliability.md).

    ``a``, ``right`` and ``left`` (X^-1) are (N, N) or stacks (K, N, N); the errors are (N,) or (K, N).
    """
    a, right, left = (np.asarray(m) for m in (a, right, left))
    single = a.ndim == 2
    a, right, left = (m.reshape((-1,) + m.shape[-2:]) for m in (a, right, left))
    norms, scaling = np.empty(a.shape[0]), np.empty(a.shape[:2])
    for k, matrix in enumerate(a):  # xGEBAL, one matrix a call
        balanced, order, scale = _balance(matrix)
        norms[k] = np.linalg.norm(balanced)
        scaling[k, order] = scale  # T = P D scales original coordinate order[c] by scale[c]
    # ||T^-1 x_i||^2 = sum_r |X_ri|^2 / w_r^2, ||y_i T||^2 = sum_c |Y_ic|^2 w_c^2 (the permutation
    # leaves the norms alone)
    weights = scaling**2
    x2 = np.einsum("kr,kri->ki", 1.0 / weights, np.abs(right) ** 2)
    y2 = np.einsum("kic,kc->ki", np.abs(left) ** 2, weights)
    errors = EPS * norms[:, None] * np.sqrt(x2 * y2)
    return errors[0] if single else errors


def _balance(a: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """xGEBAL's balanced matrix and its transformation T = P D (A_b = T^-1 A T), as xGEEV balances:
    T[order[c], c] = scale[c] (one nonzero per column). The same LAPACK routine as
    ``scipy.linalg.matrix_balance(a, permute=True, scale=True)``, called directly (its argument
    checks cost as much as the routine on these small matrices)."""
    balanced, lo, hi, pivscale, info = _GEBAL(a, scale=1, permute=1)
    if info < 0:
        raise ValueError(f"illegal value in argument {-info} of LAPACK gebal")
    n = a.shape[0]
    scale = np.ones(n)
    scale[lo : hi + 1] = pivscale[lo : hi + 1]
    swaps = pivscale.astype(int) - 1  # xGEBAL's row and column interchanges, 1-based
    order = np.arange(n)  # applied as xGEBAL applies them: from the last row down to hi, then from 0 up to lo
    for j in list(range(n - 1, hi, -1)) + list(range(lo)):
        order[[swaps[j], j]] = order[[j, swaps[j]]]
    return balanced, order, scale


_GEBAL = scipy.linalg.get_lapack_funcs("gebal", (np.zeros(1),))


def overlapping(values: np.ndarray, errors: np.ndarray) -> np.ndarray:
    """(..., N, N) mask of the pairs of roots whose error disks overlap, |s_i - s_j| <= e_i + e_j:
    roots the solve cannot tell apart (every root overlaps itself); values, errors (..., N)."""
    with np.errstate(invalid="ignore"):  # infinite errors (a defective solve): inf - inf
        return np.abs(values[..., :, None] - values[..., None, :]) <= errors[..., :, None] + errors[..., None, :]


def growth_margins(values: np.ndarray, errors: np.ndarray) -> np.ndarray:
    """Re s_i - e_i, the least over root i's cluster: the roots whose error disks |s - s_j| <= e_j
    overlap it, directly or through others. A connected set of k such disks holds exactly k
    eigenvalues of the exact matrix (Bauer-Fike with a continuity argument: Golub & Van Loan,
    *Matrix Computations*, 4th ed., sec. 7.2.2), but which lies where is not known; so a root
    certainly grows (> 0) only when every disk of its cluster lies in Re s > 0. A lone root's
    margin is its own Re s - e. (A stand-in stiffness of 4e14 once gave a cluster of real roots at
    +6 to +14 1/s with errors from 4 to 1.4e4 1/s: noise that a per-root test called growth.)"""
    margins = values.real - errors
    overlap = overlapping(values, errors)
    if overlap.sum() == values.size:  # the usual case: every disk alone
        return margins
    while True:  # the cluster's least margin spreads along overlaps (a few rounds: clusters are small)
        spread = np.min(np.where(overlap, margins[None, :], np.inf), axis=1)
        if np.array_equal(spread, margins):
            return margins
        margins = spread
