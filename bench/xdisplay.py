"""An X display for a benchmark: $DISPLAY if set, else a private Xvfb for the run."""
import contextlib
import os
import subprocess


@contextlib.contextmanager
def x_display(xvfb_script, display):
    """Yields an environment with DISPLAY set when one is available (else without)."""
    env = dict(os.environ)
    started = False
    if "DISPLAY" not in env and subprocess.run([xvfb_script, "start", display]).returncode == 0:
        env["DISPLAY"] = display
        started = True
    try:
        yield env
    finally:
        if started:
            subprocess.run([xvfb_script, "stop", display])
