"""Total stiffness at the actuator from the torsion-spring roll rate (Table 1 -> Table 2)."""

from __future__ import annotations


def actuator_total_stiffness(k_t_phi, gamma):
    """Torsional stiffness seen at the actuator with the bar ends fixed: ``2*k_t_phi*gamma^2``.

    The passive actuator torque is ``T = gamma*2*k_t_phi*phi`` (Eq. 15 with M' = 0) and, by
    virtual work with Eq. (12), the actuator twists by ``phi/gamma`` for a roll angle ``phi``.
    Their ratio is the stiffness at the actuator.

    Parameters
    ----------
    k_t_phi : float or ndarray
        Single-wheel torsion-spring roll rate [N*m/rad]
    gamma : float or ndarray
        Roll moment to actuator torque ratio [-]

    Returns
    -------
    float or ndarray
        Total stiffness at the actuator [N*m/rad]
    """
    return 2.0 * k_t_phi * gamma**2
