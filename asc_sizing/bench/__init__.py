"""Bench data against the requirement sheet: readers, extraction, identification, verdict, gate.

Paper Sec. 2.2.4 (Table 4, Figs. 14-16) and Sec. 3.3; file formats in docs/bench-data.md, the CI
gate in docs/ci.md. Everything is SI.

Public API
----------
Reading

* ``read_bench(path, defaults=None)`` -> ``list[Measurement]`` (a Table 4 style summary) or
  ``Trace`` (a recorded test); ``read_summary``, ``read_trace`` for one kind;
  ``load_bench(paths, defaults=None)`` -> ``BenchData`` (files, directories, patterns; every
  trace analysed). Bad input raises :class:`asc_sizing.spec.loader.InputError`.

Extraction (numpy arrays, any sample spacing), each returning ``Extracted(value, se, ok, reason,
info)``

* ``torque_rate_max(t, torque, voltage=None)``, ``torque_at_current_limit(t, torque, current=None,
  current_limit=None, voltage=None)``, ``fit_stiffness(angle, torque)``,
  ``sine_response(t, u, y, frequency=None)``; ``frequency_at_phase_lag(f, lag, 45)``;
  helpers ``noise_sigma``, ``step_index``, ``baseline``, ``local_slope``.

Identification

* ``fit_gear_loss(current, torque, n, K_t, eta_p=None)`` (Eq. 28, quasi-static),
  ``fit_gear_loss_model(params, records)`` (transient model), ``gear_loss_for_torque(params,
  torque, current, voltage)``, ``fit_motor_electrical(voltage, current, omega, di_dt, L)``; each
  ``fit_*`` returns ``Fit(values, se, fixed, rms, ...)``.

Verdict and gate

* ``run_check(cfg, path, raw, bench, strict=False, model=True)`` -> ``CheckReport``;
  ``evaluate(sheet, cfg, measurements)``, ``judge(requirement, measurement, condition)``;
* ``run_diff(base, new, bench=None, strict=False)`` -> ``DiffReport`` (``REV:path`` through git).

Imports are lazy: ``import asc_sizing.bench`` loads nothing heavy until a name is used.
"""

from __future__ import annotations

from asc_sizing._lazy import lazy_exports

_EXPORTS = {
    "read_bench": "readers",
    "read_summary": "readers",
    "read_trace": "readers",
    "Measurement": "types",
    "Trace": "types",
    "load_bench": "check",
    "run_check": "check",
    "BenchData": "check",
    "Extracted": "extract",
    "torque_rate_max": "extract",
    "torque_at_current_limit": "extract",
    "fit_stiffness": "extract",
    "sine_response": "extract",
    "frequency_at_phase_lag": "extract",
    "noise_sigma": "extract",
    "step_index": "extract",
    "baseline": "extract",
    "local_slope": "extract",
    "Fit": "identify",
    "StepRecord": "identify",
    "fit_gear_loss": "identify",
    "fit_gear_loss_model": "identify",
    "gear_loss_for_torque": "identify",
    "fit_motor_electrical": "identify",
    "CheckReport": "verdict",
    "RequirementCheck": "verdict",
    "evaluate": "verdict",
    "judge": "verdict",
    "DiffReport": "diff",
    "run_diff": "diff",
}

__all__ = sorted(_EXPORTS)
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS, globals())
