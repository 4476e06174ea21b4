"""The design space over one or two spec paths (``asc explore``): every required check of both
axles at every point, in one batch (:func:`asc_sizing.checks.batch.evaluate`).

Points are a grid (``points`` per path, ends included) or, with ``sample="sobol"``, ``points``
(one path) or ``points**2`` (two paths) points of a scrambled Sobol sequence (seeded). The
feasible region is where every required check passes; a point the schema rejects (a target
order broken, say) counts as failing, with the reason. For a grid, the boundary is tabulated:
for each value of the first path, the runs of the second path's grid values that pass.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from asc_sizing.checks.batch import evaluate
from asc_sizing.checks.terms import BatchResult
from asc_sizing.schema.paths import FieldRef, PathError, get_value, parse_range


@dataclass(frozen=True)
class Axis:
    """One varied spec path: its field, range [SI] and the spec's value."""

    ref: FieldRef
    lo: float
    hi: float
    current: float

    @property
    def path(self) -> str:
        return self.ref.path


def parse_vary(cfg, text: str) -> Axis:
    """``PATH=LO:HI`` (quantities or bare SI numbers, :func:`~asc_sizing.schema.paths.parse_range`)
    as an :class:`Axis`."""
    ref, lo, hi = parse_range(cfg, text)
    return Axis(ref, lo, hi, get_value(cfg, ref.path))


@dataclass(frozen=True)
class ExploreResult:
    axes: tuple[Axis, ...]
    sample: str  # "grid" or "sobol"
    seed: int
    points: np.ndarray  # (N, len(axes)) SI
    grid: tuple[np.ndarray, ...] | None  # the grid values of each axis (grid sampling)
    batch: BatchResult
    spec_batch: BatchResult  # the spec's own point
    config_path: str = ""
    config_sha256: str = ""

    @property
    def feasible(self) -> np.ndarray:
        return np.asarray(self.batch.passed, bool)

    def failed(self, j: int) -> list[str]:
        """The failing checks of point ``j`` (``["invalid: <reason>"]`` for a point the schema rejects)."""
        if self.batch.invalid is not None and self.batch.invalid[j] is not None:
            return [f"invalid: {self.batch.invalid[j]}"]
        return [f"{c.axle}.{c.id}" for c in self.batch.checks if not bool(c.passed[j])]

    def boundary(self) -> list[dict]:
        """Grid only: for each value of the first axis, the passing runs of the second (two
        paths), or the passing runs of the one axis, as ``[lo, hi]`` grid values."""
        if self.grid is None:
            return []
        ok = self.feasible
        if len(self.axes) == 1:
            return [{"runs": _runs(self.grid[0], ok)}]
        g0, g1 = self.grid
        ok2 = ok.reshape(g0.size, g1.size)
        return [{"at": float(x), "runs": _runs(g1, ok2[i])} for i, x in enumerate(g0)]


def _runs(x: np.ndarray, ok: np.ndarray) -> list[list[float]]:
    out, start = [], None
    for i, good in enumerate(ok):
        if good and start is None:
            start = i
        if start is not None and (not good or i == ok.size - 1):
            end = i if good else i - 1
            out.append([float(x[start]), float(x[end])])
            start = None
    return out


def run(
    cfg,
    axes: list[Axis],
    points: int = 41,
    sample: str = "grid",
    seed: int = 0,
    config_path: str = "",
    config_sha256: str = "",
) -> ExploreResult:
    """Evaluate the design space of ``axes`` (one or two) around ``cfg``."""
    if not 1 <= len(axes) <= 2:
        raise PathError("asc explore takes one or two --vary options")
    if len({a.path for a in axes}) != len(axes):
        raise PathError("the two --vary options name the same path")
    if points < 2:
        raise PathError("--points must be at least 2")
    grid = None
    if sample == "grid":
        grid = tuple(np.linspace(a.lo, a.hi, points) for a in axes)
        mesh = np.meshgrid(*grid, indexing="ij")
        X = np.stack([m.ravel() for m in mesh], axis=1)
    elif sample == "sobol":
        import warnings

        from scipy.stats import qmc  # the design extra

        n = points ** len(axes)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)
            u = qmc.Sobol(d=len(axes), scramble=True, rng=np.random.default_rng(seed)).random(n)
        lo = np.array([a.lo for a in axes])
        hi = np.array([a.hi for a in axes])
        X = lo + u * (hi - lo)
    else:
        raise PathError(f"--sample takes grid or sobol, got {sample!r}")
    for i, a in enumerate(axes):
        if a.ref.integer:
            X[:, i] = np.round(X[:, i])
    # the spec's own point rides along as the last row
    var = {a.path: np.append(X[:, i], a.current) for i, a in enumerate(axes)}
    both = evaluate(cfg, var, n=X.shape[0] + 1, invalid="mark")
    n = X.shape[0]
    return ExploreResult(
        tuple(axes),
        sample,
        seed,
        X,
        grid,
        both.take(slice(0, n)),
        both.take(slice(n, n + 1)),
        config_path,
        config_sha256,
    )
