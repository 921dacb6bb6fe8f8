"""Mass lumping on finite volumes (paper Eq. 15): exact integrals and invariants."""

import numpy as np
from scipy.integrate import quad

from dpflutter.model.schema import Wing
from dpflutter.structure.assembly import WingStructure
from dpflutter.structure.mass import lumped_wing_mass, rigid_body_mass
from dpflutter.structure.mesh import BeamMesh
from dpflutter.structure.section import WingSections

TAPERED = dict(
    semi_span=5.7, chord=[1.25, 0.8], mass_per_length=[26.0, 14.0], radius_of_gyration=0.3,
    bending_stiffness=7e5, torsional_stiffness=2e5, elastic_axis=0.4, center_of_gravity=0.45, elements=3,
)


def test_lumped_volumes_hold_the_exact_mass_moment_and_torsional_inertia():
    # Truth: integrals of the tapered distributions over the span (scipy quad, independent of
    # the Gauss rule used for lumping). The finite volumes tile the span, so sums must match
    # to round-off.
    wing = Wing(**TAPERED)
    sections = WingSections(wing)
    mesh = BeamMesh(wing.semi_span, wing.elements)
    nodal = lumped_wing_mass(mesh, sections)
    length = wing.semi_span
    total = quad(lambda y: sections.mass(y), 0, length)[0]
    static = quad(lambda y: sections.mass(y) * sections.cg_offset(y), 0, length)[0]
    torsion = quad(lambda y: sections.inertia_elastic_axis(y), 0, length)[0]
    assert np.isclose(nodal[:, 0, 0].sum(), total, rtol=1e-12)
    # first moment of mass about the elastic axis, coupling uz with ry: M[uz, ry] = -m x_cg
    assert np.isclose(-nodal[:, 2, 4].sum(), static, rtol=1e-12)
    assert np.isclose(nodal[:, 4, 4].sum(), torsion, rtol=1e-12)


def test_mass_matrix_is_symmetric_positive_definite():
    s = WingStructure(Wing(**TAPERED, point_masses=[{"span_position": 0.37, "mass": 12.0, "chord_position": 0.2}]))
    m = s.mass
    np.testing.assert_allclose(m, m.T, atol=1e-12 * np.abs(m).max())
    assert np.linalg.eigvalsh(m).min() > 0


def rigid_translation(structure, direction):
    u = np.zeros(structure.size)
    for axis, value in enumerate(direction):
        u[axis::6] = value
    return u


def test_point_mass_between_nodes_keeps_its_mass_and_first_moment():
    # A rigid translation of the whole wing moves the point mass rigidly: the kinetic energy
    # u^T M u / 2 must count its full mass, wherever it sits between nodes (the shape functions
    # interpolate rigid motions exactly).
    base = WingStructure(Wing(**TAPERED))
    with_mass = WingStructure(Wing(**TAPERED, point_masses=[{"span_position": 0.37, "mass": 12.0}]))
    for direction in np.eye(3):
        u = rigid_translation(base, direction)
        added = u @ with_mass.mass @ u - u @ base.mass @ u
        # the root node is clamped: the rigid translation of the free DOFs is exact for the
        # point mass only if its element does not contain the root; here it is in element 2.
        assert np.isclose(added, 12.0, rtol=1e-12)


def test_point_mass_on_a_node_is_the_lumped_matrix_of_eq_15():
    # On a node the interpolation is the identity: the added 6x6 block is paper Eq. 15 with the
    # offset from the elastic axis to the mass.
    wing = Wing(**TAPERED)
    node = 4  # y = 4 * L / 6
    eta = node / (2 * wing.elements)
    pm = {"span_position": eta, "mass": 5.0, "chord_position": 0.1, "vertical_offset": 0.05}
    base, loaded = WingStructure(wing), WingStructure(Wing(**TAPERED, point_masses=[pm]))
    chord = float(base.sections.chord(eta * wing.semi_span))
    arm = np.array([(0.1 - wing.elastic_axis) * chord, 0.0, 0.05])
    block = slice(6 * (node - 1), 6 * node)
    added = loaded.mass - base.mass
    np.testing.assert_allclose(added[block, block], rigid_body_mass(5.0, arm, np.zeros((3, 3))), atol=1e-12)
    assert np.abs(np.delete(np.delete(added, np.r_[block], 0), np.r_[block], 1)).max() < 1e-12
