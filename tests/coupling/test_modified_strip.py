"""Modified strip analysis and Prandtl-Glauert compressibility in the assembled wing system.

Truths: the lattice's own steady load (the strip terms must carry exactly the lift and moment
of the lattice in the steady limit), the 2-D Prandtl-Glauert rule (strip theory at Mach M is
strip theory with a0 / beta), and exactness of the Mach interpolation at its nodes.
"""

import numpy as np
import pytest

from dpflutter import analyze, load_model
from dpflutter.aero import compressibility
from dpflutter.aero.lifting_surface import steady_loading
from dpflutter.coupling.system import (
    RY, UZ, add_wing_aerodynamics, air_density, build_system, wing_planform, wing_strips, wing_structure,
)
from dpflutter.model.schema import Model
from dpflutter.solve.parametric import SecondOrderSystem
from dpflutter.structure.mesh import DOFS_PER_NODE

EXAMPLE = "examples/p2006t.yaml"


def variant(wing=None, flight=None, propellers=None):
    data = load_model(EXAMPLE).model_dump()
    data["wing"].update(wing or {})
    data["flight"].update(flight or {})
    if propellers is not None:
        data["propellers"] = propellers
    return Model.model_validate(data)


def static_stiffness(system, u):
    """Stiffness with the lag states at rest: K(U) + B(U) Zz(U)^-1 Zq(U) (z' = 0)."""
    k = system.matrix("stiffness", u)
    return k + system.matrix("lag_coupling", u) @ np.linalg.solve(system.matrix("lag_decay", u), system.matrix("lag_from_q", u))


@pytest.mark.parametrize("section", [(2 * np.pi, 0.25), (0.9 * 2 * np.pi, 0.27)])
def test_steady_strip_loads_are_the_lattice_loads(section):
    # A uniform twist alpha = 1 rad (ry = 1 at every node) at speed U: the aerodynamic nodal
    # forces must be the lattice lift on each strip, q (a0 / 2 pi) L_s, and the moments about
    # the elastic axis (x = 0) that lift at its centre, shifted by the section's own x_ac - c/4.
    a0, ac = section
    model = variant(wing={"aerodynamic_model": "modified-strip", "lift_curve_slope": a0, "aerodynamic_center": ac}, propellers=[])
    system = build_system(model, "wing-only", constrain=False)  # nodal DOFs, as the strips know them
    structure = wing_structure(model.wing)
    u, rho = 120.0, air_density(model)
    twist = np.zeros(system.n)
    twist[RY::DOFS_PER_NODE] = 1.0
    force = -(static_stiffness(system, u) - system.matrix("stiffness", 0.0)) @ twist
    nodes = np.arange(1, structure.mesh.n_nodes)
    bounds = structure.mesh.volume_bounds[nodes]
    lift, x_center = steady_loading(wing_planform(model.wing)).on_strips(bounds)
    chord = structure.sections.chord(bounds.mean(axis=1))
    q = 0.5 * rho * u**2
    expected_lift = q * a0 / (2 * np.pi) * lift
    expected_moment = -expected_lift * (x_center + (ac - 0.25) * chord)  # nose up positive
    base = DOFS_PER_NODE * (nodes - 1)
    assert np.allclose(force[base + UZ], expected_lift, rtol=1e-12)
    assert np.allclose(force[base + RY], expected_moment, rtol=1e-10, atol=1e-12 * np.abs(expected_moment).max())


def test_strip_lift_slopes_are_below_two_pi_and_sum_to_the_lattice_lift():
    # Every strip's lift slope is below 2 pi (the finite wing loses lift to its trailing
    # vortices) and their area-weighted sum is the lattice's lift over the strips (times the
    # section's a0 / 2 pi: the example gives a0 = 6.283185).
    model = variant(wing={"aerodynamic_model": "modified-strip"})
    structure = wing_structure(model.wing)
    g = wing_strips(structure).geometry
    assert np.all(g.lift_curve_slope < 2 * np.pi)
    area = 2 * g.semi_chord * g.width
    lift = steady_loading(wing_planform(model.wing)).on_strips(structure.mesh.volume_bounds[1:])[0]
    assert np.isclose(np.sum(g.lift_curve_slope * area), model.wing.lift_curve_slope / (2 * np.pi) * lift.sum(), rtol=1e-12)


def test_default_is_strip_theory_with_the_given_section():
    model = load_model(EXAMPLE)
    assert model.wing.aerodynamic_model == "strip" and model.flight.compressibility == "incompressible"
    g = wing_strips(wing_structure(model.wing)).geometry
    assert g.lift_curve_slope == model.wing.lift_curve_slope and g.aerodynamic_center == model.wing.aerodynamic_center


def test_prandtl_glauert_strip_theory_is_strip_theory_with_a0_over_beta():
    # 2-D Prandtl-Glauert: at speed U the compressible strip model equals the incompressible one
    # with lift slope a0 / beta(U); apparent mass and the Wagner lag are kept incompressible.
    u = 200.0
    compressible = variant(flight={"compressibility": "prandtl-glauert"}, propellers=[])
    beta = float(compressibility.beta(u / compressible.flight.sound_speed))
    scaled = variant(wing={"lift_curve_slope": compressible.wing.lift_curve_slope / beta}, propellers=[])
    a, b = build_system(compressible, "wing-only"), build_system(scaled, "wing-only")
    for name in ("stiffness", "damping", "lag_coupling", "lag_from_q", "lag_from_rate", "lag_decay"):
        x, y = a.matrix(name, u), b.matrix(name, u)
        assert np.allclose(x, y, rtol=1e-12, atol=1e-12 * np.abs(y).max()), name
    assert np.array_equal(a.mass, b.mass)


def aero_matrices(structure, a, nodes, u):
    system = SecondOrderSystem(np.zeros((structure.size, structure.size)), 2 * (structure.mesh.n_nodes - 1), list(structure.labels))
    add_wing_aerodynamics(system, structure, 0.96, (a, nodes))
    return [system.matrix(name, u) for name in ("stiffness", "damping", "lag_coupling", "lag_from_rate")]


def test_modified_strip_mach_interpolation_is_exact_at_the_nodes_and_close_between():
    # At a node speed the interpolated matrices are that node's lattice solution; between nodes
    # they must match a lattice solved at the exact Mach number to 1e-4 of the largest entry
    # (MODIFIED_STRIP_NODES was chosen for this, up to Mach 0.91).
    model = variant(wing={"aerodynamic_model": "modified-strip"}, flight={"compressibility": "prandtl-glauert"})
    structure, a = wing_structure(model.wing), model.flight.sound_speed
    nodes = compressibility.beta_nodes(model.flight.speed_range[1] / a, compressibility.MODIFIED_STRIP_NODES)
    for b in nodes[1::2]:
        u = a * compressibility.node_mach(b)
        for x, y in zip(aero_matrices(structure, a, nodes, u), aero_matrices(structure, a, (b,), u)):
            assert np.allclose(x, y, rtol=1e-10, atol=1e-10 * np.abs(y).max())
    for u in (50.0, 155.0, 290.0):
        b = float(compressibility.beta(u / a))
        for x, y in zip(aero_matrices(structure, a, nodes, u), aero_matrices(structure, a, (b,), u)):
            assert np.abs(x - y).max() < 1e-4 * np.abs(y).max()


def test_compressibility_raises_the_lift_and_lowers_the_divergence_speed():
    # Prandtl-Glauert raises the circulatory lift (1 / beta > 1), so the divergence speed
    # (q_D proportional to 1 / a0 for a uniform wing) must fall, for both aerodynamic models;
    # for strip theory the compressible q_D satisfies q_D = q_D,incompressible beta(U_D).
    for aero in ("strip", "modified-strip"):
        base = analyze(variant(wing={"aerodynamic_model": aero}, propellers=[]), "wing-only").divergence.speed
        model = variant(wing={"aerodynamic_model": aero}, flight={"compressibility": "prandtl-glauert"}, propellers=[])
        found = analyze(model, "wing-only").divergence.speed
        assert found < base
        if aero == "strip":
            beta = float(compressibility.beta(found / model.flight.sound_speed))
            assert abs(found**2 / (beta * base**2) - 1) < 2e-4  # speed tolerance 0.01 m/s on ~150 m/s


def test_yates_collocation_point_and_pitch_rate_moment_as_published():
    """Truth: Yates' modified strip as published (NASA LAR-10199, flutter.f90 of the Public Domain
    Aeronautical Software collection): Theodorsen's 1/2 becomes c_la / 2 pi + a_c, with a_c the
    local aerodynamic centre aft of mid-chord in semi-chords, so the downwash is taken
    d = b (c_la / 2 pi + a_c - a) aft of the elastic axis and the pitch-rate apparent moment is
    -pi rho b^3 U (c_la / 2 pi + a_c - a) alpha'. Written here from those formulas, to rounding."""
    from dpflutter.aero.wagner import strip_aerodynamics

    model = variant(wing={"aerodynamic_model": "modified-strip", "lift_curve_slope": 5.9, "aerodynamic_center": 0.27})
    g = wing_strips(wing_structure(model.wing)).geometry
    b, a = g.semi_chord, 2 * model.wing.elastic_axis - 1
    a_c = 2 * np.asarray(g.aerodynamic_center) - 1
    arm = b * (g.lift_curve_slope / (2 * np.pi) + a_c - a)
    np.testing.assert_allclose(g.collocation_arm, arm, rtol=1e-13)
    aero = strip_aerodynamics(g, 1.0)
    np.testing.assert_allclose(aero.w_rate[:, 0, 1], arm, rtol=1e-13)
    np.testing.assert_allclose(aero.c1_apparent[:, 1, 1], np.pi * b**2 * g.width * b * arm / b, rtol=1e-13)
    # strip theory keeps Theodorsen's: the three-quarter chord and (1/2 - a)
    strip = wing_strips(wing_structure(load_model(EXAMPLE).wing)).geometry
    np.testing.assert_allclose(strip.collocation_arm, strip.semi_chord * (0.5 - a), rtol=1e-13)
    np.testing.assert_allclose(strip_aerodynamics(strip, 1.0).c1_apparent[:, 1, 1],
                               np.pi * strip.semi_chord**3 * strip.width * (0.5 - a), rtol=1e-13)
