"""The input and output gates (asc_sizing/io/): what every command's files get, checked on the
commands that used to lack it and on the gates themselves."""

from __future__ import annotations

import os
import stat

import pytest
from io_samples import ROOT, fleet_columns, no_reader, write_log, write_parquet, write_spec, write_trace

needs_fifo = pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="no FIFOs here")


@pytest.fixture
def files(tmp_path):
    """One input of each kind the commands below read."""
    return {
        "spec": write_spec(tmp_path / "spec.yaml"),
        # a spec may carry any name, also that of the report it is asked to write
        "spec_html": write_spec(tmp_path / "spec.html"),
        "tol": write_spec(tmp_path / "tol.yaml", "configs/tolerances.yaml"),
        "log": write_log(tmp_path / "log.csv"),
    }


# ---------------------------------------------------------------- no run writes over its input
OVER_AN_INPUT = {
    "report": ["report", "{spec_html}", "-o", "{spec_html}"],
    "drive": ["drive", "{log}", "-o", "{log}"],
    "usage -o": ["usage", "{log}", "-o", "{log}"],
    "usage -t": ["usage", "{log}", "-t", "{log}"],
    "tolerance": ["tolerance", "{tol}", "-o", "{tol}"],
    "explore": ["explore", "{spec}", "--vary", "vehicle.sprung_mass=1500:2000", "--points", "3", "-o", "{spec}"],
}


@pytest.mark.parametrize("args", OVER_AN_INPUT.values(), ids=OVER_AN_INPUT.keys())
def test_no_command_writes_over_its_own_input(run_cli, files, args):
    before = {k: p.read_bytes() for k, p in files.items()}
    res = run_cli([a.format(**files) for a in args])
    assert res.exit_code == 2, res.output
    assert "it is the input file" in res.stderr
    assert {k: p.read_bytes() for k, p in files.items()} == before


@pytest.mark.parametrize("link", ["symlink", "hardlink"])
def test_an_input_under_another_name_is_refused(run_cli, files, tmp_path, link):
    other = tmp_path / "other.csv"
    (os.symlink if link == "symlink" else os.link)(files["log"], other)
    before = files["log"].read_bytes()
    res = run_cli(["drive", files["log"], "-o", other])
    assert res.exit_code == 2 and "it is the input file" in res.stderr
    assert files["log"].read_bytes() == before


def test_two_outputs_of_one_run_may_not_share_a_file(run_cli, files, tmp_path):
    out = tmp_path / "out.yaml"
    res = run_cli(["usage", files["log"], "-o", out, "-t", out])
    assert res.exit_code == 2 and "are the same file" in res.stderr
    assert not out.exists()


def test_an_output_in_a_missing_directory_is_refused_before_any_work(run_cli, files, tmp_path):
    res = run_cli(["tolerance", files["tol"], "-o", tmp_path / "missing" / "t.json"])
    assert res.exit_code == 2 and "does not exist" in res.stderr
    assert not (tmp_path / "missing").exists()


# ---------------------------------------------------------------- nothing blocks on a FIFO
@needs_fifo
def test_a_fifo_as_fleet_log_is_refused_without_blocking(run_cli, tmp_path):
    fifo = tmp_path / "fleet.parquet"
    os.mkfifo(fifo)
    with no_reader(fifo) as seen:
        res = run_cli(["usage", fifo])
    assert not seen["reader"], "asc usage opened the FIFO"
    assert res.exit_code == 2 and "is not a regular file" in res.stderr


@needs_fifo
def test_a_fifo_inside_a_hive_directory_is_refused_without_blocking(run_cli, tmp_path):
    pytest.importorskip("pyarrow")
    fleet = tmp_path / "fleet"
    write_parquet(fleet / "vehicle=V1" / "trip=T1" / "part-0.parquet", fleet_columns())
    (fleet / "vehicle=V1" / "trip=T2").mkdir(parents=True)
    fifo = fleet / "vehicle=V1" / "trip=T2" / "part-0.parquet"
    os.mkfifo(fifo)
    with no_reader(fifo) as seen:
        res = run_cli(["usage", fleet])
    assert not seen["reader"], "asc usage opened the FIFO"
    assert res.exit_code == 2 and f"{fifo}: is not a regular file" in res.stderr


@needs_fifo
def test_a_fifo_inside_a_bench_directory_is_refused(run_cli, tmp_path):
    bench = tmp_path / "bench"
    bench.mkdir()
    write_trace(bench / "step.csv")
    fifo = bench / "stall.csv"
    os.mkfifo(fifo)
    with no_reader(fifo) as seen:
        res = run_cli(["check", bench, "--no-model"])
    assert not seen["reader"]
    assert res.exit_code == 2 and f"{fifo}: is not a regular file" in res.stderr


# ---------------------------------------------------------------- directory outputs
def test_bench_records_of_one_stem_give_figures_of_their_own(tmp_path):
    from asc_sizing.bench.check import load_bench
    from asc_sizing.output.figures import Stamp, bench_figures
    from asc_sizing.schema.loader import load_config
    from asc_sizing.sheet.check import run_check

    for folder in ("a", "b"):
        (tmp_path / folder).mkdir()
        write_trace(tmp_path / folder / "run.csv")
    cfg, path, raw = load_config(None)
    data = load_bench([tmp_path / "a" / "run.csv", tmp_path / "b" / "run.csv"], axles=cfg.axles)
    report = run_check(cfg, path, raw, data, model=False)
    names = [it.name for it in bench_figures(report, data, cfg, Stamp.of(path, raw, "front"))]
    assert names == ["bench-a-run", "bench-b-run"]  # was bench-run twice: one overlay lost


def test_an_output_directory_refuses_two_files_of_one_name(tmp_path):
    from asc_sizing.io import outputs

    out = outputs.OutputDir(tmp_path / "figs")
    with pytest.raises(outputs.OutputError, match=r"both named 'Fig.SVG' in .* \('fig.svg'\)"):
        out.write_all([("fig.svg", b"1"), ("Fig.SVG", b"2")])
    assert not (tmp_path / "figs").exists()  # refused before anything was written


def test_an_output_directory_keeps_modes_writes_through_links_and_says_what_it_replaced(tmp_path):
    from asc_sizing.io import outputs

    figs = tmp_path / "figs"
    figs.mkdir()
    (figs / "a.svg").write_bytes(b"old")
    os.chmod(figs / "a.svg", 0o600)
    target = tmp_path / "elsewhere.svg"
    target.write_bytes(b"old")
    (figs / "b.svg").symlink_to(target)
    out = outputs.OutputDir(figs)
    out.write_all([("a.svg", b"A"), ("b.svg", b"B"), ("c.svg", b"C")])
    assert stat.S_IMODE(os.stat(figs / "a.svg").st_mode) == 0o600
    assert (figs / "b.svg").is_symlink() and target.read_bytes() == b"B"
    assert out.replaced == ["a.svg", "b.svg"]
    assert out.replaced_note() == f"replaced 2 existing file(s) in {figs}: a.svg, b.svg"


@pytest.mark.parametrize("name", ["../x.svg", ".hidden", "a/../b", "", "a\nb.svg"])
def test_an_output_directory_takes_plain_names_only(tmp_path, name):
    from asc_sizing.io import outputs

    with pytest.raises(outputs.OutputError, match="not a plain file name"):
        outputs.OutputDir(tmp_path).write(name, b"x")


@pytest.mark.slow  # draws Figs. 5, 9 and 10 twice
def test_usage_figures_keep_modes_and_say_what_they_replaced(run_cli, tmp_path):
    pytest.importorskip("matplotlib")
    log = write_log(tmp_path / "log.csv", n=1500)
    figs = tmp_path / "figs"
    assert run_cli(["usage", log, "--bootstrap", "10", "--figures", figs]).exit_code == 0
    names = sorted(p.name for p in figs.iterdir())
    first = names[0]
    os.chmod(figs / first, 0o600)
    res = run_cli(["usage", log, "--bootstrap", "10", "--figures", figs])
    assert res.exit_code == 0, res.output
    assert stat.S_IMODE(os.stat(figs / first).st_mode) == 0o600  # was 0644 after the rewrite
    assert f"note: replaced {len(names)} existing file(s) in {figs}" in res.stderr


# ---------------------------------------------------------------- the gates themselves
def test_write_is_atomic_and_leaves_the_old_file_on_failure(tmp_path, monkeypatch):
    from asc_sizing.io import outputs

    out = tmp_path / "x.txt"
    out.write_text("old")
    outputs.reset()

    def broken(*args, **kwargs):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(outputs.os, "replace", broken)
    with pytest.raises(outputs.OutputError, match="No space left"):
        outputs.write(out, "new")
    assert out.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["x.txt"]  # no temporary file left behind


def test_write_refuses_a_recorded_input_and_a_second_write(tmp_path):
    from asc_sizing.io import inputs, outputs

    outputs.reset()
    src = tmp_path / "in.csv"
    src.write_text("a")
    inputs.read_bytes(src)
    with pytest.raises(outputs.OutputError, match="it is the input file"):
        outputs.write(src, "b")
    outputs.write(tmp_path / "out.txt", "1")
    with pytest.raises(outputs.OutputError, match="already wrote"):
        outputs.write(tmp_path / "out.txt", "2")
    outputs.reset()


@needs_fifo
def test_reads_refuse_a_fifo_unopened(tmp_path):
    from asc_sizing.io import inputs
    from asc_sizing.io.problems import InputError

    fifo = tmp_path / "x.yaml"
    os.mkfifo(fifo)
    with no_reader(fifo) as seen:
        for read in (inputs.read_bytes, inputs.open_binary):
            with pytest.raises(InputError, match="is not a regular file"):
                read(fifo)
        with pytest.raises(InputError, match="is not a regular file"):
            inputs.files_in(tmp_path, lambda name: True)
    assert not seen["reader"]


def test_the_output_gate_and_the_escapers_use_the_standard_library_alone():
    # the CI gate loads both by their paths, where the package need not be importable
    import ast
    import sys

    for rel in ("io/outputs.py", "output/escape.py"):
        tree = ast.parse((ROOT / "asc_sizing" / rel).read_text(encoding="utf-8"))
        names = {a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
        names |= {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.module}
        outside = {m for m in names if m.split(".")[0] not in sys.stdlib_module_names | {"__future__"}}
        assert not outside, (rel, outside)
