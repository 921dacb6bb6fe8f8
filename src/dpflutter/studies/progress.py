"""Progress bar of a study (rich, on stderr): points done, rate and time left."""

from __future__ import annotations

from contextlib import contextmanager
from typing import Iterator

from rich.console import Console
from rich.progress import (
    BarColumn, MofNCompleteColumn, Progress, ProgressColumn, TextColumn, TimeElapsedColumn, TimeRemainingColumn,
)
from rich.text import Text


class RateColumn(ProgressColumn):
    """Points per second over the recent past."""

    def render(self, task) -> Text:
        return Text(f"{task.speed:.2f} pt/s" if task.speed else "- pt/s")


class Bar:
    """What a study needs of a progress bar: one call per finished point."""

    def __init__(self, progress: Progress | None, task):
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
    columns = (
        TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), RateColumn(),
        TextColumn("elapsed"), TimeElapsedColumn(), TextColumn("left"), TimeRemainingColumn(),
    )
    with Progress(*columns, console=Console(stderr=True)) as progress:
        task = progress.add_task(description, total=total, completed=already)
        yield Bar(progress, task)
