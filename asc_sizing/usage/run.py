"""Running the per-trip summaries: in this process (streaming) or on a Dask cluster.

Both paths call the same :func:`summarise_partition` on groups of trips; the merge
(:func:`asc_sizing.usage.stats.merge`) sorts the trip summaries by key, so neither the grouping
nor the order in which partitions finish changes the result (a trip's summary is the same
wherever it is computed, and the fused block pass gives the numpy block's numbers).

How the work is placed:

* in-process, ``threads`` trips at a time (pyarrow's decoding, numpy's loops and the compiled
  block pass release the GIL), with the compiled pass when the fleet is large enough to pay
  numba's import (:func:`asc_sizing._fast.use_compiled`);
* on Dask, one task per vehicle (a vehicle's trips stay together; vehicles are packed into about
  :data:`TASKS_PER_THREAD` tasks per worker thread by size);
* ``--workers N`` on a fleet below :data:`LOCAL_CLUSTER_MIN_SAMPLES` stays in-process with ``N``
  threads: starting a local cluster (its worker processes import numpy, pyarrow and this package)
  costs more than it saves there. A local cluster, once started, is kept for the next run of the
  process (:func:`local_client`).
"""

from __future__ import annotations

import atexit
import os
import warnings
from collections.abc import Callable

from asc_sizing import _fast
from asc_sizing.schema.loader import InputError, Problem
from asc_sizing.usage.params import UsageParams
from asc_sizing.usage.sources import TripSource, iter_blocks
from asc_sizing.usage.trip import TripAccumulator, TripError, TripSummary


def summarise_trip(
    src: TripSource, params: UsageParams, mapping: dict[str, str] | None = None, compiled: bool = False
) -> TripSummary:
    """Stream one trip through a :class:`TripAccumulator` (``compiled``: with the fused block
    pass, the same numbers). A trip that cannot be used comes back with ``vector=None`` and the
    reason, naming its file, as its note; a file with missing channels, wrong units or column
    types, or implausible values raises :class:`InputError`."""
    acc = TripAccumulator(src.key, params, compiled)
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
    sources: list[TripSource], params: UsageParams, mapping: dict[str, str] | None = None, compiled: bool | None = False
) -> list[TripSummary]:
    """The per-partition function: summaries of a group of trips (``compiled`` None: the fused
    block pass where numba is installed)."""
    if compiled is None:
        compiled = _fast.numba_available() and _fast.forced() != "numpy"
    return [summarise_trip(s, params, mapping, compiled) for s in sources]


SAVED_SECONDS_PER_SAMPLE = 10e-9  # CPU the fused block pass saves per sample (41 against 31 ns, 2 cores)
BYTES_PER_SAMPLE = {"parquet": 24.0, "csv": 40.0}  # file size of a sample (four double channels), to estimate
TASKS_PER_THREAD = 2  # Dask tasks per worker thread (whole vehicles)
LOCAL_CLUSTER_MIN_SAMPLES = 2e8  # below this a local cluster costs more than it saves (benchmarks/README.md)


class InProcessNotice(_fast.Notice):
    """``--workers`` was given for a fleet that is faster summarised in this process."""


def estimated_samples(sources: list[TripSource]) -> float:
    """Samples of the trips estimated from their file sizes (no file is opened)."""
    total = 0.0
    for s in sources:
        for f in s.files:
            try:
                total += os.path.getsize(f) / BYTES_PER_SAMPLE[s.kind]
            except OSError:
                pass
    return total


def use_compiled(sources: list[TripSource]) -> bool:
    """Whether the fused block pass runs compiled for these trips: numba installed and the fleet
    long enough for the saving to pay its import (about 6e7 samples; reading the Parquet files
    costs more than either pass, so no notice is given without numba)."""
    return _fast.use_compiled(estimated_samples(sources) * SAVED_SECONDS_PER_SAMPLE, "asc usage", notice=False)


def vehicle_of(key: str) -> str:
    """The vehicle a trip key belongs to: the key without its last partition (``.../trip=T1``)."""
    head, sep, last = key.rpartition("/")
    return head if sep and "=" in last else key


def vehicle_tasks(sources: list[TripSource], count: int) -> list[list[TripSource]]:
    """The trips grouped by vehicle and packed into at most ``count`` tasks of similar size
    (largest vehicle first into the lightest task); a vehicle is never split."""
    groups: dict[str, list[TripSource]] = {}
    for s in sources:
        groups.setdefault(vehicle_of(s.key), []).append(s)
    sizes = {v: sum(os.path.getsize(f) for s in g for f in s.files if os.path.exists(f)) for v, g in groups.items()}
    count = max(1, min(count, len(groups)))
    tasks: list[list[TripSource]] = [[] for _ in range(count)]
    load = [0.0] * count
    for v in sorted(groups, key=lambda v: (-sizes[v], v)):
        j = min(range(count), key=lambda k: (load[k], k))
        tasks[j].extend(groups[v])
        load[j] += sizes[v]
    return [t for t in tasks if t]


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
    sources,
    params: UsageParams,
    mapping=None,
    progress: Progress | None = None,
    threads: int = 1,
    compiled: bool | None = None,
) -> list[TripSummary]:
    """Summaries in this process. With ``threads > 1`` that many trips are summarised at a time
    (pyarrow's decoding, numpy's array loops and the compiled block pass release the GIL);
    memory: one block per trip in flight. ``compiled``: the fused block pass (None: by the
    fleet's size, :func:`use_compiled`). The result depends on neither (the merge sorts by trip)."""
    if compiled is None:
        compiled = use_compiled(list(sources))
    if threads <= 1:
        out = []
        for s in sources:
            out.append(summarise_trip(s, params, mapping, compiled))
            if progress:
                progress(1)
        return out
    from concurrent.futures import ThreadPoolExecutor

    with ThreadPoolExecutor(max_workers=threads) as pool:
        out = []
        for summary in pool.map(lambda s: summarise_trip(s, params, mapping, compiled), sources):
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
    per_worker: int = TASKS_PER_THREAD,
    processes: bool = True,
    client=None,
) -> list[TripSummary]:
    """Summaries on Dask: a local cluster of ``workers`` processes, the scheduler at
    ``scheduler``, or an existing ``distributed.Client`` (left open).

    Trips are grouped by vehicle into about ``per_worker`` tasks per worker thread
    (:func:`vehicle_tasks`); results are collected as they finish. A local cluster is kept for
    the next run of this process (:func:`local_client`)."""
    if client is not None:
        return _map_partitions(client, sources, params, mapping, progress, per_worker)
    try:
        from distributed import Client
    except ImportError:
        where = "--scheduler" if scheduler else "--workers"
        raise InputError(
            [Problem(where, None, None, "", "needs Dask, the fleet extra: pip install -e '.[fleet]' in a clone")]
        ) from None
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
        try:
            return _map_partitions(client, sources, params, mapping, progress, per_worker)
        finally:
            client.close()
    return _map_partitions(local_client(workers, processes), sources, params, mapping, progress, per_worker)


_LOCAL: dict[tuple, tuple] = {}


def local_client(workers: int | None, processes: bool = True):
    """A client of a local cluster of ``workers`` single-threaded workers, started once per
    process and kept (closed at exit): a second run reuses the workers and what they imported."""
    key = (workers, processes)
    if key not in _LOCAL:
        import dask
        from distributed import Client, LocalCluster

        # the workers' statistical profiler samples every thread's stack; it costs CPU and the GIL
        dask.config.set({"distributed.worker.profile.enabled": False})
        cluster = LocalCluster(  # its logs below CRITICAL (a heartbeat that races the shutdown) are not news
            n_workers=workers, threads_per_worker=1, processes=processes, dashboard_address=None, silence_logs=50
        )
        _LOCAL[key] = (cluster, Client(cluster))
        if len(_LOCAL) == 1:
            atexit.register(close_local_clients)
    return _LOCAL[key][1]


def close_local_clients() -> None:
    """Close the local clusters :func:`local_client` started."""
    while _LOCAL:
        _, (cluster, client) = _LOCAL.popitem()
        client.close()
        cluster.close()


def _map_partitions(client, sources, params, mapping, progress, per_worker) -> list[TripSummary]:
    from distributed import as_completed

    threads = sum(client.nthreads().values()) or 1
    parts = vehicle_tasks(list(sources), threads * per_worker)
    # each worker takes the compiled block pass when it has numba (the numbers are the same)
    futures = client.map(summarise_partition, parts, params=params, mapping=mapping, compiled=None, pure=False)
    out: list[TripSummary] = []
    for fut in as_completed(futures):
        got = fut.result()
        out.extend(got)
        if progress:
            progress(len(got))
    return out


def run(sources, params, mapping=None, workers=None, scheduler=None, threads=None) -> list[TripSummary]:
    """In-process by default (``threads``: trips at a time, default :func:`default_threads`); on
    Dask with ``workers`` or ``scheduler``. Reports the trips done as a progress task
    (:mod:`asc_sizing.progress`)."""
    from asc_sizing import progress

    with progress.task("trips summarised", total=len(sources)) as bar:
        if workers and scheduler is None:
            samples = estimated_samples(list(sources))
            if samples < LOCAL_CLUSTER_MIN_SAMPLES:
                warnings.warn(
                    InProcessNotice(
                        f"--workers {workers}: about {samples:.2g} samples are summarised faster in this process "
                        f"({workers} threads) than on a local cluster, which pays off from about "
                        f"{LOCAL_CLUSTER_MIN_SAMPLES:.0e} samples here; the result is the same"
                    ),
                    stacklevel=2,
                )
                return run_local(sources, params, mapping, progress=bar.advance, threads=workers)
        if workers or scheduler is not None:
            return run_dask(sources, params, mapping, workers=workers, scheduler=scheduler, progress=bar.advance)
        n = default_threads() if threads is None else threads
        return run_local(sources, params, mapping, progress=bar.advance, threads=n)


def data_date(sources) -> str:
    """The date of a fleet's statistics: ``SOURCE_DATE_EPOCH`` when set, else the newest
    modification time of the logs (UTC date)."""
    import datetime as dt

    from asc_sizing.io.inputs import source_date_epoch

    stamp = source_date_epoch()  # a malformed value is an InputError
    if stamp is None:
        stamp = max(int(os.stat(f).st_mtime) for s in sources for f in s.files)
    return dt.datetime.fromtimestamp(stamp, tz=dt.timezone.utc).strftime("%Y-%m-%d")


def fleet_statistics(logs, params: UsageParams, mapping=None, threads=None):
    """The statistics of the fleet drive logs at ``logs`` (files or directories) in this
    process: :class:`~asc_sizing.usage.stats.UsageResult`. Raises
    :class:`~asc_sizing.schema.loader.InputError` on logs that cannot be read, and
    :class:`~asc_sizing.io.work.WorkError` on a bootstrap above the run's memory cap (estimated
    before any trip is read, as ``asc usage`` does)."""
    from asc_sizing import __version__
    from asc_sizing.io.work import bound
    from asc_sizing.usage.sources import check_source, discover
    from asc_sizing.usage.stats import bootstrap_estimate, merge

    sources = discover(logs)
    bound(bootstrap_estimate(len(sources), params), fix="give fewer fleet logs")
    check_source(sources[0], mapping)
    summaries = run(sources, params, mapping, threads=threads)
    return merge(
        summaries, params, dataset=[str(p) for p in logs], tool=f"asc-sizing {__version__}", date=data_date(sources)
    )
