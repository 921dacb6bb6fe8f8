"""Spanwise distribution of the wing's section properties, from the model file.

Frames (docs/theory.md): global x aft, y outboard along the elastic axis, z up; the beam
reference line is the elastic axis, straight along y from the clamped root (y = 0) to the tip.
The section frame has axes (1, 2, 3) = (y, -x, z): axis 1 along the beam, axis 2 forward along
the chord, axis 3 up. The 6x6 law is ordered [EA, GA_2, GA_3, GJ, EI_2 (flapwise), EI_3 (chordwise)].
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from dpflutter.model.schema import ESTIMATE, Tapered, Wing
from dpflutter.structure.beam import skew

#: Section frame: columns are the section axes (1, 2, 3) in global components.
SECTION_FRAME = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])

#: Default chordwise-to-flapwise EI ratio: about (c/t)^2 for t/c = 0.14 (see docs/model-file.md).
CHORDWISE_EI_FACTOR = 50.0
#: Shear stiffness estimate ('estimate'): isotropic G/E = 1/(2(1+nu)), nu = 0.3, half the section carrying shear.
POISSON, SHEAR_AREA_FRACTION = 0.3, 0.5


def rotation_matrix(rotvec: np.ndarray) -> np.ndarray:
    """Rotation matrix of a rotation vector (axis times angle, rad): Rodrigues' formula."""
    rotvec = np.asarray(rotvec, dtype=float)
    angle = float(np.linalg.norm(rotvec))
    if angle == 0.0:
        return np.eye(3)
    k = skew(rotvec / angle)
    return np.eye(3) + np.sin(angle) * k + (1.0 - np.cos(angle)) * k @ k


def tapered(value: Tapered | None, eta: np.ndarray) -> np.ndarray:
    """Evaluate a constant or [root, tip] linearly tapered property at span fractions ``eta``."""
    eta = np.asarray(eta, dtype=float)
    if isinstance(value, tuple):
        return value[0] + (value[1] - value[0]) * eta
    return np.full(eta.shape, float(value))


@dataclass(frozen=True)
class WingSections:
    """Vectorised access to the wing's section properties at spanwise positions y (m)."""

    wing: Wing

    def eta(self, y: np.ndarray) -> np.ndarray:
        return np.asarray(y, dtype=float) / self.wing.semi_span

    def chord(self, y: np.ndarray) -> np.ndarray:
        """Local chord, m."""
        return tapered(self.wing.chord, self.eta(y))

    def mass(self, y: np.ndarray) -> np.ndarray:
        """Mass per unit span, kg/m."""
        return tapered(self.wing.mass_per_length, self.eta(y))

    def cg_offset(self, y: np.ndarray) -> np.ndarray:
        """Section centre of mass aft of the elastic axis, m."""
        return (self.wing.center_of_gravity - self.wing.elastic_axis) * self.chord(y)

    def inertia_elastic_axis(self, y: np.ndarray) -> np.ndarray:
        """Torsional mass moment of inertia per unit span about the elastic axis, kg m."""
        if self.wing.torsional_inertia is not None:
            return tapered(self.wing.torsional_inertia, self.eta(y))
        return self.mass(y) * (self.wing.radius_of_gyration * self.chord(y)) ** 2

    def inertia_cg(self, y: np.ndarray) -> np.ndarray:
        """Torsional inertia per unit span about the section CG, kg m (must be >= 0)."""
        return self.inertia_elastic_axis(y) - self.mass(y) * self.cg_offset(y) ** 2

    def rigid_components(self) -> np.ndarray:
        """Which of the law's six components [EA, GA_2, GA_3, GJ, EI_2, EI_3] are rigid, (6,) bool.

        A stick model (EI and GJ only) is axially and shear-rigid, the Euler-Bernoulli limit of
        Nastran's CBAR without K1/K2: EA and GA default to rigid, and are constrained exactly
        (:func:`dpflutter.structure.beam.element_constraints`), not approximated by a large number.
        """
        w = self.wing
        rigid = np.zeros(6, dtype=bool)
        if w.stiffness_matrix is None:
            rigid[0] = w.axial_stiffness is None
            rigid[1:3] = w.shear_stiffness is None
        return rigid

    def law(self, y: np.ndarray) -> np.ndarray:
        """6x6 constitutive matrices in the material frame at ``y``; shape (..., 6, 6).

        Rigid components (:meth:`rigid_components`) have zero rows and columns here: their loads
        are reactions of the constraints, not the product of a stiffness and a strain.
        """
        y = np.asarray(y, dtype=float)
        w = self.wing
        if w.stiffness_matrix is not None:
            return np.broadcast_to(np.asarray(w.stiffness_matrix, dtype=float), y.shape + (6, 6)).copy()
        eta = self.eta(y)
        ei = tapered(w.bending_stiffness, eta)
        ei_chord = (
            tapered(w.chordwise_bending_stiffness, eta)
            if w.chordwise_bending_stiffness is not None
            else CHORDWISE_EI_FACTOR * ei
        )
        ea_estimate = 4.0 * ei / (w.thickness_to_chord * self.chord(y)) ** 2
        ea = self._given_or_estimate(w.axial_stiffness, eta, ea_estimate)
        ea_given = ea if w.axial_stiffness is not None else ea_estimate  # the shear estimate needs a finite EA
        ga = self._given_or_estimate(w.shear_stiffness, eta, ea_given / (2.0 * (1.0 + POISSON)) * SHEAR_AREA_FRACTION)
        gj = tapered(w.torsional_stiffness, eta)
        d = np.zeros(y.shape + (6, 6))
        for i, v in enumerate((ea, ga, ga, gj, ei, ei_chord)):
            d[..., i, i] = v
        return d

    @staticmethod
    def _given_or_estimate(value, eta: np.ndarray, estimate: np.ndarray) -> np.ndarray:
        """The given tapered value; the estimate for 'estimate'; 0 (rigid, constrained) for None."""
        if value is None:
            return np.zeros(eta.shape)
        if value == ESTIMATE:
            return estimate
        return tapered(value, eta)

    def material_rotation(self) -> np.ndarray:
        """Material frame (3, 3): columns are the material axes in global components (Eq. 7)."""
        return SECTION_FRAME @ rotation_matrix(self.wing.material_frame.rotation_rad)

    def material_offset(self) -> np.ndarray:
        """Material-frame origin relative to the elastic axis, in material axes, m."""
        f = self.wing.material_frame
        offset_global = np.array([f.offset_aft, 0.0, f.offset_up])
        return self.material_rotation().T @ offset_global
