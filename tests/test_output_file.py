"""``-o`` semantics: file modes kept, inputs never overwritten, links written through, devices
and other non-regular files never replaced, the format follows the extension."""

from __future__ import annotations

import json
import os
import stat

import pytest

REFERENCE = "configs/reference.yaml"


def _mode(path) -> int:
    return stat.S_IMODE(os.stat(path).st_mode)


def test_existing_file_keeps_its_mode(run_cli, tmp_path):
    out = tmp_path / "sheet.json"
    out.write_text("old\n")
    os.chmod(out, 0o644)
    assert run_cli(["size", "-o", out]).exit_code == 0
    assert _mode(out) == 0o644  # was 0600 after the atomic replace
    os.chmod(out, 0o640)
    assert run_cli(["size", "-o", out]).exit_code == 0
    assert _mode(out) == 0o640


def test_new_file_follows_the_umask(run_cli, tmp_path):
    old = os.umask(0o027)
    try:
        out = tmp_path / "new.json"
        assert run_cli(["size", "-o", out]).exit_code == 0
    finally:
        os.umask(old)
    assert _mode(out) == 0o640  # 0666 & ~0027


@pytest.mark.parametrize(
    "args",
    [
        ["size", "{spec}", "-o", "{spec}"],
        ["check", "{bench}", "-c", "{spec}", "-o", "{bench}"],
        ["simulate", "step", "{spec}", "-o", "{spec}"],
        ["diff", "{spec}", "{spec}", "-o", "{spec}"],
    ],
)
def test_output_over_an_input_is_refused(run_cli, tmp_path, reference_text, args):
    spec = tmp_path / "spec.yaml"
    spec.write_text(reference_text, encoding="utf-8")
    bench = tmp_path / "table4.csv"
    bench.write_text(open("configs/bench/reference-table4.csv", encoding="utf-8").read(), encoding="utf-8")
    before = (spec.read_bytes(), bench.read_bytes())
    res = run_cli([a.format(spec=spec, bench=bench) for a in args])
    assert res.exit_code == 2, res.output
    assert "it is the input file" in res.stderr
    assert (spec.read_bytes(), bench.read_bytes()) == before


def test_output_over_an_input_through_another_name_is_refused(run_cli, tmp_path, reference_text):
    spec = tmp_path / "spec.yaml"
    spec.write_text(reference_text, encoding="utf-8")
    link = tmp_path / "alias.yaml"
    link.symlink_to(spec)
    res = run_cli(["size", spec, "-o", link])
    assert res.exit_code == 2 and "it is the input file" in res.stderr
    assert spec.read_text(encoding="utf-8") == reference_text


def test_symlink_is_written_through(run_cli, tmp_path):
    target = tmp_path / "real.json"
    target.write_text("old\n")
    link = tmp_path / "link.json"
    link.symlink_to(target)
    assert run_cli(["size", "-o", link]).exit_code == 0
    assert link.is_symlink()
    assert json.loads(target.read_text())["verdict"] == "pass"


def test_character_device_is_written_to_not_replaced(run_cli):
    if not (os.path.exists("/dev/null") and stat.S_ISCHR(os.stat("/dev/null").st_mode)):
        pytest.skip("no character device /dev/null here")
    assert run_cli(["size", "-o", "/dev/null"]).exit_code == 0
    assert stat.S_ISCHR(os.stat("/dev/null").st_mode)  # the old atomic replace made it a regular file


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="no FIFOs here")
def test_fifo_is_refused(run_cli, tmp_path):
    fifo = tmp_path / "out.json"
    os.mkfifo(fifo)
    res = run_cli(["size", "-o", fifo])
    assert res.exit_code == 2 and "not a regular file" in res.stderr
    assert stat.S_ISFIFO(os.stat(fifo).st_mode)


def test_directory_and_empty_name(run_cli, tmp_path):
    res = run_cli(["size", "-o", tmp_path])
    assert res.exit_code == 2 and "is a directory" in res.stderr
    res = run_cli(["size", "-o", ""])
    assert res.exit_code == 2 and "-o needs a file name" in res.stderr


@pytest.mark.parametrize(
    "command, name, check",
    [
        (["size"], "sheet.json", lambda t: json.loads(t)["verdict"] == "pass"),
        (["size"], "sheet.md", lambda t: t.lstrip().startswith("#") and "| " in t),
        (["size"], "sheet.txt", lambda t: "Verdict: PASS" in t),
        (["check", "configs/bench/reference-table4.csv"], "report.xml", lambda t: t.startswith("<?xml")),
        (["check", "configs/bench/reference-table4.csv"], "report.json", lambda t: "verdict" in json.loads(t)),
    ],
)
def test_format_follows_the_extension(run_cli, tmp_path, command, name, check):
    out = tmp_path / name
    res = run_cli([*command, "-o", out])
    assert res.exit_code == 0, res.output
    assert check(out.read_text(encoding="utf-8"))


def test_contradicting_format_is_refused(run_cli, tmp_path):
    out = tmp_path / "sheet.json"
    res = run_cli(["size", "--format", "markdown", "-o", out])
    assert res.exit_code == 2
    assert "--format markdown contradicts the extension" in res.stderr
    assert not out.exists()


def test_extension_of_a_format_the_command_lacks_is_refused(run_cli, tmp_path):
    res = run_cli(["motor", "-o", tmp_path / "motor.csv"])
    assert res.exit_code == 2 and "this command writes" in res.stderr


def test_piped_table_never_cuts_a_file_name(run_cli, tmp_path):
    # the in-process runner is not a terminal: the table grows instead of ending names with "…"
    folder = tmp_path / ("a_rather_long_directory_name_for_bench_data" * 2)
    folder.mkdir()
    bench = folder / "reference-table4.csv"
    bench.write_text(open("configs/bench/reference-table4.csv", encoding="utf-8").read(), encoding="utf-8")
    for args in (["check", bench], ["check", bench, "-o", tmp_path / "report.txt"]):
        res = run_cli(args)
        assert res.exit_code == 0, res.output
        text = res.stdout or (tmp_path / "report.txt").read_text(encoding="utf-8")
        assert "…" not in text
        assert f"{bench}:5" in text.replace("\n", "")


def test_schema_format_follows_the_extension(run_cli, tmp_path):
    md, js = tmp_path / "fields.md", tmp_path / "schema.json"
    assert run_cli(["schema", "-o", md]).exit_code == 0
    assert md.read_text(encoding="utf-8").startswith("| Field |")
    assert run_cli(["schema", "-o", js]).exit_code == 0
    assert json.loads(js.read_text(encoding="utf-8"))["title"] == "asc-sizing spec"
    assert run_cli(["schema", "-f", "markdown", "-o", js]).exit_code == 2


def test_simulate_output_is_csv_only(run_cli, tmp_path):
    res = run_cli(["simulate", "step", "-o", tmp_path / "run.json"])
    assert res.exit_code == 2 and "this command writes csv" in res.stderr
    assert run_cli(["simulate", "step", "-o", tmp_path / "run.csv"]).exit_code == 0
