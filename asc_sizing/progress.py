"""Progress of long computations, reported by the code that computes and shown by whoever asks.

The computing layers call :func:`task` around work that can take seconds (a batch of model
runs, the road mix, a figure group) and advance it as they go; they import nothing to show it.
A front end installs a :class:`Reporter` for the duration of a run with :func:`reporting` (the
command line draws a rich bar on a terminal, :mod:`asc_sizing.cli._progress`); without one,
every task is a no-op costing a function call.

>>> from asc_sizing import progress
>>> with progress.task("voltage steps", total=3) as t:
...     for _ in range(3):
...         t.advance()
"""

from __future__ import annotations

import contextvars
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Protocol


class Reporter(Protocol):
    """What shows progress: a front end implements these three calls."""

    def start(self, label: str, total: float | None) -> object:
        """Begin a task; returns the handle the other calls take."""

    def update(self, handle: object, completed: float) -> None:
        """Set how much of the task is done (in the units of its total)."""

    def finish(self, handle: object) -> None:
        """End the task (done or abandoned)."""


_REPORTER: contextvars.ContextVar[Reporter | None] = contextvars.ContextVar("asc_progress", default=None)


class Task:
    """One piece of work being reported: advance it with :meth:`advance` (by steps) or
    :meth:`to` (to an absolute count); a ``with`` block finishes it.

    Parameters
    ----------
    label : str
        What is being done, in a few words ("road mix", "Fig. 15, front").
    total : float or None
        Amount of work in any unit (steps, runs, files); None when unknown.
    reporter : Reporter or None
        Where the progress goes; None makes every call a no-op.
    """

    __slots__ = ("_handle", "_reporter", "completed", "total")

    def __init__(self, label: str, total: float | None, reporter: Reporter | None):
        self.total = total
        self.completed = 0.0
        self._reporter = reporter
        self._handle = reporter.start(label, total) if reporter is not None else None

    def advance(self, amount: float = 1.0) -> None:
        """Count ``amount`` more units as done."""
        self.to(self.completed + amount)

    def to(self, completed: float) -> None:
        """Set the units done to ``completed`` (a callback of the form ``progress(k)``)."""
        self.completed = float(completed)
        if self._reporter is not None:
            self._reporter.update(self._handle, self.completed)

    def close(self) -> None:
        """Finish the task; later calls are ignored."""
        if self._reporter is not None:
            self._reporter.finish(self._handle)
            self._reporter = None

    def __enter__(self) -> Task:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def task(label: str, total: float | None = None) -> Task:
    """A :class:`Task` reported to the installed reporter (a no-op task without one).

    Parameters
    ----------
    label : str
        What is being done.
    total : float or None
        Amount of work, in the unit :meth:`Task.advance` counts.

    Returns
    -------
    Task
    """
    return Task(label, total, _REPORTER.get())


def active() -> bool:
    """Whether a reporter is installed (to skip preparing progress nobody sees)."""
    return _REPORTER.get() is not None


@contextmanager
def reporting(reporter: Reporter | None) -> Iterator[None]:
    """Send the progress of every :func:`task` begun inside the block to ``reporter``.

    Parameters
    ----------
    reporter : Reporter or None
        None reports nowhere (inside a block that had a reporter, too).
    """
    token = _REPORTER.set(reporter)
    try:
        yield
    finally:
        _REPORTER.reset(token)
