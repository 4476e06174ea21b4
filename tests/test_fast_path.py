"""Where numba is imported: never by ``asc size`` (cached or not), and a long run without it says so."""

from __future__ import annotations

import subprocess
import sys
import warnings

import pytest

from asc_sizing import _fast

SIZE_IMPORTS = """
import sys
from asc_sizing.cli import app
for args in (["size", "-f", "json", "-o", "/dev/null"], ["size", "--no-cache", "-f", "json", "-o", "/dev/null"]):
    try:
        app(args)
    except SystemExit:
        pass
print(sorted(m for m in ("numba", "llvmlite", "scipy") if m in sys.modules))
"""


def test_asc_size_does_not_import_numba(tmp_path):
    env = {"XDG_CACHE_HOME": str(tmp_path), "PATH": "/usr/bin:/bin"}
    out = subprocess.run([sys.executable, "-c", SIZE_IMPORTS], capture_output=True, text=True, env=env, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip().splitlines()[-1] == "[]"


def test_a_long_drive_without_numba_says_so_once(run_cli, monkeypatch):
    monkeypatch.delenv("ASC_KERNEL", raising=False)
    monkeypatch.setattr(_fast, "_available", False)
    monkeypatch.setattr(_fast, "_warned", False)
    import asc_sizing.drive.kernel as drive_kernel

    monkeypatch.setattr(drive_kernel, "numba_available", lambda: False)
    from asc_sizing.drive import batch

    # the 60 s of ISO 4138 cost about 1.5 s of CPU on the Python path, below the notice; priced at
    # 100 us a step they stand for a drive of ten minutes (an hour's log: 90 s of CPU)
    monkeypatch.setattr(batch, "PYTHON_STEP_SECONDS", 100e-6)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        run_cli(["drive", "-m", "iso4138", "-f", "json"])
    notes = [w for w in caught if issubclass(w.category, _fast.SlowPathWarning)]
    assert len(notes) == 1 and "asc drive" in str(notes[0].message) and _fast.INSTALL_HINT in str(notes[0].message)


@pytest.mark.parametrize("value, expected", [("numpy", "numpy"), ("NUMBA", "numba"), ("", None), ("fast", None)])
def test_kernel_override(monkeypatch, value, expected):
    monkeypatch.setenv("ASC_KERNEL", value)
    assert _fast.forced() == expected
