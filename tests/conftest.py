"""Shared fixtures: run the ``asc`` CLI in-process, write modified copies of the reference spec."""

from __future__ import annotations

import contextlib
import importlib.util
import os
import re
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import pytest
import typer.testing
from typer.testing import CliRunner

from asc_sizing.cli import app

ROOT = Path(__file__).resolve().parents[1]
REFERENCE_YAML = ROOT / "configs" / "reference.yaml"
EMBEDDED_YAML = ROOT / "asc_sizing" / "data" / "reference.yaml"
REPORT_FIGURES = (
    "fig04-target-roll",
    "fig07-actuator-torques",
    "fig08-active-torque",
    "fig10-jerk",
    "fig12-13-motor-front",
    "fig12-13-motor-rear",
    "fig15-torque-rate-front",
    "fig15-torque-rate-rear",
    "fig16-frequency-response-front",
    "fig16-frequency-response-rear",
    "fig21-current-reduction-front",
    "fig21-current-reduction-rear",
    "fig22-roll-lateral-acceleration",
    "fig23-current-reduction-vehicle",
    "fig24-power-road-classes",
)  # every figure of a spec, by file name (bench overlays and fleet figures aside)
DRIVE_FIGURES = REPORT_FIGURES[-3:]  # the vehicle in the loop: specs with both actuators only
FLEET_FIGURES = ("fig05-fleet-lateral-acceleration", "fig09-fleet-steering-rate", "fig10-fleet-jerk")


def needs(*modules: str) -> pytest.MarkDecorator:
    """A mark that skips the test (or, as ``pytestmark``, the module) when one of ``modules`` is not
    installed. It looks them up without importing them, so that collecting the tests stays light:
    matplotlib, scipy, pyarrow and the like are imported by the tests that use them."""
    missing = [m for m in modules if importlib.util.find_spec(m) is None]
    return pytest.mark.skipif(bool(missing), reason=f"not installed: {', '.join(missing)}")


def svg_texts(svg: str) -> list[str]:
    """Every text of an SVG drawn by matplotlib, in drawing order: ``<text>`` elements where the
    text is kept as text (``svg.fonttype = "none"``), else the comment matplotlib writes before the
    glyph paths of each text (``svg.fonttype = "path"``)."""
    import html

    found = re.findall(r"<text\b[^>]*>(.*?)</text>|<!-- (.*?) -->", svg, flags=re.S)
    return [html.unescape(re.sub(r"<[^>]+>", "", a or b)).strip() for a, b in found]


@dataclass(frozen=True)
class CliResult:
    """Outcome of one CLI run: exit code and the two output streams kept apart."""

    exit_code: int
    stdout: str
    stderr: str

    @property
    def output(self) -> str:
        return self.stdout + self.stderr

    def error_lines(self) -> list[str]:
        return [line for line in self.stderr.splitlines() if line.startswith("error: ")]


def _build_command_once(get_command):
    """typer's ``CliRunner.invoke(app)`` builds the Click command from the app's functions on every
    call (about 10 ms); the tests build it once. The command object is the one ``asc`` itself runs."""
    built = {}

    def cached(typer_app):
        if id(typer_app) not in built:
            built[id(typer_app)] = (typer_app, get_command(typer_app))
        return built[id(typer_app)][1]

    return cached


if hasattr(typer.testing, "_get_command"):  # the name typer.testing has used since its first release
    typer.testing._get_command = _build_command_once(typer.testing._get_command)


def invoke(args: Sequence[object]) -> CliResult:
    """Run ``asc ARGS`` in this process.

    The installed Typer's ``CliRunner`` always captures stdout and stderr separately
    (``result.stdout`` / ``result.stderr``; ``result.output`` is the interleaved mix). An exception
    that escapes the command is re-raised here, so a test sees the real error instead of a bare
    exit code 1; ``SystemExit`` (``typer.Exit``) is the normal way out and only sets the code.
    """
    result = CliRunner().invoke(app, [str(a) for a in args], catch_exceptions=True)
    if result.exception is not None and not isinstance(result.exception, SystemExit):
        raise result.exception
    return CliResult(result.exit_code, result.stdout, result.stderr)


@pytest.fixture(scope="session", autouse=True)
def _private_sheet_cache(tmp_path_factory):
    """``asc size`` caches sheets; the tests use a cache directory of their own."""
    old = os.environ.get("ASC_CACHE_DIR")
    os.environ["ASC_CACHE_DIR"] = str(tmp_path_factory.mktemp("asc-cache"))
    yield
    if old is None:
        os.environ.pop("ASC_CACHE_DIR", None)
    else:
        os.environ["ASC_CACHE_DIR"] = old


@pytest.fixture
def run_cli() -> Callable[[Sequence[object]], CliResult]:
    """``run_cli(["size", path, "--format", "json"])`` -> :class:`CliResult`."""
    return invoke


@pytest.fixture(scope="session")
def reference_text() -> str:
    return REFERENCE_YAML.read_text(encoding="utf-8")


def line_of(text: str, needle: str) -> int:
    """1-based number of the only line of ``text`` that contains ``needle``."""
    hits = [i for i, line in enumerate(text.splitlines(), start=1) if needle in line]
    assert len(hits) == 1, f"{needle!r} is on lines {hits}, expected exactly one"
    return hits[0]


@dataclass(frozen=True)
class WrittenConfig:
    path: Path
    text: str

    def line_of(self, needle: str) -> int:
        return line_of(self.text, needle)


@pytest.fixture
def write_config(tmp_path, reference_text) -> Callable[..., WrittenConfig]:
    """Write a copy of the reference spec with text substitutions into ``tmp_path``.

    ``write_config({"sprung_mass: 1762 kg": "sprung_mass: 1762 m"})`` replaces the first
    occurrence of each key (front before rear where both axles share a line) and fails the test if
    a key does not occur, so a reference edit cannot silently turn a test into a no-op. Editing
    the text rather than re-dumping the data keeps every other line where it was, so expected
    line numbers can be read off the written text. ``regex=True`` treats the keys as patterns
    (``re.MULTILINE``), e.g. to delete a whole line.
    """

    def write(
        replacements: Mapping[str, str] | None = None,
        *,
        text: str | bytes | None = None,
        name: str = "spec.yaml",
        regex: bool = False,
    ) -> WrittenConfig:
        path = tmp_path / name
        if isinstance(text, bytes):
            path.write_bytes(text)
            return WrittenConfig(path, text.decode("utf-8", "replace"))
        body = reference_text if text is None else text
        for old, new in (replacements or {}).items():
            if regex:
                body, n = re.subn(old, new, body, count=1, flags=re.MULTILINE)
                assert n == 1, f"pattern {old!r} not found in the spec"
            else:
                assert old in body, f"{old!r} not found in the spec"
                body = body.replace(old, new, 1)
        path.write_text(body, encoding="utf-8")
        return WrittenConfig(path, body)

    return write


@contextlib.contextmanager
def one_cpu():
    """Within: the figure commands draw in this process. With two CPUs they fork two workers,
    and forking the test process (hundreds of MB) costs more CPU than the parallel drawing saves
    on a loaded machine; the slow tier's reports and figure sets keep the forked path."""
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(os, "cpu_count", lambda: 1)
        yield


def _sized(path: Path | None):
    from asc_sizing.schema.loader import load_config
    from asc_sizing.sheet.build import build_sheet

    cfg, shown, raw = load_config(path)
    return cfg, shown, raw, build_sheet(cfg, shown, raw)


@pytest.fixture(scope="session")
def embedded_sheet():
    """The embedded reference spec (what ``asc size`` sizes without an argument) and its sheet,
    built once per session: ``(cfg, path, raw, sheet)``. Specs and sheets are immutable."""
    return _sized(None)


@pytest.fixture(scope="session")
def reference_sheet():
    """``configs/reference.yaml`` (the embedded bytes under their own path) and its sheet, built
    once per session: ``(cfg, path, raw, sheet)``."""
    return _sized(REFERENCE_YAML)


@pytest.fixture(scope="session")
def bench_report(tmp_path_factory) -> Path:
    """``asc report`` of the reference spec with the shipped example traces (every figure kind),
    made once per test session. ``--no-model``: the gear identification is left out here (its
    fit costs seconds); ``test_report.py`` has a slow test of the report with it."""
    out = tmp_path_factory.mktemp("report") / "report.html"
    with one_cpu():
        r = invoke(
            ["report", REFERENCE_YAML, "--bench", ROOT / "configs" / "bench" / "examples", "--no-model", "-o", out]
        )
    assert r.exit_code == 0, r.output
    return out


def assert_input_error(res, path, *, line=None, field=None, message=None, count=1):
    """Exit 2, nothing on stdout, ``count`` error lines; the first names file, line, field, message."""
    assert res.exit_code == 2, res.output
    assert "Traceback" not in res.output
    assert res.stdout == ""
    errors = res.error_lines()
    assert len(errors) == count, res.stderr
    first = errors[0]
    assert f"error: {path}" in first
    if line is not None:
        assert f"{path}:{line}:" in first, f"expected line {line} in {first!r}"
    if field is not None:
        assert f": {field}: " in first, f"expected field {field!r} in {first!r}"
    if message is not None:
        assert message in first, f"expected {message!r} in {first!r}"
    return first
