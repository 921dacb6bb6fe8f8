"""Atomic file writes: an interrupted run leaves the old file or the new one, never a torn one.

A write that fails (disk full, folder gone, permission) raises :class:`~dpflutter.errors.OutputError`,
one line naming the file and the cause; the old file is kept and the temporary removed.
"""

from __future__ import annotations

import os
import tempfile
from contextlib import contextmanager
from pathlib import Path
from typing import Iterator

from dpflutter.errors import OutputError


@contextmanager
def atomic_path(path: str | Path) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; on success it is flushed to disk and renamed over ``path``.

    The new file gets the usual permissions (0666 less the umask), not mkstemp's 0600. An OSError
    while writing (the body included) becomes an OutputError; the old file is kept.
    """
    path = Path(path)
    tmp_path = None
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp" + path.suffix, dir=path.parent)
        os.close(fd)
        tmp_path = Path(tmp)
        yield tmp_path
        os.chmod(tmp_path, 0o666 & ~_umask())
        with open(tmp_path, "rb") as written:  # atomic-ok: read back to fsync before the rename
            os.fsync(written.fileno())
        os.replace(tmp_path, path)
    except OSError as exc:
        kept = "the old file is kept" if path.exists() else "nothing was written"
        raise OutputError(f"{path}: cannot write ({exc.strerror or exc}); {kept}") from exc
    finally:
        if tmp_path is not None and tmp_path.exists():
            tmp_path.unlink()


def write_text(path: str | Path, text: str) -> Path:
    """Write ``text`` (UTF-8) to ``path`` atomically."""
    with atomic_path(path) as tmp:
        tmp.write_text(text, encoding="utf-8")
    return Path(path)


def save_figure(figure, path: str | Path, dpi: int = 130) -> Path:
    """Save a matplotlib figure atomically (format from the suffix of ``path``)."""
    with atomic_path(path) as tmp:
        figure.savefig(tmp, dpi=dpi, format=Path(path).suffix.lstrip(".") or "png", bbox_inches="tight")
    return Path(path)


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask
