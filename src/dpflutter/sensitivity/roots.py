"""First-order derivatives of one eigenvalue of a parametric matrix, and the speed where its real part is zero.

For a simple eigenvalue s of A, with right eigenvector phi (A phi = s phi) and left eigenvector
psi (psi^H A = s psi^H), a perturbation dA moves it by

    ds = psi^H dA phi / (psi^H phi)

(first-order perturbation theory; Wilkinson, *The Algebraic Eigenvalue Problem*, 1965, sec. 2.8;
Golub & Van Loan, *Matrix Computations*, sec. 7.2.2). Both vectors come from inverse iteration with
one shift (:mod:`dpflutter.solve.inverse`): on A for phi, on A^H with the conjugate shift for psi. A crossing is a speed U* where Re s(U*) = 0 (flutter: a complex root;
divergence: a real root through zero); Newton's method on Re s(U), with the slope from the same
formula and dA/dU, locates it to rounding from a bracket refined to a tolerance. Nothing here
knows about wings.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np
import scipy.linalg

from dpflutter.solve.inverse import nearest_eigenpair
from dpflutter.solve.parametric import ParametricMatrix

#: A shift that is exactly an eigenvalue (A - s I singular to the last bit) is moved by this share
#: of its size and tried again: inverse iteration needs a shift near the eigenvalue, not on it.
SHIFT_OFFSET = 1e-10
#: Newton steps allowed to put Re s on zero; from a bracket refined by Brent's method one is
#: enough (quadratic convergence, :func:`crossing_point`), and one more evaluation gives the
#: vectors at the crossing.
NEWTON_STEPS = 8


@dataclass(frozen=True)
class Eigentriple:
    """A simple eigenvalue (1/s) with its unit right and left eigenvectors (N,)."""

    value: complex
    right: np.ndarray
    left: np.ndarray

    def derivative(self, da: np.ndarray) -> np.ndarray | complex:
        """ds for a matrix perturbation ``da`` (N, N), or one per matrix of a stack (k, N, N)."""
        return (np.asarray(da) @ self.right) @ self.left.conj() / np.vdot(self.left, self.right)  # psi^H dA phi, by BLAS


def eigentriple(
    a: np.ndarray, guess: complex, start: np.ndarray | None = None, absolute: float = 0.0,
    left_start: np.ndarray | None = None,
) -> Eigentriple | None:
    """The eigenvalue of ``a`` nearest ``guess`` with both eigenvectors, or None when inverse iteration
    cannot single it out (:mod:`dpflutter.solve.inverse`). start, left_start: starting right and
    left vectors; absolute: precision (1/s) enough for a root near zero, e.g. the rounding level of ``a``.

    The value returned is the two-sided Rayleigh quotient psi^H A phi / psi^H phi, exact to second
    order in the vectors' errors.
    """
    for shift in (guess, guess + SHIFT_OFFSET * max(abs(guess), 1.0)):
        with warnings.catch_warnings(), np.errstate(invalid="ignore", divide="ignore"):
            warnings.simplefilter("ignore", scipy.linalg.LinAlgWarning)  # a shift that is exactly an eigenvalue
            found = nearest_eigenpair(a, shift, start, absolute, left_start)
        if found is not None and np.all(np.isfinite(found[1])) and np.all(np.isfinite(found[2])):
            return known_triple(a, found[1], found[2])
    return None


def known_triple(a: np.ndarray, right: np.ndarray | None, left: np.ndarray | None) -> Eigentriple | None:
    """The eigentriple of ``a`` from its known unit right and left eigenvectors (None if either is
    missing): the value is their two-sided Rayleigh quotient, as :func:`eigentriple` gives it."""
    if right is None or left is None or not (np.all(np.isfinite(right)) and np.all(np.isfinite(left))):
        return None
    return Eigentriple(complex(np.vdot(left, a @ right) / np.vdot(left, right)), right, left)


@dataclass(frozen=True)
class CrossingPoint:
    """Where Re s = 0: speed (m/s), the root's eigentriple and ds/dU (1/s per m/s) there."""

    speed: float
    root: Eigentriple
    speed_slope: complex

    def speed_derivative(self, ds: np.ndarray | complex) -> np.ndarray | float:
        """dU*/dp = -Re(ds/dp) / Re(ds/dU) for root perturbations ``ds`` = ds/dp (implicit function theorem)."""
        return -np.real(ds) / self.speed_slope.real

    def frequency_derivative(self, ds: np.ndarray | complex) -> np.ndarray | float:
        """d f/dp (Hz per unit p) at the moving crossing: f = |Im s| / 2 pi, s followed along U*(p)."""
        total = ds + self.speed_slope * self.speed_derivative(ds)
        return np.sign(self.root.value.imag) * np.imag(total) / (2 * np.pi)


def crossing_point(
    matrix: ParametricMatrix, speed: float, guess: complex, window: float, start: np.ndarray | None = None,
    precision: float | None = None, first: Eigentriple | None = None,
) -> CrossingPoint | None:
    """Newton's method on Re s(U) = 0 from ``speed`` (m/s) for the root nearest ``guess`` there.

    window: the crossing must lie within this distance (m/s) of ``speed`` (the bracket it was
    refined in), plus rounding / |d Re s/dU|: a search's onset is where Re s exceeds the rounding
    level of the eigenvalues (:func:`dpflutter.solve.critical.relative_growth`), that far above
    Re s = 0 (7e-6 m/s on a full-order Goland variant, seven times a 1e-6 m/s tolerance); None
    when it does not, when Re s does not change with U (a tangency), or when inverse iteration
    cannot follow the root. precision (m/s, default ``window``): a step at most
    this long is the last. Newton's method converges quadratically, so one step from a bracket
    refined to the tolerance leaves an error ~ step^2 |Re s''| / |Re s'| (2e-11 and 1e-8 m/s for
    the P2006T's flutter and divergence at the default 0.01 m/s); the root, its vectors and its
    slope are then evaluated there, at the crossing (derivatives taken where the search stopped,
    up to 0.005 m/s away, were 0.25 % off for the P2006T's divergence), and the speed is corrected
    by the Newton step found there (an error of order rounding). first: the root's eigentriple at
    ``speed`` if already known (a search's crossing carries both vectors), which saves one.
    """
    precision = window if precision is None else precision
    u = float(speed)
    last, left = False, None
    for _ in range(NEWTON_STEPS):
        rounding = float(matrix.rounding(u))
        root, first = (first, None) if first is not None else (eigentriple(matrix.at(u), guess, start, rounding, left), None)
        if root is None:
            return None
        slope = complex(matrix.weights(u, derivative=True) @ root.derivative(matrix.matrices))  # ds/dU, term by term
        if slope.real == 0.0:
            return None
        step = -root.value.real / slope.real
        if last:  # one more (free) Newton step for the speed: its error squares again
            return CrossingPoint(u + step, root, slope)
        if abs(u + step - speed) > window + rounding / abs(slope.real):
            return None  # beyond the bracket, widened by where the search puts an onset (below)
        last = abs(step) <= precision or abs(root.value.real) <= rounding
        u, guess, start, left = u + step, root.value + slope * step, root.right, root.left
    return None
