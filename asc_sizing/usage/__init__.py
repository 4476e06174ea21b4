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

from typing import TYPE_CHECKING

from asc_sizing._lazy import lazy_exports

if TYPE_CHECKING:
    from asc_sizing.usage.params import UsageParams as UsageParams
    from asc_sizing.usage.run import run as run
    from asc_sizing.usage.run import summarise_partition as summarise_partition
    from asc_sizing.usage.run import summarise_trip as summarise_trip
    from asc_sizing.usage.sg import derivative_coefficients as derivative_coefficients
    from asc_sizing.usage.sg import savgol_derivative as savgol_derivative
    from asc_sizing.usage.sources import TripSource as TripSource
    from asc_sizing.usage.sources import discover as discover
    from asc_sizing.usage.sources import iter_blocks as iter_blocks
    from asc_sizing.usage.stats import UsageResult as UsageResult
    from asc_sizing.usage.stats import histogram_quantiles as histogram_quantiles
    from asc_sizing.usage.stats import merge as merge
    from asc_sizing.usage.synth import load_plan as load_plan
    from asc_sizing.usage.synth import plan_fleet as plan_fleet
    from asc_sizing.usage.synth import trip_signals as trip_signals
    from asc_sizing.usage.synth import write_fleet as write_fleet
    from asc_sizing.usage.trip import TripSummary as TripSummary

__all__ = [
    "TripSource",
    "TripSummary",
    "UsageParams",
    "UsageResult",
    "derivative_coefficients",
    "discover",
    "histogram_quantiles",
    "iter_blocks",
    "load_plan",
    "merge",
    "plan_fleet",
    "run",
    "savgol_derivative",
    "summarise_partition",
    "summarise_trip",
    "trip_signals",
    "write_fleet",
]
__getattr__, __dir__ = lazy_exports(__name__, __file__, globals())
