"""Run a program under `spyglass --ui` and talk to its debugger as the page does.

Shared by the debugger's protocol test (ui_test.py) and its benchmark. Needs
python3-websocket (websocket-client).
"""
import argparse
import json
import re
import subprocess
import threading
import time

import websocket

PLATFORMS = ("osmesa", "egl", "glx")
PROFILES = ("compat", "core")


def test_arguments(doc, *folders):
    """A test's command line: --launcher, --programs, its --FOLDER for each of folders and
    --platform (repeatable; default all three). args.cases: each (platform, profile) to run."""
    p = argparse.ArgumentParser(description=doc.splitlines()[0])
    p.add_argument("--launcher", required=True)
    p.add_argument("--programs", required=True)
    for folder in folders:
        p.add_argument(f"--{folder}", required=True)
    p.add_argument("--platform", action="append", choices=PLATFORMS)
    args = p.parse_args()
    args.cases = [(platform, profile) for platform in args.platform or PLATFORMS for profile in PROFILES]
    return args


URL = re.compile(r"spyglass: debugger for pid (\d+) at http://([^:/]+):(\d+)/\?token=(\w+)")


class Traced:
    """`spyglass --ui OPTIONS -- ARGV`, its stderr read in the background."""

    def __init__(self, launcher, options, argv, cwd=None, env=None, startup_s=60):
        self.proc = subprocess.Popen([launcher, "--ui", *options, "--", *argv], stdout=subprocess.PIPE,
                                     stderr=subprocess.PIPE, text=True, cwd=cwd, env=env)
        self.stderr_lines, self.urls, self.stdout_parts = [], [], []
        self._seen = threading.Condition()
        self._readers = [threading.Thread(target=self._read_stderr, daemon=True),
                         threading.Thread(target=lambda: self.stdout_parts.append(self.proc.stdout.read()), daemon=True)]
        for reader in self._readers:
            reader.start()
        with self._seen:
            if not self._seen.wait_for(lambda: self.urls or self.proc.poll() is not None, startup_s):
                self.kill()
                raise RuntimeError(f"no debugger URL within {startup_s} s: {self.stderr()}")
        if not self.urls:
            raise RuntimeError(f"the program ended without a debugger: {self.stderr()}")
        self.pid, self.host, self.port, self.token = self.urls[0]

    def _read_stderr(self):
        for line in self.proc.stderr:
            with self._seen:
                self.stderr_lines.append(line)
                m = URL.search(line)
                if m:
                    self.urls.append((int(m.group(1)), m.group(2), int(m.group(3)), m.group(4)))
                self._seen.notify_all()

    def stderr(self):
        with self._seen:
            return "".join(self.stderr_lines)

    def connect(self, token=None):
        token = self.token if token is None else token
        url = f"ws://{self.host}:{self.port}/stream" + (f"?token={token}" if token else "")
        return Client(websocket.create_connection(url, timeout=60))

    def wait(self, timeout=60):
        """(exit status, stdout) once the program ends; raises TimeoutError if it does not."""
        try:
            status = self.proc.wait(timeout)
        except subprocess.TimeoutExpired:
            raise TimeoutError(f"the program did not end within {timeout} s: {self.stderr()}") from None
        for reader in self._readers:
            reader.join(10)
        return status, "".join(self.stdout_parts)

    def kill(self):
        if self.proc.poll() is None:
            self.proc.kill()
        self.proc.wait(30)


def debug(launcher, options, argv, steer, timeout=60):
    """Runs ARGV under `spyglass --ui OPTIONS`, lets steer(client) drive its debugger, then
    continues it to its end: (exit status, stdout, stderr)."""
    traced = Traced(launcher, options, argv)
    try:
        client = traced.connect()
        steer(client)
        client.last_request({"op": "continue"})
        status, out = traced.wait(timeout)
        client.close()
        return status, out, traced.stderr()
    finally:
        traced.kill()


class Client:
    """One debugger client: replies to its own messages, and views (description + image)."""

    def __init__(self, ws):
        self.ws = ws
        self.hello = self._next_text()
        self.view = None
        self.image = b""
        self.last_stop = 0

    def _next_text(self):
        while True:
            message = self.ws.recv()
            if isinstance(message, str):
                return json.loads(message)

    def _next(self):
        """The next message; a view comes with its image."""
        m = self._next_text()
        if m["type"] == "view":
            image = self.ws.recv()
            self.view, self.image = m, image if isinstance(image, bytes) else b""
        return m

    def request(self, message, timeout=60):
        """Sends a message; its reply ("ok" or "error"), reading the views before it."""
        self.ws.send(json.dumps(message) if not isinstance(message, str) else message)
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            m = self._next()
            if m["type"] in ("ok", "error"):
                return m
        raise TimeoutError(f"no reply to {message}")

    def last_request(self, message, timeout=60):
        """Sends a message after which the program may end: its reply, or None where the
        connection closed first (the process ended before its server sent the reply)."""
        try:
            return self.request(message, timeout)
        except websocket.WebSocketConnectionClosedException:
            return None

    def wait_view(self, predicate, timeout=60, what="a view", current=True):
        """The first view that satisfies predicate: the last one received (with current),
        or one still to come."""
        deadline = time.monotonic() + timeout
        if current and self.view is not None and predicate(self.view):
            return self.view
        while time.monotonic() < deadline:
            m = self._next()
            if m["type"] == "view" and predicate(m):
                return m
        raise TimeoutError(f"timed out waiting for {what}; the last view: {json.dumps(self.view)[:2000]}")

    def wait_stop(self, timeout=60, **expected):
        """The next stop (one this client has not waited for yet: the view of a stop is
        published again as long as it lasts) whose call has these values (name=...)."""
        def matches(v):
            stop = v.get("stop")
            return (stop is not None and stop["id"] > self.last_stop
                    and all(stop["call"].get(k) == want for k, want in expected.items()))
        stop = self.wait_view(matches, timeout, f"a stop at {expected}")["stop"]
        self.last_stop = stop["id"]
        return stop

    def close(self):
        self.ws.close()
