#!/usr/bin/env python3
"""glremote against direct GLX on Xvfb: frames per second at four window sizes (thesis fig. 8.4).

For each size, two programs run for --seconds each, directly on an Xvfb with GLX and under
glremote (each of --backends: EGL and OSMesa by default) on an Xvfb without GLX, in this one
invocation: glxgears (its own "frames in 5.0
seconds" line) and slices (256 blended full-window slices of a 128^3 3D texture, its own
record of frames, of the time inside glXSwapBuffers and of the frame period). Then a static
slices scene under glremote --stats: the image bytes sent per frame after the first. Figures
are printed, never judged; the run fails only when a program fails.
"""
import argparse
import os
import re
import signal
import statistics
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tests", "oracle"))
from xserver import PrivateXvfb  # noqa: E402

SIZES = ["300x300", "512x512", "1024x1024", "1920x1080"]


def environment(display):
    env = dict(os.environ)
    env["DISPLAY"] = display
    for name in ("LD_PRELOAD", "GLREMOTE_STATS", "GLREMOTE_FPS", "GLREMOTE_SPOIL"):
        env.pop(name, None)
    return env


def run_slices(command, display, seconds):
    out = subprocess.run(command + ["--seconds", str(seconds)], env=environment(display), capture_output=True,
                         text=True, timeout=seconds * 10 + 120)
    m = re.search(r"frames (\d+) seconds ([\d.]+) fps ([\d.]+) swap_p50_ms ([\d.]+) period_p50_ms ([\d.]+)", out.stdout)
    if out.returncode != 0 or not m:
        raise RuntimeError(f"{' '.join(command)}: exit {out.returncode}: {out.stderr.strip()[-400:]}")
    return {"fps": float(m.group(3)), "swap": float(m.group(4)), "period": float(m.group(5)),
            "frames": int(m.group(1)), "stderr": out.stderr}


def run_gears(command, display, seconds):
    """glxgears' own FPS lines (one each 5 s), averaged; `seconds` >= 5.5."""
    process = subprocess.Popen(command, env=environment(display), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               text=True)
    time.sleep(seconds)
    process.send_signal(signal.SIGTERM)
    out, err = process.communicate(timeout=30)
    rates = [float(x) for x in re.findall(r"frames in [\d.]+ seconds = ([\d.]+) FPS", out)]
    if not rates:
        raise RuntimeError(f"{' '.join(command)}: no FPS line: {out[-300:]}{err[-300:]}")
    return statistics.mean(rates)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--launcher", required=True, help="glremote")
    p.add_argument("--slices", required=True, help="the slices program")
    p.add_argument("--sizes", default=",".join(SIZES))
    p.add_argument("--backends", default="egl,osmesa", help="glremote's back ends to measure")
    p.add_argument("--seconds", type=float, default=8, help="per slices run")
    p.add_argument("--gears-seconds", type=float, default=11, help="per glxgears run (0: none)")
    args = p.parse_args()
    sizes = args.sizes.split(",")
    backends = args.backends.split(",")

    with tempfile.TemporaryDirectory(prefix="bench-glremote-") as tmp:
        direct_x = PrivateXvfb(tmp, screen="1920x1200x24")
        remote_x = PrivateXvfb(tmp, screen="1920x1200x24", extra_args=("-extension", "GLX"))
        try:
            rows = []
            for size in sizes:
                width, height = size.split("x")
                print(f"bench-glremote: {size} ...", file=sys.stderr, flush=True)
                geometry = ["glxgears", "-geometry", f"{width}x{height}"]
                direct = run_slices([args.slices, "--size", size], direct_x.display, args.seconds)
                gears_direct = run_gears(geometry, direct_x.display, args.gears_seconds) if args.gears_seconds else None
                remote = {}
                for backend in backends:
                    glremote = [args.launcher, "--backend", backend]
                    slices = run_slices(glremote + ["--stats", "--", args.slices, "--size", size], remote_x.display,
                                        args.seconds)
                    gears = (run_gears(glremote + ["--"] + geometry, remote_x.display, args.gears_seconds)
                             if args.gears_seconds else None)
                    remote[backend] = (slices, gears)
                rows.append((size, direct, gears_direct, remote))
            still = run_slices([args.launcher, "--stats", "--", args.slices, "--size", "512x512", "--static"],
                               remote_x.display, min(args.seconds, 3))
        finally:
            direct_x.stop()
            remote_x.stop()

    def ratio(a, b):
        return f"{a / b:.2f}" if a is not None and b else "-"

    def fps(value, digits):
        return "-" if value is None else f"{value:.{digits}f}"

    for backend in backends:
        print(f"\nglremote --backend {backend} against direct GLX:")
        print("| window | glxgears direct fps | glxgears glremote fps | ratio | slices direct fps | "
              "slices glremote fps | ratio | swap/period direct | swap/period glremote |")
        print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
        for size, direct, gears_direct, remote in rows:
            slices, gears = remote[backend]
            print(f"| {size} | {fps(gears_direct, 0)} | {fps(gears, 0)} | {ratio(gears, gears_direct)} | "
                  f"{direct['fps']:.2f} | {slices['fps']:.2f} | {ratio(slices['fps'], direct['fps'])} | "
                  f"{direct['swap'] / direct['period']:.2f} | {slices['swap'] / slices['period']:.2f} |")
    line = re.search(r"glremote: stats:.*", still["stderr"]).group(0)
    total = int(re.search(r"(\d+) image bytes", line).group(1))
    frames = int(re.search(r"(\d+) frames delivered", line).group(1))
    first = 512 * 512 * 4
    after = (total - first) / max(frames - 1, 1)
    print(f"\nstatic 512x512 slices under glremote: {frames} frames, {total} image bytes in all; "
          f"{after:.0f} bytes per frame after the first")
    for size, _direct, _gears, remote in rows:
        for backend in backends:
            stats = re.search(r"glremote: stats:.*", remote[backend][0]["stderr"])
            print(f"{size} slices, {backend}: {stats.group(0) if stats else 'no stats'}")


if __name__ == "__main__":
    main()
