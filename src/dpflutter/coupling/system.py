"""The one assembly step: wing structure, strip aerodynamics and propellers into one system.

Generalised coordinates q = [free wing DOFs (6 per node, root clamped), theta_0, psi_0,
theta_1, psi_1, ...]; lag states z = two per aerodynamic strip (strip theory), or LAGS per free
nodal plunge and twist (doublet lattice, :func:`add_lattice_aerodynamics`). Cases:

- ``coupled``: flexible wing with its aerodynamics and all propellers;
- ``wing-only``: the paper's clean wing, no propellers at all;
- ``propellers-only``: the propellers on a rigid wing (the classical Reed model).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from dpflutter.aero.compressibility import LATTICE_NODES, MODIFIED_STRIP_NODES, PrandtlGlauert, beta_nodes, node_mach
from dpflutter.aero.doublet_lattice import WingLattice
from dpflutter.aero.lattice_tables import LAGS, lattice_fit, lattice_tables, reference_semichord
from dpflutter.aero.lifting_surface import Planform, steady_loading
from dpflutter.aero.wagner import StripGeometry, strip_aerodynamics
from dpflutter.coupling.propeller import add_hub_loads, add_propeller_structure, kinematics
from dpflutter.model.atmosphere import density as isa_density
from dpflutter.errors import AnalysisError
from dpflutter.model.schema import CASES, Model, Propeller, Wing, case_problem
from dpflutter.solve.parametric import Power, SecondOrderSystem
from dpflutter.solve.reduction import project
from dpflutter.solve.threads import single_threaded
from dpflutter.structure.assembly import WingStructure, clear_stiffness_cache, free_attachment
from dpflutter.structure.damping import modal_damping
from dpflutter.structure.mesh import DOFS_PER_NODE, BeamMesh

#: Index of the plunge (uz) and pitch (ry) DOF within a node.
UZ, RY = 2, 4


def air_density(model: Model) -> float:
    """kg/m^3, from the model's density or ISA altitude."""
    f = model.flight
    return f.density if f.density is not None else isa_density(f.altitude)


@dataclass(frozen=True)
class StripLayout:
    """Strips on the finite volumes of the non-root nodes: width and chord at the volume centre."""

    nodes: np.ndarray
    geometry: StripGeometry


def wing_planform(wing: Wing) -> Planform:
    """The wing's planform (docs/theory.md sec. 1): elastic axis on x = 0, leading edge at -ea c(y)."""
    root, tip = wing.chord if isinstance(wing.chord, tuple) else (wing.chord, wing.chord)
    ea = wing.elastic_axis
    return Planform((0.0, wing.semi_span), (-ea * root, -ea * tip), (root, tip))


#: Thin-airfoil section lift slope (1/rad) and aerodynamic centre (chord fraction): the 2-D values
#: the lattice reproduces, against which its 3-D corrections are measured.
THIN_AIRFOIL_SLOPE, THIN_AIRFOIL_CENTER = 2.0 * np.pi, 0.25


def wing_strips(structure: WingStructure, mach: float = 0.0) -> StripLayout:
    """The wing's aerodynamic strips at Mach ``mach`` (0 unless compressibility is on).

    ``strip``: the section's lift slope and aerodynamic centre as given (times 1 / beta is applied
    by the coefficient, :mod:`dpflutter.aero.compressibility`). ``modified-strip``: each strip's
    lift and its centre are the lattice load integrated over the strip (conservatively), and the
    given 2-D section values are corrected by the lattice's 3-D-to-2-D ratio and shift:
    a0_s = a0 (c_l_alpha,s / 2 pi), x_ac,s = x_ac + (x_ac,lattice,s - c/4); Yates' collocation
    point a0_s / 2 pi semi-chords behind x_ac,s (docs/theory.md sec. 3.1).
    """
    mesh, wing = structure.mesh, structure.wing
    nodes = np.arange(1, mesh.n_nodes)
    bounds = mesh.volume_bounds[nodes]
    centre = bounds.mean(axis=1)
    chord = structure.sections.chord(centre)
    width = bounds[:, 1] - bounds[:, 0]
    slope, ac, collocation = wing.lift_curve_slope, wing.aerodynamic_center, None
    if wing.aerodynamic_model == "modified-strip":
        planform = wing_planform(wing)
        lift, x_center = steady_loading(planform, mach).on_strips(bounds)
        lift_slope = lift / (chord * width)  # c_l_alpha of the strip (thin plate, at this Mach)
        center = (x_center - planform.leading_edge_at(centre)) / chord
        slope = wing.lift_curve_slope * lift_slope / THIN_AIRFOIL_SLOPE
        ac = wing.aerodynamic_center + center - THIN_AIRFOIL_CENTER
        collocation = slope / THIN_AIRFOIL_SLOPE  # Yates: c_la / 2 pi semi-chords behind the centre
    geometry = StripGeometry(0.5 * chord, width, wing.elastic_axis, ac, slope, collocation)
    return StripLayout(nodes, geometry)


def compressibility_nodes(model: Model) -> tuple[float, tuple[float, ...]] | None:
    """(speed of sound m/s, beta nodes) with Prandtl-Glauert on, else None (incompressible)."""
    flight = model.flight
    if flight.compressibility == "incompressible":
        return None
    a = flight.sound_speed
    count = {"modified-strip": MODIFIED_STRIP_NODES, "doublet-lattice": LATTICE_NODES}.get(model.wing.aerodynamic_model, 1)
    return a, beta_nodes(flight.speed_range[1] / a, count)


def add_wing_aerodynamics(
    system: SecondOrderSystem, structure: WingStructure, density: float,
    compressibility: tuple[float, tuple[float, ...]] | None = None,
) -> np.ndarray:
    """Add the Wagner strip terms; strip (h, alpha) = (-uz, ry) of its node (h positive down).

    compressibility: (speed of sound m/s, beta nodes) for Prandtl-Glauert, None for
    incompressible flow. Returns the apparent (added) air mass matrix it put into ``system.mass``.
    The doublet lattice's terms: :func:`add_lattice_aerodynamics`.
    """
    if structure.wing.aerodynamic_model == "doublet-lattice":
        return add_lattice_aerodynamics(system, structure, density, compressibility)
    a, nodes = compressibility if compressibility is not None else (None, (1.0,))
    layouts = [wing_strips(structure, node_mach(b)) for b in nodes]
    parts = [strip_aerodynamics(layout.geometry, density) for layout in layouts]
    aero, strip_nodes = parts[0], layouts[0].nodes  # apparent mass and lag decay: the same at every node
    n, s = system.n, strip_nodes.size
    select = np.zeros((s, 2, n))  # strip coordinates (h, alpha) from q
    rows = np.arange(s)
    base = DOFS_PER_NODE * (strip_nodes - 1)  # free DOFs start at node 1
    select[rows, 0, base + UZ] = -1.0
    select[rows, 1, base + RY] = 1.0
    dof = base[:, None] + np.array([UZ, RY])  # (s, 2): the one q index of each strip coordinate
    sign = np.array([-1.0, 1.0])

    def to_q(blocks: np.ndarray) -> np.ndarray:  # sum_s P_s^T B_s P_s, scattered (strips share no DOF)
        out = np.zeros((n, n))
        out[dof[:, :, None], dof[:, None, :]] = sign[:, None] * blocks * sign[None, :]
        return out

    def lag_rows(w: np.ndarray) -> np.ndarray:  # lag-state inputs (2 s, n) from strip rows w (s, 2, 2)
        out = np.zeros((2 * s, n))
        for j in range(2):  # two lag states per strip
            out[2 * rows + j] = np.einsum("sb,sbi->si", w[:, j], select)
        return out

    def lag_coupling(lag2: np.ndarray) -> np.ndarray:  # columns z1, z2 of each strip
        out = np.zeros((n, 2 * s))
        for j in range(2):
            out[:, 2 * rows + j] = np.einsum("sai,sa->is", select, lag2[:, :, j])
        return out

    air_mass = to_q(aero.mass)
    system.mass += air_mass
    decay = -np.diag(aero.decay.ravel())
    if compressibility is None:  # one term per power of U, as in the paper's model
        system.add(Power(1), damping=to_q(aero.c1), lag_from_q=lag_rows(aero.w_angle), lag_decay=decay)
        system.add(Power(2), stiffness=to_q(aero.k2), lag_coupling=lag_coupling(aero.lag2))
        system.add(Power(0), lag_from_rate=lag_rows(aero.w_rate))
        return air_mass
    # Prandtl-Glauert: the circulatory terms of every node scale with its coefficient; the
    # collocation point (in w_rate) and, with Yates' arm, the pitch-rate apparent moment move with
    # the aerodynamic centre and the lift slope, so they are interpolated too (without 1 / beta)
    system.add(Power(1), lag_from_q=lag_rows(aero.w_angle), lag_decay=decay)
    for k, part in enumerate(parts):
        system.add(PrandtlGlauert(1, a, nodes, k), damping=to_q(part.c1_circulatory))
        system.add(PrandtlGlauert(2, a, nodes, k), stiffness=to_q(part.k2), lag_coupling=lag_coupling(part.lag2))
        shape = {p: Power(p) if len(nodes) == 1 else PrandtlGlauert(p, a, nodes, k, circulatory=False) for p in (0, 1)}
        system.add(shape[0], lag_from_rate=lag_rows(part.w_rate))
        system.add(shape[1], damping=to_q(part.c1_apparent))
    return air_mass


def wing_lattice(structure: WingStructure) -> WingLattice:
    """The wing's doublet lattice: its planform, ``wing.lattice`` panels on every node's finite volume."""
    wing = structure.wing
    bounds = tuple((float(lo), float(hi)) for lo, hi in structure.mesh.volume_bounds)
    return WingLattice(wing_planform(wing), bounds, wing.lattice.spanwise, wing.lattice.chordwise)


def lattice_lag_count(structure: WingStructure) -> int:
    """Lag states of the doublet lattice: LAGS per free nodal (uz, ry)."""
    return LAGS * 2 * (structure.mesh.n_nodes - 1)


def lattice_summary(model: Model) -> dict:
    """What the doublet lattice of ``model`` is made of, for reports: panels (both halves), the
    lattice per volume, the lag poles (reduced, k = omega b / U), b (m) and Roger's fit error
    (largest relative, over the sampled frequencies and Mach nodes)."""
    structure = wing_structure(model.wing)
    lattice = wing_lattice(structure)
    compressible = compressibility_nodes(model)
    fits = [lattice_fit(lattice, node_mach(b)) for b in (compressible[1] if compressible else (1.0,))]
    return {
        "panels": 2 * lattice.size, "volumes": lattice.nodes, "spanwise": lattice.spanwise, "chordwise": lattice.chordwise,
        "lag_poles": list(fits[0].poles), "reference_semichord_m": reference_semichord(lattice.planform),
        "fit_error": max(fit.error for fit in fits), "lag_states": lattice_lag_count(structure),
    }


def add_lattice_aerodynamics(
    system: SecondOrderSystem, structure: WingStructure, density: float,
    compressibility: tuple[float, tuple[float, ...]] | None = None,
) -> np.ndarray:
    """Add the doublet lattice's terms (docs/theory.md sec. 3.3): with u = S q the free nodes'
    (uz, ry), the force q_dyn Q(p) u of Roger's fit (:mod:`dpflutter.aero.rational`), p = s b / U:

        M += -rho/2 b^2 A2,  C += -rho/2 b A1 U,  K += -rho/2 A0 U^2,  B = rho/2 A_(2+l) U^2,
        z_l' = S q' - gamma_l (U / b) z_l            (LAGS lag vectors z_l of u's size)

    compressibility: (speed of sound m/s, beta nodes): A0, A1 and A_(2+l) are interpolated in
    beta between fits at the nodes' Mach numbers, beta A(beta) by Lagrange polynomials
    (:class:`PrandtlGlauert`); the apparent mass A2 and the poles are those of the first node
    (Mach 0), since the mass matrix cannot depend on the airspeed.
    Returns the added air mass matrix it put into ``system.mass``.
    """
    lattice = wing_lattice(structure)
    a, nodes = compressibility if compressibility is not None else (None, (1.0,))
    fits = [lattice_fit(lattice, node_mach(b)) for b in nodes]
    b = reference_semichord(lattice.planform)
    n, free = system.n, structure.mesh.n_nodes - 1
    select = np.zeros((2 * free, n))  # u = S q: (uz, ry) of nodes 1.. (free DOFs start at node 1)
    base = DOFS_PER_NODE * np.arange(free)
    select[0::2][np.arange(free), base + UZ] = 1.0
    select[1::2][np.arange(free), base + RY] = 1.0

    def on_q(matrix: np.ndarray) -> np.ndarray:  # S^T A S of a fit matrix on all nodes (root dropped)
        return select.T @ matrix[2:, 2:] @ select

    half = 0.5 * density
    poles = np.asarray(fits[0].poles)
    air_mass = -half * b**2 * on_q(fits[0].matrices[2])
    system.mass += air_mass
    system.add(Power(1), lag_decay=-np.diag(np.repeat(poles / b, 2 * free)))
    system.add(Power(0), lag_from_rate=np.vstack([select] * poles.size))
    for k, fit in enumerate(fits):
        def coefficient(power: int):
            return Power(power) if a is None else PrandtlGlauert(power, a, nodes, k)
        lags = np.hstack([select.T @ lag[2:, 2:] for lag in fit.matrices[3:]])
        system.add(coefficient(2), stiffness=-half * on_q(fit.matrices[0]), lag_coupling=half * lags)
        system.add(coefficient(1), damping=-half * b * on_q(fit.matrices[1]))
    return air_mass


@lru_cache(maxsize=8)
def wing_structure(wing: Wing) -> WingStructure:
    """The wing's structure, cached: the system in air and in vacuo (and a study's configurations
    that share a wing) assemble the beam once. Its matrices are not modified by the callers."""
    return WingStructure(wing)


#: Propeller parts kept by :func:`propeller_part`: a few hundred numbers each.
PROPELLER_CACHE = 64


@lru_cache(maxsize=PROPELLER_CACHE)
def propeller_part(p: Propeller, attachment: bytes, columns: int, density: float) -> SecondOrderSystem:
    """One propeller's mass and terms (:func:`~dpflutter.coupling.propeller.add_propeller`) on the
    coordinates it moves: the ``columns`` wing DOFs of its pivot's attachment map, then its theta
    and psi. attachment: the bytes of that (6, columns) float map (translation m, rotation rad per
    unit DOF); density: kg/m^3.

    Cached on all it depends on, so that a change of one propeller, of the wing's stiffness or of
    its mass (a design study's, a derivative's builds: :mod:`dpflutter.sensitivity.fields`) leaves
    the other propellers' parts as they were; a change of the density (altitude) only rescales
    their hub loads (:func:`propeller_parts`). Not modified by the callers.
    """
    structure, hub_loads = propeller_parts(p, attachment, columns)
    return structure.plus(hub_loads.scaled(density))


@lru_cache(maxsize=PROPELLER_CACHE)
def propeller_parts(p: Propeller, attachment: bytes, columns: int) -> tuple[SecondOrderSystem, SecondOrderSystem]:
    """The air-independent part of :func:`propeller_part` (inertia, mount, gyroscopic moment) and
    its hub loads at unit density (1 kg/m^3; they are proportional to it). Not modified by the callers."""
    size = columns + 2
    wing = np.frombuffer(attachment).reshape(6, columns)
    kin = kinematics(p, wing, size, columns)
    structure, hub_loads = (SecondOrderSystem(np.zeros((size, size)), 0, [""] * size) for _ in range(2))
    add_propeller_structure(structure, p, kin, columns)
    add_hub_loads(hub_loads, p, kin, 1.0)
    return structure, hub_loads


def clear_caches() -> None:
    """Empty the caches of the assembly: wing structures, their damping, propeller pivots and parts,
    the planforms' lattice solutions, assembled beam stiffnesses (a benchmark's "new design"; the
    constraint bases, which depend on the geometry alone, are kept)."""
    for cache in (wing_structure, wing_damping, pivot_attachment, propeller_part, propeller_parts, steady_loading,
                  lattice_tables, lattice_fit):
        cache.cache_clear()
    clear_stiffness_cache()


@lru_cache(maxsize=8)
def wing_damping(wing: Wing, constrained: bool) -> np.ndarray:
    """The wing's structural damping matrix (:func:`~dpflutter.structure.damping.modal_damping`) on
    its own coordinates: from W^T K Z and W^T M Z when its rigid law components are eliminated
    (``constrained``), else from K and M on the free DOFs. Cached like :func:`wing_structure`; not
    modified by the callers."""
    structure = wing_structure(wing)
    own = structure.own if constrained else (lambda matrix: matrix)
    return modal_damping(own(structure.stiffness), own(structure.mass), wing.structural_damping)


def add_structural_damping(system: SecondOrderSystem, wing: Wing, constrained: bool) -> None:
    """Add the wing's structural damping (U^0 term) on its coordinates, the first ones of q.

    Nothing is added when ``wing.structural_damping`` is 0, so an undamped model is assembled
    exactly as without the key. The damping belongs to the wing structure alone: its modes
    are those of the wing's own stiffness and mass (point masses included, propellers not),
    so moving a propeller does not change it.
    """
    if wing.structural_damping == 0.0:
        return
    c_wing = wing_damping(wing, constrained)
    n_wing = c_wing.shape[0]
    c = np.zeros((system.n, system.n))
    c[:n_wing, :n_wing] = c_wing
    system.add(Power(0), damping=c)


@single_threaded
def build_system(
    model: Model, case: str = "coupled", density: float | None = None, constrain: bool = True
) -> SecondOrderSystem:
    """Assemble M q'' + C(U) q' + K(U) q = B(U) z for ``case`` (see module docstring).

    density: kg/m^3, overrides the model's (0 gives the system in vacuo). constrain: eliminate
    the rigid law components (the default); False keeps the nodal DOFs with the flexible law
    only (for checks of the physical matrices, e.g. that the mass matrix is symmetric).
    Assembled with one BLAS thread, so that a model gives the same bits wherever it is built
    (:mod:`dpflutter.solve.threads`; a 60-element wing takes 0.15 s instead of 0.10 s).
    """
    structure, flexible, propellers, labels = _coordinates(model, case)
    rho = air_density(model) if density is None else density
    n_wing = structure.size if flexible else 0
    n = len(labels)
    n_lag = (lattice_lag_count(structure) if model.wing.aerodynamic_model == "doublet-lattice"
             else 2 * (structure.mesh.n_nodes - 1)) if flexible else 0
    system = SecondOrderSystem(np.zeros((n, n)), n_lag, labels)
    if flexible:
        system.mass[:n_wing, :n_wing] = structure.mass
        k = np.zeros((n, n))
        k[:n_wing, :n_wing] = structure.stiffness
        system.add(Power(0), stiffness=k)
        air_mass = add_wing_aerodynamics(system, structure, rho, compressibility_nodes(model))
    system.add_parts((*placed_propeller(model.wing, p, i, rho, flexible), 1.0) for i, p in enumerate(propellers))
    if flexible:
        system.vacuum_mass = system.mass - air_mass
        constrained = constrain and structure.constraint is not None
        if constrained:
            system = constrain_wing(system, structure, n_wing)
        add_structural_damping(system, model.wing, constrained)
    return system


def _coordinates(model: Model, case: str) -> tuple[WingStructure, bool, tuple[Propeller, ...], list[str]]:
    """What ``case`` of ``model`` is built of: the wing structure, whether the wing is flexible (not
    'propellers-only'), the propellers it carries (none for 'wing-only') and the coordinate labels,
    the wing's DOFs then prop0.pitch, prop0.yaw, prop1.pitch, ... Raises ValueError for an unknown
    case, AnalysisError for one the model cannot be analysed in."""
    if case not in CASES:
        raise ValueError(f"case must be one of {CASES}, got {case!r}")
    if case_problem(model, case):
        raise AnalysisError(case_problem(model, case))
    flexible = case != "propellers-only"
    propellers = tuple(model.propellers) if case != "wing-only" else ()
    structure = wing_structure(model.wing)
    labels = (list(structure.labels) if flexible else []) + [
        f"prop{i}.{angle}" for i in range(len(propellers)) for angle in ("pitch", "yaw")
    ]
    return structure, flexible, propellers, labels


def placed_propeller(
    wing: Wing, p: Propeller, i: int, density: float, flexible: bool,
) -> tuple[SecondOrderSystem, np.ndarray]:
    """Propeller ``p``'s part (:func:`propeller_part`) as the i-th propeller, and the indices in q of
    its coordinates: the wing DOFs its pivot moves with (none on a rigid wing, not ``flexible``),
    then its theta and psi, after the wing's DOFs and the first i propellers'."""
    if flexible:
        structure = wing_structure(wing)
        n_wing = structure.size
        moved, attachment = pivot_attachment(structure.mesh, p.span_position * wing.semi_span, p.pivot_offset_aft, p.pivot_offset_up)
    else:
        n_wing, moved, attachment = 0, np.zeros(0, dtype=int), b""
    part = propeller_part(p, attachment, moved.size, density)
    return part, np.concatenate([moved, [n_wing + 2 * i, n_wing + 2 * i + 1]])


@lru_cache(maxsize=PROPELLER_CACHE)
def pivot_attachment(mesh: BeamMesh, y: float, aft: float, up: float) -> tuple[np.ndarray, bytes]:
    """The free wing DOFs that move a propeller pivot (indices) and the bytes of its (6, moved)
    attachment map (:func:`~dpflutter.structure.assembly.free_attachment`): the pivot at span
    ``y`` (m) and ``aft``, ``up`` (m) from the reference line. Cached on the mesh and the pivot
    alone, so that a study or a derivative that changes stiffnesses, masses or another propeller
    does not locate it again (0.1 ms a propeller). Not modified by the callers."""
    attach = free_attachment(mesh, y, np.array([aft, 0.0, up]))
    moved = np.flatnonzero(np.any(attach != 0.0, axis=0))
    moved.setflags(write=False)
    return moved, attach[:, moved].tobytes()


@single_threaded
def propeller_change(model: Model, changed: Model, case: str = "coupled") -> SecondOrderSystem | None:
    """``build_system(changed, case) - build_system(model, case)`` (no lag states, in the coordinates
    of ``build_system(model, case)``) when the two differ in propeller fields only: the same wing and
    flight (all else that the build reads) and as many propellers. None otherwise.

    Only the parts of the propellers that differ are built, put in the coordinates and differenced:
    a changed propeller costs its own part, not an assembly of the whole system
    (:mod:`dpflutter.sensitivity.fields`). The difference is that of the assembled systems to rounding.
    """
    if changed.wing != model.wing or changed.flight != model.flight or len(changed.propellers) != len(model.propellers):
        return None
    structure, flexible, propellers, labels = _coordinates(model, case)
    rho = air_density(model)
    n_wing = structure.size if flexible else 0
    change = SecondOrderSystem(np.zeros((len(labels), len(labels))), 0, labels)
    change.add_parts(
        (*placed_propeller(model.wing, p, i, rho, flexible), factor)
        for i, (old, new) in enumerate(zip(propellers, changed.propellers)) if old != new
        for p, factor in ((new, 1.0), (old, -1.0))
    )
    if flexible and structure.constraint is not None:
        change = constrain_wing(change, structure, n_wing)
    return change


@single_threaded
def in_selection_of(system: SecondOrderSystem, model: Model, reference: Model, case: str = "coupled") -> SecondOrderSystem | None:
    """``system`` = ``build_system(model, case)`` in the coordinates that ``build_system(reference,
    case)`` keeps: its wing's rigid components eliminated with ``reference``'s choice of kept DOFs
    and equations (:meth:`dpflutter.solve.constraints.ConstraintBasis.reselected`), so that the
    two systems can be differenced. ``system`` itself where the choices agree; None where the two
    have no common coordinates (another mesh or set of nodal DOFs, another rank of the constraints).

    The same null spaces, another basis of each: the eigenvalues do not change. A field that moves
    the constraint matrix (the semi-span, the material frame) changes only their pivoted choice of
    coordinates, at ties of the QR: without this no difference of the matrices is a derivative.
    """
    if case == "propellers-only":  # no wing coordinates
        return system
    new, old = (wing_structure(m.wing) for m in (model, reference))
    if new.labels != old.labels or (new.constraint is None) != (old.constraint is None):
        return None
    if new.constraint is None or new.constraint.same_selection(old.constraint):
        return system
    try:
        u, t = new.constraint.reselected(old.constraint)
    except np.linalg.LinAlgError:
        return None
    n_wing = t.shape[0]
    labels = [old.labels[i] for i in old.constraint.kept] + system.labels[n_wing:]
    return project(system, _with_propellers(u, system.n - n_wing), _with_propellers(t, system.n - n_wing), labels)


def constrain_wing(system: SecondOrderSystem, structure: WingStructure, n_wing: int) -> SecondOrderSystem:
    """Eliminate the wing's rigid law components exactly: the wing block of q becomes the kept DOFs r.

    q_wing = Z r and the wing's equations are premultiplied by W^T (:mod:`dpflutter.solve.constraints`);
    the propeller coordinates stay as they are. Done once, on the assembled system, so every
    component's matrices (beam, strips, propellers) are built in the nodal DOFs they know.
    """
    basis = structure.constraint
    extra = system.n - n_wing
    labels = [system.labels[i] for i in basis.kept] + system.labels[n_wing:]
    return project(system, _with_propellers(basis.left, extra), _with_propellers(basis.right, extra), labels)


def _with_propellers(wing: np.ndarray, extra: int) -> np.ndarray:
    """[[wing, 0], [0, I]]: a map of the wing's coordinates extended by the identity on the ``extra``
    propeller coordinates after them."""
    rows, columns = wing.shape
    out = np.zeros((rows + extra, columns + extra))
    out[:rows, :columns] = wing
    out[rows:, columns:] = np.eye(extra)
    return out
