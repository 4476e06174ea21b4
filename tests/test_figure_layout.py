"""Figures a reviewer can read: no text crosses another text, a legend, a data line or a marker
(measured on matplotlib's drawn extents, :mod:`figure_layout`), symbols in mathtext, Fig. 7 at
the paper's beta = 0.52, ``--dpi`` and text kept as text in SVG."""

from __future__ import annotations

import re

import numpy as np
import pytest

pytest.importorskip("matplotlib")

from figure_layout import layout_problems  # noqa: E402

from asc_sizing.schema.loader import load_config  # noqa: E402


@pytest.fixture(scope="module")
def reference():
    from asc_sizing.sheet.build import build_sheet

    cfg, path, raw = load_config(None)
    return cfg, path, raw, build_sheet(cfg, path, raw)


@pytest.fixture(scope="module")
def sizing(reference):
    from asc_sizing.cli._figures import sizing_items
    from asc_sizing.output.figures import Stamp

    cfg, path, raw, sheet = reference
    return {it.name: it for it in sizing_items(cfg, sheet, Stamp.of(path, raw, "front + rear"))}


def _draw(item):
    from asc_sizing.output.figures._backend import pyplot

    fig = item.draw()
    yield fig
    pyplot().close(fig)


def test_the_layout_test_finds_what_hides_a_reading():
    """A figure made to be unreadable: every kind of crossing is reported."""
    from asc_sizing.output.figures._backend import pyplot

    plt = pyplot()
    fig, ax = plt.subplots(figsize=(5, 4))
    x = np.linspace(0, 10, 50)
    ax.plot(x, x, label="rising line")
    ax.annotate("a label on the line", (5, 5), ha="center", va="center")
    ax.plot([2], [8], "s", ms=8, mfc="none", label="reference point")
    ax.plot([2], [8], "o", ms=7, label="design point")
    ax.legend(loc="lower right")
    ax.axhline(1.0, color="red", label="requirement")  # runs under the legend
    ax.text(0.2, 9.4, "text one", fontsize=12)
    ax.text(0.3, 9.3, "text two", fontsize=12)
    problems = layout_problems(fig)
    plt.close(fig)
    assert "data line 'rising line' crosses text 'a label on the line'" in problems
    assert "data line 'requirement' crosses legend" in problems
    assert "marker of 'reference point' hides a marker of 'design point'" in problems
    assert "text 'text one' overlaps text 'text two'" in problems


def test_sizing_figures_read_clearly(sizing):
    for name, item in sizing.items():
        for fig in _draw(item):
            assert layout_problems(fig) == [], name


def test_fig7_draws_the_papers_beta_and_others_on_request(reference, sizing):
    from asc_sizing.cli._figures import sizing_items
    from asc_sizing.output.figures import Stamp

    cfg, path, raw, sheet = reference
    for fig in _draw(sizing["fig07-actuator-torques"]):
        front = fig.axes[0]
        curves = [line for line in front.get_lines() if line.get_gid() and "-m_a-" in line.get_gid()]
        assert len(curves) == 1  # one beta: alpha = 48380 / 92710 = 0.5218 (Table 1), the paper's 0.52
        assert r"$\beta$ = 0.522" in front.get_title()
        # the paper's Fig. 7 (beta = 0.52): maximum active torque 390 N*m (Sec. 2.1.4 a); at alpha = 0.5218
        # the printed equations give 389.8 N*m (387.1 N*m at 0.52 exactly, docs/paper-reproduction.md)
        assert float(np.max(curves[0].get_ydata())) == pytest.approx(390.0, rel=0.01)
    items = sizing_items(cfg, sheet, Stamp.of(path, raw, "front + rear"), fig7_betas=(0.5, 0.7))
    fig7 = next(it for it in items if it.name == "fig07-actuator-torques")
    for fig in _draw(fig7):
        curves = [line for line in fig.axes[0].get_lines() if line.get_gid() and "-m_a-" in line.get_gid()]
        assert len(curves) == 2
        assert layout_problems(fig) == []


def test_symbols_are_mathtext(sizing):
    for fig in _draw(sizing["fig07-actuator-torques"]):
        ax = fig.axes[0]
        labels = [t.get_text() for t in fig.legends[0].get_texts()]
        assert "$m_a$ active torque (Eqs. 12-13)" in labels and any(r"$m_\varphi$" in t for t in labels)
        assert "$a_y$" in ax.get_xlabel()
        notes = [t.get_text() for t in ax.texts]
        assert any(r"$m_a \geq \eta_p\eta_n T_a$" in t for t in notes)


def test_dpi_sets_the_png_resolution_and_svg_keeps_its_text(sizing):
    from asc_sizing.output.figures import figure_bytes

    item = sizing["fig04-target-roll"]
    for fig in _draw(item):
        png150 = figure_bytes(fig, "png")
        png300 = figure_bytes(fig, "png", dpi=300)
        svg = figure_bytes(fig, "svg").decode()

    def size(png: bytes) -> tuple[int, int]:
        return int.from_bytes(png[16:20], "big"), int.from_bytes(png[20:24], "big")

    w, h = item.size
    assert size(png150) == (round(w * 150), round(h * 150))  # the default, 150 dpi
    assert size(png300) == (round(w * 300), round(h * 300))
    assert "<text" in svg and "Target roll angle (Fig. 4)" in re.sub(r"<[^>]+>", "", svg)
    assert "<image" not in svg  # vector, no raster in the SVG


@pytest.mark.slow
def test_every_figure_of_a_report_reads_clearly(tmp_path):
    """Every figure of the reference spec with the example bench traces, the vehicle in the loop
    and a small synthetic fleet."""
    from asc_sizing.cli._figures import figure_items

    pytest.importorskip("pyarrow")
    from asc_sizing.report.inputs import load_inputs
    from asc_sizing.usage.synth import FleetPlan, Sensors, TripPlan, VehicleModel, write_fleet

    cfg, _, _ = load_config(None)
    trips = [TripPlan(f"V{i % 2:03d}", f"T{i:04d}", ("urban", "mountain")[i % 2], 600.0, (5, i, 1)) for i in range(6)]
    fleet = write_fleet(tmp_path / "fleet", FleetPlan(VehicleModel.from_spec(cfg), Sensors(rate=25.0), trips, 5, 1.0))
    from conftest import REFERENCE_YAML, ROOT

    r = load_inputs(REFERENCE_YAML, [ROOT / "configs" / "bench" / "examples"], fleet_logs=[fleet])
    items = figure_items(r)
    names = {it.name for it in items}
    assert {"fig22-roll-lateral-acceleration", "fig24-power-road-classes", "fig05-fleet-lateral-acceleration"} <= names
    bad = {}
    for item in items:
        for fig in _draw(item):
            problems = layout_problems(fig)
            if problems:
                bad[item.name] = problems
    assert bad == {}


def test_the_drive_figures_draw_the_runs_they_are_given(reference):
    """Figs. 22-24 take finished drives and draw their numbers: the roll [deg] against a_y of
    each run, the current of each actuator (its envelope keeps every peak) with the holding phases
    shaded, and the per-road-class power of the summary against the hydraulic baseline. (Their
    layout: the slow test of every figure.)"""
    from asc_sizing.drive import manoeuvres, simulate
    from asc_sizing.drive.summary import DriveResult
    from asc_sizing.engine.curves import roll_curves
    from asc_sizing.output.figures import Stamp, drive_figures

    cfg, path, raw, _ = reference
    step = manoeuvres.iso7401(cfg, simulate.drive_spec(cfg))
    prepared = simulate.prepare(cfg, step)
    active = DriveResult.of(simulate.run_drive(cfg, step, prepared=prepared))
    passive = DriveResult.of(simulate.run_drive(cfg, step, passive=True, prepared=prepared))
    roads = {
        **active.summary,
        "mean_power": 12.5,
        "hydraulic_baseline_power": 190.0,
        "roads": [{"name": "urban", "mean_power": 7.3}, {"name": "mountain", "mean_power": 45.7}],
    }
    mix = DriveResult(active.series, roads)
    items = {
        it.name: it
        for it in drive_figures((active, passive), (active,), mix, roll_curves(cfg), Stamp.of(path, raw, "x"))
    }
    assert set(items) == {
        "fig22-roll-lateral-acceleration",
        "fig23-current-reduction-vehicle",
        "fig24-power-road-classes",
    }
    for fig in _draw(items["fig22-roll-lateral-acceleration"]):
        ax = fig.axes[0]
        lines = {line.get_gid(): line for line in ax.get_lines()}
        np.testing.assert_array_equal(lines["roll-0"].get_xdata(), active.series.lateral_acceleration)
        np.testing.assert_allclose(lines["roll-1"].get_ydata(), np.degrees(passive.series.roll))
    for fig in _draw(items["fig23-current-reduction-vehicle"]):
        front_i = next(line for line in fig.axes[0].get_lines() if line.get_gid() == "front-i")
        current = active.series.axles["front"].current
        assert float(np.max(front_i.get_ydata())) == float(np.max(current))
        assert float(np.min(front_i.get_ydata())) == float(np.min(current))
    for fig in _draw(items["fig24-power-road-classes"]):
        ax = fig.axes[0]
        assert [round(p.get_height(), 6) for p in ax.patches if p.get_gid()] == [7.3, 45.7, 12.5]
        assert any(line.get_gid() == "hydraulic" and line.get_ydata()[0] == 190.0 for line in ax.get_lines())
        assert [t.get_text() for t in ax.get_xticklabels()] == ["urban", "mountain", "all roads"]
