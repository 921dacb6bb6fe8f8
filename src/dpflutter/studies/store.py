"""Durable result store of a design study: one SQLite row per finished point.

A point is keyed by the SHA-256 of its full model (every field but the free-text ``name``), its
case and the dpflutter version, so the same configuration is never computed twice, whichever study asks for it. Each
row is committed with ``synchronous=FULL`` (fsync) the moment its result arrives: a study that is
interrupted, killed or crashes keeps every finished point, and a restart with the same store
computes only what is missing.

- **One writer per file.** While a study writes, it holds an OS lock (``flock``) on the database
  file itself, so every path that reaches the file (a symlink, a hard link, another spelling) meets
  the same lock; the OS releases it even on SIGKILL. A second study is refused; reading with
  :func:`load_store` is always allowed. Symlinks are resolved, so SQLite's WAL is shared.
- **Only dpflutter stores are opened.** An existing non-empty file is first read without writing:
  it must be an SQLite file whose tables are this module's, of this format; anything else is
  refused and left byte for byte as it was.
- **Checksums.** Each row carries the SHA-256 of its key, case and result text. A row that fails it
  (or is unreadable) is never returned: a study warns and computes the point again (replacing the
  row), :func:`load_store` warns and leaves it out.
"""

from __future__ import annotations

import hashlib
import json
import sqlite3
import time
import uuid
import warnings
from pathlib import Path
from typing import TYPE_CHECKING, Iterable

if TYPE_CHECKING:
    import pandas as pd

from dpflutter.errors import ModelWarning, StoreError
from dpflutter.model.schema import Model

#: Bumped when the row layout changes; a store of another format is refused.
FORMAT = 2
#: The first bytes of every SQLite 3 database file.
SQLITE_MAGIC = b"SQLite format 3\x00"
TABLES = {"meta", "points"}

_SCHEMA = f"""
BEGIN;
CREATE TABLE IF NOT EXISTS meta (name TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS points (
    key TEXT PRIMARY KEY,       -- point_key(model, case)
    study_case TEXT NOT NULL,   -- coupled / wing-only / propellers-only
    labels TEXT NOT NULL,       -- JSON: the study coordinates of the point (parameter values, engines)
    result TEXT NOT NULL,       -- JSON: critical_speeds() of the point (m/s, Hz), or its error
    model TEXT NOT NULL,        -- JSON: the full validated model
    run TEXT NOT NULL,          -- id of the study run that computed it
    finished REAL NOT NULL,     -- unix time (s) when it was stored
    checksum TEXT NOT NULL      -- row_checksum(key, study_case, labels, result)
);
INSERT OR IGNORE INTO meta VALUES ('format', '{FORMAT}');
COMMIT;
"""


def row_checksum(key: str, case: str, labels: str, result: str) -> str:
    """Hex SHA-256 of a row's key, case, coordinates and result text (as stored)."""
    return hashlib.sha256("\x1f".join((key, case, labels, result)).encode()).hexdigest()


def point_key(model: Model, case: str, point: str | None = None) -> str:
    """Hex SHA-256 of the model (without its free-text name and its clearance section, which change no
    result), the case and the dpflutter version.

    The version is in the key so that a store filled by another release is not taken for
    results of this one. (Within one development version, start a new store after changing the
    physics.) ``point`` names the function that evaluates a point when it is not the default
    :func:`dpflutter.critical_speeds` (its results have other fields), and is then in the key.
    """
    from dpflutter import __version__

    data = model.model_dump(mode="json", exclude={"name", "clearance"})
    identity = {"model": data, "case": case, "version": __version__} | ({"point": point} if point else {})
    text = json.dumps(identity, sort_keys=True, separators=(",", ":"), allow_nan=False)
    return hashlib.sha256(text.encode()).hexdigest()


def _lock(path: Path):
    """Hold an exclusive, non-blocking OS lock on the file ``path`` itself for the life of the returned handle.

    The file is opened for appending (created empty if missing), never written: an flock is on the
    file (its inode), whichever path was used, and does not interact with SQLite's own fcntl locks.
    """
    handle = open(path, "ab")  # atomic-ok: opened to be locked, nothing is written
    try:
        import fcntl

        fcntl.flock(handle.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
    except ImportError:  # Windows: a byte far beyond any data and SQLite's own lock bytes (at 1 GiB)
        import msvcrt

        try:
            handle.seek(1 << 40)
            msvcrt.locking(handle.fileno(), msvcrt.LK_NBLCK, 1)
        except OSError:
            handle.close()
            raise BlockingIOError from None
    except BlockingIOError:
        handle.close()
        raise
    return handle


def _not_a_store(path: Path) -> str | None:
    """Why the existing file ``path`` is not a dpflutter store of this format (None: it is, or it is empty).

    Read only: the header bytes, then the tables through a read-only connection.
    """
    try:
        with open(path, "rb") as handle:
            head = handle.read(len(SQLITE_MAGIC))
    except OSError as exc:
        return f"cannot be read ({exc.strerror or exc})"
    if not head:
        return None
    if head != SQLITE_MAGIC:
        return "not a dpflutter result store (not an SQLite file)"
    try:
        db = sqlite3.connect(f"file:{path}?mode=ro", uri=True, timeout=30.0)
        try:
            tables = {name for (name,) in db.execute("SELECT name FROM sqlite_master WHERE type = 'table'")}
            if tables != TABLES:
                return f"not a dpflutter result store (tables {', '.join(sorted(tables)) or 'none'})"
            row = db.execute("SELECT value FROM meta WHERE name = 'format'").fetchone()
        finally:
            db.close()
    except sqlite3.DatabaseError as exc:
        return f"not a dpflutter result store ({exc})"
    if row is None or row[0] != str(FORMAT):
        return f"result store of format {row[0] if row else '?'}, this dpflutter writes format {FORMAT}"
    return None


def _connect(path: Path, read_only: bool = False) -> sqlite3.Connection:
    problem = _not_a_store(path)
    if problem:
        raise StoreError(f"{path}: {problem}; left as it is")
    uri = f"file:{path}?mode={'ro' if read_only else 'rw'}"
    try:
        db = sqlite3.connect(uri, uri=True, timeout=30.0)
        if not read_only:
            db.execute("PRAGMA journal_mode=WAL")
            db.execute("PRAGMA synchronous=FULL")
            db.executescript(_SCHEMA)  # one transaction: a reader never sees a half-made store
    except sqlite3.DatabaseError as exc:
        raise StoreError(f"{path}: cannot open the result store ({exc})") from None
    return db


def _checked(path: Path, key: str, case: str, labels: str, result: str, checksum: str) -> tuple[dict, dict] | None:
    """The stored (coordinates, result) if the row passes its checksum and parses, else None with a warning."""
    if checksum == row_checksum(key, case, labels, result):
        try:
            return json.loads(labels), json.loads(result)
        except ValueError:
            pass
    warnings.warn(ModelWarning(f"{path}: the stored result of point {key[:16]} fails its checksum: not used"),
                  stacklevel=3)
    return None


class Store:
    """An open, locked store for writing. Use as a context manager; see the module docstring."""

    def __init__(self, path: str | Path):
        self.path = Path(path)
        real = self.path.resolve()
        try:
            real.parent.mkdir(parents=True, exist_ok=True)
            self._lock = _lock(real)
        except BlockingIOError:
            raise StoreError(
                f"{self.path}: in use by another study (its file {real} is locked); wait for it or use another --store"
            ) from None
        except OSError as exc:
            raise StoreError(f"{self.path}: cannot open the result store ({exc.strerror or exc})") from None
        try:
            self._db = _connect(real)
        except StoreError:
            self._lock.close()
            raise
        self.run = uuid.uuid4().hex

    def __enter__(self) -> "Store":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def close(self) -> None:
        self._db.close()
        self._lock.close()  # after SQLite's connection: closing a descriptor of the file drops the process's fcntl locks

    def results(self, keys: Iterable[str]) -> dict[str, dict]:
        """Stored results of those ``keys`` that are present and pass their checksum (others warn and are left out)."""
        wanted = list(dict.fromkeys(keys))
        found: dict[str, dict] = {}
        try:
            for start in range(0, len(wanted), 500):  # SQLite limits the number of bound parameters
                chunk = wanted[start:start + 500]
                marks = ",".join("?" * len(chunk))
                rows = self._db.execute(
                    f"SELECT key, study_case, labels, result, checksum FROM points WHERE key IN ({marks})", chunk)
                for key, case, labels, result, checksum in rows:
                    value = _checked(self.path, key, case, labels, result, checksum)
                    if value is not None:
                        found[key] = value[1]
        except sqlite3.DatabaseError as exc:
            raise StoreError(f"{self.path}: the result store is damaged ({exc}); start a new --store") from None
        return found

    def put(self, key: str, case: str, model: Model, labels: dict, result: dict) -> None:
        """Store one finished point durably (committed and fsynced before returning); replaces a row that failed its checksum."""
        text, coordinates = json.dumps(result, allow_nan=False), json.dumps(labels)
        try:
            self._db.execute(
                "INSERT OR REPLACE INTO points VALUES (?, ?, ?, ?, ?, ?, ?, ?)",
                (key, case, coordinates, text, model.model_dump_json(), self.run, time.time(),
                 row_checksum(key, case, coordinates, text)),
            )
            self._db.commit()
        except sqlite3.DatabaseError as exc:
            raise StoreError(f"{self.path}: cannot store a result ({exc}); every point stored before is kept") from None


def load_store(path: str | Path) -> "pd.DataFrame":
    """Every point of a store as a DataFrame, in the order stored.

    Columns: ``key``, ``case``, ``model`` (the name of the point's model) and ``point`` (its study
    coordinates as JSON text, e.g. ``{"wing.elements": 4}``), the study coordinates one column
    each (parameter paths, or ``engines`` and ``placement``), the fields of
    :func:`dpflutter.critical_speeds` (m/s, Hz) and ``error``, ``run`` and ``finished`` (unix
    time, s). A row that fails its checksum is left out with a warning. Safe to call while a
    study is writing.
    """
    import pandas as pd  # here: pandas costs 0.2 s of start-up to every command

    path = Path(path)
    if not path.is_file():
        raise StoreError(f"{path}: no such result store")
    db = _connect(path.resolve(), read_only=True)
    try:
        rows = db.execute("SELECT key, study_case, labels, result, checksum, run, finished, model "
                          "FROM points ORDER BY rowid").fetchall()
    except sqlite3.DatabaseError as exc:
        raise StoreError(f"{path}: the result store is damaged ({exc})") from None
    finally:
        db.close()
    records = []
    for key, case, labels, result, checksum, run, finished, model in rows:
        value = _checked(path, key, case, labels, result, checksum)
        if value is None:
            continue
        point, found = value
        records.append({"key": key, "case": case, "model": _model_name(model), "point": labels, **point, **found,
                        "run": run, "finished": finished})
    return pd.DataFrame.from_records(records)


def _model_name(text: str) -> str | None:
    """The ``name`` of a stored model (JSON text), None if it cannot be read."""
    try:
        return json.loads(text).get("name")
    except (ValueError, AttributeError):
        return None
