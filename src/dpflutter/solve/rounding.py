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
    """
    balanced, transform = _balance(a)
    rows = np.argmax(np.abs(transform), axis=0)
    scale = transform[rows, np.arange(rows.size)]  # T = P D: one nonzero per column
    kappa = np.linalg.norm(right[rows] / scale[:, None], axis=0) * np.linalg.norm(left[:, rows] * scale[None, :], axis=1)
    return EPS * np.linalg.norm(balanced) * kappa


def _balance(a: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """xGEBAL's balanced matrix and transformation T (A_b = T^-1 A T), as xGEEV balances."""
    return scipy.linalg.matrix_balance(a, permute=True, scale=True)
