"""Transient model of the actuator on the bench: motor, drive, strain-wave gear, bar stiffness.

Paper Sec. 2.2.3-2.2.4 and Sec. 3 (Eqs. 20-31, Tables 3-5). Everything is SI; every function takes
numpy arrays, so a batch of parameter sets or inputs is one call.

Public API (stable)
-------------------
Parameters

* ``ActuatorParams(R_total, L, K_t, K_e, p, J, D, n, eta_p, eta_n, tau_b, k_out, V, V_test, I_max)``
  - dataclass of floats or broadcastable arrays; ``ActuatorParams.from_spec(actuator_spec)``,
  ``.from_config(cfg, axle)``, ``.replace(**fields)``, ``.stack([...])``, ``.batch_shape``.
* ``SimulationSpec`` - the spec's ``simulation`` section (scenario settings, defaults).

Scenarios (bench, both bar ends fixed); results carry arrays of the batch shape

* ``simulate_step(params, voltage=None, duration=None, dt=None, record=True)`` -> ``StepResult``:
  ``torque_rate_max`` [N*m/s], ``torque_final`` [N*m], ``current_final``, ``at_current_limit``,
  ``settled``, ``settle_time``, ``torque_static_limit``, ``series``, ``energy``.
* ``simulate_sine(params, frequency, amplitude=None, cycles=None, steps_per_period=None, dt=None,
  bandwidth=None, record=True)`` -> ``SineResult``: ``gain``, ``phase_lag`` [deg], ``series``.
* ``sine_sweep(params, frequencies=None, ...)`` -> ``SweepResult``: ``phase_45deg_frequency`` [Hz].
* ``simulate_hold(params, torque=None, dt=None, duration=None, include_return=True, record=True)``
  -> ``HoldResult``: ``holding_current`` (without, with reduction) [A],
  ``holding_current_ratio``, ``slip_current_ratio``, ``energy`` and ``hold_energy`` [J].
* ``Series`` fields: ``t, supply_voltage, drive_voltage, I_uv, I_vw, I_wu, motor_current,
  supply_current, motor_speed, output_angle, output_torque, electrical_power`` (time last).

Sheet integration

* ``model_checks(cfg, axle, requirements)`` -> ``list[Check]`` (``torque_rate_model``,
  ``torque_model``, ``response_45deg``, ``holding_current_ratio``); ``model_results(params,
  axles, settings)`` -> ``ModelResults``.

Building blocks

* gear (Eqs. 28-31, Table 5 with corrected signs): ``torque_loss``, ``flexspline_torque``,
  ``circular_spline_torque``, ``turning_threshold``, ``push_threshold``,
  ``backdrive_threshold``, ``wave_generator_torque``, ``holds``;
* motor (Eqs. 20-27): ``back_emf``, ``phase_voltage``, ``motor_torque``, ``rotor_acceleration``,
  ``circuit_constants``, ``commutated_currents``, ``commutated_voltages``,
  ``rotor_frame_currents``, ``quadrature_voltage``, ``three_phase_derivatives``,
  ``rotor_frame_system``;
* integrator and drives: ``discretize``, ``integrate``, ``energy``, ``Energy``, ``expm``,
  ``VoltageStep``, ``BenchController``, ``HoldLogic``, ``pid_gains``.

Imports are lazy: ``import asc_sizing.model`` costs nothing until a name is used.
"""

from __future__ import annotations

from asc_sizing._lazy import lazy_exports

_EXPORTS = {
    "ActuatorParams": "params",
    "PARAMETER_DOC": "params",
    "SimulationSpec": "spec",
    "simulate_step": "scenarios",
    "simulate_sine": "scenarios",
    "sine_sweep": "scenarios",
    "simulate_hold": "scenarios",
    "default_step_duration": "scenarios",
    "crossing_frequency": "scenarios",
    "sweep_grid": "scenarios",
    "StepResult": "scenarios",
    "SineResult": "scenarios",
    "SweepResult": "scenarios",
    "HoldResult": "scenarios",
    "Series": "scenarios",
    "model_checks": "checks",
    "config_model_results": "checks",
    "model_results": "checks",
    "ModelResults": "checks",
    "torque_loss": "_gear",
    "flexspline_torque": "_gear",
    "circular_spline_torque": "_gear",
    "turning_threshold": "_gear",
    "push_threshold": "_gear",
    "backdrive_threshold": "_gear",
    "wave_generator_torque": "_gear",
    "holds": "_gear",
    "back_emf": "_motor",
    "phase_voltage": "_motor",
    "motor_torque": "_motor",
    "rotor_acceleration": "_motor",
    "circuit_constants": "_motor",
    "commutated_currents": "_motor",
    "commutated_voltages": "_motor",
    "rotor_frame_currents": "_motor",
    "quadrature_voltage": "_motor",
    "three_phase_derivatives": "_motor",
    "rotor_frame_system": "_motor",
    "discretize": "_integrator",
    "integrate": "_integrator",
    "energy": "_integrator",
    "Energy": "_integrator",
    "expm": "_integrator",
    "VoltageStep": "_control",
    "BenchController": "_control",
    "HoldLogic": "_control",
    "pid_gains": "_control",
}

__all__ = sorted(_EXPORTS)
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS, globals())
