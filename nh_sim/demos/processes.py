"""Start this package's executables for demos, each in its own process group."""

from __future__ import annotations

import contextlib
import os
import signal
import subprocess
import sys
from pathlib import Path


@contextlib.contextmanager
def running(executable: str, *ros_args: str):
    """Run ``executable --ros-args ros_args`` for the duration of the block."""
    command = [str(Path(sys.executable).parent / executable)]
    if ros_args:
        command += ['--ros-args', *ros_args]
    process = subprocess.Popen(command, start_new_session=True, stdin=subprocess.DEVNULL)
    try:
        yield process
    finally:
        if process.poll() is None:
            os.killpg(process.pid, signal.SIGINT)
            try:
                process.wait(10)
            except subprocess.TimeoutExpired:
                os.killpg(process.pid, signal.SIGKILL)
                process.wait()
