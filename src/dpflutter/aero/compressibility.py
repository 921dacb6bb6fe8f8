"""Prandtl-Glauert compressibility of the wing's circulatory lift, as functions of the airspeed.

With ``flight.compressibility: prandtl-glauert`` the circulatory strip terms (those proportional
to the lift-curve slope, docs/theory.md sec. 3.2) depend on the Mach number M = U / a:

- strip theory: a0(M) = a0 / beta, beta = sqrt(1 - M^2) (Prandtl-Glauert, 2-D);
- modified strip: the lattice of the planform stretched chordwise by 1/beta (Goethert's rule,
  :mod:`dpflutter.aero.lifting_surface`); its strip matrices A(beta) change with beta in shape,
  not only in size.

The solvers need A(U) = sum_k f_k(U) A_k with fixed matrices. beta A(beta) is smooth in beta
(the 1/beta singularity is factored out), so it is interpolated with Lagrange polynomials on
Chebyshev-Lobatto nodes beta_k of the speed range: A(beta) = sum_k l_k(beta) (beta_k / beta) A(beta_k).
Each node contributes the coefficient :class:`PrandtlGlauert` ``U^p l_k(beta) beta_k / beta``
times the strip matrices solved at that node; it equals U^p exactly at the node. With one node
(strip theory, whose shape does not change) it is U^p / beta(U), the exact 2-D correction.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

#: Lagrange nodes of the modified-strip interpolation in beta. Between the nodes the interpolated
#: aerodynamic matrices of the P2006T differ from a direct lattice solve at the exact Mach number
#: by 3e-5 of their largest entry for a speed range up to Mach 0.91 (4 nodes: 1e-3, 5: 2e-4;
#: tests/coupling/test_modified_strip.py). Each node costs one lattice solve.
MODIFIED_STRIP_NODES = 6


#: Lagrange nodes of the doublet lattice's interpolation in beta: each costs one set of lattice
#: tables. Between the nodes the steady aerodynamic matrix of the P2006T differs from a lattice
#: solved at the exact Mach number by 5e-4 of its largest entry for a speed range up to Mach 0.91
#: (2 nodes: 4e-2, 3: 4e-3, 5: 7e-5; tests/coupling/test_doublet_lattice_system.py).
LATTICE_NODES = 4


def beta(mach: np.ndarray | float) -> np.ndarray:
    """Prandtl-Glauert factor sqrt(1 - M^2); M must be below 1."""
    return np.sqrt(1.0 - np.asarray(mach, dtype=float) ** 2)


def beta_nodes(max_mach: float, count: int) -> tuple[float, ...]:
    """Chebyshev-Lobatto nodes in beta on [beta(max_mach), 1], from 1 (M = 0) down; one node: (1,)."""
    if count == 1:
        return (1.0,)
    lo = float(beta(max_mach))
    t = np.cos(np.pi * np.arange(count) / (count - 1))  # 1 .. -1
    return tuple(float(v) for v in lo + 0.5 * (1.0 - lo) * (1.0 + t))


def node_mach(b: float) -> float:
    """The Mach number of a beta node."""
    return math.sqrt(max(0.0, 1.0 - b * b))


@dataclass(frozen=True)
class PrandtlGlauert:
    """Coefficient f(U) = U^power l_node(beta) beta_node / beta, beta = sqrt(1 - (U / a)^2).

    speed_of_sound: a, m/s; nodes: the beta nodes of the interpolation (their span is the speed
    range of the model). ``circulatory=False`` drops the factor beta_node / beta: for terms that
    change with the Mach number only through the lattice's shape (the collocation point).
    Picklable and comparable, like :class:`dpflutter.solve.parametric.Power`.
    """

    power: int
    speed_of_sound: float
    nodes: tuple[float, ...]
    node: int
    circulatory: bool = True

    def __call__(self, speeds: np.ndarray) -> np.ndarray:
        u = np.asarray(speeds, dtype=float)
        mach = u / self.speed_of_sound
        if np.any(mach >= 1.0):
            raise ValueError(
                f"airspeed {float(np.max(u)):g} m/s is at or above the speed of sound {self.speed_of_sound:g} m/s: "
                "the Prandtl-Glauert correction does not apply"
            )
        b = beta(mach)
        nodes = np.asarray(self.nodes)
        k = self.node
        basis = np.ones_like(b)
        for m, bm in enumerate(nodes):
            if m != k:
                basis = basis * (b - bm) / (nodes[k] - bm)
        scale = nodes[k] / b if self.circulatory else 1.0
        return u**self.power * basis * scale
