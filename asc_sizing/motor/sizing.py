"""Analytic sizing of the tooth-coil motor candidates and the slot/pole selection (Sec. 2.2.2 a, Fig. 12).

Chain for one candidate (``P`` magnet poles, ``N_s = 1.5 P`` slots), all at the stated stack
length ``L``:

1. motor torque from the actuator torque requirement through the gear (Eq. 16, Table 5);
2. air-gap (stator bore) diameter from the torque, the air-gap flux density and the electric
   loading, :func:`airgap_diameter`;
3. magnet thickness that gives that flux density at this pole pitch (2-D field solution with
   Carter's coefficient), :func:`magnet_thickness`;
4. tooth width from the largest tooth flux, yoke and hollow-shaft wall from the flux per pole,
   :func:`tooth_width`, :func:`yoke_thickness`;
5. slot depth for the copper at the stated current density and fill factor, slot liner and
   coil separation included, :func:`slot_depth`;
6. the rotor must leave the hollow-shaft bore free (Sec. 2.2.1); if the torque-sized rotor is too
   small for it, the air-gap diameter grows until it is not;
7. stator core outer diameter, :func:`core_outer_diameter`.

The smallest core that, with the housing wall, fits the packaging diameter is selected.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from asc_sizing.gear import motor_torque_for_output
from asc_sizing.motor import field, winding
from asc_sizing.motor.inertia import rotor_inertia
from asc_sizing.schema.motor_design import MotorDesignSpec

N_HARMONICS = 25  # odd field harmonics kept for tooth and yoke fluxes (nu <= 49)
_POSITIONS = 33  # rotor positions over half a pole pitch searched for the largest tooth flux
MAX_AIRGAP_DIAMETER = 1.0  # [m] the widest bore sized: an actuator motor beyond it is no design of this kind


# ---------------------------------------------------------------- requirement (Eq. 16, Table 5)
def motor_torque_required(T_a, n, eta_p, tau_b=0.0):
    """Motor (wave-generator) torque that drives the actuator torque requirement forward.

    Eq. (28) with the forward loss of Table 5 / Eq. (30), ``tau_f = n (eta_p tau_w - tau_b)``,
    solved for the input torque: ``tau_w = (T_a / n + tau_b) / eta_p``. With ``tau_b = 0`` this is
    Eq. (16), ``m_af1 = eta_p n tau_m``.

    Parameters
    ----------
    T_a : float
        Actuator (flexspline) torque requirement [N*m]
    n : float
        Gear reduction ratio [-]
    eta_p : float
        Forward gear efficiency [-]
    tau_b : float
        Gear loss constant at the wave generator [N*m]

    Returns
    -------
    tau_m : float
        Required motor torque [N*m] (4.007 N*m for 585 N*m, n = 200, eta_p = 0.73)
    """
    return motor_torque_for_output(T_a, n, eta_p, tau_b)


def torque_constant_required(tau_m, I_max):
    """Torque constant that gives ``tau_m`` at the current limit, ``K_t = tau_m / I_max``.

    Parameters
    ----------
    tau_m : float
        Required motor torque [N*m]
    I_max : float
        Current limit [A]

    Returns
    -------
    K_t : float
        Torque constant [N*m/A]
    """
    return tau_m / I_max


# ---------------------------------------------------------------- electromagnetic sizing
def electromagnetic_torque(D_g, L, k_w, B_g1, A):
    """Torque of a sinusoidal machine from its bore, loadings and winding factor.

    Tangential stress ``sigma = k_w B_g1 A / sqrt(2)`` (fundamental flux density amplitude times
    the RMS electric loading, current in phase with the back-EMF) on the bore surface ``pi D_g L``
    at lever ``D_g/2``: ``tau = pi/(2 sqrt 2) k_w B_g1 A D_g^2 L``.

    Parameters
    ----------
    D_g : float
        Stator bore (air-gap) diameter [m]
    L : float
        Stack length [m]
    k_w : float
        Fundamental winding factor [-]
    B_g1 : float
        Air-gap flux density amplitude [T]
    A : float
        RMS electric loading [A/m]

    Returns
    -------
    tau : float
        Electromagnetic torque [N*m]
    """
    return math.pi / (2.0 * math.sqrt(2.0)) * k_w * B_g1 * A * D_g**2 * L


def airgap_diameter(tau_m, L, k_w, B_g1, A):
    """Stator bore diameter that produces ``tau_m`` (inverse of :func:`electromagnetic_torque`).

    Parameters
    ----------
    tau_m : float
        Motor torque [N*m]
    L : float
        Stack length [m]
    k_w : float
        Winding factor [-]
    B_g1 : float
        Air-gap flux density amplitude [T]
    A : float
        RMS electric loading [A/m]

    Returns
    -------
    D_g : float
        Stator bore (air-gap) diameter [m]
    """
    return math.sqrt(2.0 * math.sqrt(2.0) * tau_m / (math.pi * k_w * B_g1 * A * L))


def _effective_bore(R_m, g, h_m, mu_r, tau_s, b_0):
    """Smooth-bore radius equivalent to the slotted one: magnetic gap scaled by Carter's coefficient."""
    g_m = g + h_m / mu_r
    k_C = field.carter_coefficient(tau_s, b_0, g_m)
    return R_m + g + (k_C - 1.0) * g_m, k_C


def fundamental_airgap_flux_density(B_r, mu_r, alpha_p, p, N_s, R_g, g, h_m, b_0):
    """Amplitude of the fundamental no-load radial flux density at the (effective) stator bore.

    Parameters
    ----------
    B_r : float
        Remanence [T]
    mu_r : float
        Recoil permeability [-]
    alpha_p : float
        Arc ratio [-]
    p : int
        Pole pairs [-]
    N_s : int
        Slots [-]
    R_g : float
        Stator bore radius [m]
    g : float
        Air gap [m]
    h_m : float
        Magnet thickness [m]
    b_0 : float
        Slot opening [m]

    Returns
    -------
    B_g1 : float
        [T]
    """
    R_m = R_g - g
    R_s, _ = _effective_bore(R_m, g, h_m, mu_r, 2.0 * math.pi * R_g / N_s, b_0)
    k = float(p)
    c = field._field_coefficients(k, (R_m - h_m) / R_m, R_s / R_m, mu_r)
    M_1 = 4.0 * B_r / (field.MU_0 * math.pi) * math.sin(math.pi * alpha_p / 2.0)
    return field.MU_0 * M_1 * field._gap_factor(k, c, R_s / R_m)


MAX_DOUBLINGS = 1100


def magnet_thickness(B_g1, B_r, mu_r, alpha_p, p, N_s, R_g, g, b_0):
    """Magnet thickness that gives the air-gap flux density ``B_g1`` (root of
    :func:`fundamental_airgap_flux_density`). More poles leak more flux between magnets and need
    thicker magnets for the same ``B_g1``.

    Parameters
    ----------
    B_g1 : float
        Wanted fundamental amplitude at the bore [T].
    B_r : float
        Remanence [T].
    mu_r : float
        Recoil permeability [-].
    alpha_p : float
        Magnet arc over pole pitch [-].
    p : int
        Pole pairs [-].
    N_s : int
        Slots [-].
    R_g : float
        Stator bore radius [m].
    g : float
        Air gap [m].
    b_0 : float
        Slot opening [m].

    Returns
    -------
    h_m : float
        Magnet thickness [m]: the thinnest magnet that reaches ``B_g1``; ``nan`` when none up to
        half the magnet radius does.
    """
    R_m = R_g - g

    def f(h):
        return fundamental_airgap_flux_density(B_r, mu_r, alpha_p, p, N_s, R_g, g, h, b_0) - B_g1

    # the flux density first rises with thickness, then falls again as the thick magnet leaks
    # between poles: bracket the thinnest magnet that reaches B_g1 by doubling
    lo = 1e-3 * g
    f_lo = f(lo)
    if f_lo >= 0.0:
        return lo
    # from 1e-3 g to half the magnet radius: 2**DOUBLINGS covers any R_m / g below 1e300
    for _ in range(MAX_DOUBLINGS):
        hi = 2.0 * lo
        if not hi <= 0.5 * R_m:
            return math.nan
        f_hi = f(hi)
        if f_hi >= 0.0:
            return _illinois(f, lo, hi, f_lo, f_hi, xtol=1e-10 * R_m)
        lo, f_lo = hi, f_hi
    return math.nan


def _illinois(f, a, b, fa, fb, xtol):
    """Bracketed regula falsi with the Illinois modification (root of ``f`` in ``[a, b]``)."""
    side = 0
    for _ in range(100):
        c = (a * fb - b * fa) / (fb - fa)
        fc = f(c)
        if fc == 0.0 or abs(b - a) < xtol:
            return c
        if fc * fb > 0.0:
            b, fb = c, fc
            if side == -1:
                fa *= 0.5
            side = -1
        else:
            a, fa = c, fc
            if side == 1:
                fb *= 0.5
            side = 1
        if abs(b - a) < xtol:
            break
    return (a * fb - b * fa) / (fb - fa)


def pole_flux(nu, b, p, r, L):
    """Flux of one pole through the cylinder of radius ``r``, field harmonics ``b`` there.

    ``Phi_p = L r integral over a pole pitch of B_r dtheta = L r sum_nu b_nu (2/(nu p)) sin(nu pi/2)``.

    Parameters
    ----------
    nu : array
        Odd harmonic orders [-]
    b : array
        Their amplitudes at ``r`` [T]
    p : int
        Pole pairs [-]
    r : float
        Radius [m]
    L : float
        Stack length [m]

    Returns
    -------
    Phi_p : float
        [Wb]
    """
    return float(L * r * np.sum(b * 2.0 / (nu * p) * np.sin(nu * math.pi / 2.0)))


def tooth_flux(nu, b, p, N_s, r, L):
    """Largest flux into one tooth: the field integrated over a slot pitch, maximised over the
    rotor position (the tooth collects the flux of its whole slot pitch).

    Parameters
    ----------
    nu : arrays
        Field harmonics at the bore [-], [T]
    b : arrays
        Field harmonics at the bore [-], [T]
    p : int
        Pole pairs [-]
    N_s : int
        Slots [-]
    r : float
        Bore radius [m]
    L : float
        Stack length [m]

    Returns
    -------
    Phi_t : float
        [Wb]
    """
    k = nu * p
    delta = np.linspace(0.0, math.pi / (2 * p), _POSITIONS)
    span = b * 2.0 / k * np.sin(k * math.pi / N_s)
    return float(L * r * np.max(np.abs(np.cos(np.outer(delta, k)) @ span)))


def tooth_width(Phi_t, B_t, L):
    """Width of a parallel-sided tooth that carries ``Phi_t`` at flux density ``B_t``.

    Parameters
    ----------
    Phi_t : float
        Tooth flux [Wb]
    B_t : float
        Allowed tooth flux density [T]
    L : float
        Stack [m]

    Returns
    -------
    w_t : float
        [m]
    """
    return Phi_t / (B_t * L)


def yoke_thickness(Phi_p, B_y, L):
    """Yoke (or hollow-shaft wall) that carries half the pole flux at flux density ``B_y``.

    Parameters
    ----------
    Phi_p : float
        Flux per pole [Wb]
    B_y : float
        Allowed yoke flux density [T]
    L : float
        Stack [m]

    Returns
    -------
    h_y : float
        [m]
    """
    return Phi_p / (2.0 * B_y * L)


def slot_copper_area(A, D_g, N_s, J):
    """Copper cross-section one slot needs: its share of the bore's ampere-conductors over ``J``.

    Parameters
    ----------
    A : float
        RMS electric loading [A/m]
    D_g : float
        Bore diameter [m]
    N_s : int
        Slots [-]
    J : float
        RMS current density [A/m^2]

    Returns
    -------
    A_cu : float
        [m^2]
    """
    return A * math.pi * D_g / (N_s * J)


def slot_depth(A_w, r_1, N_s, w_t, t_i, w_c):
    """Radial depth of the slot body whose free winding window is ``A_w``.

    The slot lies between parallel-sided teeth of width ``w_t`` from radius ``r_1`` (bore plus
    tooth tips) outward. Gross area ``(pi/N_s)((r_1+h)^2 - r_1^2) - w_t h``; the liner takes
    ``t_i`` times the slot perimeter and the coil separation ``w_c h``. The window is then a
    quadratic in ``h``, solved for its positive root.

    Parameters
    ----------
    A_w : float
        Winding window needed (copper area / fill factor) [m^2]
    r_1 : float
        Radius of the slot bottom (bore radius + tooth-tip height) [m]
    N_s : int
        Slots [-]
    w_t : float
        Tooth width [m]
    t_i : float
        Slot liner thickness [m]
    w_c : float
        Coil separation [m]

    Returns
    -------
    h_s : float
        [m], ``nan`` when the slot is narrower than liner and separation at its bottom
    """
    b_1 = 2.0 * math.pi * r_1 / N_s - w_t
    if b_1 <= 2.0 * t_i + w_c:
        return math.nan
    a = math.pi / N_s
    b = b_1 - 2.0 * t_i - 2.0 * math.pi * t_i / N_s - w_c
    c = -t_i * (2.0 * b_1) - A_w
    return (-b + math.sqrt(b * b - 4.0 * a * c)) / (2.0 * a)


def core_outer_diameter(D_g, h_tip, h_s, h_sy):
    """Stator core outer diameter, ``D_o = D_g + 2 (h_tip + h_s + h_sy)``.

    Parameters
    ----------
    D_g : float
        Bore [m]
    h_tip : float
        Tooth-tip height [m]
    h_s : float
        Slot depth [m]
    h_sy : float
        Stator yoke [m]

    Returns
    -------
    D_o : float
        [m]
    """
    return D_g + 2.0 * (h_tip + h_s + h_sy)


# ---------------------------------------------------------------- candidates
@dataclass(frozen=True)
class MotorCandidate:
    """One slot/pole combination, sized. Lengths [m], flux densities [T], inertia [kg*m^2]."""

    slots: int
    poles: int
    winding_factor: float
    cogging_periods: int
    electrical_frequency: float  # at the design speed [Hz]
    feasible: bool
    reason: str  # why a candidate cannot be built ("" when feasible)
    diameter_basis: str  # "torque" or "hollow shaft": what set the bore diameter
    airgap_diameter: float  # stator bore D_g
    magnet_thickness: float
    carter_factor: float
    tooth_width: float
    slot_depth: float
    slot_area: float  # gross slot area
    stator_yoke: float
    shaft_wall: float  # hollow-shaft wall (rotor yoke)
    shaft_bore: float  # inner diameter the rotor leaves free
    core_outer_diameter: float
    housing_diameter: float  # core OD + 2 housing walls
    fits: bool  # feasible and housing_diameter <= packaging maximum diameter
    rotor_inertia: float
    magnet_mass: float
    shaft_mass: float

    @property
    def label(self) -> str:
        return f"{self.slots}/{self.poles}"

    @property
    def pole_pairs(self) -> int:
        return self.poles // 2


def _rotor_fluxes(d: MotorDesignSpec, p, N_s, R_g, h_m):
    """Field harmonics and the pole, tooth and rotor-iron fluxes of a rotor in a bore of radius ``R_g``."""
    g = d.airgap
    R_m = R_g - g
    R_r = R_m - h_m
    R_s, k_C = _effective_bore(R_m, g, h_m, d.magnet_recoil_permeability, 2.0 * math.pi * R_g / N_s, d.slot_opening)
    nu, b = field.radial_field_harmonics(
        d.magnet_remanence,
        d.magnet_recoil_permeability,
        d.magnet_arc_ratio,
        p,
        R_r,
        R_m,
        R_s,
        np.array([R_s, R_r]),
        N_HARMONICS,
    )
    L = d.stack_length
    Phi_s = pole_flux(nu, b[:, 0], p, R_s, L)
    Phi_r = pole_flux(nu, b[:, 1], p, R_r, L)
    Phi_t = tooth_flux(nu, b[:, 0], p, N_s, R_s, L)
    return Phi_s, Phi_r, Phi_t, k_C


def size_candidate(P: int, d: MotorDesignSpec, tau_m: float, D_max: float) -> MotorCandidate:
    """Size the ``1.5 P``-slot, ``P``-pole candidate for motor torque ``tau_m`` [N*m].

    ``D_max`` is the packaging maximum diameter [m]. See the module docstring for the chain.
    """
    N_s = winding.slots_for_poles(P)
    p = P // 2
    k_w = winding.winding_factor(N_s, p)
    L, g, mu_r = d.stack_length, d.airgap, d.magnet_recoil_permeability
    D_torque = airgap_diameter(tau_m, L, k_w, d.airgap_flux_density, d.electric_loading)
    common = {
        "slots": N_s,
        "poles": P,
        "winding_factor": k_w,
        "cogging_periods": winding.cogging_periods(N_s, P),
        "electrical_frequency": winding.electrical_frequency(p, d.design_speed),
    }

    limit = min(D_max, MAX_AIRGAP_DIAMETER)
    if not D_torque < limit:
        # the bore alone is wider than the housing may be (or than any motor of this kind, where
        # the packaging sets no limit): no magnet design can make it fit
        return _infeasible(
            common, f"the torque needs an air-gap diameter of {D_torque:.4g} m, above the {limit:.4g} m limit", D_torque
        )
    D_g = D_torque
    for _ in range(60):
        R_g = 0.5 * D_g
        h_m = magnet_thickness(
            d.airgap_flux_density, d.magnet_remanence, mu_r, d.magnet_arc_ratio, p, N_s, R_g, g, d.slot_opening
        )
        if math.isnan(h_m):
            return _infeasible(
                common, f"no magnet reaches B_g1 = {d.airgap_flux_density:.3g} T at this pole pitch", D_g
            )
        Phi_s, Phi_r, Phi_t, k_C = _rotor_fluxes(d, p, N_s, R_g, h_m)
        h_ry = max(yoke_thickness(Phi_r, d.rotor_yoke_flux_density, L), d.hollow_shaft_min_wall)
        # the rotor must enclose the hollow-shaft bore: grow the bore diameter if it does not
        D_new = max(D_torque, d.hollow_shaft_bore + 2.0 * (h_ry + h_m + g))
        if abs(D_new - D_g) <= 1e-12 * D_g:
            break
        D_g = D_new
    basis = "hollow shaft" if D_g > D_torque * (1.0 + 1e-9) else "torque"
    R_g = 0.5 * D_g
    R_r = R_g - g - h_m
    bore = 2.0 * (R_r - h_ry)
    w_t = tooth_width(Phi_t, d.tooth_flux_density, L)
    h_sy = yoke_thickness(Phi_s, d.stator_yoke_flux_density, L)
    r_1 = R_g + d.tooth_tip_height
    A_w = slot_copper_area(d.electric_loading, D_g, N_s, d.current_density) / d.fill_factor
    h_s = slot_depth(A_w, r_1, N_s, w_t, d.slot_liner, d.coil_separation)
    if math.isnan(h_s):
        return _infeasible(common, "the teeth leave no room for liner and coils at the slot bottom", D_g)
    slot_area = math.pi / N_s * ((r_1 + h_s) ** 2 - r_1**2) - w_t * h_s
    D_o = core_outer_diameter(D_g, d.tooth_tip_height, h_s, h_sy)
    housing = D_o + 2.0 * d.housing_wall
    J, m_mag, m_fe = rotor_inertia(bore / 2.0, R_r, R_r + h_m, L, d.magnet_arc_ratio, d.iron_density, d.magnet_density)
    return MotorCandidate(
        **common,
        feasible=True,
        reason="",
        diameter_basis=basis,
        airgap_diameter=D_g,
        magnet_thickness=h_m,
        carter_factor=k_C,
        tooth_width=w_t,
        slot_depth=h_s,
        slot_area=slot_area,
        stator_yoke=h_sy,
        shaft_wall=h_ry,
        shaft_bore=bore,
        core_outer_diameter=D_o,
        housing_diameter=housing,
        fits=housing <= D_max,
        rotor_inertia=J,
        magnet_mass=m_mag,
        shaft_mass=m_fe,
    )


def _infeasible(common: dict, reason: str, D_g: float) -> MotorCandidate:
    nan = math.nan
    return MotorCandidate(
        **common,
        feasible=False,
        reason=reason,
        diameter_basis="-",
        airgap_diameter=D_g,
        magnet_thickness=nan,
        carter_factor=nan,
        tooth_width=nan,
        slot_depth=nan,
        slot_area=nan,
        stator_yoke=nan,
        shaft_wall=nan,
        shaft_bore=nan,
        core_outer_diameter=nan,
        housing_diameter=nan,
        fits=False,
        rotor_inertia=nan,
        magnet_mass=nan,
        shaft_mass=nan,
    )


def size_candidates(d: MotorDesignSpec, tau_m: float, D_max: float) -> tuple[MotorCandidate, ...]:
    """Every candidate of ``d.candidate_poles``, in order of pole count (the data of Fig. 12)."""
    return tuple(size_candidate(P, d, tau_m, D_max) for P in d.candidate_poles)


def select_candidate(candidates) -> int | None:
    """Index of the candidate with the smallest core outer diameter among those that fit
    (fewer poles on a tie), or ``None`` when none fits."""
    fitting = [i for i, c in enumerate(candidates) if c.fits]
    if not fitting:
        return None
    return min(fitting, key=lambda i: (candidates[i].core_outer_diameter, candidates[i].poles))
