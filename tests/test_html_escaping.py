"""Every value the HTML report interpolates into markup passes an escaper, held structurally: a
walk of the report's modules finds each f-string that writes markup and follows each of its
values back to where it was made. A value is accepted when it is

* a call of an escaper or id maker (``_e``, ``_b``, ``_q``, ``_id``, ``slug``, ...), or of a
  function of the module whose every return value is itself accepted (followed the same way);
* a literal, a module constant, or a number formatted as one (``{n:d}``);
* a name whose every assignment (and every ``append`` to it) is accepted, or a join, a
  conditional, a concatenation or an f-string of accepted parts.

Anything else (``{item.name}``, ``{row.source}``, a value of unknown origin) fails, so a string
that would reach the page raw is found the day it is written, not by a hostile file name.
"""

from __future__ import annotations

import ast

from io_samples import ROOT

MODULES = ("asc_sizing/output/html/report.py", "asc_sizing/output/html/assumptions.py")
ESCAPERS = {"_e", "_b", "_q", "_id", "_status", "_field_anchor", "html", "slug", "breakable", "escape", "len"}
# functions whose markup is not made of interpolated strings, with the reason
TRUSTED = {
    "markdown_html": "renders the package's own Markdown (the paper-reproduction notes); markdown-it escapes text",
    "reproduction_html": "the same notes through markdown_html",
    "_svg_inline": "matplotlib's SVG of a figure, its ids prefixed with the slug of the figure's name",
}


class _Module:
    def __init__(self, src: str):
        self.tree = ast.parse(src)
        self.functions = {}
        self.constants = set()
        for node in ast.walk(self.tree):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                self.functions.setdefault(node.name, node)
        for node in self.tree.body:
            if isinstance(node, ast.Assign) and isinstance(node.value, ast.Constant):
                self.constants.update(t.id for t in node.targets if isinstance(t, ast.Name))

    @staticmethod
    def assignments(fn) -> dict[str, list[ast.expr]]:
        out: dict[str, list[ast.expr]] = {}
        for n in ast.walk(fn):
            if isinstance(n, ast.Assign):
                for t in n.targets:
                    if isinstance(t, ast.Name):
                        out.setdefault(t.id, []).append(n.value)
            elif isinstance(n, (ast.AugAssign, ast.AnnAssign)) and isinstance(n.target, ast.Name) and n.value:
                out.setdefault(n.target.id, []).append(n.value)
            elif (
                isinstance(n, ast.Call)
                and isinstance(n.func, ast.Attribute)
                and n.func.attr in ("append", "extend")
                and isinstance(n.func.value, ast.Name)
            ):
                out.setdefault(n.func.value.id, []).extend(n.args)
        return out

    def safe(self, e, names, seen=()) -> bool:
        if isinstance(e, ast.Constant):
            return True
        if isinstance(e, ast.JoinedStr):
            return all(self.safe(v, names, seen) for v in e.values if isinstance(v, ast.FormattedValue))
        if isinstance(e, ast.FormattedValue):
            return e.format_spec is not None or self.safe(e.value, names, seen)
        if isinstance(e, ast.Call):
            f = e.func
            name = f.id if isinstance(f, ast.Name) else f.attr if isinstance(f, ast.Attribute) else None
            if name in ESCAPERS or name in TRUSTED:
                return True
            if name in self.functions:  # a function or method of the module (``lines.link``)
                return self.returns_safe(name)
            return name == "join" and all(self.safe(a, names, seen) for a in e.args)
        if isinstance(e, (ast.GeneratorExp, ast.ListComp)):
            return self.safe(e.elt, names, seen)
        if isinstance(e, (ast.List, ast.Tuple)):
            return all(self.safe(x, names, seen) for x in e.elts)
        if isinstance(e, ast.Starred):
            return self.safe(e.value, names, seen)
        if isinstance(e, ast.IfExp):
            return self.safe(e.body, names, seen) and self.safe(e.orelse, names, seen)
        if isinstance(e, ast.BoolOp):
            return all(self.safe(v, names, seen) for v in e.values)
        if isinstance(e, ast.BinOp) and isinstance(e.op, ast.Add):
            return self.safe(e.left, names, seen) and self.safe(e.right, names, seen)
        if isinstance(e, ast.Name):
            if e.id in seen or e.id in self.constants:
                return True
            made = names.get(e.id)
            return bool(made) and all(self.safe(v, names, (*seen, e.id)) for v in made)
        return False

    def returns_safe(self, name: str) -> bool:
        """Whether every return of the module's function ``name`` is accepted (a function being
        followed counts as accepted, so recursion ends)."""
        memo = self.__dict__.setdefault("_returns", {})
        if name not in memo:
            memo[name] = True
            fn = self.functions[name]
            names = self.assignments(fn)
            memo[name] = all(
                self.safe(n.value, names) for n in ast.walk(fn) if isinstance(n, ast.Return) and n.value is not None
            )
        return memo[name]

    def markup_values(self):
        """(line, source) of every value of a markup f-string that is not accepted."""
        for fn in self.functions.values():
            names = self.assignments(fn)
            for n in ast.walk(fn):
                if isinstance(n, ast.JoinedStr) and any(
                    isinstance(v, ast.Constant) and "<" in str(v.value) for v in n.values
                ):
                    for v in n.values:
                        if isinstance(v, ast.FormattedValue) and not self.safe(v, names):
                            yield n.lineno, ast.unparse(v.value)


def _modules():
    return {m: _Module((ROOT / m).read_text(encoding="utf-8")) for m in MODULES}


def test_every_value_in_the_reports_markup_is_escaped():
    found = [f"{m}:{line}: {{{src}}}" for m, mod in _modules().items() for line, src in mod.markup_values()]
    assert not found, "interpolated into HTML without an escaper:\n" + "\n".join(found)


def test_the_guard_finds_a_raw_value():
    mod = _Module(
        "def row(item, n):\n"
        "    name = item.name\n"
        "    ok = _e(item.label)\n"
        "    return f'<td>{name}</td><td>{ok}</td><td>{n:d}</td><td>{item.source}</td>'\n"
    )
    assert [src for _, src in mod.markup_values()] == ["name", "item.source"]
    helper = _Module("def cell(x):\n    return x.text\n\ndef row(x):\n    return f'<td>{cell(x)}</td>'\n")
    assert [src for _, src in helper.markup_values()] == ["cell(x)"]
