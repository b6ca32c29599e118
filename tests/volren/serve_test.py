"""The viewer's protocol and safety: volren --serve under mpirun -np 2.

Usage: serve_test.py MPIRUN VOLREN  (run by ctest, labels unit and mpi)

Every client message is validated: malformed, out-of-bounds and oversized
messages close that client only (1008, 1009), while the renderer and the
other clients go on. A wrong token is refused on the page and the socket, a
page of another origin may not connect, nothing but the page and the
stream is served, and connections beyond 64 are closed at once. The oldest
client steers, the others watch, and steering passes on when the steering
client leaves, even mid-frame. Dragging gives small interactive frames;
letting go, or holding still, a refined one.
"""
import json
import os
import signal
import socket
import subprocess
import sys
import time
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import viewer_client  # noqa: E402
from viewer_client import http_get  # noqa: E402

MPIRUN = VOLREN = None
SCENE = ["--synthetic", "marschner-lobb", "--synthetic-size", "32", "--size", "96x80", "--view", "30,20"]
TOKEN = "serve-test-token-0123"
CONNECTION_LIMIT = 64  # WebServerConfig::max_connections
CLIENT_LIMIT = 16  # WebServerConfig::max_clients
SEND_BUFFER = 256 * 1024  # WebServerConfig::send_buffer_bytes

MALFORMED = {
    "not JSON": "{view",
    "not an object": '["view", 1, 2]',
    "no type": '{"azimuth": 1}',
    "unknown type": '{"type": "shutdown"}',
    "missing field": '{"type": "view", "azimuth": 1, "elevation": 2, "interacting": true}',
    "unknown field": '{"type": "view", "azimuth": 1, "elevation": 2, "zoom": 1, "interacting": true, "x": 1}',
    "a string for a number": '{"type": "view", "azimuth": "1", "elevation": 2, "zoom": 1, "interacting": true}',
    "a number for a flag": '{"type": "view", "azimuth": 1, "elevation": 2, "zoom": 1, "interacting": 1}',
    "elevation out of bounds": '{"type": "view", "azimuth": 1, "elevation": 91, "zoom": 1, "interacting": false}',
    "zoom out of bounds": '{"type": "view", "azimuth": 1, "elevation": 0, "zoom": 1e308, "interacting": false}',
    "huge azimuth": '{"type": "view", "azimuth": 1e300, "elevation": 0, "zoom": 1, "interacting": false}',
    "unknown preset": '{"type": "settings", "preset": "../../etc/passwd"}',
    "unknown target": '{"type": "settings", "target": "rgba64"}',
    "too many slices": '{"type": "settings", "slices_per_voxel": 64}',
    "empty settings": '{"type": "settings"}',
    "a control character in a name": '{"type": "settings", "preset": "ct-bone\\u0000\\n"}',
}


class ServeTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.server = viewer_client.Server(VOLREN, [*SCENE, "--token"], ranks=2, mpirun=MPIRUN,
                                          env={"VOLREN_TOKEN": TOKEN})
        try:
            cls.steerer = cls.server.connect()
        except Exception:
            cls.server.stop()
            raise

    @classmethod
    def tearDownClass(cls):
        cls.steerer.close()
        _, err = cls.server.stop()
        if "stopped serving" not in err:
            raise AssertionError(f"volren --serve did not stop cleanly: {err}")

    def setUp(self):
        self.assertTrue(self.server.alive(), "the renderer is gone")

    def steer_and_expect_frame(self, azimuth):
        """The renderer and the steering client still work: a new view renders."""
        self.steerer.view(azimuth)
        meta, image = self.steerer.next_frame(lambda m: abs(m["state"]["azimuth"] - azimuth % 360) < 1e-9)
        self.assertEqual(meta["quality"], "refined")
        self.assertTrue(image.startswith(b"\xff\xd8"), "not a JPEG")
        return meta

    def test_hello_and_first_frame(self):
        hello = self.steerer.hello
        self.assertEqual(hello["role"], "steer")
        self.assertEqual((hello["width"], hello["height"]), (96, 80))
        self.assertIn("ct-bone", hello["presets"])
        meta = self.steer_and_expect_frame(45)
        self.assertEqual((meta["width"], meta["height"], meta["ranks"]), (96, 80, 2))
        for stage in ("render_ms", "readback_ms", "composite_ms", "encode_ms", "frame_ms"):
            self.assertGreaterEqual(meta["stats"][stage], 0, stage)

    def test_drag_is_interactive_then_refined(self):
        self.steerer.view(100, interacting=True)
        meta, _ = self.steerer.next_frame(lambda m: m["state"]["azimuth"] == 100)
        self.assertEqual((meta["quality"], meta["width"], meta["height"]), ("interactive", 48, 40))
        self.assertEqual(meta["slices_per_voxel"], 0.5 * meta["state"]["slices_per_voxel"])
        # Holding still refines without another message.
        meta, _ = self.steerer.next_frame()
        self.assertEqual((meta["quality"], meta["width"], meta["state"]["azimuth"]), ("refined", 96, 100))
        self.steerer.view(110, interacting=True)
        self.steerer.next_frame(lambda m: m["state"]["azimuth"] == 110 and m["quality"] == "interactive")
        self.steerer.view(110, interacting=False)
        self.steerer.next_frame(lambda m: m["state"]["azimuth"] == 110 and m["quality"] == "refined")

    def test_settings_change_the_frame(self):
        self.steerer.send({"type": "settings", "preset": "ct-bone", "slices_per_voxel": 0.5, "target": "rgba8"})
        meta, _ = self.steerer.next_frame(lambda m: m["state"]["preset"] == "ct-bone" and m["quality"] == "refined")
        self.assertEqual((meta["state"]["slices_per_voxel"], meta["state"]["target"]), (0.5, "rgba8"))
        # The guard's rule, as on the command line: this scene's rgba8 is
        # predicted over 1/255 (volren --stats says 16.9/255 for its diagonal),
        # so the page is told, and the frame is rendered to a wider target.
        self.assertRegex(meta["warning"], r"^--target rgba8: its rounding is predicted to move the image by "
                                          r"[0-9.]+/255 .*; rendering to rgba(16|32)f$")
        self.assertEqual(meta["target"], meta["warning"].rsplit(" ", 1)[1])
        self.steerer.send({"type": "settings", "preset": "default", "slices_per_voxel": 1, "target": "rgba32f"})
        meta, _ = self.steerer.next_frame(lambda m: m["state"]["preset"] == "default" and
                                          m["state"]["target"] == "rgba32f")
        self.assertEqual((meta["target"], meta["warning"]), ("rgba32f", ""))

    def test_malformed_messages_close_that_client_only(self):
        watcher = self.server.connect()
        for name, text in MALFORMED.items():
            with self.subTest(name):
                bad = self.server.connect()
                bad.send(text)
                code, reason = bad.close_code()
                self.assertEqual(code, 1008, f"{name}: {reason}")
                self.assertTrue(reason, name)
        with self.subTest("invalid UTF-8 in a text message"):
            bad = self.server.connect()
            bad.ws.send(b'{"type": "settings", "preset": "\xff\xfe"}', viewer_client.websocket.ABNF.OPCODE_TEXT)
            self.assertEqual(bad.close_code()[0], 1007)  # Beast checks text frames are UTF-8
        with self.subTest("a binary message"):
            bad = self.server.connect()
            bad.ws.send_binary(b"\x00\x01")
            self.assertEqual(bad.close_code()[0], 1008)
        self.steer_and_expect_frame(200)
        watcher.next_frame(lambda m: m["state"]["azimuth"] == 200)
        watcher.close()

    def test_oversized_message_closes_with_1009(self):
        bad = self.server.connect()
        bad.send('{"type": "view", "pad": "' + "x" * 1025 + '"}')
        self.assertEqual(bad.close_code()[0], 1009)
        # The server closes while a megabyte is still arriving: the TCP
        # reset may overtake the close frame.
        bad = self.server.connect()
        try:
            bad.send('{"type": "view", "pad": "' + "x" * (1 << 20) + '"}')
        except OSError:
            pass
        self.assertIn(bad.close_code()[0], (1009, None))
        self.steer_and_expect_frame(210)

    def test_watchers_cannot_steer_and_steering_passes_on(self):
        watcher = self.server.connect()
        self.assertEqual(watcher.hello["role"], "watch")
        watcher.view(17)
        self.assertIn("another client steers", watcher.next_text("notice")["text"])
        self.steer_and_expect_frame(220)
        # A second steering client leaves mid-frame, without a close frame:
        # the renderer goes on and steering passes to the oldest watcher.
        type(self).steerer.close()
        takeover = watcher
        self.assertEqual(takeover.next_text("role")["role"], "steer")
        for azimuth in (230, 240):
            takeover.view(azimuth)
            takeover.next_frame(lambda m, a=azimuth: m["state"]["azimuth"] == a)
        takeover.view(250)
        takeover.ws.sock.shutdown(socket.SHUT_RDWR)  # gone while its frame renders
        type(self).steerer = self.server.connect()
        self.assertEqual(self.steerer.hello["role"], "steer")
        self.steer_and_expect_frame(260)

    def test_a_client_that_stops_reading_holds_back_nobody(self):
        # A client that never reads, with a 4 KiB receive buffer: what it can
        # hold is that and the server's send buffer for it, fixed at
        # SEND_BUFFER (Linux doubles it). The watcher must get every frame
        # until several times that much has been sent; a server that waited
        # on the stalled client would stop sending to everyone at that point.
        stalled = self.server.connect(sockopt=((socket.SOL_SOCKET, socket.SO_RCVBUF, 4096),))
        watcher = self.server.connect()
        held_at_most = 2 * SEND_BUFFER + 2 * 4096
        try:
            sent, frames = 0, 0
            while sent < 3 * held_at_most:
                azimuth = 300 + frames % 2  # an alternating view: every frame is a new one
                meta = self.steer_and_expect_frame(azimuth)
                sent += len(watcher.next_frame(lambda m: m["seq"] == meta["seq"])[1])
                frames += 1
                self.assertLess(frames, 5000, "frames too small to fill the stalled client's buffers")
        finally:
            watcher.close()
            stalled.ws.sock.close()

    def test_wrong_or_missing_token_is_refused(self):
        host, port = self.server.host, self.server.port
        for target in ("/", "/?token=wrong", f"/?token={TOKEN}x", "/stream?token=" + TOKEN[:-1]):
            with self.subTest(target=target):
                self.assertEqual(http_get(host, port, target)[0], 403)
        for token in ("", "wrong"):
            with self.subTest(socket_token=token):
                with self.assertRaises(viewer_client.websocket.WebSocketBadStatusException) as raised:
                    viewer_client.websocket.create_connection(self.server.stream_url(token) if token else
                                                              f"ws://{host}:{port}/stream", timeout=30)
                self.assertEqual(raised.exception.status_code, 403)
        status, fields, body = http_get(host, port, f"/?token={TOKEN}")
        self.assertEqual(status, 200)
        self.assertIn(b"<canvas", body)
        self.assertIn("default-src 'none'", fields["content-security-policy"])

    def test_another_origin_may_not_connect(self):
        with self.assertRaises(viewer_client.websocket.WebSocketBadStatusException) as raised:
            self.server.connect(origin="http://evil.example")
        self.assertEqual(raised.exception.status_code, 403)
        ok = self.server.connect(origin=f"http://{self.server.host}:{self.server.port}")
        ok.close()

    def test_only_the_page_and_the_stream_are_served(self):
        host, port = self.server.host, self.server.port
        for target in ("/etc/passwd", "/../../../etc/passwd", "/page.html", "/favicon.ico", "/stream/x"):
            with self.subTest(target=target):
                self.assertEqual(http_get(host, port, f"{target}?token={TOKEN}")[0], 404)
        self.assertEqual(http_get(host, port, f"/?token={TOKEN}", method="POST")[0], 405)

    def test_malformed_http_and_slow_clients_do_not_block(self):
        host, port = self.server.host, self.server.port
        with socket.create_connection((host, port)) as s:
            s.sendall(b"GET / HTTP/1.1\r\nHost: x\r\n")  # and never finishes
            with socket.create_connection((host, port)) as junk:
                junk.sendall(b"\x16\x03\x01 not http at all\r\n\r\n")
                junk.recv(100)
            self.assertEqual(http_get(host, port, f"/?token={TOKEN}")[0], 200)
            self.steer_and_expect_frame(340)

    def test_connections_beyond_the_limit_are_closed_at_once(self):
        host, port = self.server.host, self.server.port
        idle = [socket.create_connection((host, port), timeout=30) for _ in range(CONNECTION_LIMIT + 16)]
        try:
            time.sleep(1)  # the server accepts them all, and closes those over the limit
            held = [s for s in idle if not closed_by_server(s)]
            # The steering client holds one connection; a client of an earlier test may still hold one.
            self.assertLessEqual(len(held), CONNECTION_LIMIT - 1)
            self.assertGreaterEqual(len(held), CONNECTION_LIMIT - 4)
            self.steer_and_expect_frame(350)  # a stream already open goes on
        finally:
            for s in idle:
                s.close()
        self.assertTrue(viewer_client.wait_for(lambda: page_status(host, port) == 200, 10),
                        "the page is still refused after the idle connections closed")

    def test_clients_beyond_the_limit_get_503_even_in_a_burst(self):
        # Sent together, so that several handshakes may be in flight at once: the
        # server counts a stream from the start of its handshake, not its end.
        host, port = self.server.host, self.server.port
        request = (f"GET /stream?token={TOKEN} HTTP/1.1\r\nHost: {host}:{port}\r\nUpgrade: websocket\r\n"
                   "Connection: Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n"
                   "Sec-WebSocket-Version: 13\r\n\r\n").encode()
        burst = [socket.create_connection((host, port), timeout=30) for _ in range(CLIENT_LIMIT + 8)]
        try:
            for s in burst:
                s.sendall(request)
            statuses = [int(s.recv(4096).split(b" ", 2)[1]) for s in burst]
            accepted = statuses.count(101)
            # The steering client is one of the 16.
            self.assertLessEqual(accepted, CLIENT_LIMIT - 1, statuses)
            self.assertEqual(statuses.count(503), len(burst) - accepted, statuses)
        finally:
            for s in burst:
                s.close()
        self.steer_and_expect_frame(355)


def closed_by_server(s):
    """Whether the server has closed this connection (nothing was sent on it)."""
    s.setblocking(False)
    try:
        return s.recv(1) == b""
    except BlockingIOError:
        return False
    except ConnectionResetError:
        return True


def page_status(host, port):
    try:
        return http_get(host, port, f"/?token={TOKEN}")[0]
    except (OSError, IndexError):  # closed before a status line
        return None


class ServeCommandLineTest(unittest.TestCase):
    def run_volren(self, args, env=None, timeout=60):
        return subprocess.run([VOLREN, *args], capture_output=True, text=True, timeout=timeout,
                              env=dict(os.environ, **(env or {})))

    def expect_error(self, r, where):
        self.assertNotEqual(r.returncode, 0)
        lines = r.stderr.strip().splitlines()
        self.assertEqual(len(lines), 1, r.stderr)
        self.assertRegex(lines[0], r"^volren: error: " + where)

    def test_options_that_need_serve(self):
        for option in (["--bind", "0.0.0.0"], ["--port", "9000"], ["--token"], ["--stream-format", "png"]):
            with self.subTest(option=option):
                self.expect_error(self.run_volren([*SCENE, *option]), option[0])

    def test_bad_serve_options(self):
        for args, where in ((["--port", "70000"], "--port"), (["--stream-format", "gif"], "--stream-format"),
                            (["--bind", "no.such.host.invalid"], "--bind"),
                            (["--interactive-scale", "0"], "--interactive-scale"),
                            (["--frames", "3"], "--frames")):
            with self.subTest(args=args):
                self.expect_error(self.run_volren([*SCENE, "--serve", *args]), where)
        self.expect_error(self.run_volren([*SCENE, "--serve", "--port", "0", "--token"], env={"VOLREN_TOKEN": "a b"}),
                          "VOLREN_TOKEN")

    def test_a_port_in_use_is_one_line(self):
        with socket.socket() as taken:
            taken.bind(("127.0.0.1", 0))
            taken.listen()
            r = self.run_volren([*SCENE, "--serve", "--port", str(taken.getsockname()[1])])
            self.expect_error(r, "--port: cannot listen on 127.0.0.1:")

    def test_one_process_png_frames_and_a_clean_stop(self):
        server = viewer_client.Server(VOLREN, [*SCENE, "--stream-format", "png"])
        self.assertNotIn("token=", server.url)
        client = server.connect()
        meta, image = client.next_frame()
        self.assertEqual((meta["format"], meta["ranks"]), ("png", 1))
        self.assertTrue(image.startswith(b"\x89PNG"))
        status, err = server.stop(signal.SIGINT)
        self.assertEqual(status, 0, err)
        self.assertRegex(err, r"volren: stopped serving after \d+ frames")


if __name__ == "__main__":
    MPIRUN, VOLREN = sys.argv[1], sys.argv[2]
    del sys.argv[1:3]
    if viewer_client.websocket is None:
        sys.exit("serve_test: error: python3-websocket not installed (scripts/install-deps.sh installs it)")
    unittest.main(verbosity=2)
