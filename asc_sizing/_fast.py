"""Where the compiled kernels run: whether numba is there, whether a run pays for its import, and
the one notice a long run without it gives.

numba costs about 0.3 s of CPU to import and 0.1-0.2 s to load its cached kernels, so a run takes
the compiled path only when its numpy path would cost more than that (or numba is imported
already); the default ``asc size`` never imports it. Results do not depend on the path: every
kernel is held to its numpy reference by the tests (bit for bit for the bench model).

``ASC_KERNEL=numpy`` forces the numpy path, ``ASC_KERNEL=numba`` the compiled one (benchmarks
and tests use both).
"""

from __future__ import annotations

import os
import sys
import warnings

IMPORT_COST = 0.6  # s of CPU: importing numba (0.25-0.35 s) and loading the cached kernels (0.25 s)
INSTALL_HINT = "pip install -e '.[fast]'"  # numba: an optional extra (benchmarks/README.md)


class Notice(UserWarning):
    """Something about how a run is done, not about its result (the CLI prints it as a note)."""


class SlowPathWarning(Notice):
    """A long run takes the numpy path because numba is not installed."""


_available: bool | None = None
_warned = False


def numba_available() -> bool:
    """Whether numba can be imported (looked up without importing it)."""
    global _available
    if _available is None:
        import importlib.util

        _available = importlib.util.find_spec("numba") is not None
    return _available


def forced() -> str | None:
    """``"numpy"`` or ``"numba"`` when ``ASC_KERNEL`` forces a path, else None."""
    value = os.environ.get("ASC_KERNEL", "").strip().lower()
    return value if value in ("numpy", "numba") else None


def use_compiled(numpy_seconds: float, what: str, notice: bool = True) -> bool:
    """Whether a run whose numpy path would cost about ``numpy_seconds`` [s] of CPU more than the
    compiled one runs compiled.

    Compiled when numba is installed and either already imported or the run is longer than
    :data:`IMPORT_COST`. A run longer than that without numba warns once per process
    (:class:`SlowPathWarning`, naming ``what`` and the command that installs numba) unless
    ``notice`` is False (a path that is not much slower without numba).
    """
    global _warned
    force = forced()
    if force == "numpy":
        return False
    if force == "numba":
        return True
    if numba_available() and ("numba" in sys.modules or numpy_seconds > IMPORT_COST):
        return True
    if notice and numpy_seconds > 4 * IMPORT_COST and not numba_available() and not _warned:
        _warned = True
        warnings.warn(
            SlowPathWarning(
                f"{what}: numba is not installed, so this run takes the numpy path (about {numpy_seconds:.0f} s "
                f"of CPU); `{INSTALL_HINT}` in a clone of the tool (numba) runs it compiled, with the same results, "
                "several times faster"
            ),
            stacklevel=2,
        )
    return False


_registered = False
_BLAS_PROBE = "scipy.linalg.cython_blas"


def import_numba():
    """Import numba for the kernels, without the scipy import it would make for linear algebra.

    On its first compilation (or cache load) numba imports ``numba.np.arraymath``, which probes
    for BLAS by importing ``scipy.linalg`` when scipy is installed: about 0.6 s of CPU for
    functions (``np.dot``, ``np.linalg``) no kernel here uses. The probe is answered "absent"
    while that module loads, unless scipy's BLAS is imported already; scipy itself stays usable.
    """
    import numba

    if "numba.np.arraymath" not in sys.modules and _BLAS_PROBE not in sys.modules:
        sys.modules[_BLAS_PROBE] = None  # an import of it raises ImportError
        try:
            import numba.np.arraymath  # noqa: F401
        finally:
            if sys.modules.get(_BLAS_PROBE, 0) is None:
                del sys.modules[_BLAS_PROBE]
    return numba


def register_gear() -> None:
    """Make the Table 5 relations of :mod:`asc_sizing.gear` callable from compiled kernels.

    numba compiles a call of a plain Python function when the function is registered with
    ``numba.extending.register_jitable``; :mod:`asc_sizing.gear` itself never imports numba.
    Imports numba (call it only where a kernel is compiled).
    """
    global _registered
    if not _registered:
        from numba.extending import register_jitable

        from asc_sizing import gear

        for fn in (gear.drives_load, gear.branch_torque, gear.stuck_band):
            register_jitable(fn)
        _registered = True
