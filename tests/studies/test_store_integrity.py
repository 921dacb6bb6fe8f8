"""The store on a shared disk: one writer per database file whatever the path, foreign files left
untouched, damaged rows never returned, write failures one line.

Truth: the store's contract (studies/store.py); a damaged row is detected by its SHA-256, and a
recomputed point must equal the original bit for bit (the same function on the same model).
"""

import json
import os
import sqlite3
import warnings

import pytest
from click.testing import CliRunner

import dpflutter
from dpflutter.cli.app import cli
from dpflutter.errors import ModelWarning, StoreError
from dpflutter.studies.store import Store, load_store

POSITION = "propellers[0].span_position"


@pytest.mark.parametrize("link", ["hard link", "symlink", "other spelling"])
def test_one_writer_per_file_whatever_the_path(small_model, tmp_path, link):
    path = tmp_path / "study.sqlite"
    Store(path).close()
    other = tmp_path / "other-name.sqlite"
    if link == "hard link":
        os.link(path, other)
    elif link == "symlink":
        other.symlink_to(path)
    else:
        other = tmp_path / "." / "sub" / ".." / "study.sqlite"
        (tmp_path / "sub").mkdir()
    with Store(path):
        with pytest.raises(StoreError, match="in use by another study"):
            Store(other)
        with pytest.raises(StoreError, match="in use by another study"):
            dpflutter.sweep(small_model, {POSITION: [0.5]}, store=other)
    with Store(other):  # released with the first writer
        with pytest.raises(StoreError, match="in use by another study"):
            Store(path)


def test_two_processes_on_a_hard_link_never_write_at_once(small_file, tmp_path, subprocess_env):
    import subprocess
    import sys

    path = tmp_path / "study.sqlite"
    Store(path).close()
    os.link(path, tmp_path / "link.sqlite")
    with Store(path):
        run = subprocess.run([sys.executable, "-m", "dpflutter", "sweep", str(small_file), "--param", POSITION,
                              "--values", "0.5", "--store", str(tmp_path / "link.sqlite"), "--no-progress"],
                             capture_output=True, text=True, env=subprocess_env, timeout=120)
    assert run.returncode == 2
    assert run.stderr.splitlines() == [line for line in run.stderr.splitlines() if "in use by another study" in line]
    assert len(run.stderr.splitlines()) == 1


def foreign_sqlite(path):
    db = sqlite3.connect(path)
    db.execute("CREATE TABLE customers (id INTEGER PRIMARY KEY, name TEXT)")
    db.execute("INSERT INTO customers (name) VALUES ('someone')")
    db.commit()
    db.close()


@pytest.mark.parametrize("kind", ["sqlite of another application", "text", "a store with an extra table"])
def test_a_file_that_is_not_a_store_is_refused_and_left_untouched(small_model, tmp_path, kind):
    path = tmp_path / "data.sqlite"
    if kind == "text":
        path.write_text("not a database " * 100)
    elif kind == "a store with an extra table":
        Store(path).close()
        db = sqlite3.connect(path)
        db.execute("CREATE TABLE extra (x)")
        db.commit()
        db.close()
    else:
        foreign_sqlite(path)
    before = path.read_bytes()
    for attempt in (lambda: Store(path), lambda: load_store(path),
                    lambda: dpflutter.sweep(small_model, {POSITION: [0.5]}, store=path)):
        with pytest.raises(StoreError, match=r"not a dpflutter result store .*left as it is"):
            attempt()
    assert path.read_bytes() == before
    if kind != "a store with an extra table":  # (a WAL file read read-only keeps SQLite's -shm beside it)
        assert sorted(p.name for p in tmp_path.iterdir()) == ["data.sqlite"]  # no -wal, -shm or lock files
    result = CliRunner().invoke(cli, ["sweep", "examples/p2006t.yaml", "--param", POSITION, "--values", "0.5",
                                      "--store", str(path), "--no-progress"])
    assert result.exit_code == 2 and len(result.stderr.splitlines()) == 1, result.output
    assert path.read_bytes() == before


def tamper(path, key, old, new):
    db = sqlite3.connect(path)
    (text,) = db.execute("SELECT result FROM points WHERE key = ?", (key,)).fetchone()
    assert old in text
    db.execute("UPDATE points SET result = ? WHERE key = ?", (text.replace(old, new, 1), key))
    db.commit()
    db.close()


def test_a_changed_row_is_recomputed_with_a_warning_never_returned(small_model, tmp_path):
    path = tmp_path / "study.sqlite"
    first = dpflutter.sweep(small_model, {POSITION: [0.2, 0.4, 0.6]}, store=path)
    frame = load_store(path)
    key = frame["key"][1]
    speed = repr(first.records[1]["critical_speed"])
    tamper(path, key, speed, "9" + speed[1:])  # one digit changed
    with pytest.warns(ModelWarning, match=f"point {key[:16]} fails its checksum"):
        frame = load_store(path)
    assert len(frame) == 2 and key not in set(frame["key"])
    with pytest.warns(ModelWarning, match="fails its checksum"):
        again = dpflutter.sweep(small_model, {POSITION: [0.2, 0.4, 0.6]}, store=path)
    assert (again.computed, again.reused) == (1, 2)
    assert again.records == first.records  # recomputed, bit for bit
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # the row was replaced: clean again
        assert len(load_store(path)) == 3


def test_garbage_in_the_middle_of_the_file_is_one_line(small_model, tmp_path):
    path = tmp_path / "study.sqlite"
    dpflutter.sweep(small_model, {POSITION: [0.1 * i for i in range(1, 10)]}, store=path)
    size = path.stat().st_size
    with open(path, "r+b") as handle:  # atomic-ok: the test damages the file on purpose
        handle.seek(size // 2)
        handle.write(os.urandom(min(4096, size // 4)))
    result = CliRunner().invoke(cli, ["sweep", "examples/p2006t.yaml", "--param", POSITION, "--values", "0.1:0.9:9",
                                      "--store", str(path), "--no-progress"])
    lines = [line for line in result.stderr.splitlines() if not line.startswith("warning:")]
    assert "Traceback" not in result.output
    assert result.exit_code in (0, 2), result.output  # rows recomputed, or the damaged store refused in one line
    if result.exit_code == 2:
        assert len(lines) == 1 and "result store" in lines[0], lines
    try:
        frame = load_store(path)
    except StoreError as exc:
        assert len(exc.problems) == 1
    else:
        assert frame["key"].is_unique


def test_load_store_says_which_model_and_values_each_row_belongs_to(small_model, tmp_path):
    path = tmp_path / "study.sqlite"
    dpflutter.sweep(small_model, {POSITION: [0.3]}, store=path)
    renamed = small_model.model_copy(update={"name": "second wing"})
    dpflutter.sweep(renamed, {"wing.elements": [3]}, store=path)
    frame = load_store(path)
    assert list(frame["model"]) == [small_model.name, "second wing"]
    assert [json.loads(p) for p in frame["point"]] == [{POSITION: 0.3}, {"wing.elements": 3}]


class FullDisk:
    """A connection whose writes fail as SQLite's do on a full disk."""

    def __init__(self, db):
        self.db = db

    def execute(self, sql, *args):
        if sql.lstrip().upper().startswith("INSERT"):
            raise sqlite3.OperationalError("database or disk is full")
        return self.db.execute(sql, *args)

    def __getattr__(self, name):
        return getattr(self.db, name)


def test_a_failing_store_write_is_one_line_and_keeps_the_rows(small_model, tmp_path, monkeypatch):
    path = tmp_path / "study.sqlite"
    dpflutter.sweep(small_model, {POSITION: [0.2]}, store=path)
    opened = Store.__init__

    def full(self, *args):
        opened(self, *args)
        self._db = FullDisk(self._db)

    monkeypatch.setattr(Store, "__init__", full)
    with pytest.raises(StoreError) as caught:
        dpflutter.sweep(small_model, {POSITION: [0.2, 0.4]}, store=path)
    assert caught.value.problems == [f"{path}: cannot store a result (database or disk is full); every point stored "
                                     "before is kept"]
    monkeypatch.undo()
    assert len(load_store(path)) == 1
