"""A private Xvfb for one test: a display number the server picks itself
(-displayfd), so no fixed number can collide with another program's server,
and nothing of it outside the caller's temporary folder."""
import os
import select
import shutil
import subprocess


class XvfbError(RuntimeError):
    pass


class PrivateXvfb:
    def __init__(self, folder, screen="640x480x24", timeout=20, extra_args=()):
        if not shutil.which("Xvfb"):
            raise XvfbError("Xvfb not installed (apt-get install xvfb)")
        read_fd, write_fd = os.pipe()
        log = open(os.path.join(folder, f"xvfb-{len(os.listdir(folder))}.log"), "wb")
        self.process = subprocess.Popen(
            # -noreset: by default the server resets when its last client leaves, and a
            # client connecting meanwhile is refused ("cannot open display").
            ["Xvfb", "-displayfd", str(write_fd), "-screen", "0", screen, "-nolisten", "tcp", "-noreset",
             *extra_args],
            pass_fds=(write_fd,), stdout=log, stderr=log)
        os.close(write_fd)
        number = b""
        with os.fdopen(read_fd, "rb") as pipe:
            while not number.endswith(b"\n"):
                ready, _, _ = select.select([pipe], [], [], timeout)
                chunk = pipe.read1(16) if ready else b""
                if not chunk:
                    self.stop()
                    raise XvfbError(f"Xvfb did not start (see {log.name})")
                number += chunk
        self.display = ":" + number.decode().strip()

    def stop(self):
        if self.process.poll() is None:
            self.process.terminate()
            try:
                self.process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()
