"""A disk cache of computed arrays, keyed by the numbers they were computed from.

Folder: ``$DPFLUTTER_CACHE_DIR`` if set, else ``$XDG_CACHE_HOME/dpflutter`` (XDG Base Directory
Specification), else ``~/.cache/dpflutter``. One ``.npz`` file per entry, named by the SHA-256 of
its key's text (``repr`` of floats round-trips exactly, so equal inputs give equal names); written
atomically, so that parallel workers may share the folder. A cache that cannot be written or read
(a read-only home, a damaged file) is skipped: the arrays are computed instead.
"""

from __future__ import annotations

import hashlib
import os
import zipfile
from pathlib import Path
from typing import Callable

import numpy as np

from dpflutter.errors import OutputError
from dpflutter.io.atomic import atomic_path


def cache_dir() -> Path:
    """The cache folder (module docstring)."""
    given = os.environ.get("DPFLUTTER_CACHE_DIR")
    if given:
        return Path(given)
    xdg = os.environ.get("XDG_CACHE_HOME")
    return (Path(xdg) if xdg else Path.home() / ".cache") / "dpflutter"


def cached(kind: str, key: tuple, compute: Callable[[], dict[str, np.ndarray]]) -> dict[str, np.ndarray]:
    """The arrays of entry (kind, key): read from the cache, or computed by ``compute`` and stored."""
    name = hashlib.sha256(repr((kind, key)).encode()).hexdigest()[:32]
    path = cache_dir() / kind / f"{name}.npz"
    try:
        with np.load(path) as stored:
            return {field: stored[field] for field in stored.files}
    except (OSError, ValueError, KeyError, zipfile.BadZipFile, EOFError):
        pass
    arrays = compute()
    try:
        with atomic_path(path) as tmp:
            with open(tmp, "wb") as out:  # atomic-ok: atomic_path's temporary file
                np.savez(out, **arrays)  # atomic-ok: into atomic_path's temporary file
    except (OSError, OutputError):  # a cache that cannot be written is no error: the tables are computed again
        pass
    return arrays
