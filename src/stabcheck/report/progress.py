"""The progress bar of a long envelope run (docs/envelopes.md §5): rich, on stderr, only on a terminal.

Shown when the stream is a terminal and the run has at least LONG_RUN conditions (about a second
of work); never otherwise, so a CI log or a pipe never sees it. Implements envelope.run.Progress.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from rich.progress import Progress, TaskID

LONG_RUN = 200  # conditions; about one second at the per-condition cost of the analysis


def about_left(seconds: float | None) -> str:
    """The worst-case search's estimate as the bar shows it: "worst case: about N s left" ("" when unknown)."""
    if seconds is None:
        return ""
    if seconds >= 120:
        return f"worst case: about {round(seconds / 60)} min left"
    return f"worst case: about {max(round(seconds), 1)} s left"


def wanted(stream, total: int) -> bool:
    """A bar is shown only on a terminal, for a run of at least LONG_RUN conditions."""
    isatty = getattr(stream, "isatty", None)
    return bool(isatty and isatty()) and total >= LONG_RUN


class ProgressBar:
    """``start(total)``, ``advance(count)``, ``remaining(seconds)`` (the worst-case search's estimate, shown
    beside the bar as ``about_left``), ``stop()``: a rich bar on ``stream`` when ``wanted``, else nothing."""

    def __init__(self, stream) -> None:
        self.stream = stream
        self._progress: Progress | None = None
        self._task: TaskID | None = None

    def start(self, total: int) -> None:
        if not wanted(self.stream, total):
            return
        from rich.console import Console
        from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

        console = Console(file=self.stream, markup=False, highlight=False)
        self._progress = Progress(
            TextColumn("conditions"),
            BarColumn(),
            MofNCompleteColumn(),
            TimeRemainingColumn(),
            TextColumn("{task.fields[left]}"),
            console=console,
            transient=True,
        )
        self._task = self._progress.add_task("check", total=total, left="")
        self._progress.start()

    def advance(self, count: int) -> None:
        if self._progress is not None and self._task is not None:
            self._progress.advance(self._task, count)

    def remaining(self, seconds: float) -> None:
        if self._progress is not None and self._task is not None:
            self._progress.update(self._task, left=about_left(seconds))

    def stop(self) -> None:
        if self._progress is not None:
            self._progress.stop()
            self._progress = None
