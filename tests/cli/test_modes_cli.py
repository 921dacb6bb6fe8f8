"""``dpflutter modes`` and ``convergence`` on the bundled example."""

import json

import pytest

from click.testing import CliRunner

from dpflutter.cli.app import cli

EXAMPLE = "examples/p2006t.yaml"


def run(*args):
    return CliRunner().invoke(cli, list(args), catch_exceptions=False)


def test_modes_prints_a_readable_table():
    result = run("modes", EXAMPLE)
    assert result.exit_code == 0
    lines = result.output.splitlines()
    assert "frequency (Hz)" in lines[2]
    assert "1st bending" in lines[3]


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


def test_propellers_only_plot_shows_the_propeller_rotations(tmp_path):
    # the rigid wing has no DOFs: each mode plot holds the propeller's pitch and yaw at its station
    from dpflutter.coupling.system import build_system
    from dpflutter.model import load_model
    from dpflutter.plot.modes import mode_components
    from dpflutter.structure.modes import natural_modes

    result = run("modes", EXAMPLE, "--case", "propellers-only", "--plot", str(tmp_path))
    assert result.exit_code == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["mode_01.png", "mode_02.png"]
    system = build_system(load_model(EXAMPLE), "propellers-only", density=0.0)
    modes = natural_modes(system.matrix("stiffness", 0.0), system.mass, system.labels)
    parts = mode_components(modes.shapes[:, 0], system.labels)
    assert not any(parts[dof][0].size for dof in ("uz", "ux", "ry"))
    assert list(parts["pitch"][0]) == [0] and list(parts["yaw"][0]) == [0]


@pytest.mark.parametrize("command", ["modes", "flutter", "sweep"])
def test_propellers_only_without_propellers_is_one_clear_line(command):
    args = [command, "examples/goland.yaml", "--case", "propellers-only"]
    if command == "sweep":
        args += ["--param", "wing.chord", "--values", "1.8,2.0"]
    result = CliRunner().invoke(cli, args)
    assert result.exit_code == 2
    assert result.stderr.splitlines() == [result.stderr.strip()] and result.stdout == ""
    assert "case 'propellers-only'" in result.stderr and "'propellers' list is empty" in result.stderr
    assert "Traceback" not in result.output
