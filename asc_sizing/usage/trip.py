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
from asc_sizing.usage.sg import derivative_coefficients, savgol_derivative, window_samples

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


@dataclass
class TripSummary:
    """Summary of one trip: the merged vector, the steering events and notes."""

    key: str
    vector: np.ndarray | None  # None when the trip was skipped
    events: np.ndarray = field(default_factory=lambda: np.empty((0, 3)))  # [peak |omega|, peak |jerk|, speed]
    dt: float | None = None  # nominal sample interval [s]
    notes: tuple[str, ...] = ()


class TripAccumulator:
    """Feed a trip's samples with :meth:`feed` (a ``(4, k)`` SI block, rows as :data:`CHANNELS`),
    in time order; :meth:`finish` returns the :class:`TripSummary`."""

    def __init__(self, key: str, params: UsageParams):
        self.key = key
        self.p = params
        self.layout = Layout.of(params)
        self.vec = np.zeros(self.layout.size)
        self.pieces: list[np.ndarray] = []
        self.n_buf = 0
        self.h: int | None = None
        self.dt: float | None = None
        self.coef: np.ndarray | None = None
        self.open_event: list[float] | None = None  # [peak x, peak y, speed at peak x]
        self.events: list[tuple[float, float, float]] = []
        self.t_last = -np.inf

    # ---------------------------------------------------------------- input
    def feed(self, block: np.ndarray) -> None:
        if block.shape[1] == 0:
            return
        self.pieces.append(block)
        self.n_buf += block.shape[1]
        if self.h is None and self.n_buf >= 4096:
            self._start()
        if self.h is not None:
            need = self.p.chunk + 2 * self.h
            while self.n_buf >= need:
                buf = self._take()
                self._block(buf[:, :need])
                rest = buf[:, self.p.chunk :]
                self.pieces, self.n_buf = [rest], rest.shape[1]

    def finish(self) -> TripSummary:
        if self.h is None:
            if self.n_buf < 8:
                raise TripError(f"only {self.n_buf} samples")
            self._start()
        h = self.h
        buf = self._take()
        pad = np.full((4, h), np.nan)
        buf = np.concatenate([buf, pad], axis=1)
        if buf.shape[1] > 2 * h:
            self._block(buf, final=True)
        self._close_event()
        ev = np.array(self.events, dtype=float).reshape(-1, 3)
        return TripSummary(self.key, self.vec, ev, self.dt)

    def _take(self) -> np.ndarray:
        buf = self.pieces[0] if len(self.pieces) == 1 else np.concatenate(self.pieces, axis=1)
        self.pieces = [buf]
        return buf

    def _start(self) -> None:
        """Nominal sample interval from the trip's first samples, then the SG window."""
        buf = self._take()
        t = buf[0, :4096]
        dt = np.diff(t)
        dt = dt[np.isfinite(dt) & (dt > 0)]
        if dt.size == 0:
            raise TripError("no increasing time stamps at the start of the trip")
        self.dt = float(np.median(dt))
        n = window_samples(self.p.sg_window, self.dt)
        self.h = n // 2
        self.coef = derivative_coefficients(n, self.p.sg_order)
        pad = np.full((4, self.h), np.nan)
        self.pieces = [np.concatenate([pad, buf], axis=1)]
        self.n_buf = self.pieces[0].shape[1]

    # ---------------------------------------------------------------- one block
    def _block(self, X: np.ndarray, final: bool = False) -> None:
        """Statistics of the centre samples ``X[:, h:-h]`` (the edges are context only)."""
        p, L, h, dt = self.p, self.layout, self.h, self.dt
        t, v, d, a = X
        n = X.shape[1] - 2 * h
        fin = np.isfinite(X).all(axis=0)
        steps = np.diff(t)
        both = fin[:-1] & fin[1:]
        bad_order = both & ~(steps > 0)
        if bad_order.any():
            j = int(np.argmax(bad_order))
            raise TripError(f"time does not increase at t = {t[j]:.6g} s")
        # a pair of neighbours breaks a derivative window if either is missing or a gap lies between
        broken = ~both | (steps > p.gap_factor * dt)
        cb = np.concatenate(([0], np.cumsum(broken)))
        deriv_ok = (cb[2 * h : 2 * h + n] - cb[:n]) == 0
        c = slice(h, h + n)
        vc, ac, fc = v[c], a[c], fin[c]
        # gaps and NaN runs that start in this block, each counted once (not the end of the trip)
        m = n - 1 if final else n
        self.vec[L["gaps"]] += np.count_nonzero(broken[h - 1 : h - 1 + m] & fin[h - 1 : h - 1 + m])
        self.vec[L["samples"]] += n
        w = np.where(fc, vc, 0.0) * dt  # distance each sample covers [m]
        used = fc & (vc >= p.min_speed)
        wu = np.where(used, w, 0.0)
        abs_a = np.abs(np.where(fc, ac, 0.0))
        self.vec[L.a_hist] += np.bincount(p.lateral_bins.index(abs_a), weights=wu, minlength=L.na)

        x_d = np.where(fin, d, 0.0)
        x_a = np.where(fin, a, 0.0)
        omega = savgol_derivative(x_d, dt, self.coef)
        jerk = savgol_derivative(x_a, dt, self.coef)
        r_ok = used & deriv_ok
        wr = np.where(r_ok, w, 0.0)
        abs_r = np.abs(np.where(r_ok, omega, 0.0))
        self.vec[L.r_hist] += np.bincount(p.steering_bins.index(abs_r), weights=wr, minlength=L.nr)

        v_ = self.vec
        v_[L["a_w"]] += wu.sum()
        v_[L["a_w1"]] += wu @ abs_a
        v_[L["a_w2"]] += wu @ (abs_a * abs_a)
        v_[L["r_w"]] += wr.sum()
        v_[L["r_w1"]] += wr @ abs_r
        v_[L["r_w2"]] += wr @ (abs_r * abs_r)
        v_[L["finite"]] += np.count_nonzero(fc)
        v_[L["used"]] += np.count_nonzero(used)
        v_[L["distance"]] += w.sum()
        v_[L["duration"]] += np.count_nonzero(fc) * dt
        v_[L["distance_used"]] += wu.sum()
        v_[L["duration_used"]] += np.count_nonzero(used) * dt
        if used.any():
            v_[L["a_max"]] = max(v_[L["a_max"]], float(abs_a[used].max()))
        if r_ok.any():
            v_[L["r_max"]] = max(v_[L["r_max"]], float(abs_r[r_ok].max()))
        self._events(abs_r, np.abs(jerk), vc, r_ok)

    def _events(self, x: np.ndarray, y: np.ndarray, v: np.ndarray, ok: np.ndarray) -> None:
        """Steering events: maximal runs with |omega| >= threshold, speed in the event band and a
        valid derivative; each gives (peak |omega|, peak |jerk| over the run, speed at the peak)."""
        lo, hi = self.p.event_speed
        m = ok & (x >= self.p.event_threshold) & (v >= lo) & (v <= hi)
        if not m.any():
            self._close_event()
            return
        edges = np.diff(np.concatenate(([0], m.view(np.int8), [0])))
        starts = np.flatnonzero(edges == 1)
        ends = np.flatnonzero(edges == -1)
        xm = np.where(m, x, 0.0)
        ym = np.where(m, y, 0.0)
        px = np.maximum.reduceat(xm, starts)
        py = np.maximum.reduceat(ym, starts)
        # speed at each run's steering-rate peak
        arg = np.array([s + int(np.argmax(xm[s:e])) for s, e in zip(starts, ends)])
        pv = v[arg]
        runs = [[float(px[k]), float(py[k]), float(pv[k])] for k in range(len(starts))]
        if self.open_event is not None:
            if starts[0] == 0:  # the open event goes on into this block
                first = runs[0]
                prev = self.open_event
                runs[0] = [max(prev[0], first[0]), max(prev[1], first[1]), prev[2] if prev[0] >= first[0] else first[2]]
            else:
                self._close_event()
        self.open_event = None
        if ends[-1] == len(m):  # the last run may go on into the next block
            self.open_event = runs.pop()
        for r in runs:
            self._record(r)

    def _close_event(self) -> None:
        if self.open_event is not None:
            self._record(self.open_event)
            self.open_event = None

    def _record(self, r: list[float]) -> None:
        x, y, _ = r
        L, v_ = self.layout, self.vec
        v_[L["ev_n"]] += 1
        v_[L["ev_x"]] += x
        v_[L["ev_y"]] += y
        v_[L["ev_xx"]] += x * x
        v_[L["ev_xy"]] += x * y
        v_[L["ev_yy"]] += y * y
        self.events.append(tuple(r))
