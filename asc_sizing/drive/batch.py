"""Run a batch of drive scenarios through the loop of :mod:`asc_sizing.drive.kernel`, in blocks of steps.

A scenario is one vehicle on one drive: its step matrices and parameters, its inputs (lateral
acceleration, accumulator rows, rotor-angle references), passive or active, and how often it is
recorded. :func:`run` packs a batch into the kernel's flat tables, steps it block by block of
:data:`BLOCK_STEPS` steps (``progress`` is called after each block: the place where a progress
bar hooks in) and unpacks each scenario's accumulators and record.

Scenarios that drive the same inputs share them (one row of the input blocks, found by identity
or equal contents), so a batch of variants on one drive keeps its inputs once. The compiled
kernel runs the scenarios on threads (it releases the GIL); the reference path runs the same
source in CPython on lists of Python floats.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from asc_sizing.drive import kernel

BLOCK_STEPS = 1 << 15  # steps per call of the kernel (between progress calls)
PYTHON_STEP_SECONDS = 25e-6  # CPU time of one scenario-step of the reference path [s] (benchmarks/drive_bench.py)
COMPILED_STEP_SECONDS = 60e-9  # the same on the compiled path [s]
ALL_CHANNELS = tuple(range(kernel.N_REC))
SUMMARY_CHANNELS = (kernel.REC_PHI,)  # what the summary of a run reads from its record (peaks are accumulated)


@dataclass
class Scenario:
    """One drive of one vehicle (SI).

    Attributes
    ----------
    T : ndarray (9, ns + 4, ns + 5)
        Step matrices of the mode pairs (:class:`asc_sizing.drive.discrete.StepMatrices`).
    P : ndarray (2, NP)
        Parameter table (:func:`asc_sizing.drive.simulate.parameter_table`).
    a_y : ndarray (N,)
        Lateral acceleration of each step [m/s^2].
    segment : ndarray (N,) int64
        Accumulator row of each step.
    n_segments : int
        Accumulator rows.
    theta_ref : ndarray (N, 2)
        Rotor-angle references [rad].
    passive, reduction : bool
        Actuators held; holding-current reduction on.
    rec_every : int
        Steps between recorded samples.
    """

    T: np.ndarray
    P: np.ndarray
    a_y: np.ndarray
    segment: np.ndarray
    n_segments: int
    theta_ref: np.ndarray
    passive: bool
    reduction: bool
    rec_every: int

    @property
    def n_steps(self) -> int:
        return int(self.a_y.shape[0])

    @property
    def n_state(self) -> int:
        return int(self.T.shape[2]) - 5

    @property
    def n_records(self) -> int:
        return (self.n_steps + self.rec_every - 1) // self.rec_every


@dataclass
class Outcome:
    """What the kernel left of one scenario: accumulators ``acc`` (n_segments, 2, N_ACC), the
    record ``rec`` (n_records, channels) and, when asked, the full record (``X``, ``U``, ``S``,
    ``MODE``, ``STICK``)."""

    acc: np.ndarray
    rec: np.ndarray
    full: dict | None


def _same(a, b) -> bool:
    return all(x is y or (x.shape == y.shape and np.array_equal(x, y)) for x, y in zip(a, b))


def _rows(keys) -> tuple[list[tuple], list[int]]:
    """Distinct tuples of arrays (by identity, then by contents) and the row of each."""
    distinct: list[tuple] = []
    index = []
    for key in keys:
        for j, d in enumerate(distinct):
            if _same(key, d):
                index.append(j)
                break
        else:
            index.append(len(distinct))
            distinct.append(key)
    return distinct, index


def _block(rows, k0: int, k1: int, lead: int = 0) -> np.ndarray:
    """Steps ``k0 - lead`` to ``k1`` of each row (zeros past a row's end; the step before 0 is step 0)."""
    first = rows[0]
    out = np.zeros((len(rows), k1 - k0 + lead) + first.shape[1:], dtype=first.dtype)
    for j, r in enumerate(rows):
        lo = max(k0 - lead, 0)
        hi = min(k1, r.shape[0])
        if hi > lo:
            out[j, lo - (k0 - lead) : hi - (k0 - lead)] = r[lo:hi]
    return out


def steps_of(scenarios) -> int:
    """Scenario-steps of a batch (its work)."""
    return sum(s.n_steps for s in scenarios)


def run(scenarios, compiled: bool, channels=ALL_CHANNELS, full: bool = False, threads=None, progress=None):
    """Drive every scenario (all with the same number of states).

    Parameters
    ----------
    scenarios : sequence of Scenario
    compiled : bool
        The numba kernel (True) or the same source in CPython (False).
    channels : sequence of int
        Record channels kept (``kernel.REC_*``), in the order of the record's columns.
    full : bool
        Keep the full record (a batch of one scenario only).
    threads : int, optional
        Threads of the compiled kernel (default: the machine's cores, at most one per scenario).
    progress : callable, optional
        ``progress(steps_done)`` after each block of steps (of the longest scenario).

    Returns
    -------
    list of Outcome
        In the order of ``scenarios``.
    """
    import os

    if not scenarios:
        return []
    ns = scenarios[0].n_state
    if any(s.n_state != ns for s in scenarios):
        raise ValueError("a batch's scenarios must have the same number of states")
    if full and len(scenarios) != 1:
        raise ValueError("the full record is kept for a batch of one scenario")
    S = len(scenarios)
    n_max = max(s.n_steps for s in scenarios)
    n_seg = max(s.n_segments for s in scenarios)
    nr = ns + 2
    # step matrices by columns: (S, 9, ns + 5, ns + 2)
    T = np.ascontiguousarray(np.stack([s.T[:, :nr, :] for s in scenarios]).transpose(0, 1, 3, 2))
    P = np.ascontiguousarray(np.stack([s.P for s in scenarios]))
    inputs, ay_index = _rows([(s.a_y, s.segment) for s in scenarios])
    ay_rows = [a for a, _ in inputs]
    seg_rows = [g for _, g in inputs]
    th_keys, th_index = _rows([(s.theta_ref,) for s in scenarios])
    th_rows = [t for (t,) in th_keys]
    rec_at = np.concatenate([[0], np.cumsum([s.n_records for s in scenarios])]).astype(np.int64)
    sc = np.zeros((S, kernel.N_SC), dtype=np.int64)
    for j, s in enumerate(scenarios):
        sc[j, kernel.SC_AY], sc[j, kernel.SC_TH] = ay_index[j], th_index[j]
        sc[j, kernel.SC_PASSIVE], sc[j, kernel.SC_REDUCE] = int(s.passive), int(s.reduction)
        sc[j, kernel.SC_STEPS], sc[j, kernel.SC_REC_EVERY] = s.n_steps, s.rec_every
        sc[j, kernel.SC_REC_AT], sc[j, kernel.SC_REC_NEXT] = rec_at[j], 0
    rec_cols = np.full(kernel.N_REC, -1, dtype=np.int64)
    for c, ch in enumerate(channels):
        rec_cols[ch] = c
    rec = np.zeros((int(rec_at[-1]), len(channels)))
    st = np.zeros((S, kernel.NST))
    acc = np.zeros((S, n_seg, 2, kernel.N_ACC))
    m = scenarios[0].n_steps if full else 0
    rec_full = (
        np.zeros((m + 1 if full else 0, ns)),
        np.zeros((m, 2)),
        np.zeros((m, 2)),
        np.zeros((m, 2), dtype=np.int64),
        np.zeros((m, 2)),
    )
    fn = kernel.loop("drive_steps", compiled)

    def blocks():
        for k0 in range(0, n_max, BLOCK_STEPS):
            k1 = min(n_max, k0 + BLOCK_STEPS)
            yield k0, k1, _block(ay_rows, k0, k1), _block(seg_rows, k0, k1), _block(th_rows, k0, k1, lead=1)

    if compiled:
        n_threads = min(S, (os.cpu_count() or 1) if threads is None else max(1, int(threads)))
        cuts = [S * t // n_threads for t in range(n_threads + 1)]
        parts = [(a, b) for a, b in zip(cuts[:-1], cuts[1:]) if b > a]
        scratch = [np.zeros(nr) for _ in parts]
        pool = None
        if len(parts) > 1:
            from concurrent.futures import ThreadPoolExecutor

            pool = ThreadPoolExecutor(max_workers=len(parts))
        try:
            for k0, k1, a_y, segment, theta in blocks():
                tail = (ns, T, P, sc, a_y, segment, theta, st, acc, rec, rec_cols)
                if pool is None:
                    fn(k0, k1, 0, S, *tail, scratch[0], *rec_full)
                else:
                    jobs = [pool.submit(fn, k0, k1, a, b, *tail, y, *rec_full) for (a, b), y in zip(parts, scratch)]
                    for job in jobs:
                        job.result()
                if progress is not None:
                    progress(k1)
        finally:
            if pool is not None:
                pool.shutdown()
    else:
        # the same source in CPython on nested lists of Python floats (a list look-up per element)
        T_l, P_l, sc_l, st_l, acc_l = T.tolist(), P.tolist(), sc.tolist(), st.tolist(), acc.tolist()
        cols_l, y = rec_cols.tolist(), [0.0] * nr
        for k0, k1, a_y, segment, theta in blocks():
            fn(k0, k1, 0, S, ns, T_l, P_l, sc_l, a_y.tolist(), segment.tolist(), theta.tolist(), st_l, acc_l, rec,
               cols_l, y, *rec_full)  # fmt: skip
            if progress is not None:
                progress(k1)
        acc = np.array(acc_l)
    out = []
    for j, s in enumerate(scenarios):
        r = rec[rec_at[j] : rec_at[j + 1]]
        f = dict(zip(("X", "U", "S", "MODE", "STICK"), rec_full)) if full else None
        out.append(Outcome(acc=acc[j, : s.n_segments], rec=r, full=f))
    return out
