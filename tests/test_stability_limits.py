"""Aeroelastic limit cases with independent truths (issue 3)."""

import numpy as np
import pytest
import scipy.linalg

from dpflutter import analyze, load_model
from dpflutter.analysis import Problem
from dpflutter.coupling.system import build_system
from dpflutter.model.schema import Model
from dpflutter.solve.tracking import eigenvalues

EXAMPLE = "examples/p2006t.yaml"


def variant(wing=None, flight=None, **top):
    data = load_model(EXAMPLE).model_dump()
    data["wing"].update(wing or {})
    data["flight"].update(flight or {})
    data.update(top)
    return Model.model_validate(data)


def static_divergence_speeds(model, case):
    """Independent divergence speeds from statics: (K_s + U^2 G) q = 0 with the lag states at rest.

    At rest z' = 0 gives z = -Zz^-1 Zq q, so the static stiffness is K(U) + B(U) Zz(U)^-1 Zq(U),
    which is K_s + U^2 G for windmilling propellers and the wing (every term scales with U^2).
    """
    system = build_system(model, case)
    k_s = system.matrix("stiffness", 0.0)

    def static(u):
        k = system.matrix("stiffness", u)
        if system.n_lag:
            k = k + system.matrix("lag_coupling", u) @ np.linalg.solve(
                system.matrix("lag_decay", u), system.matrix("lag_from_q", u))
        return k

    g = static(1.0) - k_s
    assert np.allclose(static(100.0) - k_s, 1e4 * g, rtol=1e-9, atol=1e-12 * np.abs(k_s).max())
    u2 = scipy.linalg.eigvals(k_s, -g)
    u2 = u2[np.isfinite(u2) & (np.abs(u2.imag) < 1e-9 * np.abs(u2)) & (u2.real > 0)].real
    return np.sort(np.sqrt(u2))


@pytest.mark.parametrize("aerodynamics", ["strip", "modified-strip", "doublet-lattice"])
@pytest.mark.parametrize("case", ["wing-only", "coupled"])
def test_divergence_speed_agrees_with_the_static_eigenproblem(case, aerodynamics):
    model = variant(wing={"aerodynamic_model": aerodynamics, "lattice": {"spanwise": 1, "chordwise": 4}})
    result = analyze(model, case)
    exact = static_divergence_speeds(model, case)[0]
    assert abs(result.divergence.speed - exact) < 0.01


def test_uniform_wing_divergence_matches_the_strip_theory_closed_form():
    # Strip theory on a uniform clamped wing: GJ theta'' + q c e a0 theta = 0, theta(0) = 0,
    # theta'(L) = 0, so q_D = (pi / 2L)^2 GJ / (a0 c e) and U_D = sqrt(2 q_D / rho) (Hodges &
    # Pierce sec. 3.1; Bisplinghoff, Ashley & Halfman sec. 8-2). Tolerance 0.3 %: the strips
    # are piecewise constant over the finite volumes and the beam converges as h^2; with 12
    # elements the discretisation error is about 0.1 %.
    chord, gj, length, a0 = 1.0, 2.0e5, 5.7, 2 * np.pi
    model = variant(
        wing={"chord": chord, "elements": 12, "torsional_stiffness": gj, "mass_per_length": 15.0},
        flight={"speed_range": [50.0, 250.0], "speed_points": 60},
        propellers=[],
    )
    e = (0.5 - 0.25) * chord
    q_d = (np.pi / (2 * length)) ** 2 * gj / (a0 * chord * e)
    rho = analyze(model, "wing-only").density
    exact = np.sqrt(2 * q_d / rho)
    found = analyze(model, "wing-only").divergence.speed
    assert abs(found / exact - 1) < 3e-3, (found, exact)


def test_no_divergence_when_elastic_axis_cg_and_aerodynamic_centre_coincide():
    # With e = 0 the steady aerodynamic moment about the elastic axis vanishes: no static
    # instability at any speed (checked up to 600 m/s; the static eigenproblem's near-infinite
    # eigenvalues from a singular aerodynamic stiffness are rounding, far above that).
    model = variant(
        wing={"elastic_axis": 0.25, "center_of_gravity": 0.25, "aerodynamic_center": 0.25},
        flight={"speed_range": [10.0, 600.0], "speed_points": 120},
    )
    result = analyze(model, "wing-only")
    assert result.divergence is None
    assert np.all(static_divergence_speeds(model, "wing-only") > 1e4)


def test_roots_at_zero_speed_are_the_modes_with_air_mass_and_in_vacuo_without_air():
    # At U = 0 only the apparent (added) air mass remains: the roots are +-i omega of
    # (K, M + M_air); with rho = 0 they are the in-vacuo modes.
    base = load_model(EXAMPLE).model_dump()
    for p in base["propellers"]:  # undamped mounts: the truth is then the undamped problem (K, M)
        p.update(pitch_damping=0.0, yaw_damping=0.0)
    model = Model.model_validate(base)
    for density in (0.9627, 0.0):
        system = build_system(model, "coupled", density=density)
        matrix = system.state_matrix()
        roots = eigenvalues(matrix, np.array([0.0]))[0]
        modes = roots[roots.imag > 1e-6]
        omega2 = scipy.linalg.eigvals(system.matrix("stiffness", 0.0), system.mass)
        expected = np.sort(np.sqrt(omega2.real))
        np.testing.assert_allclose(np.sort(modes.imag)[:10], expected[:10], rtol=1e-9)


def test_no_flutter_reported_near_zero_speed_and_lag_roots_never_tracked():
    result = analyze(load_model(EXAMPLE), "coupled", speeds=np.linspace(0.1, 20.0, 12))
    assert result.crossings == []
    assert np.all(result.g <= 1e-9)
    assert np.all(result.frequency_hz > 1.0)  # lag roots are real: never among the tracked modes


def test_divergence_does_not_depend_on_wing_mass_but_flutter_does():
    # Divergence is static: mass cannot move it. Flutter is dynamic: it must move.
    light, heavy = (analyze(variant(wing={"mass_per_length": m}), "wing-only") for m in (12.0, 30.0))
    assert abs(light.divergence.speed - heavy.divergence.speed) < 0.01
    assert abs(light.flutter.speed - heavy.flutter.speed) > 1.0


def test_clean_wing_divergence_is_close_to_the_papers_critical_speed():
    # Published result: the paper's Table 3 gives 149 m/s for the clean P2006T wing (152 m/s in
    # its reference). Divergence does not depend on the wing mass, which the paper omits, so it
    # is the like-for-like comparison; 3 % allows for the unknown details of the paper's strips.
    result = analyze(load_model(EXAMPLE), "wing-only")
    assert abs(result.divergence.speed / 149.0 - 1) < 0.03


def test_problem_reuses_its_matrices():
    problem = Problem(load_model(EXAMPLE), "wing-only")
    assert problem.matrix is problem.matrix
