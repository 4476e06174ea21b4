"""Read a spec YAML safely, keep every key's line and column, and turn validation errors into
plain messages that name file, line, field path and what was expected."""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import yaml

from asc_sizing.io import inputs
from asc_sizing.io.inputs import STDIN, STDIN_DISPLAY, display_name  # noqa: F401  (the loader's names)
from asc_sizing.io.problems import InputError, Problem  # noqa: F401  (raised by every reader)

MAX_NODES = 100_000  # expanded size limit: an alias bomb fails fast instead of eating memory
MAX_BYTES = inputs.TEXT_BYTES
MAX_DEPTH = 50  # nesting levels; a spec needs five


Positions = dict[tuple, tuple[int, int]]  # field path -> (line, column), 1-based


def _at(node: yaml.Node, file: str, path: tuple, message: str) -> InputError:
    """An :class:`InputError` at ``node``'s position."""
    mark = node.start_mark
    return InputError([Problem(file, mark.line + 1, mark.column + 1, ".".join(map(str, path)), message)])


_NUMBER_TAGS = {"tag:yaml.org,2002:int", "tag:yaml.org,2002:float"}
# plain scalars YAML 1.1 reads as numbers most readers would not expect: sexagesimal ``1:20``
# (= 80) and a leading-zero octal ``0200`` (= 128)
_YAML11_NUMBER = re.compile(r"^[-+]?(?:[0-9][0-9_]*(?::[0-5]?[0-9])+(?:\.[0-9_]*)?|0[0-7_]*[1-7][0-7_]*)$")
_KIND = {yaml.SequenceNode: "a list", yaml.MappingNode: "a mapping", yaml.ScalarNode: "a value"}


def _scalar(node: yaml.ScalarNode, file: str, path: tuple) -> Any:
    """The Python value of a scalar; an explicit tag that does not fit (``!!float 1762 kg``,
    ``!!int 2.5``) or a number too long to read is an :class:`InputError` at the node."""
    if not node.style and node.tag in _NUMBER_TAGS and _YAML11_NUMBER.match(node.value):
        raise _at(
            node,
            file,
            path,
            f"{node.value!r} is a base-60 or octal number in YAML 1.1 (it would read as "
            f"{_SCALARS.construct_object(node)}); quote it or write a plain decimal number",
        )
    try:
        return _SCALARS.construct_object(node)
    except (ValueError, OverflowError, TypeError, yaml.constructor.ConstructorError):
        tag = node.tag.removeprefix(_YAML_TAG)
        digits = node.value.lstrip("+-").replace("_", "")
        if tag == "int" and digits.isascii() and digits.isdigit():  # beyond Python's 4300-digit limit
            raise _at(node, file, path, f"a number of {len(digits)} digits is too large") from None
        value = node.value if len(node.value) <= 60 else f"{node.value[:40]}...({len(node.value)} characters)"
        raise _at(node, file, path, f"cannot read {value!r} as {tag}") from None


def _build(
    node: yaml.Node, path: tuple, pos: Positions, budget: list[int], file: str, open_nodes: frozenset = frozenset()
) -> Any:
    budget[0] -= 1
    if budget[0] < 0:
        raise _at(node, file, (), f"document expands to more than {MAX_NODES} nodes (alias bomb?)")
    if id(node) in open_nodes:
        raise _at(node, file, path, "recursive alias: the node contains itself")
    if len(path) > MAX_DEPTH:
        raise _at(node, file, (), f"nested deeper than {MAX_DEPTH} levels")
    pos.setdefault(path, (node.start_mark.line + 1, node.start_mark.column + 1))
    if node.tag not in _PLAIN_TAGS.get(type(node), ()):
        # a tag such as !!python/object/apply on a list or mapping must not pass as plain data
        raise _at(
            node,
            file,
            path,
            f"YAML tag {node.tag!r} is not allowed; a spec holds plain numbers, strings, lists and mappings",
        )
    if isinstance(node, yaml.ScalarNode):
        return _scalar(node, file, path)
    inner = open_nodes | {id(node)}
    if isinstance(node, yaml.SequenceNode):
        return [_build(child, (*path, i), pos, budget, file, inner) for i, child in enumerate(node.value)]
    if isinstance(node, yaml.MappingNode):
        out: dict[Any, Any] = {}
        from_merge: set = set()  # keys a merge (<<) supplied; an explicit key may override them once
        for key_node, value_node in node.value:
            if key_node.tag == "tag:yaml.org,2002:merge":
                merged = _build(value_node, path, pos, budget, file, inner)
                for m in merged if isinstance(merged, list) else [merged]:
                    if isinstance(m, dict):
                        for k, v in m.items():
                            if k not in out:
                                out[k] = v
                                from_merge.add(k)
                continue
            if not isinstance(key_node, yaml.ScalarNode):
                raise _at(key_node, file, path, f"a key must be a plain name, got {_KIND[type(key_node)]}")
            key = _scalar(key_node, file, path)
            if key in from_merge:
                from_merge.discard(key)
            elif key in out:
                raise _at(key_node, file, (*path, key), "duplicate key")
            pos[(*path, key)] = (key_node.start_mark.line + 1, key_node.start_mark.column + 1)
            out[key] = _build(value_node, (*path, key), pos, budget, file, inner)
        return out
    raise InputError([Problem(file, None, None, "", "unsupported YAML node")])


class _ScalarConstructor(yaml.constructor.SafeConstructor):
    pass


_SCALARS = _ScalarConstructor()
_YAML_TAG = "tag:yaml.org,2002:"
# the only tags a spec node may carry (the ones YAML's core schema resolves plain values to)
_PLAIN_TAGS = {
    yaml.ScalarNode: {_YAML_TAG + t for t in ("str", "int", "float", "bool", "null", "timestamp")},
    yaml.SequenceNode: {_YAML_TAG + "seq"},
    yaml.MappingNode: {_YAML_TAG + "map"},
}
# libyaml's parser when PyYAML was built with it (ten times faster); both keep node positions
_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def line_column(text: str, index: int) -> tuple[int, int]:
    """1-based line and column of character ``index`` of ``text``."""
    line_start = text.rfind("\n", 0, index) + 1
    return text.count("\n", 0, index) + 1, index - line_start + 1


def parse_yaml(text: str, file: str) -> tuple[Any, Positions]:
    """Parse YAML text into plain Python data plus the position of every field path.

    Only YAML's standard tags are accepted (safe loading); anchors and aliases are expanded with
    a node budget.
    """
    try:
        node = yaml.compose(text, Loader=_LOADER)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        msg = f"invalid YAML: {exc.problem or exc.context}"
        if exc.context and exc.problem:
            msg = f"invalid YAML: {exc.problem} ({exc.context})"
        line = mark.line + 1 if mark else None
        col = mark.column + 1 if mark else None
        raise InputError([Problem(file, line, col, "", msg)]) from None
    except yaml.reader.ReaderError as exc:  # a control character: it has a position, not a mark
        line, col = line_column(text, exc.position)
        code = ord(exc.character) if isinstance(exc.character, str) else int(exc.character)
        raise InputError(
            [Problem(file, line, col, "", f"invalid YAML: character U+{code:04X} is not allowed")]
        ) from None
    except yaml.YAMLError as exc:
        raise InputError([Problem(file, None, None, "", f"invalid YAML: {exc}")]) from None
    except RecursionError:
        raise InputError([Problem(file, None, None, "", "invalid YAML: nested too deeply")]) from None
    if node is None:
        raise InputError(
            [Problem(file, 1, 1, "", "the file is empty; expected a mapping with vehicle, targets, actuators")]
        )
    pos: Positions = {}
    try:
        data = _build(node, (), pos, [MAX_NODES], file)
    except yaml.constructor.ConstructorError as exc:
        mark = exc.problem_mark
        raise InputError(
            [Problem(file, mark.line + 1 if mark else None, mark.column + 1 if mark else None, "", f"{exc.problem}")]
        ) from None
    except RecursionError:  # merge chains do not deepen the field path; the node budget ends most first
        raise InputError([Problem(file, None, None, "", "aliases and merges nested too deeply")]) from None
    return data, pos


def read_bytes(path: str | Path, what: str = "file", limit: int = MAX_BYTES) -> bytes:
    """Read an input file of at most ``limit`` bytes through the input gate
    (:func:`asc_sizing.io.inputs.read_bytes`): ``-`` reads standard input, anything else must be a
    regular file; any failure becomes an :class:`InputError`."""
    return inputs.read_bytes(path, what, limit)


def decode_utf8(raw: bytes, file: str) -> str:
    """UTF-8 text of ``raw`` (a leading BOM dropped); bad bytes are reported with line and column."""
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        start = exc.start + (3 if raw.startswith(b"\xef\xbb\xbf") else 0)  # offset in the file, BOM included
        line_start = raw.rfind(b"\n", 0, start) + 1
        line = raw.count(b"\n", 0, start) + 1
        column = len(raw[line_start:start].decode("utf-8", "replace")) + 1
        raise InputError(
            [Problem(file, line, column, "", f"not UTF-8 text (byte {start} is {raw[start]:#04x})")]
        ) from None


def read_text(path: str | Path) -> tuple[str, bytes]:
    """Read a UTF-8 input file: ``(text, raw bytes)``; any failure becomes an :class:`InputError`."""
    raw = read_bytes(path)
    return decode_utf8(raw, display_name(path)), raw


def _field_suggestion(loc: tuple) -> str | None:
    """The spec field nearest to the unknown last key of ``loc`` (``sprung_mas`` -> ``sprung_mass``)."""
    import typing

    from pydantic import BaseModel

    from asc_sizing.schema.models import Config
    from asc_sizing.units import suggest

    model = Config
    for key in loc[:-1]:
        field = model.model_fields.get(key) if isinstance(key, str) else None
        if field is None:
            return None
        nxt = None
        for arg in (field.annotation, *typing.get_args(field.annotation)):
            if isinstance(arg, type) and issubclass(arg, BaseModel):
                nxt = arg
        if nxt is None:
            return None
        model = nxt
    return suggest(str(loc[-1]), list(model.model_fields)) if isinstance(loc[-1], str) else None


def _describe_error(err: dict) -> str:
    kind = err["type"]
    msg = err["msg"]
    if kind == "missing":
        return "required field is missing"
    if kind == "extra_forbidden":
        from asc_sizing.schema.drive import RETIRED_FIELDS

        retired = RETIRED_FIELDS.get(tuple(str(p) for p in err["loc"]))
        if retired:
            return retired
        hint = _field_suggestion(tuple(err["loc"]))
        return "unknown field" + (
            f"; did you mean {hint}?" if hint else " (check the spelling; `asc schema` lists the fields)"
        )
    if kind in ("model_type", "dict_type", "model_attributes_type"):
        got = err.get("input")
        return f"expected a mapping of fields, got {type(got).__name__} {got!r}"[:200]
    if kind in ("list_type", "tuple_type"):
        return f"expected a list, got {err.get('input')!r}"[:200]
    if msg.startswith("Value error, "):
        msg = msg[len("Value error, ") :]
    got = err.get("input")
    if kind not in ("model_type", "dict_type") and not isinstance(got, (dict, list)) and repr(got) not in msg:
        long_int = isinstance(got, int) and got.bit_length() > 200  # not echoed digit by digit
        shown = "" if long_int else repr(got)
        if len(shown) > 80:
            shown = shown[:60] + f"... ({len(shown)} characters)"
        if shown:
            msg += f" (got {shown})"
    return msg


def locate(pos: Positions, loc: tuple) -> tuple[int | None, int | None]:
    """Line and column of field path ``loc``, or of its nearest written parent (a default or a
    missing field has none of its own)."""
    probe = loc
    while probe and probe not in pos:
        probe = probe[:-1]
    return pos.get(probe, (None, None))


def validation_problems(exc, data: Any, pos: Positions, file: str) -> list[Problem]:
    """Map a pydantic ValidationError onto file positions."""
    problems = []
    for err in exc.errors(include_url=False):
        loc = tuple(err["loc"])
        line, col = locate(pos, loc)
        field = ".".join(str(p) for p in loc)
        problems.append(Problem(file, line, col, field, _describe_error(err)))
    # one message per problem, in file order
    problems.sort(key=lambda p: (p.line or 0, p.column or 0, p.field))
    return problems


def load_config(path: str | Path | None = None):
    """Load and validate a spec. ``None`` loads the embedded reference vehicle.

    Returns ``(config, display_path, raw_bytes)``. Raises :class:`InputError` on any problem.
    """
    if path is None:
        from importlib import resources

        raw = resources.files("asc_sizing.data").joinpath("reference.yaml").read_bytes()
        return load_config_bytes(raw, "embedded:reference.yaml")
    text, raw = read_text(path)
    return _validate(text, raw, display_name(path))


def load_config_bytes(raw: bytes, display: str):
    """Load and validate a spec held in memory (e.g. read from git); ``display`` names it in
    messages. Returns ``(config, display, raw)``."""
    return _validate(decode_utf8(raw, display), raw, display)


def _validate(text: str, raw: bytes, file: str):
    from pydantic import ValidationError

    from asc_sizing.schema.models import Config

    data, pos = parse_yaml(text, file)
    if not isinstance(data, dict):
        raise InputError([Problem(file, 1, 1, "", f"expected a mapping at the top level, got {type(data).__name__}")])
    try:
        cfg = Config.model_validate(data)
    except ValidationError as exc:
        raise InputError(validation_problems(exc, data, pos, file)) from None
    from asc_sizing.schema.consistency import refusals

    refused = refusals(cfg)
    if refused:
        raise _located(refused, pos, file)
    return cfg, file, raw


def _located(findings: list[tuple[str | tuple, str]], pos: Positions, file: str) -> InputError:
    """Problems at the lines of their fields: a field is a dotted path, or a tuple of keys where a
    key holds dots itself (a ``tolerances`` entry)."""
    problems = [
        Problem(
            file,
            *locate(pos, f if isinstance(f, tuple) else tuple(f.split("."))),
            ".".join(f) if isinstance(f, tuple) else f,
            msg,
        )
        for f, msg in findings
    ]
    problems.sort(key=lambda p: (p.line or 0, p.column or 0, p.field))
    return InputError(problems)


def spec_error(findings: list[tuple[str, str]], raw: bytes, file: str) -> InputError:
    """An :class:`InputError` for ``(field path, message)`` findings about a validated spec, each
    at the line of its field in ``raw`` (parsed again: this is the error path only)."""
    _, pos = parse_yaml(decode_utf8(raw, file), file)
    return _located(findings, pos, file)


def load_profile(path):
    """Read and validate a channel-map YAML file; problems raise
    :class:`InputError` with file, line and field."""
    from pydantic import ValidationError

    from asc_sizing.schema.bench_profile import BenchProfileSpec

    text, _ = read_text(path)
    data, pos = parse_yaml(text, str(path))
    if isinstance(data, dict) and "bench_profile" in data and "channels" not in data:
        data = data["bench_profile"]
        pos = {k[1:]: v for k, v in pos.items() if k[:1] == ("bench_profile",)}
    if not isinstance(data, dict):
        raise InputError([Problem(str(path), 1, 1, "", "expected a mapping with 'channels:' at the top level")])
    try:
        return BenchProfileSpec.model_validate(data)
    except ValidationError as exc:
        raise InputError(validation_problems(exc, data, pos, str(path))) from None
