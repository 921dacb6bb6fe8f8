"""Global stiffness and mass of the clamped wing beam, and attachment of bodies to it."""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from dpflutter.model.schema import Wing
from dpflutter.solve.constraints import ConstraintBasis, constraint_basis
from dpflutter.structure.beam import element_constraints, element_stiffness, skew
from dpflutter.structure.mass import lumped_wing_mass, rigid_body_mass
from dpflutter.structure.mesh import DOF_NAMES, DOFS_PER_NODE, BeamMesh
from dpflutter.structure.modes import Modes, natural_modes
from dpflutter.structure.section import WingSections


def assemble(blocks: np.ndarray, dofs: np.ndarray, size: int) -> np.ndarray:
    """Sum element blocks (e, k, k) into a dense (size, size) matrix at DOF indices (e, k)."""
    out = np.zeros((size, size))
    rows = np.broadcast_to(dofs[:, :, None], blocks.shape)
    cols = np.broadcast_to(dofs[:, None, :], blocks.shape)
    np.add.at(out, (rows, cols), blocks)
    return out


def _element_geometry(mesh: BeamMesh, sections: WingSections):
    """Node positions (e, 3, 3), material frames (e, 2, 3, 3), offsets (e, 2, 3) and DOF indices (e, 18)."""
    nodes = mesh.node_positions[mesh.element_nodes]
    rot = np.broadcast_to(sections.material_rotation(), (mesh.elements, 2, 3, 3))
    offset = np.broadcast_to(sections.material_offset(), (mesh.elements, 2, 3))
    dofs = mesh.dof_index(mesh.element_nodes.ravel()).reshape(mesh.elements, 18)
    return nodes, rot, offset, dofs


def _kept(cache: dict, key: tuple, build, size: int):
    """``cache[key]``, built by ``build()`` if absent; the cache keeps its ``size`` newest entries
    (first in, first out). For caches keyed on data that an ``lru_cache`` cannot hash."""
    if key not in cache:
        cache[key] = build()
        while len(cache) > size:
            cache.pop(next(iter(cache)))
    return cache[key]


#: Assembled beam stiffnesses kept by :func:`beam_stiffness`, keyed on the very numbers they are
#: computed from (mesh, law at the evaluation points, material frame): a new wing that differs in
#: mass, centre of gravity or aerodynamics only (a sensitivity's or a study's next model) reuses
#: the assembly, about half of a wing structure's cost. The last STIFFNESS_CACHE are kept.
STIFFNESS_CACHE = 8
_STIFFNESSES: dict[tuple, np.ndarray] = {}


def beam_stiffness(mesh: BeamMesh, sections: WingSections) -> np.ndarray:
    """Global stiffness of all nodes (6 n, 6 n), N/m, N, N m/rad, paper Eq. 14 assembled.

    Rigid components of the law contribute nothing here: see :func:`beam_constraints`. The
    result is shared (cached): read-only.
    """
    nodes, rot, offset, dofs = _element_geometry(mesh, sections)
    law = sections.law(mesh.eval_y)
    key = (mesh.semi_span, mesh.elements, law.tobytes(), rot.tobytes(), offset.tobytes())  # tobytes: C order, copied

    def build() -> np.ndarray:
        k = assemble(element_stiffness(nodes, rot, law, offset), dofs, DOFS_PER_NODE * mesh.n_nodes)
        k.flags.writeable = False
        return k

    return _kept(_STIFFNESSES, key, build, STIFFNESS_CACHE)


def clear_stiffness_cache() -> None:
    """Forget the assembled stiffnesses of :func:`beam_stiffness` (a benchmark's new design)."""
    _STIFFNESSES.clear()


def beam_constraints(mesh: BeamMesh, sections: WingSections) -> tuple[np.ndarray, np.ndarray]:
    """Constraint rows C (k, 6 n) and reaction loads G (6 n, k) of the rigid law components, all nodes.

    k = 2 x (rigid components) per element (:func:`dpflutter.structure.beam.element_constraints`).
    """
    nodes, rot, offset, dofs = _element_geometry(mesh, sections)
    strain, reaction = element_constraints(nodes, rot, offset, sections.rigid_components())
    per = strain.shape[1]
    size = DOFS_PER_NODE * mesh.n_nodes
    c = np.zeros((mesh.elements * per, size))
    g = np.zeros((size, mesh.elements * per))
    rows = np.arange(mesh.elements * per).reshape(mesh.elements, per)
    c[rows[:, :, None], dofs[:, None, :]] = strain
    g[dofs[:, :, None], rows[:, None, :]] = reaction
    return c, g


def point_attachment(mesh: BeamMesh, y: float, arm: np.ndarray) -> np.ndarray:
    """Kinematic map (6, 6 n) from all nodal DOFs to [displacement, rotation] of a body point.

    The body is rigidly attached to the beam reference line at span ``y`` (m), its point at
    ``arm`` (m, global) from the reference line. The reference-line motion there is interpolated
    with the element's shape functions (paper Eq. 12), so a body between nodes loads all three
    nodes of its element consistently, and one on a node loads that node only.
    """
    nodes, n = mesh.locate(y)
    t = np.zeros((6, DOFS_PER_NODE * mesh.n_nodes))
    block = np.zeros((6, 6))
    block[:3, :3] = np.eye(3)
    block[:3, 3:] = -skew(np.asarray(arm, dtype=float))
    block[3:, 3:] = np.eye(3)
    for node, weight in zip(nodes, n):
        t[:, DOFS_PER_NODE * node : DOFS_PER_NODE * (node + 1)] += weight * block
    return t


def free_dofs(mesh: BeamMesh) -> np.ndarray:
    """Indices of the free DOFs of ``mesh``: all but the clamped root node's."""
    return np.arange(DOFS_PER_NODE, DOFS_PER_NODE * mesh.n_nodes)


def free_attachment(mesh: BeamMesh, y: float, arm: np.ndarray) -> np.ndarray:
    """:func:`point_attachment` restricted to the free DOFs (:func:`free_dofs`), (6, n)."""
    return point_attachment(mesh, y, arm)[:, free_dofs(mesh)]


#: The constraint bases depend on the geometry only (mesh, material frame, which law components
#: are rigid), not on stiffness or mass values: the last CONSTRAINT_CACHE are kept, so that studies
#: and sensitivities that change stiffnesses or masses do not rebuild them (a third of a build).
CONSTRAINT_CACHE = 8
_CONSTRAINTS: dict[tuple, ConstraintBasis] = {}


@dataclass(frozen=True)
class WingStructure:
    """Stiffness and mass of the wing with its point masses, on the free (unclamped) DOFs."""

    wing: Wing

    @cached_property
    def mesh(self) -> BeamMesh:
        return BeamMesh(self.wing.semi_span, self.wing.elements)

    @cached_property
    def sections(self) -> WingSections:
        return WingSections(self.wing)

    @cached_property
    def free(self) -> np.ndarray:
        """Indices of the free DOFs: all but the clamped root node (:func:`free_dofs`)."""
        return free_dofs(self.mesh)

    @property
    def size(self) -> int:
        return self.free.size

    @cached_property
    def labels(self) -> list[str]:
        """One label per free DOF, e.g. ``node3.uz``."""
        return [f"node{i // DOFS_PER_NODE}.{DOF_NAMES[i % DOFS_PER_NODE]}" for i in self.free]

    @cached_property
    def stiffness(self) -> np.ndarray:
        """Stiffness on the free DOFs (n, n); not symmetric (finite-volume element).

        With rigid law components this is the flexible part only; :attr:`constraint` completes it.
        """
        k = beam_stiffness(self.mesh, self.sections)
        return k[np.ix_(self.free, self.free)]

    @cached_property
    def constraint(self) -> ConstraintBasis | None:
        """Bases that eliminate the rigid components (axial, shear) exactly on the free DOFs, or None.

        The wing's coordinates are then r with q = right @ r (a subset of the free DOFs: ``kept``),
        and its equations are premultiplied by left^T (:mod:`dpflutter.solve.constraints`).
        """
        rigid = self.sections.rigid_components()
        if not rigid.any():
            return None
        w = self.wing
        key = (w.semi_span, w.elements, w.material_frame, tuple(rigid))

        def build() -> ConstraintBasis:
            c, g = beam_constraints(self.mesh, self.sections)
            return constraint_basis(c[:, self.free], g[self.free])

        return _kept(_CONSTRAINTS, key, build, CONSTRAINT_CACHE)

    @property
    def expansion(self) -> np.ndarray:
        """Z (size, n): the free DOFs from the wing's own coordinates (identity when nothing is rigid)."""
        return np.eye(self.size) if self.constraint is None else self.constraint.right

    @property
    def kept(self) -> np.ndarray:
        """Indices of the free DOFs that are the wing's own coordinates."""
        return np.arange(self.size) if self.constraint is None else self.constraint.kept

    def own(self, matrix: np.ndarray) -> np.ndarray:
        """A (size, size) matrix of the free DOFs in the wing's own coordinates: W^T X Z."""
        if self.constraint is None:
            return matrix
        return self.constraint.left.T @ matrix @ self.constraint.right

    @cached_property
    def modes(self) -> Modes:
        """In-vacuo modes of the wing alone (with its point masses), in its own coordinates.

        Normalised to unit generalised mass and described on the free DOFs (``expansion @ shapes``);
        all of them, so that they are a complete basis of the wing's motion.
        """
        return natural_modes(self.own(self.stiffness), self.own(self.mass), self.labels, self.expansion, self.mass)

    def attachment(self, y: float, arm: np.ndarray) -> np.ndarray:
        """:func:`free_attachment` on this wing's mesh, (6, n)."""
        return free_attachment(self.mesh, y, arm)

    @cached_property
    def mass(self) -> np.ndarray:
        """Mass on the free DOFs (n, n): lumped distributed mass plus point masses, kg, kg m, kg m^2."""
        mesh = self.mesh
        nodal = lumped_wing_mass(mesh, self.sections)
        dofs = mesh.dof_index(np.arange(mesh.n_nodes)).reshape(mesh.n_nodes, DOFS_PER_NODE)
        m = assemble(nodal, dofs, DOFS_PER_NODE * mesh.n_nodes)[np.ix_(self.free, self.free)]
        for pm in self.wing.point_masses:
            y = pm.span_position * self.wing.semi_span
            chord = float(self.sections.chord(y))
            arm = np.array([(pm.chord_position - self.wing.elastic_axis) * chord, 0.0, pm.vertical_offset])
            t = self.attachment(y, arm)
            m += t.T @ rigid_body_mass(pm.mass, np.zeros(3), np.diag(pm.inertia)) @ t
        return m
