"""Tolerance analysis of a spec: worst-case corners, quasi-random Monte Carlo, Sobol indices and
a tornado table, all through the batched checks (:func:`asc_sizing.checks.batch.evaluate`).

Every toleranced value (the spec's ``tolerances`` section, :func:`~asc_sizing.schema.paths.
resolve_tolerances`) is an independent random variable around its spec value. One batch holds

1. the worst-case corners: every combination of the values' bounds (nominal -/+ 3 sd for a
   normal tolerance, -/+ the half-width otherwise), up to :data:`MAX_CORNER_PARAMETERS` values;
2. the tornado: one value at a time at its lower and at its upper bound;
3. the Monte Carlo sample: ``samples`` points of a scrambled Sobol sequence (``scipy.stats.qmc``,
   seeded) mapped through each distribution's inverse CDF;
4. the Saltelli design of the Sobol indices: matrices A and B (the two halves of a
   ``2d``-dimensional scrambled Sobol sequence) and the ``d`` matrices ``AB_i`` (A with column
   ``i`` from B), ``sobol_base * (d + 2)`` points; the first- and total-order indices of each
   check's margin are the Saltelli (2010) estimators (those of ``scipy.stats.sobol_indices``),
   with 95 % percentile intervals from a seeded bootstrap over the design's rows; estimates and
   intervals are clipped to [0, 1], where the indices lie (sampling error of the estimators can
   take them a little outside), and an index that was clipped says so.

The pass probability of a check is the passing fraction of the Monte Carlo sample with a 95 %
Clopper-Pearson interval (``scipy.stats.binomtest(...).proportion_ci(method="exact")``).
scipy is imported here only (the ``design`` extra).
"""

from __future__ import annotations

import itertools
import math
import warnings
from dataclasses import dataclass

import numpy as np

from asc_sizing.checks.batch import REQUIRED, evaluate
from asc_sizing.schema.paths import PathError, Toleranced, field_ref, resolve_tolerances

MAX_CORNER_PARAMETERS = 12  # 2^12 = 4096 corners at most
CONFIDENCE = 0.95


def distribution(t: Toleranced):
    """The frozen ``scipy.stats`` distribution of a toleranced value (SI)."""
    from scipy import stats

    if t.distribution == "normal":
        return stats.norm(loc=t.nominal, scale=t.scale)
    if t.distribution == "uniform":
        return stats.uniform(loc=t.nominal - t.scale, scale=2 * t.scale)
    return stats.triang(c=0.5, loc=t.nominal - t.scale, scale=2 * t.scale)


def clopper_pearson(k: int, n: int, confidence: float = CONFIDENCE) -> tuple[float, float]:
    """Exact (Clopper-Pearson) interval of a binomial proportion ``k/n``."""
    from scipy import stats

    ci = stats.binomtest(int(k), int(n)).proportion_ci(confidence_level=confidence, method="exact")
    return float(ci.low), float(ci.high)


def default_sobol_base(samples: int, d: int) -> int:
    """Largest power of two ``n`` with ``n (d + 2) <= samples`` (at least 16): the Sobol design
    costs about as many model runs as the Monte Carlo sample."""
    return max(16, 2 ** int(math.floor(math.log2(max(samples / (d + 2), 1.0)))))


def batch_points(d: int, samples: int, sobol_base: int | None = None) -> int:
    """Design points of the one batch of :func:`run` for ``d`` toleranced values: the corners,
    the tornado, the Monte Carlo sample and the Saltelli design of the Sobol indices."""
    n_sob = sobol_base if sobol_base is not None else default_sobol_base(samples, d)
    corners = 2**d if d <= MAX_CORNER_PARAMETERS else 0
    return corners + 2 * d + samples + n_sob * (d + 2)


@dataclass(frozen=True)
class ToleranceResult:
    parameters: tuple[Toleranced, ...]
    samples: int
    seed: int
    sobol_base: int
    corners: np.ndarray | None  # (C, d) corner values, None above MAX_CORNER_PARAMETERS
    checks: tuple[dict, ...]  # one dict per check (JSON-ready)
    sheet_pass_probability: float
    sheet_ci95: tuple[float, float]
    worst_case_pass: bool | None  # every check passes at every corner
    values: dict  # (axle, check id) -> computed value of each Monte Carlo sample (not in JSON)
    limits: dict  # (axle, check id) -> the limit of each Monte Carlo sample (not in JSON)
    config_path: str = ""
    config_sha256: str = ""


def _percentiles(x: np.ndarray) -> dict:
    x = x[np.isfinite(x)]
    if x.size == 0:
        return {"p5": None, "p50": None, "p95": None}
    p5, p50, p95 = np.percentile(x, [5, 50, 95])
    return {"p5": float(p5), "p50": float(p50), "p95": float(p95)}


SOBOL_BOOTSTRAP = 200  # bootstrap resamples of the Saltelli design for the intervals of the indices


def saltelli_indices(f_A: np.ndarray, f_B: np.ndarray, f_AB: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """First- and total-order Sobol indices by the Saltelli (2010) estimators (as
    ``scipy.stats.sobol_indices`` computes them), over the last axis. Give the outputs less the
    mean of ``f_A`` and ``f_B`` (the first-order estimator's variance grows with the mean;
    Sobol' and Levitan 1999).

    Parameters
    ----------
    f_A, f_B : numpy.ndarray
        The output at the rows of matrices A and B, shape ``(..., s, n)`` [unit of the output]
    f_AB : numpy.ndarray
        The output at A with column ``i`` from B, shape ``(..., d, s, n)``

    Returns
    -------
    (first, total) : numpy.ndarray
        Shape ``(..., d, s)`` [-]; unclipped (sampling error can take them outside [0, 1]).
    """
    var = np.var(np.concatenate([f_A, f_B], axis=-1), axis=-1)  # (..., s)
    first = np.mean(f_B[..., None, :, :] * (f_AB - f_A[..., None, :, :]), axis=-1) / var[..., None, :]
    total = 0.5 * np.mean((f_A[..., None, :, :] - f_AB) ** 2, axis=-1) / var[..., None, :]
    return first, total


def _sobol(params, f_A, f_B, f_AB, n, seed: int, resamples: int = SOBOL_BOOTSTRAP):
    """First- and total-order indices per parameter of each output row with their 95 % bootstrap
    (percentile) intervals over the rows of the design, clipped to [0, 1] (None where the output
    does not vary). ``f_A``, ``f_B``: (s, n); ``f_AB``: (d, s, n)."""
    out = []
    var = np.var(np.concatenate([f_A, f_B], axis=1), axis=1)
    ok = var > 1e-24 * (1.0 + np.mean(np.abs(f_A), axis=1) ** 2)
    if ok.any():
        mean = np.mean(np.concatenate([f_A[ok], f_B[ok]], axis=1), axis=1, keepdims=True)
        a, b, ab = f_A[ok] - mean, f_B[ok] - mean, f_AB[:, ok] - mean
        first, total = saltelli_indices(a, b, ab)  # (d, s)
        rng = np.random.default_rng([seed, 2])
        lo_f, hi_f, lo_t, hi_t = (np.empty_like(first) for _ in range(4))
        for j in range(a.shape[0]):  # one output at a time: (resamples, n) draws per output stay small
            idx = rng.integers(0, n, size=(resamples, n))  # the design's rows drawn with replacement
            a_r = a[j][idx][:, None, :]  # (resamples, 1, n)
            b_r = b[j][idx][:, None, :]
            ab_r = np.moveaxis(ab[:, j][:, idx], 1, 0)[:, :, None, :]  # (resamples, d, 1, n)
            bf, bt = saltelli_indices(a_r, b_r, ab_r)  # (resamples, d, 1)
            lo_f[:, j], hi_f[:, j] = np.percentile(bf[:, :, 0], [2.5, 97.5], axis=0)
            lo_t[:, j], hi_t[:, j] = np.percentile(bt[:, :, 0], [2.5, 97.5], axis=0)
    j = 0
    for row_ok in ok:
        if not row_ok:
            out.append(None)
            continue
        entry = {}
        for i, p in enumerate(params):
            raw = (first[i, j], total[i, j], lo_f[i, j], hi_f[i, j], lo_t[i, j], hi_t[i, j])
            f, t, fl, fh, tl, th = (float(np.clip(x, 0.0, 1.0)) for x in raw)
            entry[p.path] = {
                "first": f,
                "total": t,
                "first_ci95": [fl, fh],
                "total_ci95": [tl, th],
                "clipped": bool(raw[0] != f or raw[1] != t),
            }
        out.append(entry)
        j += 1
    return out


def run(
    cfg,
    samples: int = 10_000,
    seed: int = 0,
    sobol_base: int | None = None,
    config_path: str = "",
    config_sha256: str = "",
) -> ToleranceResult:
    """The tolerance analysis of ``cfg`` (which must have a ``tolerances`` section).

    Raises
    ------
    PathError  no tolerances, or a sampled value outside its field's limits
    """
    from scipy.stats import qmc

    params = resolve_tolerances(cfg)
    if not params:
        raise PathError("the spec has no tolerances section (asc tolerance needs one)")
    d = len(params)
    if samples < 1:
        raise PathError("--samples must be at least 1")
    n_sob = sobol_base if sobol_base is not None else default_sobol_base(samples, d)
    if n_sob < 2 or n_sob & (n_sob - 1):
        raise PathError(f"the Sobol base must be a power of two, got {n_sob}")
    dists = [distribution(p) for p in params]
    nominal = np.array([p.nominal for p in params])
    lo = np.array([p.lo for p in params])
    hi = np.array([p.hi for p in params])

    blocks = {}
    corners = None
    if d <= MAX_CORNER_PARAMETERS:
        corners = np.array(list(itertools.product(*zip(lo, hi))))
        blocks["corners"] = corners
    tornado = np.repeat(nominal[None, :], 2 * d, axis=0)
    for i in range(d):
        tornado[2 * i, i], tornado[2 * i + 1, i] = lo[i], hi[i]
    blocks["tornado"] = tornado
    blocks["nominal"] = nominal[None, :]

    def mapped(u):
        return np.column_stack([dist.ppf(u[:, i]) for i, dist in enumerate(dists)])

    with warnings.catch_warnings():  # a sample size that is not a power of two is allowed
        warnings.simplefilter("ignore", UserWarning)
        u = qmc.Sobol(d=d, scramble=True, rng=np.random.default_rng(seed)).random(samples)
    blocks["mc"] = mapped(u)
    ab = qmc.Sobol(d=2 * d, scramble=True, rng=np.random.default_rng([seed, 1])).random(n_sob)
    A, B = mapped(ab[:, :d]), mapped(ab[:, d:])
    AB = np.repeat(A[None, :, :], d, axis=0)
    for i in range(d):
        AB[i, :, i] = B[:, i]
    blocks["A"], blocks["B"], blocks["AB"] = A, B, AB.reshape(d * n_sob, d)

    X = np.concatenate(list(blocks.values()), axis=0)
    for i, p in enumerate(params):
        ref = field_ref(cfg, p.path)
        bad = ~ref.admits(X[:, i])
        if bad.any():
            raise PathError(
                f"tolerances.{p.path}: {int(bad.sum())} sampled value(s) fall outside the field's limits "
                f"({ref.limits_text()}), e.g. {X[np.argmax(bad), i]:.6g} {ref.unit}; narrow the tolerance"
            )
    res = evaluate(cfg, {p.path: X[:, i] for i, p in enumerate(params)}, n=X.shape[0])
    sl, start = {}, 0
    for name, b in blocks.items():
        sl[name] = slice(start, start + b.shape[0])
        start += b.shape[0]

    checks = []
    values, limits = {}, {}
    margins_A, margins_B, margins_AB = [], [], []
    for c in res.checks:
        rel = c.relative_margin
        margins_A.append(rel[sl["A"]])
        margins_B.append(rel[sl["B"]])
        margins_AB.append(rel[sl["AB"]].reshape(d, n_sob))
    sob = _sobol(params, np.array(margins_A), np.array(margins_B), np.stack(margins_AB, axis=1), n_sob, seed)
    mc = sl["mc"]
    for c, s in zip(res.checks, sob):
        k = int(np.asarray(c.passed[mc], bool).sum())
        value = np.asarray(c.value[mc], float)
        limit = np.asarray(c.limit[mc], float)
        values[(c.axle, c.id)] = value
        limits[(c.axle, c.id)] = limit
        margin = np.asarray(c.margin[mc], float)
        entry = {
            "id": c.id,
            "axle": c.axle,
            "unit": c.unit,
            "op": c.op,
            "pass_probability": k / samples,
            "ci95": list(clopper_pearson(k, samples)),
            "percentiles": _percentiles(value),
            "margin_percentiles": _percentiles(margin),
            "margin_nominal": float(c.margin[sl["nominal"]][0]),
            "limit_percentiles": _percentiles(limit),
            "sobol": s,
            "tornado": [
                {
                    "path": p.path,
                    "low": float(c.value[sl["tornado"]][2 * i]),
                    "high": float(c.value[sl["tornado"]][2 * i + 1]),
                    "margin_low": float(c.margin[sl["tornado"]][2 * i]),
                    "margin_high": float(c.margin[sl["tornado"]][2 * i + 1]),
                }
                for i, p in enumerate(params)
            ],
        }
        if corners is not None:
            cm = np.asarray(c.margin[sl["corners"]], float)
            w = int(np.nanargmin(np.where(np.isnan(cm), -np.inf, cm)))
            entry["worst_case"] = {
                "passed": bool(np.all(c.passed[sl["corners"]])),
                "value": float(c.value[sl["corners"]][w]),
                "margin": float(cm[w]),
                "corner": {p.path: float(corners[w, i]) for i, p in enumerate(params)},
            }
        checks.append(entry)
    all_pass = np.asarray(res.passed[mc], bool)
    k_all = int(all_pass.sum())
    worst_ok = None if corners is None else bool(np.all(res.passed[sl["corners"]]))
    return ToleranceResult(
        parameters=params,
        samples=samples,
        seed=seed,
        sobol_base=n_sob,
        corners=corners,
        checks=tuple(_order(checks)),
        sheet_pass_probability=k_all / samples,
        sheet_ci95=clopper_pearson(k_all, samples),
        worst_case_pass=worst_ok,
        values=values,
        limits=limits,
        config_path=config_path,
        config_sha256=config_sha256,
    )


def _order(checks: list[dict]) -> list[dict]:
    rank = {cid: i for i, cid in enumerate(REQUIRED)}
    return sorted(checks, key=lambda e: (e["axle"] != "front", rank[e["id"]]))
