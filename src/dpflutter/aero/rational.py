"""Roger's rational-function approximation of generalised aerodynamic forces, in Laplace form.

Roger, "Airplane math modeling methods for active control design", AGARD CP-228, 1977; the form
of Karpel and of Nastran's RFA documentation. With the non-dimensional Laplace variable
p = s b / U (b a reference semi-chord, m; p = i k on harmonic motion, k = omega b / U):

    Q(p) ~ A0 + A1 p + A2 p^2 + sum_l A_(2+l) p / (p + gamma_l)

A0 = Q(0) exactly, so the steady limit is the lattice's; A1, A2 and the lag matrices are the
least-squares fit (real and imaginary parts, every entry with the same weights) to the sampled
Q(i k_n), k_n > 0, for fixed lag poles gamma_l (reduced, > 0). The poles are chosen, not fitted:
:func:`lag_poles` spreads them over the sampled range, so that they depend on the sampling alone
(a design change changes the matrices smoothly, which the field sensitivities need).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class RationalFit:
    """poles: gamma_l (reduced); matrices: (3 + lags, m, m) real, A0, A1, A2, A_(2+l);
    error: largest ||fit - Q||_F over the samples, relative to the largest ||Q(i k)||_F."""

    poles: tuple[float, ...]
    matrices: np.ndarray
    error: float

    def at(self, k: np.ndarray) -> np.ndarray:
        """The fit at reduced frequencies k (n,): (n, m, m) complex."""
        return np.einsum("nt,tij->nij", _basis(np.asarray(k, dtype=float), self.poles), self.matrices)


def _basis(k: np.ndarray, poles: tuple[float, ...]) -> np.ndarray:
    """(n, 3 + lags) complex: 1, p, p^2, p / (p + gamma_l) at p = i k."""
    p = 1j * k[:, None]
    return np.concatenate([np.ones_like(p), p, p**2, p / (p + np.asarray(poles)[None, :])], axis=1)


def lag_poles(k_max: float, count: int) -> tuple[float, ...]:
    """gamma_l = k_max (l / count)^2, l = 1..count: Roger's rule of poles within the sampled range,
    denser at the low frequencies of flutter (for 3 poles: 0.11, 0.44, 1.0 k_max)."""
    return tuple(float(k_max * (l / count) ** 2) for l in range(1, count + 1))


def roger_fit(k: np.ndarray, q: np.ndarray, poles: tuple[float, ...]) -> RationalFit:
    """Fit Q sampled at reduced frequencies k (n,), k[0] = 0, q (n, m, m), with lag poles ``poles``."""
    k = np.asarray(k, dtype=float)
    if k[0] != 0.0 or np.any(np.diff(k) <= 0.0):
        raise ValueError("the reduced frequencies must rise from 0")
    steady = q[0].real
    basis = _basis(k[1:], poles)[:, 1:]  # A0 is fixed
    design = np.concatenate([basis.real, basis.imag])  # (2 (n - 1), 2 + lags)
    rest = (q[1:] - steady[None]).reshape(k.size - 1, -1)
    target = np.concatenate([rest.real, rest.imag])
    coefficients = np.linalg.lstsq(design, target, rcond=None)[0]
    matrices = np.concatenate([steady[None], coefficients.reshape(-1, *steady.shape)])
    fit = RationalFit(tuple(poles), matrices, 0.0)
    scale = np.max(np.linalg.norm(q, axis=(1, 2)))
    error = float(np.max(np.linalg.norm(fit.at(k) - q, axis=(1, 2))) / scale)
    return RationalFit(tuple(poles), matrices, error)
