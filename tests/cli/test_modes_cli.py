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


def small_lattice_model(tmp_path, aerodynamic_model="doublet-lattice"):
    """The example with 2 elements and the doublet lattice: a lattice study in seconds."""
    import yaml

    data = yaml.safe_load(open(EXAMPLE))
    data["wing"].update(elements=2, aerodynamic_model=aerodynamic_model)
    path = tmp_path / "small.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def test_lattice_convergence_reports_the_analysis_of_each_lattice(tmp_path):
    """Truth: dpflutter.critical_speeds on the model with that lattice set in the file; a row per
    lattice, in the order given, with its panels on the half-wing ((2 E + 1) S C)."""
    import yaml

    import dpflutter
    from dpflutter.model.load import model_from_data

    path = small_lattice_model(tmp_path)
    result = run("convergence", str(path), "--lattice", "1x2", "--lattice", "2X4", "--case", "wing-only", "--json")
    assert result.exit_code == 0, result.output
    rows = json.loads(result.stdout)["lattices"]
    assert [(r["spanwise"], r["chordwise"], r["panels_per_half"]) for r in rows] == [(1, 2, 10), (2, 4, 40)]
    data = yaml.safe_load(path.read_text())
    data["wing"]["lattice"] = {"spanwise": 2, "chordwise": 4}
    expected = dpflutter.critical_speeds(model_from_data(data), "wing-only")
    assert {k: rows[1][k] for k in expected} == expected
    table = run("convergence", str(path), "--lattice", "1x2", "--lattice", "1x2", "--case", "wing-only")
    lines = table.output.splitlines()
    assert table.exit_code == 0 and sum("lattice" in line for line in lines) == 2  # heading once, two rows
    assert [line.split()[:3] for line in lines[-2:]] == [["1", "x", "2"]] * 2


@pytest.mark.parametrize("aerodynamic_model, lattice, message", [
    ("strip", "3x8", "wing.aerodynamic_model: value 'strip': a lattice study needs 'doublet-lattice'"),
    ("doublet-lattice", "3-8", "value '3-8': expected SPANWISExCHORDWISE"),
    ("doublet-lattice", "0x8", "wing.lattice.spanwise = 0"),
])
def test_lattice_convergence_refuses_bad_input_before_any_work(tmp_path, aerodynamic_model, lattice, message):
    path = small_lattice_model(tmp_path, aerodynamic_model)
    result = CliRunner().invoke(cli, ["convergence", str(path), "--lattice", "2x4", "--lattice", lattice])
    assert result.exit_code == 2
    assert message in result.output
    assert "Traceback" not in result.output and "critical speeds against" not in result.output
