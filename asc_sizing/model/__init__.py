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
* ``step_traces(params, voltage, duration, dt)`` -> ``StepTraces``: :func:`simulate_step`'s torque and
  current only (no energy terms), for callers that run many steps.
* ``simulate_hold(params, torque=None, dt=None, duration=None, include_return=True, record=True)``
  -> ``HoldResult``: ``holding_current`` (without, with reduction) [A],
  ``holding_current_ratio``, ``slip_current_ratio``, ``energy`` and ``hold_energy`` [J].
* ``Series`` fields: ``t, supply_voltage, drive_voltage, I_uv, I_vw, I_wu, motor_current,
  supply_current, motor_speed, output_angle, output_torque, electrical_power`` (time last).

Figures for the requirement sheet (the sheet layer judges them)

* ``model_results(params, axles, settings)`` -> ``ModelResults``; ``config_model_results(cfg)``
  runs both axles of a spec in one batch; ``step_figures(params, settings)`` -> ``StepFigures``,
  the voltage steps alone for N parameter sets (each distinct set run once).

Building blocks

* gear (Eqs. 28-31, Table 5 with corrected signs; defined in :mod:`asc_sizing.gear`):
  ``torque_loss``, ``flexspline_torque``, ``circular_spline_torque``, ``turning_threshold``, ``push_threshold``,
  ``backdrive_threshold``, ``wave_generator_torque``, ``holds``;
* motor (Eqs. 20-27): ``back_emf``, ``phase_voltage``, ``motor_torque``, ``rotor_acceleration``,
  ``circuit_constants``, ``commutated_currents``, ``commutated_voltages``,
  ``rotor_frame_currents``, ``quadrature_voltage``, ``three_phase_derivatives``,
  ``rotor_frame_system``;
* integrator and drives: ``discretize``, ``integrate``, ``energy``, ``Energy``, ``expm``, ``gramian``,
  ``VoltageStep``, ``BenchController``, ``HoldLogic``, ``pid_gains``.

Imports are lazy: ``import asc_sizing.model`` costs nothing until a name is used (the names are
declared under ``TYPE_CHECKING`` below, see :mod:`asc_sizing._lazy`).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from asc_sizing._lazy import lazy_exports

if TYPE_CHECKING:
    from asc_sizing.gear import backdrive_threshold as backdrive_threshold
    from asc_sizing.gear import circular_spline_torque as circular_spline_torque
    from asc_sizing.gear import flexspline_torque as flexspline_torque
    from asc_sizing.gear import holds as holds
    from asc_sizing.gear import push_threshold as push_threshold
    from asc_sizing.gear import torque_loss as torque_loss
    from asc_sizing.gear import turning_threshold as turning_threshold
    from asc_sizing.gear import wave_generator_torque as wave_generator_torque
    from asc_sizing.model._control import BenchController as BenchController
    from asc_sizing.model._control import HoldLogic as HoldLogic
    from asc_sizing.model._control import VoltageStep as VoltageStep
    from asc_sizing.model._control import pid_gains as pid_gains
    from asc_sizing.model._integrator import Energy as Energy
    from asc_sizing.model._integrator import discretize as discretize
    from asc_sizing.model._integrator import energy as energy
    from asc_sizing.model._integrator import expm as expm
    from asc_sizing.model._integrator import gramian as gramian
    from asc_sizing.model._integrator import integrate as integrate
    from asc_sizing.model._motor import back_emf as back_emf
    from asc_sizing.model._motor import circuit_constants as circuit_constants
    from asc_sizing.model._motor import commutated_currents as commutated_currents
    from asc_sizing.model._motor import commutated_voltages as commutated_voltages
    from asc_sizing.model._motor import motor_torque as motor_torque
    from asc_sizing.model._motor import phase_voltage as phase_voltage
    from asc_sizing.model._motor import quadrature_voltage as quadrature_voltage
    from asc_sizing.model._motor import rotor_acceleration as rotor_acceleration
    from asc_sizing.model._motor import rotor_frame_currents as rotor_frame_currents
    from asc_sizing.model._motor import rotor_frame_system as rotor_frame_system
    from asc_sizing.model._motor import three_phase_derivatives as three_phase_derivatives
    from asc_sizing.model.batch import ModelResults as ModelResults
    from asc_sizing.model.batch import StepFigures as StepFigures
    from asc_sizing.model.batch import config_model_results as config_model_results
    from asc_sizing.model.batch import model_results as model_results
    from asc_sizing.model.batch import step_figures as step_figures
    from asc_sizing.model.params import PARAMETER_DOC as PARAMETER_DOC
    from asc_sizing.model.params import ActuatorParams as ActuatorParams
    from asc_sizing.model.scenarios import HoldResult as HoldResult
    from asc_sizing.model.scenarios import Series as Series
    from asc_sizing.model.scenarios import SineResult as SineResult
    from asc_sizing.model.scenarios import StepResult as StepResult
    from asc_sizing.model.scenarios import StepTraces as StepTraces
    from asc_sizing.model.scenarios import SweepResult as SweepResult
    from asc_sizing.model.scenarios import crossing_frequency as crossing_frequency
    from asc_sizing.model.scenarios import default_step_duration as default_step_duration
    from asc_sizing.model.scenarios import simulate_hold as simulate_hold
    from asc_sizing.model.scenarios import simulate_sine as simulate_sine
    from asc_sizing.model.scenarios import simulate_step as simulate_step
    from asc_sizing.model.scenarios import sine_sweep as sine_sweep
    from asc_sizing.model.scenarios import step_traces as step_traces
    from asc_sizing.model.scenarios import sweep_grid as sweep_grid
    from asc_sizing.schema.simulation import SimulationSpec as SimulationSpec

__all__ = [
    "ActuatorParams",
    "BenchController",
    "Energy",
    "HoldLogic",
    "HoldResult",
    "ModelResults",
    "PARAMETER_DOC",
    "Series",
    "SimulationSpec",
    "SineResult",
    "StepTraces",
    "StepFigures",
    "StepResult",
    "SweepResult",
    "VoltageStep",
    "back_emf",
    "backdrive_threshold",
    "circuit_constants",
    "circular_spline_torque",
    "commutated_currents",
    "commutated_voltages",
    "config_model_results",
    "crossing_frequency",
    "default_step_duration",
    "discretize",
    "energy",
    "expm",
    "flexspline_torque",
    "gramian",
    "holds",
    "integrate",
    "model_results",
    "motor_torque",
    "phase_voltage",
    "pid_gains",
    "push_threshold",
    "quadrature_voltage",
    "rotor_acceleration",
    "rotor_frame_currents",
    "rotor_frame_system",
    "simulate_hold",
    "simulate_sine",
    "simulate_step",
    "sine_sweep",
    "step_traces",
    "step_figures",
    "sweep_grid",
    "three_phase_derivatives",
    "torque_loss",
    "turning_threshold",
    "wave_generator_torque",
]
__getattr__, __dir__ = lazy_exports(__name__, __file__, globals())
