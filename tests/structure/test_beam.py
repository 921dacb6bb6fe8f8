"""Finite-volume beam element: invariants, analytic cantilever solutions, coupled sections."""

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from dpflutter.model.schema import Wing
from dpflutter.solve.constraints import constraint_basis
from dpflutter.structure.assembly import WingStructure, assemble, beam_constraints, beam_stiffness
from dpflutter.structure.beam import element_stiffness
from dpflutter.structure.mass import lumped_wing_mass
from dpflutter.structure.mesh import BeamMesh
from dpflutter.structure.modes import natural_modes
from dpflutter.structure.section import SECTION_FRAME, WingSections

RNG = np.random.default_rng(7)

# Large shear, axial and chordwise stiffness: the stand-in for "rigid" that stick models used
# before the default became exactly rigid; with GA = EA = 1e12 N the shear correction EI/(GA L^2) is 2e-8.
STAND_INS = dict(axial_stiffness=1e12, shear_stiffness=1e12, chordwise_bending_stiffness=1e12)
UNIFORM = dict(
    semi_span=5.7, chord=1.0, mass_per_length=10.0, torsional_inertia=0.1,
    bending_stiffness=7e5, torsional_stiffness=2e5, center_of_gravity=0.5, elastic_axis=0.5,
)


def random_element(rotation=np.eye(3)):
    """A curved-free straight element along a random direction with a full random SPD law."""
    nodes = np.array([[0.0, 0.0, 0.0], [0.0, 0.6, 0.0], [0.0, 1.2, 0.0]]) @ rotation.T + RNG.normal(size=3)
    a = RNG.normal(size=(6, 6))
    law = a @ a.T + 6 * np.eye(6)
    frame = rotation @ SECTION_FRAME
    offset = RNG.normal(scale=0.1, size=3)
    return (nodes[None], np.broadcast_to(frame, (1, 2, 3, 3)), np.broadcast_to(law, (1, 2, 6, 6)),
            np.broadcast_to(offset, (1, 2, 3)))


def rigid_motions(nodes):
    """Six rigid-body motions (18,) of an element's three nodes: 3 translations, 3 rotations."""
    motions = []
    for u in np.eye(3):
        motions.append(np.tile(np.r_[u, 0, 0, 0], 3))
    for theta in np.eye(3):
        motions.append(np.concatenate([np.r_[np.cross(theta, x), theta] for x in nodes]))
    return np.array(motions)


def test_element_maps_rigid_body_motions_to_zero_loads():
    # Truth: a rigid motion produces no strain, hence no internal and no nodal loads. Tolerance:
    # round-off relative to the stiffness scale (law entries ~10, lengths ~1).
    nodes, frame, law, offset = random_element(Rotation.random(random_state=3).as_matrix())
    k = element_stiffness(nodes, frame, law, offset)[0]
    loads = rigid_motions(nodes[0]) @ k.T
    assert np.abs(loads).max() < 1e-10 * np.abs(k).max()


def test_free_free_beam_has_six_rigid_body_modes():
    # Truth: an unsupported beam has exactly six zero-frequency modes; the first elastic mode
    # of this beam is at several Hz, so "zero" means below 1e-4 Hz (round-off of sqrt(eig)).
    # The default law is axially and shear-rigid: its constraints are eliminated exactly here.
    wing = Wing(**UNIFORM, elements=4)
    mesh, sections = BeamMesh(wing.semi_span, wing.elements), WingSections(wing)
    k = beam_stiffness(mesh, sections)
    dofs = mesh.dof_index(np.arange(mesh.n_nodes)).reshape(mesh.n_nodes, 6)
    m = assemble(lumped_wing_mass(mesh, sections), dofs, 6 * mesh.n_nodes)
    basis = constraint_basis(*beam_constraints(mesh, sections))
    w, z = basis.left, basis.right
    freqs = natural_modes(w.T @ k @ z, w.T @ m @ z).frequencies_hz
    assert np.all(freqs[:6] < 1e-4)
    assert freqs[6] > 1.0


def test_constraints_are_the_limit_of_large_stiffness():
    # Truth: eliminating a rigid component exactly is the limit of a stiffness k -> infinity
    # (solve/constraints.py). With GA = EA = 1e11 N the shear correction of a mode is about
    # (beta L)^2 EI / (GA L^2): at most 7e-4 for the first eight modes (chordwise EI 3.5e7 N m^2,
    # beta L up to 7.9), so the two beams agree to 1e-3, the flexible one below.
    exact = WingStructure(Wing(**UNIFORM, elements=6)).modes.frequencies_hz[:8]
    stiff = WingStructure(Wing(**UNIFORM, elements=6, axial_stiffness=1e11, shear_stiffness=1e11)).modes.frequencies_hz[:8]
    np.testing.assert_allclose(stiff, exact, rtol=1e-3)
    assert np.all(stiff <= exact * (1 + 1e-9))  # a flexible beam is softer than a rigid one


def test_estimate_is_the_documented_formula():
    # 'estimate' is EA = 4 EI / (t/c c)^2 and GA = EA / (2 (1 + 0.3)) * 0.5, given explicitly here.
    ea = 4 * UNIFORM["bending_stiffness"] / (0.15 * UNIFORM["chord"]) ** 2
    estimated = WingStructure(Wing(**UNIFORM, thickness_to_chord=0.15, axial_stiffness="estimate", shear_stiffness="estimate"))
    explicit = WingStructure(Wing(**UNIFORM, thickness_to_chord=0.15, axial_stiffness=ea, shear_stiffness=ea / 2.6 * 0.5))
    np.testing.assert_array_equal(estimated.stiffness, explicit.stiffness)
    assert estimated.constraint is None


def test_stiffness_is_frame_invariant():
    # Truth: building the same element along a rotated direction gives the rotated stiffness,
    # K' = Q K Q^T with Q = blockdiag(R, ..., R): same physics, other axes.
    base = random_element()
    r = Rotation.from_rotvec([0.3, -1.1, 0.7]).as_matrix()
    nodes, frame, law, offset = base
    k = element_stiffness(nodes, frame, law, offset)[0]
    k_rot = element_stiffness(nodes @ r.T, np.einsum("ij,ekjl->ekil", r, frame), law, offset)[0]
    q = np.kron(np.eye(6), r)
    np.testing.assert_allclose(k_rot, q @ k @ q.T, atol=1e-9 * np.abs(k).max())


def cantilever_frequencies(elements, **law):
    modes = WingStructure(Wing(**UNIFORM, **law, elements=elements)).modes
    bending = [f for f, d in zip(modes.frequencies_hz, modes.descriptions) if "bending" in d and "chordwise" not in d]
    torsion = [f for f, d in zip(modes.frequencies_hz, modes.descriptions) if "torsion" in d]
    return np.array(bending[:3]), torsion[0]


def exact_cantilever():
    """Euler-Bernoulli clamped-free: f_n = (beta_n L)^2 / (2 pi L^2) sqrt(EI/m); torsion f = sqrt(GJ/I)/(4 L)."""
    beta_l = np.array([1.875104068711961, 4.694091132974175, 7.854757438237613])  # roots of cos x cosh x = -1
    length, ei, m = UNIFORM["semi_span"], UNIFORM["bending_stiffness"], UNIFORM["mass_per_length"]
    bending = beta_l**2 / (2 * np.pi * length**2) * np.sqrt(ei / m)
    torsion = np.sqrt(UNIFORM["torsional_stiffness"] / UNIFORM["torsional_inertia"]) / (4 * length)
    return bending, torsion


def test_uniform_cantilever_matches_euler_bernoulli_and_torsion_by_default():
    # Truth: closed-form Euler-Bernoulli and uniform-shaft torsion frequencies (e.g. Blevins,
    # Formulas for Natural Frequency and Mode Shape, tables 8-1 and 12-1). Issue 10: with the
    # default (axially and shear-rigid) law, 0.3 % at 10 elements; measured 0.005 / 0.07 / 0.24 %
    # and 0.014 %, the discretisation error of the 3-node element.
    bending, torsion = cantilever_frequencies(10)
    exact_b, exact_t = exact_cantilever()
    np.testing.assert_allclose(bending, exact_b, rtol=3e-3)
    assert abs(torsion / exact_t - 1) < 3e-3


def test_large_stand_in_stiffnesses_give_the_same_beam():
    # The stand-ins of earlier stick models (1e12 N) are the rigid beam within 1e-6.
    np.testing.assert_allclose(np.r_[cantilever_frequencies(10, **STAND_INS)],
                               np.r_[cantilever_frequencies(10, chordwise_bending_stiffness=1e12)], rtol=1e-6)


def test_cantilever_error_falls_as_elements_are_added():
    exact_b, exact_t = exact_cantilever()
    errors = []
    for n in (2, 3, 5, 8, 12):
        bending, torsion = cantilever_frequencies(n)
        errors.append(np.r_[np.abs(bending / exact_b - 1), abs(torsion / exact_t - 1)])
    errors = np.array(errors)
    assert np.all(np.diff(errors, axis=0) < 0), errors


def static_tip_response(wing, tip_load):
    """Solve K u = F for a load (6,) at the tip node; return the tip DOFs (6,)."""
    s = WingStructure(wing)
    force = np.zeros(s.size)
    force[-6:] = tip_load
    return np.linalg.solve(s.stiffness, force)[-6:]


def test_bend_twist_coupled_law_gives_the_coupling_of_its_compliance():
    # Independent calculation: a tip torque T gives a constant internal moment (0, T, 0) in
    # global axes = (T, 0, 0) in section axes (axis 1 = y). Curvatures = D^-1 [0 0 0 T 0 0];
    # twist rate kappa_1 and flap curvature kappa_2 are constant, so the tip twist is L kappa_1,
    # the tip flap rotation L kappa_2 (about section axis 2 = -x) and the tip deflection
    # uz = -L^2/2 kappa_2 ... with kappa_2 about -x: rotation about +x is -kappa_2 L, and a
    # positive rotation about +x (y toward z) lifts the tip: uz = -kappa_2 L^2 / 2.
    length, torque = 5.7, 1000.0
    d = np.diag([1e10, 1e10, 1e10, 2e5, 7e5, 3.5e7])
    d[3, 4] = d[4, 3] = 0.5 * np.sqrt(2e5 * 7e5)  # bend-twist coupling, 50 % of the geometric mean
    wing = Wing(**{k: v for k, v in UNIFORM.items() if k not in ("bending_stiffness", "torsional_stiffness")},
                stiffness_matrix=d.tolist(), elements=6)
    tip = static_tip_response(wing, np.r_[0, 0, 0, 0, torque, 0])
    kappa = np.linalg.solve(d, np.r_[0, 0, 0, torque, 0, 0])
    np.testing.assert_allclose(tip[4], length * kappa[3], rtol=1e-9)
    np.testing.assert_allclose(tip[3], -length * kappa[4], rtol=1e-9)
    np.testing.assert_allclose(tip[2], -0.5 * length**2 * kappa[4], rtol=1e-6)


def test_offset_material_frame_couples_axial_force_and_bending():
    # Independent calculation: the axial stiffness EA sits at an offset e above the reference
    # line. An axial tip force P on the reference line acts on the section as N = P and a
    # moment about the section's chordwise axis: M = r x F with r = -e z (reference from the
    # material origin), i.e. M = e P about +x. Material strains: eps = P/EA, kappa_x = e P / EI.
    # Back on the reference line the axial strain is eps + e kappa_x, so
    # tip uy = L P (1/EA + e^2/EI), tip rotation rx = L e P / EI, tip uz = L^2 e P / (2 EI).
    length, force, e = 5.7, 1.0e4, 0.1
    ea, ei = 1.0e8, 7.0e5
    d = np.diag([ea, 1e12, 1e12, 2e5, ei, 3.5e7])
    base = {k: v for k, v in UNIFORM.items() if k not in ("bending_stiffness", "torsional_stiffness")}
    wing = Wing(**base, stiffness_matrix=d.tolist(), material_frame={"offset_up": e}, elements=6)
    tip = static_tip_response(wing, np.r_[0, force, 0, 0, 0, 0])
    # rtol 1e-6: the law spans 1e5..1e12, so the solve loses ~7 digits to conditioning
    np.testing.assert_allclose(tip[1], length * force * (1 / ea + e**2 / ei), rtol=1e-6)
    np.testing.assert_allclose(tip[3], length * e * force / ei, rtol=1e-6)
    np.testing.assert_allclose(tip[2], 0.5 * length**2 * e * force / ei, rtol=1e-6)


def test_material_frame_rotation_rotates_the_law():
    # A law given in a frame rotated by 90 deg about the beam axis swaps flap and chordwise
    # bending: the same beam with EI_2 and EI_3 exchanged and no rotation.
    base = {k: v for k, v in UNIFORM.items() if k not in ("bending_stiffness", "torsional_stiffness")}
    law = np.diag([1e9, 1e9, 1e9, 2e5, 7e5, 3.5e7])
    swapped = np.diag([1e9, 1e9, 1e9, 2e5, 3.5e7, 7e5])
    rotated = WingStructure(Wing(**base, stiffness_matrix=law.tolist(), material_frame={"rotation_rad": [math.pi / 2, 0, 0]}))
    plain = WingStructure(Wing(**base, stiffness_matrix=swapped.tolist()))
    np.testing.assert_allclose(rotated.stiffness, plain.stiffness, atol=1e-6 * np.abs(plain.stiffness).max())


def test_rotation_matrix_matches_scipy():
    from dpflutter.structure.section import rotation_matrix

    for rotvec in ([0.0, 0.0, 0.0], [0.3, -1.1, 0.7], [np.pi / 2, 0, 0]):
        np.testing.assert_allclose(rotation_matrix(rotvec), Rotation.from_rotvec(rotvec).as_matrix(), atol=1e-14)


@pytest.mark.parametrize("elements", [1, 3, 7])
def test_cantilever_stiffness_has_positive_eigenvalues(elements):
    # The sign pitfall of paper Eq. 4: a clamped beam must have positive stiffness eigenvalues
    # (real parts > 0) although its stiffness is not symmetric: the flexible law alone, and the
    # default rigid-component beam as its pencil with the mass (omega^2 > 0).
    flexible = WingStructure(Wing(**UNIFORM, **STAND_INS, elements=elements))
    assert np.linalg.eigvals(flexible.stiffness).real.min() > 0
    rigid = WingStructure(Wing(**UNIFORM, elements=elements))
    assert rigid.modes.frequencies_hz.min() > 0


def test_assembled_stiffness_is_shared_only_between_equal_inputs():
    """The beam-stiffness cache is keyed on the numbers the assembly reads: a wing that differs in
    mass only gets the very same (read-only) matrix, one that differs in GJ by 1e-9 a new one."""
    from dpflutter.model.load import load_model
    from dpflutter.structure.assembly import WingStructure, beam_stiffness, clear_stiffness_cache

    wing = load_model("examples/p2006t.yaml").wing
    clear_stiffness_cache()
    base = WingStructure(wing)
    heavier = WingStructure(wing.model_copy(update={"mass_per_length": wing.mass_per_length * 1.1}))
    stiffer = WingStructure(wing.model_copy(update={"torsional_stiffness": wing.torsional_stiffness * (1 + 1e-9)}))
    k = beam_stiffness(base.mesh, base.sections)
    assert beam_stiffness(heavier.mesh, heavier.sections) is k and not k.flags.writeable
    other = beam_stiffness(stiffer.mesh, stiffer.sections)
    assert other is not k and np.abs(other - k).max() > 0
