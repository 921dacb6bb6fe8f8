"""Bad model files: one clear line naming the field, exit code 2, no traceback (issue 2)."""

import subprocess
import sys
from pathlib import Path

import pytest
import yaml

EXAMPLE = Path("examples/p2006t.yaml")


def mutate(tmp_path, change):
    data = yaml.safe_load(EXAMPLE.read_text())
    change(data)
    path = tmp_path / "model.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def run_modes(path):
    return subprocess.run([sys.executable, "-m", "dpflutter", "modes", str(path)], capture_output=True, text=True)


def delete(section, key):
    return lambda d: d[section].pop(key)


def setter(section, key, value):
    def change(d):
        d[section][key] = value
    return change


CASES = {
    "missing key": (delete("wing", "semi_span"), "wing.semi_span"),
    "negative stiffness": (setter("wing", "bending_stiffness", -7e5), "wing.bending_stiffness"),
    "chord fraction outside [0, 1]": (setter("wing", "elastic_axis", 1.3), "wing"),
    "altitude and density": (setter("flight", "density", 1.0), "flight"),
    "unknown key": (setter("wing", "colour", "red"), "wing.colour"),
    "non-numeric value": (setter("wing", "torsional_stiffness", "stiff"), "wing.torsional_stiffness"),
    "point mass outside the span": (
        setter("wing", "point_masses", [{"span_position": 1.4, "mass": 10.0}]), "wing.point_masses[0]"),
}


@pytest.mark.parametrize("name", CASES)
def test_bad_model_is_refused_with_one_clear_line(tmp_path, name):
    change, field = CASES[name]
    result = run_modes(mutate(tmp_path, change))
    assert result.returncode == 2, result.stderr
    assert "Traceback" not in result.stderr
    lines = [line for line in result.stderr.splitlines() if line.strip()]
    assert len(lines) == 1, lines
    assert field in lines[0] and "model.yaml" in lines[0]
    assert result.stdout == ""
