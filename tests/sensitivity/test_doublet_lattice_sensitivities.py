"""Sensitivities with the doublet lattice against central differences of the whole analysis."""

import pytest

import dpflutter
from dpflutter.analysis import critical_speeds
from dpflutter.studies.paths import with_values

#: The analyses' speed tolerance, m/s: with a 1e-3 relative step it resolves the derivatives to
#: 1e-6 / (2e-3 p) per unit, below 1e-5 of them for every field here.
TIGHT = 1e-6
#: structural, mass, propeller and planform fields (the last two recompute the lattice's tables)
FIELDS = ("wing.torsional_stiffness", "wing.mass_per_length", "propellers[0].nacelle_mass", "wing.chord[0]", "wing.semi_span")


@pytest.fixture(scope="module")
def lattice_data():
    data = dpflutter.load_model("examples/p2006t.yaml").model_dump(mode="json")
    data["analysis"].update({"speed_tolerance": TIGHT, "reduced_modes": "full"})  # no basis to grow or to truncate
    data["flight"].update({"speed_range": [120.0, 240.0], "speed_points": 25})  # around both onsets: a faster sweep
    data["wing"].update({"aerodynamic_model": "doublet-lattice", "lattice": {"spanwise": 1, "chordwise": 4}})
    return data


@pytest.fixture(scope="module")
def lattice_sensitivities(lattice_data):
    return dpflutter.sensitivities(dpflutter.Model.model_validate(lattice_data), list(FIELDS))


@pytest.mark.parametrize("path", FIELDS)
def test_derivatives_match_central_differences(lattice_data, lattice_sensitivities, path):
    """Truth: (V(p + h) - V(p - h)) / (2 h), h = 1e-3 p, of the search at a 1e-6 m/s tolerance, on
    the coupled P2006T with a small lattice (1 x 4 panels a volume: the derivatives' accuracy does
    not depend on the lattice's size), at full order (a reduced basis frozen for the derivative
    but rebuilt by the differences would add its truncation: 4e-4 with 14 modes). Their truncation error is h^2 V''' / 6, about 1e-6 of the
    derivative here; agreement to 1e-4 relative, or to the differences' resolution for a speed that
    does not depend on the field (divergence on the wing's mass: a static instability)."""
    s = lattice_sensitivities
    p = s.values[path]
    h = 1e-3 * p
    up, down = (critical_speeds(with_values(lattice_data, {path: p + d})) for d in (h, -h))
    for key in ("flutter_speed", "divergence_speed"):
        numeric = (up[key] - down[key]) / (2 * h)
        assert abs(s.derivative(path, key) - numeric) <= 1e-4 * abs(numeric) + TIGHT / h, (key, numeric)


@pytest.mark.parametrize("path", ["wing.torsional_stiffness", "wing.semi_span", "propellers[0].nacelle_mass"])
def test_derivatives_on_a_reduced_basis_keeping_the_driven_lag_states(lattice_data, path):
    """On a fixed 12-mode basis the lattice keeps only the lag states its modes drive (exact:
    tests/solve/test_reduction.py); the derivative on that basis is that of the search on the same
    basis and the same kept lag states (the changed designs on_basis_of the base problem; the
    semi-span also changes the tables and the lag decay b / U; a propeller field changes the
    system by a part without lag states). Truth: central differences
    (h = 1e-3 p), agreement as above."""
    from dpflutter.analysis import Problem, search
    from dpflutter.sensitivity.design import differentiate

    data = {**lattice_data, "analysis": {**lattice_data["analysis"], "reduced_modes": 12}}
    base = Problem(dpflutter.Model.model_validate(data), "coupled")
    assert base.lag_basis is not None and base.solver_system.n_lag < base.system.n_lag
    s = differentiate(base, [path])
    p = s.values[path]
    h = 1e-3 * p
    up, down = (search(Problem(with_values(data, {path: p + d}), "coupled").on_basis_of(base)).summary() for d in (h, -h))
    for key in ("flutter_speed", "divergence_speed"):
        numeric = (up[key] - down[key]) / (2 * h)
        assert abs(s.derivative(path, key) - numeric) <= 1e-4 * abs(numeric) + TIGHT / h, (key, numeric)
