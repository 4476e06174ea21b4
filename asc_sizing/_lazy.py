"""Lazy re-exports for the subpackages: their public names load the defining module (and
numpy) on first use, so importing a package, e.g. for its spec schema, stays cheap."""

from __future__ import annotations

import importlib


def lazy_exports(package: str, exports: dict[str, str], namespace: dict):
    """``__getattr__`` and ``__dir__`` for ``package`` whose name ``N`` lives in
    ``package.exports[N]``; a loaded name is cached in the package ``namespace``."""

    def __getattr__(name: str):  # noqa: N807 (the module protocol name)
        module = exports.get(name)
        if module is None:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        value = getattr(importlib.import_module(f"{package}.{module}"), name)
        namespace[name] = value
        return value

    def __dir__():  # noqa: N807
        return sorted(set(namespace) | set(exports))

    return __getattr__, __dir__
