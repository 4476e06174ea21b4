"""``--plot FILE`` on size, simulate, check and motor, and ``asc figures -o DIR``."""

from __future__ import annotations

import re
import sys

import pytest
from conftest import REPORT_FIGURES, ROOT, needs, svg_texts

pytestmark = needs("matplotlib")

EXAMPLES = ROOT / "configs" / "bench" / "examples"


def test_size_plot_svg_keeps_text_and_stamp(run_cli, tmp_path):
    out = tmp_path / "size.svg"
    r = run_cli(["size", "--plot", out, "-f", "json"])
    assert r.exit_code == 0, r.output
    svg = out.read_text(encoding="utf-8")
    for text in ("Target roll angle (Fig. 4)", "(Fig. 7)", "(Fig. 8)", "(Fig. 10)", "reference.yaml · sha256 "):
        assert text in svg
    assert "front + rear · asc-sizing" in svg


@pytest.mark.parametrize(
    ("args", "title", "texts"),
    [
        (
            ["simulate", "step", "-V", "12", "-V", "17"],
            "Torque rate at each voltage (Fig. 15)",
            # both axes of both panels with their units, a curve per step voltage, the requirement
            (
                "time $t$ [s]",
                "output torque $T$ [N·m]",
                "step voltage $V$ [V]",
                "largest torque rate $dT/dt$ [N·m/s]",
                "12 V",
                "17 V",
            ),
        ),
        (
            ["simulate", "sine", "--frequency", "2"],
            "Torque frequency response",
            ("frequency $f$ [Hz]", "phase lag [deg]", "gain output/command [-]", "45° lag"),
        ),
        (
            ["simulate", "hold"],
            "current reduction (Fig. 21)",
            (
                "time $t$ [s]",
                "motor current $i$ [A]",
                r"output angle $\theta$ [deg]",
                "with reduction",
                "without reduction",
            ),
        ),
    ],
)
def test_simulate_plot(run_cli, tmp_path, args, title, texts):
    out = tmp_path / "sim.svg"
    r = run_cli([*args, "--plot", out])
    assert r.exit_code == 0, r.output
    drawn = svg_texts(out.read_text(encoding="utf-8"))
    assert any(title in t for t in drawn)
    assert set(texts) <= set(drawn), set(texts) - set(drawn)


def test_check_plot_pdf_has_a_page_per_trace(run_cli, tmp_path):
    out = tmp_path / "bench.pdf"
    # --no-model: the pages draw the recorded traces (the model overlays are tested in test_figures
    # and drawn in the report)
    traces = [EXAMPLES / "front-step-17V.csv", EXAMPLES / "front-stiffness.csv"]  # two kinds of record
    r = run_cli(["check", *traces, "--plot", out, "-f", "json", "--no-model"])
    assert r.exit_code == 0, r.output
    data = out.read_bytes()
    n_traces = len(traces)
    assert data.startswith(b"%PDF") and len(re.findall(rb"/Type /Page\b", data)) == n_traces


def test_check_plot_needs_a_trace(run_cli, tmp_path):
    out = tmp_path / "bench.png"
    r = run_cli(["check", ROOT / "configs" / "bench" / "reference-table4.csv", "--plot", out])
    assert r.exit_code == 2 and "no recorded trace" in r.stderr
    assert not out.exists()


@pytest.mark.slow  # the motor study again, as PNG (test_motor_cli reads the SVG's content)
def test_motor_plot_png(run_cli, tmp_path):
    out = tmp_path / "motor.png"
    r = run_cli(["motor", "--plot", out, "-f", "json"])
    assert r.exit_code == 0, r.output
    png = out.read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and int.from_bytes(png[16:20], "big") > 600  # signature, IHDR width


@pytest.mark.parametrize("cmd", [["size"], ["simulate", "hold"], ["check", EXAMPLES], ["motor"]])
def test_unknown_plot_format_exits_2(run_cli, tmp_path, cmd):
    r = run_cli([*cmd, "--plot", tmp_path / "x.jpg"])
    assert r.exit_code == 2 and ".png, .svg or .pdf" in r.stderr


def test_plot_without_matplotlib_is_a_clear_error(run_cli, tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "matplotlib", None)
    out = tmp_path / "s.svg"
    r = run_cli(["size", "--plot", out])
    assert r.exit_code == 2 and "matplotlib" in r.stderr and not out.exists()


@pytest.mark.slow  # every figure of both axles drawn again as PNG (the default tier draws them in the report)
def test_figures_writes_one_file_per_figure(run_cli, tmp_path):
    out = tmp_path / "figs"
    r = run_cli(["figures", "-o", out, "-f", "png"])
    assert r.exit_code == 0, r.output
    names = sorted(p.name for p in out.iterdir())
    assert names == sorted(f"{n}.png" for n in REPORT_FIGURES)
    assert all(p.read_bytes().startswith(b"\x89PNG") for p in out.iterdir())
    assert sorted(r.stdout.splitlines()) == sorted(str(out / n) for n in names)


def test_figures_into_a_file_is_a_usage_error(run_cli, tmp_path):
    f = tmp_path / "file"
    f.write_text("x", encoding="utf-8")
    r = run_cli(["figures", "-o", f])
    assert r.exit_code == 2 and f.read_text(encoding="utf-8") == "x"


def test_size_without_plot_never_imports_matplotlib():
    import subprocess

    code = (
        "import sys\n"
        "from asc_sizing.cli import app\n"
        "try:\n"
        "    app(['size', '-f', 'json'])\n"
        "except SystemExit as e:\n"
        "    assert e.code == 0, e.code\n"
        "print(sorted(m for m in sys.modules if m.split('.')[0] == 'matplotlib'), file=sys.stderr)\n"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert proc.stderr.strip() == "[]"
