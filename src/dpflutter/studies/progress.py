"""Progress bar of a study (rich, on stderr): points done, rate and time left.

rich is imported only when a bar is shown (about 50 ms of a command's start-up otherwise,
docs/performance.md): a ``--json`` run into a pipe never loads it.
"""

from __future__ import annotations

from contextlib import contextmanager
from typing import Iterator


def _columns(*middle):
    """Description, bar, done/total, ``middle`` (column objects or texts), elapsed and time left."""
    from rich.progress import BarColumn, MofNCompleteColumn, TextColumn, TimeElapsedColumn, TimeRemainingColumn

    extra = tuple(TextColumn(m) if isinstance(m, str) else m for m in middle)
    return (TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), *extra,
            TextColumn("elapsed"), TimeElapsedColumn(), TextColumn("left"), TimeRemainingColumn())


def _rate_column():
    """A column of points per second over the recent past."""
    from rich.progress import ProgressColumn
    from rich.text import Text

    class RateColumn(ProgressColumn):
        def render(self, task) -> Text:
            return Text(f"{task.speed:.2f} pt/s" if task.speed else "- pt/s")

    return RateColumn()


def _stderr_progress(columns, **options):
    from rich.console import Console
    from rich.progress import Progress

    return Progress(*columns, console=Console(stderr=True), **options)


class Bar:
    """What a study needs of a progress bar: one call per finished point."""

    def __init__(self, progress, task):
        self._progress, self._task = progress, task

    def advance(self) -> None:
        if self._progress is not None:
            self._progress.advance(self._task)


@contextmanager
def progress_bar(total: int, already: int, description: str, enabled: bool) -> Iterator[Bar]:
    """A bar over ``total`` points of which ``already`` come from the store; silent if not ``enabled``."""
    if not enabled:
        yield Bar(None, None)
        return
    with _stderr_progress(_columns(_rate_column())) as progress:
        task = progress.add_task(description, total=total, completed=already)
        yield Bar(progress, task)


#: A single analysis shows a progress bar once it has run this long, s (no silent waits).
QUIET_SECONDS = 2.0


class DelayedBar:
    """A progress bar that appears only if the work lasts over QUIET_SECONDS, and only on a terminal.

    Call it as ``bar(done, total)``; close it with :meth:`close` (or use it as a context manager).
    """

    def __init__(self, description: str, enabled: bool | None = None):
        import sys
        import time

        self._description = description
        self._enabled = sys.stderr.isatty() if enabled is None else enabled
        self._start = time.monotonic()
        self._clock = time.monotonic
        self._progress = None
        self._task = None

    def __call__(self, done: int, total: int) -> None:
        if not self._enabled:
            return
        if self._progress is None:
            if self._clock() - self._start < QUIET_SECONDS:
                return
            self._progress = _stderr_progress(_columns("speeds"), transient=True)
            self._progress.start()
            self._task = self._progress.add_task(self._description, total=total)
        self._progress.update(self._task, completed=done, total=total)

    def close(self) -> None:
        if self._progress is not None:
            self._progress.stop()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
