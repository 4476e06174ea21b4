"""Requirements from real-world driving (paper Secs. 2.1.2 b and 2.1.4 b, Figs. 5, 9, 10).

Fleet drive logs (Parquet, CSV) are summarised trip by trip into fixed-bin, distance-weighted
histograms and regression sums that merge exactly, in this process or on Dask; the merged
summaries give the distributions of lateral acceleration and steering rate with bootstrap
intervals over trips, the jerk relation, and a ``targets:`` fragment for the spec.
Methods in docs/usage.md.

Public API
----------
* ``discover(paths)`` -> ``list[TripSource]``; ``iter_blocks(source)``
* ``summarise_trip(source, params)``, ``summarise_partition(sources, params)`` -> ``TripSummary``
* ``run(sources, params, workers=None, scheduler=None)`` -> ``list[TripSummary]``
* ``merge(summaries, params)`` -> ``UsageResult``
* ``UsageParams``; ``savgol_derivative``, ``derivative_coefficients``, ``histogram_quantiles``
* synthetic fleets: ``plan_fleet``, ``write_fleet``, ``trip_signals``, ``load_plan``
"""

from asc_sizing._lazy import lazy_exports

_EXPORTS = {
    "UsageParams": "params",
    "discover": "sources",
    "iter_blocks": "sources",
    "TripSource": "sources",
    "summarise_trip": "run",
    "summarise_partition": "run",
    "run": "run",
    "merge": "stats",
    "histogram_quantiles": "stats",
    "UsageResult": "stats",
    "TripSummary": "trip",
    "savgol_derivative": "sg",
    "derivative_coefficients": "sg",
    "plan_fleet": "synth",
    "write_fleet": "synth",
    "trip_signals": "synth",
    "load_plan": "synth",
}
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS, globals())
