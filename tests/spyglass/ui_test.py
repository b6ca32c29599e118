#!/usr/bin/env python3
"""spyglass --ui: the debugger's protocol, against the program's own calls and read-backs.

ui_test.py --launcher PATH --programs DIR --work DIR [--platform P ...]

For each platform (osmesa, egl, glx; glx needs $DISPLAY) and profile (compat 2.1, core 4.5),
spy_ui_scene runs under `spyglass --ui --pause-at-start`. The test, as a client of the
debugger's WebSocket:
  - sets an error breakpoint and sees the stop after glEnable(0xBAD), the call that raised it;
  - sets a breakpoint on glDrawArrays with the condition `count >= 2 && mode == GL_POINTS`
    and sees it stop in frame 2, where the state is what the program set (the viewport, the
    clear colour, its pack alignment, the pending GL_INVALID_ENUM) and every pixel of the
    colour buffer is frame 2's clear colour;
  - steps to the next frame (its first call, glViewport, in frame 3) and to the next call;
  - continues to the end.
What the program prints of its own read-backs (its errors, pack state, pixels) and its
deterministic trace are byte-identical to a run without the debugger. Bad messages get an
error reply, and a client without the token is refused.
"""
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

SIZE = 64


class Failure(Exception):
    pass


def check(condition, message):
    if not condition:
        raise Failure(message)


def clear_colour(frame):
    return bytes([frame * 10 % 256, 64, 128, 255])


def run_scene(args, platform, profile):
    import ui_client
    program = os.path.join(args.programs, "spy_ui_scene")
    scene = [program, platform, profile, "3"]
    label = f"{platform} {profile}"
    work = os.path.join(args.work, f"{platform}-{profile}")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    direct = subprocess.run(scene, capture_output=True, text=True, timeout=60)
    check(direct.returncode == 0, f"{label}: the program alone: {direct.stderr}")
    plain_trace = os.path.join(work, "plain.txt")
    plain = subprocess.run([args.launcher, "--deterministic", "--output", plain_trace, "--", *scene],
                           capture_output=True, text=True, timeout=60)
    check(plain.returncode == 0, f"{label}: traced: {plain.stderr}")

    ui_trace = os.path.join(work, "ui.txt")
    traced = ui_client.Traced(args.launcher, ["--pause-at-start", "--deterministic", "--output", ui_trace], scene)
    try:
        client = traced.connect()
        check(client.hello["type"] == "hello" and client.hello["steering"], f"{label}: hello {client.hello}")
        first = client.wait_stop()
        check(first["reason"] == "paused", f"{label}: the first stop: {first['reason']}")

        for bad, why in (("not json", "parse"), ({"op": "jump"}, "unknown op"),
                         ({"op": "break", "function": "glNoSuchCall*"}, "no GL"),
                         ({"op": "break", "function": "glDrawArrays", "condition": "cont > 1"}, "parameter 'cont'"),
                         ({"op": "break", "function": "glDrawArrays", "condition": "count >> 1"}, "expected PARAM OP"),
                         ({"op": "break", "function": "glDrawArrays", "condition": "mode == GL_NOT_AN_ENUM"}, "neither"),
                         ({"op": "break", "frame": 0}, "integer from 1"),
                         ({"op": "step", "to": "somewhere"}, "call, draw or frame"),
                         ({"op": "delete", "id": 99}, "no breakpoint 99")):
            reply = client.request(bad)
            check(reply["type"] == "error" and why in reply["error"], f"{label}: {bad} got {reply}")

        error_bp = client.request({"op": "break", "error": True})
        check(error_bp["type"] == "ok", f"{label}: error breakpoint: {error_bp}")
        client.request({"op": "continue"})
        raised = client.wait_stop(name="glEnable")
        check(raised["reason"].startswith("raised GL_INVALID_ENUM") and raised["call"]["when"] == "after",
              f"{label}: the error breakpoint stopped at {raised['call']['text']}: {raised['reason']}")
        check(client.request({"op": "delete", "id": error_bp["id"]})["type"] == "ok", f"{label}: delete")

        draw_bp = client.request({"op": "break", "function": "glDrawArrays",
                                  "condition": "count >= 2 && mode == GL_POINTS"})
        check(draw_bp["type"] == "ok", f"{label}: {draw_bp}")
        client.request({"op": "continue"})
        stop = client.wait_stop(name="glDrawArrays")
        args_of = {a["name"]: a["value"] for a in stop["call"]["args"]}
        check(args_of == {"mode": "GL_POINTS", "first": "0", "count": "2"}, f"{label}: stopped at {args_of}")
        check(client.view["frame"] == 2, f"{label}: the stop is in frame {client.view['frame']}, not 2")
        check_stop_state(label, stop, frame=2)
        image = stop["image"]
        check(image.get("width") == SIZE and image.get("height") == SIZE, f"{label}: the image is {image}")
        check(client.image == clear_colour(2) * (SIZE * SIZE),
              f"{label}: the colour buffer is not frame 2's clear colour everywhere: "
              f"{client.image[:8].hex()}... of {len(client.image)} bytes")
        print(f"{label}: stopped at {stop['call']['text']}; the state and {SIZE}x{SIZE} pixels asked in "
              f"{stop['asked_ms']:.2f} ms")

        client.request({"op": "delete", "id": draw_bp["id"]})
        check(client.request({"op": "step", "to": "frame"})["type"] == "ok", f"{label}: step frame")
        next_frame = client.wait_stop(name="glViewport")
        check(client.view["frame"] == 3 and next_frame["reason"] == "stepped to frame 3",
              f"{label}: stepping to the next frame stopped in frame {client.view['frame']}: {next_frame['reason']}")
        client.request({"op": "step", "to": "call"})
        check(client.wait_stop(name="glClearColor")["reason"] == "stepped to the next call", f"{label}: step call")
        client.request({"op": "step", "to": "draw"})
        check(client.wait_stop(name="glClear")["reason"] == "stepped to the next draw call", f"{label}: step draw")
        check(client.request({"op": "continue"})["type"] == "ok", f"{label}: continue")
        status, out = traced.wait()
        client.close()
    finally:
        traced.kill()
    check(status == 0, f"{label}: exit {status}: {traced.stderr()}")
    check(out == direct.stdout, f"{label}: the program read back other values under the debugger:\n{out}---\n"
                                f"{direct.stdout}")
    with open(plain_trace) as a, open(ui_trace) as b:
        check(a.read() == b.read(), f"{label}: the deterministic trace differs with --ui and stops taken")


def check_stop_state(label, stop, frame):
    gl = stop["gl"]
    check(gl["context"] is not None, f"{label}: no context at the stop: {gl.get('why')}")
    state = gl["state"]
    check(gl["pending_errors"] == ["GL_INVALID_ENUM"], f"{label}: pending {gl['pending_errors']}")
    check(state["GL_VIEWPORT"] == [0, 0, SIZE, SIZE], f"{label}: GL_VIEWPORT {state['GL_VIEWPORT']}")
    want = [frame * 10 % 256 / 255, 64 / 255, 128 / 255, 1.0]
    got = state["GL_COLOR_CLEAR_VALUE"]
    check(all(abs(a - b) < 1e-6 for a, b in zip(got, want)), f"{label}: GL_COLOR_CLEAR_VALUE {got}, set {want}")
    check(state["GL_PACK_ALIGNMENT"] == 2, f"{label}: GL_PACK_ALIGNMENT {state['GL_PACK_ALIGNMENT']}")
    check(isinstance(state["GL_CURRENT_PROGRAM"], int) and state["GL_CURRENT_PROGRAM"] > 0,
          f"{label}: GL_CURRENT_PROGRAM {state['GL_CURRENT_PROGRAM']}")


def check_token(args):
    import ui_client
    import websocket
    program = os.path.join(args.programs, "spy_ui_scene")
    traced = ui_client.Traced(args.launcher, ["--pause-at-start", "--no-trace"], [program, "osmesa", "compat", "1"])
    try:
        for token in ("", "0" * 32):
            try:
                traced.connect(token=token)
                raise Failure(f"a client with the token {token!r} was let in")
            except websocket.WebSocketBadStatusException as e:
                check(e.status_code == 403, f"token {token!r}: status {e.status_code}")
        client = traced.connect()
        client.wait_stop()
        client.request({"op": "continue"})
        status, _ = traced.wait()
        check(status == 0, f"token check: exit {status}")
    finally:
        traced.kill()


def main():
    try:
        import ui_client
    except ImportError:
        print("ui_test: SKIPPED: needs python3-websocket")
        return 77
    args = ui_client.test_arguments(__doc__, "work")
    try:
        check_token(args)
        for platform, profile in args.cases:
            run_scene(args, platform, profile)
    except (Failure, TimeoutError, RuntimeError) as e:
        print(f"ui_test: FAILED: {e}")
        return 1
    print("ui_test: passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
