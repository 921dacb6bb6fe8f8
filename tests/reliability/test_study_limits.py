"""Work refused before it starts: numbers too long to read, studies too large for memory.

Truth: the command-line contract (one ``error:`` line naming the input, exit 2, no traceback),
and for the study-size bound the peaks measured with tracemalloc (model/resources.py), which the
bound must cover without overstating them by more than 1.5 x.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

import dpflutter
from dpflutter.cli.app import cli
from dpflutter.errors import StudyError
from dpflutter.model.resources import GIB, MEMORY_FRACTION, max_study_points, study_bytes, study_problem
from dpflutter.studies.sweep import grid_models, parse_values

EXAMPLE = Path("examples/p2006t.yaml")


@pytest.mark.parametrize("written", ["1" * 5001, '"' + "1" * 5001 + '"', "1" * 5001 + ".0"])
def test_number_too_long_to_read_is_one_line(tmp_path, written):
    path = tmp_path / "long.yaml"
    text = EXAMPLE.read_text()
    path.write_text(re.sub(r"elements: *\d+", f"elements: {written}", text, count=1))
    result = CliRunner().invoke(cli, ["flutter", str(path)])
    assert result.exit_code == 2, result.output
    lines = result.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"error: {path}:") and "wing.elements" in lines[0], lines
    assert "Traceback" not in result.output


def test_huge_sweep_is_refused_at_once_with_estimate_and_limit():
    result = CliRunner().invoke(cli, ["sweep", str(EXAMPLE), "--param", "wing.semi_span", "--values", "1:2:100000000"])
    assert result.exit_code == 2, result.output
    (line,) = result.stderr.splitlines()
    assert line.startswith("error: --values 1:2:100000000: 100,000,000 points: too many for this machine")
    assert re.search(r"about [\d.]+ GiB \(\d+ kB a point\), more than 50% of the [\d.]+ GiB available "
                     r"\(at most [\d,]+ points here\)", line), line


def test_grid_product_is_checked_before_the_models_are_made():
    model = dpflutter.load_model(EXAMPLE)
    available = 1.0 * GIB
    limit = max_study_points(model, available)
    side = int(np.sqrt(limit)) + 1  # each axis fine alone, the product too large
    assert side <= limit < side * side
    assert study_problem(model, side, available) is None
    assert "too many for this machine" in study_problem(model, side * side, available)
    with pytest.raises(StudyError, match=r"the grid [\d,]+ wing.semi_span x [\d,]+ wing.chord\[0\]"):
        grid_models(model, {"wing.semi_span": np.linspace(5, 6, 10**4), "wing.chord[0]": np.linspace(1, 2, 10**4)})
    # parse_values refuses a count before making the values
    with pytest.raises(StudyError, match="--values 0:1:10000000000: 10,000,000,000 points"):
        parse_values("0:1:10000000000", model)


#: tracemalloc peaks per point measured for 3000-point studies of the example with extra point
#: masses (grid_models + run_points with a store + to_dataframe + JSON): (point masses, bytes).
MEASURED = [(0, 19_162), (20, 31_874), (100, 117_032)]


@pytest.mark.parametrize("masses, measured", MEASURED)
def test_study_bound_covers_the_measured_peak_within_1_5x(masses, measured):
    data = dpflutter.load_model(EXAMPLE).model_dump(mode="json")
    data["wing"]["point_masses"] = [{"mass": 1.0, "span_position": i / 100, "chord_position": 0.5} for i in range(masses)]
    model = dpflutter.Model.model_validate(data)
    ratio = study_bytes(model, 1) / measured
    assert 1.0 <= ratio <= 1.5, ratio


def test_a_limit_follows_from_the_memory_available():
    model = dpflutter.load_model(EXAMPLE)
    limit = max_study_points(model, 8 * GIB)
    assert study_bytes(model, limit) <= MEMORY_FRACTION * 8 * GIB < study_bytes(model, limit + 1)
    assert study_problem(model, 10, available=1.0) is None  # tiny studies are never refused


def test_engine_counts_beyond_the_schema_are_refused_without_building_them():
    result = CliRunner().invoke(cli, ["layouts", str(EXAMPLE), "--engines", "1-100000000"])
    assert result.exit_code == 2
    assert result.stderr.splitlines() == ["error: engines '1-100000000': at most 1000 propellers per model (the schema's limit)"]
