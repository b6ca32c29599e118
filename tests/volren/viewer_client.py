"""Start `volren --serve` and talk to it as a viewer client would.

Shared by the viewer's protocol test, its browser test and bench/serve.
Needs python3-websocket (websocket-client).
"""
import json
import os
import re
import signal
import socket
import subprocess
import time

try:
    import websocket
except ImportError:  # pragma: no cover - said once, clearly, by the caller
    websocket = None

MPI_FLAGS = ["--allow-run-as-root", "--oversubscribe"]


class Server:
    """`[mpirun -np N] volren --serve --port 0 ARGS`, until stop()."""

    def __init__(self, volren, args, ranks=None, mpirun=None, env=None, startup_s=120):
        cmd = [volren, "--serve", "--port", "0", *args]
        self.env = dict(os.environ, **(env or {}))
        if ranks:
            exported = [a for name in (env or {}) for a in ("-x", name)]
            cmd = [mpirun, *MPI_FLAGS, *exported, "-np", str(ranks), *cmd]
        self.proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=self.env,
                                     start_new_session=True)
        self.banner = self.proc.stdout.readline()
        match = re.search(r"http://(\S+?):(\d+)/(\S*)", self.banner)
        if not match:
            self.proc.kill()
            raise RuntimeError(f"volren --serve did not start: {self.banner!r} {self.proc.stderr.read()}")
        self.host, self.port, self.query = match.group(1), int(match.group(2)), match.group(3)
        self.url = f"http://{self.host}:{self.port}/{self.query}"
        token = re.search(r"token=([^&\s]+)", self.query)
        self.token = token.group(1) if token else None

    def stream_url(self, token=None):
        token = self.token if token is None else token
        return f"ws://{self.host}:{self.port}/stream" + (f"?token={token}" if token else "")

    def connect(self, token=None, **options):
        return Client(websocket.create_connection(self.stream_url(token), timeout=60, **options))

    def alive(self):
        return self.proc.poll() is None

    def stop(self, sig=signal.SIGTERM, timeout=60):
        """Signals volren (mpirun passes it on); returns (exit status, stderr)."""
        if self.alive():
            self.proc.send_signal(sig)
        try:
            _, err = self.proc.communicate(timeout=timeout)
        except subprocess.TimeoutExpired:
            os.killpg(self.proc.pid, signal.SIGKILL)
            _, err = self.proc.communicate()
        return self.proc.returncode, err


class Client:
    """One WebSocket client of the frame stream."""

    def __init__(self, ws):
        self.ws = ws
        self.hello = self.next_text("hello")

    def send(self, message):
        self.ws.send(message if isinstance(message, str) else json.dumps(message))

    def view(self, azimuth, elevation=20, zoom=1, interacting=False):
        self.send({"type": "view", "azimuth": azimuth, "elevation": elevation, "zoom": zoom,
                   "interacting": interacting})

    def next_text(self, kind):
        """The next text message of this type (others are skipped)."""
        while True:
            m = self.ws.recv()
            if isinstance(m, str) and json.loads(m)["type"] == kind:
                return json.loads(m)

    def next_frame(self, where=lambda meta: True):
        """(description, image bytes) of the next frame that matches."""
        while True:
            meta = self.next_text("frame")
            image = self.ws.recv()
            if not isinstance(image, bytes):
                raise AssertionError(f"frame {meta['seq']}: expected its image, got {image!r}")
            if where(meta):
                return meta, image

    def close_code(self):
        """Reads until the server closes: (code, reason); (None, '') if the
        connection just ended."""
        while True:
            try:
                opcode, frame = self.ws.recv_data_frame(True)
            except (websocket.WebSocketConnectionClosedException, ConnectionError, OSError):
                return None, ""
            if opcode == websocket.ABNF.OPCODE_CLOSE:
                self.ws.shutdown()
                data = frame.data
                code = int.from_bytes(data[:2], "big") if len(data) >= 2 else None
                return code, data[2:].decode("utf-8", "replace")

    def close(self):
        self.ws.close()


def http_get(host, port, target, method="GET", headers=()):
    """(status, headers dict, body) of one plain HTTP/1.1 request."""
    with socket.create_connection((host, port), timeout=30) as s:
        extra = "".join(f"{k}: {v}\r\n" for k, v in headers)
        s.sendall(f"{method} {target} HTTP/1.1\r\nHost: {host}:{port}\r\nConnection: close\r\n{extra}\r\n".encode())
        data = b""
        while chunk := s.recv(65536):
            data += chunk
    head, _, body = data.partition(b"\r\n\r\n")
    lines = head.decode("latin-1").split("\r\n")
    status = int(lines[0].split()[1])
    fields = {k.strip().lower(): v.strip() for k, v in (line.split(":", 1) for line in lines[1:] if ":" in line)}
    return status, fields, body


def wait_for(predicate, seconds, step=0.05):
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        if predicate():
            return True
        time.sleep(step)
    return False
