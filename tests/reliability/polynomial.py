"""A grid-free truth for divergence: the speeds where A(U) is singular, from one eigenvalue problem.

Where every coefficient of A(U) = sum_p U^p A_p is a power of U (windmilling propellers,
incompressible strips), A(U) has a zero eigenvalue exactly at the real eigenvalues U of the
polynomial eigenvalue problem (sum_p U^p A_p) x = 0, whatever their number or parity. Its first
companion linearisation, C z = U B z with z = (x, U x, ..., U^(d-1) x),

    C = [[0, I, ...], ..., [-A_0, -A_1, ..., -A_(d-1)]],  B = diag(I, ..., I, A_d),

is solved by the QZ algorithm (Gohberg, Lancaster & Rodman, *Matrix Polynomials*, 1982, sec. 1.1;
Tisseur & Meerbergen, SIAM Review 43, 2001, sec. 3.4). Infinite eigenvalues (a singular A_d) are
dropped. Nothing of the certified search is used.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg

from dpflutter.solve.parametric import ParametricMatrix, Power


def polynomial_terms(matrix: ParametricMatrix) -> list[np.ndarray] | None:
    """[A_0, ..., A_d] of A(U) = sum_p U^p A_p, or None where a coefficient is not a power of U."""
    if not all(isinstance(f, Power) and f.p >= 0 for f in matrix.coefficients):
        return None
    degree = max(f.p for f in matrix.coefficients)
    terms = [np.zeros(matrix.matrices.shape[1:]) for _ in range(degree + 1)]
    for f, a in zip(matrix.coefficients, matrix.matrices):
        terms[f.p] = terms[f.p] + a
    return terms


def singular_speeds(matrix: ParametricMatrix, top: float) -> np.ndarray | None:
    """The real speeds in (0, top] (m/s, ascending) where A(U) is singular; None if A is not a
    polynomial in U. A speed is real when its imaginary part is within 1e-6 of its modulus (the
    QZ eigenvalues of a real pencil come in conjugate pairs; a real one has a rounding-level
    imaginary part). U = 0 is left out: the aerodynamic lag states do not decay in still air, so
    A(0) is singular whatever the structure (one zero root per lag state)."""
    terms = polynomial_terms(matrix)
    if terms is None:
        return None
    d, n = len(terms) - 1, terms[0].shape[0]
    c = np.zeros((d * n, d * n))
    b = np.eye(d * n)
    for k in range(d - 1):
        c[k * n:(k + 1) * n, (k + 1) * n:(k + 2) * n] = np.eye(n)
    for k in range(d):
        c[(d - 1) * n:, k * n:(k + 1) * n] = -terms[k]
    b[(d - 1) * n:, (d - 1) * n:] = terms[d]
    alpha, beta = scipy.linalg.eig(c, b, right=False, homogeneous_eigvals=True)
    finite = np.abs(beta) > 1e-12 * np.abs(alpha)
    u = alpha[finite] / beta[finite]
    real = np.abs(u.imag) <= 1e-6 * np.maximum(np.abs(u), 1.0)
    speeds = np.sort(u.real[real])
    return speeds[(speeds > 1e-6 * top) & (speeds <= top)]
