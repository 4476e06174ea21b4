"""Lazy re-exports for the subpackages, declared as ordinary imports.

A package lists its public names as real import statements inside ``if TYPE_CHECKING:`` and
in a literal ``__all__``, so readers, editors and ``ruff`` follow them (ruff reports an import
missing from ``__all__`` and a name in ``__all__`` that nothing imports). At run time the
package's ``__getattr__`` (from :func:`lazy_exports`) reads that block once, on the first
attribute access, and imports the defining module of the name asked for. Importing the package
itself, e.g. for its spec schema, stays cheap.
"""

from __future__ import annotations

import importlib


def _type_checking_imports(path: str) -> dict[str, str]:
    """``{name: module}`` of the ``from X import a as a`` statements under ``if TYPE_CHECKING:``."""
    import ast

    tree = ast.parse(_text(path), path)
    out: dict[str, str] = {}
    for node in tree.body:
        if isinstance(node, ast.If) and isinstance(node.test, ast.Name) and node.test.id == "TYPE_CHECKING":
            for stmt in node.body:
                if isinstance(stmt, ast.ImportFrom) and stmt.module and stmt.level == 0:
                    for alias in stmt.names:
                        out[alias.asname or alias.name] = stmt.module
    return out


def _text(path: str) -> str:
    with open(path, encoding="utf-8") as fh:
        return fh.read()


def lazy_exports(package: str, init_file: str, namespace: dict):
    """``__getattr__`` and ``__dir__`` for ``package`` whose public names are imported under
    ``if TYPE_CHECKING:`` in ``init_file``; a loaded name is cached in the package ``namespace``."""
    table: dict[str, str] = {}

    def __getattr__(name: str):  # noqa: N807 (the module protocol name)
        if not table and name not in _text(init_file):
            # not declared (``from package import submodule`` asks here first): no need to parse
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        if not table:
            table.update(_type_checking_imports(init_file))
        module = table.get(name)
        if module is None:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        value = getattr(importlib.import_module(module), name)
        namespace[name] = value
        return value

    def __dir__():  # noqa: N807
        if not table:
            table.update(_type_checking_imports(init_file))
        return sorted(set(namespace) | set(table))

    return __getattr__, __dir__
