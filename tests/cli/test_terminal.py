"""What the command line shows on an 80-column terminal: help, tables, precision, --debug."""

import re

import pytest
from click.testing import CliRunner

from dpflutter.cli.app import COMMANDS, cli
from dpflutter.errors import ModelError

EXAMPLE = "examples/p2006t.yaml"


@pytest.fixture(autouse=True)
def eighty_columns(monkeypatch):
    monkeypatch.setenv("COLUMNS", "80")


def run(*args):
    return CliRunner().invoke(cli, list(args), catch_exceptions=False)


def test_help_lists_every_command_with_its_whole_first_sentence():
    text = run("--help").stdout
    assert "..." not in text.split("Commands:")[1]  # (the usage line ends in "[ARGS]...")
    for name in COMMANDS:
        command = cli.get_command(None, name)
        first = " ".join(command.help.split("\n\n")[0].split())
        listed = re.search(rf"^  {name} +(.*?)(?=^  \S|\Z)", text, re.M | re.S).group(1)
        assert " ".join(listed.split()) == first


def test_every_option_of_every_command_has_help():
    for name in COMMANDS:
        for param in cli.get_command(None, name).params:
            if param.param_type_name == "option":
                assert param.help, f"{name} {param.opts}"


def test_debug_works_after_the_subcommand_too():
    quiet = CliRunner().invoke(cli, ["flutter", "absent.yaml"])
    assert quiet.exit_code == 2 and quiet.stderr.strip() == "error: absent.yaml: no such file"
    for args in (["--debug", "flutter", "absent.yaml"], ["flutter", "absent.yaml", "--debug"]):
        with pytest.raises(ModelError, match="no such file"):
            CliRunner().invoke(cli, args, catch_exceptions=False)


@pytest.mark.parametrize("args", [
    ("flutter", EXAMPLE),
    ("modes", EXAMPLE),
    ("convergence", EXAMPLE, "--max-elements", "2"),
    ("sweep", EXAMPLE, "--param", "propellers[0].span_position", "--values", "0.1:0.9:2", "--param",
     "wing.torsional_stiffness", "--values", "2e5", "--no-progress"),
    ("layouts", EXAMPLE, "--engines", "1,3", "--no-progress"),
])
def test_tables_fit_an_80_column_terminal(args):
    out = run(*args).stdout
    assert max(map(len, out.splitlines())) <= 80, out


def test_study_tables_print_speeds_to_the_models_precision_and_say_where_engines_sit():
    # speeds are refined to analysis.speed_tolerance = 0.01 m/s: two decimals, no more
    out = run("layouts", EXAMPLE, "--engines", "1,3", "--no-progress").stdout
    rows = re.findall(r"^ +([13]) +([\d.]+) +(\d+) +([\d.]+) +(flutter|divergence) ", out, re.M)
    assert [r[0] for r in rows] == ["1", "3"]
    assert all(re.fullmatch(r"\d+\.\d\d", r[3]) and re.fullmatch(r"\d\.\d{3}", r[1]) for r in rows)
    assert re.search(r"engines at 0\.95, 2\.85, 4\.75 m from the root", out)  # the example's semi-span 5.7 m in thirds


def test_clearance_table_fits_80_columns(capsys):
    # long case names stand on a line of their own above their numbers
    import dpflutter
    from dpflutter.cli.clearance import print_table

    data = dpflutter.load_model(EXAMPLE).model_dump(mode="json")
    data["wing"]["elements"], data["flight"]["speed_points"] = 2, 40  # a small, fast model: the layout is the point
    data["clearance"] = {"tolerances": {}}
    model = dpflutter.Model.model_validate(data)
    print_table(dpflutter.flutter_clearance(model, 110.0, altitudes=[model.flight.altitude]))
    out = capsys.readouterr().out
    assert max(map(len, out.splitlines())) <= 80, out
    assert "\npropellers[0]: pitch and yaw mount stiffness 50 %\n" in out
