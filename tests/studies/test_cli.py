"""``dpflutter sweep`` and ``dpflutter layouts`` as a user runs them (subprocess, like the installed command)."""

import csv
import json
import re
import subprocess
import sys


def run(env, *args):
    return subprocess.run([sys.executable, "-m", "dpflutter", *map(str, args)], env=env, capture_output=True, text=True)


def test_sweep_outputs(small_file, subprocess_env, tmp_path):
    out = run(subprocess_env, "sweep", small_file, "--param", "propellers[0].span_position", "--values", "0.2:0.8:3",
              "--json", "--csv", tmp_path / "s.csv", "--plot", tmp_path, "--no-progress")
    assert out.returncode == 0, out.stderr
    report = json.loads(out.stdout)
    assert report["param"] == "propellers[0].span_position" and report["values"] == [0.2, 0.5, 0.8]
    assert len(report["critical_speed"]) == len(report["critical_type"]) == 3
    rows = list(csv.DictReader((tmp_path / "s.csv").open()))
    assert [float(r["critical_speed"]) for r in rows] == report["critical_speed"]
    assert (tmp_path / "sweep_propellers-0-span-position.png").stat().st_size > 0
    table = run(subprocess_env, "sweep", small_file, "--param", "wing.bending_stiffness", "--values", "6e5",
                "--no-progress")
    assert table.returncode == 0 and re.search(r"critical .*\n.* m/s", table.stdout) and "600000" in table.stdout


def test_sweep_errors_are_one_line(small_file, subprocess_env):
    cases = [
        (["--param", "propellers[0].span_position", "--values", "0.5,1.5"], "propellers[0].span_position = 1.5"),
        (["--param", "wing.nothing", "--values", "1"], "wing.nothing: no such field"),
        (["--param", "wing.chord[0]", "--values", "1:2"], "values '1:2'"),
        (["--param", "wing.chord[0]", "--values", "1", "--values", "2"], "one --values per --param"),
    ]
    for args, message in cases:
        out = run(subprocess_env, "sweep", small_file, *args, "--no-progress")
        assert out.returncode == 2 and out.stderr.count("\n") == 1 and message in out.stderr, out.stderr
        assert out.stderr.startswith("error: ")


def test_layouts_json_and_plots(small_file, subprocess_env, tmp_path):
    out = run(subprocess_env, "layouts", small_file, "--engines", "1-2", "--placement", "centred", "--json",
              "--plot", tmp_path, "--no-progress")
    assert out.returncode == 0, out.stderr
    report = json.loads(out.stdout)
    assert report["engines"] == [1, 2] and len(report["critical_speed"]) == 2
    assert report["span_positions"][0] == [0.31]
    assert (tmp_path / "layouts_centred.png").exists() and (tmp_path / "layouts_centred_speeds.png").exists()


def test_workers_start_quietly_beside_another_study(small_file, subprocess_env):
    """Dask's scheduler starts an HTTP server even without a dashboard, by default on port 8787:
    a second study running at the same time (another terminal, a second test suite) found it taken
    and Dask wrote a three-line warning to stderr. The cluster now takes a free port. Stand-in for
    the other study: a socket listening on 8787 (skipped where it is not free to take)."""
    import socket

    import pytest

    other = socket.socket()
    try:
        other.bind(("127.0.0.1", 8787))
    except OSError:
        other.close()
        pytest.skip("port 8787 is in use here already")
    other.listen()
    try:
        out = run(subprocess_env, "sweep", small_file, "--param", "propellers[0].span_position", "--values", "0.1:0.9:200",
                  "--workers", "2", "--no-progress")
    finally:
        other.close()
    assert out.returncode == 0, out.stderr
    assert "serially" not in out.stderr  # 200 points: long enough for Dask to start its workers
    assert "already in use" not in out.stderr, out.stderr
