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


def test_table_ranks_by_elasticity_and_plot_is_written(tmp_path):
    out = run("--all", "--plot", str(tmp_path))
    assert out.exit_code == 0, out.output
    rows = [line.split()[0] for line in out.stdout.splitlines() if line.startswith(("wing.", "propellers[", "flight."))]
    api = dpflutter.sensitivities(dpflutter.load_model(EXAMPLE), rows)
    sizes = [abs(api.elasticity(p, "critical_speed")) for p in rows]
    # the API recomputes the derivatives in another run: central differences of assembled matrices
    # agree with the CLI's to ~1e-8 of the largest elasticity, so near-ties (and the fields without
    # effect, elasticity ~1e-10) may swap at that level only
    slack = 1e-6 * max(sizes)
    assert all(a >= b - slack for a, b in zip(sizes, sizes[1:])) and rows[0] == "wing.semi_span"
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
    assert data["refused"] == {"wing.chord[1]": message}
    fields = continuous_fields(dpflutter.load_model(EXAMPLE))
    assert set(data["derivatives"]) == set(fields) - {"wing.chord[1]"}
    assert "left out, no derivative: wing.chord[1]" in out.stderr
    table = run("--all")
    assert table.exit_code == 0 and "left out (no derivative here): wing.chord[1]" in table.stdout
    assert run("--param", "wing.chord[1]").exit_code == 2  # asked for by name, it is an error
