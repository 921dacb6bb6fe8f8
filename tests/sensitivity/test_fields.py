"""dA/dp of model fields: differences of assembled state matrices on the problem's own basis."""

import numpy as np
import pytest

import dpflutter
from dpflutter.analysis import Problem
from dpflutter.errors import StudyError
from dpflutter.sensitivity.fields import FORWARD_STEP, STEP, breakpoints, matrix_slope, state_matrix_on_basis
from dpflutter.studies.paths import continuous_fields, with_values


@pytest.fixture(scope="module")
def example():
    return dpflutter.load_model("examples/p2006t.yaml")


def test_linear_field_difference_is_exact(example):
    """A depends linearly on GJ (K is linear in the law, M does not depend on it): the central
    difference with STEP must equal one with a 1e4 x larger step to rounding (1e-7 relative:
    eps / STEP of each entry, measured, far below what a curvature would leave at 1e-2)."""
    problem = Problem(example)
    slope = matrix_slope(problem, "wing.torsional_stiffness")
    data = example.model_dump(mode="json")
    big = 1e-2 * slope.value
    plus, minus = (state_matrix_on_basis(problem, with_values(data, {"wing.torsional_stiffness": slope.value + d}))
                   for d in (big, -big))
    reference = (plus.at(150.0) - minus.at(150.0)) / (2 * big)
    assert np.linalg.norm(slope.central(150.0) - reference) < 1e-7 * np.linalg.norm(reference)
    assert slope.step == pytest.approx(FORWARD_STEP * slope.value) and not slope.one_sided  # GJ >> 1 N m^2: relative
    assert slope.builds == 1 and slope.increase is slope.decrease is slope.rate  # smooth: one build, forward


def test_field_at_a_bound_is_differentiated_from_inside(example):
    """nacelle_mass = 0 is allowed (>= 0) but -h is not: the 3-point one-sided difference from the
    inside must match the derivative extrapolated from inside, 2 D(d) - D(2 d) with D the central
    difference at d = 1e-3 kg (error ~ d^2 of the third derivative over the first, 2e-6 measured:
    A ~ M^-1 changes on a scale of a few kg, the rotor's 8 kg; checked to 1e-5)."""
    data = example.model_dump(mode="json")

    def problem(mass):
        return Problem(with_values(data, {"propellers[0].nacelle_mass": mass}))

    edge = matrix_slope(problem(0.0), "propellers[0].nacelle_mass")
    assert edge.one_sided and edge.decrease is None and edge.sides(150.0)[1] is None
    def central(mass):  # D(mass): the central difference with the step of a central difference
        h = STEP
        at = [state_matrix_on_basis(problem(mass), with_values(data, {"propellers[0].nacelle_mass": mass + d})) for d in (h, -h)]
        return (at[0].at(150.0) - at[1].at(150.0)) / (2 * h)

    reference = 2 * central(1e-3) - central(2e-3)
    assert np.linalg.norm(edge.central(150.0) - reference) < 1e-5 * np.linalg.norm(reference)


def test_reduced_basis_is_frozen(example):
    """With a reduced modal basis the changed model is projected on the problem's own in-vacuo modes:
    the unchanged model gives back exactly the problem's matrix (its basis is not found again,
    whose mode signs and mixing could change with the field)."""
    data = example.model_dump(mode="json")
    data["analysis"]["reduced_modes"] = 20
    reduced = dpflutter.Model.model_validate(data)
    problem = Problem(reduced)
    same = state_matrix_on_basis(problem, reduced)
    assert np.array_equal(same.at(120.0), problem.matrix.at(120.0))
    assert matrix_slope(problem, "propellers[0].nacelle_mass").central(120.0).shape == (problem.matrix.size,) * 2


def test_paths_that_cannot_be_differentiated(example):
    problem = Problem(example)
    for path, message in [
        ("wing.elements", "whole number"),
        ("propellers[0].rotor_polar_inertia", "is not set"),
        ("wing.span", "no such field"),
        ("wing.semi_span[1]", "one number, not a property"),
    ]:
        with pytest.raises(StudyError, match=message):
            dpflutter.sensitivities(example, [path]) if "[1]" in path else matrix_slope(problem, path)


def test_continuous_fields_are_the_design(example):
    fields = continuous_fields(example)
    assert "wing.torsional_stiffness" in fields and "propellers[0].span_position" in fields
    assert "wing.chord[0]" in fields and "wing.chord[1]" in fields
    assert not any(f.startswith(("analysis", "flight.speed")) or f == "wing.elements" for f in fields)


def test_smooth_fields_take_one_build_and_agree_with_central_differences(example):
    """Away from a breakpoint a field is differenced forward (one build), as systems, exact in M^-1
    (SecondOrderSystem.state_derivative). For every continuous field of the example it must agree
    with central differences of the state matrices with a 1e-4 relative step (truncation ~1e-8 of
    the derivative, rounding eps ||A|| / h ~ 1e-12) to 1e-4 of the norm: 2.5e-5 measured (the
    material frame's rotation; the error is 1e-7 times the matrices' own curvature). Differences of
    whole state matrices with the forward step itself were 2.4e-4 off for the advance ratio
    (rounding, eps ||A|| / h), and a kink that :func:`breakpoints` does not know of would show here
    as an O(1) disagreement."""
    problem = Problem(example)
    data = example.model_dump(mode="json")
    for path in continuous_fields(example):
        slope = matrix_slope(problem, path, data)
        if slope.one_sided:
            continue
        assert slope.builds == 1, path  # the example has no field at a breakpoint
        h = 1e-4 * max(abs(slope.value), 1.0)
        plus, minus = (state_matrix_on_basis(problem, with_values(data, {path: slope.value + d})) for d in (h, -h))
        central = (plus.at(150.0) - minus.at(150.0)) / (2 * h)
        forward = slope.central(150.0)
        assert np.linalg.norm(forward - central) <= 1e-4 * np.linalg.norm(central) + 1e-300, path


def test_breakpoints_take_both_sides(example):
    """A propeller on an element end (40 % of five elements' span) and an altitude at the
    tropopause are differenced on both sides, so that a kink can show; elsewhere one side."""
    data = example.model_dump(mode="json")
    assert list(breakpoints(example, "propellers[0].span_position")) == pytest.approx([0.0, 0.2, 0.4, 0.6, 0.8, 1.0])
    assert list(breakpoints(example, "flight.altitude")) == [11000.0]
    assert breakpoints(example, "wing.torsional_stiffness").size == 0
    on_end = Problem(with_values(data, {"propellers[0].span_position": 0.4}))
    assert matrix_slope(on_end, "propellers[0].span_position").builds == 2
    high = Problem(with_values(data, {"flight.altitude": 11000.0}))
    both = matrix_slope(high, "flight.altitude")
    assert both.builds == 2 and not both.one_sided
    plus, minus = both.sides(150.0)
    assert np.linalg.norm(plus - minus) > 1e-3 * np.linalg.norm(plus)  # the lapse rate's kink shows


def test_fixed_basis_keeps_the_coordinates_when_the_constraint_choice_changes():
    """Problem.on_basis_of (the OpenMDAO component's fixed basis) projects a changed design on the
    initial design's in-vacuo modes, whose rows are the initial design's kept DOFs. A 1e-4 change of
    the HALE wing's semi-span flips the pivoted QR's choice of kept DOFs (a tie), and the design was
    projected with its rows mismatched: its roots jumped by 0.4-0.6 % (4.663 -> 4.681 and 37.87 ->
    37.63 rad/s at 20 m/s). In the initial design's choice (coupling.system.in_selection_of) they
    move smoothly, by the change's order (1e-4): checked to 5e-4."""
    from dpflutter.coupling.system import wing_structure

    data = dpflutter.load_model("examples/hale.yaml").model_dump(mode="json")
    data["analysis"]["reduced_modes"] = 12
    base = dpflutter.Model.model_validate(data)
    changed = with_values(data, {"wing.semi_span": data["wing"]["semi_span"] * (1 + 1e-4)})
    assert not wing_structure(changed.wing).constraint.same_selection(wing_structure(base.wing).constraint)
    initial = Problem(base)
    moved = Problem(changed).on_basis_of(initial)
    def oscillatory(problem):
        roots = np.linalg.eigvals(problem.matrix.at(20.0))
        return np.sort(roots[roots.imag > 1.0].imag)[:6]
    np.testing.assert_allclose(oscillatory(moved), oscillatory(initial), rtol=5e-4)
