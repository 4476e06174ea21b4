"""The installation lines of the README and the docs work as written: every ``pip install`` names
this repository (the tool is on no package index) with extras that exist, and every revision the
docs pin (a git URL's ``@rev``, the action's ``@rev``, the hooks' ``rev:``) is a tag or commit
this repository carries and the release of this version."""

from __future__ import annotations

import re
import shlex
import subprocess
from pathlib import Path

import pytest

try:
    import tomllib
except ModuleNotFoundError:  # Python 3.10
    tomllib = pytest.importorskip("tomli")

ROOT = Path(__file__).resolve().parents[1]
DOCS = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md")), ROOT / "action.yml"]
PROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
EXTRAS = set(PROJECT["optional-dependencies"])
OTHER_PACKAGES = {"pre-commit"}  # packages of an index that the docs install beside the tool
GIT_URL = re.compile(r"git\+https://github\.com/ORG/asc-sizing(?:\.git)?@([^\s'\"`,)]+)")
ACTION = re.compile(r"uses:\s*ORG/asc-sizing@([^\s'\"`]+)")
HOOK_REV = re.compile(r"repo:\s*https://github\.com/ORG/asc-sizing\s*\n\s*rev:\s*([^\s#]+)")


def _install_commands() -> list[tuple[str, str]]:
    """``(file, command)`` of every ``pip install ...`` in the docs (code spans and blocks)."""
    out = []
    for path in DOCS:
        for line in path.read_text(encoding="utf-8").splitlines():
            for m in re.finditer(r"pip install ([^`#\n]*)", line):
                out.append((path.name, m.group(1).strip().rstrip(")").strip()))
    return out


def _extras(spec: str) -> set[str]:
    m = re.search(r"\[([^\]]*)\]", spec)
    return {e.strip() for e in m.group(1).split(",")} if m else set()


def test_every_pip_install_names_this_repository_with_extras_it_has():
    commands = _install_commands()
    assert len(commands) >= 10  # the README's Install section alone has nine
    for where, cmd in commands:
        if cmd.startswith(("--disable-pip-version-check", "-r", "pre-commit")) or "$" in cmd:
            continue  # the action's own steps, a pin file, the pre-commit tool
        words = shlex.split(cmd)
        words = [w for w in words if w != "-e"]
        for spec in words:
            if spec in OTHER_PACKAGES:
                continue
            name = spec.split("[")[0].split("@")[0].strip()
            assert name in (".", "asc-sizing"), (where, cmd)
            if name == "asc-sizing":  # no index carries it: only a URL installs it
                assert GIT_URL.search(spec) or "releases/download" in spec, (where, cmd)
            assert _extras(spec) <= EXTRAS, (where, cmd, _extras(spec) - EXTRAS)


def test_the_install_section_lists_every_extra():
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    section = text[text.index("## Install") : text.index("## Example")]
    listed = set().union(*(_extras(c) for c in re.findall(r"pip install -e '([^']+)'", section)))
    assert listed >= EXTRAS - {"test"}


def _pins() -> list[tuple[str, str]]:
    out = []
    for path in DOCS:
        text = path.read_text(encoding="utf-8")
        for rx in (GIT_URL, ACTION, HOOK_REV):
            out += [(path.name, m.group(1)) for m in rx.finditer(text)]
    return out


def test_the_pins_name_the_release_of_this_version():
    from asc_sizing import __version__

    assert __version__ == PROJECT["version"]
    pins = _pins()
    assert {p for _, p in pins if not p.startswith("<")} == {f"v{__version__}"}, pins
    assert {w for w, _ in pins} >= {"README.md", "ci.md"}


def test_every_pinned_revision_exists_in_the_repository():
    """A pin the repository does not carry fails here: create the release tag (``git tag -a
    v<version>``) on the commit that releases this version."""
    try:
        inside = subprocess.run(
            ["git", "-C", str(ROOT), "rev-parse", "--is-inside-work-tree"], capture_output=True, text=True
        )
    except OSError:
        pytest.skip("git is not installed")
    if inside.returncode != 0 or inside.stdout.strip() != "true":
        pytest.skip("not a git checkout (an unpacked source tree)")
    tags = subprocess.run(["git", "-C", str(ROOT), "tag", "--list"], capture_output=True, text=True)
    if not tags.stdout.strip():
        pytest.skip("a checkout that carries no tags (a shallow or single-branch clone fetches none)")
    missing = []
    for where, rev in _pins():
        if rev.startswith("<"):
            continue  # a placeholder the text explains (<commit hash>)
        res = subprocess.run(
            ["git", "-C", str(ROOT), "rev-parse", "--verify", "--quiet", "--end-of-options", f"{rev}^{{commit}}"],
            capture_output=True,
        )
        if res.returncode != 0:
            missing.append(f"{where}: {rev}")
    assert missing == [], f"pinned revisions this repository does not carry: {sorted(set(missing))}"


def test_the_gate_tells_the_spec_repository_to_ignore_its_reports():
    text = (ROOT / "docs" / "ci.md").read_text(encoding="utf-8")
    assert "# .gitignore of the spec repository\nasc-reports/" in text


def test_the_installed_distribution_declares_the_extras_the_docs_name():
    """What pip reads: the metadata of the installed tool (``pip install -e .`` made it from
    pyproject.toml) provides every extra an install line asks for, with its packages."""
    from importlib import metadata

    meta = metadata.metadata("asc-sizing")
    provided = set(meta.get_all("Provides-Extra") or ())
    asked = set().union(*(_extras(cmd) for _, cmd in _install_commands()))
    assert asked <= provided, asked - provided
    requires = metadata.requires("asc-sizing") or []
    assert any(r.startswith("markdown-it-py") and 'extra == "plot"' in r for r in requires)
