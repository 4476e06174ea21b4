"""Strain-wave gear relations, one home for each: Eq. (16) and Sec. 3.3 (Eqs. 28-31, Table 5).

The sizing engine, the transient model, the motor study and the bench identification all use
these functions; none of them writes a gear relation of its own. Quasi-static forward drive
(motor drives the load, Eq. 30 with Table 5 row 1):

* :func:`active_torque_from_motor` - Eq. (16) without the loss constant, ``eta_p*n*tau_m``;
* :func:`output_torque_from_motor` - with it, ``n*(eta_p*tau_w - tau_b)``;
* :func:`motor_torque_for_output` - its inverse, ``(tau_f/n + tau_b)/eta_p``;
* :func:`loss_constant_from_drive` - solved for the loss constant, ``eta_p*tau_w - tau_f/n``.

Notation as in the paper: ``w`` wave generator (on the motor shaft), ``f`` flexspline (output,
bar No. 1), ``c`` circular spline (housing, bar No. 2); ``omega_wc`` is the speed of the wave
generator relative to the circular spline [rad/s], ``tau_w`` the torque the motor applies to the
wave generator [N*m], ``tau_f`` the torque the flexspline delivers to the output [N*m].

Signs of the loss constant
--------------------------
The power lost in the gear is ``(tau_w - tau_f/n) * omega_wc = delta_tau * omega_wc``; it must be
>= 0 in every quadrant, so ``delta_tau`` must carry the sign of ``omega_wc``. The efficiency
terms of Table 5 do (``(1 - eta_p)*tau_w`` when ``omega_wc*tau_w >= 0``,
``(1 - 1/eta_n)*tau_w`` when ``omega_wc*tau_w < 0``), but the printed ``+/- tau_b`` follows the
power-flow direction (+ forward, - reverse, Eqs. 30-31) and so has the wrong sign in two rows:
for ``omega_wc > 0, tau_w < 0`` and for ``omega_wc < 0, tau_w < 0`` the printed loss turns
negative (the gear would generate power) whenever ``|tau_w|`` is small against ``tau_b``. The
model uses ``tau_b * sign(omega_wc)`` in every row, which keeps rows 1 and 3 as printed and
flips rows 2 and 4. :func:`torque_loss` with ``printed_signs=True`` gives the printed table for
comparison.

Table 5 in one place
--------------------
:func:`drives_load` (which branch), :func:`branch_slopes` (the load on the motor along a branch)
and :func:`branch_torque` / :func:`stuck_band` (the torque that turns the gear against a load)
are the only places the branch rule and the factors ``1/eta_p``, ``eta_n`` are written. They take
plain floats or numpy arrays alike and call nothing but arithmetic and ``np.maximum``, so the
numpy reference of the transient model, its compiled kernel and the drive's kernel call the
same functions (numba compiles them into its kernels, see :mod:`asc_sizing.model._kernel`).
The three that numba compiles (:func:`drives_load`, :func:`branch_torque`, :func:`stuck_band`)
carry ``# pragma: no mutate``: mutation testing replaces a mutated function by a dispatcher that
numba cannot compile, which would fail every kernel test (docs/mutation.md).

Stuck band
----------
At ``omega_wc = 0`` the gear is stuck, like a friction element (Modelica ``LossyGear``): the
loss absorbs whatever torque keeps it stuck, as long as the motor torque lies between the
backdrive threshold and the push threshold for the output torque (:func:`backdrive_threshold`,
:func:`push_threshold`). Without ``tau_b`` their ratio is ``eta_p*eta_n`` (Eq. 18).
"""

from __future__ import annotations

import numpy as np


def drives_load(direction, tau_fn, tau_b):
    """Whether the motor drives the load: the branch judgement of Table 5, Eqs. (30)-(31).

    Turning in ``direction`` against the output torque, the gear is on the forward branch (the
    motor drives the load, Eq. 30, standard efficiency) when ``x = direction*tau_f/n + tau_b >= 0``
    and on the reverse branch (the load drives the motor, Eq. 31) otherwise. ``x`` is the lossless
    wave-generator torque plus the loss constant in the direction of motion; its sign is the sign
    of ``omega_wc*tau_w`` in Table 5 (corrected loss-constant signs, module docstring).

    Parameters
    ----------
    direction : array_like
        +1 (``omega_wc > 0``) or -1 (``omega_wc < 0``) [-].
    tau_fn : array_like
        Output torque referred to the wave generator, ``tau_f/n`` [N*m].
    tau_b : array_like
        Loss constant [N*m].

    Returns
    -------
    bool or ndarray of bool
        True on the forward branch.

    References
    ----------
    Paper, Sec. 3.3, Table 5 and Eqs. (30)-(31).
    """
    return direction * tau_fn + tau_b >= 0.0  # pragma: no mutate


def branch_slopes(eta_p, eta_n):
    """Slopes of the wave-generator torque on the two branches of Table 5.

    Eq. (28), ``tau_f = n*(tau_w - delta_tau)``, solved for ``tau_w`` with the loss of Table 5
    (Eqs. 30-31, corrected loss-constant signs) gives ``tau_w = direction*g*x`` with
    ``x = direction*tau_f/n + tau_b``: ``g = 1/eta_p`` on the forward branch (the motor drives the
    load, Eq. 30) and ``g = eta_n`` on the reverse branch (the load drives the motor, Eq. 31). The
    transient model's step matrices take the load on the motor from these slopes.

    Parameters
    ----------
    eta_p : array_like
        Forward (standard) efficiency [-].
    eta_n : array_like
        Reverse efficiency [-].

    Returns
    -------
    g_forward : array_like
        ``1/eta_p`` [-].
    g_reverse : array_like
        ``eta_n`` [-].

    References
    ----------
    Paper, Sec. 3.3, Eq. (28), Table 5 and Eqs. (30)-(31).
    """
    return 1.0 / eta_p, eta_n


def branch_torque(x, eta_p, eta_n):
    """Wave-generator torque of the branch that ``x`` selects: ``max(x/eta_p, x*eta_n)``.

    ``x = direction*tau_f/n + tau_b`` as in :func:`branch_slopes`; ``x/eta_p`` (forward branch,
    Eq. 30) applies for ``x >= 0``, ``x*eta_n`` (reverse branch, Eq. 31) for ``x < 0``, and since
    both efficiencies are at most 1 the larger of the two is always the one that applies.

    Parameters
    ----------
    x : array_like
        ``direction*tau_f/n + tau_b`` [N*m].
    eta_p : array_like
        Forward efficiency [-].
    eta_n : array_like
        Reverse efficiency [-].

    Returns
    -------
    array_like
        ``direction*tau_w`` [N*m]: the torque the motor must apply in ``direction`` to turn the
        gear that way.

    References
    ----------
    Paper, Sec. 3.3, Eq. (28), Table 5 and Eqs. (30)-(31).
    """
    return np.maximum(x / eta_p, x * eta_n)  # pragma: no mutate


def stuck_band(tau_fn, eta_p, eta_n, tau_b):
    """Push and backdrive thresholds of a stuck gear: :func:`branch_torque` both ways.

    A gear at rest (``omega_wc = 0``) stays stuck while the motor torque lies in
    ``[backdrive, push]`` (module docstring); ``push = branch_torque(tau_f/n + tau_b)`` and
    ``backdrive = -branch_torque(tau_b - tau_f/n)``.

    Parameters
    ----------
    tau_fn : array_like
        Output torque referred to the wave generator, ``tau_f/n`` [N*m].
    eta_p : array_like
        Forward efficiency [-].
    eta_n : array_like
        Reverse efficiency [-].
    tau_b : array_like
        Loss constant [N*m].

    Returns
    -------
    push : array_like
        Wave-generator torque above which the gear turns forward [N*m].
    backdrive : array_like
        Wave-generator torque below which it turns backwards [N*m].

    References
    ----------
    Paper, Sec. 3.3, Eq. (28), Table 5 and Eqs. (30)-(31).
    """
    push = branch_torque(tau_fn + tau_b, eta_p, eta_n)  # pragma: no mutate
    return push, -branch_torque(tau_b - tau_fn, eta_p, eta_n)  # pragma: no mutate


def torque_loss(tau_w, omega_wc, eta_p, eta_n, tau_b, printed_signs: bool = False):
    """Torque loss at the wave generator: Table 5, Eqs. (30)-(31).

    Parameters
    ----------
    tau_w : array_like
        Wave-generator (input) torque [N*m].
    omega_wc : array_like
        Wave-generator speed relative to the circular spline [rad/s].
    eta_p : array_like
        Forward (standard) efficiency [-]; applies when ``omega_wc * tau_w >= 0``.
    eta_n : array_like
        Reverse efficiency [-]; applies when ``omega_wc * tau_w < 0``.
    tau_b : array_like
        Loss constant [N*m].
    printed_signs : bool
        ``False`` (the model): ``+tau_b*sign(omega_wc)``, dissipative in every quadrant.
        ``True``: the signs as printed in Table 5 (``+tau_b`` forward, ``-tau_b`` reverse).

    Returns
    -------
    delta_tau : ndarray
        Torque loss [N*m]; the lost power is ``delta_tau * omega_wc`` [W].

    References
    ----------
    Paper, Sec. 3.3, Table 5 and Eqs. (30)-(31).
    """
    tau_w = np.asarray(tau_w, dtype=float)
    omega_wc = np.asarray(omega_wc, dtype=float)
    forward = omega_wc * tau_w >= 0
    g_forward, g_reverse = branch_slopes(eta_p, eta_n)  # tau_f/n = tau_w/g on a branch (without tau_b)
    efficiency_part = np.where(forward, (1.0 - 1.0 / g_forward) * tau_w, (1.0 - 1.0 / g_reverse) * tau_w)
    if printed_signs:
        return efficiency_part + np.where(forward, tau_b, -tau_b)
    return efficiency_part + tau_b * np.sign(omega_wc)


def flexspline_torque(tau_w, delta_tau, n):
    """Output (flexspline) torque: Eq. (28), ``tau_f = n*(tau_w - delta_tau)``.

    Parameters
    ----------
    tau_w : array_like
        Wave-generator torque [N*m].
    delta_tau : array_like
        Torque loss from :func:`torque_loss` [N*m].
    n : array_like
        Reduction ratio, the reciprocal of the gear value [-] (200).

    Returns
    -------
    tau_f : ndarray
        Flexspline (output) torque [N*m].
    """
    return n * (np.asarray(tau_w, dtype=float) - delta_tau)


def circular_spline_torque(tau_w, delta_tau, n):
    """Circular-spline (housing) torque: Eq. (29), ``tau_c = -(n + 1)*tau_w + n*delta_tau``.

    With Eq. (28) the three torques balance, ``tau_w + tau_f + tau_c = 0``.

    Parameters
    ----------
    tau_w : array_like
        Wave-generator torque [N*m].
    delta_tau : array_like
        Torque loss [N*m].
    n : array_like
        Reduction ratio [-].

    Returns
    -------
    tau_c : ndarray
        Circular-spline torque [N*m].
    """
    return -(n + 1.0) * np.asarray(tau_w, dtype=float) + n * delta_tau


def turning_threshold(tau_fn, direction, eta_p, eta_n, tau_b, out=None):
    """Wave-generator torque at which the gear turns in ``direction`` against an output torque.

    Eq. (28), ``tau_f = n*(tau_w - delta_tau)``, solved for ``tau_w`` in the rows of Table 5
    (signs corrected) whose ``omega_wc`` has the sign of ``direction``. With
    ``x = direction*tau_f/n + tau_b``:
    ``tau_w = direction*max(x/eta_p, eta_n*x)``; ``x/eta_p`` applies while the motor drives the
    load, ``eta_n*x`` while the load drives the motor. ``direction = +1`` gives the push
    threshold, ``-1`` the backdrive threshold; it is also the load torque on the motor whenever
    the gear turns that way. The lossless torque ``tau_f/n`` always lies between the two, so a
    stuck gear can only break away in the direction of ``sign(tau_w - tau_f/n)``.

    Parameters
    ----------
    tau_fn : array_like
        Output torque referred to the wave generator, ``tau_f/n`` [N*m].
    direction : array_like
        +1 (forward, ``omega_wc > 0``), -1 (backward) or 0 (gives 0) [-].
    eta_p : array_like
    eta_n : array_like
        Forward and reverse efficiency [-].
    tau_b : array_like
        Loss constant [N*m].
    out : ndarray, optional
        Array to write the result into.

    Returns
    -------
    tau_w : ndarray
        Threshold torque [N*m].
    """
    x = direction * np.asarray(tau_fn, dtype=float)
    if not (np.isscalar(tau_b) and tau_b == 0):
        x += tau_b
    return np.multiply(direction, branch_torque(x, eta_p, eta_n), out=out)


def push_threshold(tau_f, n, eta_p, eta_n, tau_b):
    """Wave-generator torque that turns the gear forward against an output torque.

    Eq. (28) solved for ``tau_w`` in the ``omega_wc > 0`` rows of Table 5 (signs corrected):
    ``tau_w = (tau_f/n + tau_b)/eta_p`` while the motor drives the load (``tau_f/n + tau_b >= 0``),
    ``tau_w = eta_n*(tau_f/n + tau_b)`` while the load drives the motor. It is also the load
    torque the gear puts on the motor whenever it turns forward.

    Parameters
    ----------
    tau_f : array_like
        Output torque the flexspline must deliver [N*m] (the bar's torque on the bench).
    n : array_like
        Reduction ratio [-].
    eta_p : array_like
    eta_n : array_like
        Forward and reverse efficiency [-].
    tau_b : array_like
        Loss constant [N*m].

    Returns
    -------
    tau_w : ndarray
        Push threshold [N*m].
    """
    return turning_threshold(np.asarray(tau_f, dtype=float) / n, 1.0, eta_p, eta_n, tau_b)


def backdrive_threshold(tau_f, n, eta_p, eta_n, tau_b):
    """Wave-generator torque below which the output torque turns the gear backwards.

    Eq. (28) solved for ``tau_w`` in the ``omega_wc < 0`` rows of Table 5 (signs corrected):
    ``tau_w = eta_n*(tau_f/n - tau_b)`` while the load drives the motor (``tau_f/n - tau_b >= 0``),
    ``tau_w = (tau_f/n - tau_b)/eta_p`` while the motor drives the load. It is also the load torque
    on the motor whenever the gear turns backwards.

    Parameters
    ----------
    tau_f : array_like
        Output torque [N*m].
    n : array_like
        Reduction ratio [-].
    eta_p : array_like
    eta_n : array_like
        Forward and reverse efficiency [-].
    tau_b : array_like
        Loss constant [N*m].

    Returns
    -------
    tau_w : ndarray
        Backdrive threshold [N*m]; never above :func:`push_threshold`. With ``tau_b = 0`` and
        ``tau_f > 0`` the ratio to the push threshold is ``eta_p*eta_n`` (Eq. 18).
    """
    return turning_threshold(np.asarray(tau_f, dtype=float) / n, -1.0, eta_p, eta_n, tau_b)


def wave_generator_torque(tau_f, omega_wc, n, eta_p, eta_n, tau_b):
    """Load torque the gear puts on the motor while it turns: the push threshold when
    ``omega_wc > 0``, the backdrive threshold when ``omega_wc < 0``.

    At ``omega_wc = 0`` the gear is stuck and the torque is whatever the motor applies, within
    ``[backdrive_threshold, push_threshold]``; this function then returns NaN.

    Parameters
    ----------
    tau_f : array_like
        Output torque [N*m].
    omega_wc : array_like
        Wave-generator speed [rad/s].
    n : array_like
    eta_p : array_like
    eta_n : array_like
    tau_b : array_like
        Gear data as in :func:`push_threshold`.

    Returns
    -------
    tau_w : ndarray
        Wave-generator torque [N*m].
    """
    omega_wc = np.asarray(omega_wc, dtype=float)
    hp = push_threshold(tau_f, n, eta_p, eta_n, tau_b)
    hm = backdrive_threshold(tau_f, n, eta_p, eta_n, tau_b)
    return np.where(omega_wc > 0, hp, np.where(omega_wc < 0, hm, np.nan))


def holds(tau_w, tau_f, n, eta_p, eta_n, tau_b):
    """Whether a stuck gear stays stuck: ``backdrive_threshold <= tau_w <= push_threshold``.

    Parameters
    ----------
    tau_w : array_like
        Torque the motor applies to the wave generator [N*m].
    tau_f : array_like
        Output torque [N*m].
    n : array_like
    eta_p : array_like
    eta_n : array_like
    tau_b : array_like
        Gear data as in :func:`push_threshold`.

    Returns
    -------
    ndarray of bool
    """
    tau_w = np.asarray(tau_w, dtype=float)
    return (tau_w <= push_threshold(tau_f, n, eta_p, eta_n, tau_b)) & (
        tau_w >= backdrive_threshold(tau_f, n, eta_p, eta_n, tau_b)
    )


def active_torque_from_motor(eta_p, n, tau_m):
    """Actuator torque the motor drives forward: Eq. (16), ``m_af1 = eta_p*n*tau_m``.

    Parameters
    ----------
    eta_p : array_like
        Forward gear efficiency [-].
    n : array_like
        Reduction ratio [-].
    tau_m : array_like
        Motor torque [N*m].

    Returns
    -------
    array_like
        Actuator torque ``m_af1`` [N*m].
    """
    return eta_p * n * tau_m


def output_torque_from_motor(tau_w, n, eta_p, tau_b):
    """Output torque a forward-driving motor holds at rest: ``tau_f = n*(eta_p*tau_w - tau_b)``.

    Eq. (30) with the forward row of Table 5 (Eq. 16 with the loss constant); with
    ``tau_w = K_t*I_max`` it is the torque at the current limit.

    Parameters
    ----------
    tau_w : array_like
        Motor (wave-generator) torque [N*m].
    n : array_like
        Reduction ratio [-].
    eta_p : array_like
        Forward efficiency [-].
    tau_b : array_like
        Loss constant at the wave generator [N*m].

    Returns
    -------
    array_like
        Flexspline (output) torque [N*m].
    """
    return n * (eta_p * tau_w - tau_b)


def motor_torque_for_output(tau_f, n, eta_p, tau_b=0.0):
    """Motor torque that drives the output torque ``tau_f`` forward: ``(tau_f/n + tau_b)/eta_p``.

    The inverse of :func:`output_torque_from_motor`; equal to :func:`push_threshold` while the
    motor drives the load (``tau_f/n + tau_b >= 0``). With ``tau_b = 0`` it inverts Eq. (16).

    Parameters
    ----------
    tau_f : array_like
        Output (flexspline) torque [N*m].
    n : array_like
        Reduction ratio [-].
    eta_p : array_like
        Forward efficiency [-].
    tau_b : array_like
        Loss constant at the wave generator [N*m].

    Returns
    -------
    array_like
        Motor (wave-generator) torque [N*m] (4.007 N*m for 585 N*m, n = 200, eta_p = 0.73).
    """
    return (tau_f / n + tau_b) / eta_p


def loss_constant_from_drive(tau_w, tau_f, n, eta_p):
    """Loss constant that makes a forward drive of ``tau_w`` hold ``tau_f``: ``eta_p*tau_w - tau_f/n``.

    :func:`output_torque_from_motor` solved for ``tau_b`` (Eq. 28, Table 5 row 1), as the bench
    identification uses it.

    Parameters
    ----------
    tau_w : array_like
        Motor torque ``K_t*i`` [N*m].
    tau_f : array_like
        Measured output torque [N*m].
    n : array_like
        Reduction ratio [-].
    eta_p : array_like
        Forward efficiency [-].

    Returns
    -------
    array_like
        Loss constant ``tau_b`` [N*m].
    """
    return eta_p * tau_w - tau_f / n
