"""One parser for command-line values: every physical quantity takes the spec's syntax and shows
its unit in help; out-of-range values are exit 2; help is readable (units kept, choices shown,
metavars that say what goes there, command descriptions not cut mid-sentence)."""

from __future__ import annotations

import json
import re

import pytest


def test_drive_speed_takes_the_quantity_syntax(run_cli):
    # one drive: that "60" and "60 km/h" are the same value is the parser's test below
    with_unit = run_cli(["drive", "-m", "iso7401", "--speed", "60 km/h", "-f", "json", "--python"])
    assert with_unit.exit_code == 0, with_unit.output  # was "string as a number"
    assert json.loads(with_unit.stdout)["manoeuvre"] == "iso7401"


@pytest.mark.parametrize("text", ["60", "60km/h", "60 km/h", "16.666666666666668 m/s", "60000 m/h"])
def test_one_parser_reads_every_spelling_in_si(text):
    from asc_sizing.cli.params import Quantity

    assert Quantity("km/h")(text) == pytest.approx(60 / 3.6, rel=1e-15)


@pytest.mark.parametrize(
    "speed, message",
    [
        ("-60", "--speed: must be positive, got '-60'"),
        ("1e9", "--speed: must be at most 400 km/h, got '1e9'"),
        ("60 kg", "--speed: '60 kg' has dimension"),
        ("nan", "--speed: "),
    ],
)
def test_drive_speed_out_of_range_is_exit_2(run_cli, speed, message):
    res = run_cli(["drive", "-m", "iso3888-1", "--speed", speed])
    assert res.exit_code == 2, res.output
    assert message in res.stderr and "Traceback" not in res.output


def _help(run_cli, *command) -> str:
    res = run_cli([*command, "--help"])
    assert res.exit_code == 0, res.output
    return res.stdout


@pytest.mark.parametrize(
    "command, option, unit",
    [
        (("usage", "run"), "--min-speed", "[km/h]"),
        (("usage", "run"), "--window", "[s]"),
        (("usage", "synth"), "--rate", "[Hz]"),
        (("drive",), "--speed", "[km/h]"),
        (("check",), "--step-voltage", "[V]"),
    ],
)
def test_help_keeps_the_units(run_cli, monkeypatch, command, option, unit):
    monkeypatch.setenv("COLUMNS", "200")
    line = next(ln for ln in _help(run_cli, *command).splitlines() if option in ln)
    assert unit in line, line  # rich used to read "[km/h]" as markup and drop it


def _command_names(group=None, prefix=()):
    """Every command of the CLI, from typer's click tree (a command added later is in it)."""
    import typer.main

    from asc_sizing.cli import app

    group = group or typer.main.get_command(app)
    for name, cmd in sorted(group.commands.items()):
        if hasattr(cmd, "commands"):
            yield from _command_names(cmd, (*prefix, name))
        else:
            yield (*prefix, name)


def test_help_metavars_and_choices_are_readable(run_cli, monkeypatch):
    monkeypatch.setenv("COLUMNS", "200")
    for name in _command_names():
        text = _help(run_cli, *name)
        for unreadable in ("<float", "<list[", "{logs}", "<path>", "<int", "<str>"):
            assert unreadable not in text, (name, unreadable)  # --dpi showed "<float range> [20.0<=x<=1200.0]"
    text = _help(run_cli, "usage", "run")
    assert re.search(r"Usage: asc usage run \[OPTIONS\] LOGS\.\.\.", text)
    sample = next(ln for ln in _help(run_cli, "explore").splitlines() if "--sample" in ln)
    assert "grid" in sample and "sobol" in sample and "TEXT" not in sample
    res = run_cli(["explore", "--vary", "vehicle.sprung_mass=1500:2000", "--sample", "banana"])
    assert res.exit_code == 2


def test_command_list_is_not_cut_mid_sentence(run_cli, monkeypatch):
    monkeypatch.setenv("COLUMNS", "100")
    rows = [ln.strip("│").rstrip() for ln in _help(run_cli).splitlines() if ln.startswith("│")]
    texts = [r.strip() for r in rows]
    # a docstring's own line break used to end a line after a word or two, the sentence going on
    # below: "report the" / "the" / "feasible region ...", "magnet" / "arc against cogging ..."
    cut = [
        t
        for i, t in enumerate(texts[:-1])
        if t and len(t.split()) == 1 and not t.endswith((".", ")", "`")) and rows[i + 1].startswith("   ")
    ]
    assert not cut, cut


def test_figures_take_an_output_directory_option(run_cli, tmp_path):
    afile = tmp_path / "a-file"
    afile.write_text("x")
    for args in (["figures", "--output-dir", afile], ["figures", "-d", afile], ["figures", "-o", afile]):
        res = run_cli(args)
        assert res.exit_code == 2 and "not a directory" in res.stderr, res.output
    res = run_cli(["figures"])
    assert res.exit_code == 2 and "--output-dir DIR" in res.stderr
    assert "-d" in _help(run_cli, "figures") and "deprecated" not in _help(run_cli, "figures")


@pytest.mark.parametrize(
    "address, message",
    [
        ("", "needs the address of a Dask scheduler"),
        ("garbage!!", "is not a Dask address"),
        ("tcp://127.0.0.1:notaport", "is not a Dask address"),
        ("http://127.0.0.1:9", "the scheme http:// is not a Dask protocol"),
        ("tcp://127.0.0.1:99999", "the port must lie in 1..65535"),
    ],
)
def test_dask_addresses_are_checked_before_anything_runs(run_cli, tmp_path, address, message):
    from io_samples import write_log

    res = run_cli(["usage", write_log(tmp_path / "log.csv"), "--scheduler", address])
    assert res.exit_code == 2, res.output
    assert res.error_lines()[0].startswith("error: command line: --scheduler: ") and message in res.stderr


@pytest.mark.slow  # waits out the connection timeout (5 s)
def test_an_unreachable_scheduler_is_exit_2(run_cli, tmp_path):
    pytest.importorskip("distributed")
    import socket

    from io_samples import write_log

    with socket.socket() as s:  # a port nobody listens on
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    res = run_cli(["usage", write_log(tmp_path / "log.csv"), "--scheduler", f"tcp://127.0.0.1:{port}"])
    assert res.exit_code == 2, res.output
    assert "cannot reach the Dask scheduler" in res.stderr


@pytest.mark.parametrize("value", ["abc", "99999999999999", "-1", "1.5"])
def test_a_malformed_source_date_epoch_is_bad_input(run_cli, monkeypatch, tmp_path, value):
    monkeypatch.setenv("SOURCE_DATE_EPOCH", value)
    res = run_cli(["report", "-o", tmp_path / "r.html"])
    assert res.exit_code == 2, res.output
    assert "SOURCE_DATE_EPOCH" in res.stderr
    assert not (tmp_path / "r.html").exists()


@pytest.mark.parametrize("value", ["abc", "99999999999999"])
def test_a_malformed_source_date_epoch_is_bad_input_in_usage_too(run_cli, monkeypatch, tmp_path, value):
    # the fleet statistics' date: 99999999999999 used to reach datetime.fromtimestamp (exit 3)
    from io_samples import write_log

    monkeypatch.setenv("SOURCE_DATE_EPOCH", value)
    res = run_cli(["usage", write_log(tmp_path / "log.csv"), "--bootstrap", "10", "-t", tmp_path / "t.yaml"])
    assert res.exit_code == 2, res.output
    assert "environment: SOURCE_DATE_EPOCH:" in res.stderr and not (tmp_path / "t.yaml").exists()
