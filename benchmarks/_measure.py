"""One child process measured: CPU time (user + system), wall time, peak memory, exit code and,
on request, its standard error. Shared by the benchmark scripts that time whole commands."""

from __future__ import annotations

import os
import subprocess
import tempfile
import time
from dataclasses import dataclass


@dataclass(frozen=True)
class Run:
    cpu: float  # user + system CPU time of the child [s]
    wall: float  # wall time from start to exit [s]
    rss_mib: float  # peak resident set size of the child [MiB]
    code: int  # exit code
    stderr: str  # its standard error, when asked for ("" otherwise)


def run(cmd, env=None, cwd=None, stderr: bool = False, codes=(0, 1)) -> Run:
    """Run ``cmd`` with standard output discarded and measure it.

    ``codes``: the exit codes a measurement accepts (others stop the benchmark); ``None`` accepts
    any (the caller reads :attr:`Run.code`).
    """
    with tempfile.TemporaryFile(mode="w+") as err:
        t = time.perf_counter()
        p = subprocess.Popen(
            cmd, env=env, cwd=cwd, stdout=subprocess.DEVNULL, stderr=err if stderr else subprocess.DEVNULL
        )
        _, status, usage = os.wait4(p.pid, 0)
        wall = time.perf_counter() - t
        p.returncode = code = os.waitstatus_to_exitcode(status)
        err.seek(0)
        text = err.read() if stderr else ""
    if codes is not None and code not in codes:
        raise SystemExit(f"{cmd} exited {code}")
    return Run(usage.ru_utime + usage.ru_stime, wall, usage.ru_maxrss / 1024.0, code, text)
