"""An X display for a benchmark: a private Xvfb for the run, on a display
number the server picks itself (-displayfd), so no other program's server is
ever used. Without Xvfb the environment has no DISPLAY, and GLX is skipped."""
import contextlib
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "oracle"))
from xserver import PrivateXvfb, XvfbError  # noqa: E402


@contextlib.contextmanager
def x_display():
    """Yields an environment with DISPLAY set to a private Xvfb (else without DISPLAY)."""
    env = dict(os.environ)
    env.pop("DISPLAY", None)
    with tempfile.TemporaryDirectory(prefix="bench-xvfb-") as tmp:
        try:
            xvfb = PrivateXvfb(tmp)
        except XvfbError:
            yield env
            return
        try:
            env["DISPLAY"] = xvfb.display
            yield env
        finally:
            xvfb.stop()
