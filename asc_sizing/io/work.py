"""The work estimate of a run whose size comes from its data or its options: how many steps
(integration steps, model evaluations, bootstrap resamples) and how much memory, judged against
caps before the run starts. A run above a cap is refused with its estimate and the option that
raises the cap, instead of running for hours or ending in a ``MemoryError``.

Each command that runs data-sized work takes ``--max-steps N`` (its own default, documented in
docs/inputs-and-outputs.md); the memory cap of every run is ``asc --max-memory SIZE`` (default
:data:`MAX_MEMORY`, :func:`set_memory_cap`). A command builds an :class:`Estimate` from its
inputs and calls :func:`bound`.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

MAX_MEMORY = 2 * 2**30
"""Default cap of the estimated memory of one run [bytes] (``--max-memory``)."""

_SIZE = re.compile(r"^\s*([0-9]+(?:\.[0-9]*)?(?:[eE][+-]?[0-9]+)?)\s*([kKMGT]i?B?|B)?\s*$")
_FACTORS = {"": 1, "B": 1, "k": 1e3, "K": 1e3, "M": 1e6, "G": 1e9, "T": 1e12}


class WorkError(Exception):
    """A run above a cap of its work estimate (the command line exits 2 on it)."""


_memory_cap = [MAX_MEMORY]


def set_memory_cap(nbytes: int | None) -> None:
    """The memory cap of this run (``asc --max-memory``); None restores :data:`MAX_MEMORY`."""
    _memory_cap[0] = MAX_MEMORY if nbytes is None else int(nbytes)


def memory_cap() -> int:
    """The memory cap of this run [bytes]."""
    return _memory_cap[0]


def size_text(n: float) -> str:
    """A byte count for people: ``7.45 GiB``, ``512 MiB``, ``980 bytes``."""
    for unit, f in (("TiB", 2**40), ("GiB", 2**30), ("MiB", 2**20), ("KiB", 2**10)):
        if n >= f:
            return f"{n / f:.3g} {unit}"
    return f"{int(n)} bytes"


def parse_size(text: str) -> int:
    """``'2 GiB'``, ``'500MB'``, ``'8G'``, ``'1e9'`` as bytes (``k``/``M``/``G``/``T`` decimal,
    ``Ki``/``Mi``/``Gi``/``Ti`` binary); ValueError for anything else."""
    m = _SIZE.match(str(text))
    if not m:
        raise ValueError(f"expected a size such as '2 GiB' or '500 MB', got {text!r}")
    number, unit = float(m.group(1)), m.group(2) or ""
    factor = 1024 ** "kKMGT".index(unit[0].upper()) if "i" in unit else _FACTORS[unit.rstrip("B") or ""]
    value = number * factor
    if not math.isfinite(value) or value < 1:
        raise ValueError(f"expected a positive size, got {text!r}")
    return int(value)


@dataclass(frozen=True)
class Estimate:
    """What a run would cost.

    Attributes
    ----------
    what : str
        The run in words (``the drive of log.csv``).
    steps : int
        Units of work (``unit``).
    unit : str
        ``integration steps``, ``model evaluations``, ``bootstrap resample-trips``...
    memory : float
        Memory the run would hold at once [bytes].
    seconds : float or None
        Rough computing time [s], where known.
    """

    what: str
    steps: int
    unit: str
    memory: float = 0.0
    seconds: float | None = None

    def text(self) -> str:
        parts = []
        if self.seconds is not None:
            parts.append(f"about {self.seconds:,.0f} s of computing")
        if self.memory:
            parts.append(f"about {size_text(self.memory)} of memory")
        return f"{self.steps:,} {self.unit}" + (f" ({', '.join(parts)})" if parts else "")


def bound(
    est: Estimate,
    max_steps: int | None = None,
    max_memory: float | None = None,
    fix: str = "",
    steps_option: str = "--max-steps",
) -> None:
    """Refuse (:class:`WorkError`) an estimate above ``max_steps`` or above ``max_memory``
    (default: the run's cap, :func:`memory_cap`); ``fix`` says how to make the run smaller
    (``use a larger --dt``)."""
    how = f"{fix}, or raise {{}}" if fix else "raise {}"
    if max_steps is not None and est.steps > max_steps:
        raise WorkError(
            f"{est.what} would take {est.text()}, more than the cap of {max_steps:,}: " + how.format(steps_option)
        )
    cap = memory_cap() if max_memory is None else max_memory
    if est.memory > cap:
        raise WorkError(
            f"{est.what} would take {est.text()}, more than the memory cap of {size_text(cap)}: "
            + how.format("the cap with asc --max-memory SIZE")
        )
