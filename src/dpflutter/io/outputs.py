"""Output paths checked before any computation: a study never fails at its end on an unwritable file.

A file output (``--csv``, ``--netcdf``, ``--report``, ``--store``) must be a regular file or not
exist yet; a folder output (``--plot``) must be a folder or not exist yet. Either way the nearest
folder that exists on the way to it must be a folder (not a file) in which a file can be created:
that is probed by creating and removing an empty hidden file, which is what the atomic write and
``mkdir`` will later need (permission bits alone do not tell: root ignores them, /proc refuses
files whatever its mode, a read-only mount refuses everything).
"""

from __future__ import annotations

import os
import stat
import tempfile
from pathlib import Path

from dpflutter.errors import OutputError


def output_problem(path: str | os.PathLike, folder: bool = False) -> str | None:
    """Why ``path`` cannot be written (as a file, or as a ``folder`` of files), or None if it can."""
    path = Path(path)
    if str(path) == "":
        return "empty path"
    try:
        mode = path.stat().st_mode
    except (FileNotFoundError, NotADirectoryError):  # the folder check says which part is a file
        mode = None
    except OSError as exc:
        return f"cannot be examined ({exc.strerror or exc})"
    if mode is not None:
        if folder and not stat.S_ISDIR(mode):
            return "exists and is not a folder"
        if not folder and stat.S_ISDIR(mode):
            return "is a folder, not a file"
        if not folder and not stat.S_ISREG(mode):
            return "exists and is not a regular file (a device, a pipe or a socket)"
    start = path if (folder and mode is not None) else path.parent
    return _folder_problem(start.absolute())


def _folder_problem(folder: Path) -> str | None:
    """Why no file can be created in ``folder`` (made first if missing), or None."""
    existing = folder
    while not existing.exists():
        if existing.parent == existing:
            break
        existing = existing.parent
    if not existing.is_dir():
        return f"{existing} is a file, not a folder"
    try:
        fd, probe = tempfile.mkstemp(prefix=".dpflutter-probe-", dir=existing)
    except OSError as exc:
        return f"cannot create files in {existing} ({exc.strerror or exc})"
    os.close(fd)
    os.unlink(probe)
    return None


def check_output(option: str, path: str | os.PathLike | None, folder: bool = False) -> None:
    """Raise :class:`OutputError` (one line: option, path, reason) if ``path`` cannot be written."""
    if path is None:
        return
    problem = output_problem(path, folder)
    if problem:
        raise OutputError(f"{option} {path}: {problem}; nothing was computed")
