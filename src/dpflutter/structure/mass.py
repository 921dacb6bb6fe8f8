"""Mass and inertia of the wing: distributed mass lumped on the nodes' finite volumes (paper Eq. 15).

Each node carries the rigid-body inertia of the wing slice it owns (its finite volume), about the
node: mass, first moment from the CG offset (chordwise and spanwise) and the inertia tensor, so
that the kinetic energy of the slice moving rigidly with the node is exact. A thin section has
inertia about y (torsion) and z (its chordwise spread), none about x.
"""

from __future__ import annotations

import numpy as np

from dpflutter.structure.beam import skew
from dpflutter.structure.mesh import BeamMesh
from dpflutter.structure.section import WingSections

_GAUSS_X, _GAUSS_W = np.polynomial.legendre.leggauss(3)  # exact for the cubic integrands of a linear taper


def rigid_body_mass(mass: np.ndarray, arm: np.ndarray, inertia: np.ndarray) -> np.ndarray:
    """6x6 mass matrices about a reference point (paper Eq. 15), vectorised.

    mass: (...,) kg; arm: (..., 3) centre of mass relative to the point, m; inertia: (..., 3, 3)
    about the centre of mass, kg m^2. DOFs: translation of the point, rotation of the body.
    """
    s = skew(arm)
    m = np.asarray(mass)[..., None, None]
    out = np.zeros(np.shape(mass) + (6, 6))
    out[..., :3, :3] = m * np.eye(3)
    out[..., :3, 3:] = -m * s
    out[..., 3:, :3] = m * s
    out[..., 3:, 3:] = inertia - m * s @ s
    return out


def lumped_wing_mass(mesh: BeamMesh, sections: WingSections) -> np.ndarray:
    """Per-node 6x6 mass matrices (n_nodes, 6, 6) of the distributed wing mass, about each node."""
    lo, hi = mesh.volume_bounds[:, 0:1], mesh.volume_bounds[:, 1:2]
    y = 0.5 * (lo + hi) + 0.5 * (hi - lo) * _GAUSS_X  # (n, g)
    dm = sections.mass(y) * 0.5 * (hi - lo) * _GAUSS_W  # kg
    arm = np.zeros(y.shape + (3,))
    arm[..., 0] = sections.cg_offset(y)
    arm[..., 1] = y - mesh.node_y[:, None]
    inertia = np.zeros(y.shape + (3, 3))
    i_cg = sections.inertia_cg(y) * 0.5 * (hi - lo) * _GAUSS_W
    inertia[..., 1, 1] = i_cg
    inertia[..., 2, 2] = i_cg
    return rigid_body_mass(dm, arm, inertia).sum(axis=1)
