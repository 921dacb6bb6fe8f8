"""Quasi-steady strip-theory loads of a whirling propeller (Houbolt & Reed; paper Eqs. 18-20).

Reed's advance ratio mu = V / (Omega R), eta = r / R. The integrals of paper Eq. 20:

    A1  = (c/R) int_0^1 mu^2 / sqrt(mu^2 + eta^2) deta,     A1' = mu A1
    A2' = (c/R) int_0^1 mu^2 eta^2 / sqrt(mu^2 + eta^2) deta
    A3  = (c/R) int_0^1 eta^4 / sqrt(mu^2 + eta^2) deta

and K_a = (a0 / 2) rho (Omega R)^2 R^2 (derived in docs/theory.md from the blade-element lift
dL = 1/2 rho W^2 c a0 dalpha, which confirms the factor). The loads are written on the hub so
that they also follow the wing's motion: with the in-plane relative wind w (m/s; y and z
components) and the disc's angular rate omega_d (rad/s; about y and z),

    F_hub = N_b/2 K_a A1 w / (Omega R)                                 (in-plane force, N)
    M_hub = N_b/2 K_a R [ -A3 omega_d / Omega + s (A2' / mu) w_tilt / (Omega R) ]   (N m)

with w_tilt = V (-psi, theta) the in-plane wind of the tilted disc alone, and s = +1 for a rotor
turning clockwise seen from behind, -1 otherwise. For a pylon pivoting on a rigid wing,
w = V (-psi, theta) - a R (-psi', theta') and the moments about the pivot are exactly paper
Eqs. 18-19. Like the paper, the model leaves out the two cross-damping terms of the full
Houbolt-Reed theory: the in-plane force due to the disc's angular rate and the hub moment due to
the hub's in-plane velocity (both of the A2 = (c/R) int mu eta^2 / sqrt(mu^2 + eta^2) kind);
``tests/coupling/test_propeller.py`` measures them with an independent blade-element sum.

The functions below return the products with Omega written so that they stay finite at
Omega = 0 or V = 0 (for example Omega R^3 A1 = c R int V^2 / W deta, W = sqrt(V^2 + (Omega R eta)^2)).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

_ETA, _WEIGHT = np.polynomial.legendre.leggauss(48)
_ETA, _WEIGHT = 0.5 * (_ETA + 1.0), 0.5 * _WEIGHT  # Gauss-Legendre on [0, 1]


def reed_integrals(mu: np.ndarray, chord_over_radius: float) -> dict[str, np.ndarray]:
    """A1, A1', A2', A3 of paper Eq. 20 by Gauss-Legendre quadrature (48 points), for mu > 0."""
    mu = np.asarray(mu, dtype=float)[..., None]
    root = np.sqrt(mu**2 + _ETA**2)
    a1 = chord_over_radius * np.sum(_WEIGHT * mu**2 / root, axis=-1)
    return {
        "A1": a1,
        "A1p": mu[..., 0] * a1,
        "A2p": chord_over_radius * np.sum(_WEIGHT * mu**2 * _ETA**2 / root, axis=-1),
        "A3": chord_over_radius * np.sum(_WEIGHT * _ETA**4 / root, axis=-1),
    }


def reed_integrals_closed_form(mu: np.ndarray, chord_over_radius: float) -> dict[str, np.ndarray]:
    """The same integrals in closed form (elementary antiderivatives of 1/sqrt, eta^2/sqrt, eta^4/sqrt)."""
    mu = np.asarray(mu, dtype=float)
    s, h = np.sqrt(1.0 + mu**2), np.arcsinh(1.0 / mu)
    i0 = h
    i2 = 0.5 * (s - mu**2 * h)
    i4 = (2.0 - 3.0 * mu**2) * s / 8.0 + 3.0 * mu**4 * h / 8.0
    k = chord_over_radius
    return {"A1": k * mu**2 * i0, "A1p": k * mu**3 * i0, "A2p": k * mu**2 * i2, "A3": k * i4}


@dataclass(frozen=True)
class RotorSpeed:
    """Rotational speed law: fixed ``rpm``, or windmilling at constant advance ratio J = V / (n D)."""

    diameter: float
    rpm: float | None = None
    advance_ratio: float | None = None

    def omega(self, speeds: np.ndarray) -> np.ndarray:
        """Rotational speed, rad/s, at airspeeds ``speeds`` (m/s)."""
        speeds = np.asarray(speeds, dtype=float)
        if self.rpm is not None:
            return np.full(speeds.shape, self.rpm * 2.0 * math.pi / 60.0)
        return 2.0 * math.pi * speeds / (self.advance_ratio * self.diameter)


@dataclass(frozen=True)
class HubLoadCoefficient:
    """Speed-dependent factor of one hub-load term (a picklable coefficient function).

    kind:
      "force"        Omega R^3 A1        = c R int V^2 / W deta          (m^3/s), times w
      "force_angle"  V Omega R^3 A1                                      times the angles
      "damping"      Omega R^5 A3        = c R^5 Omega^2 int eta^4 / W   times omega_d
      "cross_angle"  V Omega R^4 A2' / mu = c R^3 Omega V int V eta^2 / W, times the angles
      "spin"         Omega (rad/s), for the gyroscopic moment
    """

    kind: str
    radius: float
    blade_chord: float
    rotor: RotorSpeed

    def __call__(self, speeds: np.ndarray) -> np.ndarray:
        v = np.asarray(speeds, dtype=float)
        omega = self.rotor.omega(v)
        if self.kind == "spin":
            return omega
        r, c = self.radius, self.blade_chord
        vv, om = v[..., None], omega[..., None]
        w = np.sqrt(vv**2 + (om * r * _ETA) ** 2)
        w = np.where(w > 0, w, np.inf)  # no air speed and no spin: no load
        if self.kind in ("force", "force_angle"):
            value = c * r * np.sum(_WEIGHT * vv**2 / w, axis=-1)
        elif self.kind == "damping":
            return c * r**5 * omega**2 * np.sum(_WEIGHT * _ETA**4 / w, axis=-1)
        elif self.kind == "cross_angle":
            value = c * r**3 * omega * np.sum(_WEIGHT * vv * _ETA**2 / w, axis=-1)
        else:
            raise ValueError(f"unknown hub-load coefficient {self.kind!r}")
        return value * v if self.kind.endswith("_angle") else value
