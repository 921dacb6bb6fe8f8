"""Output paths are checked before any computation; a write that fails keeps the old file.

Truth: the command-line contract (one ``error:`` line, exit code 2, no traceback) and the atomic
write (old file byte-identical). Unwritable places that refuse files whatever the user: /proc
(no regular files can be created there, even by root), a path under a regular file, a folder
given as a file, a device (/dev/full) given as a file. A folder with mode 0555 refuses files
only to a user who is not root, so that case runs with /proc standing in when the suite runs as root.
"""

from __future__ import annotations

import errno
import os
from pathlib import Path

import pytest
from click.testing import CliRunner

from dpflutter.cli.app import cli
from dpflutter.errors import OutputError
from dpflutter.io.atomic import write_text
from dpflutter.io.outputs import check_output, output_problem

EXAMPLE = "examples/p2006t.yaml"


@pytest.fixture
def read_only_folder(tmp_path):
    """A folder in which this user cannot create files."""
    if os.geteuid() == 0:
        yield Path("/proc")  # root ignores permission bits; /proc refuses new files to everyone
        return
    folder = tmp_path / "read-only"
    folder.mkdir()
    folder.chmod(0o555)
    yield folder
    folder.chmod(0o755)


def bad_paths(tmp_path: Path, read_only: Path) -> dict[str, Path]:
    (tmp_path / "a-file").write_text("x")
    (tmp_path / "a-folder").mkdir()
    return {
        "read-only folder": read_only / "out",
        "parent is a file": tmp_path / "a-file" / "sub" / "out",
        "proc": Path("/proc/out"),
    }


#: (command, option, folder?) for every output option of the command line.
OUTPUTS = [
    (["flutter", EXAMPLE], "--csv", False),
    (["flutter", EXAMPLE], "--netcdf", False),
    (["flutter", EXAMPLE], "--plot", True),
    (["sweep", EXAMPLE, "--param", "wing.elements", "--values", "2,3"], "--csv", False),
    (["sweep", EXAMPLE, "--param", "wing.elements", "--values", "2,3"], "--netcdf", False),
    (["sweep", EXAMPLE, "--param", "wing.elements", "--values", "2,3"], "--plot", True),
    (["sweep", EXAMPLE, "--param", "wing.elements", "--values", "2,3"], "--store", False),
    (["layouts", EXAMPLE, "--engines", "1-2"], "--store", False),
    (["layouts", EXAMPLE, "--engines", "1-2"], "--plot", True),
    (["clearance", EXAMPLE], "--report", False),
    (["clearance", EXAMPLE], "--netcdf", False),
    (["clearance", EXAMPLE], "--store", False),
    (["modes", EXAMPLE], "--plot", True),
    (["convergence", EXAMPLE], "--plot", True),
]


@pytest.mark.parametrize("command, option, folder", OUTPUTS, ids=[f"{c[0]}{o}" for c, o, _ in OUTPUTS])
def test_unwritable_output_is_refused_before_any_work(command, option, folder, tmp_path, read_only_folder, monkeypatch):
    def no_work(*args, **kwargs):
        raise AssertionError("the model was loaded: the output path was not checked first")

    monkeypatch.setattr("dpflutter.cli.options.load_model", no_work)
    for name, path in bad_paths(tmp_path, read_only_folder).items():
        result = CliRunner().invoke(cli, [*command, option, str(path)])
        assert result.exit_code == 2, (name, result.output, result.exception)
        lines = result.stderr.splitlines()
        assert len(lines) == 1 and lines[0].startswith(f"error: {option} {path}: "), (name, lines)
        assert "nothing was computed" in lines[0] and "Traceback" not in result.output
        assert not path.exists()


def test_the_reasons_name_what_is_wrong(tmp_path):
    (tmp_path / "a-file").write_text("x")
    (tmp_path / "a-folder").mkdir()
    assert output_problem(tmp_path / "a-file" / "out.csv") == f"{tmp_path / 'a-file'} is a file, not a folder"
    assert output_problem(tmp_path / "a-folder") == "is a folder, not a file"
    assert output_problem(tmp_path / "a-file", folder=True) == "exists and is not a folder"
    assert "not a regular file" in output_problem("/dev/full")
    assert output_problem("/proc/out.csv").startswith("cannot create files in /proc")
    # writable: an existing file, a new file in new folders, an existing or new folder; nothing left behind
    for path, folder in ((tmp_path / "a-file", False), (tmp_path / "new" / "deeper" / "out.csv", False),
                         (tmp_path / "a-folder", True), (tmp_path / "plots", True)):
        assert output_problem(path, folder) is None, path
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a-file", "a-folder"]
    check_output("--csv", None)  # no option given: nothing to check
    with pytest.raises(OutputError):
        check_output("--csv", tmp_path / "a-folder")


def test_device_as_output_is_refused(monkeypatch):
    result = CliRunner().invoke(cli, ["flutter", EXAMPLE, "--csv", "/dev/full"])
    assert result.exit_code == 2
    assert result.stderr.splitlines() == [
        "error: --csv /dev/full: exists and is not a regular file (a device, a pipe or a socket); nothing was computed"]


def full_disk(monkeypatch):
    """Every text write fails half-way with ENOSPC, as on a full disk."""
    def write_text(self, data, *args, **kwargs):
        with open(self, "w") as handle:  # atomic-ok: the test's stand-in for a full disk
            handle.write(data[: len(data) // 2])
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(Path, "write_text", write_text)


def test_disk_full_while_writing_keeps_the_old_file(tmp_path, monkeypatch):
    target = tmp_path / "curves.csv"
    write_text(target, "old contents\n")
    full_disk(monkeypatch)
    with pytest.raises(OutputError) as caught:
        write_text(target, "new contents\n" * 100)
    assert caught.value.problems == [f"{target}: cannot write (No space left on device); the old file is kept"]
    assert target.read_bytes() == b"old contents\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["curves.csv"]


def test_disk_full_on_the_command_line_is_one_line(tmp_path, monkeypatch):
    target = tmp_path / "curves.csv"
    target.write_bytes(b"previous run\n")
    full_disk(monkeypatch)
    result = CliRunner().invoke(cli, ["flutter", EXAMPLE, "--case", "propellers-only", "--csv", str(target)])
    assert result.exit_code == 2, result.output
    assert result.stderr.splitlines()[-1] == f"error: {target}: cannot write (No space left on device); the old file is kept"
    assert target.read_bytes() == b"previous run\n"


def test_json_to_a_full_disk_is_one_line(subprocess_env_root):
    import subprocess
    import sys

    with open("/dev/full", "w") as full:  # atomic-ok: the device that refuses every write
        run = subprocess.run([sys.executable, "-m", "dpflutter", "modes", EXAMPLE, "--json"], stdout=full,
                             stderr=subprocess.PIPE, text=True, env=subprocess_env_root, timeout=120)
    assert run.returncode == 2
    assert run.stderr.splitlines() == ["error: --json: cannot write to stdout (No space left on device)"]


@pytest.fixture
def subprocess_env_root():
    """This environment, with the source folder dpflutter was imported from first on PYTHONPATH."""
    import dpflutter

    source = str(Path(dpflutter.__file__).resolve().parents[1])
    return dict(os.environ, PYTHONPATH=os.pathsep.join(p for p in (source, os.environ.get("PYTHONPATH")) if p))
