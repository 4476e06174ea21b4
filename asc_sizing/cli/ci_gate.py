"""The spec gate of a spec repository: which specs a change touches, and ``asc size``, ``asc check``
and ``asc diff`` on each of them, with a Markdown job summary and JUnit files for a test report.

Run it at the top of a checkout with history (``fetch-depth: 0``)::

    python -m asc_sizing.cli.ci_gate [--specs 'configs/*.yaml'] [--bench 'configs/bench'] [--base REV]

The GitHub action (``action.yml``) runs this file by its path in its own checkout
(``python asc_sizing/cli/ci_gate.py``), so the gate of the action's release drives the ``asc``
command of whichever tool version the spec repository pins: this module uses the standard
library only and runs ``asc`` as a command.

The base of the comparison, unless ``--base`` names one (its merge base with ``HEAD`` is used):

* pull request (``GITHUB_EVENT_NAME=pull_request``): the merge base of ``origin/$GITHUB_BASE_REF``
  and ``HEAD``, so changes made on the base branch meanwhile are not taken for this change's;
* push: the merge base of the push's ``before`` commit and ``HEAD``. On the first push of a
  branch ``before`` is all zeros: the merge base with the default branch, or, for the first push
  of the default branch itself, no base (every spec is new);
* any other event: no base.

A spec matching ``--specs`` is gated when it is new or modified (or renamed) between the base and
``HEAD``, when a bench record of its bench directory changed, or when a file named by ``--pin``
(the tool pin) changed: a new tool version can change every sheet, so then every spec is gated.
Exit code: 0 pass, 1 a spec fails, 2 bad input or a misconfigured job, 3 an internal error of
``asc`` (a bug, never a verdict); the worst of all runs.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import shlex
import subprocess
import sys
import tempfile
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path, PurePosixPath

EXIT_PASS, EXIT_FAIL, EXIT_INPUT, EXIT_INTERNAL = 0, 1, 2, 3
GIT_TIMEOUT = 60.0  # [s]
ASC_TIMEOUT = 900.0  # [s] one asc run
ZERO_SHA = re.compile(r"^0+$")
PR_EVENTS = ("pull_request", "pull_request_target")


class GateError(Exception):
    """The gate cannot run as configured (exit 2): a missing base revision, no ``asc`` command."""


def _own(module: str):
    """A standard-library module of this tool's own tree (``io/outputs``, ``output/escape``), loaded
    by its path: the gate runs from the action's checkout, where the package need not be
    importable, and writes and escapes through the same code as every ``asc`` command."""
    import importlib.util

    key = "_asc_gate_" + module.replace("/", "_")
    if key not in sys.modules:
        spec = importlib.util.spec_from_file_location(key, Path(__file__).resolve().parents[1] / f"{module}.py")
        mod = importlib.util.module_from_spec(spec)
        sys.modules[key] = mod
        spec.loader.exec_module(mod)
    return sys.modules[key]


def _code(text: str, table: bool = False) -> str:
    return _own("output/escape").code(text, table)


# ---------------------------------------------------------------- settings
@dataclass(frozen=True)
class Settings:
    specs: tuple[str, ...]  # glob patterns of spec files, from the top of the repository
    bench: str  # bench directory of a spec; ``{spec}`` stands for the spec's file name without suffix
    base: str = ""  # explicit base revision
    pins: tuple[str, ...] = ()  # files (glob patterns) whose change re-gates every spec
    strict: bool = False
    reports: Path = Path("asc-reports")
    asc: tuple[str, ...] = ("asc",)
    event: str = ""
    base_ref: str = ""  # GITHUB_BASE_REF
    before: str = ""  # the push's before commit
    ref_name: str = ""  # GITHUB_REF_NAME
    default_branch: str = ""
    summary: Path | None = None  # GITHUB_STEP_SUMMARY
    outputs: Path | None = None  # GITHUB_OUTPUT
    annotate: bool = False  # GitHub workflow commands (::error::)


def _words(text: str) -> tuple[str, ...]:
    return tuple(w for w in re.split(r"[\s,]+", text or "") if w)


def _truthy(text: str) -> bool:
    return (text or "").strip().lower() in ("1", "true", "yes", "on")


def _event_payload(env: Mapping[str, str]) -> dict:
    path = env.get("GITHUB_EVENT_PATH", "")
    if not path:
        return {}
    try:
        return json.loads(Path(path).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {}


def parse_settings(argv: Sequence[str], env: Mapping[str, str]) -> tuple[Settings, bool]:
    """Settings from the command line, with defaults from ``ASC_GATE_*`` and GitHub's variables."""
    e = env.get
    p = argparse.ArgumentParser(prog="python -m asc_sizing.cli.ci_gate", description=__doc__.split("\n\n")[0])
    p.add_argument("--specs", default=e("ASC_GATE_SPECS", "configs/*.yaml"), help="Spec globs (space separated).")
    p.add_argument("--bench", default=e("ASC_GATE_BENCH", "configs/bench"), help="Bench directory; {spec}: spec name.")
    p.add_argument("--base", default=e("ASC_GATE_BASE", ""), help="Base revision (default: from the CI event).")
    p.add_argument("--pin", default=e("ASC_GATE_PIN", ""), help="Tool pin files whose change re-gates every spec.")
    p.add_argument("--strict", action="store_true", default=_truthy(e("ASC_GATE_STRICT", "")))
    p.add_argument("--reports", default=e("ASC_GATE_REPORTS", "asc-reports"), help="Directory of the JUnit files.")
    p.add_argument("--asc", default=e("ASC_GATE_ASC", "asc"), help="The asc command (default: asc on PATH).")
    p.add_argument("--before", default=e("ASC_GATE_BEFORE", ""), help="A push's before commit (zeros: first push).")
    p.add_argument("--branch", default=e("ASC_GATE_BRANCH", "") or e("GITHUB_REF_NAME", ""), help="Pushed branch.")
    p.add_argument("--default-branch", default=e("ASC_GATE_DEFAULT_BRANCH", ""), help="Default branch.")
    p.add_argument("--dry-run", action="store_true", help="Print the plan as JSON; run nothing.")
    a = p.parse_args(list(argv))
    payload = _event_payload(env)
    repo = payload.get("repository") or {}
    settings = Settings(
        specs=_words(a.specs),
        bench=a.bench.strip().rstrip("/"),
        base=a.base.strip(),
        pins=_words(a.pin),
        strict=a.strict,
        reports=Path(a.reports),
        asc=tuple(shlex.split(a.asc)),
        event=e("GITHUB_EVENT_NAME", ""),
        base_ref=e("GITHUB_BASE_REF", ""),
        before=a.before.strip() or str(payload.get("before") or ""),
        ref_name=a.branch.strip(),
        default_branch=a.default_branch.strip() or str(repo.get("default_branch") or ""),
        summary=Path(e("GITHUB_STEP_SUMMARY")) if e("GITHUB_STEP_SUMMARY") else None,
        outputs=Path(e("GITHUB_OUTPUT")) if e("GITHUB_OUTPUT") else None,
        annotate=e("GITHUB_ACTIONS", "") == "true",
    )
    return settings, a.dry_run


# ---------------------------------------------------------------- git
def git(*args: str, env: Mapping[str, str] | None = None) -> str:
    """Output of ``git ARGS``; a failure raises :class:`GateError` with git's own message."""
    try:
        proc = subprocess.run(["git", *args], capture_output=True, text=True, timeout=GIT_TIMEOUT, check=False, env=env)
    except FileNotFoundError:
        raise GateError("git is not installed") from None
    except subprocess.TimeoutExpired:
        raise GateError(f"git {' '.join(args)} took longer than {GIT_TIMEOUT:g} s") from None
    if proc.returncode != 0:
        lines = proc.stderr.strip().splitlines()
        raise GateError(f"git {' '.join(args)}: {lines[-1] if lines else f'exit {proc.returncode}'}")
    return proc.stdout


def commit_of(rev: str) -> str | None:
    """The commit ``rev`` names, or None when the checkout does not have it."""
    if not rev or rev.startswith("-"):
        return None
    try:
        return git("rev-parse", "--verify", "--quiet", "--end-of-options", f"{rev}^{{commit}}").strip() or None
    except GateError:
        return None


def merge_base(rev: str) -> str:
    try:
        return git("merge-base", rev, "HEAD").strip()
    except GateError:
        raise GateError(
            f"{rev} and HEAD have no merge base in this checkout: check out the whole history "
            "(actions/checkout with fetch-depth: 0)"
        ) from None


def _pathspecs(patterns: Sequence[str]) -> list[str]:
    return [f":(glob){p}" for p in patterns]


def files_at(rev: str | None, patterns: Sequence[str]) -> list[str]:
    """Files matching ``patterns`` in commit ``rev`` (None: the index, i.e. the checkout)."""
    if not patterns:
        return []
    if rev is None:
        out = git("ls-files", "-z", "--", *_pathspecs(patterns))
    else:  # ls-tree knows no glob pathspecs: list the commit's tree through a scratch index
        with tempfile.TemporaryDirectory(prefix="asc-gate-index-") as tmp:
            env = {**os.environ, "GIT_INDEX_FILE": str(Path(tmp) / "index")}
            git("read-tree", rev, env=env)
            out = git("ls-files", "-z", "--", *_pathspecs(patterns), env=env)
    return sorted(p for p in out.split("\0") if p)


@dataclass(frozen=True)
class FileChange:
    status: str  # A, M, D, R, T, C
    path: str
    old_path: str


def changes_since(base: str) -> list[FileChange]:
    """Files that differ between ``base`` and ``HEAD`` (renames detected)."""
    fields = git("diff", "--name-status", "-z", "--find-renames", base, "HEAD", "--").split("\0")
    out, i = [], 0
    while i < len(fields) and fields[i]:
        status = fields[i][0]
        if status in "RC":
            out.append(FileChange(status, fields[i + 2], fields[i + 1]))
            i += 3
        else:
            out.append(FileChange(status, fields[i + 1], fields[i + 1]))
            i += 2
    return out


# ---------------------------------------------------------------- the plan
@dataclass(frozen=True)
class Base:
    commit: str | None  # None: no base, every spec is new
    how: str  # in words, for the summary


def resolve_base(s: Settings) -> Base:
    """The commit to compare ``HEAD`` with (see the module docstring)."""
    if s.base:
        if commit_of(s.base) is None:
            raise GateError(f"the base revision {s.base!r} is not in this checkout (fetch-depth: 0?)")
        return Base(merge_base(s.base), f"merge base of `{s.base}` and `HEAD`")
    if s.event in PR_EVENTS:
        if not s.base_ref:
            raise GateError("a pull request without GITHUB_BASE_REF")
        for ref in (f"origin/{s.base_ref}", s.base_ref):
            if commit_of(ref) is not None:
                return Base(merge_base(ref), f"merge base of `{ref}` and `HEAD` (pull request)")
        raise GateError(f"the base branch origin/{s.base_ref} is not in this checkout (fetch-depth: 0)")
    if s.event == "push" or s.before:
        if s.before and not ZERO_SHA.match(s.before):
            if commit_of(s.before) is not None:
                return Base(merge_base(s.before), f"merge base of the pushed-over commit `{s.before[:12]}` and `HEAD`")
            why = f"the pushed-over commit {s.before[:12]} is not in this checkout (a force push?)"
        else:
            why = "first push of this branch"
        branch = s.default_branch
        if not branch or branch == s.ref_name:
            return Base(None, f"{why}: no base, every spec is new")
        for ref in (f"origin/{branch}", branch):
            if commit_of(ref) is not None:
                return Base(merge_base(ref), f"{why}: merge base of `{ref}` and `HEAD`")
        raise GateError(f"{why}, and the default branch origin/{branch} is not in this checkout (fetch-depth: 0)")
    return Base(None, f"no base for event {s.event!r}: every spec is new" if s.event else "no base: every spec is new")


def bench_dir(s: Settings, spec: str) -> str:
    """The bench directory of ``spec`` (``{spec}`` replaced by the spec's name without suffix)."""
    return s.bench.replace("{spec}", PurePosixPath(spec).stem) if s.bench else ""


def _in_bench(path: str, directory: str) -> bool:
    """True for a ``*.csv`` record directly in ``directory`` (git paths use ``/`` on every system)."""
    return bool(directory) and str(PurePosixPath(path).parent) == directory and path.lower().endswith(".csv")


@dataclass(frozen=True)
class SpecPlan:
    spec: str
    change: str  # new | modified | renamed from X | bench records changed | tool pin changed | unchanged
    old: str | None  # path of the spec at the base (None: nothing to compare)
    bench: str | None  # bench directory with records, or None

    @property
    def gated(self) -> bool:
        return self.change != "unchanged"

    @property
    def steps(self) -> tuple[str, ...]:
        if not self.gated:
            return ()
        return ("size",) + (("check",) if self.bench else ()) + (("diff",) if self.old else ())


@dataclass(frozen=True)
class Plan:
    base: Base
    specs: tuple[SpecPlan, ...]
    removed: tuple[str, ...]
    pin_changed: tuple[str, ...]

    def as_json(self) -> dict:
        return {
            "base": self.base.commit,
            "base_how": self.base.how,
            "pin_changed": list(self.pin_changed),
            "removed": list(self.removed),
            "specs": [
                {"spec": p.spec, "change": p.change, "old": p.old, "bench": p.bench, "steps": list(p.steps)}
                for p in self.specs
            ],
        }


def make_plan(s: Settings) -> Plan:
    base = resolve_base(s)
    head_specs = files_at(None, s.specs)
    if not head_specs:
        raise GateError(f"no spec file matches {' '.join(s.specs)!r} in this checkout")
    if base.commit is None:
        specs = tuple(SpecPlan(p, "new", None, _bench_of(s, p)) for p in head_specs)
        return Plan(base, specs, (), ())
    base_specs = set(files_at(base.commit, s.specs))
    changes = changes_since(base.commit)
    pinned = set(files_at(None, s.pins)) | set(files_at(base.commit, s.pins)) if s.pins else set()
    pin_changed = tuple(
        sorted({c.path for c in changes if c.path in pinned} | {c.old_path for c in changes if c.old_path in pinned})
    )
    by_path = {c.path: c for c in changes}
    plans = []
    for spec in head_specs:
        ch, bench = by_path.get(spec), _bench_of(s, spec)
        old = spec if spec in base_specs else None
        if ch is not None and ch.status in "RC" and ch.old_path in base_specs:
            change, old = f"renamed from {ch.old_path}", ch.old_path
        elif ch is not None and old is None:
            change = "new"
        elif ch is not None:
            change = "modified"
        elif any(_in_bench(c.path, bench_dir(s, spec)) or _in_bench(c.old_path, bench_dir(s, spec)) for c in changes):
            change, old = "bench records changed", None
        elif pin_changed:
            change, old = "tool pin changed", None
        else:
            change = "unchanged"
        plans.append(SpecPlan(spec, change, old, bench))
    removed = tuple(sorted(base_specs - set(head_specs) - {p.old for p in plans if p.old}))
    return Plan(base, tuple(plans), removed, pin_changed)


def _bench_of(s: Settings, spec: str) -> str | None:
    d = bench_dir(s, spec)
    return d if d and Path(d).is_dir() and any(p.suffix.lower() == ".csv" for p in Path(d).iterdir()) else None


# ---------------------------------------------------------------- running asc
@dataclass(frozen=True)
class AscRun:
    code: int
    stderr: str


def run_asc(asc: Sequence[str], args: Sequence[str]) -> AscRun:
    """Run ``asc ARGS``; exit codes outside 0-2 (a crash, a signal) are reported as 3."""
    try:
        proc = subprocess.run([*asc, *args], capture_output=True, text=True, timeout=ASC_TIMEOUT, check=False)
    except FileNotFoundError:
        raise GateError(f"cannot run {asc[0]!r}: is the tool installed (pip install of the pinned version)?") from None
    except subprocess.TimeoutExpired:
        return AscRun(EXIT_INTERNAL, f"asc {' '.join(args)} took longer than {ASC_TIMEOUT:g} s")
    return AscRun(verdict_code(proc.returncode), proc.stderr)


def verdict_code(returncode: int) -> int:
    """``asc``'s exit code as the gate reads it: 0, 1 and 2 as they are, anything else (3, a crash,
    a signal) an internal error."""
    return returncode if returncode in (EXIT_PASS, EXIT_FAIL, EXIT_INPUT) else EXIT_INTERNAL


STEP_TITLE = {"size": "Sheet (`asc size`)", "check": "Bench (`asc check`)", "diff": "Change (`asc diff`)"}


@dataclass
class StepResult:
    step: str
    args: tuple[str, ...]
    code: int
    markdown: str = ""
    stderr: str = ""
    junit: str = ""

    @property
    def cell(self) -> str:
        return {0: "✅ pass", 1: "❌ fail", 2: "⛔ bad input"}.get(self.code, "💥 internal error")


@dataclass
class SpecResult:
    plan: SpecPlan
    steps: list[StepResult] = field(default_factory=list)

    @property
    def code(self) -> int:
        return worst([r.code for r in self.steps])


def worst(codes: Sequence[int]) -> int:
    """The gate's exit code: an internal error before bad input before a failure before a pass."""
    for code in (EXIT_INTERNAL, EXIT_INPUT, EXIT_FAIL):
        if code in codes:
            return code
    return EXIT_PASS


def step_args(s: Settings, p: SpecPlan, step: str, base: str | None) -> list[str]:
    strict = ["--strict"] if s.strict else []
    if step == "size":
        return ["size", p.spec, *strict]
    if step == "check":
        return ["check", p.bench, "--config", p.spec, *strict]
    bench = ["--bench", p.bench] if p.bench else []
    return ["diff", f"{base}:{p.old}", p.spec, *bench, *strict]


def run_step(s: Settings, p: SpecPlan, step: str, base: str | None, scratch: Path, name: str = "") -> StepResult:
    """One ``asc`` step on one spec: the JUnit file, then (unless the input is bad) the Markdown.
    ``name`` is the spec's file-name part (``configs-x.yaml``)."""
    args = step_args(s, p, step, base)
    name = name or _own("output/escape").file_name(p.spec.replace("/", "-"))
    junit = s.reports / f"{name}.{step}.xml"
    first = run_asc(s.asc, [*args, "--format", "junit", "-o", str(junit)])
    log(f"asc {shlex.join(args)} --format junit -o {junit}: exit {first.code}")
    result = StepResult(step, tuple(args), first.code, stderr=first.stderr, junit=str(junit))
    if first.code in (EXIT_PASS, EXIT_FAIL):
        md = scratch / f"{name}.{step}.md"
        second = run_asc(s.asc, [*args, "--format", "markdown", "-o", str(md)])
        if second.code != first.code:  # the same input judged twice must agree
            result.code, result.stderr = worst([first.code, second.code, EXIT_INTERNAL]), second.stderr
            result.stderr += f"\nthe markdown run exited {second.code}, the junit run {first.code}"
        elif md.exists():
            result.markdown = md.read_text(encoding="utf-8")
    return result


def log(line: str) -> None:
    print(line, flush=True)


def annotate(s: Settings, level: str, title: str, message: str, path: str | None = None) -> None:
    """A line in the log; on GitHub also an annotation (``::error``)."""
    if s.annotate:
        where = f"file={path}," if path else ""
        text = message.replace("%", "%25").replace("\r", "%0D").replace("\n", "%0A")
        print(f"::{level} {where}title={title}::{text}", flush=True)
    else:
        print(f"{level}: {title}: {message}", file=sys.stderr, flush=True)


def report_step(s: Settings, p: SpecPlan, r: StepResult) -> None:
    command = f"asc {r.step} on {p.spec}"
    if r.code == EXIT_FAIL:
        annotate(s, "error", "spec gate", f"{command} fails: see the job summary", p.spec)
    elif r.code == EXIT_INPUT:
        errors = [ln for ln in r.stderr.splitlines() if ln.strip()] or ["(no message)"]
        annotate(s, "error", "bad input", f"{command} (exit 2): {errors[0]}", p.spec)
    elif r.code == EXIT_INTERNAL:
        annotate(
            s,
            "error",
            "asc internal error",
            f"{command} hit an internal error of asc-sizing (exit 3): a bug in the tool, not a verdict on the "
            "spec; report it with this log",
            p.spec,
        )
        if r.stderr.strip():
            print(r.stderr.rstrip(), file=sys.stderr, flush=True)


# ---------------------------------------------------------------- the summary
def _fence(text: str) -> str:
    return "```text\n" + text.strip().replace("```", "'''") + "\n```"


def _cell(p: SpecPlan, results: dict[str, StepResult], step: str) -> str:
    if step in results:
        return results[step].cell
    if step == "check":
        return "— no bench records"
    if not p.gated:
        return "—"
    return "— new: nothing to compare" if p.change == "new" else "— spec unchanged"


def summary_markdown(plan: Plan, results: list[SpecResult], version: str, code: int) -> str:
    verdict = {0: "PASS", 1: "FAIL", 2: "ERROR (bad input)", 3: "ERROR (internal error of asc)"}[code]
    out = [f"## Spec gate: {verdict}", ""]
    base = f"`{plan.base.commit[:12]}`, the " if plan.base.commit else ""
    out += [f"Base: {base}{plan.base.how}. Tool: {version}.", ""]
    if plan.pin_changed:
        out += [f"The tool pin changed ({', '.join(_code(p) for p in plan.pin_changed)}): every spec is gated.", ""]
    gated = [r for r in results if r.plan.gated]
    if gated:
        out += ["| Spec | Change | " + " | ".join(STEP_TITLE.values()) + " |", "|---|---|---|---|---|"]
        for r in gated:
            by_step = {x.step: x for x in r.steps}
            cells = " | ".join(_cell(r.plan, by_step, step) for step in STEP_TITLE)
            out.append(
                f"| {_code(r.plan.spec, table=True)} | {_own('output/escape').markdown(r.plan.change)} | {cells} |"
            )
        out.append("")
    else:
        out += ["No spec changed: nothing to gate.", ""]
    unchanged = [r.plan.spec for r in results if not r.plan.gated]
    if unchanged:
        out += ["Unchanged, not re-run: " + ", ".join(_code(p) for p in unchanged) + ".", ""]
    if plan.removed:
        out += ["Removed: " + ", ".join(_code(p) for p in plan.removed) + ".", ""]
    for r in gated:
        for x in r.steps:
            # inside an HTML block Markdown is not read: the name goes through the HTML escaper
            title = f"<code>{_own('output/escape').html(r.plan.spec)}</code>: asc {x.step} — {x.cell}"
            if x.code == EXIT_INPUT:
                body = _fence(x.stderr or "(no message)")
            elif x.code == EXIT_INTERNAL:
                body = (
                    "asc stopped on an internal error (exit 3): a bug in the tool, not a verdict on the spec. "
                    "Please report it with the job log.\n\n" + _fence(x.stderr[-4000:] or "(no message)")
                )
            else:
                body = x.markdown
            open_ = " open" if x.step == "diff" or x.code != EXIT_PASS else ""
            out += [f"<details{open_}><summary>{title}</summary>", "", body.strip(), "", "</details>", ""]
    return "\n".join(out)


def tool_version(asc: Sequence[str]) -> str:
    try:
        proc = subprocess.run([*asc, "--version"], capture_output=True, text=True, timeout=60, check=False)
    except (FileNotFoundError, subprocess.TimeoutExpired):
        raise GateError(f"cannot run {asc[0]!r}: is the tool installed (pip install of the pinned version)?") from None
    return proc.stdout.strip() or f"`{shlex.join(asc)}` (version unknown)"


def _append(path: Path | None, text: str) -> None:
    if path is not None:
        _own("io/outputs").append(path, text)


def _unique(names) -> list[str]:
    """``names`` with a number added to each repeat (two specs whose paths differ only in
    characters a file name does not keep)."""
    out: list[str] = []
    for n in names:
        k, name = 1, n
        while name.casefold() in {o.casefold() for o in out}:
            k += 1
            name = f"{n}-{k}"
        out.append(name)
    return out


def run_gate(s: Settings, plan: Plan) -> int:
    version = tool_version(s.asc) if any(p.gated for p in plan.specs) else "not needed"
    outputs, escape = _own("io/outputs"), _own("output/escape")
    reports = outputs.OutputDir(s.reports, "--reports")
    reports.create()
    names = dict(zip(plan.specs, _unique(escape.file_name(p.spec.replace("/", "-")) for p in plan.specs)))
    results = []
    with tempfile.TemporaryDirectory(prefix="asc-gate-") as scratch:
        for p in plan.specs:
            r = SpecResult(p)
            for step in p.steps:
                x = run_step(s, p, step, plan.base.commit, Path(scratch), names[p])
                report_step(s, p, x)
                r.steps.append(x)
            results.append(r)
    code = worst([r.code for r in results])
    text = summary_markdown(plan, results, version, code)
    if s.summary is None:
        sys.stdout.write(text)
    _append(s.summary, text)
    reports.write("summary.md", text)
    _append(s.outputs, f"verdict={['pass', 'fail', 'error', 'error'][code]}\nexit-code={code}\nreports={s.reports}\n")
    return code


def main(argv: Sequence[str] | None = None, env: Mapping[str, str] | None = None) -> int:
    env = os.environ if env is None else env
    s, dry_run = parse_settings(sys.argv[1:] if argv is None else argv, env)
    try:
        top = git("rev-parse", "--show-toplevel").strip()
        s = replace(s, reports=s.reports.absolute()) if Path.cwd().resolve() != Path(top).resolve() else s
        os.chdir(top)
        plan = make_plan(s)
        if dry_run:
            print(json.dumps(plan.as_json(), indent=2))
            return EXIT_PASS
        log(f"base: {plan.base.commit or '(none)'} ({plan.base.how})")
        return run_gate(s, plan)
    except GateError as err:
        annotate(s, "error", "spec gate misconfigured", str(err))
        _append(s.summary, f"## Spec gate: ERROR\n\n{err}\n")
        return EXIT_INPUT
    except _own("io/outputs").OutputError as err:  # a report that cannot be written
        annotate(s, "error", "spec gate cannot write its reports", str(err))
        return EXIT_INPUT


if __name__ == "__main__":
    sys.exit(main())
