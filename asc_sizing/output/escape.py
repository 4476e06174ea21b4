"""One escaper per output format, and the one slug function that ids and file names come from.

Every string from outside the program (a file name, a path, spec text, a comment, an override
reason) that reaches one of these formats passes its escaper:

* HTML and SVG: :func:`html` (``&``, ``<``, ``>``, both quotes);
* XML (JUnit): :func:`xml` drops what XML 1.0 cannot hold (control characters); the element tree
  escapes the rest;
* Markdown: :func:`markdown` for text and table cells, :func:`code` for names in a code span;
* ids (HTML anchors, SVG id prefixes) and file names: :func:`slug`, ``[a-z0-9-]`` only, and
  :func:`unique_slugs` for one name per record of a run.

Standard library only (the CI gate, which runs without the package installed, loads it by path).
"""

from __future__ import annotations

import html as _html
import re
import unicodedata
from collections.abc import Sequence
from pathlib import PurePath

_XML_INVALID = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\ufffe\uffff]")
_CONTROL = re.compile("[\x00-\x1f\x7f]")
_TAG_START = re.compile(r"<(?=[A-Za-z/!?])")
_ENTITY = re.compile(r"&(?=#?[A-Za-z0-9]+;)")
SLUG_LENGTH = 80


def html(text) -> str:
    """``text`` for HTML (and SVG) text and attribute values."""
    return _html.escape(str(text), quote=True)


def xml(text) -> str:
    """``text`` with the characters XML 1.0 cannot hold replaced by U+FFFD (for ElementTree,
    which escapes ``&``, ``<``, ``>`` and quotes itself)."""
    return _XML_INVALID.sub("\ufffd", str(text))


def _visible(text: str) -> str:
    """Control characters as ``\\n``, ``\\x1b``..., so that a name shows what it holds."""
    return _CONTROL.sub(lambda m: repr(m.group())[1:-1], text)


def markdown(text, table: bool = True) -> str:
    """``text`` for GitHub-flavoured Markdown: no HTML tag, entity, link or image can start in
    it; pipes are escaped and line breaks written ``<br>`` (``table``: inside a table cell)."""
    s = str(text).replace("\\", "\\\\")
    s = _ENTITY.sub("&amp;", s)
    s = _TAG_START.sub("&lt;", s)
    s = s.replace("](", "]\\(").replace("![", "!\\[").replace("`", "\\`")
    if table:
        s = s.replace("|", "\\|")
    s = s.replace("\r\n", "\n").replace("\r", "\n")
    return s.replace("\n", "<br>") if table else s.replace("\n", " ")


def code(text, table: bool = False) -> str:
    """``text`` as a Markdown code span: fenced with more backticks than it holds, control
    characters made visible, pipes escaped inside a table (``table``)."""
    s = _visible(str(text))
    longest = max((len(m) for m in re.findall("`+", s)), default=0)
    fence = "`" * (longest + 1)
    pad = " " if s.startswith("`") or s.endswith("`") or not s.strip() else ""
    if table:
        s = s.replace("|", "\\|")
    return f"{fence}{pad}{s}{pad}{fence}"


def slug(text) -> str:
    """An id or file-name part of ``text``: lower case ASCII letters, digits and single hyphens
    (accents dropped, everything else a hyphen), at most :data:`SLUG_LENGTH` characters, never
    empty (``"x"``)."""
    s = unicodedata.normalize("NFKD", str(text)).encode("ascii", "ignore").decode("ascii").lower()
    s = re.sub(r"[^a-z0-9]+", "-", s).strip("-")[:SLUG_LENGTH].strip("-")
    return s or "x"


def unique_slugs(paths: Sequence[str]) -> list[str]:
    """One slug per path, unique among ``paths``: the file name's stem where that is unique, else
    prefixed by as many parent folders as tell the paths apart (``a/run.csv``, ``b/run.csv`` ->
    ``a-run``, ``b-run``), else numbered."""
    parts = [PurePath(str(p)).parts for p in paths]
    stems = [(PurePath(str(p)).stem,) for p in paths]

    def name(i: int, depth: int) -> str:
        folders = [x for x in parts[i][:-1] if x not in ("/", ".", "..")]
        return slug("-".join([*folders[len(folders) - depth :], stems[i][0]]) if depth else stems[i][0])

    out = [name(i, 0) for i in range(len(paths))]
    for depth in range(1, max((len(p) for p in parts), default=1)):
        clash = {n for n in out if out.count(n) > 1}
        if not clash:
            break
        out = [name(i, depth) if out[i] in clash else out[i] for i in range(len(paths))]
    seen: dict[str, int] = {}
    for i, n in enumerate(out):
        seen[n] = seen.get(n, 0) + 1
        if seen[n] > 1 or out.count(n) > 1:
            out[i] = f"{n}-{seen[n]}"
    return out


def file_name(text) -> str:
    """A file name made of ``text`` (a spec path with its ``/`` already replaced): letters,
    digits, ``.``, ``_`` and ``-`` kept, every other character a ``-``, never hidden or empty.
    For names that are an interface of their own (the CI gate's ``configs-x.yaml.size.xml``);
    ids and the names of figures are :func:`slug`."""
    s = re.sub(r"[^A-Za-z0-9._-]+", "-", str(text)).lstrip(".-")[:200]
    return s or "x"


def code_block(text, language: str = "") -> str:
    """``text`` as a fenced Markdown code block, its fence longer than any run of backticks in it."""
    s = str(text)
    longest = max((len(m) for m in re.findall("`+", s)), default=0)
    fence = "`" * max(3, longest + 1)
    return f"{fence}{language}\n{s}\n{fence}"
