"""glremote end to end, headless: programs run under the launcher on an Xvfb without GLX
(`-extension GLX`), checked against what the same programs do directly on an Xvfb with
GLX, against glx.xml read here with xml.etree, and against the X server's own pixels.

    glremote_test.py --launcher PATH --lib PATH --scene PATH --errors PATH --lifetime PATH
                     --glewinfo PATH --glx-xml PATH --spyglass PATH --spy-programs DIR [--runs N] CASE

Cases: glxinfo, glxgears, pixels, no_shm, tigervnc, glx_backend, osmesa_backend, frames, errors, swap_control, lifetime, server_lost,
spyglass, dlopen, entries, launcher_errors. Exit 0 on success, 1 with the
reason on failure, 77 when a peer program (glxinfo, glxgears) is not installed.
"""
import argparse
import ctypes
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "oracle"))
from xserver import PrivateXvfb, PrivateXvnc, XvfbError  # noqa: E402

SCREEN = "1920x1200x24"
SKIP = 77


class Failure(Exception):
    pass


def check(condition, message):
    if not condition:
        raise Failure(message)


class Servers:
    """The two displays of a test: one without GLX (glremote's), one with (the direct run's)."""

    def __init__(self, folder):
        self.without_glx = PrivateXvfb(folder, screen=SCREEN, extra_args=("-extension", "GLX"))
        self.with_glx = PrivateXvfb(folder, screen=SCREEN)

    def stop(self):
        self.without_glx.stop()
        self.with_glx.stop()


def environment(display, reference=False):
    env = dict(os.environ)
    env["DISPLAY"] = display
    if reference and "ASAN_OPTIONS" in env:
        # The direct runs are the oracle, not code under test: in the sanitized pass, Mesa's
        # GLX leaves a few allocations in a module it has unloaded, which LeakSanitizer can
        # name no suppression for.
        env["ASAN_OPTIONS"] += ":detect_leaks=0"
    if "LSAN_OPTIONS" in env:
        # The tests count the lines a program prints; the list of suppressions used (OSMesa's
        # own leaks, tests/sanitizers/lsan.supp) is not one of them.
        env["LSAN_OPTIONS"] += ":print_suppressions=0"
    for name in ("LD_PRELOAD", "GLREMOTE_BACKEND", "GLREMOTE_STATS", "GLREMOTE_LIB", "GLREMOTE_FPS",
                 "GLREMOTE_SPOIL"):
        env.pop(name, None)
    return env


def run(command, display, timeout=60, reference=False):
    return subprocess.run(command, env=environment(display, reference), capture_output=True, text=True,
                          timeout=timeout)


def needs(program):
    if shutil.which(program) is None:
        print(f"SKIP: {program} is not installed (mesa-utils)")
        sys.exit(SKIP)


def stats_line(stderr):
    lines = [line for line in stderr.splitlines() if line.startswith("glremote: stats:")]
    check(len(lines) == 1, f"expected one stats line, got {len(lines)}:\n{stderr}")
    return lines[0]


# --- cases ---------------------------------------------------------------------------------

def case_glxinfo(args, servers, _work):
    """glxinfo -B exits 0 on the server without GLX and names the back end's renderer: the
    one our glewinfo reports on the same EGL platform, a context glremote did not make."""
    needs("glxinfo")
    direct = run(["glxinfo", "-B"], servers.without_glx.display)
    check("OpenGL renderer string" not in direct.stdout,
          "glxinfo -B worked on the server without GLX: the test's premise is wrong")
    result = run([args.launcher, "--stats", "--", "glxinfo", "-B"], servers.without_glx.display)
    check(result.returncode == 0, f"glremote -- glxinfo -B: exit {result.returncode}\n{result.stderr}")
    check("direct rendering: Yes" in result.stdout, f"no direct rendering:\n{result.stdout}")
    platform = "device" if "back end EGL device" in result.stderr else "surfaceless"
    oracle = subprocess.run([args.glewinfo, "-platform", "egl", "-display", platform],
                            capture_output=True, text=True, timeout=60)
    match = re.search(r"^Running on a (.*) from (.*)$", oracle.stdout, re.MULTILINE)
    check(match, f"glewinfo -platform egl named no renderer:\n{oracle.stdout[:400]}{oracle.stderr}")
    renderer = re.search(r"^OpenGL renderer string: (.*)$", result.stdout, re.MULTILINE)
    check(renderer and renderer.group(1) == match.group(1),
          f"glxinfo's renderer {renderer and renderer.group(1)!r} is not EGL's {match.group(1)!r}")
    for profile in ("core profile version string", "version string"):
        check(re.search(rf"^OpenGL {profile}: \d\.\d", result.stdout, re.MULTILINE),
              f"no 'OpenGL {profile}' line:\n{result.stdout}")
    print(f"glxinfo -B under glremote: renderer {renderer.group(1)}")


def case_glxgears(args, servers, _work):
    """glxgears runs 3 s, delivers at least 10 frames by --stats, and ends on SIGTERM with
    the signal's own status, the stats printed on the way out."""
    needs("glxgears")
    process = subprocess.Popen([args.launcher, "--stats", "--", "glxgears"],
                               env=environment(servers.without_glx.display),
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    time.sleep(3)
    if process.poll() is not None:
        raise Failure(f"glxgears ended early:\n{process.communicate()[1]}")
    process.send_signal(signal.SIGTERM)
    try:
        _out, err = process.communicate(timeout=5)
    except subprocess.TimeoutExpired:
        process.kill()
        raise Failure("glxgears did not end within 5 s of SIGTERM")
    check(process.returncode == -signal.SIGTERM, f"glxgears ended with {process.returncode}, not SIGTERM")
    line = stats_line(err)
    frames = int(re.search(r"(\d+) frames delivered", line).group(1))
    check(frames >= 10, f"only {frames} frames delivered in 3 s: {line}")
    print(f"glxgears, 3 s under glremote: {line}")


def read_ppm(path):
    with open(path, "rb") as f:
        data = f.read()
    match = re.match(rb"P6\n(\d+) (\d+)\n255\n", data)
    check(match, f"{path} is not a binary PPM")
    width, height = int(match.group(1)), int(match.group(2))
    pixels = data[match.end():]
    check(len(pixels) == width * height * 3, f"{path}: {len(pixels)} bytes for {width}x{height}")
    return width, height, pixels


def compare(a, b):
    """(pixels that differ, the largest difference of one channel)."""
    different = [i for i in range(0, len(a), 3) if a[i:i + 3] != b[i:i + 3]]
    worst = max((abs(a[i + c] - b[i + c]) for i in different for c in range(3)), default=0)
    return len(different), worst


def scene_against_direct(args, work, mode, size, direct_display, glremote, remote_display, direct_mode=None):
    """glx_scene in `mode` directly on GLX (in `direct_mode`, by default the same) and under
    `glremote` (the launcher and its options) on `remote_display`; both images compared.
    Returns (pixels that differ, the worst channel difference, pixels, the direct image's
    colors, glremote's stderr)."""
    direct_ppm, remote_ppm = os.path.join(work, "direct.ppm"), os.path.join(work, "glremote.ppm")
    scene = ["--mode", mode, "--size", size]
    direct = run([args.scene, "--mode", direct_mode or mode, "--size", size, direct_ppm], direct_display,
                 reference=True)
    check(direct.returncode == 0, f"{mode}, direct: exit {direct.returncode}\n{direct.stderr}")
    remote = run(glremote + ["--", args.scene] + scene + [remote_ppm], remote_display)
    check(remote.returncode == 0, f"{mode}, under glremote: exit {remote.returncode}\n{remote.stderr}")
    w, h, reference = read_ppm(direct_ppm)
    seen = read_ppm(remote_ppm)
    check(seen[:2] == (w, h), f"{mode}: {seen[:2]} under glremote, {(w, h)} directly")
    colors = len({reference[i:i + 3] for i in range(0, len(reference), 3)})
    check(colors > 1000, f"{mode}: the direct image has only {colors} colors: not the scene")
    different, worst = compare(reference, seen[2])
    check(worst <= 1, f"{mode} {size}: {different} of {w * h} pixels differ, by up to {worst} LSB")
    return different, worst, w * h, colors, remote.stderr


# (mode, window size, the direct run's mode): glx_scene's drawing modes, each compared with the
# direct run of the same mode, but the pbuffer's: Mesa's software GLX fails its own pbuffers on
# Xvfb (an X_ShmPutImage BadMatch), so the pbuffer, drawn into the window with glDrawPixels,
# is held against the direct double-buffered window of the same scene.
SCENES = [("double", "256x192", "double"), ("double", "301x77", "double"), ("single", "256x192", "single"),
          ("front", "256x192", "front"), ("delete-bound", "256x192", "delete-bound"),
          ("delete-foreign", "256x192", "delete-foreign"),
          ("resize", "256x192", "resize"), ("two-windows", "160x120", "two-windows"),
          ("two-threads", "160x120", "two-threads"), ("pbuffer", "256x192", "double"),
          ("pixmap", "256x192", "pixmap")]


def scenes_against_direct(args, servers, work, options):
    """Every mode of SCENES under glremote with `options` on the server without GLX against
    the direct run on GLX; one line of figures each."""
    for mode, size, direct_mode in SCENES:
        different, worst, pixels, colors, stderr = scene_against_direct(
            args, work, mode, size, servers.with_glx.display, [args.launcher, "--stats"] + options,
            servers.without_glx.display, direct_mode)
        stats = stats_line(stderr)
        check(stderr.count("\n") == 1, f"{mode}, under glremote, messages:\n{stderr}")
        if mode in ("single", "front", "delete-foreign"):
            # Each of the 3 frames' glFlush shows one (or drops it for a newer one), besides
            # the final glXWaitGL's and the release's: not only those two.
            delivered, dropped, _ = stats_numbers(stats)
            check(delivered + dropped >= 4, f"{mode}: glFlush showed no frame ({stats})")
        print(f"{' '.join(options) or 'egl'}: {mode} {size}: {different} of {pixels} pixels differ, "
              f"by at most {worst} LSB ({colors} colors)")


def case_pixels(args, servers, work):
    """The test scene in every mode (double- and single-buffered, front-buffer drawing, the
    bound framebuffer object deleted before each frame, a resize sequence, two windows, two threads, a pbuffer, a pixmap): the windows' pixels under glremote on the
    server without GLX against the windows' pixels of the direct run on GLX, both read with
    XGetImage. Never more than 1 LSB apart: glremote renders into RGBA8 framebuffer objects,
    the direct run into the window's BGRA8 buffer, and llvmpipe rounds a rare blended pixel
    differently between the two (the direct program drawn through an RGBA8 framebuffer
    object gives glremote's pixels exactly)."""
    scenes_against_direct(args, servers, work, [])


def put_image_bytes(stats):
    return int(re.search(r"(\d+) of them with XPutImage", stats).group(1))


def case_no_shm(args, servers, work):
    """An X server without MIT-SHM (as across a network): frames go with XPutImage into a
    pixmap and one XCopyArea; the scenes' pixels equal the direct run's and glremote's record
    says every image byte went with XPutImage (and none on the server with MIT-SHM)."""
    plain = PrivateXvfb(work, screen=SCREEN, extra_args=("-extension", "GLX", "-extension", "MIT-SHM"))
    try:
        for mode in ("double", "front", "resize", "two-windows"):
            size = "160x120" if mode == "two-windows" else "256x192"
            different, worst, pixels, _colors, stderr = scene_against_direct(
                args, work, mode, size, servers.with_glx.display, [args.launcher, "--stats"], plain.display)
            stats = stats_line(stderr)
            total = stats_numbers(stats)[2]
            check(total > 0 and put_image_bytes(stats) == total, f"{mode} without MIT-SHM: {stats}")
            print(f"{mode} without MIT-SHM: {different} of {pixels} pixels differ, by at most {worst} LSB; "
                  f"{total} image bytes, all with XPutImage")
    finally:
        plain.stop()
    _d, _w, _p, _c, stderr = scene_against_direct(args, work, "double", "256x192", servers.with_glx.display,
                                                  [args.launcher, "--stats"], servers.without_glx.display)
    check(put_image_bytes(stats_line(stderr)) == 0, f"with MIT-SHM, still XPutImage: {stats_line(stderr)}")
    print("with MIT-SHM: no image byte with XPutImage")


def case_tigervnc(args, servers, work):
    """The scene on TigerVNC's Xvnc started without GLX (its VNC side on a unix socket, no
    security, no TCP port): the pixels read with XGetImage on Xvnc's X side against the direct
    GLX run on Xvfb."""
    try:
        vnc = PrivateXvnc(work, extra_args=("-extension", "GLX"))
    except XvfbError as e:
        print(f"SKIP: {e}")
        sys.exit(SKIP)
    try:
        for mode in ("double", "front"):
            different, worst, pixels, _colors, _err = scene_against_direct(
                args, work, mode, "256x192", servers.with_glx.display, [args.launcher], vnc.display)
            print(f"{mode} on Xvnc without GLX: {different} of {pixels} pixels differ, by at most {worst} LSB")
    finally:
        vnc.stop()


def case_glx_backend(args, servers, work):
    """The glx back end (the thesis's render server): GL on the Xvfb with GLX, frames on the
    one without. glxinfo -B names the render display's renderer (glxinfo run there directly
    is the oracle), and the scene's pixels equal the direct run's."""
    needs("glxinfo")
    backend = ["--backend", "glx", "--render-display", servers.with_glx.display]
    direct_info = run(["glxinfo", "-B"], servers.with_glx.display, reference=True)
    remote_info = run([args.launcher, "--stats"] + backend + ["--", "glxinfo", "-B"], servers.without_glx.display)
    check(remote_info.returncode == 0, f"glxinfo -B on the glx back end: exit {remote_info.returncode}\n"
                                       f"{remote_info.stderr}")
    renderer = re.compile(r"^OpenGL renderer string: (.*)$", re.MULTILINE)
    want, got = renderer.search(direct_info.stdout), renderer.search(remote_info.stdout)
    check(want and got and want.group(1) == got.group(1), f"renderer {got and got.group(1)!r}, "
                                                          f"not the render display's {want and want.group(1)!r}")
    check("back end GLX on " + servers.with_glx.display in remote_info.stderr, f"not GLX: {remote_info.stderr}")
    for mode in ("double", "single", "two-threads"):
        different, worst, pixels, _colors, _err = scene_against_direct(
            args, work, mode, "256x192", servers.with_glx.display, [args.launcher] + backend,
            servers.without_glx.display)
        print(f"{mode} on the glx back end: {different} of {pixels} pixels differ, by at most {worst} LSB")


def case_osmesa_backend(args, servers, work):
    """The OSMesa back end: glxinfo -B names the renderer our glewinfo finds on OSMesa (a
    context glremote did not make) and glremote's record says OSMesa ran; every scene's pixels
    equal the direct run's; a program that loads libGL with dlopen draws its frames, and one
    traced by spyglass traces as it does directly (their GL calls reach OSMesa through
    libglremote_gl.so, not libglvnd); 30 threads with a context each run."""
    needs("glxinfo")
    backend = ["--backend", "osmesa"]
    info = run([args.launcher, "--stats"] + backend + ["--", "glxinfo", "-B"], servers.without_glx.display)
    check(info.returncode == 0, f"glxinfo -B on OSMesa: exit {info.returncode}\n{info.stderr}")
    check("back end OSMesa;" in info.stderr, f"not OSMesa: {info.stderr}")
    oracle = subprocess.run([args.glewinfo, "-platform", "osmesa"], capture_output=True, text=True, timeout=60)
    want = re.search(r"^Running on a (.*) from (.*)$", oracle.stdout, re.MULTILINE)
    got = re.search(r"^OpenGL renderer string: (.*)$", info.stdout, re.MULTILINE)
    check(want and got and want.group(1) == got.group(1),
          f"renderer {got and got.group(1)!r}, not OSMesa's {want and want.group(1)!r}")
    for profile in ("core profile version string", "version string"):
        check(re.search(rf"^OpenGL {profile}: \d\.\d", info.stdout, re.MULTILINE),
              f"no 'OpenGL {profile}' line:\n{info.stdout}")
    print(f"glxinfo -B on OSMesa: renderer {got.group(1)}")
    scenes_against_direct(args, servers, work, backend)
    dlopen = run([args.launcher, "--stats"] + backend + ["--", os.path.join(args.spy_programs, "spy_dlopen_gl"), "glx"],
                 servers.without_glx.display)
    check(dlopen.returncode == 0, f"spy_dlopen_gl glx on OSMesa: exit {dlopen.returncode}\n{dlopen.stderr}")
    delivered, dropped, _ = stats_numbers(stats_line(dlopen.stderr))
    check(delivered + dropped >= 3, f"spy_dlopen_gl glx on OSMesa: {delivered} frames shown, {dropped} dropped")
    print(f"spy_dlopen_gl glx on OSMesa: {delivered} frames shown")
    traces_against_direct(args, servers, work, backend, [["spy_glx_frames", "3"]])
    threads = run([args.launcher] + backend + ["--", args.lifetime, "--threads", "30"], servers.without_glx.display,
                  timeout=60)
    check(threads.returncode == 0 and "threads 30 ok" in threads.stdout,
          f"30 threads on OSMesa: exit {threads.returncode}\n{threads.stdout}{threads.stderr}")
    print("30 threads with a window and context each on OSMesa: ok")


def case_errors(args, servers, _work):
    """GLXBadDrawable, GLXBadProfileARB, GLXBadFBConfig, BadMatch and BadValue reach the
    program's X error handler under glremote, with no GLX on the server, with the same codes
    as from Mesa's GLX directly; the program's own handler's record is compared."""
    direct = run([args.errors], servers.with_glx.display, reference=True)
    remote = run([args.launcher, "--", args.errors], servers.without_glx.display)
    check(direct.returncode == 0 and remote.returncode == 0,
          f"exit {direct.returncode} directly, {remote.returncode} under glremote:\n{direct.stderr}{remote.stderr}")

    def codes(output):  # the case and its error code (the minor opcode is printed, not compared)
        return [re.sub(r" request \d+", "", line) for line in output.splitlines()]

    check(codes(direct.stdout) == codes(remote.stdout),
          f"error codes differ:\ndirect:\n{direct.stdout}under glremote:\n{remote.stdout}")
    for needed in ("GLX+2", "GLX+13", "error 8 ", "error 2 "):
        check(needed in direct.stdout, f"the direct run raised no {needed.strip()}: the test's premise is wrong")
    print(remote.stdout, end="")


# What glx_errors --swap-control must print, from GLX_EXT_swap_control (BadValue for a negative
# interval, BadWindow for a drawable that is none, clamping to GLX_MAX_SWAP_INTERVAL_EXT),
# GLX_MESA_swap_control (0 for success) and GLX_SGI_swap_control (GLX_BAD_VALUE, 6, for 0);
# the interval glremote starts with is 0 (glremote/src/swap_control.cpp says why).
SWAP_CONTROL = """make current on the window: no error, returned 1
the swap interval at first (EXT): no error, returned 0
the largest swap interval is at least 2 (EXT): no error, returned 1
swap interval 2 (EXT): no error, returned 2
swap interval 2, as MESA reads it: no error, returned 2
swap interval -1 (EXT): error 2 returned 0
swap interval of a bogus drawable (EXT): error 3 returned 0
swap interval 3 (MESA): no error, returned 0
swap interval 3, as EXT reads it: no error, returned 3
swap interval 0 (SGI): no error, returned 6
swap interval 1 (SGI): no error, returned 0
swap interval 1, as MESA reads it: no error, returned 1
swap interval 0 (EXT): no error, returned 0
swap interval 100 is clamped to the largest (EXT): no error, returned 1""".splitlines()


def case_swap_control(args, servers, _work):
    """GLX_EXT, MESA and SGI_swap_control as their specifications say, and the emulated
    refresh: 13 swaps at interval N take at least 12 N refresh periods (60 Hz, or
    --refresh-rate), the first swap being due at once; not more than a second longer."""
    for interval, options, hz in ((0, [], 60), (1, [], 60), (2, [], 60), (1, ["--refresh-rate", "120"], 120)):
        result = run([args.launcher] + options + ["--", args.errors, "--swap-control", str(interval)],
                     servers.without_glx.display)
        check(result.returncode == 0, f"--swap-control {interval}: exit {result.returncode}\n{result.stderr}")
        lines = [re.sub(r" request \d+", "", line) for line in result.stdout.splitlines()]
        check(lines[:-1] == SWAP_CONTROL, "swap control:\n" + "\n".join(
            f"{'  ' if a == b else '! '}{a} (want: {b})" for a, b in zip(lines, SWAP_CONTROL)))
        seconds = float(re.match(r"13 swaps at interval \d+: ([\d.]+) s", lines[-1]).group(1))
        least = 12 * interval / hz
        check(least * 0.99 <= seconds <= least + 1.0 if interval else True,
              f"13 swaps at interval {interval}, {hz} Hz: {seconds:.3f} s, not {least:.3f} s or a little more")
        print(f"13 swaps at interval {interval}, {hz} Hz: {seconds:.3f} s (at least {least:.3f} s)")


def case_lifetime(args, servers, _work):
    """A program that exits with its window and context alive ends within 5 s; 300 windows
    opened and closed in turn leave at most one extra X connection (glremote's own, counted
    as sockets in /proc/PID/fd); 30 threads, each with its own window and context, run
    without a failure --runs times in a row (the stress target runs it 100 times); a program
    that destroys its context after its last swap ends cleanly 10 x --runs times."""
    display = servers.without_glx.display
    started = time.monotonic()
    alive = run([args.launcher, "--", args.lifetime, "--exit-alive"], display, timeout=5)
    check(alive.returncode == 0, f"--exit-alive: exit {alive.returncode}\n{alive.stderr}")
    print(f"exit with a window and a context alive: ended in {time.monotonic() - started:.2f} s")

    windows = run([args.launcher, "--", args.lifetime, "--windows", "300"], display, timeout=120)
    check(windows.returncode == 0, f"--windows 300: exit {windows.returncode}\n{windows.stderr}")
    before, after = (int(n) for n in re.search(r"sockets (\d+) (\d+)", windows.stdout).groups())
    check(after - before <= 1, f"300 windows left {after - before} extra sockets ({before} before, {after} after)")
    print(f"300 windows in turn: {before} socket before, {after} after")

    for attempt in range(args.runs):
        threads = run([args.launcher, "--", args.lifetime, "--threads", "30"], display, timeout=60)
        check(threads.returncode == 0 and "threads 30 ok" in threads.stdout,
              f"30 threads, run {attempt + 1}: exit {threads.returncode}\n{threads.stdout}{threads.stderr}")
    print(f"30 threads with a window and context each: {args.runs} runs in a row without a failure")

    # A context destroyed right after its last swap, while the frame thread may still read
    # that frame, traced (spyglass slows the program to the frame thread's pace): once in a
    # few hundred runs the read reached the destroyed context's driver state at exit.
    frames = [args.launcher, "--", args.spyglass, "--deterministic", "-o", os.devnull, "--",
              os.path.join(args.spy_programs, "spy_glx_frames"), "3"]
    for attempt in range(10 * args.runs):
        destroyed = run(frames, display, timeout=30)
        check(destroyed.returncode == 0,
              f"destroy after the last swap, run {attempt + 1}: exit {destroyed.returncode}\n{destroyed.stderr}")
    print(f"a context destroyed after its last swap: {10 * args.runs} runs in a row without a failure")


def stats_numbers(line):
    delivered, dropped = (int(n) for n in re.search(r"(\d+) frames delivered, (\d+) dropped", line).groups())
    image_bytes = int(re.search(r"(\d+) image bytes", line).group(1))
    return delivered, dropped, image_bytes


def run_for(command, display, seconds):
    """Runs `command` for `seconds`, then SIGTERM; its stderr."""
    process = subprocess.Popen(command, env=environment(display), stdout=subprocess.DEVNULL,
                               stderr=subprocess.PIPE, text=True)
    time.sleep(seconds)
    process.send_signal(signal.SIGTERM)
    try:
        return process.communicate(timeout=10)[1]
    except subprocess.TimeoutExpired:
        process.kill()
        raise Failure(f"{command} did not end within 10 s of SIGTERM")


def case_frames(args, servers, _work):
    """What goes to the X server: a static scene sends its first frame whole and nothing after
    (rows that did not change are not sent); --fps 10 shows at most 10 frames a second,
    dropping the rest; --no-spoil drops none."""
    display = servers.without_glx.display
    still = run([args.launcher, "--stats", "--", args.scene, "--mode", "static", "--frames", "10",
                 os.path.join(_work, "static.ppm")], display)
    check(still.returncode == 0, f"static scene: exit {still.returncode}\n{still.stderr}")
    delivered, dropped, image_bytes = stats_numbers(stats_line(still.stderr))
    check(delivered + dropped == 10, f"static scene: {delivered} shown and {dropped} dropped of 10 frames")
    check(image_bytes == 256 * 192 * 4, f"static scene: {image_bytes} image bytes, not one frame's {256 * 192 * 4}")
    print(f"static scene, 10 frames: {image_bytes} image bytes in all (the first frame), {delivered} frames shown")

    needs("glxgears")
    capped = stats_line(run_for([args.launcher, "--stats", "--fps", "10", "--", "glxgears"], display, 2))
    delivered, dropped, _ = stats_numbers(capped)
    check(delivered <= 2 * 10 + 3 and dropped > 0, f"--fps 10 for 2 s: {capped}")
    print(f"glxgears --fps 10 for 2 s: {delivered} frames shown, {dropped} dropped")
    unspoiled = stats_line(run_for([args.launcher, "--stats", "--no-spoil", "--", "glxgears"], display, 2))
    delivered, dropped, _ = stats_numbers(unspoiled)
    check(dropped == 0 and delivered > 10, f"--no-spoil for 2 s: {unspoiled}")
    print(f"glxgears --no-spoil for 2 s: {delivered} frames shown, none dropped")


def case_server_lost(args, _servers, work):
    """The display server goes away mid-run: one `glremote: error:` line and a non-zero exit
    within 10 s, never a hang (glremote's frame thread and its own connection included)."""
    needs("glxgears")
    server = PrivateXvfb(work, screen="640x480x24", extra_args=("-extension", "GLX"))
    process = subprocess.Popen([args.launcher, "--", "glxgears"], env=environment(server.display),
                               stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    time.sleep(1.5)
    server.stop()
    try:
        _out, err = process.communicate(timeout=10)
    except subprocess.TimeoutExpired:
        process.kill()
        raise Failure("glxgears under glremote did not end within 10 s of its X server going away")
    lines = err.splitlines()
    check(process.returncode != 0, "exit 0 after the X server went away")
    check(len(lines) == 1 and lines[0].startswith("glremote: error:"), f"not one error line:\n{err}")
    print(f"X server gone: exit {process.returncode}, {lines[0]}")


def traces_against_direct(args, servers, work, options, programs):
    """Each of `programs` (a spy program and its arguments) traced by `spyglass --deterministic`
    under glremote with `options` on the server without GLX, and directly on GLX: the same
    trace, line for line."""
    for program in programs:
        command = [os.path.join(args.spy_programs, program[0])] + program[1:]
        traces = []
        for display, prefix in ((servers.with_glx.display, []),
                                (servers.without_glx.display, [args.launcher] + options + ["--"])):
            trace = os.path.join(work, f"trace-{len(traces)}.txt")
            result = run(prefix + [args.spyglass, "--deterministic", "-o", trace, "--"] + command, display,
                         reference=not prefix)
            check(result.returncode == 0, f"{' '.join(prefix + command)}: exit {result.returncode}\n{result.stderr}")
            with open(trace) as f:
                traces.append(f.read().splitlines())
        check(len(traces[0]) > 10, f"{program[0]}: the direct trace has {len(traces[0])} lines only")
        differing = [(a, b) for a, b in zip(traces[0], traces[1]) if a != b]
        check(traces[0] == traces[1], f"{program[0]}: traces differ ({len(traces[0])} and {len(traces[1])} lines), "
                                      f"first: {differing[:2]}")
        print(f"{' '.join(options) or 'egl'}: the {len(traces[0])}-line trace of {program[0]} under glremote "
              f"equals the direct one")


def case_spyglass(args, servers, work):
    """Composes with spyglass: `glremote -- spyglass --deterministic -- PROGRAM` on the server
    without GLX traces what `spyglass --deterministic -- PROGRAM` traces directly on GLX, line
    for line (none of glremote's own GL calls, its frame thread's included), for a program
    linked against libGL and for one that loads GL with dlopen and dlsym on the handle."""
    traces_against_direct(args, servers, work, [], [["spy_glx_frames", "3"], ["spy_dlopen_gl", "glx"]])


def case_dlopen(args, servers, _work):
    """A program that loads libGL with dlopen (RTLD_LOCAL) and takes every GLX function from
    dlsym on the handle draws its frames under glremote on the server without GLX."""
    result = run([args.launcher, "--stats", "--", os.path.join(args.spy_programs, "spy_dlopen_gl"), "glx"],
                 servers.without_glx.display)
    check(result.returncode == 0, f"spy_dlopen_gl glx under glremote: exit {result.returncode}\n{result.stderr}")
    delivered, dropped, _ = stats_numbers(stats_line(result.stderr))
    check(delivered + dropped >= 3, f"spy_dlopen_gl glx: {delivered} frames shown, {dropped} dropped, not 3")
    print(f"spy_dlopen_gl glx under glremote: exit 0, {delivered} frames shown")


def glx_commands(glx_xml):
    root = ET.parse(glx_xml).getroot()
    return sorted(c.find("proto/name").text for c in root.find("commands").findall("command"))


def glx_extension_commands(glx_xml):
    root = ET.parse(glx_xml).getroot()
    return {e.get("name"): [c.get("name") for c in e.iter("command")]
            for e in root.iter("extension")}


def gl_commands(gl_xml):
    """The commands of gl.xml's desktop GL: its versions' and its extensions'."""
    root = ET.parse(gl_xml).getroot()
    units = [f for f in root.iter("feature") if f.get("api") == "gl"]
    units += [e for e in root.iter("extension") if "gl" in e.get("supported", "").split("|")]
    return {c.get("name") for unit in units for r in unit.findall("require") if r.get("api") in (None, "gl")
            for c in r.findall("command")}


def exported_functions(library):
    needs("nm")
    listing = subprocess.run(["nm", "-D", "--defined-only", library], capture_output=True, text=True, check=True)
    return {fields[2] for fields in (line.split() for line in listing.stdout.splitlines())
            if len(fields) == 3 and fields[1] == "T"}


def case_entries(args, _servers, _work):
    """Every GLX command of glx.xml is an exported entry of libglremote.so, and every GL
    command of gl.xml one of libglremote_gl.so; every
    extension glXQueryExtensionsString names has all its commands implemented (not NULL
    from glXGetProcAddress), and the core GLX 1.4 commands glxinfo and glxgears use are."""
    lib = ctypes.CDLL(args.lib)
    commands = glx_commands(args.glx_xml)
    missing = [name for name in commands if not hasattr(lib, name)
               and name not in ("glXAssociateDMPbufferSGIX", "glXCreateGLXVideoSourceSGIX")]
    check(not missing, f"{len(missing)} GLX commands have no entry: {missing[:8]}")
    lib.glXQueryExtensionsString.restype = ctypes.c_char_p
    lib.glXQueryExtensionsString.argtypes = [ctypes.c_void_p, ctypes.c_int]
    advertised = lib.glXQueryExtensionsString(None, 0).decode().split()
    lib.glXGetProcAddressARB.restype = ctypes.c_void_p
    lib.glXGetProcAddressARB.argtypes = [ctypes.c_char_p]

    def implemented(name):
        return lib.glXGetProcAddressARB(name.encode()) is not None

    extensions = glx_extension_commands(args.glx_xml)
    for extension in advertised:
        check(extension in extensions, f"advertised {extension} is not in glx.xml")
        lacking = [c for c in extensions[extension] if not implemented(c)]
        check(not lacking, f"{extension} is advertised but {lacking} are not implemented")
    used = ["glXChooseVisual", "glXCreateContext", "glXMakeCurrent", "glXSwapBuffers", "glXChooseFBConfig",
            "glXGetFBConfigAttrib", "glXGetVisualFromFBConfig", "glXCreateNewContext", "glXQueryDrawable",
            "glXIsDirect", "glXDestroyContext", "glXGetConfig", "glXQueryExtensionsString"]
    check(all(implemented(c) for c in used), f"not implemented: {[c for c in used if not implemented(c)]}")
    unimplemented = [c for c in commands if hasattr(lib, c) and not implemented(c)]
    check(implemented("glXGetProcAddressARB") and "glXCopyContext" in unimplemented,
          "glXGetProcAddress answers for commands glremote does not implement yet")
    print(f"{len(commands)} GLX commands exported; {len(commands) - len(unimplemented)} implemented; "
          f"advertised: {' '.join(advertised)}")
    # libglremote_gl.so (the OSMesa back end's GL entries): one for every GL command.
    gl = gl_commands(os.path.join(os.path.dirname(args.glx_xml), "gl.xml"))
    exported = exported_functions(os.path.join(os.path.dirname(args.lib), "libglremote_gl.so"))
    missing = sorted(gl - exported)
    check(len(gl) > 2000 and not missing, f"{len(missing)} of gl.xml's {len(gl)} GL commands have no entry in "
                                          f"libglremote_gl.so: {missing[:8]}")
    print(f"all {len(gl)} GL commands of gl.xml exported by libglremote_gl.so ({len(exported)} functions)")


def case_launcher_errors(args, servers, work):
    """Bad input: one `glremote: error:` line and a non-zero exit, never PROGRAM run."""
    lone_lib = os.path.join(work, "libglremote.so")  # without libglremote_gl.so beside it
    shutil.copy(args.lib, lone_lib)
    cases = [
        (["--backend", "osmesa", "--lib", lone_lib, "--", "true"], servers.without_glx.display, "--backend"),
        (["--backend", "vulkan", "--", "true"], servers.without_glx.display, "--backend"),
        (["--bogus", "--", "true"], servers.without_glx.display, "--bogus"),
        (["--render-display", ":1", "--", "true"], servers.without_glx.display, "--render-display"),
        (["--backend", "glx", "--", "true"], servers.without_glx.display, "--backend"),
        (["--backend", "glx", "--render-display", servers.without_glx.display, "--", "true"],
         servers.without_glx.display, "--render-display"),  # a display without GLX
        (["--fps", "fast", "--", "true"], servers.without_glx.display, "--fps"),
        (["--fps", "-3", "--", "true"], servers.without_glx.display, "--fps"),
        (["--refresh-rate", "0", "--", "true"], servers.without_glx.display, "--refresh-rate"),
        (["--"], servers.without_glx.display, "PROGRAM"),
        (["--", "true"], "", "DISPLAY"),
        (["--", "true"], ":-1", "DISPLAY"),  # a display number no server can have
        (["--", "/nonexistent/program"], servers.without_glx.display, "/nonexistent/program"),
    ]
    for options, display, where in cases:
        result = run([args.launcher, *options], display)
        lines = result.stderr.splitlines()
        check(result.returncode != 0, f"glremote {' '.join(options)}: exit 0")
        check(len(lines) == 1 and lines[0].startswith(f"glremote: error: {where}"),
              f"glremote {' '.join(options)}: not one error line about {where}:\n{result.stderr}")
    help_text = run([args.launcher, "--help"], servers.without_glx.display)
    check(help_text.returncode == 0 and "--backend" in help_text.stdout and "--stats" in help_text.stdout,
          "glremote --help does not show the options")
    # The library itself, preloaded by hand for OSMesa without libglremote_gl.so.
    env = environment(servers.without_glx.display)
    env.update(LD_PRELOAD=args.lib, GLREMOTE_BACKEND="osmesa")
    alone = subprocess.run(["glxinfo", "-B"], env=env, capture_output=True, text=True, timeout=60)
    check(alone.returncode != 0 and alone.stderr.startswith("glremote: error: back end osmesa: libglremote_gl.so")
          and alone.stderr.count("\n") == 1, f"OSMesa without libglremote_gl.so: exit {alone.returncode}\n{alone.stderr}")
    print(f"{len(cases) + 1} bad command lines, one error line each")


CASES = {"glxinfo": case_glxinfo, "glxgears": case_glxgears, "pixels": case_pixels, "errors": case_errors,
         "lifetime": case_lifetime, "frames": case_frames, "server_lost": case_server_lost,
         "tigervnc": case_tigervnc, "spyglass": case_spyglass, "dlopen": case_dlopen,
         "glx_backend": case_glx_backend, "osmesa_backend": case_osmesa_backend,
         "swap_control": case_swap_control, "no_shm": case_no_shm,
         "entries": case_entries, "launcher_errors": case_launcher_errors}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--launcher", required=True)
    parser.add_argument("--lib", required=True)
    parser.add_argument("--scene", required=True)
    parser.add_argument("--errors", required=True)
    parser.add_argument("--lifetime", required=True)
    parser.add_argument("--runs", type=int, default=3, help="lifetime: runs of the 30 threads")
    parser.add_argument("--spyglass", required=True, help="the spyglass launcher")
    parser.add_argument("--spy-programs", required=True, help="the folder of spyglass's test programs")
    parser.add_argument("--glewinfo", required=True)
    parser.add_argument("--glx-xml", required=True)
    parser.add_argument("case", choices=sorted(CASES))
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix=f"glremote-{args.case}-") as work:
        servers = Servers(work) if args.case != "entries" else None
        try:
            CASES[args.case](args, servers, work)
        except Failure as e:
            print(f"FAIL: {e}")
            return 1
        finally:
            if servers:
                servers.stop()
    return 0


if __name__ == "__main__":
    sys.exit(main())
