"""The model assumptions a report states, and the paper-reproduction notes shipped with the tool."""

from __future__ import annotations

from asc_sizing.constants import DEG_PER_RAD


def model_assumptions(cfg) -> list[str]:
    """What the method and the transient model take for granted, with this spec's settings."""
    t, s = cfg.targets, cfg.simulation
    blend = (
        "the active roll moment is held from the blend start on (the roll gradient becomes the passive one)"
        if t.blend == "hold"
        else "the roll gradient turns smoothly from the target into the passive one across the blend"
    )
    return [
        "Eqs. (1) and (4): the gravity term W_s·h_s·φ is taken with standard gravity g0 = 9.80665 m/s² "
        "(Table 1 gives W_s as a mass).",
        f"Target roll curve (Fig. 4): straight through the origin and {t.roll_angle * DEG_PER_RAD:g}° at "
        f"{t.roll_angle_at:g} m/s² up to the blend start {t.blend_start:g} m/s²; blend '{t.blend}': {blend}; "
        "beyond the control range the passive roll gradient of Eq. (1).",
        "Beyond the hold acceleration each actuator holds the redistributed active moment it had there; the "
        "torsion spring adds its passive torque, so T_a (Eq. 15) and m_φ (Eq. 14) use the actual roll angle.",
        "Torque rate (Sec. 2.1.4 b): the active torque is proportional to lateral acceleration around normal use; "
        "the jerk relation of Fig. 10 is a line through the origin and the spec's reference point.",
        "Holding check (Eq. 19): the effective torque requirement against η_p·η_n·T_a at the vehicle limit for "
        "the worst β of the range.",
        "Transient model (Eqs. 20-31): bench with both bar ends fixed (output stiffness = the spec's total "
        "stiffness), averaged inverter with field orientation (one DC-equivalent circuit), deadbeat current "
        "limit, strain-wave gear of Table 5 with its stuck band and the loss sign following the wave-generator "
        "speed; no output inertia, bar damping, cogging, inverter losses, PWM ripple or saturation.",
        f"Controller (assumed; the paper gives none): PID angle controller with poles at "
        f"{s.controller_bandwidth:g} Hz; the 45° frequency of Fig. 16 depends on it.",
        f"Holding-current reduction (Fig. 21): dead band ±{s.hold_dead_band * DEG_PER_RAD:g}°, reduction rate "
        f"{s.hold_reduction_rate:g} A/s, slip {s.hold_slip * DEG_PER_RAD:g}°, margin {s.hold_margin:g} "
        "(spec settings).",
        "Fixed-step integration; mode changes (breakaway, stop, current limit) resolved to one step.",
    ]


def reproduction_markdown() -> str:
    from importlib import resources

    return resources.files("asc_sizing.data").joinpath("paper-reproduction.md").read_text(encoding="utf-8")


def markdown_html(md: str, shift: int = 2) -> str:
    """Markdown (CommonMark with pipe tables, markdown-it-py) as HTML for the offline page: raw
    HTML in the Markdown is escaped, links keep their text only (the page loads nothing), and
    headings move down ``shift`` levels."""
    from markdown_it import MarkdownIt

    md_it = MarkdownIt("commonmark", {"html": False}).enable("table")
    rules = md_it.renderer.rules

    def drop(tokens, idx, options, env):
        return ""

    def heading(tokens, idx, options, env):
        tok = tokens[idx]
        level = min(6, int(tok.tag[1]) + shift)
        return f"<h{level:d}>" if tok.nesting == 1 else f"</h{level:d}>\n"

    def code(tokens, idx, options, env):
        return f"<code>{breakable(tokens[idx].content)}</code>"

    rules["link_open"] = rules["link_close"] = drop
    rules["image"] = drop
    rules["code_inline"] = code
    rules["heading_open"] = rules["heading_close"] = heading
    return md_it.render(md)


LONG_CODE = 24  # characters from which an identifier in code may break after its underscores and dots


def breakable(text: str) -> str:
    """``text`` escaped, with a line-break opportunity (``<wbr>``) after each underscore, dot and
    slash of a token longer than :data:`LONG_CODE` characters (a test name, a spec path), so that
    a narrow column breaks it between its parts, never inside a word."""
    import re
    from html import escape

    def split(m):
        return re.sub(r"([_./])", r"\1<wbr>", m.group(0))

    return re.sub(rf"[^\s<>&]{{{LONG_CODE},}}", split, escape(text, quote=False))


def reproduction_html() -> str:
    """The paper-reproduction notes (``docs/paper-reproduction.md``) as HTML, without their title."""
    md = reproduction_markdown()
    md = md.split("\n", 1)[1] if md.startswith("# ") else md  # the section has its own heading
    return markdown_html(md)
