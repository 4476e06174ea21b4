# Reference vehicle and front actuator of the design paper (Tables 1-3), with the vehicle in the
# loop (drive section): asc size adds the roll_target and mean_power checks (asc drive, docs/drive.md).
# Every physical value takes a unit; a bare number is read in the field's SI unit.
# Standard gravity is written g0 (or gn): in unit notation `g` is the gram.
#
# Rear-axle values the paper does not give are marked ASSUMED; they make the rear sheet an
# illustration of the method, not a reproduction.

vehicle:
  sprung_mass: 1762 kg          # W_s (Table 1)
  roll_arm: 0.452 m             # h_s: roll axis to centre of gravity
  wheelbase: 2.85 m             # l
  l_f: 1.304 m                  # centre of gravity to front axle
  l_r: 1.546 m                  # centre of gravity to rear axle
  # roll_stiffness_ratio: 0.52  # alpha; omitted = K_phi_f / (K_phi_f + K_phi_r) = 0.5218
  front:
    track: 1.536 m              # d_f (front tread)
    roll_centre_height: 0.084 m # h_f
    roll_stiffness: 48380 N*m/rad     # K_phi_f
    coil_roll_rate: 10440 N*m/rad     # k_c_phi_f, single wheel (Eq. 2)
    torsion_roll_rate: 14760 N*m/rad  # k_t_phi_f, single wheel (Eq. 2)
    transmission_ratio: 0.301         # gamma_f (Eq. 12)
  rear:
    track: 1.546 m              # d_r
    roll_centre_height: 0.09035 m     # h_r
    roll_stiffness: 44330 N*m/rad     # K_phi_r
    coil_roll_rate: 9566 N*m/rad      # ASSUMED: front value scaled by K_phi_r / K_phi_f
    torsion_roll_rate: 13524 N*m/rad  # ASSUMED: front value scaled by K_phi_r / K_phi_f
    transmission_ratio: 0.195         # gamma_r (Eq. 13)

targets:
  roll_angle: 1 deg                   # phi_t: target roll angle (Fig. 4) ...
  roll_angle_at: 5 m/s^2              # ... at this lateral acceleration
  blend_start: 5.0 m/s^2              # linear target curve ends here (Sec. 2.1.2 b)
  control_range_end: 5.5 m/s^2        # control range (Sec. 2.1.2 b)
  blend: hold                         # active moment held from blend_start on (torque peaks at 5 m/s^2)
  limit_lateral_acceleration: 10 m/s^2  # vehicle limit for the holding check (Eq. 19)
  beta_range: [0.5, 0.7]              # beta: front share of the load transfer (Eqs. 8-9)
  beta_table: [0.52, 0.6, 0.7]        # curves of Fig. 7 / Fig. 8
  normal_use_lateral_acceleration: 0.5 g0   # Sec. 2.1.4 b
  design_steering_rate: 150 deg/s     # about 2 sigma of real-world steering rates (Fig. 9)
  jerk_relation:                      # Fig. 10: 150 deg/s of steering gives 1.4 g/s of jerk
    steering_rate: 150 deg/s
    jerk: 1.4 g0/s

actuators:
  front:
    gear:                             # strain-wave gear (Sec. 2.1.3, Table 5)
      ratio: 200                      # n
      eta_p: 0.73                     # forward efficiency
      eta_n: 0.51                     # reverse efficiency
      loss_constant: 0 N*m            # tau_b: not given by the paper
    motor:                            # brushless DC motor (Table 3)
      resistance: 0.204 ohm           # R
      inertia: 0.000196 kg*m^2        # J
      torque_constant: 0.15 N*m/A     # K_t (K_e defaults to K_t)
      pole_pairs: 4                   # p (12 slots / 8 poles)
      cogging_torque: 0.1 N*m
      inductance: 0.1 mH              # ASSUMED: the paper gives no inductance
    circuit:
      external_resistance: 0.095 ohm  # Table 3
      supply_voltage: 17.5 V          # Table 3
      current_limit: 40 A             # torque condition of Table 2
      test_voltage: 17 V              # torque-rate condition of Table 2
    packaging:                        # Table 2
      max_diameter: 103 mm
      max_length: 290 mm
    stiffness:
      total: 49 N*m/deg               # Table 2
      tolerance: 4.9 N*m/deg          # ASSUMED: the paper gives no tolerance (10 %)
    motor_design:                     # slot/pole study, Sec. 2.2.2 (asc motor); the paper gives none of these
      stack_length: 40 mm             # ASSUMED: no motor length in the paper (main body max. 290 mm)
      airgap: 0.5 mm                  # ASSUMED
      airgap_flux_density: 0.9 T      # ASSUMED: fundamental amplitude at the bore; sets the magnet thickness
      electric_loading: 40 kA/m       # ASSUMED: RMS at the current limit (short-time peak)
      current_density: 15 A/mm^2      # ASSUMED: RMS at the current limit (short-time peak)
      fill_factor: 0.55               # ASSUMED: copper / winding window
      slot_liner: 0.3 mm              # ASSUMED
      coil_separation: 1.0 mm         # ASSUMED: nozzle clearance between the two coils of a slot
      slot_opening: 2.0 mm            # ASSUMED
      tooth_tip_height: 1.0 mm        # ASSUMED
      tooth_flux_density: 1.7 T       # ASSUMED
      stator_yoke_flux_density: 1.5 T # ASSUMED
      rotor_yoke_flux_density: 1.5 T  # ASSUMED: the hollow shaft is the rotor yoke
      magnet_remanence: 1.2 T         # ASSUMED: sintered NdFeB at operating temperature
      magnet_recoil_permeability: 1.05
      magnet_arc_ratio: 0.75          # ASSUMED: arc / pole pitch used by the sizing
      magnet_arc_range: [0.5, 0.95]   # arcs searched by the cogging study
      stated_magnet_arc: 32.25 deg    # Sec. 2.2.2 b: the paper's magnet arc, for comparison
      magnet_density: 7500 kg/m^3
      iron_density: 7850 kg/m^3
      hollow_shaft_bore: 25 mm        # ASSUMED: the paper says hollow motor (Sec. 2.2.1), gives no bore
      hollow_shaft_min_wall: 2 mm     # ASSUMED
      housing_wall: 3 mm              # ASSUMED: radial, around the stator core
      design_speed: 1000 rpm          # between 952 rpm (torque-rate need) and 1114 rpm (no-load at 17.5 V)
      candidate_poles: [4, 6, 8, 10, 12, 14, 16]   # N_s = 1.5 x poles: 6/4, 9/6, ..., 24/16
    overrides:
      torque:
        value: 585 N*m
        reason: "Table 2 of the paper sets min. 585 N*m at 40 A (Sec. 2.1.4 a quotes 585 N*m for beta = 0.7 at 5 m/s^2); the printed Eqs. (1)-(15) give more, see docs/paper-reproduction.md"
      torque_rate:
        value: 1400 N*m/s
        reason: "Table 2 of the paper sets min. 1400 N*m/s at 17 V (Sec. 2.1.4 b: 501 N*m x 1.4 g/s / 0.5 g); the printed equations give 638 N*m at 0.5 g, see docs/paper-reproduction.md"
  rear:
    # ASSUMED: the paper specifies the front actuator only; the rear uses the same motor and
    # circuit with a lower gear ratio.
    gear:
      ratio: 160                      # ASSUMED: lower than the front's 200; with 200 the softer rear bar
                                      # gives 581 N*m/s at 17 V in the transient model, below the
                                      # rear requirement of 703 N*m/s (torque_rate_model check)
      eta_p: 0.73
      eta_n: 0.51
      loss_constant: 0 N*m
    motor:
      resistance: 0.204 ohm
      inertia: 0.000196 kg*m^2
      torque_constant: 0.15 N*m/A
      pole_pairs: 4
      cogging_torque: 0.1 N*m
      inductance: 0.1 mH
    circuit:
      external_resistance: 0.095 ohm
      supply_voltage: 17.5 V
      current_limit: 40 A
      test_voltage: 17 V
    packaging:
      max_diameter: 103 mm
      max_length: 290 mm
    stiffness:
      total: 18 N*m/deg               # ASSUMED: 2 k_t_phi_r gamma_r^2 rounded
      tolerance: 1.8 N*m/deg          # ASSUMED (10 %)

simulation:                           # transient model scenarios (asc simulate, model checks of asc size)
  step_dt: 2 ms                       # voltage step: integration step (convergence study, docs/simulate.md)
  # step_duration: 1.5 s              # omitted: 1.3 x the stall time estimated from the torque-speed line
  controller_bandwidth: 5 Hz          # ASSUMED: PID angle-controller poles at -2*pi*5 Hz (the paper gives no controller)
  sine_amplitude: 130 N*m             # Fig. 16: +/-130 N*m torque command
  sine_steps_per_period: 400
  sine_cycles: 3                      # the last period is measured
  sine_frequency_min: 0.5 Hz
  sine_frequency_max: 8 Hz
  sine_sweep_points: 12
  hold_torque: 500 N*m                # Sec. 2.1.4 b: 501 N*m at normal use
  hold_move_time: 0.8 s
  hold_time: 1.0 s
  hold_return_time: 0.8 s
  hold_rest_time: 0.2 s
  hold_dt: 1 ms
  hold_dead_band: 0.1 deg             # ASSUMED: dead band of the target output angle (Sec. 4.2)
  hold_reduction_rate: 50 A/s         # ASSUMED: current reduction rate (Sec. 3.5)
  hold_slip: 0.01 deg                 # ASSUMED: slip that ends the reduction
  hold_margin: 0.05                   # ASSUMED: current added once the bar slips

drive:                                # vehicle in the loop (asc drive, docs/drive.md); every value ASSUMED
  # roll_inertia_cg: the sprung mass about its own centre of gravity; default (ASSUMED)
  # W_s*(0.36*track)^2 = 542 kg*m^2, 902 kg*m^2 about the roll axis
  roll_damping: 5000 N*m*s/rad
  steering_ratio: 15
  control_dt: 1 ms
  hydraulic_baseline_power: 190 W     # Sec. 4.2: oil-circulation loss of an equivalent hydraulic system
  manoeuvres:
    lane_change_speed: 60 km/h        # Fig. 22
    ramp_rate: 0.1 m/s^3              # ISO 4138 quasi-static ramp
  roads:
    distance: 20 km
    seed: 1
  checks:
    roll_target_tolerance: 0.1 deg
    mean_power_limit: 20 W
