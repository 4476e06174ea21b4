"""The contract of every command, generated from the CLI itself: the commands and their file
parameters are found through typer's click tree (``typer.main.get_command(app)``), and the attack
matrix runs on each, so a command added later is covered the day it is added.

* every command is an :class:`~asc_sizing.cli._runtime.AscCommand` and declares each file it reads
  or writes with the parameter kinds of :mod:`asc_sizing.cli.params` (a plain ``Path`` option, or
  a parameter named like a file that is neither, fails here);
* an output over each input (also through a symbolic link), a FIFO as each input (also inside a
  directory where a directory is taken), a missing output directory, an output directory that is
  a file: exit 2 before any work, inputs untouched, nothing read from the FIFO, nothing created;
* hostile characters (``"<>&'``, a newline, ``..``) in the name of every input that can reach
  Markdown, JUnit, JSON, HTML or SVG: escaped where they land, on stdout and in every HTML, SVG
  and XML file the run writes (cheap commands here, every command and format under ``-m slow``);
* under ``-m slow``, a full run of every command with each output a symbolic link (written
  through) and an existing file (its mode kept), each output directory holding a file it replaces.
"""

from __future__ import annotations

import json
import os
import re
import stat
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
import typer.main
from io_samples import ROOT, no_reader, write_log, write_spec, write_trace

from asc_sizing.cli import app
from asc_sizing.cli._runtime import AscCommand, option_name
from asc_sizing.cli.params import InputPath, OutputDirectory, OutputPath, Quantity, param_kind


def _commands(group=None, prefix=()):
    group = group or typer.main.get_command(app)
    for name, cmd in sorted(group.commands.items()):
        if hasattr(cmd, "commands"):
            yield from _commands(cmd, (*prefix, name))
        else:
            yield (*prefix, name), cmd


COMMANDS = dict(_commands())

# ---------------------------------------------------------------- what the matrix feeds in
# a sample file of each kind of input (name, writer); a new kind needs its sample here
SAMPLES = {
    "spec": ("spec.yaml", write_spec),
    "bench": ("step.csv", write_trace),  # a recorded trace: every bench output (the --plot overlay too) has data
    "profile": ("rig.yaml", lambda p: write_spec(p, "configs/bench/profiles/german-rig.yaml")),
    "fragment": ("targets.yaml", lambda p: p.write_text("targets:\n  design_steering_rate: 150 deg/s\n") and p),
    "log": ("log.csv", write_log),
    "fleet": ("fleet.csv", write_log),
}
# required values that are not files (a choice is taken from its choices), and options a command
# needs though typer does not mark them required; a new command with such an option needs it here
REQUIRED_VALUES = {
    ("explore", "--vary"): lambda tmp: ["vehicle.sprung_mass=1500:2000"],
    ("figures", "--output-dir"): lambda tmp: [tmp / "out" / "figures"],
}
# how a command runs cheaply and completely, for the full runs
RUN_OPTIONS = {
    ("explore",): ["--points", "3"],
    ("tolerance",): ["--samples", "64", "--sobol-base", "16"],
    ("check",): ["--no-model"],
    ("report",): ["--no-model"],
    ("usage", "run"): ["--bootstrap", "10"],
    ("usage", "synth"): ["--vehicles", "1", "--hours", "0.02"],
    ("drive",): ["--python"],
    ("simulate",): [],
    ("figures",): [],
    ("motor",): [],
    ("schema",): [],
}
# inputs a full run needs beyond the samples: parameter name -> file of the repository
RUN_INPUTS = {("tolerance",): {"config": "configs/tolerances.yaml"}, ("drive",): {"log": None}}
# the name of a member of a directory input of each kind (what the command looks for in it)
IN_DIRECTORY = {"bench": "step.csv", "fleet": "part-0.parquet"}
FILE_WORDS = re.compile(
    r"(^|_)(file|path|dir|directory|output|out|config|spec|bench|log|logs|plot|targets|report|figures)($|_)"
)


def _params(cmd, kind):
    return [p for p in cmd.params if isinstance(param_kind(p), kind) and not p.hidden]


def _choices(p):
    desc = getattr(p, "type_descriptor", None)
    if desc is not None and desc.is_choice:
        return [getattr(c, "value", c) for c in desc.choices]
    return list(getattr(getattr(p, "type", None), "choices", []) or [])


def _is_argument(p) -> bool:
    return getattr(p, "param_type_name", "") == "argument"


def _args_for(p, value) -> list[str]:
    return [str(value)] if _is_argument(p) else [option_name(p), str(value)]


def _sample(kind: str, directory: Path, name: str | None = None) -> Path:
    default, write = SAMPLES[kind]
    directory.mkdir(parents=True, exist_ok=True)
    path = directory / (name or default)
    write(path)
    return path


def _invocation(name, cmd, tmp: Path, given: dict) -> list[str]:
    """The command line of ``cmd`` with ``given`` (param -> value) and a value for every other
    required parameter; arguments in their declared order."""
    args: list[str] = list(name)
    (tmp / "out").mkdir(exist_ok=True)
    for p in cmd.params:
        if p in given:
            args += _args_for(p, given[p])
            continue
        needed = REQUIRED_VALUES.get((name[-1], option_name(p)))
        if needed is not None:
            for value in needed(tmp):
                args += _args_for(p, value)
            continue
        if not p.required:
            continue
        kind = param_kind(p)
        if isinstance(kind, InputPath):
            args += _args_for(p, _sample(kind.kind, tmp / "in"))
        elif isinstance(kind, OutputPath):
            args += _args_for(p, tmp / "out" / f"result{(kind.suffixes or ('.txt',))[0]}")
        elif isinstance(kind, OutputDirectory):
            args += _args_for(p, tmp / "out" / "dir")
        elif _choices(p):
            args += _args_for(p, _choices(p)[0])
        else:
            raise AssertionError(f"asc {' '.join(name)}: add an example value of {option_name(p)} to REQUIRED_VALUES")
    return args


def _pairs(kind_a, kind_b=None):
    out = []
    for name, cmd in COMMANDS.items():
        for a in _params(cmd, kind_a):
            for b in _params(cmd, kind_b) if kind_b else [None]:
                out.append(
                    pytest.param(
                        name,
                        a.name,
                        b.name if b else None,
                        id=f"{' '.join(name)}:{a.name}" + (f":{b.name}" if b else ""),
                    )
                )
    return out


def _param(cmd, pname):
    return next(p for p in cmd.params if p.name == pname)


def _suffix(p) -> str:
    kind = param_kind(p)
    return (kind.suffixes or (".txt",))[0]


# ---------------------------------------------------------------- the CLI is fully described
def test_every_command_declares_its_files_with_the_gate_kinds():
    assert len(COMMANDS) >= 13
    for name, cmd in COMMANDS.items():
        assert isinstance(cmd, AscCommand), f"{' '.join(name)} is not an AscCommand (add it with @app.command)"
        for p in cmd.params:
            kind = param_kind(p)
            desc = getattr(p, "type_descriptor", None)
            if desc is not None and desc.is_path:
                pytest.fail(f"asc {' '.join(name)} {p.name}: a plain Path; declare it with cli/params.py")
            if FILE_WORDS.search(p.name) and not isinstance(kind, (InputPath, OutputPath, OutputDirectory)):
                pytest.fail(f"asc {' '.join(name)} {p.name}: looks like a file but is no input or output kind")
            if isinstance(kind, InputPath):
                assert kind.kind in SAMPLES, f"asc {' '.join(name)} {p.name}: add a sample of kind {kind.kind!r}"
                assert not kind.directories or kind.kind in IN_DIRECTORY, f"{kind.kind}: add to IN_DIRECTORY"
            if p.required and kind is None and not _choices(p):
                assert (name[-1], option_name(p)) in REQUIRED_VALUES, f"asc {' '.join(name)}: example for {p.name}"


def test_every_quantity_option_shows_its_unit():
    for name, cmd in COMMANDS.items():
        for p in cmd.params:
            kind = param_kind(p)
            if isinstance(kind, Quantity):
                assert f"[{kind.unit}]" in (p.help or "").replace("\\[", "["), f"asc {' '.join(name)} {p.name}"


# ---------------------------------------------------------------- attacks refused before any work
@pytest.mark.parametrize("name, out_name, in_name", _pairs((OutputPath, OutputDirectory), InputPath))
@pytest.mark.parametrize("through", ["itself", "symlink"])
def test_no_output_over_an_input(run_cli, tmp_path, name, out_name, in_name, through):
    cmd = COMMANDS[name]
    out_p, in_p = _param(cmd, out_name), _param(cmd, in_name)
    victim = _sample(
        param_kind(in_p).kind,
        tmp_path / "in",
        f"victim{_suffix(out_p) if isinstance(param_kind(out_p), OutputPath) else '.yaml'}",
    )
    before = victim.read_bytes()
    target = victim
    if through == "symlink":
        target = tmp_path / f"link{victim.suffix}"
        target.symlink_to(victim)
    res = run_cli(_invocation(name, cmd, tmp_path, {in_p: victim, out_p: target}))
    assert res.exit_code == 2, res.output
    assert "Traceback" not in res.output
    expected = "not a directory" if isinstance(param_kind(out_p), OutputDirectory) else "it is the input file"
    assert expected in res.stderr, res.stderr
    assert victim.read_bytes() == before


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="no FIFOs here")
@pytest.mark.parametrize(
    "name, in_name, where",
    [
        pytest.param(*p.values[:2], where, id=f"{p.id}:{where}")
        for p in _pairs(InputPath)
        for where in ("named", "in a directory")
        if where == "named" or param_kind(_param(COMMANDS[p.values[0]], p.values[1])).directories
    ],
)
def test_a_fifo_as_input_is_refused_unread(run_cli, tmp_path, name, in_name, where):
    cmd = COMMANDS[name]
    in_p = _param(cmd, in_name)
    kind = param_kind(in_p)
    default = IN_DIRECTORY[kind.kind] if where == "in a directory" else SAMPLES[kind.kind][0]
    folder = tmp_path / "fifo"
    folder.mkdir()
    fifo = folder / default
    os.mkfifo(fifo)
    with no_reader(fifo) as seen:
        res = run_cli(_invocation(name, cmd, tmp_path, {in_p: fifo if where == "named" else folder}))
    assert not seen["reader"], f"asc {' '.join(name)} opened the FIFO"
    assert res.exit_code == 2, res.output
    assert "is not a regular file" in res.stderr and "Traceback" not in res.output


@pytest.mark.parametrize("name, out_name, _", _pairs(OutputPath))
def test_an_output_in_a_missing_directory_is_refused(run_cli, tmp_path, name, out_name, _):
    cmd = COMMANDS[name]
    out_p = _param(cmd, out_name)
    missing = tmp_path / "missing"
    res = run_cli(_invocation(name, cmd, tmp_path, {out_p: missing / f"x{_suffix(out_p)}"}))
    assert res.exit_code == 2, res.output
    assert "does not exist" in res.stderr
    assert not missing.exists()


@pytest.mark.parametrize("name, out_name, _", _pairs(OutputPath))
def test_a_dangling_symlinked_output_is_refused(run_cli, tmp_path, name, out_name, _):
    cmd = COMMANDS[name]
    out_p = _param(cmd, out_name)
    link = tmp_path / f"link{_suffix(out_p)}"
    link.symlink_to(tmp_path / "nowhere" / f"x{_suffix(out_p)}")
    res = run_cli(_invocation(name, cmd, tmp_path, {out_p: link}))
    assert res.exit_code == 2 and "does not exist" in res.stderr, res.output
    assert link.is_symlink() and not (tmp_path / "nowhere").exists()


@pytest.mark.parametrize("name, out_name, _", _pairs(OutputDirectory))
def test_an_output_directory_that_is_a_file_is_refused(run_cli, tmp_path, name, out_name, _):
    cmd = COMMANDS[name]
    afile = tmp_path / "afile"
    afile.write_text("keep")
    res = run_cli(_invocation(name, cmd, tmp_path, {_param(cmd, out_name): afile}))
    assert res.exit_code == 2 and "not a directory" in res.stderr, res.output
    assert afile.read_text() == "keep"


# ---------------------------------------------------------------- hostile file names
HOSTILE = "h\"<img src=x onerror=alert(1)>&'\n..[x](https:evil)|`"
# commands whose full runs are cheap enough for every test run; the rest run under -m slow
CHEAP = {("size",), ("check",), ("diff",), ("usage", "run")}


def _strings(obj):
    if isinstance(obj, str):
        yield obj
    elif isinstance(obj, dict):
        for v in obj.values():
            yield from _strings(v)
    elif isinstance(obj, list):
        for v in obj:
            yield from _strings(v)


def _land_checks(fmt: str, text: str, stem: str) -> None:
    """``stem`` (hostile) reaches ``text`` (a document of ``fmt``) as data, never as markup: JSON and
    JUnit parse and give the name back exactly; Markdown holds no tag, link or broken line of it."""
    if fmt == "json":
        assert any(stem in v for v in _strings(json.loads(text)))
    elif fmt == "junit":
        root = ET.fromstring(text.encode("utf-8"))
        assert any(stem in v for e in root.iter() for v in [e.text or "", *e.attrib.values()])
    elif fmt == "markdown":
        prose = re.sub(r"^(`{3,}).*?^\1$", "", text, flags=re.S | re.M)  # code blocks and spans show
        prose = re.sub(r"(`+)(.+?)\1", "", prose)  # their text as it is
        assert "<img" not in prose and "](https:evil)" not in prose, prose
        for line in text.splitlines():  # no raw newline of the name split a line or a table row
            assert not line.startswith("..[x]"), line


def _hostile_cases(cheap: bool):
    out = []
    for name, cmd in COMMANDS.items():
        if (name in CHEAP) != cheap or name not in CHEAP | set(RUN_OPTIONS):
            continue
        fmts = [c for p in cmd.params if p.name == "fmt" for c in _choices(p)]
        # JSON escapes by construction: the cheap tier tries the formats that escape by hand
        kinds = ("markdown", "junit") if cheap else ("json", "markdown", "junit")
        for p in _params(cmd, InputPath):
            for fmt in [f for f in fmts if f in kinds] or [None]:
                out.append(pytest.param(name, p.name, fmt, id=f"{' '.join(name)}:{p.name}:{fmt}"))
    return out


def _hostile_run(run_cli, tmp_path, name, in_name, fmt):
    cmd = COMMANDS[name]
    in_p = _param(cmd, in_name)
    kind = param_kind(in_p)
    suffix = Path(SAMPLES[kind.kind][0]).suffix
    folder = tmp_path / "in"
    path = _sample(kind.kind, folder, f"{HOSTILE}{suffix}")
    given = {in_p: path}
    for p in cmd.params:
        if p.name == "fmt" and fmt:
            given[p] = fmt
    args = _invocation(name, cmd, tmp_path, given) + RUN_OPTIONS.get(name, [])
    res = run_cli(args)
    assert res.exit_code in (0, 1, 2), res.output
    assert "Traceback" not in res.output
    if fmt and res.exit_code in (0, 1):
        _land_checks(fmt, res.stdout, path.stem)
    for written in (tmp_path / "out").rglob("*"):  # the report, the figures, a JUnit file: the name as text
        if written.suffix in (".html", ".htm", ".svg", ".xml") and written.is_file():
            text = written.read_text(encoding="utf-8", errors="replace")
            assert "<img src=x" not in text and "onerror=alert(1)>" not in text, written
    return res


@pytest.mark.parametrize("name, in_name, fmt", _hostile_cases(cheap=True))
def test_hostile_input_names_are_escaped_where_they_land(run_cli, tmp_path, name, in_name, fmt):
    _hostile_run(run_cli, tmp_path, name, in_name, fmt)


@pytest.mark.slow
@pytest.mark.parametrize("name, in_name, fmt", _hostile_cases(cheap=False))
def test_hostile_input_names_in_every_command(run_cli, tmp_path, name, in_name, fmt):
    _hostile_run(run_cli, tmp_path, name, in_name, fmt)


@pytest.mark.slow
def test_hostile_bench_names_in_the_report_and_the_figures(run_cli, tmp_path):
    pytest.importorskip("matplotlib")
    bench = tmp_path / "bench"
    for sub in ("a", "b"):
        (bench / sub).mkdir(parents=True)
        write_trace(bench / sub / f"{HOSTILE}.csv")
    report = tmp_path / "r.html"
    res = run_cli(["report", "--bench", bench / "a", "--bench", bench / "b", "--no-model", "-o", report])
    assert res.exit_code in (0, 1), res.output
    page = report.read_text(encoding="utf-8")
    assert "<img src=x" not in page and "onerror=alert(1)>" not in page  # the name only as text
    assert "&lt;img src=x onerror=alert(1)&gt;" in page
    ids = re.findall(r"\bid=['\"]([^'\"]+)['\"]", page)
    assert len(ids) == len(set(ids))
    figs = tmp_path / "figs"
    res = run_cli(["figures", "--bench", bench / "a", "--bench", bench / "b", "-d", figs])
    assert res.exit_code == 0, res.output
    names = sorted(p.name for p in figs.iterdir() if p.name.startswith("bench-"))
    assert len(names) == 2 and all(re.fullmatch(r"bench-[a-z0-9-]+\.svg", n) for n in names), names


# ---------------------------------------------------------------- full runs: what a write keeps
def _full_cases():
    return [
        pytest.param(name, p.name, id=f"{' '.join(name)}:{p.name}")
        for name, cmd in COMMANDS.items()
        for p in _params(cmd, (OutputPath, OutputDirectory))
    ]


@pytest.mark.slow
@pytest.mark.parametrize("name, out_name", _full_cases())
def test_every_output_is_written_through_links_keeping_its_mode(run_cli, tmp_path, name, out_name):
    assert name in RUN_OPTIONS or name in CHEAP, f"asc {' '.join(name)}: say how it runs cheaply in RUN_OPTIONS"
    cmd = COMMANDS[name]
    out_p = _param(cmd, out_name)
    given = {}
    for pname, source in RUN_INPUTS.get(name, {}).items():
        p = _param(cmd, pname)
        kind = param_kind(p).kind
        given[p] = (
            _sample(kind, tmp_path / "in") if source is None else write_spec(tmp_path / Path(source).name, source)
        )
    if isinstance(param_kind(out_p), OutputDirectory):
        target = tmp_path / "outdir"
        given[out_p] = target
        if name != ("usage", "synth"):
            target.mkdir()
            (target / "keep.txt").write_text("other")
        res = run_cli(_invocation(name, cmd, tmp_path, given) + RUN_OPTIONS.get(name, []))
        assert res.exit_code in (0, 1), res.output
        assert any(target.iterdir())
        if name != ("usage", "synth"):
            assert (target / "keep.txt").read_text() == "other"
            res = run_cli(_invocation(name, cmd, tmp_path, given) + RUN_OPTIONS.get(name, []))
            assert "note: replaced" in res.stderr, res.stderr
        return
    real = tmp_path / f"real{_suffix(out_p)}"
    real.write_text("old")
    os.chmod(real, 0o640)
    link = tmp_path / f"link{_suffix(out_p)}"
    link.symlink_to(real)
    given[out_p] = link
    res = run_cli(_invocation(name, cmd, tmp_path, given) + RUN_OPTIONS.get(name, []))
    assert res.exit_code in (0, 1), res.output
    assert link.is_symlink() and real.read_bytes() != b"old"
    assert stat.S_IMODE(os.stat(real).st_mode) == 0o640
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".") and p.name.endswith(".tmp")]


def test_the_matrix_reaches_every_command():
    # every command writes through an output parameter and all but `asc schema` read a file, so
    # every one of them is under the attacks above
    for name, cmd in COMMANDS.items():
        assert _params(cmd, (OutputPath, OutputDirectory)), f"asc {' '.join(name)} declares no output"
        assert name == ("schema",) or _params(cmd, InputPath), f"asc {' '.join(name)} declares no input"


# ---------------------------------------------------------------- no file I/O around the gates
PACKAGE = ROOT / "asc_sizing"
GATES = {"io/inputs.py", "io/outputs.py"}
# (module, call) pairs that are no input or output of a run, with the reason
ALLOWED = {
    ("_lazy.py", "open"): "reads the package's own source to list its lazy names",
    ("output/figures/collect.py", "open"): "a figure worker's stderr to the null device",
    ("sheet/cache.py", "mkdir"): "the cache's own directory (its entries are written by outputs.replace)",
    ("cli/ci_gate.py", "read_text"): "the gate reads the CI's event payload and its own scratch files",
    ("bench/mdf.py", "MDF"): "asammdf opens the record by path after inputs.regular_file has checked it",
    ("cli/ci_gate.py", "TemporaryDirectory"): "the gate's scratch space for the Markdown of each step",
}
WRITES = {"write_text", "write_bytes", "mkdir", "replace", "rename", "mkstemp", "copyfile", "copy", "move"}
READS = {"read_text", "read_bytes", "ParquetFile", "read_table", "MDF", "loadtxt", "fromfile"}


def _io_calls(path: Path):
    """The calls of ``path`` that open, read or write a file by itself (not through a gate): the
    builtin ``open``, a path's ``read_*``/``write_*``/``mkdir``, ``os.replace``, ``tempfile``,
    ``shutil``, and the readers and writers of pyarrow, asammdf, numpy and matplotlib given a
    path rather than an open file object or buffer."""
    import ast

    src = path.read_text(encoding="utf-8")
    lines = src.splitlines()
    for node in ast.walk(ast.parse(src)):
        if not isinstance(node, ast.Call):
            continue
        f = node.func
        name = f.id if isinstance(f, ast.Name) else f.attr if isinstance(f, ast.Attribute) else None
        text = " ".join(lines[node.lineno - 1 : (node.end_lineno or node.lineno)])
        first = node.args[0] if node.args else None
        handle = isinstance(first, ast.Name) and first.id in ("fh", "buf", "fig")  # an open file or buffer
        if not isinstance(f, ast.Attribute):
            if name == "open" or (name in ("MDF",) and not handle):
                yield name, node.lineno
            continue  # other plain names are the module's own functions (the gates' wrappers among them)
        if "resources.files" in text:  # the package's own data, not an input of the run
            continue
        module = getattr(f.value, "id", "")
        if name in ("write_text", "write_bytes", "read_text", "read_bytes", "mkdir", "open", "touch"):
            if module not in ("inputs", "outputs", "loader"):
                yield name, node.lineno
        elif name in ("replace", "rename", "unlink") and module == "os":
            yield name, node.lineno
        elif module in ("tempfile", "shutil"):
            yield name, node.lineno
        elif name in ("ParquetFile", "read_table", "write_table", "loadtxt", "fromfile", "savefig", "MDF"):
            target = node.args[1] if name == "write_table" and len(node.args) > 1 else first
            if not (isinstance(target, ast.Name) and target.id in ("fh", "buf", "fig")):
                yield name, node.lineno


def test_no_module_reads_or_writes_a_file_around_the_gates():
    found = []
    for path in sorted(PACKAGE.rglob("*.py")):
        rel = path.relative_to(PACKAGE).as_posix()
        if rel in GATES:
            continue
        for name, line in _io_calls(path):
            if (rel, name) not in ALLOWED:
                found.append(f"asc_sizing/{rel}:{line}: {name}(...)")
    assert not found, "file I/O outside asc_sizing/io (use inputs.read_bytes / outputs.write):\n" + "\n".join(found)


def test_the_guard_finds_io_around_the_gates(tmp_path):
    module = tmp_path / "new_command.py"
    module.write_text(
        "from pathlib import Path\nimport os, pyarrow.parquet as pq\n"
        "def run(out, t):\n"
        "    Path(out).write_text('x')\n"
        "    open(out, 'w')\n"
        "    os.replace(out, out + '.bak')\n"
        "    pq.write_table(t, out)\n"
        "    pq.ParquetFile(out)\n",
        encoding="utf-8",
    )
    found = [n for n, _ in sorted(_io_calls(module), key=lambda c: c[1])]
    assert found == ["write_text", "open", "replace", "write_table", "ParquetFile"]
