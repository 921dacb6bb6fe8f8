"""``dpflutter sensitivities``: JSON, ranked table, tornado chart, one-line errors."""

import json

import pytest
from click.testing import CliRunner

import dpflutter
from dpflutter.cli.app import cli

EXAMPLE = "examples/p2006t.yaml"


def run(*args):
    return CliRunner().invoke(cli, ["sensitivities", EXAMPLE, *args])


def test_json_has_the_issue_keys_and_the_api_values():
    out = run("--param", "wing.torsional_stiffness", "--param", "propellers[0].nacelle_mass", "--json")
    assert out.exit_code == 0, out.output
    data = json.loads(out.stdout)
    for key in ("critical_speed", "critical_type", "flutter_speed", "divergence_speed", "derivatives"):
        assert key in data
    row = data["derivatives"]["propellers[0].nacelle_mass"]
    assert set(row) == {"critical_speed", "flutter_speed", "divergence_speed", "flutter_frequency_hz"}
    api = dpflutter.sensitivities(dpflutter.load_model(EXAMPLE), ["propellers[0].nacelle_mass"])
    assert row["flutter_speed"] == pytest.approx(api.derivative("propellers[0].nacelle_mass", "flutter_speed"), rel=1e-12)
    assert data["critical_speed"] == pytest.approx(api.quantity("critical_speed"), rel=1e-12)


def test_table_ranks_by_the_scaled_derivative_and_plot_is_written(tmp_path):
    out = run("--all", "--plot", str(tmp_path))
    assert out.exit_code == 0, out.output
    rows = [line.split()[0] for line in out.stdout.splitlines() if line.startswith(("wing.", "propellers[", "flight."))]
    api = dpflutter.sensitivities(dpflutter.load_model(EXAMPLE), rows)
    sizes = [abs(api.scaled(p, "critical_speed")) for p in rows]
    # the API recomputes the derivatives in another run: central differences of assembled matrices
    # agree with the CLI's to ~1e-8 of the largest elasticity, so near-ties (and the fields without
    # effect, elasticity ~1e-10) may swap at that level only
    slack = 1e-6 * max(sizes)
    assert all(a >= b - slack for a, b in zip(sizes, sizes[1:]))
    # the frame offset at 0 m moves the divergence by -300 m/s per m: per 1 % of the mean chord it
    # ranks first (its elasticity is 0); the largest elasticity, the semi-span's, comes next
    assert rows[:2] == ["wing.material_frame.offset_aft", "wing.semi_span"]
    assert api.elasticity(rows[0], "critical_speed") == 0.0
    assert " -0 " not in out.stdout and " -0.000" not in out.stdout and "-0\n" not in out.stdout
    assert (tmp_path / "sensitivities_coupled.png").stat().st_size > 10_000


@pytest.mark.parametrize(
    "args, message",
    [
        ((), "give at least one --param"),
        (("--param", "wing.span"), "wing.span: no such field"),
        (("--param", "wing.elements"), "wing.elements: is a whole number"),
        (("--param", "wing.semi_span[0]"), "wing.semi_span[0]: wing.semi_span is one number"),
    ],
)
def test_bad_input_is_one_line_and_exit_2(args, message):
    out = run(*args)
    assert out.exit_code == 2
    lines = [line for line in out.stderr.splitlines() if line.strip()]
    assert len(lines) == 1 and message in lines[0] and "Traceback" not in out.output


def test_all_leaves_a_refused_field_out_and_keeps_the_others(refuse_field):
    """``--all`` on a model where one field has no derivative: exit 0, the field under "refused"
    with its reason, a warning on stderr, every other field differentiated (nothing computed is lost)."""
    from dpflutter.studies.paths import continuous_fields

    message = refuse_field("wing.chord[1]")
    out = run("--all", "--json")
    assert out.exit_code == 0, out.output
    data = json.loads(out.stdout)
    assert data["refused"]["wing.chord[1]"] == message
    fields = continuous_fields(dpflutter.load_model(EXAMPLE))
    assert set(data["derivatives"]) == set(fields) - {"wing.chord[1]"}
    assert "left out, no derivative: wing.chord[1]" in out.stderr
    table = run("--all")
    assert table.exit_code == 0 and "left out (no derivative here):\n" in table.stdout and "\n    wing.chord[1]: " in table.stdout
    assert run("--param", "wing.chord[1]").exit_code == 2  # asked for by name, it is an error


def test_unset_fields_are_refused_with_advice_that_fits_each_case():
    # --all lists every unset field under "refused"; each reason says what the field is
    data = json.loads(run("--all", "--json").stdout)
    refused = data["refused"]
    assert "flight.altitude instead" in refused["flight.density"]  # exclusive alternatives
    assert "propellers[0].advance_ratio instead" in refused["propellers[0].rpm"]
    assert "wing.radius_of_gyration instead" in refused["wing.torsional_inertia"]
    assert "axially rigid (an exact constraint" in refused["wing.axial_stiffness"]  # rigid: no number
    assert "computed from other fields (2/9 m_rotor R^2" in refused["propellers[0].rotor_polar_inertia"]
    asked = run("--param", "propellers[0].rpm")
    assert asked.exit_code == 2 and asked.stderr.strip() == f"error: {refused['propellers[0].rpm']}"
    # the derivatives are the reduced model's, and say so; --full-order differentiates the full model
    assert data["basis"]["reduced"] is True
    assert data["scales"]["wing.material_frame.offset_aft"]["from"].startswith("the mean chord")
    full = json.loads(run("--param", "wing.torsional_stiffness", "--full-order", "--json").stdout)
    assert full["basis"]["reduced"] is False
    # measured on this example: reduced and full critical-speed derivatives of GJ agree to 8e-6 (relative);
    # 5e-3 bounds "a few parts in a thousand", what the output promises
    assert full["derivatives"]["wing.torsional_stiffness"]["critical_speed"] == pytest.approx(
        data["derivatives"]["wing.torsional_stiffness"]["critical_speed"], rel=5e-3)
    assert "derivatives of the reduced model" in run("--param", "wing.torsional_stiffness").stdout
