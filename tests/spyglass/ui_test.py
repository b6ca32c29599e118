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

Once, on OSMesa:
  - osmesa_calls's golden trace (a plain --deterministic run's, which spyglass.osmesa_golden
    compares with tests/golden/) is byte-identical under --ui with stops
    taken: at its first call, after the error it raises, inside glBegin/glEnd, on a hit count;
  - --pause-at-call N stops before the trace's N-th call line of a run without the debugger
    (N = 1, before any context exists, too), a frame breakpoint stops at the first call of
    that frame, and a call the program never makes is reported at its exit;
  - the page's filters change what is traced from a stop on, as --exclude does;
  - spy_threads: each thread its row; one continued runs while the other stays stopped; focus;
  - mpirun -np 2: each rank serves its own, --port N is one rank's;
  - spy_forker: the forked child serves its own debugger; a pause while the parent waits for it
    says "waiting for the next GL call", and stops at that call.
"""
import hashlib
import json
import os
import re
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

        check_objects(label, client, direct.stdout)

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
        reply = client.last_request({"op": "continue"})  # to the end
        check(reply is None or reply["type"] == "ok", f"{label}: continue: {reply}")
        status, out = traced.wait()
        client.close()
    finally:
        traced.kill()
    check(status == 0, f"{label}: exit {status}: {traced.stderr()}")
    check(out == direct.stdout, f"{label}: the program read back other values under the debugger:\n{out}---\n"
                                f"{direct.stdout}")
    with open(plain_trace) as a, open(ui_trace) as b:
        check(a.read() == b.read(), f"{label}: the deterministic trace differs with --ui and stops taken")


def printed(stdout, prefix):
    """What the program printed after `prefix` on the line that starts with it."""
    for line in stdout.splitlines():
        if line.startswith(prefix):
            return line[len(prefix):]
    raise Failure(f"the program printed no line starting {prefix!r}")


def check_objects(label, client, stdout):
    """At the glBindFramebuffer(GL_FRAMEBUFFER, 0) that ends make_objects(), the page's
    images, buffer and program view hold what the program made, as it printed them."""
    bp = client.request({"op": "break", "function": "glBindFramebuffer", "condition": "framebuffer == 0", "hits": 1})
    check(bp["type"] == "ok", f"{label}: {bp}")
    client.request({"op": "continue"})
    stop = client.wait_stop(name="glBindFramebuffer")
    client.request({"op": "delete", "id": bp["id"]})
    framebuffer = int(printed(stdout, "framebuffer ").split(":")[0])
    check(stop["gl"]["state"]["GL_DRAW_FRAMEBUFFER_BINDING"] == framebuffer,
          f"{label}: the draw framebuffer is {stop['gl']['state']['GL_DRAW_FRAMEBUFFER_BINDING']}")
    check(client.image == bytes([51, 102, 204, 255]) * (SIZE * SIZE),
          f"{label}: framebuffer {framebuffer}'s colour attachment: {stop['image']}, {client.image[:8].hex()}...")

    def shown(request, done):
        """The stop once the view shows what `request` asked for (`done` of the stop says so)."""
        reply = client.request({"op": "show", **request})
        check(reply["type"] == "ok", f"{label}: show {request}: {reply}")
        return client.wait_view(lambda v: v["stop"] is not None and done(v["stop"]), current=False,
                                what=f"the view after show {request}")["stop"]

    def source_has(text):
        return lambda stop: text in stop["image"].get("source", "")

    depth = float(printed(stdout, f"framebuffer {framebuffer}: colour 51 102 204 255, depth "))
    shown_depth = shown({"what": "depth"}, source_has("GL_DEPTH_ATTACHMENT"))
    grey = round(depth * 255)
    check(client.image == bytes([grey, grey, grey, 255]) * (SIZE * SIZE)
          and abs(shown_depth["image"]["range"][0] - depth) < 1e-7,
          f"{label}: the depth attachment shows as {shown_depth['image']}, {client.image[:8].hex()}...; "
          f"the program read {depth}")

    texture, texels = printed(stdout, "texture ").split(":")
    objects = shown_depth["objects"]
    listed = {t["name"]: t["target"] for t in objects["textures"]}
    check(listed.get(int(texture)) == "GL_TEXTURE_2D", f"{label}: the textures listed: {listed}")
    shown_texture = shown({"what": "texture", "name": int(texture)}, source_has(f"texture {texture} "))
    check(client.image == bytes.fromhex(texels) and shown_texture["image"]["width"] == 4,
          f"{label}: texture {texture} shows {shown_texture['image']}: {client.image[:64].hex()}, made {texels}")

    buffer, values = printed(stdout, "buffer ").split(":")
    check(int(buffer) in objects["buffers"], f"{label}: the buffers listed: {objects['buffers']}")
    content = shown({"what": "buffer", "name": int(buffer)},
                    lambda stop: (stop["buffer"] or {}).get("name") == int(buffer))["buffer"]
    pairs = [float(v) for v in values.split()]
    check(content["layout"]["from"] == "vertex attribute 0" and content["layout"]["size"] == 2
          and content["values"] == [pairs[i:i + 2] for i in range(0, len(pairs), 2)],
          f"{label}: buffer {buffer} shows {content}, the program put {pairs}")
    if "\nuniform buffer " in stdout:  # core: the fragment shader's block Tint reads it
        ubo, made = printed(stdout, "uniform buffer ").split(":")
        want = {}
        for member in made.split(","):
            name, *numbers = member.split()
            want[name] = [float(n) for n in numbers] if len(numbers) > 1 else float(numbers[0])
        block = shown({"what": "buffer", "name": int(ubo)},
                      lambda stop: (stop["buffer"] or {}).get("name") == int(ubo))["buffer"].get("uniform_block") or {}
        got = {m["name"]: m["values"] for m in block.get("members", [])}
        types = {m["name"]: m["type"] for m in block.get("members", [])}
        check(block.get("block") == "Tint" and got == want and
              types == {"tint": "GL_FLOAT_VEC4", "scale": "GL_FLOAT", "alpha": "GL_INT",
                        "warp": "GL_FLOAT_MAT2x3", "turn": "GL_FLOAT_MAT3x2"},
              f"{label}: uniform buffer {ubo} shows {block}, the program put {want}")

    # The program's next two calls only ask (glGetIntegerv): the whole glGet table, indexed
    # state and pending errors at the second are what they were at the first, after that
    # stop's own asking and the images, buffer and texture shown at this one.
    def table(at):
        return hashlib.sha256(json.dumps([at["gl"]["state"], at["gl"]["indexed"], at["gl"]["pending_errors"]],
                                         sort_keys=True).encode()).hexdigest()
    client.request({"op": "step", "to": "call"})
    first = client.wait_stop(name="glGetIntegerv")
    client.request({"op": "step", "to": "call"})
    second = client.wait_stop(name="glGetIntegerv")
    check(first["call"]["text"] != second["call"]["text"] and table(first) == table(second),
          f"{label}: the state changed across a stop: {first['call']['text']} -> {second['call']['text']}")

    program = objects["program"]
    sources = {s["type"]: s["source"] for s in program["shaders"]}
    for kind, name in (("vertex shader", "GL_VERTEX_SHADER"), ("fragment shader", "GL_FRAGMENT_SHADER")):
        made = printed(stdout, kind + ":").replace("\\n", "\n")
        check(sources.get(name) == made, f"{label}: the {kind}'s source shows as {sources.get(name)!r}, made {made!r}")
    check(program["link_status"] is True, f"{label}: the program view: {program}")
    print(f"{label}: framebuffer {framebuffer}'s colour and depth, texture {texture}, buffer {buffer} (and in core "
          f"the uniform block's) and both shaders' sources shown as the program made them")


def check_stop_state(label, stop, frame):
    gl = stop["gl"]
    check(gl["context"] is not None, f"{label}: no context at the stop: {gl.get('why')}")
    state = gl["state"]
    want_pending = ["GL_INVALID_ENUM"] if frame % 2 else []  # odd frames leave one for the program
    check(gl["pending_errors"] == want_pending, f"{label}: pending {gl['pending_errors']}")
    check(state["GL_VIEWPORT"] == [0, 0, SIZE, SIZE], f"{label}: GL_VIEWPORT {state['GL_VIEWPORT']}")
    want = [frame * 10 % 256 / 255, 64 / 255, 128 / 255, 1.0]
    got = state["GL_COLOR_CLEAR_VALUE"]
    check(all(abs(a - b) < 1e-6 for a, b in zip(got, want)), f"{label}: GL_COLOR_CLEAR_VALUE {got}, set {want}")
    check(state["GL_PACK_ALIGNMENT"] == 2, f"{label}: GL_PACK_ALIGNMENT {state['GL_PACK_ALIGNMENT']}")
    check(isinstance(state["GL_CURRENT_PROGRAM"], int) and state["GL_CURRENT_PROGRAM"] > 0,
          f"{label}: GL_CURRENT_PROGRAM {state['GL_CURRENT_PROGRAM']}")


def check_golden_trace(args):
    import ui_client
    program = os.path.join(args.programs, "spy_osmesa_calls")
    direct = subprocess.run([program], capture_output=True, text=True, timeout=60)
    check(direct.returncode == 0, f"osmesa_calls alone: {direct.stderr}")
    trace, plain_trace = (os.path.join(args.work, name) for name in ("osmesa_calls-ui.trace", "osmesa_calls.trace"))
    # The golden trace as this build writes it (spyglass.osmesa_golden compares it with
    # tests/golden/, where the build's pointers allow: not in the sanitized pass).
    plain = subprocess.run([args.launcher, "--deterministic", "--output", plain_trace, "--", program],
                           capture_output=True, text=True, timeout=60)
    check(plain.returncode == 0, f"osmesa_calls traced: {plain.stderr}")
    reasons = []

    def steer(client):
        reasons.append(client.wait_stop()["reason"])
        for message in ({"op": "break", "error": True}, {"op": "break", "function": "glVertex2f"},
                        {"op": "break", "function": "glPopAttrib", "hits": 2}):
            check(client.request(message)["type"] == "ok", f"osmesa_calls: {message}")
        for name in ("glVertex2f", "glPopAttrib", "glEnable"):
            client.request({"op": "continue"})
            reasons.append(client.wait_stop(name=name)["reason"])
        client.request({"op": "step", "to": "call"})  # to the glGetError that reads the error back
        reasons.append(client.wait_stop(name="glGetError")["reason"])

    status, out, err = ui_client.debug(args.launcher, ["--pause-at-start", "--deterministic", "--output", trace],
                                       [program], steer)
    check(status == 0 and out == direct.stdout, f"osmesa_calls under --ui: exit {status}, printed\n{out}---\n"
                                                f"{direct.stdout}{err}")
    want_reasons = ["paused", "breakpoint 2 (glVertex2f)", "breakpoint 3 (glPopAttrib, hit 2)",
                    "raised GL_INVALID_ENUM (breakpoint 1)", "stepped to the next call"]
    check(reasons == want_reasons, f"osmesa_calls: the stops were {reasons}, not {want_reasons}")
    with open(trace) as got, open(plain_trace) as want:
        check(got.read() == want.read(), f"osmesa_calls's trace under --ui with stops taken differs from the golden "
                                         f"one: diff {trace} {plain_trace}")
    print(f"osmesa_calls: the golden trace, with stops taken: {'; '.join(reasons)}")


def numbered_calls(trace_path):
    """The trace's call lines (not its Error: lines or its "// frame N end" notes), the first
    being call 1."""
    with open(trace_path) as f:
        return [line.rstrip("\n") for line in f if re.match(r"[A-Za-z_]\w*\(", line)]


def check_call_numbers(args):
    import ui_client
    scene = [os.path.join(args.programs, "spy_ui_scene"), "osmesa", "compat", "3"]
    plain_trace, ui_trace = (os.path.join(args.work, name) for name in ("numbered-plain.txt", "numbered-ui.txt"))
    plain = subprocess.run([args.launcher, "--deterministic", "--output", plain_trace, "--", *scene],
                           capture_output=True, text=True, timeout=60)
    check(plain.returncode == 0, f"ui_scene traced: {plain.stderr}")
    calls = numbered_calls(plain_trace)
    second_draw = [i for i, line in enumerate(calls, 1) if line.startswith("glDrawArrays(")][1]
    frame_3 = [i for i, line in enumerate(calls, 1) if line.startswith("glViewport(")][2]

    def to_frame_3(client):
        stop = client.wait_stop()
        check(stop["call"].get("number") == second_draw and calls[second_draw - 1].startswith(stop["call"]["text"]),
              f"--pause-at-call {second_draw} stopped at call {stop['call'].get('number')}, "
              f"{stop['call']['text']}; the trace's call {second_draw} is {calls[second_draw - 1]}")
        check(stop["reason"] == f"call {second_draw} (--pause-at-call)", f"the reason: {stop['reason']}")
        check_stop_state("--pause-at-call", stop, frame=2)
        check(client.request({"op": "break", "frame": 3})["type"] == "ok", "the frame breakpoint")
        client.request({"op": "continue"})
        frame_stop = client.wait_stop()
        check(frame_stop["call"].get("number") == frame_3 and client.view["frame"] == 3 and
              frame_stop["reason"].startswith("frame 3 begins"),
              f"the frame 3 breakpoint stopped at call {frame_stop['call'].get('number')} "
              f"({frame_stop['call']['text']}, frame {client.view['frame']}: {frame_stop['reason']}); "
              f"frame 3 begins at call {frame_3}")

    status, _, err = ui_client.debug(args.launcher, ["--pause-at-call", str(second_draw), "--deterministic",
                                                     "--output", ui_trace], scene, to_frame_3)
    check(status == 0, f"--pause-at-call: exit {status}: {err}")
    with open(plain_trace) as want, open(ui_trace) as got:
        check(got.read() == want.read(), "the trace differs with --pause-at-call and a frame breakpoint")

    def before_any_context(client):
        stop = client.wait_stop()
        check(stop["call"]["name"] == calls[0].split("(")[0] and stop["gl"]["context"] is None,
              f"--pause-at-call 1 stopped at {stop['call']['text']} with the context {stop['gl']['context']}")

    status, _, err = ui_client.debug(args.launcher, ["--pause-at-call", "1", "--no-trace"], scene, before_any_context)
    check(status == 0, f"--pause-at-call 1: exit {status}: {err}")

    # glGenBuffers is one the debugger always looks at (it keeps the buffers): a step from a
    # stop there goes to the next call, not to the same one again.
    bind = next(i for i, line in enumerate(calls, 1) if line.startswith("glGenBuffers("))

    def step_on(client):
        check(client.wait_stop()["call"].get("number") == bind, f"--pause-at-call {bind}")
        client.request({"op": "step", "to": "call"})
        after = client.wait_stop()
        check(after["call"].get("number") == bind + 1 and after["reason"] == "stepped to the next call",
              f"a step from --pause-at-call {bind} ({calls[bind - 1]}) stopped at call {after['call'].get('number')}, "
              f"{after['call']['text']}: {after['reason']}")

    status, _, err = ui_client.debug(args.launcher, ["--pause-at-call", str(bind), "--no-trace"], scene, step_on)
    check(status == 0, f"--pause-at-call {bind}: exit {status}: {err}")

    never = subprocess.run([args.launcher, "--ui", "--no-trace", "--pause-at-call", "1000000", "--", *scene],
                           capture_output=True, text=True, timeout=60)
    want = f"spyglass: --pause-at-call 1000000: the program made {len(calls)} calls; it never stopped there"
    check(never.returncode == 0 and want in never.stderr, f"--pause-at-call beyond the end: {never.stderr}")
    print(f"--pause-at-call {second_draw} and 1, and a frame 3 breakpoint (call {frame_3}), stopped where the "
          f"trace numbers them")


def check_live_filters(args):
    """The page's filter op changes what is traced from the stop on, as --exclude would: the
    trace is the full trace's lines before the stop, then those of an --exclude run from that
    call on, its Error: lines too (an excluded call's error is not asked after it, so the next
    checked call reports it, as under --exclude)."""
    import ui_client
    scene = [os.path.join(args.programs, "spy_ui_scene"), "osmesa", "compat", "3"]
    excluded = ["glReadPixels", "glGetError", "glEnable"]
    traces = {name: os.path.join(args.work, f"filter-{name}.txt") for name in ("all", "excluded", "ui")}
    for name, options in (("all", []), ("excluded", [f"--exclude={glob}" for glob in excluded])):
        run = subprocess.run([args.launcher, "--deterministic", "--output", traces[name], *options, "--", *scene],
                             capture_output=True, text=True, timeout=60)
        check(run.returncode == 0, f"ui_scene traced: {run.stderr}")

    def lines(name):  # pointers as one token: the runs number them in different orders
        with open(traces[name]) as f:
            return [re.sub(r"<ptr\d+>", "<ptr>", line) for line in f.read().splitlines()]

    def second_viewport(lines_):
        return [i for i, line in enumerate(lines_) if line.startswith("glViewport(")][1]

    every, less = lines("all"), lines("excluded")
    check(not any(line.startswith(tuple(f"{name}(" for name in excluded)) for line in less),
          "the --exclude run still has the excluded calls")
    frame_2 = [i for i, line in enumerate(numbered_calls(traces["all"]), 1) if line.startswith("glViewport(")][1]

    def exclude(client):
        client.wait_stop()
        for bad in ({"op": "filter", "filter": "glDraw*"}, {"op": "filter", "exclude": [""]},
                    {"op": "filter", "exclude": [7]}):
            reply = client.request(bad)
            check(reply["type"] == "error" and "list of up to 32 globs" in reply["error"], f"{bad} got {reply}")
        check(client.request({"op": "filter", "exclude": excluded})["type"] == "ok", "the filter op")
        view = client.wait_view(lambda v: v["filters"]["exclude"] == excluded, what="the view's filters")
        check(view["filters"]["filter"] == [] and view["filters"]["traced"], f"the view's filters: {view['filters']}")

    status, _, err = ui_client.debug(args.launcher, ["--pause-at-call", str(frame_2), "--deterministic",
                                                     "--output", traces["ui"]], scene, exclude)
    check(status == 0, f"the filter op: exit {status}: {err}")
    got, want = lines("ui"), every[:second_viewport(every)] + less[second_viewport(less):]
    check(got == want, f"with {excluded} excluded from call {frame_2} on, the trace is\n" + "\n".join(got) +
          "\n--- not\n" + "\n".join(want))
    print(f"filters: {', '.join(excluded)} excluded from call {frame_2} on, as --exclude leaves them out")


def stopped_threads(view):
    return [t["id"] for t in view["threads"] if t["state"] == "stopped"]


def check_threads(args):
    """Two threads, each with its context, both stopped by a breakpoint on glClearColor: each
    has its row; one continued runs while the other stays stopped; focus picks whose stop is
    shown; a condition on glClearColor's green (the program's thread index) stops the thread
    with index 1 only. Under --no-trace the page cannot filter the trace."""
    import ui_client
    program = os.path.join(args.programs, "spy_threads")
    seen = {}

    def steer(client):
        client.wait_stop()  # call 1, before any thread has a context
        reply = client.request({"op": "filter", "exclude": ["glClear*"]})
        check(reply["type"] == "error" and "--no-trace" in reply["error"], f"threads: filter under --no-trace: {reply}")
        both = client.request({"op": "break", "function": "glClearColor"})
        client.request({"op": "continue"})
        view = client.wait_view(lambda v: len(stopped_threads(v)) == 2, what="both threads stopped")
        rows = {t["id"]: t for t in view["threads"]}
        contexts = [rows[i]["context"] for i in stopped_threads(view)]
        check(len(set(contexts)) == 2 and "" not in contexts, f"threads: the rows' contexts are {contexts}")
        first = view["stop"]["thread"]
        other = next(i for i in stopped_threads(view) if i != first)
        check(client.request({"op": "focus", "thread": other})["type"] == "ok", "threads: focus")
        client.wait_view(lambda v: v["stop"] and v["stop"]["thread"] == other, what=f"thread {other}'s stop shown")
        client.request({"op": "delete", "id": both["id"]})
        green = client.request({"op": "break", "function": "glClearColor", "condition": "green == 1"})
        check(client.request({"op": "continue", "thread": first})["type"] == "ok", "threads: continue one")
        # It runs on, or stops again at the breakpoint if its index is 1.
        view = client.wait_view(lambda v: any(t["id"] == first and (t["state"] == "running" or
                                                                    t["reason"].startswith("breakpoint"))
                                              for t in v["threads"]),
                                what=f"thread {first} on its way", current=False)
        check(other in stopped_threads(view), f"threads: thread {other} did not stay stopped: {view['threads']}")
        client.request({"op": "continue"})
        stop = client.wait_stop(name="glClearColor")
        while f"breakpoint {green['id']}" not in stop["reason"]:  # a stop the first breakpoint made
            client.request({"op": "continue", "thread": stop["thread"]})
            stop = client.wait_stop(name="glClearColor")
        seen["green"] = {a["name"]: a["value"] for a in stop["call"]["args"]}["green"]
        client.request({"op": "delete", "id": green["id"]})

    status, out, err = ui_client.debug(args.launcher, ["--pause-at-call", "1", "--no-trace"], [program, "2", "50"],
                                       steer)
    check(status == 0 and "total=100" in out, f"threads under --ui: exit {status}: {out}{err}")
    check(seen["green"] == "1", f"threads: the condition green == 1 stopped a call with green {seen['green']}")
    print("threads: two rows, one continued while the other stayed stopped, focus, a condition per thread")


def socket_inodes(pid):
    """The sockets process pid has open, by inode."""
    folder, inodes = f"/proc/{pid}/fd", set()
    for fd in os.listdir(folder):
        try:
            link = os.readlink(os.path.join(folder, fd))
        except FileNotFoundError:  # closed meanwhile
            continue
        if link.startswith("socket:"):
            inodes.add(link)
    return inodes


def check_forked_child(args):
    """A forked child that makes its own context gets a server of its own (its own URL, its own
    pid, --pause-at-start stopping it too) and none of its parent's sockets; pausing the parent while it waits for the child
    says it waits for the next GL call, and it stops at that call once the child is done."""
    import ui_client
    program = os.path.join(args.programs, "spy_forker")
    traced = ui_client.Traced(args.launcher, ["--pause-at-start", "--no-trace"], [program])
    try:
        parent = traced.connect()
        check(parent.wait_stop()["call"]["name"] == "glClearColor", "forker: the parent's first stop")
        parent.request({"op": "continue"})
        with traced._seen:
            check(traced._seen.wait_for(lambda: len(traced.urls) == 2, 60), f"forker: one URL: {traced.stderr()}")
        child_pid, host, port, token = traced.urls[1]
        check(child_pid != traced.pid and port != traced.port, f"forker: the child's server {traced.urls}")
        child = ui_client.Client(ui_client.websocket.create_connection(
            f"ws://{host}:{port}/stream?token={token}", timeout=60))
        check(child.hello["pid"] == child_pid, f"forker: the child's hello {child.hello}")
        check(child.wait_stop()["call"]["name"] == "glClearDepth", "forker: the child's first stop")
        shared = socket_inodes(traced.pid) & socket_inodes(child_pid)
        check(not shared, f"forker: the child holds the parent's server sockets {shared}")
        reply = parent.request({"op": "pause"})
        check(reply.get("waiting") == "waiting for the next GL call", f"forker: pause while it waits: {reply}")
        parent.wait_view(lambda v: v["waiting"], what="the parent's view saying it waits")
        child.last_request({"op": "continue"})  # it runs to its _exit
        stop = parent.wait_stop(name="glClearStencil")
        check(stop["reason"] == "paused", f"forker: the parent's pause stopped {stop['call']['text']}: {stop['reason']}")
        parent.last_request({"op": "continue"})
        status, out = traced.wait()
        parent.close()
        child.close()
    finally:
        traced.kill()
    check(status == 0 and "child done" in out and "parent done" in out, f"forker under --ui: exit {status}: {out}")
    print(f"forker: the child (pid {child_pid}) served its own debugger; the parent's pause waited for its next call")


def check_mpi_ranks(args):
    """Under mpirun each rank serves its own debugger; --port N is rank 0's, the other takes any."""
    import socket
    import ui_client
    mpirun = shutil.which("mpirun")
    if not mpirun:
        print("mpi ranks: SKIPPED: no mpirun")
        return
    with socket.socket() as probe:  # a port free a moment ago; rank 0 must take exactly it
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    run = subprocess.run([mpirun, "--allow-run-as-root", "--oversubscribe", "--tag-output", "-np", "2", args.launcher, "--ui",
                          "--port", str(port), "--no-trace", "--", os.path.join(args.programs, "spy_ui_scene"),
                          "osmesa", "compat", "1"], capture_output=True, text=True, timeout=120)
    ports = {}  # by rank: --tag-output begins each line with [JOB,RANK]
    for line in run.stderr.splitlines():
        tag, url = re.match(r"\[\d+,(\d+)\]<stderr>:", line), ui_client.URL.search(line)
        if tag and url:
            ports[int(tag.group(1))] = int(url.group(3))
    check(run.returncode == 0 and sorted(ports) == [0, 1], f"mpirun -np 2 under --ui: exit {run.returncode}: {run.stderr}")
    check(ports[0] == port and ports[1] != port, f"the ranks' ports: {ports}, --port {port}")
    print(f"mpi ranks: two servers, rank 0 on --port {port}, rank 1 on {ports[1]}")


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
        client.last_request({"op": "continue"})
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
    os.makedirs(args.work, exist_ok=True)
    try:
        check_token(args)
        check_golden_trace(args)
        check_call_numbers(args)
        check_live_filters(args)
        check_threads(args)
        check_forked_child(args)
        check_mpi_ranks(args)
        for platform, profile in args.cases:
            run_scene(args, platform, profile)
    except (Failure, TimeoutError, RuntimeError) as e:
        print(f"ui_test: FAILED: {e}")
        return 1
    print("ui_test: passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
