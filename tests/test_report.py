"""``asc report``: the HTML page holds the sheet, every structured check with its terms, the
inputs with their spec lines, every figure with stamp and caption, and nothing external."""

from __future__ import annotations

import hashlib
import re
from html import escape
from pathlib import Path

import pytest
from conftest import REFERENCE_YAML, REPORT_FIGURES, ROOT, line_of, needs

from asc_sizing.output.escape import slug  # element ids are slugs

pytestmark = needs("matplotlib")

FIGURES = REPORT_FIGURES


@pytest.fixture(scope="module")
def page(bench_report) -> str:
    return bench_report.read_text(encoding="utf-8")


@pytest.fixture(scope="module")
def sheet(reference_sheet):
    return reference_sheet[3]


def _figures(page: str) -> dict[str, str]:
    return dict(re.findall(r"<figure id='fig-[^']+' data-figure='([^']+)'>(.*?)</figure>", page, flags=re.S))


def _section(page: str, sid: str) -> str:
    return re.search(rf"<section id='{sid}'[^>]*>(.*?)</section>", page, flags=re.S).group(1)


def _text(html: str) -> str:
    """The page's text outside the inline SVGs, without tags."""
    html = re.sub(r"<svg\b.*?</svg>", "", html, flags=re.S)
    return re.sub(r"<[^>]+>", "", html)


def test_header_names_spec_hash_version_and_command(page):
    from asc_sizing import __version__

    sha = hashlib.sha256(REFERENCE_YAML.read_bytes()).hexdigest()
    assert sha in page and f"asc-sizing {__version__}" in page
    assert "Sheet verdict: PASS" in page and "Bench verdict: PASS" in page
    assert re.search(r"<dt>Date</dt><dd>\d{4}-\d\d-\d\d \d\d:\d\d UTC</dd>", page)
    assert "<dt>Command</dt><dd><code>asc report" in page


def test_summary_first_then_sheet_checks_figures_and_the_inputs_as_appendix(page):
    order = [page.index(f"<section id='{sid}'") for sid in ("summary", "sheet", "checks", "bench", "figures")]
    order += [page.index(f"<section id='{sid}'") for sid in ("assumptions", "inputs", "reproduction")]
    assert order == sorted(order)
    assert page.index("<section id='summary'") < page.index("<figure")


def test_summary_gives_each_requirement_computed_effective_design_measured_and_margin(page, sheet):
    summary = _section(page, "summary")
    rows = re.findall(r"<tr><td><a href='#req-([a-z]+)-([a-z0-9-]+)'>(.*?)</tr>", summary, flags=re.S)
    assert {(a, q) for a, q, _ in rows} == {(a.axle, slug(q.id)) for a in sheet.actuators for q in a.requirements}
    front = {q: body for a, q, body in rows if a == "front"}
    torque = front["torque"]
    # computed 650.9 N*m, effective min. 585 N*m (Table 2's override), design: the transient model's
    # stalled torque; measured 763.5 N*m on the example record: margin 763.5 - 585 = 178.5 N*m = +30.5 %
    assert "650.9 N·m" in torque and "min. <span class='q'>585 N·m</span> ⚑" in torque
    assert "#check-front-torque-model" in torque and "763.5 N·m" in torque
    assert (
        "<span class='q'>178.5 N·m</span> <span class='q'>(+30.5 %)</span> <span class='small'>bench</span>" in torque
    )
    # no bench record of the diameter: the margin is the motor check's, 103 - 85.26 = 17.74 mm
    diameter = front["diameter"]
    assert "17.74 mm" in diameter and "design" in diameter and "not verified" in diameter
    assert "<h3>Checks that fail or warn</h3>" in summary
    assert summary.count("<li>") == 2 and "front.override_torque" in summary and "front.override_torque_rate" in summary


def test_sheet_rows_with_computed_effective_and_override(page, sheet):
    for a in sheet.actuators:
        for q in a.requirements:
            row = re.search(rf"<tr id='{slug('req-' + a.axle + '-' + q.id)}'>(.*?)</tr>", page, flags=re.S).group(1)
            assert escape(q.source) in row
            if q.override_reason:
                assert escape(q.override_reason, quote=True) in row
    front = re.search(r"<tr id='req-front-torque'>(.*?)</tr>", page, flags=re.S).group(1)
    assert ">650.9 N·m<" in front and ">585 N·m<" in front  # computed and Table 2's override
    point = (
        "at: β = <span class='q'>0.7</span>; a_y = <span class='q'>5 m/s²</span>; "
        "roll angle φ = <span class='q'>1 deg</span>"
    )
    assert point in front  # the requirement point (Fig. 8)


def test_every_check_shows_its_structured_terms(page, sheet):
    for a in sheet.actuators:
        for c in a.checks:
            row = re.search(rf"<tr id='{slug('check-' + a.axle + '-' + c.id)}'>(.*?)</tr>", page, flags=re.S)
            assert row, (a.axle, c.id)
            row = row.group(1)
            if c.eq:
                assert escape(c.eq) in row
            if c.expression:
                assert escape(c.expression) in row
            for t in c.terms:
                assert f"<code>{escape(t.sym)}</code> = " in row, (c.id, t.sym)
    hold = re.search(r"<tr id='check-front-holding-torque'>(.*?)</tr>", page, flags=re.S).group(1)
    # Eq. (19) by hand: 0.73 * 0.51 * 1223 N*m = 455 N*m against the 585 N*m requirement
    assert "<span class='q'>585 N·m</span> ≥ <span class='q'>455.2 N·m</span>" in hold
    assert "+<span class='q'>129.8 N·m</span> <span class='q'>(+28.5 %)</span>" in hold


def test_inputs_appendix_shows_what_the_spec_sets_and_hides_the_defaults(page, reference_text):
    inputs = _section(page, "inputs")
    given, _, defaults = inputs.partition("<details id='defaults'>")
    n = line_of(reference_text, "sprung_mass: 1762 kg")
    row = re.search(r"<tr id='in-vehicle-sprung-mass' class=''>(.*?)</tr>", given, flags=re.S).group(1)
    assert f">{n}<" in row and "1762 kg" in row and "W_s (Table 1)" in row
    assumed = re.search(r"<tr id='in-vehicle-rear-coil-roll-rate' class='([^']*)'>", given).group(1)
    assert assumed == "assumed"
    rear_gear = re.search(r"<tr id='in-actuators-rear-gear-ratio' class='([^']*)'>", given).group(1)
    assert rear_gear == "assumed"  # the section comment "ASSUMED: the paper specifies the front actuator only"
    default = re.search(r"<tr id='in-simulation-step-duration' class='([^']*)'>(.*?)</tr>", defaults, flags=re.S)
    assert default.group(1) == "default" and "not set (derived)" in default.group(2)
    assert "class='default'" not in given and "class='assumed default'" not in given
    # 0.5 mm as written, in engineering notation with its unit (not 5.00000e-04)
    airgap = re.search(r"<tr id='in-actuators-front-motor-design-airgap'[^>]*>(.*?)</tr>", given, flags=re.S)
    assert "<code>0.5 mm</code>" in airgap.group(1) and "500 µm" in airgap.group(1)
    stiffness = re.search(r"<tr id='in-actuators-front-stiffness-total'[^>]*>(.*?)</tr>", given, flags=re.S)
    assert "49 N·m/deg" in stiffness.group(1)  # the sheet's unit, not 2807 N*m/rad
    # every requirement input links to its row
    for target in re.findall(r"<a href=\"#(in-[^\"]+)\">", page):
        assert f"<tr id='{target}'" in page


def test_numbers_carry_units_in_engineering_notation(page):
    text = _text(page)
    assert not re.search(r"\d\.\d+e[+-]\d\d", text), re.search(r".{40}\d\.\d+e[+-]\d\d.{20}", text)
    assert "15×10⁶ A/m²" in text  # the current density default, 1.5e7 A/m^2


def test_markdown_is_rendered_by_a_markdown_library(page):
    repro = _section(page, "reproduction")
    assert "<thead>" in repro and "<tbody>" in repro
    assert not re.search(r"<td[^>]*>\s*:?-{3,}:?\s*</td>", repro)  # no separator row read as data
    assert "<code>configs/reference.yaml</code>" in repro
    assert "[motor.md](motor.md)" not in repro and "motor.md" in repro  # a link keeps its text (offline page)


def test_every_figure_embedded_stamped_and_captioned(page):
    figs = _figures(page)
    sha8 = hashlib.sha256(REFERENCE_YAML.read_bytes()).hexdigest()[:8]
    for name in FIGURES:
        body = figs[name]
        assert body.startswith("<svg") and f"sha256 {sha8}" in body, name
        assert not re.match(r"<svg[^>]*\swidth=", body), name  # sized by the column, not in pt
        assert re.search(r"<figcaption><b>Figure \d+ \(Figs?\. [\d-]+\)\.</b>", body), name
    bench = [n for n in figs if n.startswith("bench-")]
    # one slug per record, [a-z0-9-] (front-step-17V.csv -> bench-front-step-17v)
    assert {"bench-front-step-17v", "bench-front-stall-40a", "bench-front-sine", "bench-front-stiffness"} <= set(bench)
    ids = re.findall(r' id="([^"]+)"', page)
    assert len(ids) == len(set(ids)), "element ids repeat between inline figures"


def test_self_contained(page):
    for pattern in (r"<link\b", r"<script\b", r"<img\b", r"<iframe\b", r"@import", r"url\(\s*['\"]?https?:"):
        assert not re.search(pattern, page, flags=re.I), pattern
    refs = re.findall(r"(?:href|src)=[\"']([^\"']+)", page)
    assert all(r.startswith("#") for r in refs), [r for r in refs if not r.startswith("#")][:5]
    assert "@page { size: A4" in page


def test_bench_verdict_evidence_and_reproduction(page):
    assert "front-step-17V.csv" in page
    assert "Identified parameters" not in page  # the session's report is made with --no-model
    assert "<h2>Appendix B. Paper reproduction</h2>" in page
    assert "m_af, β = 0.52, 5 m/s², φ = 0.01745 rad (Fig. 7 peak)" in page  # docs/paper-reproduction.md


@pytest.mark.slow  # a second full report (every figure drawn again): the slow tier
def test_second_spec_reads_on_its_own(run_cli, tmp_path):
    out = tmp_path / "suv.html"
    r = run_cli(["report", ROOT / "configs" / "suv-example.yaml", "-o", out])
    assert r.exit_code == 1, r.output  # the example's rear torque rate falls short
    page = out.read_text(encoding="utf-8")
    assert "Sheet verdict: FAIL" in page and "not the reference vehicle" in page
    row = re.search(r"<tr id='check-rear-torque-rate-model'>(.*?)</tr>", page, flags=re.S).group(1)
    assert 'class="fail"' in row
    summary = _section(page, "summary")  # the failing check and its hints on the first page
    assert "rear.torque_rate_model" in summary and "Hints: one input at a time" in summary
    assert {f"{n}" for n in FIGURES} <= set(_figures(page))
    assert "blend (smooth)" in _figures(page)["fig04-target-roll"]


@pytest.mark.slow  # the gear identification of the example traces, then every figure again
def test_report_with_the_model_shows_the_identified_gear(run_cli, tmp_path):
    out = tmp_path / "report.html"
    r = run_cli(["report", REFERENCE_YAML, "--bench", ROOT / "configs" / "bench" / "examples", "-o", out])
    assert r.exit_code == 0, r.output
    page = out.read_text(encoding="utf-8")
    section = page.split("Identified parameters, front actuator", 1)[1].split("</table>", 1)[0]
    value = dict(re.findall(r"<tr><td>(tau_b|eta_p)</td><td class='num'><span class='q'>([\d.]+)", section))
    # the example traces were made with tau_b = 0.5 N*m and eta_p = 0.70 plus 1 N*m of noise: the
    # tolerances of the fit on such records (test_bench_identify: 0.02 N*m, 0.005)
    assert float(value["tau_b"]) == pytest.approx(0.5, abs=0.02)
    assert float(value["eta_p"]) == pytest.approx(0.70, abs=0.005)
    assert "model, identified parameters" in _figures(page)["bench-front-step-17v"]


def test_bad_input_writes_nothing(run_cli, write_config, tmp_path):
    out = tmp_path / "r.html"
    out.write_text("previous", encoding="utf-8")
    cfg = write_config({"sprung_mass: 1762 kg": "sprung_mass: 1762 m"})
    r = run_cli(["report", cfg.path, "-o", out])
    assert r.exit_code == 2 and r.error_lines()
    assert out.read_text(encoding="utf-8") == "previous"
    r = run_cli(["report", "-o", tmp_path / "r.docx"])
    assert r.exit_code == 2 and not (tmp_path / "r.docx").exists()


@pytest.mark.slow  # every figure drawn again, as PDF pages: the slow tier
def test_pdf_report_has_a_page_per_figure(run_cli, tmp_path):
    out = tmp_path / "r.pdf"
    r = run_cli(["report", "-o", out])
    assert r.exit_code == 0, r.output
    data = out.read_bytes()
    assert data.startswith(b"%PDF")
    assert len(re.findall(rb"/Type /Page\b", data)) == 1 + len(FIGURES)  # summary page + every figure


def test_paper_reproduction_ships_with_the_package():
    from asc_sizing.output.html.assumptions import reproduction_markdown

    assert reproduction_markdown() == (ROOT / "docs" / "paper-reproduction.md").read_text(encoding="utf-8")
    assert Path(ROOT / "asc_sizing" / "data" / "paper-reproduction.md").resolve().name == "paper-reproduction.md"


HOSTILE_NAMES = [
    'x"><img src=x onerror=alert(1)><a href=https:evil.example>CLICK<',
    'x"><meta http-equiv=refresh content="0;url=pwned.html">',
    "a&b 'quoted' \n<new line>/../..",
]


@pytest.mark.parametrize("name", HOSTILE_NAMES)
def test_a_hostile_figure_name_puts_no_markup_into_the_page(name):
    # the name reaches the page as the figure's id, its data attribute and the prefix of every id
    # inside its SVG: the prefix used to be pasted in as it came
    from asc_sizing.output.figures import EncodedFigure
    from asc_sizing.output.html.report import figures_section

    svg = b'<?xml version="1.0"?>\n<svg xmlns="http://www.w3.org/2000/svg"><g id="p1"><use href="#p1"/></g></svg>'
    html = figures_section([EncodedFigure(f"bench-{name}", "Table 4", f"Bench record {name}.csv", svg)])
    assert "<img" not in html and "<meta" not in html and "<a " not in html
    ids = re.findall(r"""\bid=['"]([^'"]*)['"]""", html)
    assert ids and all(re.fullmatch(r"[a-z0-9-]+", i) for i in ids), ids
    assert escape(f"Bench record {name}.csv") in html


def test_a_hostile_bench_file_name_gives_a_slug_figure_name(tmp_path):
    from asc_sizing.output.escape import unique_slugs

    names = unique_slugs([f"{tmp_path}/{n}.csv" for n in HOSTILE_NAMES])
    assert all(re.fullmatch(r"[a-z0-9-]+", n) for n in names) and len(set(names)) == len(names)
