"""Running the per-trip summaries: in this process (streaming) or on a Dask cluster.

Both paths call the same :func:`summarise_partition` on groups of trips; the merge
(:func:`asc_sizing.usage.stats.merge`) sorts the trip summaries by key, so neither the grouping
nor the order in which partitions finish changes the result.
"""

from __future__ import annotations

import os
import sys
from collections.abc import Callable

from asc_sizing.schema.loader import InputError, Problem
from asc_sizing.usage.params import UsageParams
from asc_sizing.usage.sources import TripSource, iter_blocks
from asc_sizing.usage.trip import TripAccumulator, TripError, TripSummary


def summarise_trip(src: TripSource, params: UsageParams, mapping: dict[str, str] | None = None) -> TripSummary:
    """Stream one trip through a :class:`TripAccumulator`. A trip that cannot be used comes back
    with ``vector=None`` and the reason, naming its file, as its note; a file with missing
    channels, wrong units or column types, or implausible values raises :class:`InputError`."""
    acc = TripAccumulator(src.key, params)
    tally: list = []
    try:
        for columns, factors in iter_blocks(src, mapping, tally):
            acc.feed(columns, factors)
        summary = acc.finish()
    except TripError as exc:
        return TripSummary(src.key, None, notes=(f"trip {src.key} ({_files(src)}) skipped: {exc}",))
    missing = tuple(f"trip {src.key}: {n}" for n in (k.missing_note() for k in tally) if n)
    if missing:
        summary.notes = missing + summary.notes
    return summary


def _files(src: TripSource) -> str:
    return src.files[0] + (f" and {len(src.files) - 1} more file(s)" if len(src.files) > 1 else "")


SCHEDULER_SCHEMES = ("tcp", "tls", "ws", "wss", "ucx", "inproc")
CONNECT_TIMEOUT = "5s"  # the longest wait for a Dask scheduler that does not answer


def check_scheduler(address: str) -> None:
    """Refuse a ``--scheduler`` that is no Dask address (``tcp://HOST:PORT``) before anything
    runs: an empty one, an unknown scheme (``http://``), a port that is no number."""
    import re

    def refuse(why: str):
        raise InputError([Problem("command line", None, None, "--scheduler", why)])

    text = address.strip()
    if not text:
        refuse("needs the address of a Dask scheduler, e.g. tcp://10.0.0.5:8786")
    m = re.fullmatch(r"(?:([a-z]+)://)?(\[[0-9A-Fa-f:.]+\]|[A-Za-z0-9._-]+)(?::([0-9]+))?", text)
    if not m:
        refuse(f"{address!r} is not a Dask address; expected tcp://HOST:PORT")
    scheme, _, port = m.groups()
    if scheme is not None and scheme not in SCHEDULER_SCHEMES:
        refuse(f"{address!r}: the scheme {scheme}:// is not a Dask protocol ({', '.join(SCHEDULER_SCHEMES)})")
    if port is not None and not 0 < int(port) < 65536:
        refuse(f"{address!r}: the port must lie in 1..65535")
    if scheme != "inproc" and port is None:
        refuse(f"{address!r} needs its port, e.g. tcp://HOST:8786")


def summarise_partition(
    sources: list[TripSource], params: UsageParams, mapping: dict[str, str] | None = None
) -> list[TripSummary]:
    """The per-partition function: summaries of a group of trips."""
    return [summarise_trip(s, params, mapping) for s in sources]


def partitions(sources: list[TripSource], count: int) -> list[list[TripSource]]:
    """Split trips into ``count`` contiguous groups of nearly equal size (order kept)."""
    count = max(1, min(count, len(sources)))
    size, extra = divmod(len(sources), count)
    out, start = [], 0
    for i in range(count):
        stop = start + size + (1 if i < extra else 0)
        out.append(sources[start:stop])
        start = stop
    return out


Progress = Callable[[int], None]


def default_threads() -> int:
    """Threads of the in-process run: two where the machine has two cores or more."""
    return 2 if (os.cpu_count() or 1) >= 2 else 1


def run_local(
    sources, params: UsageParams, mapping=None, progress: Progress | None = None, threads: int = 1
) -> list[TripSummary]:
    """Summaries in this process. With ``threads > 1`` that many trips are summarised at a time
    (pyarrow's decoding and numpy's array loops release the GIL); memory: one block per trip in
    flight. The result does not depend on ``threads`` (the merge sorts by trip)."""
    if threads <= 1:
        out = []
        for s in sources:
            out.append(summarise_trip(s, params, mapping))
            if progress:
                progress(1)
        return out
    from concurrent.futures import ThreadPoolExecutor

    with ThreadPoolExecutor(max_workers=threads) as pool:
        out = []
        for summary in pool.map(lambda s: summarise_trip(s, params, mapping), sources):
            out.append(summary)
            if progress:
                progress(1)
        return out


def run_dask(
    sources,
    params: UsageParams,
    mapping=None,
    workers: int | None = None,
    scheduler: str | None = None,
    progress: Progress | None = None,
    per_worker: int = 4,
    processes: bool = True,
    client=None,
) -> list[TripSummary]:
    """Summaries on Dask: a local cluster of ``workers`` processes, the scheduler at
    ``scheduler``, or an existing ``distributed.Client`` (left open).

    Trips are split into ``per_worker`` partitions per worker thread; results are collected as
    they finish."""
    if client is not None:
        return _map_partitions(client, sources, params, mapping, progress, per_worker)
    try:
        import dask
        from distributed import Client, LocalCluster
    except ImportError:
        where = "--scheduler" if scheduler else "--workers"
        raise InputError([Problem(where, None, None, "", "needs Dask: pip install 'asc-sizing[fleet]'")]) from None
    cluster = None
    if scheduler is not None:
        check_scheduler(scheduler)
        try:
            client = Client(scheduler, timeout=CONNECT_TIMEOUT)
        except Exception as exc:  # noqa: BLE001 - distributed raises OSError, TimeoutError, ValueError, CommClosedError...
            why = str(exc).splitlines()[0][:200] if str(exc) else type(exc).__name__
            raise InputError(
                [
                    Problem(
                        "command line", None, None, "--scheduler", f"cannot reach the Dask scheduler {scheduler}: {why}"
                    )
                ]
            ) from None
    else:
        # the workers' statistical profiler samples every thread's stack; it costs CPU and the GIL
        dask.config.set({"distributed.worker.profile.enabled": False})
        cluster = LocalCluster(
            n_workers=workers,
            threads_per_worker=1,
            processes=processes,
            dashboard_address=None,
            silence_logs=40,
        )
        client = Client(cluster)
    try:
        return _map_partitions(client, sources, params, mapping, progress, per_worker)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def _map_partitions(client, sources, params, mapping, progress, per_worker) -> list[TripSummary]:
    from distributed import as_completed

    threads = sum(client.nthreads().values()) or 1
    parts = partitions(list(sources), threads * per_worker)
    futures = client.map(summarise_partition, parts, params=params, mapping=mapping, pure=False)
    out: list[TripSummary] = []
    for fut in as_completed(futures):
        got = fut.result()
        out.extend(got)
        if progress:
            progress(len(got))
    return out


def run(
    sources, params, mapping=None, workers=None, scheduler=None, show_progress=None, threads=None
) -> list[TripSummary]:
    """In-process by default (``threads``: trips at a time, default :func:`default_threads`); on
    Dask with ``workers`` or ``scheduler``. A progress bar is drawn on stderr when it is a
    terminal (``show_progress=None``)."""
    if show_progress is None:
        show_progress = sys.stderr.isatty()
    bar = None
    tick = None
    if show_progress:
        from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

        bar = Progress(TextColumn("trips"), BarColumn(), MofNCompleteColumn(), TimeRemainingColumn(), transient=True)
        task = bar.add_task("trips", total=len(sources))
        bar.start()

        def tick(k):
            bar.advance(task, k)

    try:
        if workers or scheduler is not None:
            return run_dask(sources, params, mapping, workers=workers, scheduler=scheduler, progress=tick)
        n = default_threads() if threads is None else threads
        return run_local(sources, params, mapping, progress=tick, threads=n)
    finally:
        if bar is not None:
            bar.stop()
