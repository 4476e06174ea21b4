"""The spec gate of a spec repository (``asc_sizing/cli/ci_gate.py``, the logic of ``action.yml``), run
as the action runs it: by path, in a checkout of a git repository made here, with the environment
GitHub sets (GITHUB_EVENT_NAME, GITHUB_BASE_REF, the push's before commit, GITHUB_STEP_SUMMARY).

The repository (``origin``)::

    main:    c1 (alpha + its bench records, beta, tool pin) - c2 (beta loosened) - c3 (README) - c4 (pin bump)
    feature: c1 - f1 (alpha's torque override 585 -> 700 N*m, new spec gamma)

Table 4's bench record measures 665 N*m at 40 A: it covers 585 N*m, not 700 N*m.
"""

from __future__ import annotations

import json
import os
import shlex
import subprocess
import sys
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import pytest

from asc_sizing.cli.ci_gate import EXIT_INTERNAL, verdict_code, worst

ROOT = Path(__file__).resolve().parents[1]
REFERENCE = ROOT / "configs" / "reference.yaml"
TABLE4 = ROOT / "configs" / "bench" / "reference-table4.csv"
ZERO = "0" * 40
BENCH = "configs/bench/{spec}"
GIT_ENV = {
    "GIT_AUTHOR_NAME": "t",
    "GIT_AUTHOR_EMAIL": "t@example.invalid",
    "GIT_COMMITTER_NAME": "t",
    "GIT_COMMITTER_EMAIL": "t@example.invalid",
}


def git(cwd: Path, *args: str) -> str:
    env = {**os.environ, **GIT_ENV}
    return subprocess.run(["git", *args], cwd=cwd, env=env, check=True, capture_output=True, text=True).stdout.strip()


def commit(repo: Path, files: dict[str, str], message: str) -> str:
    for name, text in files.items():
        (repo / name).parent.mkdir(parents=True, exist_ok=True)
        (repo / name).write_text(text, encoding="utf-8")
    git(repo, "add", "-A")
    git(repo, "commit", "-q", "-m", message)
    return git(repo, "rev-parse", "HEAD")


@pytest.fixture(scope="module")
def origin(tmp_path_factory) -> dict[str, object]:
    repo = tmp_path_factory.mktemp("origin")
    git(repo, "init", "-q", "-b", "main")
    ref = REFERENCE.read_text(encoding="utf-8")
    shas = {"repo": repo}
    shas["c1"] = commit(
        repo,
        {
            "configs/alpha.yaml": ref,
            "configs/beta.yaml": ref,
            "configs/bench/alpha/table4.csv": TABLE4.read_text(encoding="utf-8"),
            "asc-sizing.txt": "asc-sizing==0.1.0\n",
            "README.md": "specs\n",
        },
        "c1",
    )
    git(repo, "checkout", "-q", "-b", "feature")
    tightened = ref.replace("value: 585 N*m", "value: 700 N*m", 1)
    assert tightened != ref
    shas["f1"] = commit(repo, {"configs/alpha.yaml": tightened, "configs/gamma.yaml": ref}, "f1")
    git(repo, "checkout", "-q", "main")
    loosened = ref.replace("max_length: 290 mm", "max_length: 300 mm", 1)
    assert loosened != ref
    shas["c2"] = commit(repo, {"configs/beta.yaml": loosened}, "c2")
    shas["c3"] = commit(repo, {"README.md": "specs of the program\n"}, "c3")
    shas["c4"] = commit(repo, {"asc-sizing.txt": "asc-sizing==0.2.0\n"}, "c4")
    return shas


@pytest.fixture
def checkout(origin, tmp_path):
    """``checkout(rev)``: a clone of ``origin`` at ``rev``, with ``origin/*`` like actions/checkout's."""

    def make(rev: str) -> Path:
        work = tmp_path / "work"
        git(tmp_path, "clone", "-q", str(origin["repo"]), str(work))
        git(work, "checkout", "-q", "--detach", rev)
        return work

    return make


@dataclass
class GateRun:
    code: int
    stdout: str
    stderr: str
    summary: str
    outputs: dict[str, str]

    def row(self, spec: str) -> list[str]:
        (line,) = [ln for ln in self.summary.splitlines() if ln.startswith(f"| `{spec}` |")]
        return [c.strip() for c in line.strip("|").split("|")]


def _gate_step() -> str:
    import yaml

    action = yaml.safe_load((ROOT / "action.yml").read_text(encoding="utf-8"))
    (step,) = [s for s in action["runs"]["steps"] if s.get("id") == "gate"]
    return step["run"]


GATE_STEP = _gate_step()  # python "$GITHUB_ACTION_PATH/asc_sizing/cli/ci_gate.py"


def _clean_env() -> dict[str, str]:
    """This process's environment without any GitHub or gate variable of its own."""
    base = {k: v for k, v in os.environ.items() if not k.startswith(("GITHUB_", "ASC_GATE_"))}
    return {**base, **GIT_ENV}


def run_gate(work: Path, env: dict[str, str], *args: str) -> GateRun:
    """Run the action's gate step as its shell runs it (bash, the action's checkout in
    GITHUB_ACTION_PATH), with ``python`` and ``asc`` of this venv first on PATH."""
    summary, outputs = work.parent / "summary.md", work.parent / "output.txt"
    full = {
        **_clean_env(),
        "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ.get('PATH', '')}",
        "GITHUB_STEP_SUMMARY": str(summary),
        "GITHUB_OUTPUT": str(outputs),
        "ASC_GATE_BENCH": BENCH,
        **env,
    }
    full["GITHUB_ACTION_PATH"] = str(ROOT)
    script = GATE_STEP + "".join(f" {shlex.quote(a)}" for a in args)
    proc = subprocess.run(["bash", "-c", script], cwd=work, env=full, capture_output=True, text=True, timeout=300)
    text = summary.read_text(encoding="utf-8") if summary.exists() else ""
    out = dict(ln.split("=", 1) for ln in outputs.read_text().splitlines()) if outputs.exists() else {}
    return GateRun(proc.returncode, proc.stdout, proc.stderr, text, out)


def plan(work: Path, env: dict[str, str], *args: str) -> dict:
    res = run_gate(work, env, "--dry-run", *args)
    assert res.code == 0, res.stderr
    doc = json.loads(res.stdout)
    doc["by_spec"] = {p["spec"]: p for p in doc["specs"]}
    return doc


PR = {"GITHUB_EVENT_NAME": "pull_request", "GITHUB_BASE_REF": "main"}


@pytest.mark.slow  # the whole gate: asc size, check and diff in subprocesses
def test_pull_request_tightened_and_new_specs_against_the_merge_base(origin, checkout):
    work = checkout(origin["f1"])
    # beta differs from the tip of main (c2 loosened it), not from the merge base c1
    assert git(work, "diff", "--stat", "origin/main", "HEAD", "--", "configs/beta.yaml")
    res = run_gate(work, PR)
    assert res.code == 1, res.stderr
    assert res.summary.startswith("## Spec gate: FAIL\n")
    assert f"Base: `{origin['c1'][:12]}`, the merge base of `origin/main` and `HEAD` (pull request)." in res.summary
    assert res.row("configs/alpha.yaml") == ["`configs/alpha.yaml`", "modified", "✅ pass", "❌ fail", "❌ fail"]
    assert res.row("configs/gamma.yaml") == [
        "`configs/gamma.yaml`",
        "new",
        "✅ pass",
        "— no bench records",
        "— new: nothing to compare",
    ]
    assert "Unchanged, not re-run: `configs/beta.yaml`." in res.summary
    # the changed requirement, with Table 4's 665 N*m against the new 700 N*m (margin -35 N*m)
    assert (
        "| front | Torque | min. 585 N*m at 40 A | min. 700 N*m at 40 A | +115 N*m (+19.7 %) | tightened | "
        "fail: measured 665 N*m in configs/bench/alpha/table4.csv:5, margin -35 N*m |"
    ) in res.summary
    reports = work / "asc-reports"
    assert sorted(p.name for p in reports.glob("*.xml")) == [
        "configs-alpha.yaml.check.xml",
        "configs-alpha.yaml.diff.xml",
        "configs-alpha.yaml.size.xml",
        "configs-gamma.yaml.size.xml",
    ]
    diff = ET.parse(reports / "configs-alpha.yaml.diff.xml").getroot()
    failed = [c.get("name") for c in diff.iter("testcase") if c.find("failure") is not None]
    assert failed == ["torque"]
    assert (reports / "summary.md").read_text(encoding="utf-8") == res.summary
    assert res.outputs == {"verdict": "fail", "exit-code": "1", "reports": "asc-reports"}
    assert "asc diff on configs/alpha.yaml fails" in res.stderr


@pytest.mark.slow  # a git scenario: repositories, clones and the gate in a subprocess
def test_push_that_leaves_every_spec_unchanged_passes_without_running_asc(origin, checkout):
    work = checkout(origin["c3"])
    res = run_gate(work, {"GITHUB_EVENT_NAME": "push", "ASC_GATE_BEFORE": origin["c2"]})
    assert res.code == 0, res.stderr
    assert "No spec changed: nothing to gate." in res.summary and "Tool: not needed." in res.summary
    assert "Unchanged, not re-run: `configs/alpha.yaml`, `configs/beta.yaml`." in res.summary
    assert "asc " not in res.stdout.replace("asc-reports", "")


@pytest.mark.slow  # a git scenario: repositories, clones and the gate in a subprocess
def test_first_push_of_a_branch_compares_with_the_default_branch(origin, checkout, tmp_path):
    work = checkout(origin["f1"])
    event = tmp_path / "event.json"  # GitHub's event payload: before and the default branch
    event.write_text(json.dumps({"before": ZERO, "repository": {"default_branch": "main"}}), encoding="utf-8")
    env = {"GITHUB_EVENT_NAME": "push", "GITHUB_REF_NAME": "feature", "GITHUB_EVENT_PATH": str(event)}
    doc = plan(work, env)
    assert doc["base"] == origin["c1"]
    assert doc["base_how"] == "first push of this branch: merge base of `origin/main` and `HEAD`"
    got = {s: (p["change"], p["steps"]) for s, p in doc["by_spec"].items()}
    assert got == {
        "configs/alpha.yaml": ("modified", ["size", "check", "diff"]),
        "configs/beta.yaml": ("unchanged", []),
        "configs/gamma.yaml": ("new", ["size"]),
    }


@pytest.mark.slow  # the whole gate: asc size, check and diff in subprocesses
def test_first_push_of_the_default_branch_sizes_and_checks_every_spec(origin, checkout):
    work = checkout(origin["c1"])
    env = {
        "GITHUB_EVENT_NAME": "push",
        "GITHUB_REF_NAME": "main",
        "ASC_GATE_BEFORE": ZERO,
        "ASC_GATE_DEFAULT_BRANCH": "main",
    }
    doc = plan(work, env)
    assert doc["base"] is None and doc["base_how"] == "first push of this branch: no base, every spec is new"
    assert {s: p["steps"] for s, p in doc["by_spec"].items()} == {
        "configs/alpha.yaml": ["size", "check"],
        "configs/beta.yaml": ["size"],
    }
    res = run_gate(work, {**env, "ASC_GATE_SPECS": "configs/beta.yaml"})  # one spec keeps the run short
    assert res.code == 0, res.stderr
    assert res.summary.startswith("## Spec gate: PASS\n")
    assert "Base: first push of this branch: no base, every spec is new." in res.summary
    assert res.row("configs/beta.yaml") == [
        "`configs/beta.yaml`",
        "new",
        "✅ pass",
        "— no bench records",
        "— new: nothing to compare",
    ]
    assert "**Verdict: PASS (all checks pass, 2 warning(s))**" in res.summary
    assert sorted(p.name for p in (work / "asc-reports").glob("*.xml")) == ["configs-beta.yaml.size.xml"]


@pytest.mark.slow  # a git scenario: repositories, clones and the gate in a subprocess
def test_a_tool_pin_change_regates_every_spec(origin, checkout):
    work = checkout(origin["c4"])
    env = {"GITHUB_EVENT_NAME": "push", "ASC_GATE_BEFORE": origin["c3"]}
    doc = plan(work, env, "--pin", "asc-sizing.txt")
    assert doc["pin_changed"] == ["asc-sizing.txt"]
    assert {s: (p["change"], p["steps"]) for s, p in doc["by_spec"].items()} == {
        "configs/alpha.yaml": ("tool pin changed", ["size", "check"]),
        "configs/beta.yaml": ("tool pin changed", ["size"]),
    }
    unpinned = plan(work, env)
    assert unpinned["pin_changed"] == [] and all(p["steps"] == [] for p in unpinned["specs"])
    # the same plan from the installed module, as another CI runs it (python -m asc_sizing.cli.ci_gate)
    full = {**_clean_env(), **env, "ASC_GATE_BENCH": BENCH}
    cmd = [sys.executable, "-m", "asc_sizing.cli.ci_gate", "--dry-run", "--pin", "asc-sizing.txt"]
    proc = subprocess.run(cmd, cwd=work, env=full, capture_output=True, text=True, check=True)
    assert json.loads(proc.stdout) == {k: v for k, v in doc.items() if k != "by_spec"}


@pytest.mark.slow  # a git scenario: repositories, clones and the gate in a subprocess
def test_bench_record_change_and_rename(origin, checkout):
    work = checkout(origin["c1"])
    git(work, "mv", "configs/beta.yaml", "configs/beta2.yaml")
    (work / "configs/bench/alpha/table4.csv").write_text(TABLE4.read_text() + "\n", encoding="utf-8")
    git(work, "commit", "-q", "-am", "rename, bench")
    doc = plan(work, {"ASC_GATE_BASE": origin["c1"]})
    got = {s: (p["change"], p["old"], p["steps"]) for s, p in doc["by_spec"].items()}
    assert got == {
        "configs/alpha.yaml": ("bench records changed", None, ["size", "check"]),
        "configs/beta2.yaml": ("renamed from configs/beta.yaml", "configs/beta.yaml", ["size", "diff"]),
    }
    assert doc["removed"] == []


@pytest.mark.slow  # the whole gate: asc size, check and diff in subprocesses
def test_a_broken_spec_is_bad_input_with_the_error_in_the_summary(origin, checkout):
    work = checkout(origin["c1"])
    spec = work / "configs" / "alpha.yaml"
    spec.write_text(spec.read_text().replace("sprung_mass: 1762 kg", "sprung_mass: 1762 m", 1), encoding="utf-8")
    git(work, "commit", "-q", "-am", "unit typo")
    res = run_gate(work, {"ASC_GATE_BASE": origin["c1"], "ASC_GATE_SPECS": "configs/alpha.yaml"})
    assert res.code == 2, res.stderr
    assert res.summary.startswith("## Spec gate: ERROR (bad input)\n")
    assert res.row("configs/alpha.yaml")[2:] == ["⛔ bad input"] * 3
    assert "error: configs/alpha.yaml:9:3: vehicle.sprung_mass: '1762 m' has dimension m" in res.summary
    assert res.outputs["verdict"] == "error"


@pytest.mark.slow  # a git scenario: repositories, clones and the gate in a subprocess
def test_an_internal_error_of_asc_is_exit_3_with_its_own_message(origin, checkout, tmp_path):
    crashing = tmp_path / "crashing_asc.py"  # an asc whose every command crashes the way exit 3 reports
    crashing.write_text(
        "import sys\n"
        "if sys.argv[1:] == ['--version']:\n    print('asc-sizing 0.0.0'); sys.exit(0)\n"
        "print('Traceback (most recent call last):\\nZeroDivisionError: float division by zero', file=sys.stderr)\n"
        "sys.exit(3)\n",
        encoding="utf-8",
    )
    work = checkout(origin["f1"])
    env = {**PR, "ASC_GATE_ASC": f"{sys.executable} {crashing}", "GITHUB_ACTIONS": "true"}
    res = run_gate(work, env)
    assert res.code == 3
    assert res.summary.startswith("## Spec gate: ERROR (internal error of asc)\n")
    assert res.row("configs/alpha.yaml")[2:] == ["💥 internal error"] * 3
    assert "a bug in the tool, not a verdict on the spec" in res.summary and "ZeroDivisionError" in res.summary
    assert (
        "::error file=configs/alpha.yaml,title=asc internal error::asc size on configs/alpha.yaml hit an internal "
        "error of asc-sizing (exit 3)"
    ) in res.stdout


@pytest.mark.slow  # a git scenario: repositories, clones and the gate in a subprocess
def test_a_checkout_without_the_base_branch_is_a_clear_misconfiguration(origin, checkout):
    work = checkout(origin["f1"])
    res = run_gate(work, {"GITHUB_EVENT_NAME": "pull_request", "GITHUB_BASE_REF": "release"})
    assert res.code == 2
    assert "origin/release is not in this checkout (fetch-depth: 0)" in res.summary


def test_exit_codes_outside_the_contract_are_internal_errors():
    assert [verdict_code(c) for c in (0, 1, 2, 3, 4, -11, 139)] == [0, 1, 2, 3, 3, 3, 3]
    assert worst([0, 1, 2]) == 2 and worst([1, 3, 2]) == EXIT_INTERNAL and worst([]) == 0
