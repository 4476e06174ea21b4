"""Per-trip summary of a drive log, built block by block with bounded memory.

A trip's samples arrive in record batches of any size. They are cut into blocks of a fixed
length counted from the start of the trip (:attr:`UsageParams.chunk`), each processed with the
Savitzky-Golay half-window of context on both sides, so that a trip's summary does not depend
on how its file was batched or split. Everything in the summary is a sum (histograms, moments,
regression sums) or a maximum, so summaries of trips merge exactly.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from asc_sizing.usage.params import UsageParams
from asc_sizing.usage.sg import savgol_at, savgol_derivative, window_samples

CHANNELS = ("time", "speed", "steering_angle", "lateral_acceleration")
"""Input channels, in the order of the rows of a block (SI: s, m/s, rad, m/s^2)."""

# scalar slots of the summary vector after the two histograms
SCALARS = (
    "a_w",  # sum of weights (distance) of the lateral-acceleration samples [m]
    "a_w1",  # sum w*|a_y|
    "a_w2",  # sum w*a_y^2
    "r_w",  # sum of weights of the steering-rate samples [m]
    "r_w1",  # sum w*|omega|
    "r_w2",  # sum w*omega^2
    "ev_n",  # steering events
    "ev_x",  # sum x (peak |steering rate| [rad/s])
    "ev_y",  # sum y (peak |lateral jerk| [m/s^3])
    "ev_xx",
    "ev_xy",
    "ev_yy",
    "samples",  # samples read
    "finite",  # samples with all four channels finite
    "used",  # finite samples at or above the minimum speed
    "distance",  # distance of the finite samples [m]
    "duration",  # duration of the finite samples [s]
    "distance_used",  # distance at or above the minimum speed [m]
    "duration_used",  # [s]
    "gaps",  # time gaps (and NaN runs) that break the derivative
    "a_max",  # largest |a_y| used [m/s^2] (merged by max, not by sum)
    "r_max",  # largest |omega| used [rad/s] (merged by max)
)


@dataclass(frozen=True)
class Layout:
    """Where each part of a trip's summary vector lies."""

    na: int
    nr: int

    @property
    def a_hist(self) -> slice:
        return slice(0, self.na)

    @property
    def r_hist(self) -> slice:
        return slice(self.na, self.na + self.nr)

    def __getitem__(self, name: str) -> int:
        return self.na + self.nr + SCALARS.index(name)

    @property
    def size(self) -> int:
        return self.na + self.nr + len(SCALARS)

    @classmethod
    def of(cls, params: UsageParams) -> Layout:
        return cls(params.lateral_bins.count, params.steering_bins.count)


class TripError(Exception):
    """The trip cannot be used (the run goes on without it; the reason becomes a note)."""


MAX_WINDOW_SAMPLES = 100_001
"""Most samples in one Savitzky-Golay window (10 s at 10 kHz). A window of more says that the
trip's time step is implausibly small, most often a time column in the wrong unit."""


@dataclass
class TripSummary:
    """Summary of one trip: the merged vector, the steering events and notes."""

    key: str
    vector: np.ndarray | None  # None when the trip was skipped
    events: np.ndarray = field(default_factory=lambda: np.empty((0, 3)))  # peak |omega|, peak |jerk|, speed
    dt: float | None = None  # nominal sample interval [s]
    notes: tuple[str, ...] = ()


class TripAccumulator:
    """Feed a trip's samples with :meth:`feed` in time order; :meth:`finish` returns the
    :class:`TripSummary`.

    The samples are copied (and scaled to SI) once, into a buffer that holds one block and its
    context; a processed block leaves only the context behind."""

    def __init__(self, key: str, params: UsageParams, compiled: bool = False):
        self.key = key
        self.p = params
        # the fused block pass of asc_sizing.usage._kernel (the same numbers as the numpy block)
        self.kernel = None
        if compiled:
            from asc_sizing.usage import _kernel

            self.kernel = _kernel.compiled()
        self.out: np.ndarray | None = None
        self.layout = Layout.of(params)
        self.vec = np.zeros(self.layout.size)
        self.buf = np.empty((4, params.chunk + 64))
        self.n_buf = 0
        self.h: int | None = None
        self.dt: float | None = None
        self.coef: np.ndarray | None = None  # steering-rate derivative weights
        self.jerk_coef: np.ndarray | None = None  # lateral-jerk derivative weights
        self.steer = self.jerk = None  # their SGFilter
        self.open_event: list[float] | None = None  # [peak x, peak y, speed sum, samples]
        self.events: list[np.ndarray] = []

    # ---------------------------------------------------------------- input
    def feed(self, columns, factors=None) -> None:
        """Append samples: ``columns`` are the four channels (rows of a ``(4, k)`` array or four
        arrays, as :data:`CHANNELS`), each multiplied by ``factors[i]`` to SI (default 1)."""
        k = len(columns[0])
        done = 0
        while done < k:
            room = self.buf.shape[1] - self.n_buf
            if room == 0:
                self._grow()
                continue
            take = min(room, k - done)
            for i in range(4):
                dest = self.buf[i, self.n_buf : self.n_buf + take]
                src = columns[i][done : done + take]
                if factors is None or factors[i] == 1.0:
                    dest[...] = src
                else:
                    np.multiply(src, factors[i], out=dest)
            self.n_buf += take
            done += take
            self._drain()

    def _grow(self) -> None:
        bigger = np.empty((4, 2 * self.buf.shape[1]))
        bigger[:, : self.n_buf] = self.buf[:, : self.n_buf]
        self.buf = bigger

    def _drain(self) -> None:
        """Process every complete block in the buffer; keep its context for the next one."""
        if self.h is None:
            if self.n_buf < 4096:
                return
            self._start()
        chunk = self.p.chunk
        need = chunk + 2 * self.h
        while self.n_buf >= need:
            self._block(self.buf[:, :need])
            rest = self.n_buf - chunk
            self.buf[:, :rest] = self.buf[:, chunk : self.n_buf]
            self.n_buf = rest

    def finish(self) -> TripSummary:
        if self.h is None:
            if self.n_buf < 8:
                got = "no samples" if self.n_buf == 0 else f"only {self.n_buf} sample{'s' * (self.n_buf > 1)}"
                raise TripError(f"{got}; a trip needs at least 8")
            self._start()
        h = self.h
        while self.buf.shape[1] < self.n_buf + h:
            self._grow()
        self.buf[:, self.n_buf : self.n_buf + h] = np.nan
        self.n_buf += h
        if self.n_buf > 2 * h:
            self._block(self.buf[:, : self.n_buf], final=True)
        self._close_event()
        ev = np.concatenate(self.events) if self.events else np.empty((0, 3))
        L = self.layout
        missing = int(self.vec[L["samples"]] - self.vec[L["finite"]])
        notes = (f"trip {self.key}: {missing} samples with a missing channel left out",) if missing else ()
        return TripSummary(self.key, self.vec, ev, self.dt, notes)

    def _start(self) -> None:
        """Nominal sample interval from the trip's first samples, then the SG window; the
        buffer gets ``h`` missing samples in front (no context before the trip)."""
        dt = np.diff(self.buf[0, : min(self.n_buf, 4096)])
        dt = dt[np.isfinite(dt) & (dt > 0)]
        if dt.size == 0:
            raise TripError(f"time does not increase anywhere in the first {min(self.n_buf, 4096):,} samples")
        self.dt = float(np.median(dt))
        for option, window in (("--window", self.p.sg_window), ("--jerk-window", self.p.jerk_window)):
            if window is not None and not window / self.dt < MAX_WINDOW_SAMPLES:
                from asc_sizing.io.work import WorkError

                raise WorkError(
                    f"trip {self.key}: the {option} of {window:g} s spans {window / self.dt:,.0f} samples at the "
                    f"trip's time step of {self.dt:.3g} s, more than the cap of {MAX_WINDOW_SAMPLES:,}: "
                    "is the unit of the time column right?"
                )
        for option, window, order in (
            ("--window", self.p.sg_window, self.p.sg_order),
            ("--jerk-window", self.p.jerk_window, self.p.jerk_order),
        ):
            if window is not None and window_samples(window, self.dt) <= order:
                from asc_sizing.io.problems import problem

                raise problem(
                    "command line",
                    f"{window:g} s holds only {window_samples(window, self.dt)} samples at the time step of "
                    f"{self.dt:.3g} s of trip {self.key}; a Savitzky-Golay fit of order {order} needs more than "
                    f"{order}: give a longer {option}" + (" or a lower --order" if option == "--window" else ""),
                    option,
                )
        self.steer = self.p.steering_filter(self.dt)
        self.jerk = self.p.jerk_filter(self.dt)
        self.coef, self.jerk_coef = self.steer.coefficients, self.jerk.coefficients
        self.h = max(self.steer.samples, self.jerk.samples) // 2  # context for both derivatives
        while self.buf.shape[1] < self.n_buf + self.h:
            self._grow()
        self.buf[:, self.h : self.h + self.n_buf] = self.buf[:, : self.n_buf].copy()
        self.buf[:, : self.h] = np.nan
        self.n_buf += self.h

    # ---------------------------------------------------------------- one block
    def _block(self, X: np.ndarray, final: bool = False) -> None:
        """Statistics of the centre samples ``X[:, h:-h]`` (the edges are context only)."""
        if self.kernel is not None:
            self._block_fused(X, final)
            return
        p, L, h, dt = self.p, self.layout, self.h, self.dt
        n = X.shape[1] - 2 * h
        t = X[0]
        # a sample counts when all four channels are finite (a sum is finite only then)
        fin = np.isfinite(X[0] + X[1] + X[2] + X[3])
        clean = bool(fin.all())
        if not clean:
            X = np.where(fin, X, 0.0)
        _, v, d, a = X
        steps = np.diff(t)
        gap = p.gap_factor * dt
        if clean:
            lo, hi = steps.min(), steps.max()  # two passes instead of four comparisons
            bad_order = steps <= 0 if lo <= 0 else None
            broken = steps > gap if hi > gap else None
        else:
            both = fin[:-1] & fin[1:]
            bad_order = both & ~(steps > 0)
            # a pair of neighbours breaks a derivative window if either is missing or a gap lies between
            broken = (steps > gap) | ~both
        if bad_order is not None and bad_order.any():
            raise self._time_error(t, int(np.argmax(bad_order)))
        m = n - 1 if final else n  # pairs starting in this block (not the one into the end padding)
        if broken is not None and broken.any():
            starts = broken[h - 1 : h - 1 + m] & fin[h - 1 : h - 1 + m]
            self.vec[L["gaps"]] += np.count_nonzero(starts)
            cb = np.concatenate(([0], np.cumsum(broken)))
            hs = self.coef.size // 2  # the steering window's pairs around each centre sample
            deriv_ok = (cb[h + hs : h + hs + n] - cb[h - hs : h - hs + n]) == 0
        else:
            deriv_ok = None
        c = slice(h, h + n)
        vc, fc = v[c], fin[c]
        used = vc >= p.min_speed
        if not clean:
            used &= fc
        w = vc * dt  # distance each sample covers [m] (0 where a channel is missing)
        wu = np.where(used, w, 0.0)
        abs_a = np.abs(a[c])
        self.vec[L.a_hist] += np.bincount(p.lateral_bins.index(abs_a), weights=wu, minlength=L.na)

        off = h - self.coef.size // 2  # the steering window may be shorter than the context
        omega = savgol_derivative(d[off : d.size - off], dt, self.coef)
        abs_r = np.abs(omega)
        if deriv_ok is None:
            r_ok, wr = used, wu
        else:
            r_ok = used & deriv_ok
            wr = np.where(r_ok, w, 0.0)
        self.vec[L.r_hist] += np.bincount(p.steering_bins.index(abs_r), weights=wr, minlength=L.nr)

        v_ = self.vec
        n_fin = n if clean else int(np.count_nonzero(fc))
        n_used = int(np.count_nonzero(used))
        self._add_sums(n, n_fin, n_used, w, wu, abs_a, wr, abs_r)
        if n_used:
            v_[L["a_max"]] = max(v_[L["a_max"]], float((abs_a * used).max()))
            v_[L["r_max"]] = max(v_[L["r_max"]], float((abs_r * r_ok).max()))
        self._events(abs_r, a, vc, r_ok)

    def _add_sums(self, n, n_fin, n_used, w, wu, abs_a, wr, abs_r) -> None:
        """The block's sums into the summary: moments, counts, distances and durations.

        ``wr`` is ``wu`` itself where every derivative of the block is valid. Weighted sums by
        einsum's own loops rather than ``@``: a BLAS dot product may wake its thread pool for
        every block, which costs more than the sum itself on a busy machine."""
        L, v_, dt = self.layout, self.vec, self.dt
        dot = np.einsum
        sum_wu = wu.sum()
        v_[L["a_w"]] += sum_wu
        v_[L["a_w1"]] += dot("i,i->", wu, abs_a)
        v_[L["a_w2"]] += dot("i,i,i->", wu, abs_a, abs_a)
        v_[L["r_w"]] += wr.sum()
        v_[L["r_w1"]] += dot("i,i->", wr, abs_r)
        v_[L["r_w2"]] += dot("i,i,i->", wr, abs_r, abs_r)
        v_[L["samples"]] += n
        v_[L["finite"]] += n_fin
        v_[L["used"]] += n_used
        v_[L["distance"]] += w.sum()
        v_[L["duration"]] += n_fin * dt
        v_[L["distance_used"]] += sum_wu
        v_[L["duration_used"]] += n_used * dt

    def _time_error(self, t: np.ndarray, j: int) -> TripError:
        """The trip's time does not increase from ``t[j]`` to ``t[j + 1]`` (block indices, the
        ``h`` context samples in front): the error names the sample in the trip and both times."""
        k = int(self.vec[self.layout["samples"]]) + j + 1 - self.h  # 0-based index in the trip
        what = "repeats" if t[j + 1] == t[j] else "goes back"
        return TripError(f"time {what} at sample {k + 1:,} of the trip (t = {t[j + 1]:.6g} s after {t[j]:.6g} s)")

    def _block_fused(self, X: np.ndarray, final: bool) -> None:
        """:meth:`_block` with its per-sample work in one compiled pass
        (:func:`asc_sizing.usage._kernel.block_pass`), the sums taken by numpy as there."""
        from asc_sizing.usage import _kernel as K  # noqa: N812 (its result slots, K.I_BAD, ...)

        p, L, h, dt = self.p, self.layout, self.h, self.dt
        n = X.shape[1] - 2 * h
        if self.out is None or self.out.shape[1] < n:
            self.out = np.empty((7, -(-max(n, p.chunk + 2 * h) // 8) * 8))  # rows 64-byte aligned
        out = self.out
        hist_a, hist_r = np.zeros(L.na), np.zeros(L.nr)
        iout = np.zeros(K.N_IOUT, dtype=np.int64)
        fout = np.zeros(K.N_FOUT)
        lo, hi = p.event_speed
        self.kernel(
            X[0], X[1], X[2], X[3], h, self.coef, dt, p.min_speed, p.gap_factor * dt, final,
            1.0 / p.lateral_bins.width, L.na, 1.0 / p.steering_bins.width, L.nr, p.event_threshold, lo, hi,
            out, hist_a, hist_r, iout, fout,
        )  # fmt: skip
        clean = bool(iout[K.I_CLEAN])
        if iout[K.I_BAD] >= 0:
            raise self._time_error(X[0], int(iout[K.I_BAD]))
        v_ = self.vec
        v_[L["gaps"]] += iout[K.I_GAPS]
        v_[L.a_hist] += hist_a
        v_[L.r_hist] += hist_r
        abs_a, abs_r, w, wu, wr = out[0, :n], out[1, :n], out[2, :n], out[3, :n], out[4, :n]
        n_fin, n_used = int(iout[K.I_FIN]), int(iout[K.I_USED])
        self._add_sums(n, n_fin, n_used, w, wu, abs_a, wu if iout[K.I_DERIV_ALL_OK] else wr, abs_r)
        if n_used:
            v_[L["a_max"]] = max(v_[L["a_max"]], float(fout[K.F_AMAX]))
            v_[L["r_max"]] = max(v_[L["r_max"]], float(fout[K.F_RMAX]))
        idx = out[5, : iout[K.I_EVENTS]].astype(np.intp)
        a = X[3] if clean else np.where(np.isfinite(X[0] + X[1] + X[2] + X[3]), X[3], 0.0)
        self._event_runs(idx, abs_r, a, out[6, :n], n)

    def _events(self, x: np.ndarray, a: np.ndarray, v: np.ndarray, ok: np.ndarray) -> None:
        """Steering events: maximal runs with |omega| >= threshold, speed in the event band and a
        valid derivative; each gives (peak |omega|, peak |jerk| over the run, mean speed).

        ``a`` is the block's lateral acceleration with its context; the jerk is only computed
        at the event samples."""
        lo, hi = self.p.event_speed
        m = ok & (x >= self.p.event_threshold) & (v >= lo) & (v <= hi)
        self._event_runs(np.flatnonzero(m), x, a, v, len(m))

    def _event_runs(self, idx: np.ndarray, x: np.ndarray, a: np.ndarray, v: np.ndarray, n: int) -> None:
        """The runs of the event samples ``idx`` (of the block's ``n`` centre samples)."""
        if idx.size == 0:
            self._close_event()
            return
        # runs, found on the (few) event samples only: a new run wherever the index jumps
        first = np.concatenate(([0], np.flatnonzero(np.diff(idx) > 1) + 1))
        lengths = np.diff(np.concatenate((first, [idx.size])))
        px = np.maximum.reduceat(x[idx], first)
        off = self.h - self.jerk_coef.size // 2
        py = np.maximum.reduceat(np.abs(savgol_at(a, self.dt, self.jerk_coef, idx + off)), first)
        sv = np.add.reduceat(v[idx], first)  # speed sums over each run
        runs = np.column_stack([px, py, sv, lengths.astype(float)])  # [peak x, peak y, speed sum, samples]
        starts_at_0 = idx[0] == 0
        ends_at_end = idx[-1] == n - 1
        if self.open_event is not None:
            if starts_at_0:  # the open event goes on into this block
                o = self.open_event
                runs[0] = [max(o[0], runs[0, 0]), max(o[1], runs[0, 1]), o[2] + runs[0, 2], o[3] + runs[0, 3]]
            else:
                self._close_event()
        self.open_event = None
        if ends_at_end:  # the last run may go on into the next block
            self.open_event = runs[-1].tolist()
            runs = runs[:-1]
        self._record(runs)

    def _close_event(self) -> None:
        if self.open_event is not None:
            self._record(np.array([self.open_event]))
            self.open_event = None

    def _record(self, runs: np.ndarray) -> None:
        if runs.shape[0] == 0:
            return
        x, y = runs[:, 0], runs[:, 1]
        L, v_ = self.layout, self.vec
        v_[L["ev_n"]] += runs.shape[0]
        v_[L["ev_x"]] += x.sum()
        v_[L["ev_y"]] += y.sum()
        v_[L["ev_xx"]] += (x * x).sum()
        v_[L["ev_xy"]] += (x * y).sum()
        v_[L["ev_yy"]] += (y * y).sum()
        self.events.append(np.column_stack([x, y, runs[:, 2] / runs[:, 3]]))
