"""A smooth flutter and divergence constraint: the KS aggregate of the damping of every root over a set of speeds.

For gradient-based optimisation a critical speed is awkward: it jumps when another mode becomes
the critical one, and has no value where nothing is unstable. The usual constraint in
aeroelastic MDO (Kreisselmeier & Steinhauser, 1979; used for flutter by Jonsson, Mader, Kennedy &
Martins, *Prog. Aerosp. Sci.* 2019) aggregates the damping of all roots at speeds up to the
required one:

    d(s)  = 2 Re s / sqrt(|s|^2 + w_f^2)        (the V-g damping g = 2 Re s / |s|, with |s|
                                                 floored smoothly at w_f, 1/s)
    KS    = max d + ln( sum_ij w_ij exp(rho (d_ij - max d)) ) / rho

over every root i of A(U_j) (both of each conjugate pair) and every speed U_j, with a frequency
window w_ij = w(|Im s_ij|): 1 up to the band edge f_c, a cosine taper to 0 at (1 + TAPER) f_c. Then
KS <= max d + ln(n) / rho (n terms), and KS >= max d over the roots inside the band. It is a
symmetric function of all roots, so no mode tracking is needed and a mode switch changes
nothing; the floor w_f makes a real root that passes through zero (divergence) change d
continuously (g would jump from -2 to +2). The band is that of the modes the analysis tracks:
above it are unresolved kHz modes of the beam and in-plane modes that strip theory does not damp
(|g| ~ 1e-8 .. 1e-4), which would otherwise sit at d ~ 0- in their hundreds and lift KS by
ln(hundreds) / rho however stable the design. KS <= 0 means stable at every speed (to within
ln(n) / rho, on the safe side); KS > 0 that some root grows: flutter or divergence below the
required speed. Its derivative with respect to a field is sum_ij W_ij (dd_ij/dp + (1/rho)
d ln w_ij/dp), W the normalised weights w exp(rho d), with ds_ij/dp = psi^H dA/dp phi / psi^H phi
of each root (left eigenvectors: the rows of the inverse of the right ones). Nothing here knows
about wings.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dpflutter.solve.parametric import ParametricMatrix

#: Width of the window's taper, a share of the band edge: a root leaving the band fades out over
#: 25 % in frequency (smoothly: w is C1), narrow enough to leave out the next modes above the
#: band (the six-propeller wing's edgewise bending, 16.5 Hz, is 1.44 times its 11.4 Hz band edge).
TAPER = 0.25
#: Weights below this share of the largest are left out of the derivative (their terms change KS
#: by less than rounding).
NEGLIGIBLE = 1e-14


def damping(roots: np.ndarray, floor: float) -> np.ndarray:
    """d = 2 Re s / sqrt(|s|^2 + floor^2) (floor in 1/s): the V-g damping where |s| >> floor."""
    return 2 * roots.real / np.sqrt(np.abs(roots) ** 2 + floor**2)


def damping_derivative(roots: np.ndarray, ds: np.ndarray, floor: float) -> np.ndarray:
    """dd for root changes ``ds`` (same shape as ``roots``, or with a leading field axis)."""
    r2 = np.abs(roots) ** 2 + floor**2
    sigma = roots.real
    d_sigma, d_abs2 = ds.real, 2 * (roots.real * ds.real + roots.imag * ds.imag)
    return 2 * d_sigma / np.sqrt(r2) - sigma * d_abs2 / r2**1.5


def window(frequency: np.ndarray, edge: float) -> tuple[np.ndarray, np.ndarray]:
    """w(f) = 1 up to ``edge`` (Hz), a cosine taper to 0 at (1 + TAPER) edge, 0 above; and dw/df (per Hz)."""
    x = np.clip((np.asarray(frequency) / edge - 1.0) / TAPER, 0.0, 1.0)
    inside = (x > 0) & (x < 1)
    return 0.5 * (1 + np.cos(np.pi * x)), np.where(inside, -0.5 * np.pi * np.sin(np.pi * x) / (TAPER * edge), 0.0)


def ks(values: np.ndarray, rho: float, weights: np.ndarray | None = None) -> tuple[float, np.ndarray]:
    """KS aggregate of ``values`` (terms weighted by ``weights`` in [0, 1]) and the normalised
    weights w exp(rho (v - max)) / sum, i.e. dKS/d value; same shape as ``values``."""
    weights = np.ones_like(values) if weights is None else weights
    top = float(values[weights > 0].max())
    e = weights * np.exp(rho * (values - top))
    total = e.sum()
    return top + float(np.log(total)) / rho, e / total


@dataclass(frozen=True)
class DampingAggregate:
    """KS of the damping over ``speeds`` (m/s) and its derivative per field (1 per SI unit)."""

    speeds: np.ndarray
    value: float
    largest: float  # max d inside the band, the aggregate's lower bound
    derivatives: dict[str, float]


def damping_aggregate(
    matrix: ParametricMatrix, speeds: np.ndarray, rho: float, floor: float, band: float, slopes: dict | None = None
) -> DampingAggregate:
    """KS of d over every root of ``matrix`` at ``speeds`` (m/s) in the frequency band ``band`` (Hz,
    the window's edge f_c); slopes: {name: object with ``central(U)`` giving dA/dp at U} for the
    derivatives (e.g. :class:`dpflutter.sensitivity.fields.MatrixSlope`)."""
    roots = DampingRoots.of(matrix, speeds, rho, floor, band)
    return DampingAggregate(roots.speeds, roots.value, roots.largest, roots.derivatives(slopes or {}))


@dataclass(frozen=True)
class DampingRoots:
    """The roots behind a damping aggregate: its value, and what its derivatives need (the
    eigenvectors at the speeds of significant weight), so that a caller can ask for the value
    first and the derivatives later (an optimiser's line search needs no derivatives)."""

    speeds: np.ndarray
    values: np.ndarray  # (speeds, N) roots, 1/s
    vectors: dict  # speed index -> (N, N) right eigenvectors, where a weight is significant
    weights: np.ndarray  # (speeds, N) normalised KS weights
    window_slope: np.ndarray  # d ln w / d f (per Hz) of every root's window weight (0 outside the band)
    rho: float
    floor: float
    value: float
    largest: float  # max d inside the band, the aggregate's lower bound

    @classmethod
    def of(cls, matrix: ParametricMatrix, speeds: np.ndarray, rho: float, floor: float, band: float) -> "DampingRoots":
        """The roots of ``matrix`` at ``speeds`` (m/s) and the KS aggregate of their damping."""
        speeds = np.asarray(speeds, dtype=float)
        matrices = matrix.at(speeds)
        values = np.linalg.eigvals(matrices)
        vectors: dict[int, np.ndarray] = {}  # eigenvectors where the derivative needs them: speeds of significant weight
        while True:
            d = damping(values, floor)
            w, dw = window(np.abs(values.imag) / (2 * np.pi), band)
            value, weights = ks(d, rho, w)
            significant = weights > NEGLIGIBLE * weights.max()
            missing = [j for j in np.flatnonzero(significant.any(axis=1)) if j not in vectors]
            if not missing:
                break
            # the roots of these speeds solved again with their vectors (the same LAPACK driver as
            # every speed would use), and the weights taken again from them
            found, shapes = np.linalg.eig(matrices[missing])
            for j, roots, shape in zip(missing, found, shapes):
                values[j], vectors[j] = roots, shape
        with np.errstate(divide="ignore", invalid="ignore"):
            log_w = np.where(w > 0, dw / np.where(w > 0, w, 1.0), 0.0)  # d ln w / d f (per Hz)
        return cls(speeds, values, vectors, weights, log_w, rho, floor, value, float(d[w == 1].max()))

    def derivatives(self, slopes: dict) -> dict[str, float]:
        """dKS/dp per field: slopes {name: object with ``central(U)`` giving dA/dp at U}."""
        derivatives = {name: 0.0 for name in slopes}
        if not slopes:
            return derivatives
        significant = self.weights > NEGLIGIBLE * self.weights.max()
        for j in np.flatnonzero(significant.any(axis=1)):
            keep = np.flatnonzero(significant[j])
            vectors = self.vectors[j]
            left = np.linalg.inv(vectors)[keep]  # rows: left eigenvectors, scaled so left @ right = I
            right = vectors[:, keep]
            roots = self.values[j, keep]
            log_w = self.window_slope[j, keep] * np.sign(roots.imag) / (2 * np.pi)  # d ln w / d Im s
            for name, slope in slopes.items():
                ds = np.einsum("ki,ij,jk->k", left, slope.central(self.speeds[j]), right)
                dd = damping_derivative(roots, ds, self.floor) + log_w * ds.imag / self.rho
                derivatives[name] += float(self.weights[j, keep] @ dd)
        return derivatives
