"""``dpflutter modes`` and ``convergence`` on the bundled example."""

import json

from click.testing import CliRunner

from dpflutter.cli.app import cli

EXAMPLE = "examples/p2006t.yaml"


def run(*args):
    return CliRunner().invoke(cli, list(args), catch_exceptions=False)


def test_modes_prints_a_readable_table():
    result = run("modes", EXAMPLE)
    assert result.exit_code == 0
    lines = result.output.splitlines()
    assert "frequency (Hz)" in lines[1]
    assert "1st bending" in lines[2]


def test_modes_json_has_ascending_natural_frequencies():
    result = run("modes", EXAMPLE, "--json")
    data = json.loads(result.stdout)
    freqs = data["natural_frequencies_hz"]
    assert freqs == sorted(freqs) and freqs[0] > 0


def test_modes_plot_writes_mode_shapes(tmp_path):
    result = run("modes", EXAMPLE, "--case", "wing-only", "--count", "3", "--plot", str(tmp_path))
    assert result.exit_code == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["mode_01.png", "mode_02.png", "mode_03.png"]


def test_convergence_json_and_plot(tmp_path):
    result = run("convergence", EXAMPLE, "--max-elements", "4", "--json", "--plot", str(tmp_path))
    data = json.loads(result.stdout)
    assert data["elements"] == [1, 2, 3, 4]
    assert (tmp_path / "convergence.png").exists()
