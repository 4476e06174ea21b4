"""Bench data as rigs export it: metadata blocks, locales, channel maps, MDF4, Parquet, and the
messages that name the fix."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from asc_sizing.bench.readers import read_bench
from asc_sizing.schema.loader import InputError, load_profile

ROOT = Path(__file__).resolve().parents[1]
GERMAN = ROOT / "configs" / "bench" / "rig-exports" / "front-step-17V-de.csv"
GERMAN_PROFILE = ROOT / "configs" / "bench" / "profiles" / "german-rig.yaml"
EXAMPLE_STEP = ROOT / "configs" / "bench" / "examples" / "front-step-17V.csv"
STEP = "# test: voltage_step\n# step_voltage: 17 V\n"


def _problems(path, **kw):
    with pytest.raises(InputError) as info:
        read_bench(path, **kw)
    return info.value.problems


def _write(tmp_path, body, name="bench.csv", mode="w"):
    p = tmp_path / name
    if isinstance(body, bytes):
        p.write_bytes(body)
    else:
        p.write_text(body, encoding="utf-8", newline="")
    return p


def test_german_export_loads_with_its_profile_and_matches_the_english_file():
    de = read_bench(GERMAN, profile=load_profile(GERMAN_PROFILE))
    en = read_bench(EXAMPLE_STEP)
    assert de.test == "voltage_step" and de.actuator == "front"
    np.testing.assert_array_equal(de.t, en.t)
    for ch in ("voltage", "current", "torque", "angle"):
        np.testing.assert_allclose(de.channels[ch], en.channels[ch], rtol=1e-12, atol=0)
    assert any("header found on line 7" in n for n in de.notes)
    # without the map's 'decimal', the comma is detected and said so
    assert any("decimal comma detected" in n for n in read_bench(GERMAN, profile=_no_decimal()).notes)


def _no_decimal():
    from asc_sizing.schema.bench_profile import BenchProfileSpec

    return BenchProfileSpec.model_validate({**load_profile(GERMAN_PROFILE).model_dump(), "decimal": None})


def test_german_export_without_profile_names_the_fix(run_cli):
    res = run_cli(["check", GERMAN, "--no-model"])
    assert res.exit_code == 2
    (line,) = res.error_lines()
    assert f"{GERMAN}:7:" in line  # the header row, found below the metadata block
    assert "--profile" in line and "'Zeit [s]'" in line


def test_german_export_with_profile_gives_the_verdict_of_the_english_file(run_cli):
    de = run_cli(["check", GERMAN, "--profile", GERMAN_PROFILE, "--no-model", "--format", "json"])
    en = run_cli(["check", EXAMPLE_STEP, "--no-model", "--format", "json"])
    assert de.exit_code == en.exit_code == 0
    a, b = (json.loads(r.stdout)["requirements"] for r in (de, en))
    assert [(r["id"], r["status"], r["measured"]) for r in a] == [(r["id"], r["status"], r["measured"]) for r in b]


def test_profile_in_the_spec(tmp_path, run_cli, reference_text):
    spec = tmp_path / "spec.yaml"
    section = "".join("  " + line + "\n" for line in GERMAN_PROFILE.read_text(encoding="utf-8").splitlines())
    spec.write_text(reference_text + "\nbench_profile:\n" + section, encoding="utf-8")
    res = run_cli(["check", GERMAN, "--config", spec, "--no-model"])
    assert res.exit_code == 0, res.output


def test_profile_errors_have_file_line_and_field(tmp_path):
    p = _write(tmp_path, "channels:\n  torque: {name: Moment, scale: 0}\n  speed: Drehzahl\n", "rig.yaml")
    with pytest.raises(InputError) as info:
        load_profile(p)
    fields = {(q.field.split(".[")[0], q.line) for q in info.value.problems}
    assert ("channels.torque.scale", 2) in fields and ("channels.speed", 3) in fields


def test_profile_scale_offset_and_unit(tmp_path):
    body = "time [s],Kraft\n0,1\n0.001,2\n0.002,3\n"
    p = _write(tmp_path, "# test: current_limit\n# current_limit: 40 A\n" + body)
    prof = tmp_path / "p.yaml"
    prof.write_text("channels:\n  torque: {name: Kraft, unit: kNm, scale: 0.5, offset: -0.25}\n", encoding="utf-8")
    tr = read_bench(p, profile=load_profile(prof))
    # (recorded * 0.5 - 0.25) kN*m
    np.testing.assert_allclose(tr.channels["torque"], [250.0, 750.0, 1250.0])


def test_metadata_block_without_marks_and_sample_rate_builds_time(tmp_path):
    body = "Rig;B2\nSample rate;2 kHz\nOperator;X\n\ntorque [Nm];voltage [V]\n" + "".join(
        f"{k};{17.0 if k > 2 else 0.0}\n" for k in range(10)
    )
    tr = read_bench(_write(tmp_path, body), defaults={"test": "voltage_step"})
    np.testing.assert_allclose(tr.t, np.arange(10) / 2000.0)
    assert tr.conditions["step_voltage"] == 17.0
    assert any("time axis built from the sample rate" in n for n in tr.notes)


@pytest.mark.parametrize("newline", ["\r\n", "\r"])
def test_crlf_and_cr_only_files(tmp_path, newline):
    body = STEP + "time [s],torque [N*m]\n0,0\n0.001,1\n0.002,2\n"
    tr = read_bench(_write(tmp_path, body.replace("\n", newline)))
    np.testing.assert_allclose(tr.channels["torque"], [0.0, 1.0, 2.0])


def test_cr_only_bad_cell_is_located(tmp_path):
    body = (STEP + "time [s],torque [N*m]\n0,0\n0.001,x\n").replace("\n", "\r")
    (p,) = _problems(_write(tmp_path, body))
    assert (p.line, p.column) == (5, 7)


def test_bom_and_tab(tmp_path):
    body = "\ufeff" + STEP + "time [s]\ttorque [N*m]\n0\t0\n0.001\t1\n"
    tr = read_bench(_write(tmp_path, body))
    assert tr.channels["torque"].tolist() == [0.0, 1.0]


def test_decimal_comma_with_comma_separator_says_how_to_read_it(tmp_path):
    (p,) = _problems(_write(tmp_path, STEP + "time [s],torque [N*m]\n0,0,1,5\n"))
    assert "decimal commas" in p.message and "separator" in p.message


def test_decimal_comma_undetectable_names_decimal_option(tmp_path):
    body = STEP + "time [s];torque [N*m]\n0.5;1.5\n1;1,5\n"  # both marks: not detected
    (p,) = _problems(_write(tmp_path, body))
    assert (p.line, p.column) == (5, 3) and "--decimal ," in p.message
    tr = read_bench(_write(tmp_path, STEP + "time [s];torque [N*m]\n0;1,5\n1;2,5\n"), decimal=",")
    assert tr.channels["torque"].tolist() == [1.5, 2.5]


def test_huge_integer_is_echoed_once_and_short(tmp_path):
    (p,) = _problems(_write(tmp_path, STEP + "time [s],torque [N*m]\n0,0\n1," + "9" * 400 + "\n"))
    text = str(p)
    assert (p.line, p.column) == (5, 3) and "overflows" in text
    assert len(text) < 250 and "400 characters" in text


def test_problem_count_is_the_real_one(tmp_path):
    rows = "".join(f"{k * 0.001},x\n" for k in range(1502))
    problems = _problems(_write(tmp_path, STEP + "time [s],torque [N*m]\n" + rows))
    assert len(problems) == 10
    assert problems[-1].message.endswith("(10 of 1,502 shown)")


@pytest.mark.parametrize(("value", "words"), [("-40 A", "must be positive"), ("1e999 A", "too large")])
def test_bench_condition_must_be_finite_and_positive(tmp_path, run_cli, value, words):
    p = _write(tmp_path, f"# test: current_limit\n# current_limit: {value}\ntime [s],torque [N*m]\n0,0\n1,1\n")
    res = run_cli(["check", p, "--no-model"])
    assert res.exit_code == 2
    (line,) = res.error_lines()
    assert f"{p}:2:18: current_limit:" in line and words in line


def test_zero_trace_is_unusable_not_a_crash(tmp_path, run_cli):
    rows = "".join(f"{k * 0.001},0,0\n" for k in range(200))
    p = _write(tmp_path, "# test: current_limit\n# current_limit: 40 A\ntime [s],current [A],torque [N*m]\n" + rows)
    res = run_cli(["check", p, "--format", "json"])
    assert res.exit_code == 0, res.output
    (tr,) = json.loads(res.stdout)["traces"]
    assert "does not rise" in json.dumps(tr)


def test_time_in_ms_declared_as_seconds_is_not_identified(tmp_path, run_cli):
    text = EXAMPLE_STEP.read_text(encoding="utf-8").splitlines()
    out = []
    for line in text:
        if line and line[0].isdigit():
            f = line.split(",")
            f[0] = f"{float(f[0]) * 1000:.3f}"
            line = ",".join(f)
        out.append(line)
    p = _write(tmp_path, "\n".join(out) + "\n")
    res = run_cli(["check", p, "--format", "json"])
    # exit 1: read in seconds, the record is 1000 times slower and its torque rate fails
    assert res.exit_code == 1, res.output
    doc = json.loads(res.stdout)
    assert {r["id"]: r["status"] for r in doc["requirements"] if r["actuator"] == "front"}["torque_rate"] == "fail"
    (ident,) = doc["identification"]
    assert any("check the unit of the time column" in n for n in ident["notes"])


def test_simulate_export_is_read_as_it_is(tmp_path, run_cli):
    out = tmp_path / "sim.csv"
    assert run_cli(["simulate", "step", "-o", out]).exit_code == 0
    tr = read_bench(out)
    assert tr.test == "voltage_step" and tr.conditions["step_voltage"] == 17.0
    assert {"torque", "current", "angle", "voltage"} <= set(tr.channels)


# ---------------------------------------------------------------- MDF4 and Parquet
def _two_time_bases():
    """The example step with torque and current at their own rate and voltage and angle at
    another (a multi-rate logger)."""
    en = read_bench(EXAMPLE_STEP)
    t = en.t
    slow = t[::2]
    return en, t, slow


def test_mdf4_on_two_time_bases_gives_the_csv_verdict(tmp_path, run_cli):
    asammdf = pytest.importorskip("asammdf")
    en, t, slow = _two_time_bases()
    ch = en.channels
    mdf = asammdf.MDF(version="4.10")
    mdf.append(
        [
            asammdf.Signal(ch["torque"], t, name="torque", unit="Nm"),
            asammdf.Signal(ch["current"], t, name="current", unit="A"),
        ]
    )
    mdf.append(
        [
            asammdf.Signal(np.interp(slow, t, ch["voltage"]), slow, name="voltage", unit="V"),
            asammdf.Signal(np.interp(slow, t, ch["angle"]) * 180 / np.pi, slow, name="angle", unit="deg"),
        ]
    )
    mdf.header.comment = "test: voltage_step\nstep_voltage: 17 V\nactuator: front"
    path = tmp_path / "step.mf4"
    mdf.save(path, overwrite=True)
    tr = read_bench(path)
    np.testing.assert_allclose(tr.t, t, rtol=0, atol=1e-12)
    np.testing.assert_allclose(tr.channels["torque"], ch["torque"], rtol=1e-12)
    assert any("resampled onto the torque time base" in n for n in tr.notes)
    a = run_cli(["check", path, "--no-model", "--format", "json"])
    b = run_cli(["check", EXAMPLE_STEP, "--no-model", "--format", "json"])
    assert a.exit_code == b.exit_code == 0, a.output
    ra, rb = (json.loads(r.stdout)["requirements"] for r in (a, b))
    assert [(r["id"], r["status"]) for r in ra] == [(r["id"], r["status"]) for r in rb]
    ma = next(r for r in ra if r["id"] == "torque_rate" and r["actuator"] == "front")
    mb = next(r for r in rb if r["id"] == "torque_rate" and r["actuator"] == "front")
    assert ma["measured"] == pytest.approx(mb["measured"], rel=1e-9)


def test_mdf4_repeated_name_needs_group_and_index(tmp_path):
    asammdf = pytest.importorskip("asammdf")
    t = np.arange(0, 1, 1e-3)
    mdf = asammdf.MDF(version="4.10")
    mdf.append([asammdf.Signal(np.sin(t), t, name="Moment", unit="Nm")])
    mdf.append([asammdf.Signal(np.cos(t), t, name="Moment", unit="Nm")])
    path = tmp_path / "twice.mf4"
    mdf.save(path, overwrite=True)
    prof = tmp_path / "p.yaml"
    prof.write_text("channels:\n  torque: Moment\nconditions: {test: current_limit, current_limit: 40 A}\n")
    (p,) = _problems(path, profile=load_profile(prof))
    assert "occurs 2 times" in p.message and "'group:'" in p.message
    prof.write_text(
        "channels:\n  torque: {name: Moment, group: 1}\nconditions: {test: current_limit, current_limit: 40 A}\n"
    )
    tr = read_bench(path, profile=load_profile(prof))
    np.testing.assert_allclose(tr.channels["torque"], np.cos(t))


def test_parquet_round_trip(tmp_path):
    pa = pytest.importorskip("pyarrow")
    pq = pytest.importorskip("pyarrow.parquet")
    en = read_bench(EXAMPLE_STEP)
    table = pa.table({"time [s]": en.t, "torque [N*m]": en.channels["torque"], "voltage [V]": en.channels["voltage"]})
    table = table.replace_schema_metadata({"test": "voltage_step", "step_voltage": "17 V"})
    path = tmp_path / "step.parquet"
    pq.write_table(table, path)
    tr = read_bench(path)
    np.testing.assert_array_equal(tr.channels["torque"], en.channels["torque"])
    assert tr.conditions["step_voltage"] == 17.0


def test_not_an_mdf_file_is_bad_input(tmp_path, run_cli):
    pytest.importorskip("asammdf")
    p = _write(tmp_path, b"\x00\x01garbage" * 10, "x.mf4")
    res = run_cli(["check", p, "--no-model"])
    assert res.exit_code == 2 and "not a readable MDF file" in res.stderr


def test_second_pass_reads_blocks_and_counts_across_them(tmp_path, monkeypatch):
    """A file that fails the one-pass read is read again in blocks; only failing blocks are read
    line by line, and the problems of all blocks are counted with their true lines."""
    from asc_sizing.bench import _csv

    monkeypatch.setattr(_csv, "CHUNK_BYTES", 64)
    rows = [f"{k * 0.001:.3f},{k}" for k in range(400)]
    for k in (17, 250, 251, 399):
        rows[k] = rows[k].split(",")[0] + ",bad"
    p = _write(tmp_path, STEP + "time [s],torque [N*m]\n" + "\n".join(rows) + "\n")
    problems = _problems(p)
    assert [(q.line, q.column) for q in problems] == [(k + 4, 7) for k in (17, 250, 251, 399)]


def test_time_error_is_located_without_a_full_scan(tmp_path):
    rows = "".join(f"{k * 0.001:.3f},{k}\n" for k in range(1000)).replace("0.700,700", "0.100,700")
    (p,) = _problems(_write(tmp_path, STEP + "time [s],torque [N*m]\n" + rows))
    assert (p.line, p.column) == (704, 1) and "does not come after 0.699 (line 703)" in p.message
