"""The sheet cache of ``asc size``: a hit prints exactly what a fresh computation prints."""

from __future__ import annotations

import hashlib
import json

import pytest

from asc_sizing.schema.loader import load_config
from asc_sizing.sheet import cache
from asc_sizing.sheet.build import build_sheet


@pytest.fixture
def cache_dir(tmp_path, monkeypatch):
    d = tmp_path / "cache"
    monkeypatch.setenv("ASC_CACHE_DIR", str(d))
    return d


@pytest.mark.parametrize("fmt", ["json", pytest.param("markdown", marks=pytest.mark.slow), "table"])
def test_cached_output_is_byte_identical(run_cli, cache_dir, write_config, fmt):
    spec = write_config({"sprung_mass: 1762 kg": "sprung_mass: 1700 kg"}).path
    fresh = run_cli(["size", spec, "--format", fmt, "--no-cache"])
    assert not cache_dir.exists()  # --no-cache neither reads nor writes
    first = run_cli(["size", spec, "--format", fmt])  # computes and stores
    assert len(list(cache_dir.glob("*.json"))) == 1
    hit = run_cli(["size", spec, "--format", fmt])
    assert fresh.exit_code == first.exit_code == hit.exit_code == 0
    assert fresh.stdout == first.stdout == hit.stdout


def test_round_trip_keeps_every_field(cache_dir):
    cfg, path, raw = load_config(None)
    sheet = build_sheet(cfg, path, raw, strict=True)
    back = cache.sheet_from_data(json.loads(json.dumps(cache.sheet_to_data(sheet))), path, True)
    assert back == sheet  # dataclass equality: every float bit for bit, tuples as tuples


def test_a_changed_spec_misses_and_bad_input_is_never_cached(run_cli, cache_dir, write_config):
    a = write_config({"sprung_mass: 1762 kg": "sprung_mass: 1700 kg"}, name="a.yaml")
    # both pass with a margin (no hints to search): the sheets differ by the mass alone
    b = write_config({"sprung_mass: 1762 kg": "sprung_mass: 1740 kg"}, name="b.yaml")
    ja, jb = (json.loads(run_cli(["size", p.path, "-f", "json"]).stdout) for p in (a, b))
    assert ja["config"]["sha256"] != jb["config"]["sha256"]
    assert ja["actuators"][0]["requirements"][0]["computed"] != jb["actuators"][0]["requirements"][0]["computed"]
    bad = write_config({"sprung_mass: 1762 kg": "sprung_mass: 1762 m"}, name="bad.yaml")
    n = len(list(cache_dir.glob("*.json")))
    for _ in range(2):
        res = run_cli(["size", bad.path])
        assert res.exit_code == 2 and res.error_lines()
    assert len(list(cache_dir.glob("*.json"))) == n


def test_a_corrupt_entry_is_ignored_and_replaced(run_cli, cache_dir, write_config):
    spec = write_config().path
    expected = run_cli(["size", spec, "-f", "json", "--no-cache"]).stdout
    run_cli(["size", spec, "-f", "json"])
    (entry,) = cache_dir.glob("*.json")
    entry.write_text("{not json", encoding="utf-8")
    assert run_cli(["size", spec, "-f", "json"]).stdout == expected
    assert json.loads(entry.read_text(encoding="utf-8"))["sheet"]["actuators"]


def test_an_unwritable_cache_directory_is_ignored(run_cli, tmp_path, monkeypatch, write_config):
    blocker = tmp_path / "file"
    blocker.write_text("x", encoding="utf-8")
    monkeypatch.setenv("ASC_CACHE_DIR", str(blocker / "sub"))  # below a file: cannot be created
    res = run_cli(["size", write_config().path, "-f", "json"])
    assert res.exit_code == 0 and json.loads(res.stdout)["verdict"] == "pass"


def test_the_key_follows_the_bytes_and_the_code(monkeypatch):
    k = cache.cache_key(b"a: 1\n")
    assert k == cache.cache_key(b"a: 1\n") and k != cache.cache_key(b"a: 2\n")
    monkeypatch.setattr(cache, "__version__", "9.9.9")
    assert cache.cache_key(b"a: 1\n") != k


def test_check_and_diff_read_the_cache_and_print_the_same(run_cli, cache_dir):
    bench = "configs/bench/reference-table4.csv"
    for n, args in enumerate(
        (["check", bench, "-f", "json", "--no-model"], ["diff", "configs/reference.yaml", "configs/reference.yaml"])
    ):
        fresh = run_cli([*args, "--no-cache"])
        assert len(list(cache_dir.glob("*.json"))) == n  # --no-cache stores nothing
        first, hit = run_cli(args), run_cli(args)
        assert fresh.exit_code == first.exit_code == hit.exit_code
        assert fresh.stdout == first.stdout == hit.stdout
    assert len(list(cache_dir.glob("*.json"))) == 1  # configs/reference.yaml has the embedded bytes: one entry


def _entry(cache_dir):
    (entry,) = cache_dir.glob("*.json")
    return entry


def _torque_row(doc):
    return next(r for r in doc["actuators"][0]["requirements"] if r["id"] == "torque")


def test_an_edited_entry_is_never_trusted(run_cli, cache_dir, write_config):
    spec = write_config().path
    expected = run_cli(["size", spec, "-f", "json", "--no-cache"]).stdout
    assert _torque_row(json.loads(expected))["value"] == 585
    run_cli(["size", spec, "-f", "json"])
    entry = _entry(cache_dir)
    doc = json.loads(entry.read_text(encoding="utf-8"))
    # a 1 N*m torque requirement, written where the sheet keeps it (this layout or the one before)
    rows = doc.get("sheet", doc)["actuators"][0]["requirements"]
    next(r for r in rows if r["id"] == "torque")["value"] = 1.0
    entry.write_text(json.dumps(doc), encoding="utf-8")
    res = run_cli(["size", spec, "-f", "json"])
    assert res.exit_code == 0 and res.stdout == expected  # printed 1 N*m before
    assert json.loads(entry.read_text(encoding="utf-8"))["digest"] == doc.get("digest")  # rewritten


def test_a_flipped_verdict_with_a_matching_digest_is_a_miss(run_cli, cache_dir, write_config):
    spec = write_config().path
    expected = run_cli(["size", spec, "-f", "json", "--no-cache"]).stdout
    run_cli(["size", spec, "-f", "json"])
    entry = _entry(cache_dir)
    doc = json.loads(entry.read_text(encoding="utf-8"))
    sheet = doc.get("sheet", doc)
    check = sheet["actuators"][0]["checks"][0]
    check["passed"] = not check["passed"]
    if "digest" in doc:
        doc["digest"] = cache._digest(sheet)  # re-signed, as a careful editor would
    entry.write_text(json.dumps(doc), encoding="utf-8")
    assert run_cli(["size", spec, "-f", "json"]).stdout == expected


def _requirements_x(doc):
    sheet = doc.get("sheet", doc)  # the sheet's data, in this layout or the one before
    sheet["actuators"][0]["requirements"] = ["x"]
    return json.dumps(doc)


def _deep(doc):
    sheet = doc.get("sheet", doc)
    sheet["actuators"][0]["extra_nesting"] = "@@"
    return json.dumps(doc).replace('"@@"', "[" * 100_000 + "]" * 100_000)


@pytest.mark.parametrize(
    "edit",
    [_requirements_x, _deep, lambda doc: '["x"]', lambda doc: "", lambda doc: "\x00\xff"],
    ids=["requirements-x", "deep", "list", "empty", "binary"],
)
def test_a_malformed_entry_is_a_miss_not_exit_3(run_cli, cache_dir, write_config, edit):
    spec = write_config().path
    expected = run_cli(["size", spec, "-f", "json", "--no-cache"]).stdout
    run_cli(["size", spec, "-f", "json"])
    entry = _entry(cache_dir)
    entry.write_bytes(edit(json.loads(entry.read_text(encoding="utf-8"))).encode("utf-8", "surrogateescape"))
    res = run_cli(["size", spec, "-f", "json"])
    assert res.exit_code == 0, res.output  # requirements ["x"] and the deep entry were exit 3
    assert res.stdout == expected


def test_an_entry_of_another_spec_under_this_key_is_a_miss(run_cli, cache_dir, write_config):
    a = write_config({"sprung_mass: 1762 kg": "sprung_mass: 1700 kg"}, name="a.yaml").path
    b = write_config({"sprung_mass: 1762 kg": "sprung_mass: 1800 kg"}, name="b.yaml").path
    run_cli(["size", a, "-f", "json"])
    expected_b = run_cli(["size", b, "-f", "json"]).stdout  # computed (and stored), as --no-cache would
    entries = {json.loads(p.read_text())["spec_sha256"]: p for p in cache_dir.glob("*.json")}
    pa, pb = (entries[hashlib.sha256(p.read_bytes()).hexdigest()] for p in (a, b))
    pb.write_bytes(pa.read_bytes())  # a's entry, intact, under b's key
    assert run_cli(["size", b, "-f", "json"]).stdout == expected_b
