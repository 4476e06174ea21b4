"""A content-addressed cache of built requirement sheets, so a repeated ``asc size`` is instant.

The key is the SHA-256 of the spec's bytes, the tool version, the Python version and a
fingerprint of the code that computes the sheet (size and modification time of every module of
the package, and of numpy and pydantic), so any change of input or code misses. Only sheets
built from a spec that validated are stored, so bad input is always reported. Entries are the
sheet's JSON form (floats written with ``repr``, which reads back bit for bit) in the user cache directory:
``$ASC_CACHE_DIR``, else ``$XDG_CACHE_HOME/asc-sizing``, else ``~/.cache/asc-sizing``. A cache
that cannot be read or written is ignored. ``asc size --no-cache`` bypasses it.

An entry is never trusted: it carries its key, the sha256 of the spec's bytes and the sha256 of
its own content, and a read entry must match all three, read back into a sheet, and hold checks
whose verdict agrees with their own numbers (:func:`consistent`). Anything else (an edited
requirement, a flipped ``passed``, a truncated or malformed file, JSON nested too deeply, an
entry of another spec under this key) is a miss: the sheet is computed again and the entry
rewritten. A shared or restored CI cache therefore cannot change a verdict.
"""

from __future__ import annotations

import hashlib
import json
import os
import sys
from pathlib import Path

from asc_sizing import __version__
from asc_sizing.sheet.serial import sheet_data, sheet_exact
from asc_sizing.sheet.serial import sheet_from_data as serial_sheet_from_data
from asc_sizing.sheet.types import Sheet

FORMAT = 3  # layout of a cache entry
MAX_ENTRY_BYTES = 20_000_000  # a larger file is no entry of this cache


def cache_dir() -> Path:
    """The directory of the cache entries (not created here)."""
    if os.environ.get("ASC_CACHE_DIR"):
        return Path(os.environ["ASC_CACHE_DIR"])
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "asc-sizing"


def _code_fingerprint() -> str:
    """Size and modification time of every module of the package, numpy and pydantic."""
    import importlib.util

    root = Path(__file__).resolve().parents[1]
    parts = [f"{__version__}|{FORMAT}|{sys.version}"]
    for path in sorted(root.rglob("*.py")):
        try:
            st = path.stat()
        except OSError:  # removed while listed (the package is being updated): a distinct key
            parts.append(f"{path.relative_to(root)}|gone")
            continue
        parts.append(f"{path.relative_to(root)}|{st.st_size}|{st.st_mtime_ns}")
    for dep in ("numpy", "pydantic", "pydantic_core"):
        spec = importlib.util.find_spec(dep)
        if spec is not None and spec.origin:
            st = os.stat(spec.origin)
            parts.append(f"{dep}|{spec.origin}|{st.st_size}|{st.st_mtime_ns}")
    return "\n".join(parts)


def cache_key(raw: bytes, annotate=None) -> str:
    """The key of the sheet of a spec whose file holds ``raw`` (with the additions of ``annotate``,
    a function named in the key)."""
    h = hashlib.sha256()
    h.update(_code_fingerprint().encode())
    h.update(b"\0")
    if annotate is not None:
        h.update(f"{annotate.__module__}.{annotate.__qualname__}".encode())
        h.update(b"\0")
    h.update(raw)
    return h.hexdigest()


# ---------------------------------------------------------------- entries
def sheet_to_data(sheet: Sheet) -> dict:
    """The cache entry of ``sheet``: its JSON contract form (:func:`~asc_sizing.sheet.serial.sheet_data`,
    floats unrounded) and, under ``exact``, the fields that form states only in words (the
    ``config_path`` and ``strict`` of a hit come from the run that reads it)."""
    return {**sheet_data(sheet), "exact": sheet_exact(sheet)}


def sheet_from_data(d: dict, config_path: str, strict: bool) -> Sheet:
    """The :class:`Sheet` that :func:`sheet_to_data` wrote."""
    return serial_sheet_from_data(d, d["exact"], config_path, strict)


# ---------------------------------------------------------------- reading and writing entries
def _digest(data: dict) -> str:
    """sha256 of the canonical JSON of an entry's sheet data."""
    text = json.dumps(data, sort_keys=True, separators=(",", ":"), allow_nan=True)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def _holds(c) -> bool | None:
    """What a check's own numbers say of it: ``value op limit`` for ``>=`` and ``<=`` (None where
    the numbers do not decide it alone)."""
    if c.passed is None or c.value is None or c.limit is None or c.op not in (">=", "<="):
        return None
    return c.value >= c.limit if c.op == ">=" else c.value <= c.limit


def consistent(sheet: Sheet) -> bool:
    """Whether every check of ``sheet`` that its own numbers decide has the verdict they give."""
    return all(_holds(c) in (None, c.passed) for a in sheet.actuators for c in a.checks)


def load(key: str, raw: bytes, config_path: str, strict: bool) -> Sheet | None:
    """The cached sheet of ``key`` for the spec bytes ``raw``, or None: missing, unreadable,
    malformed, of another layout, key or spec, edited (its digest), or inconsistent."""
    from asc_sizing.io.inputs import read_bytes

    try:
        entry = json.loads(read_bytes(cache_dir() / f"{key}.json", "cache entry", MAX_ENTRY_BYTES))
        if not (
            isinstance(entry, dict)
            and entry.get("format") == FORMAT
            and entry.get("key") == key
            and entry.get("spec_sha256") == hashlib.sha256(raw).hexdigest()
            and isinstance(entry.get("sheet"), dict)
            and entry.get("digest") == _digest(entry["sheet"])
            and entry["sheet"]["config"]["sha256"] == entry["spec_sha256"]
        ):
            return None
        sheet = sheet_from_data(entry["sheet"], config_path, strict)
        return sheet if consistent(sheet) else None
    except Exception:  # noqa: BLE001 - whatever an entry holds, it is a miss, never an error
        return None


def store(key: str, raw: bytes, sheet: Sheet) -> None:
    """Write the entry of ``key`` atomically; failures are ignored (the cache is an optimisation)."""
    from asc_sizing.io.outputs import replace

    try:
        data = json.loads(json.dumps(sheet_to_data(sheet), allow_nan=True))  # the form a reader sees
        entry = {
            "format": FORMAT,
            "key": key,
            "spec_sha256": hashlib.sha256(raw).hexdigest(),
            "digest": _digest(data),
            "sheet": data,
        }
        text = json.dumps(entry, allow_nan=True)
    except (TypeError, ValueError):
        return  # a value JSON cannot hold: not cached
    directory = cache_dir()
    try:
        directory.mkdir(parents=True, exist_ok=True)
        replace(directory / f"{key}.json", text.encode("utf-8"))
    except OSError:
        pass


def cached_build(
    cfg, config_path: str, raw: bytes, strict: bool = False, use_cache: bool = True, annotate=None
) -> Sheet:
    """:func:`~asc_sizing.sheet.build.build_sheet` of a validated spec, through the cache.

    ``annotate(cfg, sheet) -> sheet`` adds what a command shows beside the sheet (the hints of
    :func:`asc_sizing.design.gate.with_hints`); the cache keeps the annotated sheet under its own key.
    """
    key = None
    if use_cache:
        key = cache_key(raw, annotate)
        hit = load(key, raw, config_path, strict)
        if hit is not None:
            return hit
    return _build_and_store(cfg, config_path, raw, strict, key, annotate)


def _build_and_store(cfg, config_path: str, raw: bytes, strict: bool, key: str | None, annotate=None) -> Sheet:
    """Build (and annotate) the sheet and, when ``key`` is given (a cache miss), store it under that key."""
    from asc_sizing.sheet.build import build_sheet

    sheet = build_sheet(cfg, config_path, raw, strict=strict)
    if annotate is not None:
        sheet = annotate(cfg, sheet)
    if key is not None:
        store(key, raw, sheet)
    return sheet


def size_sheet(config: str | Path | None, strict: bool = False, use_cache: bool = True, annotate=None) -> Sheet:
    """The requirement sheet of the spec at ``config`` (None: the embedded reference vehicle), from
    the cache when an entry for its bytes exists (``annotate`` as in :func:`cached_build`); raises
    :class:`~asc_sizing.schema.loader.InputError` on bad input."""
    from asc_sizing.schema.loader import display_name, load_config, load_config_bytes, read_bytes

    if not use_cache:
        cfg, path, raw = load_config(config)
        return _build_and_store(cfg, path, raw, strict, None, annotate)
    if config is None:
        from importlib import resources

        raw = resources.files("asc_sizing.data").joinpath("reference.yaml").read_bytes()
        display = "embedded:reference.yaml"
    else:
        raw, display = read_bytes(config), display_name(config)
    key = cache_key(raw, annotate)
    hit = load(key, raw, display, strict)
    if hit is not None:
        return hit
    # the bytes already read are validated (standard input cannot be read twice)
    cfg, path, raw = load_config_bytes(raw, display)
    return _build_and_store(cfg, path, raw, strict, key, annotate)
