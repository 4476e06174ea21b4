"""The steering feed-forward gain as the trade-off it is: docs/figures/feedforward-gain.svg and the
table of docs/drive.md.

The reference vehicle in the ISO 3888-1 lane change at 60 km/h (`asc drive -m iso3888-1 --vary
drive.feedforward_gain=0:1 --points 21`), once with the derived roll inertia (the default, 902
kg*m^2 about the roll axis) and once with the 600 kg*m^2 of earlier versions (a roll inertia of
240 kg*m^2 about the centre of gravity). It prints, per inertia, roll at 5 m/s^2, hysteresis,
mean power and the active moment's lag for each gain, the passive hysteresis, the range of gains
where the active hysteresis stays below it, and the derived gain; then it writes the figure.

About 40 s with numba. Run: ``.venv/bin/python benchmarks/feedforward_sweep.py [-o FILE]``.
"""

from __future__ import annotations

import argparse
import io
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    from asc_sizing.constants import DEG_PER_RAD
    from asc_sizing.drive import manoeuvres
    from asc_sizing.drive.simulate import drive_spec
    from asc_sizing.drive.sweep import run_sweep, with_drive
    from asc_sizing.output.figures import Stamp
    from asc_sizing.output.figures._backend import close_figure, pyplot, write_bytes
    from asc_sizing.output.figures.drive_sweep import sweep_figure
    from asc_sizing.schema.loader import load_config
    from asc_sizing.schema.paths import apply

    pyplot()  # the project's figure settings (SVG text as text, stable element ids)
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-o", "--output", type=Path, default=ROOT / "docs" / "figures" / "feedforward-gain.svg")
    ap.add_argument("--points", type=int, default=21)
    args = ap.parse_args()
    t0 = time.perf_counter()
    cfg, path, raw = load_config(None)
    cases = {
        "I_x 902 kg*m^2 (default)": with_drive(cfg),
        "I_x 600 kg*m^2 (earlier default)": apply(
            with_drive(cfg), {"drive.roll_inertia_cg": 600.0 - 1762.0 * 0.452**2}
        ),
    }
    sweeps = []
    for label, c in cases.items():
        s = run_sweep(c, "drive.feedforward_gain", "-", 0.0, 1.0, args.points, manoeuvres.iso3888, config_path=path)
        sweeps.append((label, s))
        p_h = s.passive["hysteresis_width_deg"]
        print(f"\n{label}: derived gain {s.spec_value:.4g}; passive hysteresis {p_h:.4g} deg")
        print("k_ff  roll@5  hyst   power  lag_ms")
        for x, r in zip(s.values, s.rows):
            print(
                f"{x:4.2f}  {r['roll_at_target_deg']:.4g}  {r['hysteresis_width_deg']:.4g}  "
                f"{r['mean_power']:.4g}  {r['moment_lag_ms']:.4g}"
            )
        below = [(round(a, 3), round(b, 3)) for a, b in s.hysteresis_below_passive()]
        print("hysteresis below passive for k_ff in", below)
    tol = drive_spec(cfg).checks.roll_target_tolerance * DEG_PER_RAD
    marks = (("derived", sweeps[0][1].spec_value), ("0.25 (earlier default)", 0.25))
    fig = sweep_figure(sweeps, Stamp.of(path, raw, "both axles"), (cfg.targets.roll_angle * DEG_PER_RAD, tol), marks)
    args.output.parent.mkdir(parents=True, exist_ok=True)
    buf = io.BytesIO()  # without a date or a creator block, so that the committed file is stable
    fig.savefig(buf, format=args.output.suffix.lstrip(".") or "svg", metadata={"Date": None, "Creator": None})
    close_figure(fig)
    write_bytes(args.output, buf.getvalue())
    print(f"\nwrote {args.output} ({time.perf_counter() - t0:.0f} s)")


if __name__ == "__main__":
    main()
