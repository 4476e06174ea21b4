"""The motor study (``asc motor``) as GitHub-flavoured Markdown."""

from __future__ import annotations

from asc_sizing.motor.study import MotorStudy
from asc_sizing.output.markdown import code
from asc_sizing.output.wording.motor import (
    LEGEND,
    ROTOR_COLUMNS,
    STATOR_COLUMNS,
    candidate_status,
    inertia_steps,
    summary_lines,
    verdict_line,
)


def _table(s: MotorStudy, columns, extra_head: str, extra: list[str]) -> list[str]:
    heads = [f"{h} [{u}]" if u else h for h, u, _ in columns] + [extra_head]
    out = ["| " + " | ".join(heads) + " |"]
    out.append("|---|" + "|".join("---:" for _ in columns[1:]) + "|---|")
    for i, c in enumerate(s.candidates):
        cells = [get(c) for _, _, get in columns] + [extra[i]]
        if i == s.selected:
            cells = [f"**{x}**" for x in cells]
        out.append("| " + " | ".join(x.replace("|", "\\|") for x in cells) + " |")
    return out


def render(s: MotorStudy) -> str:
    out = [f"# Motor study — {s.axle} actuator — {code(s.config_path)}", ""]
    out += ["## Candidates, N_s = 1.5 P: stator (Fig. 12)", ""]
    out += _table(s, STATOR_COLUMNS, "status", [candidate_status(s, i) for i in range(len(s.candidates))])
    out += ["", "## Rotor", ""]
    out += _table(s, ROTOR_COLUMNS, "J change", inertia_steps(s))
    out += ["", LEGEND, "", "## Results", ""]
    out += [f"- {line}" for line in summary_lines(s)]
    out += ["", f"**{verdict_line(s)}**", ""]
    return "\n".join(out)
