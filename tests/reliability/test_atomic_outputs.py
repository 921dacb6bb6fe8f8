"""Every file the tool writes is written atomically (issue 7, item 4).

Truth: a write that is interrupted (an exception, or the process killed mid-write) must leave
the previous file intact, byte for byte; a completed write replaces it whole. And no module of
the package writes a file any other way: a source scan fails on a direct write outside
``io/atomic.py`` unless the line carries an ``# atomic-ok: <reason>`` comment.
"""

from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from dpflutter.errors import OutputError
from dpflutter.io.atomic import atomic_path, save_figure, write_text

SRC = Path(__file__).resolve().parents[2] / "src" / "dpflutter"


def test_completed_write_replaces_the_file(tmp_path):
    target = tmp_path / "out.csv"
    write_text(target, "old\n")
    write_text(target, "new\n")
    assert target.read_text() == "new\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.csv"]


def test_exception_mid_write_leaves_the_old_file(tmp_path):
    target = tmp_path / "out.json"
    write_text(target, '{"old": true}')
    with pytest.raises(RuntimeError):
        with atomic_path(target) as tmp:
            tmp.write_text('{"new": tr')  # half written
            raise RuntimeError("interrupted")
    assert target.read_text() == '{"old": true}'
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.json"]  # temporary removed


def test_killed_process_mid_write_leaves_the_old_file(tmp_path):
    target = tmp_path / "curves.csv"
    old = "speed,g\n" + "1,0\n" * 1000
    write_text(target, old)
    script = textwrap.dedent(f"""
        import os, signal
        from dpflutter.io.atomic import atomic_path
        with atomic_path({str(target)!r}) as tmp:
            with open(tmp, "w") as f:
                f.write("speed,g\\n" + "2,1\\n" * 500)
                f.flush()
                os.kill(os.getpid(), signal.SIGKILL)
    """)
    env = dict(os.environ, PYTHONPATH=str(SRC.parent) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    run = subprocess.run([sys.executable, "-c", script], env=env, capture_output=True)
    assert run.returncode == -signal.SIGKILL
    assert target.read_text() == old
    # a killed process cannot clean up: its temporary is hidden (dot name, .tmp) beside the target
    leftovers = [p.name for p in tmp_path.iterdir() if p.name != "curves.csv"]
    assert all(n.startswith(".curves.csv.") and ".tmp" in n for n in leftovers)


def test_failed_figure_save_leaves_the_old_plot(tmp_path):
    target = tmp_path / "vg.png"
    target.write_bytes(b"old png")

    class Broken:
        def savefig(self, path, **kwargs):
            Path(path).write_bytes(b"\x89PNG half")
            raise OSError("disk full")

    with pytest.raises(OutputError, match="vg.png: cannot write .*the old file is kept"):
        save_figure(Broken(), target)
    assert target.read_bytes() == b"old png"


def test_cli_outputs_are_written_through_the_atomic_writers(tmp_path):
    from click.testing import CliRunner

    from dpflutter.cli.app import cli

    csv = tmp_path / "curves.csv"
    csv.write_text("previous")
    result = CliRunner().invoke(cli, ["flutter", "examples/p2006t.yaml", "--case", "propellers-only",
                                      "--csv", str(csv), "--plot", str(tmp_path / "plots")])
    assert result.exit_code == 0, result.output
    assert csv.read_text().startswith("speed_m_s,")
    assert (tmp_path / "plots" / "vg_propellers-only.png").read_bytes()[:4] == b"\x89PNG"
    assert not [p for p in tmp_path.rglob(".*.tmp*")]


#: Ways to write a file that bypass io/atomic.py.
DIRECT_WRITES = re.compile(
    r"""open\([^)]*['"][wax]b?\+?['"]|\.write_text\(|\.write_bytes\(|\.savefig\(|\.to_csv\(|\.to_parquet\(|"""
    r"""\.to_netcdf\(|np\.save[z]?\(|json\.dump\(|pickle\.dump\(|shutil\.copy"""
)


def test_no_module_writes_files_around_the_atomic_writers():
    offenders = []
    for path in sorted(SRC.rglob("*.py")):
        if path.relative_to(SRC).as_posix() == "io/atomic.py":
            continue
        for number, line in enumerate(path.read_text().splitlines(), 1):
            code = line.split("#", 1)[0]
            through_atomic = re.search(r"\b(write_text|save_figure|atomic_path)\(", code) and ".to_csv(" in code
            if DIRECT_WRITES.search(code) and "atomic-ok:" not in line and not through_atomic:
                offenders.append(f"{path.relative_to(SRC)}:{number}: {line.strip()}")
    assert not offenders, "write these through dpflutter.io.atomic (or mark '# atomic-ok: why'):\n" + "\n".join(offenders)
