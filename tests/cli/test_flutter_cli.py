"""``dpflutter flutter``: table, JSON keys, CSV and plots; writes nothing unless asked."""

import csv
import json

from click.testing import CliRunner

from dpflutter.cli.app import cli

EXAMPLE = "examples/p2006t.yaml"
KEYS = ("critical_speed", "critical_type", "critical_frequency_hz", "flutter_speed",
        "flutter_frequency_hz", "divergence_speed", "natural_frequencies_hz")


def run(*args):
    return CliRunner().invoke(cli, list(args), catch_exceptions=False)


def test_json_has_the_documented_keys_and_consistent_values():
    data = json.loads(run("flutter", EXAMPLE, "--case", "propellers-only", "--json").stdout)
    assert all(k in data for k in KEYS)
    assert data["critical_type"] == "flutter"
    assert data["critical_speed"] == data["flutter_speed"]
    assert data["divergence_speed"] is None
    assert data["natural_frequencies_hz"] == sorted(data["natural_frequencies_hz"])


def test_table_names_the_critical_speed_and_writes_no_file(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    result = CliRunner().invoke(cli, ["flutter", str(__import__("pathlib").Path(__file__).resolve().parents[2] / EXAMPLE),
                                      "--case", "wing-only"])
    assert result.exit_code == 0
    assert "critical speed:" in result.stdout and "divergence" in result.stdout
    assert list(tmp_path.iterdir()) == []


def test_csv_and_plot(tmp_path):
    out = tmp_path / "curves.csv"
    result = run("flutter", EXAMPLE, "--case", "propellers-only", "--csv", str(out), "--plot", str(tmp_path))
    assert result.exit_code == 0
    rows = list(csv.DictReader(out.open()))
    assert len(rows) == 146 * 2  # speeds x tracked modes (two propeller modes)
    assert {"speed_m_s", "frequency_hz", "g_positive_unstable", "damping_ratio_positive_stable"} <= set(rows[0])
    assert (tmp_path / "vg_propellers-only.png").stat().st_size > 10_000


def test_unknown_case_is_refused():
    result = CliRunner().invoke(cli, ["flutter", EXAMPLE, "--case", "tail-only"])
    assert result.exit_code == 2


def test_mode_names_agree_between_table_crossing_lines_and_json():
    # Each crossing names its tracked mode by that mode's shape at 0 m/s, as the table does, and
    # gives its own shape at the crossing: the JSON says the same with the same 1-based numbers.
    import re

    data = json.loads(run("flutter", EXAMPLE, "--json").stdout)
    text = run("flutter", EXAMPLE).stdout
    unwrapped = re.sub(r"\n +\+ ", " + ", text)  # names wrapped to the terminal width
    table = dict(re.findall(r"^ +(\d+) +[-\d.]+ +[-\d.]+ +[-\d.]+  (.+)$", unwrapped, re.M))
    tracked = {m["mode"]: m["name_at_0"] for m in data["tracked_modes"]}
    assert {int(k): v for k, v in table.items()} == tracked and sorted(tracked) == list(range(1, len(tracked) + 1))
    at_zero = [(int(k), v) for k, v in re.findall(r"shape of mode (\d+) at 0 m/s: +(.+)$", unwrapped, re.M)]
    onsets = re.findall(r"shape at the (?:onset|recovery): +(.+)$", unwrapped, re.M)
    assert len(onsets) == len(data["crossings"]) >= 2  # this example has a divergence and a flutter onset
    flutter = [c for c in data["crossings"] if c["mode"] is not None]
    assert at_zero == [(c["mode"], c["mode_name_at_0"]) for c in flutter]
    assert all(tracked[c["mode"]] == c["mode_name_at_0"] for c in flutter)
    assert onsets == [c["shape_at_crossing"] for c in data["crossings"]]
    assert data["flutter_mode"] == next(c["shape_at_crossing"] for c in data["crossings"] if c["type"] == "flutter")
    # whirl is a flutter mode's property: a divergence carries none
    assert data["critical_type"] == "divergence" and "critical_whirl" not in data
    assert all("whirl" not in c for c in data["crossings"] if c["type"] == "divergence")
