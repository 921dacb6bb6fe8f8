"""The command line on bad input: one ``error:`` line per problem, exit code 2, no traceback.

Truth: issue 7 item 1 and ``cli/app.py``'s contract; ``--debug`` shows the traceback instead.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

from click.testing import CliRunner

from dpflutter.cli.app import cli

EXAMPLE = Path("examples/p2006t.yaml")


def run(*args):
    return CliRunner().invoke(cli, list(args))


def test_all_problems_one_line_each_exit_2(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text(EXAMPLE.read_text().replace("semi_span: 5.7", "semi_span: -5.7")
                    .replace("blades: 3", "blades: three").replace("rotation: cw", "rotation: up"))
    result = run("modes", str(path))
    assert result.exit_code == 2
    lines = result.stderr.splitlines()
    assert len(lines) == 3 and all(line.startswith(f"error: {path}:") for line in lines), lines
    assert "Traceback" not in result.output and result.stdout == ""


def test_debug_shows_the_traceback(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("flight: {}\n")
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
    plain = subprocess.run([sys.executable, "-m", "dpflutter", "modes", str(path)], capture_output=True, text=True, env=env)
    debug = subprocess.run([sys.executable, "-m", "dpflutter", "--debug", "modes", str(path)], capture_output=True, text=True, env=env)
    assert plain.returncode == 2 and "Traceback" not in plain.stderr
    assert plain.stderr.startswith(f"error: {path}")
    assert debug.returncode != 0 and "Traceback" in debug.stderr and "ModelError" in debug.stderr


def test_missing_file_and_directory(tmp_path):
    result = run("flutter", str(tmp_path / "absent.yaml"))
    assert result.exit_code == 2
    assert "no such file" in result.stderr and len(result.stderr.splitlines()) == 1
    # a directory is refused by click's argument check (cli/options.py): usage text, exit 2
    result = run("flutter", str(tmp_path))
    assert result.exit_code == 2 and "is a directory" in result.stderr and "Traceback" not in result.output


def test_colocated_propellers_print_a_warning_and_run(tmp_path):
    text = EXAMPLE.read_text()
    block = text[text.index("  - span_position: 0.31"):]
    path = tmp_path / "two.yaml"
    path.write_text(text + block)
    result = run("modes", str(path), "--count", "3")
    assert result.exit_code == 0, result.output
    assert "warning:" in result.stderr and "same hub and rotor plane" in result.stderr
    assert "frequency (Hz)" in result.stdout
