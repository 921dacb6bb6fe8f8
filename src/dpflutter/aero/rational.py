"""Roger's rational-function approximation of generalised aerodynamic forces, in Laplace form.

Roger, "Airplane math modeling methods for active control design", AGARD CP-228, 1977; the form
of Karpel and of Nastran's RFA documentation. With the non-dimensional Laplace variable
p = s b / U (b a reference semi-chord, m; p = i k on harmonic motion, k = omega b / U):

    Q(p) ~ A0 + A1 p + A2 p^2 + sum_l A_(2+l) p / (p + gamma_l)

A0 = Q(0) exactly, so the steady limit is the lattice's; A1, A2 and the lag matrices are the
least-squares fit (real and imaginary parts, every entry with the same weights; each sample
weighed by 1 / ||Q(i k_n)||) to the sampled Q(i k_n), k_n > 0, for fixed lag poles gamma_l
(reduced, > 0), with A2 symmetric (:func:`roger_fit`). The poles are chosen, not fitted:
:func:`lag_poles` spreads them over the sampled range, so that they depend on the sampling alone
(a design change changes the matrices smoothly, which the field sensitivities need).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class RationalFit:
    """poles: gamma_l (reduced); matrices: (3 + lags, m, m) real, A0, A1, A2, A_(2+l);
    error: largest ||fit - Q(i k)||_F / ||Q(i k)||_F over the samples."""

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


def dissipative_part(a1: np.ndarray) -> np.ndarray:
    """A1 with the positive eigenvalues of its symmetric part removed (set to 0).

    At low airspeed (k -> infinity at any frequency) the air's force on a motion is -q (b/U) A1 p u
    to first order in U: its work on any motion is u^T sym(A1) u times a positive factor, and air
    at rest cannot feed energy into a vibrating wing, so sym(A1) must be negative semi-definite.
    The lattice's own Im Q(i k) / k meets this only to a few per cent (the spline's steps between
    volumes: 0.035 against -5.4 on the Goland wing at k = 2), and a fit can miss it more; a mode of
    such a pattern would grow from 0+ m/s.
    """
    symmetric = 0.5 * (a1 + a1.T)
    values, vectors = np.linalg.eigh(symmetric)
    excess = np.clip(values, 0.0, None)
    return a1 - (vectors * excess) @ vectors.T


def roger_fit(k: np.ndarray, q: np.ndarray, poles: tuple[float, ...], dissipative: bool = False) -> RationalFit:
    """Fit Q sampled at reduced frequencies k (n,), k[0] = 0, q (n, m, m), with lag poles ``poles``.

    Every sample weighs by 1 / ||Q(i k)||_F (the relative error counts, not the growth of Q with
    k). A2 is kept symmetric, as the apparent mass of potential flow is (its kinetic energy is a
    quadratic form of the motion): the symmetric part of Q is fitted with A1, A2 and the lags,
    the skew part with A1 and the lags alone. Without it the fitted mass is skew by 18 % on the
    P2006T and makes a conservative system grow at zero airspeed. ``dissipative``: Q is the
    air's force on a motion: A1 is then made dissipative (:func:`dissipative_part`) and A2 and the
    lag matrices fitted again with it fixed.
    """
    k = np.asarray(k, dtype=float)
    if k[0] != 0.0 or np.any(np.diff(k) <= 0.0):
        raise ValueError("the reduced frequencies must rise from 0")
    steady = q[0].real
    weight = 1.0 / np.linalg.norm(q[1:], axis=(1, 2))
    basis = _basis(k[1:], poles)[:, 1:] * weight[:, None]  # A0 is fixed
    rest = (q[1:] - steady[None]) * weight[:, None, None]
    size = rest.shape[1:]
    count = basis.shape[1]

    def solve(rest: np.ndarray, columns: list[int]) -> np.ndarray:  # coefficients of ``columns``, the others 0
        out = np.zeros((count,) + size)
        for part, sign, kept in ((0.5, 1.0, columns), (0.5, -1.0, [c for c in columns if c != 1])):  # A2 (column 1) symmetric
            target = (part * (rest + sign * np.swapaxes(rest, 1, 2))).reshape(k.size - 1, -1)
            design = np.concatenate([basis[:, kept].real, basis[:, kept].imag])
            out[kept] += np.linalg.lstsq(design, np.concatenate([target.real, target.imag]), rcond=None)[0].reshape(-1, *size)
        return out

    coefficients = solve(rest, list(range(count)))
    if dissipative:  # A1 made dissipative, then A2 and the lags fitted again to what is left
        damping = dissipative_part(coefficients[0])
        coefficients = solve(rest - basis[:, 0, None, None] * damping[None], list(range(1, count)))
        coefficients[0] = damping
    matrices = np.concatenate([steady[None], coefficients])
    fitted = np.einsum("nt,tij->nij", _basis(k[1:], poles), matrices)
    error = float(np.max(np.linalg.norm(fitted - q[1:], axis=(1, 2)) * weight))
    return RationalFit(tuple(poles), matrices, error)
