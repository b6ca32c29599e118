"""A private X server for one test: a display number the server picks itself (-displayfd), so
no fixed number can collide with another program's server, and nothing of it outside the
caller's temporary folder. PrivateXvfb is Xvfb; PrivateXvnc is TigerVNC's Xvnc, its VNC side
on a unix socket in the folder (-rfbunixpath), no TCP port at all."""
import os
import select
import shutil
import subprocess


class XvfbError(RuntimeError):
    pass


class _PrivateXServer:
    def __init__(self, folder, command, timeout):
        if not shutil.which(command[0]):
            raise XvfbError(f"{command[0]} not installed (scripts/install-deps.sh)")
        read_fd, write_fd = os.pipe()
        log = open(os.path.join(folder, f"{command[0].lower()}-{len(os.listdir(folder))}.log"), "wb")
        self.process = subprocess.Popen([command[0], "-displayfd", str(write_fd), *command[1:]],
                                        pass_fds=(write_fd,), stdout=log, stderr=log)
        os.close(write_fd)
        number = b""
        with os.fdopen(read_fd, "rb") as pipe:
            while not number.endswith(b"\n"):
                ready, _, _ = select.select([pipe], [], [], timeout)
                chunk = pipe.read1(16) if ready else b""
                if not chunk:
                    self.stop()
                    raise XvfbError(f"{command[0]} did not start (see {log.name})")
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


class PrivateXvfb(_PrivateXServer):
    def __init__(self, folder, screen="640x480x24", timeout=20, extra_args=()):
        # -noreset: by default the server resets when its last client leaves, and a client
        # connecting meanwhile is refused ("cannot open display").
        super().__init__(folder, ["Xvfb", "-screen", "0", screen, "-nolisten", "tcp", "-noreset", *extra_args],
                         timeout)


class PrivateXvnc(_PrivateXServer):
    def __init__(self, folder, geometry="1920x1200", depth=24, timeout=20, extra_args=()):
        self.vnc_socket = os.path.join(folder, f"vnc-{len(os.listdir(folder))}.socket")
        super().__init__(folder, ["Xvnc", "-geometry", geometry, "-depth", str(depth), "-rfbunixpath",
                                  self.vnc_socket, "-rfbport", "-1", "-SecurityTypes", "None", "-nolisten", "tcp",
                                  "-noreset", *extra_args], timeout)
