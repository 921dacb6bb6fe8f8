"""Mesh of the wing beam: 3-node elements along y, their evaluation points and finite volumes."""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from dpflutter.structure.beam import XI_EVAL, shape_functions

#: Degrees of freedom per node, in this order: translations x, y, z (m), rotations about x, y, z (rad).
DOF_NAMES = ("ux", "uy", "uz", "rx", "ry", "rz")
DOFS_PER_NODE = 6


@dataclass(frozen=True)
class BeamMesh:
    """Uniform mesh of ``elements`` 3-node elements on [0, semi_span] (m); node 0 is the clamped root."""

    semi_span: float
    elements: int

    @cached_property
    def node_y(self) -> np.ndarray:
        """Spanwise node positions, m; middle nodes at element midpoints."""
        return np.linspace(0.0, self.semi_span, 2 * self.elements + 1)

    @property
    def n_nodes(self) -> int:
        return 2 * self.elements + 1

    @cached_property
    def element_nodes(self) -> np.ndarray:
        """Node indices (e, 3) of each element, root to tip."""
        first = 2 * np.arange(self.elements)
        return np.stack([first, first + 1, first + 2], axis=1)

    @cached_property
    def node_positions(self) -> np.ndarray:
        """Node positions (n, 3) in the global frame, m (beam along y)."""
        pos = np.zeros((self.n_nodes, 3))
        pos[:, 1] = self.node_y
        return pos

    @cached_property
    def eval_y(self) -> np.ndarray:
        """Spanwise positions (e, 2) of the evaluation points xi = -+1/sqrt(3), m."""
        y = self.node_y[self.element_nodes]
        return y[:, 1:2] + 0.5 * (y[:, 2:3] - y[:, 0:1]) * XI_EVAL

    @cached_property
    def volume_bounds(self) -> np.ndarray:
        """Finite volume [start, end] (n, 2) owned by each node, m: bounded by evaluation points."""
        cuts = np.concatenate([[0.0], self.eval_y.ravel(), [self.semi_span]])
        return np.stack([cuts[:-1], cuts[1:]], axis=1)

    def locate(self, y: float) -> tuple[np.ndarray, np.ndarray]:
        """Node indices (3,) of the element containing ``y`` (m) and the shape functions there."""
        length = self.semi_span / self.elements
        e = int(min(max(np.floor(y / length), 0), self.elements - 1))
        xi = 2.0 * (y - (e + 0.5) * length) / length
        return self.element_nodes[e], shape_functions(xi)

    def dof_index(self, nodes: np.ndarray) -> np.ndarray:
        """Global DOF indices (len(nodes) * 6,) of the given nodes."""
        return (DOFS_PER_NODE * np.asarray(nodes)[:, None] + np.arange(DOFS_PER_NODE)).ravel()
