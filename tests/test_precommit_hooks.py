"""The pre-commit hooks (``.pre-commit-hooks.yaml``): ``pre-commit try-repo`` on a commit of this
repository runs ``asc-size`` on the staged specs of a spec repository; ``asc-check`` directly."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from asc_sizing.cli import precommit

ROOT = Path(__file__).resolve().parents[1]
REFERENCE = ROOT / "configs" / "reference.yaml"
GIT_ENV = {
    "GIT_AUTHOR_NAME": "t",
    "GIT_AUTHOR_EMAIL": "t@x.invalid",
    "GIT_COMMITTER_NAME": "t",
    "GIT_COMMITTER_EMAIL": "t@x.invalid",
}
HOOK_REPO_FILES = ("pyproject.toml", "README.md", ".pre-commit-hooks.yaml", "asc_sizing")


def git(cwd: Path, *args: str) -> None:
    subprocess.run(["git", *args], cwd=cwd, env={**os.environ, **GIT_ENV}, check=True, capture_output=True)


def test_manifest_is_valid_for_pre_commit_and_names_real_entry_points():
    from pre_commit.clientlib import load_manifest

    hooks = {h["id"]: h for h in load_manifest(ROOT / ".pre-commit-hooks.yaml")}
    assert set(hooks) == {"asc-size", "asc-check"}
    for hook in hooks.values():
        assert hook["language"] == "python"
        python, dash_m, module, sub = hook["entry"].split()
        assert (python, dash_m, module) == ("python", "-m", "asc_sizing.cli.precommit") and sub in ("size", "check")
    assert yaml.safe_load((ROOT / ".pre-commit-hooks.yaml").read_text())[0]["id"] == "asc-size"


@pytest.mark.slow  # about 13 s on an idle machine: pre-commit builds a virtualenv and pip-installs the tool
def test_try_repo_runs_asc_size_on_the_staged_specs(tmp_path):
    hook_repo = tmp_path / "hooks"
    hook_repo.mkdir()
    for name in HOOK_REPO_FILES:
        src = ROOT / name
        if src.is_dir():
            shutil.copytree(src, hook_repo / name, ignore=shutil.ignore_patterns("__pycache__"))
        else:
            shutil.copy2(src, hook_repo / name)
    git(hook_repo, "init", "-q")
    git(hook_repo, "add", "-A")
    git(hook_repo, "commit", "-q", "-m", "hooks")

    specs = tmp_path / "specs"
    (specs / "configs").mkdir(parents=True)
    ref = REFERENCE.read_text(encoding="utf-8")
    (specs / "configs" / "good.yaml").write_text(ref, encoding="utf-8")
    (specs / "configs" / "bad.yaml").write_text(ref.replace("sprung_mass: 1762 kg", "sprung_mass: 1762 m", 1))
    (specs / "configs" / "unstaged.yaml").write_text("not: [a spec\n", encoding="utf-8")
    git(specs, "init", "-q")
    git(specs, "add", "configs/good.yaml", "configs/bad.yaml")

    env = {
        **os.environ,
        **GIT_ENV,
        "PRE_COMMIT_HOME": str(tmp_path / "pre-commit-home"),
        "PIP_DISABLE_PIP_VERSION_CHECK": "1",
    }
    if sys.version_info < (3, 12):  # virtualenv seeds setuptools there: build the tool without an isolated env
        env["PIP_NO_BUILD_ISOLATION"] = "1"
    pre_commit = [sys.executable, "-m", "pre_commit"]
    proc = subprocess.run(
        [*pre_commit, "try-repo", str(hook_repo), "asc-size"],
        cwd=specs,
        env=env,
        capture_output=True,
        text=True,
        timeout=600,
    )
    out = proc.stdout + proc.stderr
    assert proc.returncode == 1, out
    assert "- hook id: asc-size" in out and "- exit code: 2" in out
    assert "error: configs/bad.yaml:9:3: vehicle.sprung_mass: '1762 m' has dimension m, expected kg" in out
    assert "configs/bad.yaml: bad input (exit 2)" in out and "configs/good.yaml: pass" in out
    assert "unstaged.yaml" not in out


@pytest.mark.slow  # three asc processes (about 1.3 s of CPU)
def test_asc_check_hook_judges_the_staged_bench_records(tmp_path, capsys):
    # Table 4 style record: 560 N*m at 40 A against the reference's min. 585 N*m
    record = tmp_path / "torque.csv"
    record.write_text("id,value,unit,condition\ntorque,560,N*m,40 A\n", encoding="utf-8")
    assert precommit.main(["check", str(record), "--config", str(REFERENCE)]) == 1
    out = capsys.readouterr().out
    assert "Min. 585 N*m" in out and "560 N*m" in out and f"{record}: fail (exit 1)" in out
    record.write_text("id,value,unit,condition\ntorque,600,N*m,40 A\n", encoding="utf-8")
    assert precommit.main(["check", str(record), "--config", str(REFERENCE)]) == 0
    assert capsys.readouterr().out == f"{record}: pass\n"
    assert precommit.main(["check", str(record)]) == 2
    assert "args: [--config, configs/NAME.yaml]" in capsys.readouterr().out
    assert precommit.main(["size"]) == 0  # nothing staged
