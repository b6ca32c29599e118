#!/usr/bin/env python3
"""How long a --ui stop takes to have the state and the pixels, at an early and a late call,
beside apitrace's replayer asked for the same calls (`glretrace -D N`).

run_ui_stop.py --launcher SPYGLASS --program spy_ui_scene_256 [--calls 50,150000] [--runs 5]

spyglass: the 256x256 scene runs --frames frames under `spyglass --ui --no-trace
--pause-at-call N` on OSMesa, EGL and GLX (a private Xvfb), compatibility profile; a client
waits for the stop and reads its "asked_ms", the time the program's own thread took from the
stop until the GL state and the raw colour buffer were in memory (before encoding or
transfer). Each stop is checked: its call number is N and its image is 256x256 RGBA.
apitrace: the same program is traced once per platform it can trace (EGL, GLX), and
`eglretrace`/`glretrace -D N` replays it from call 0 to call N and writes the state and the
framebuffer; its wall time is the figure (apitrace counts calls from 0 and adds two calls of
its own after the first make-current, so its call N is within 3 of spyglass's). The two
measure different things: "asked" is the stop's own cost; "seen" (launch until the client has
the stop: the program runs to call N, numbering each call) and "replay" (the replayer's start,
its replay of calls 0 to N and its JSON) are each tool's way to a look at call N.
The settings alternate, --runs rounds of each; medians are printed, never judged.
"""
import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, ".."))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tests", "spyglass"))
from xdisplay import x_display  # noqa: E402
import ui_client  # noqa: E402

SIZE = 256


def spyglass_stop(args, platform, call, env):
    """(asked_ms, s from launch until the stop was seen) of one run stopped before `call`."""
    started = time.monotonic()
    traced = ui_client.Traced(args.launcher, ["--no-trace", "--pause-at-call", str(call)],
                              [args.program, platform, "compat", str(args.frames)], env=env)
    try:
        client = traced.connect()
        stop = client.wait_stop(timeout=300)
        seen_s = time.monotonic() - started
        number, image = stop["call"].get("number"), stop["image"]
        if number != call or (image.get("width"), image.get("height")) != (SIZE, SIZE) or \
                len(client.image) != SIZE * SIZE * 4:
            raise RuntimeError(f"{platform}: the stop at call {call} is call {number} with "
                               f"image {image} ({len(client.image)} bytes)")
        client.close()
        return stop["asked_ms"], seen_s
    finally:
        traced.kill()


def apitrace_replayers(env):
    """{platform: (replayer, the trace's --api)} for what apitrace can trace here."""
    if not shutil.which("apitrace") or "DISPLAY" not in env:
        return {}
    found = {}
    for platform, replayer, api in (("egl", "eglretrace", "egl"), ("glx", "glretrace", "gl")):
        if shutil.which(replayer):
            found[platform] = (replayer, api)
    return found


def record_trace(args, platform, api, tmp, env):
    trace = os.path.join(tmp, f"{platform}.trace")
    run = subprocess.run(["apitrace", "trace", "--api", api, "--output", trace, args.program, platform, "compat",
                          str(args.frames)], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                         env=env, timeout=600)
    if run.returncode != 0 or not os.path.exists(trace):
        raise RuntimeError(f"apitrace trace ({platform}) failed: {run.stderr.strip()[-300:]}")
    return trace


def replay_seconds(replayer, trace, call, env):
    started = time.monotonic()
    run = subprocess.run([replayer, "-D", str(call), trace], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                         env=env, timeout=600)
    seconds = time.monotonic() - started
    if run.returncode != 0 or b'"framebuffer"' not in run.stdout:
        raise RuntimeError(f"{replayer} -D {call} wrote no state and framebuffer (exit {run.returncode})")
    return seconds


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--launcher", required=True, help="spyglass")
    p.add_argument("--program", required=True, help="spy_ui_scene_256")
    p.add_argument("--calls", default="50,150000", help="the calls to stop at, comma-separated")
    p.add_argument("--runs", type=int, default=5)
    p.add_argument("--frames", type=int, default=16000, help="the program's frames (about 10.5 calls each)")
    args = p.parse_args()
    calls = [int(c) for c in args.calls.split(",")]
    if args.frames * 10 < max(calls):
        p.error(f"--frames {args.frames} makes fewer than {max(calls)} calls")

    asked, seen, replayed = {}, {}, {}
    with x_display() as env, tempfile.TemporaryDirectory() as tmp:
        platforms = ["osmesa", "egl"] + (["glx"] if "DISPLAY" in env else [])
        replayers = apitrace_replayers(env)
        traces = {platform: record_trace(args, platform, api, tmp, env)
                  for platform, (_, api) in replayers.items()}
        for round_ in range(args.runs):
            for platform in platforms:
                for call in calls:
                    ms, s = spyglass_stop(args, platform, call, env)
                    asked.setdefault((platform, call), []).append(ms)
                    seen.setdefault((platform, call), []).append(s)
                    if platform in replayers:
                        replayed.setdefault((platform, call), []).append(
                            replay_seconds(replayers[platform][0], traces[platform], call, env))
            print(f"round {round_ + 1} of {args.runs} done", file=sys.stderr, flush=True)

    print(f"A --ui stop on spy_ui_scene_256 ({SIZE}x{SIZE}, compatibility, llvmpipe), median of {args.runs} runs:")
    print("  asked: the stop until the GL state and the colour buffer are in memory, on the program's thread")
    print("  seen: from launching the program until a client had the stop (the program runs to call N)")
    print("  replay: apitrace's `-D N` (replays calls 0 to N and writes the state and the framebuffer)")
    print(f"{'platform':8} {'call':>8} {'asked ms':>9} {'seen s':>7} {'replay s':>9}")
    for platform in platforms:
        for call in calls:
            ms = statistics.median(asked[(platform, call)])
            s = statistics.median(seen[(platform, call)])
            replay = replayed.get((platform, call))
            replay_text = f"{statistics.median(replay):9.2f}" if replay else f"{'-':>9}"
            print(f"{platform:8} {call:8} {ms:9.2f} {s:7.2f} {replay_text}")
        first, last = statistics.median(asked[(platform, calls[0])]), statistics.median(asked[(platform, calls[-1])])
        print(f"{platform}: asked at call {calls[-1]} over call {calls[0]}: {last / first:.2f} "
              f"(targets: each at most 10 ms, ratio at most 1.5)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
