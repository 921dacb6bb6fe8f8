"""One eigenvalue near a guess, by inverse iteration: a fraction of the cost of the whole spectrum.

With a fixed shift s, x <- (A - s I)^-1 x converges to the eigenvector of the eigenvalue nearest
s, at the rate |lambda_1 - s| / |lambda_2 - s| (nearest over next-nearest), and
mu = x^H (A - s I)^-1 x (x of unit norm) tends to 1 / (lambda_1 - s). One LU factorisation of
A - s I (O(N^3 / 3), against O(10 N^3) for all eigenvalues) and a few triangular solves. When it
has not converged within ITERATIONS, the nearest eigenvalue is not clearly nearer than the next
(rate above ~0.1) and the answer is None: the caller falls back to the whole spectrum. Nothing
here knows about wings.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg

#: Inverse iterations allowed; converging in this many needs a rate of about 0.1 or better.
ITERATIONS = 12
#: Converged when successive eigenvalue estimates agree to this relative precision.
PRECISION = 1e-12


def nearest_eigenvalue(
    a: np.ndarray, shift: complex, start: np.ndarray | None = None, absolute: float = 0.0
) -> tuple[complex, np.ndarray] | None:
    """The eigenvalue of ``a`` (N, N) nearest ``shift`` and its unit eigenvector, or None.

    start: a starting vector (N,), e.g. the eigenvector at a nearby parameter; default uniform.
    absolute: an absolute precision (units of the eigenvalue) also accepted, for an eigenvalue
    near zero whose relative precision the rounding of ``a`` cannot reach (e.g. its rounding level).
    """
    return _iterate(_shifted_lu(a, shift), shift, start, absolute, 0)


def nearest_eigenpair(
    a: np.ndarray, shift: complex, start: np.ndarray | None = None, absolute: float = 0.0,
    left_start: np.ndarray | None = None,
) -> tuple[complex, np.ndarray, np.ndarray] | None:
    """The eigenvalue of ``a`` nearest ``shift`` with its unit right and left eigenvectors, or None.

    One LU of A - shift I serves both: the left vector is inverse iteration on its conjugate
    transpose (LAPACK getrs with trans = 'C'), as :func:`left_eigenvector` would do with its own LU.
    start: a starting right vector; the left one starts from the right eigenvector found, whose
    component along the left one is 1 / (phi^H psi) by biorthogonality, never zero (its conjugate's
    is conj(phi^T phi) / (phi^H psi), about zero for a circular whirl mode). absolute: as for
    :func:`nearest_eigenvalue`. left_start: a starting left vector instead (the left eigenvector
    at a nearby parameter: fewer steps).
    """
    factors = _shifted_lu(a, shift)
    right = _iterate(factors, shift, start, absolute, 0)
    if right is None:
        return None
    left = _iterate(factors, np.conj(shift), right[1] if left_start is None else left_start, absolute, 2)
    return None if left is None else (right[0], right[1], left[1])


def _iterate(factors, shift: complex, start: np.ndarray | None, absolute: float, trans: int) -> tuple[complex, np.ndarray] | None:
    """Inverse iteration with the LU ``factors`` of A - shift I: on A (trans 0) or on A^H (trans 2,
    whose shift is conj(shift), given so). Returns (eigenvalue, unit vector) or None."""
    lu, piv = factors
    n = lu.shape[0]
    x = np.full(n, n**-0.5, dtype=complex) if start is None else start / np.linalg.norm(start)
    estimate = np.inf
    for _ in range(ITERATIONS):
        y, _info = _GETRS(lu, piv, x, trans=trans)
        mu = np.vdot(x, y)
        if not np.isfinite(mu):
            return None
        x = y / np.linalg.norm(y)
        if mu == 0:  # y orthogonal to the start: no estimate from this step, but y is the better vector
            continue
        previous, estimate = estimate, shift + 1.0 / mu
        if abs(estimate - previous) <= PRECISION * abs(estimate) + absolute:
            return complex(estimate), x
    return None


def _shifted_lu(a: np.ndarray, shift: complex) -> tuple[np.ndarray, np.ndarray]:
    """LU factors of A - shift I, an exactly zero pivot replaced by eps ||A||_1.

    A shift equal to an eigenvalue to the last bit (a refined root) makes A - shift I singular in
    floating point; inverse iteration wants exactly that, and LAPACK's own inverse iteration
    (xLAEIN, Anderson et al., LAPACK Users' Guide, 1999) replaces such a pivot by a perturbation
    of the order of the rounding of A, which changes the computed vector only at that level.
    """
    shifted = a.astype(complex)
    shifted.flat[:: a.shape[0] + 1] -= shift
    lu, piv, info = _GETRF(shifted, overwrite_a=True)
    if info > 0:  # U[info - 1, info - 1] is exactly zero (info < 0 would be a bad argument: none here)
        pivots = np.einsum("ii->i", lu)  # a writable view of U's diagonal
        pivots[pivots == 0] = np.finfo(float).eps * max(np.abs(a).sum(axis=0).max(), np.finfo(float).tiny)
    return lu, piv


#: LAPACK's complex LU and its solve, called directly: ``scipy.linalg.lu_factor``/``lu_solve``
#: spend several times the factorisation of these small matrices (N ~ 50-200) on argument checks.
_GETRF, _GETRS = scipy.linalg.get_lapack_funcs(("getrf", "getrs"), dtype=complex)


def left_eigenvector(
    a: np.ndarray, value: complex, start: np.ndarray | None = None, absolute: float = 0.0
) -> np.ndarray | None:
    """The unit left eigenvector y (y^H a = value y^H) of the eigenvalue of ``a`` nearest ``value``, or None.

    Inverse iteration on a^H with the shift conj(value): its right eigenvector is a's left one.
    absolute: as for :func:`nearest_eigenvalue`.
    """
    found = nearest_eigenvalue(a.conj().T, np.conj(value), start, absolute)
    return None if found is None else found[1]
