"""The model file: typed, validated description of a wing with propellers.

Every field states its unit. Frames and sign conventions: ``docs/theory.md``.
The key reference in ``docs/model-file.md`` is generated from this module
(``python -m dpflutter.model.reference``); do not edit it by hand.
"""

from __future__ import annotations

import math
from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

#: A property that is either constant along the span or varies linearly from root to tip.
Tapered = float | tuple[float, float]


class Strict(BaseModel):
    """Base for all model-file sections: unknown keys are errors, numbers are not coerced from text."""

    model_config = ConfigDict(extra="forbid", strict=False, frozen=True)


def _positive(value: Tapered, name: str) -> None:
    values = value if isinstance(value, tuple) else (value,)
    for v in values:
        if not (math.isfinite(v) and v > 0):
            raise ValueError(f"{name} must be finite and > 0, got {v!r}")


def _fraction(value: float, name: str) -> None:
    if not (0.0 <= value <= 1.0):
        raise ValueError(f"{name} must be a fraction in [0, 1], got {value!r}")


class Flight(Strict):
    """Flight condition and airspeed sweep."""

    altitude: float | None = Field(
        None, ge=-500.0, le=20000.0, description="m; ISA altitude. Give exactly one of altitude and density."
    )
    density: float | None = Field(None, gt=0.0, le=2.0, description="kg/m^3; air density. Exclusive with altitude.")
    speed_range: tuple[float, float] = Field(
        ..., description="m/s; [lowest, highest] true airspeed of the sweep, 0 < lowest < highest."
    )
    speed_points: int = Field(146, ge=2, le=100000, description="number of airspeeds in the sweep (uniform).")

    @model_validator(mode="after")
    def _check(self) -> "Flight":
        if (self.altitude is None) == (self.density is None):
            raise ValueError("give exactly one of 'altitude' (m) and 'density' (kg/m^3)")
        lo, hi = self.speed_range
        if not (math.isfinite(lo) and math.isfinite(hi) and 0.0 < lo < hi):
            raise ValueError(f"speed_range must satisfy 0 < lowest < highest, got [{lo}, {hi}]")
        return self


class PointMass(Strict):
    """A concentrated mass on the wing (battery, fuel, ...), paper Eq. 15."""

    span_position: float = Field(..., description="fraction of the semi-span from the root, in [0, 1].")
    mass: float = Field(..., gt=0.0, description="kg.")
    chord_position: float = Field(0.5, description="fraction of the local chord from the leading edge, in [0, 1].")
    vertical_offset: float = Field(0.0, description="m; height of the mass above the elastic axis.")
    inertia: tuple[float, float, float] = Field(
        (0.0, 0.0, 0.0), description="kg m^2; moments of inertia about its own centre, axes x aft, y outboard, z up."
    )

    @model_validator(mode="after")
    def _check(self) -> "PointMass":
        _fraction(self.span_position, "span_position")
        _fraction(self.chord_position, "chord_position")
        if min(self.inertia) < 0:
            raise ValueError(f"inertia must be >= 0, got {list(self.inertia)}")
        return self


class MaterialFrame(Strict):
    """Orientation and offset of the material frame in which the 6x6 law is given (paper Eqs. 7-11)."""

    rotation: tuple[float, float, float] = Field(
        (0.0, 0.0, 0.0),
        description="deg; rotation vector (axis times angle) of the material frame relative to the section frame.",
    )
    offset_aft: float = Field(0.0, description="m; material-frame origin aft of the elastic axis.")
    offset_up: float = Field(0.0, description="m; material-frame origin above the elastic axis.")


SixBySix = tuple[
    tuple[float, float, float, float, float, float],
    tuple[float, float, float, float, float, float],
    tuple[float, float, float, float, float, float],
    tuple[float, float, float, float, float, float],
    tuple[float, float, float, float, float, float],
    tuple[float, float, float, float, float, float],
]


class Wing(Strict):
    """Straight (unswept) cantilever wing, clamped at the root; beam reference line on the elastic axis."""

    semi_span: float = Field(..., gt=0.0, le=200.0, description="m; root (clamped) to tip.")
    elements: int = Field(5, ge=1, le=2000, description="number of 3-node finite-volume beam elements.")
    chord: Tapered = Field(..., description="m; constant, or [root, tip] with linear taper.")
    elastic_axis: float = Field(0.5, description="chord fraction from the leading edge.")
    center_of_gravity: float = Field(0.5, description="chord fraction from the leading edge.")
    aerodynamic_center: float = Field(0.25, description="chord fraction from the leading edge.")
    thickness_to_chord: float = Field(
        0.15, gt=0.0, le=0.5, description="-; used only for the default axial and shear stiffness."
    )
    mass_per_length: Tapered = Field(..., description="kg/m; constant or [root, tip].")
    radius_of_gyration: float | None = Field(
        None, gt=0.0, le=1.0, description="chord fraction; torsional radius of gyration about the elastic axis."
    )
    torsional_inertia: Tapered | None = Field(
        None, description="kg m; mass moment of inertia per unit span about the elastic axis (exclusive with radius_of_gyration)."
    )
    bending_stiffness: Tapered | None = Field(None, description="N m^2; flapwise EI.")
    chordwise_bending_stiffness: Tapered | None = Field(
        None, description="N m^2; edgewise EI. Default 50 x flapwise EI (about (c/t)^2 for t/c = 0.14)."
    )
    torsional_stiffness: Tapered | None = Field(None, description="N m^2; GJ.")
    axial_stiffness: Tapered | None = Field(
        None, description="N; EA. Default 4 EI / (t/c * c)^2: flapwise EI carried by skins at +-t/2."
    )
    shear_stiffness: Tapered | None = Field(
        None, description="N; GA (both directions). Default EA / (2 (1 + 0.3)) * 0.5: isotropic, half the section in shear."
    )
    stiffness_matrix: SixBySix | None = Field(
        None,
        description="6x6 cross-section law (N, N m, N m^2) in the material frame, order [EA, GA_chord, GA_vert, GJ, EI_flap, EI_chord]; replaces the scalar stiffnesses.",
    )
    material_frame: MaterialFrame = Field(default_factory=MaterialFrame, description="material frame of the 6x6 law.")
    lift_curve_slope: float = Field(2.0 * math.pi, gt=0.0, le=20.0, description="1/rad; section lift-curve slope.")
    point_masses: tuple[PointMass, ...] = Field((), description="list of concentrated masses.")

    @model_validator(mode="after")
    def _check(self) -> "Wing":
        for name in ("elastic_axis", "center_of_gravity", "aerodynamic_center"):
            _fraction(getattr(self, name), name)
        _positive(self.chord, "chord")
        _positive(self.mass_per_length, "mass_per_length")
        if (self.radius_of_gyration is None) == (self.torsional_inertia is None):
            raise ValueError("give exactly one of 'radius_of_gyration' (chord fraction) and 'torsional_inertia' (kg m)")
        if self.torsional_inertia is not None:
            _positive(self.torsional_inertia, "torsional_inertia")
        scalar = ("bending_stiffness", "torsional_stiffness")
        optional = ("chordwise_bending_stiffness", "axial_stiffness", "shear_stiffness")
        if self.stiffness_matrix is None:
            for name in scalar:
                if getattr(self, name) is None:
                    raise ValueError(f"'{name}' is required unless 'stiffness_matrix' is given")
            for name in scalar + optional:
                if getattr(self, name) is not None:
                    _positive(getattr(self, name), name)
        else:
            given = [n for n in scalar + optional if getattr(self, n) is not None]
            if given:
                raise ValueError(f"give either 'stiffness_matrix' or scalar stiffnesses, not both (also got {given})")
            _check_stiffness_matrix(self.stiffness_matrix)
        if self.radius_of_gyration is not None:
            offset = abs(self.center_of_gravity - self.elastic_axis)
            if self.radius_of_gyration < offset:
                raise ValueError(
                    f"radius_of_gyration {self.radius_of_gyration} is smaller than the CG offset {offset:.3f} "
                    "from the elastic axis: the inertia about the CG would be negative"
                )
        return self


def _check_stiffness_matrix(matrix: SixBySix) -> None:
    import numpy as np

    d = np.asarray(matrix, dtype=float)
    if not np.all(np.isfinite(d)):
        raise ValueError("stiffness_matrix must be finite")
    if not np.allclose(d, d.T, rtol=1e-9, atol=1e-9 * np.abs(d).max()):
        raise ValueError("stiffness_matrix must be symmetric (an elastic law)")
    if np.linalg.eigvalsh(d).min() <= 0:
        raise ValueError("stiffness_matrix must be positive definite")


class Propeller(Strict):
    """A propeller on a pylon, Reed's 2-DOF whirl model (paper Eqs. 17-21)."""

    span_position: float = Field(..., description="fraction of the semi-span from the root, in [0, 1].")
    blades: int = Field(..., ge=2, le=12, description="number of blades.")
    diameter: float = Field(..., gt=0.0, le=20.0, description="m.")
    blade_chord: float = Field(..., gt=0.0, description="m; blade chord (constant along the radius).")
    rpm: float | None = Field(None, ge=0.0, le=1.0e5, description="rev/min; fixed rotational speed. Exclusive with advance_ratio.")
    advance_ratio: float | None = Field(
        None, gt=0.0, le=50.0, description="J = V / (n D); windmilling at constant J, rpm follows the airspeed."
    )
    rotor_mass: float = Field(..., gt=0.0, description="kg.")
    nacelle_mass: float = Field(..., ge=0.0, description="kg; motor and nacelle.")
    rotor_cg: float = Field(..., gt=0.0, description="m; rotor (propeller plane) forward of the pivot.")
    nacelle_cg: float = Field(..., ge=0.0, description="m; motor-nacelle centre of mass forward of the pivot.")
    pitch_frequency: float = Field(..., gt=0.0, description="Hz; non-rotating pitch frequency on a rigid wing.")
    yaw_frequency: float = Field(..., gt=0.0, description="Hz; non-rotating yaw frequency on a rigid wing.")
    pitch_damping: float = Field(0.0, ge=0.0, lt=1.0, description="-; damping ratio of the pitch mount.")
    yaw_damping: float = Field(0.0, ge=0.0, lt=1.0, description="-; damping ratio of the yaw mount.")
    rotation: Literal["cw", "ccw"] = Field("cw", description="sense of rotation seen from behind.")
    rotor_polar_inertia: float | None = Field(
        None, gt=0.0, description="kg m^2; I_x. Default 2/9 m_rotor R^2: blades hold 2/3 of the mass, as uniform rods."
    )
    nacelle_inertia: float | None = Field(
        None, ge=0.0, description="kg m^2; nacelle pitch/yaw inertia about its own CG. Default m L^2/12, slender body from pivot to 2 x nacelle_cg."
    )
    pivot_offset_aft: float = Field(0.0, description="m; pivot aft of the elastic axis (negative: forward).")
    pivot_offset_up: float = Field(0.0, description="m; pivot above the elastic axis.")
    blade_lift_curve_slope: float = Field(2.0 * math.pi, gt=0.0, le=20.0, description="1/rad; blade section lift slope.")

    @model_validator(mode="after")
    def _check(self) -> "Propeller":
        _fraction(self.span_position, "span_position")
        if (self.rpm is None) == (self.advance_ratio is None):
            raise ValueError("give exactly one of 'rpm' (fixed) and 'advance_ratio' (windmilling)")
        if self.blade_chord >= self.diameter / 2:
            raise ValueError(f"blade_chord {self.blade_chord} m must be smaller than the radius {self.diameter / 2} m")
        return self


class Analysis(Strict):
    """Solver settings."""

    tracked_modes: int = Field(10, ge=1, le=500, description="number of lowest structural modes tracked in the sweep.")
    reduced_modes: int | None = Field(
        None, ge=1, description="optional: project the structure on this many in-vacuo modes (None: full model)."
    )
    speed_tolerance: float = Field(0.01, gt=0.0, le=10.0, description="m/s; critical speeds are refined to this.")


class Model(Strict):
    """A dpflutter model file."""

    name: str = Field("unnamed", description="free text.")
    flight: Flight
    wing: Wing
    propellers: tuple[Propeller, ...] = Field((), description="list of propellers (Reed's model).")
    analysis: Analysis = Field(default_factory=Analysis, description="solver settings.")

    @model_validator(mode="after")
    def _check(self) -> "Model":
        for i, p in enumerate(self.propellers):
            if p.diameter / 2 > 2 * self.wing.semi_span:
                raise ValueError(f"propellers[{i}].diameter {p.diameter} m is out of scale with the semi-span")
        return self


Case = Annotated[str, Literal["coupled", "wing-only", "propellers-only"]]
CASES = ("coupled", "wing-only", "propellers-only")
