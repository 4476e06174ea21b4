"""The words of the sheet: each check's content (equation, terms, outcome) as one sentence.

Renderers call :func:`check_detail` (the ``detail`` of a check in every output format) and the
requirement text forms below. The functions read a check or a requirement row by attribute: the
types of :mod:`asc_sizing.sheet.types` call them, so this module does not import the types. A
check id without its own sentence gets the generic form
``"<eq>: <expression>: <term> = <value> <unit>, ...: <value> <op> <limit> <unit>"``; to give a new
check its own words, decorate a function of the check (returning the sentence) with
``@describes("<check id>")``.
"""

from __future__ import annotations

import math
from collections.abc import Callable

from asc_sizing.checks.registry import check_family

Sentence = Callable[..., str]
"""The words of one check id: a function of the :class:`~asc_sizing.sheet.types.Check`."""

_DETAIL: dict[str, Sentence] = {}


def describes(cid: str):
    """Register the sentence of check id ``cid`` (``"override"`` covers every ``override_*``)."""

    def register(fn: Sentence) -> Sentence:
        _DETAIL[cid] = fn
        return fn

    return register


def check_detail(c) -> str:
    """The check ``c`` (a :class:`~asc_sizing.sheet.types.Check`) in one sentence, with its
    equation and substituted numbers."""
    key = check_family(c.id)
    fn = _DETAIL.get(key, generic_detail)
    return fn(c)


def ge_word(ok: bool | None) -> str:
    """``">="`` when a minimum check holds, ``"<"`` when it does not."""
    return ">=" if ok else "<"


def g4(x: float | None) -> str:
    """4 significant digits; ``n/a`` for None and non-finite values."""
    return "n/a" if x is None or not math.isfinite(x) else f"{x:.4g}"


def generic_detail(c) -> str:
    """``Eq. (n): expression: a = 1 N*m, b = 2: 3 >= 2 N*m`` from the check's content alone."""
    parts = [p for p in (c.eq, c.expression) if p]
    terms = ", ".join(f"{t.sym} = {g4(t.value)}" + ("" if t.unit == "-" else f" {t.unit}") for t in c.terms)
    if terms:
        parts.append(terms)
    if c.value is not None and c.limit is not None:
        op = c.op if c.passed is not False else {">=": "<", "<=": ">", "within": "outside"}[c.op]
        parts.append(f"{g4(c.value)} {op} {g4(c.limit)} {c.unit}")
    elif c.value is not None:
        parts.append(f"{g4(c.value)} {c.unit}")
    text = ": ".join(parts)
    return "; ".join([text, *c.notes]) if c.notes else text


# ---------------------------------------------------------------- engine checks (Eqs. 1-19)
@describes("holding_torque")
def _holding_torque(c) -> str:
    return (
        f"{c.eq}: {c.expression}(a_y = {c.term('a_y'):g} m/s^2): {c.value:.4g} {ge_word(c.passed)} "
        f"{c.term('T_a'):.4g} / {c.term('magnification'):.3g} = {c.limit:.4g} N*m "
        f"(worst beta = {c.term('beta'):.3g})"
    )


@describes("torque_at_current_limit")
def _torque_at_current_limit(c) -> str:
    t = c.term
    return (
        f"{c.eq}: {c.expression} = {t('n'):g}*({t('eta_p'):g}*{t('K_t'):g}*{t('I_max'):g} - {t('tau_b'):g}) = "
        f"{c.value:.4g} N*m {ge_word(c.passed)} torque requirement {c.limit:.4g} N*m"
    )


@describes("holding_magnification")
def _holding_magnification(c) -> str:
    return f"{c.eq}: {c.expression} = 1/({c.term('eta_p'):g}*{c.term('eta_n'):g}) = {c.value:.3g}"


@describes("current_reduction_ratio")
def _current_reduction_ratio(c) -> str:
    return (
        f"{c.eq}: {c.expression} = {c.value:.4g} (holding current {c.term('I_hold'):.3g} A "
        f"instead of {c.term('I_max'):g} A)"
    )


@describes("total_stiffness_consistency")
def _total_stiffness_consistency(c) -> str:
    word = "within" if c.passed is not False else "outside"  # the words follow the verdict
    return (
        f"{c.expression} = {c.value:.4g} {c.unit} {word} {c.limit:.4g} +/- {c.term('tolerance'):.3g} {c.unit} "
        "of the specified total stiffness"
    )


@describes("roll_stiffness_split")
def _roll_stiffness_split(c) -> str:
    return (
        f"{c.eq}: {c.expression} = {c.value:.6g} {c.unit} against {c.term_of('K_phi').sym} = {c.limit:.6g} {c.unit} "
        f"({(c.value / c.limit - 1) * 100:+.1f} %)"
    )


@describes("plausible")
def _plausible(c) -> str:
    return "; ".join(c.notes)


@describes("weakened")
def _weakened(c) -> str:
    return "; ".join(c.notes)


@describes("targets_synthetic")
def _targets_synthetic(c) -> str:
    return "; ".join(c.notes)


@describes("targets_provenance")
def _targets_provenance(c) -> str:
    return "; ".join(c.notes)


@describes("override")
def _override(c) -> str:
    return (
        f"the override asks for {c.value:.4g} {c.unit}, less than the computed {c.limit:.4g} {c.unit}: "
        "an accepted deviation with a reason (fails under --strict)"
    )


# ---------------------------------------------------------------- transient-model checks
@describes("torque_rate_model")
def _torque_rate_model(c) -> str:
    return (
        f"transient model, {g4(c.term('V_test'))} V step with both bar ends fixed ({c.eq}): largest "
        f"{c.expression} = {g4(c.value)} N*m/s {ge_word(c.passed)} torque-rate requirement {g4(c.limit)} N*m/s"
    )


@describes("torque_model")
def _torque_model(c) -> str:
    where = (
        "stalled at the current limit"
        if c.term("at_current_limit")
        else "did not stall at the current limit (the supply voltage limits the current)"
    )
    return (
        f"transient model, {g4(c.term('V'))} V step, {where}: output torque {g4(c.value)} N*m "
        f"{ge_word(c.passed)} torque requirement {g4(c.limit)} N*m (quasi-static n*(eta_p*K_t*I_max - tau_b) = "
        f"{g4(c.term('torque_static'))} N*m)"
    )


@describes("response_45deg")
def _response_45deg(c) -> str:
    lag = f"45 deg at {g4(c.value)} Hz" if c.value is not None else "45 deg outside the swept frequency range"
    return (
        f"transient model, +/-{g4(c.term('amplitude'))} N*m sine through the PID angle controller "
        f"(poles at {g4(c.term('bandwidth'))} Hz), voltage and current limits active ({c.eq}): the torque lags " + lag
    )


@describes("holding_current_ratio")
def _holding_current_ratio(c) -> str:
    t = c.term
    return (
        f"transient model, holding {g4(t('hold_torque'))} N*m: {g4(t('I_without'))} A without and "
        f"{g4(t('I_with'))} A with the current reduction ({c.eq}), ratio {g4(c.value)}; the bar began to slip at "
        f"{g4(t('slip_ratio'))} of the holding current, Eq. (18) gives eta_p*eta_n = {g4(t('eq18_ratio'))}"
    )


# ---------------------------------------------------------------- motor check (Sec. 2.2.2)
@describes("motor_fit")
def _motor_fit(c) -> str:
    t = c.term
    if c.passed:
        P, P_spec = int(t("P")), int(t("P_spec"))
        note = "" if P_spec == P else f"; the spec's motor has {P_spec} poles (p = {P_spec // 2})"
        return (
            f"{int(t('N_s'))} slots / {P} poles selected, the smallest of {int(t('candidates'))} N_s = 1.5 P "
            f"candidates for tau_m = {t('tau_m'):.4g} N*m: core OD {t('D_core'):.4g} mm + 2 x {t('t_wall'):.3g} mm "
            f"housing wall = {t('D_housing'):.4g} mm <= {c.limit:.4g} mm (asc motor){note}"
        )
    if c.value is None:
        return f"no N_s = 1.5 P candidate can be built for tau_m = {t('tau_m'):.4g} N*m ({'; '.join(c.notes)})"
    return (
        f"no candidate fits: the smallest, {c.notes[0]}, needs core OD {t('D_core'):.4g} mm + 2 x "
        f"{t('t_wall'):.3g} mm housing wall = {t('D_housing'):.4g} mm > {c.limit:.4g} mm for tau_m = "
        f"{t('tau_m'):.4g} N*m (asc motor)"
    )


# ---------------------------------------------------------------- requirement text forms
def requirement_line(r) -> str:
    """``min. 585 N*m at 40 A``, ``49 ± 4.9 N*m/deg``, ``max. 103 mm`` (the spec diff's form)."""
    if r.kind == "nominal":
        text = f"{r.value:.4g} ± {r.tolerance or 0.0:.3g} {r.unit}"
    else:
        text = f"{r.kind}. {r.value:.4g} {r.unit}"
    return f"{text} {r.condition.text}" if r.condition is not None else text


@describes("roll_target")
def _roll_target(c) -> str:
    if c.value is None:
        return f"the ISO 4138 ramp does not reach {c.term('a_y'):.3g} m/s^2"
    return (
        f"roll {c.value:.4g} deg at {c.term('a_y'):.3g} m/s^2 on the ISO 4138 ramp ({c.term('ramp_rate'):.3g} m/s^3) "
        f"{'within' if c.passed else 'outside'} {c.limit:.4g} +/- {c.term('tolerance'):.3g} deg of the target"
    )


@describes("mean_power")
def _mean_power(c) -> str:
    return (
        f"mean electrical power of both actuators {c.value:.4g} W over {c.term('distance') / 1000:.3g} km of the "
        f"road mix {'<=' if c.passed else '>'} limit {c.limit:.4g} W "
        f"(hydraulic baseline {c.term('hydraulic_baseline_power'):.4g} W)"
    )
