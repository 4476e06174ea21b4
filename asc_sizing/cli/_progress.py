"""The progress bar of the command line: what :mod:`asc_sizing.progress` reports, drawn with rich
on standard error when it is a terminal and the run lasts.

A bar appears only when a task is still running :data:`DELAY` seconds (``ASC_PROGRESS_DELAY``)
after the first one began, so a quick run prints nothing extra; it is transient (erased when the
last task ends, before the command prints its result). Off a terminal, under ``asc -q`` and with
``TERM=dumb`` nothing is drawn.
"""

from __future__ import annotations

import os
import sys
import threading
from contextlib import contextmanager

DELAY = 1.0  # [s] a bar shows once work has run this long (a run of about 2 s shows one)
DELAY_ENV = "ASC_PROGRESS_DELAY"  # overrides DELAY [s], e.g. 0 to see every bar


class TerminalProgress:
    """A :class:`~asc_sizing.progress.Reporter` drawing rich progress bars on ``console``.

    Parameters
    ----------
    console : rich.console.Console
        Where the bars are drawn (standard error).
    delay : float
        Seconds from the first task's start to the first drawing [s].
    """

    def __init__(self, console, delay: float = DELAY):
        self.console = console
        self.delay = delay
        self._lock = threading.RLock()
        self._bar = None  # the rich Progress of the tasks now open
        self._drawn = False  # whether that Progress is on the screen
        self._timer = None
        self._open: set = set()
        self.shown = False  # whether a bar was ever drawn

    def _new_bar(self):
        from rich.progress import BarColumn, Progress, TaskProgressColumn, TextColumn, TimeElapsedColumn

        return Progress(
            TextColumn("{task.description}"),
            BarColumn(),
            TaskProgressColumn(),
            TimeElapsedColumn(),
            console=self.console,
            transient=True,
            redirect_stdout=False,
            redirect_stderr=False,
        )

    def _draw(self) -> None:
        with self._lock:
            if self._bar is not None and self._open and not self._drawn:
                self._bar.start()
                self._drawn = self.shown = True

    def start(self, label: str, total: float | None) -> object:
        with self._lock:
            if self._bar is None:
                self._bar = self._new_bar()
                if self.delay > 0:
                    self._timer = threading.Timer(self.delay, self._draw)
                    self._timer.daemon = True
                    self._timer.start()
            handle = self._bar.add_task(label, total=total)
            self._open.add(handle)
            if self.delay <= 0:
                self._draw()
            return handle

    def update(self, handle, completed: float) -> None:
        with self._lock:
            if self._bar is not None and handle in self._open:
                self._bar.update(handle, completed=completed)

    def finish(self, handle) -> None:
        with self._lock:
            if self._bar is None or handle not in self._open:
                return
            self._open.discard(handle)
            self._bar.remove_task(handle)
            if not self._open:
                self.close()

    def close(self) -> None:
        """Erase the bars and forget every task (the end of a command)."""
        with self._lock:
            if self._timer is not None:
                self._timer.cancel()
                self._timer = None
            if self._bar is not None and self._drawn:
                self._bar.stop()
            self._bar = None
            self._drawn = False
            self._open.clear()


def wanted(quiet: bool, stream=None) -> bool:
    """Whether to draw progress: on a terminal, not under ``-q``, not with ``TERM=dumb``."""
    stream = sys.stderr if stream is None else stream
    isatty = getattr(stream, "isatty", None)
    return not quiet and bool(isatty and isatty()) and os.environ.get("TERM", "") != "dumb"


@contextmanager
def command_progress(quiet: bool):
    """Report the progress of the command run inside the block on standard error, when
    :func:`wanted`."""
    from asc_sizing.progress import reporting

    if not wanted(quiet):
        yield
        return
    from rich.console import Console

    try:
        delay = float(os.environ.get(DELAY_ENV, DELAY))
    except ValueError:
        delay = DELAY
    reporter = TerminalProgress(Console(stderr=True), delay=delay)
    try:
        with reporting(reporter):
            yield
    finally:
        reporter.close()
