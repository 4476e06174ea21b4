"""What a design report holds, gathered once: the spec with its line positions and comments, the
sheet and the bench check. Its HTML and PDF forms are in :mod:`asc_sizing.output.html.report`
and :mod:`asc_sizing.output.pdf.report`."""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from pathlib import Path

ASSUMED_MARK = "ASSUMED"


@dataclass(frozen=True)
class SpecInput:
    """One leaf of the spec: field path, line in the file (None for a default), the text as
    written, the validated value (SI), the line's comment, and whether it is an assumption."""

    field: str
    line: int | None
    written: str
    value: object
    comment: str
    assumed: bool
    default: bool
    file: str = ""  # the file that sets it when not the spec (a targets fragment)


@dataclass(frozen=True)
class FleetInputs:
    """Fleet statistics a report shows (Figs. 5, 9, 10 from data).

    Attributes
    ----------
    result : UsageResult or None
        The statistics (:class:`~asc_sizing.usage.stats.UsageResult`); None when the logs a
        targets fragment names could not be read (``note`` says why).
    source : str
        Where they come from: ``--fleet`` logs or the provenance of a ``--targets`` fragment.
    note : str
        Why no statistics, or how they relate to the spec's targets.
    """

    result: object | None
    source: str
    note: str = ""


@dataclass(frozen=True)
class ReportInputs:
    """A spec (validated config, display path, bytes), its sheet, the bench data and its check
    (``None`` without ``--bench``), every input field with its line, and the fleet statistics
    (``None`` without fleet logs or a targets fragment)."""

    cfg: object
    path: str
    raw: bytes
    sheet: object
    bench: object | None  # BenchData
    check: object | None  # CheckReport
    inputs: tuple[SpecInput, ...]
    fleet: FleetInputs | None = None
    targets_path: str | None = None

    @property
    def sha256(self) -> str:
        return hashlib.sha256(self.raw).hexdigest()


def load_inputs(
    config: Path | None, bench_paths, model: bool = True, use_cache: bool = True, targets=None, fleet_logs=None
) -> ReportInputs:
    """Load the spec (with a ``targets`` fragment laid over it), the bench files and the fleet
    logs; build the sheet (through the sheet cache unless ``use_cache`` is False, with the hints
    of a failing check), the bench check and the fleet statistics. Fleet logs not given are
    those the fragment's provenance names, where they can be found. Raises
    :class:`~asc_sizing.schema.loader.InputError` on bad input."""
    from asc_sizing.design.gate import with_hints
    from asc_sizing.schema.loader import decode_utf8, load_config
    from asc_sizing.sheet.cache import cached_build

    loaded = load_config(config)
    spec_cfg, spec_path, spec_raw = loaded
    if targets is not None:
        from asc_sizing.schema.overlay import overlay_targets

        cfg, path, raw = overlay_targets(loaded, targets)
    else:
        cfg, path, raw = loaded
    data = check = None
    if bench_paths:
        from asc_sizing.bench.check import load_bench
        from asc_sizing.sheet.check import run_check

        data = load_bench(bench_paths, axles=cfg.axles)
        check = run_check(cfg, path, raw, data, model=model, use_cache=use_cache)
    sheet = cached_build(cfg, path, raw, use_cache=use_cache, annotate=with_hints)
    inputs = spec_inputs(decode_utf8(spec_raw, spec_path), spec_path, spec_cfg)
    if targets is not None:
        inputs = _with_fragment(inputs, targets, cfg)
    fleet = fleet_inputs(fleet_logs, targets)
    return ReportInputs(cfg, path, raw, sheet, data, check, inputs, fleet, None if targets is None else str(targets))


def _with_fragment(inputs: tuple[SpecInput, ...], fragment, cfg) -> tuple[SpecInput, ...]:
    """The spec's inputs with the ``targets`` fields a fragment sets taken from the fragment."""
    from asc_sizing.schema.loader import read_text

    text, _ = read_text(fragment)
    frag = {i.field: i for i in spec_inputs(text, str(fragment), cfg, only_given=True, file=str(fragment))}
    out = []
    for i in inputs:
        hit = frag.get(i.field)
        out.append(hit if hit is not None else i)
    return tuple(out)


def fleet_inputs(fleet_logs, targets) -> FleetInputs | None:
    """The fleet statistics of ``fleet_logs``, else of the logs a ``targets`` fragment's
    provenance names (found as written, or beside the fragment); None without either."""
    from asc_sizing.usage.params import KMH, UsageParams
    from asc_sizing.usage.run import fleet_statistics

    params = UsageParams()
    if fleet_logs:
        logs = [Path(p) for p in fleet_logs]
        source = "fleet logs " + ", ".join(str(p) for p in logs)
    elif targets is not None:
        prov = _provenance(targets)
        names = prov.get("data_set") or []
        if isinstance(names, str):
            names = [names]
        if not names:
            return FleetInputs(None, f"targets fragment {targets}", "its provenance names no fleet logs")
        base = Path(targets).parent
        logs = []
        for n in names:
            p = Path(str(n))
            logs.append(p if p.exists() or p.is_absolute() else base / p)
        missing = [str(p) for p in logs if not p.exists()]
        source = f"the fleet logs of the targets fragment {targets} (provenance: {', '.join(map(str, names))})"
        if missing:
            return FleetInputs(None, source, "not found: " + ", ".join(missing) + "; give them with --fleet")
        kw = {}
        for key, field, scale in (
            ("normal_use_quantile", "normal_use_quantile", 1.0),
            ("design_quantile", "design_quantile", 1.0),
            ("min_speed_kmh", "min_speed", KMH),
        ):
            if isinstance(prov.get(key), (int, float)):
                kw[field] = float(prov[key]) * scale
        params = UsageParams(**kw)
    else:
        return None
    return FleetInputs(fleet_statistics(logs, params), source)


def _provenance(fragment) -> dict:
    from asc_sizing.schema.loader import parse_yaml, read_text

    text, _ = read_text(fragment)
    data, _ = parse_yaml(text, str(fragment))
    prov = data.get("provenance") if isinstance(data, dict) else None
    return prov if isinstance(prov, dict) else {}


def split_comment(line: str) -> tuple[str, str]:
    """A YAML line as (code, comment): the comment is the text after a ``#`` that starts a
    comment (outside quotes, at the line start or after a blank), stripped."""
    quote = None
    for i, ch in enumerate(line):
        if quote:
            if ch == quote:
                quote = None
        elif ch in "'\"":
            quote = ch
        elif ch == "#" and (i == 0 or line[i - 1].isspace()):
            return line[:i].rstrip(), line[i + 1 :].strip()
    return line.rstrip(), ""


def spec_inputs(text: str, path: str, cfg, only_given: bool = False, file: str = "") -> tuple[SpecInput, ...]:
    """Every leaf field of the validated spec with its line, written text and comment; fields
    the file leaves out are listed as defaults (left out with ``only_given``). A field is an
    assumption when its line's comment, or the comment block just above its section, says
    ASSUMED. ``file`` names the file on each entry when it is not the spec."""
    from asc_sizing.schema.loader import parse_yaml

    data, pos = parse_yaml(text, path)
    lines = text.splitlines()
    dumped = cfg.model_dump(mode="json")
    out: list[SpecInput] = []

    def walk(node, given, prefix: tuple):
        if isinstance(node, dict):
            for k, v in node.items():
                walk(v, given.get(k) if isinstance(given, dict) else None, (*prefix, k))
            return
        field = ".".join(map(str, prefix))
        if prefix in pos and given is not None:
            line_no, col = pos[prefix]
            code, comment = split_comment(lines[line_no - 1] if line_no - 1 < len(lines) else "")
            written = code[col - 1 :].partition(":")[2].strip()
            assumed = ASSUMED_MARK in comment or _section_assumed(lines, prefix, pos)
            out.append(SpecInput(field, line_no, written or str(given), node, comment, assumed, False, file))
        elif not only_given:
            out.append(SpecInput(field, None, "", node, "", False, True))

    walk(dumped, data, ())
    return tuple(out)


def _section_assumed(lines: list[str], prefix: tuple, pos) -> bool:
    """True when a comment line directly under a parent key of ``prefix`` says ASSUMED (e.g. the
    rear actuator's "ASSUMED: the paper specifies the front actuator only")."""
    for n in range(len(prefix) - 1, 0, -1):
        parent = prefix[:n]
        if parent not in pos:
            continue
        i = pos[parent][0]  # the line after the parent key (0-based index = line number)
        while i < len(lines) and lines[i].lstrip().startswith("#"):
            if ASSUMED_MARK in lines[i]:
                return True
            i += 1
    return False
