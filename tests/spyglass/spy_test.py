#!/usr/bin/env python3
"""spyglass end-to-end tests: run a test program under the launcher, check the trace.

spy_test.py --launcher PATH --programs DIR --golden DIR --work DIR CASE
Each CASE is one ctest test; `--update` rewrites the golden trace of a golden case.
"""
import argparse
import collections
import difflib
import glob
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "oracle"))
import registry  # noqa: E402
import trace_record  # noqa: E402

LINE = re.compile(r"^(\[T\d+\] )?([A-Za-z_][A-Za-z0-9_]*\(.*\)( = .*)?;|Error: .*|// .*)$")


class Failure(Exception):
    pass


def check(condition, message):
    if not condition:
        raise Failure(message)


class Runner:
    def __init__(self, args):
        self.args = args
        self.work = os.path.join(args.work, args.case)
        shutil.rmtree(self.work, ignore_errors=True)
        os.makedirs(self.work)

    def program(self, name):
        return os.path.join(self.args.programs, "spy_" + name)

    def trace_path(self, name="trace.txt"):
        return os.path.join(self.work, name)

    def run(self, argv, options=(), traced=True, timeout=120, env=None):
        cmd = ([self.args.launcher, *options, "--"] if traced else []) + argv
        return subprocess.run(cmd, capture_output=True, text=True, timeout=timeout,
                              env=env or os.environ, cwd=self.work)

    def trace(self, argv, options=(), **kw):
        path = self.trace_path()
        result = self.run(argv, ["--output", path, *options], **kw)
        with open(path, encoding="utf-8", errors="replace") as f:
            return result, f.read()

    def trace_and_record(self, argv, options=(), **kw):
        """The trace, and the program's own record of its calls (spy_record.h)."""
        record = self.trace_path("record.txt")
        if os.path.exists(record):
            os.remove(record)
        result, text = self.trace(argv, options, env=dict(os.environ, SPY_RECORD=record), **kw)
        with open(record, encoding="utf-8") as f:
            return result, text, f.read()

    def enums(self):
        if not hasattr(self, "_enums"):
            self._enums = registry.read_enum_values(*self.args.registry)
        return self._enums


def check_against_record(r, record, text, what="the trace"):
    """Oracle 1: the calls in the trace are the calls the program says it made."""
    differences = trace_record.compare(record, text, r.enums())
    check(not differences, f"{what} differs from the program's own record:\n  " + "\n  ".join(differences))


# Strings a driver returns (vendor, renderer, version) differ from one Mesa to
# the next; --deterministic names them instead, so a golden file holds none.
DRIVER_STRINGS = re.compile(r'^.*\) = ".*$', re.M)


def golden_compare(r, name, text, must_hold):
    """The trace equals the golden file, and both pass must_hold(text), the
    check of what the trace must contain. --update prints the diff and writes
    the file, unless the new trace fails that check."""
    path = os.path.join(r.args.golden, name + ".trace")
    want = ""
    if os.path.exists(path):
        with open(path, encoding="utf-8") as f:
            want = f.read()
    diff = "".join(difflib.unified_diff(want.splitlines(True), text.splitlines(True),
                                        "golden/" + name, "traced", n=2))
    check(not DRIVER_STRINGS.search(text), f"a driver's string in the trace: {DRIVER_STRINGS.search(text)}")
    try:
        must_hold(text)
    except Failure as e:
        raise Failure(f"the new trace fails its check, so {path} is not written: {e}" if r.args.update else str(e))
    if r.args.update:
        print(diff or f"spy_test: {path} unchanged")
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
        print(f"spy_test: wrote {path}")
        return
    check(os.path.exists(path), f"no golden trace {path}; build the target update-golden-traces")
    try:
        must_hold(want)
    except Failure as e:
        raise Failure(f"{path} fails its check: {e}")
    if want != text:
        raise Failure(f"trace differs from {path}:\n{diff}")


# --- cases -------------------------------------------------------------------

def case_osmesa_golden(r):
    """Both call paths under OSMesa, byte-identical to the golden trace, whose
    calls are the ones the program recorded."""
    result, text, record = r.trace_and_record([r.program("osmesa_calls")], ["--deterministic"])
    check(result.returncode == 0, f"program failed: {result.stderr}")
    _, again = r.trace([r.program("osmesa_calls")], ["--deterministic"])
    check(text == again, "two --deterministic runs differ")
    golden_compare(r, "osmesa_calls", text, lambda t: check_against_record(r, record, t))


def case_osmesa_record(r):
    """Oracle 1 without --deterministic: every call osmesa_calls makes, once, in order."""
    result, text, record = r.trace_and_record([r.program("osmesa_calls")])
    check(result.returncode == 0, f"program failed: {result.stderr}")
    check_against_record(r, record, text)


def case_nested(r):
    """Calls made inside a traced call: the library's are left out (--nested shows
    them, marked); the program's own, from its debug callback, are traced."""
    result, text, record = r.trace_and_record([r.program("debug_callback")])
    check(result.returncode == 0, f"program failed: {result.stdout}{result.stderr}")
    check_against_record(r, record, text)
    check("// nested" not in text, "a nested call printed without --nested")
    lines = text.splitlines()
    i = lines.index("glEnable(0x0 /* invalid EnableCap */);")
    check(lines[i + 1].startswith("glGetString(GL_RENDERER) = ") and
          lines[i + 2] == "glIsEnabled(GL_DEBUG_OUTPUT) = GL_TRUE;" and
          lines[i + 3].startswith("Error: GL_INVALID_ENUM"),
          f"the callback's calls and then glEnable(0)'s error do not follow it: {lines[i:i + 4]}")
    result, text, record = r.trace_and_record([r.program("osmesa_calls")], ["--nested"])
    check(result.returncode == 0, f"program failed: {result.stderr}")
    check_against_record(r, record, text)
    lines = text.splitlines()
    i = lines.index("glFinish();")
    check(re.fullmatch(r"OSMesaGetCurrentContext\(\) = 0x[0-9a-f]+; // nested", lines[i + 1]),
          f"--nested: no nested OSMesaGetCurrentContext after glFinish: {lines[i:i + 3]}")
    # glFinish filtered out: what Mesa calls inside it is still not the program's.
    result, text = r.trace([r.program("osmesa_calls")], ["--filter", "OSMesa*"])
    check(result.returncode == 0, f"program failed: {result.stderr}")
    check("OSMesaGetCurrentContext" not in text, "--filter OSMesa*: Mesa's call inside glFinish traced")
    check(len(re.findall(r"^OSMesaGetProcAddress\(", text, re.M)) == 8, "--filter OSMesa*: getter calls lost")


def case_value_formats(r):
    """Zero values by group, bitmasks, invalid enums, strings, return values."""
    _, text = r.trace([r.program("osmesa_calls")])
    wanted = [
        "glBegin(GL_POINTS);",
        "glBlendFunc(GL_ZERO, GL_ONE_MINUS_SRC_ALPHA);",
        "glDrawBuffer(GL_NONE);",
        "glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE);",
        "glClearColor(0.5, 0.5, 0.5, 1);",
        "glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);",
        "glPushAttrib(GL_ALL_ATTRIB_BITS);",
        "glPushAttrib(GL_CURRENT_BIT | 0x800000);",
        "glEnable(0x0 /* invalid EnableCap */);",
        "glIsEnabled(GL_BLEND) = GL_TRUE;",
        "glCreateShader(GL_FRAGMENT_SHADER) = 1;",
        "glGetError() = GL_INVALID_ENUM;",
        "glGetError() = GL_NO_ERROR;",
    ]
    lines = text.splitlines()
    for w in wanted:
        check(w in lines, f"missing line: {w}")
    check(any(re.fullmatch(r'glGetString\(GL_VENDOR\) = "[^"]+";', l) for l in lines),
          "glGetString's return value is not a quoted string")
    check(any(re.fullmatch(r'glShaderSource\(1, 1, \["#version 110\\n.*"\.\.\.\], NULL\);', l)
              for l in lines), "the shader source is not a truncated string array")
    check(any(re.fullmatch(r"glGenBuffers\(1, 0x[0-9a-f]+\);", l) for l in lines),
          "a pointer argument is not hex")


def case_transparent_errors(r):
    """glEnable(0) is reported, and the program still sees GL_INVALID_ENUM itself."""
    plain = r.run([r.program("osmesa_calls")], traced=False)
    result, text = r.trace([r.program("osmesa_calls")])
    check(plain.returncode == 0 and result.returncode == 0, "a run failed")
    check(plain.stdout == result.stdout,
          f"output differs with spyglass:\n{plain.stdout}\n---\n{result.stdout}")
    check("glGetError after glEnable(0): 0x0500" in result.stdout, "program did not see its error")
    check(re.search(r"^Error: GL_INVALID_ENUM \[( 0x[0-9a-f]+\([^)]+\))+ \]$", text, re.M),
          "no Error: GL_INVALID_ENUM [ addresses ] line")
    errors = [l for l in text.splitlines() if l.startswith("Error: ")]
    check(len(errors) == 1, f"expected exactly one error line, got {errors}")


def case_symbolize(r):
    """--symbolize names the function of each return address."""
    _, text = r.trace([r.program("osmesa_calls")], ["--symbolize"])
    check(re.search(r"^Error: GL_INVALID_ENUM \[.* main\+0x[0-9a-f]+\(spy_osmesa_calls\)", text, re.M),
          "no main+offset in the symbolized stack")


def case_crash(r):
    """A program that segfaults after N calls: all N are in the trace; it still dies of SIGSEGV."""
    n = 2000
    result, text = r.trace([r.program("crash_after"), str(n)])
    check(result.returncode == -signal.SIGSEGV, f"exit {result.returncode}, expected SIGSEGV")
    calls = [l for l in text.splitlines() if l.startswith("glClearColor(")]
    check(len(calls) == n, f"{len(calls)} glClearColor lines of {n}")
    check(calls[-1] == f"glClearColor({(n - 1) / n:g}, 0, 0, 1);" or calls[-1].startswith("glClearColor(0.9995"),
          f"last call is {calls[-1]}")


def case_threads(r):
    """8 threads x 100000 calls: no torn or lost line."""
    threads, calls = 8, 100000
    result, text = r.trace([r.program("threads"), str(threads), str(calls)], ["--no-errors"],
                           timeout=600)
    check(result.returncode == 0, f"program failed: {result.stderr}")
    per_thread = collections.Counter()
    for line in text.splitlines():
        check(LINE.match(line), f"torn line: {line[:120]!r}")
        m = re.match(r"^(?:\[T(\d+)\] )?glClearColor\([0-9.e-]+, (\d+), 0, 1\);$", line)
        if m:
            per_thread[m.group(2)] += 1
    check(sorted(per_thread.values()) == [calls] * threads,
          f"glClearColor per thread: {dict(per_thread)}")
    # Oracle 1 on a smaller run: each thread's calls and arguments, in its order.
    result, text, record = r.trace_and_record([r.program("threads"), "4", "2000"])
    check(result.returncode == 0, f"program failed: {result.stderr}")
    check_against_record(r, record, text)


def case_fork(r):
    """Parent and child traces are both complete, and separate: each equals
    that process's own record."""
    result, parent, record = r.trace_and_record([r.program("forker")])
    check(result.returncode == 0, f"program failed: {result.stderr}")
    children = {}
    for path in glob.glob(r.trace_path() + ".*"):
        with open(path, encoding="utf-8") as f:
            children[int(path.rsplit(".", 1)[1])] = f.read()
    check(len(children) == 1, f"expected one child trace, found {sorted(children)}")
    differences = trace_record.compare_processes(record, parent, children, r.enums())
    check(not differences, "the traces differ from the processes' own records:\n  " + "\n  ".join(differences))


def case_exec(r):
    """Programs the traced program executes are traced too, unless --no-follow."""
    def traced_calls():
        text = ""
        for path in glob.glob(r.trace_path() + "*"):
            with open(path, encoding="utf-8") as f:
                text += f.read()
            os.remove(path)
        return [l for l in text.splitlines() if l.startswith("glBlendFunc(")]
    shell = ["/bin/sh", "-c", f"{r.program('osmesa_calls')} >/dev/null; echo done"]
    result, _ = r.trace(shell)
    check(result.returncode == 0 and result.stdout == "done\n", f"shell failed: {result.stderr}")
    check(len(traced_calls()) == 1, "the exec'd program was not traced")
    result, _ = r.trace(shell, ["--no-follow"])
    check(result.returncode == 0, "shell failed with --no-follow")
    check(traced_calls() == [], "--no-follow still traced the exec'd program")


def case_breakpoint(r):
    """Under gdb in batch mode, --break stops at the named call."""
    gdb = shutil.which("gdb")
    check(gdb, "gdb is not installed")
    result = subprocess.run(
        # An exact name: gdb hands arguments to a shell, which would expand a glob.
        [gdb, "-batch", "-nx", "-ex", "run", "-ex", "bt",
         "--args", r.args.launcher, "--break", "glBlendFunc", "--", r.program("osmesa_calls")],
        capture_output=True, text=True, timeout=120, cwd=r.work)
    out = result.stdout + result.stderr
    check("SIGTRAP" in out, f"gdb did not stop on SIGTRAP:\n{out[-2000:]}")
    check(re.search(r"#\d+ .*glBlendFunc", out), f"the stop is not in glBlendFunc:\n{out[-2000:]}")


def case_breakpoint_without_debugger(r):
    """Without a debugger, a breakpoint is a line in the trace and the program goes on."""
    result, text = r.trace([r.program("osmesa_calls")], ["--break", "glBlend*"])
    check(result.returncode == 0, "program did not run to the end")
    check("// breakpoint (--break, no debugger attached): glBlendFunc(GL_ZERO, GL_ONE_MINUS_SRC_ALPHA)"
          in text, "no breakpoint line")


def case_filter(r):
    """--filter and --exclude choose what is printed; the program is unaffected."""
    result, text = r.trace([r.program("osmesa_calls")], ["--filter", "glBlend*", "--filter", "glDraw*"])
    calls = [l.split("(")[0] for l in text.splitlines() if "(" in l and not l.startswith(("Error", "//"))]
    check(result.returncode == 0 and set(calls) == {"glBlendFunc", "glDrawBuffer"}, f"printed {set(calls)}")
    result, text = r.trace([r.program("osmesa_calls")], ["--exclude", "gl*", "--exclude", "OSMesa*"])
    check(result.returncode == 0 and not [l for l in text.splitlines() if "(" in l], "excluded calls printed")


def stats_rows(text):
    """{function: calls} of a --stats table."""
    return {m.group(1): int(m.group(2))
            for m in re.finditer(r"^// (\w+) +(\d+) +(?:[0-9.]+|<time>) +(?:[0-9.]+|<time>)$", text, re.M)}


def case_stats(r):
    """--stats prints calls per function at exit, and calls per frame; with
    --no-trace nothing else, not even frame markers."""
    _, text = r.trace([r.program("threads"), "2", "1000"], ["--stats", "--no-trace"])
    check(stats_rows(text).get("glClearColor") == 2000, f"no glClearColor row with 2000 calls:\n{text[-800:]}")
    check(not [l for l in text.splitlines() if not l.startswith("//")], "--no-trace printed calls")
    # osmesa_calls: one frame (OSMesa's frames end at glFinish); the program's record counts the calls.
    result, text, record = r.trace_and_record([r.program("osmesa_calls")], ["--stats", "--no-trace"])
    check(result.returncode == 0, f"program failed: {result.stderr}")
    calls = len(record.splitlines())
    check(sum(stats_rows(text).values()) == calls, f"the table counts {sum(stats_rows(text).values())} calls, "
                                                   f"the program made {calls}")
    check(re.search(rf"^// {calls} calls, 1 frames, {calls:.1f} calls per frame$", text, re.M),
          f"no '{calls} calls, 1 frames, {calls:.1f} calls per frame' line:\n{text[-300:]}")
    check("// frame" not in text, "--no-trace wrote frame markers")


def case_osmesa_frames(r):
    """OSMesa has no swap: a frame ends at the glFinish or glFlush after
    drawing (glClear, glDraw*, glBegin...), so --frames works there too."""
    _, text = r.trace([r.program("osmesa_calls")])
    lines = text.splitlines()
    check(lines.count("// frame 1 end") == 1 and lines[lines.index("// frame 1 end") - 1] == "glFinish();",
          "no frame marker after glFinish")
    # debug_callback calls glFinish without drawing anything: no frame.
    _, text = r.trace([r.program("debug_callback")])
    check("glFinish();" in text.splitlines() and "// frame" not in text, "a frame without drawing")
    # --frames 1 stops after osmesa_calls's glFinish: nothing after it is traced.
    _, text = r.trace([r.program("osmesa_calls")], ["--frames", "1"])
    check(text.splitlines()[-2:] == ["glFinish();", "// frame 1 end"], f"--frames 1: {text.splitlines()[-3:]}")


def case_glx(r):
    """A GLX program under Xvfb: its own record, one frame marker per glXSwapBuffers; --frames stops."""
    result, text, record = r.trace_and_record([r.program("glx_frames"), "4"])
    check(result.returncode == 0, f"program failed: {result.stderr}")
    check_against_record(r, record, text)
    check(len(re.findall(r"^glXSwapBuffers\(", text, re.M)) == 4, "glXSwapBuffers not traced 4 times")
    check(re.findall(r"^// frame (\d+) end$", text, re.M) == ["1", "2", "3", "4"], "frame markers")
    check(re.search(r'^glXGetProcAddressARB\("glGenBuffers"\) = 0x[0-9a-f]+;$', text, re.M), "getter")
    check(re.search(r"^glGenBuffers\(1, 0x[0-9a-f]+\);$", text, re.M), "call through the GLX pointer")
    _, text = r.trace([r.program("glx_frames"), "4"], ["--frames", "2"])
    check(len(re.findall(r"^glXSwapBuffers\(", text, re.M)) == 2, "--frames 2 did not stop the trace")
    check_dlopen_program(r, "glx")


def case_egl(r):
    """An EGL surfaceless program: its own record of GL and EGL calls, pointers from eglGetProcAddress too."""
    result, text, record = r.trace_and_record([r.program("egl_surfaceless")])
    check(result.returncode == 0, f"program failed: {result.stderr}")
    check_against_record(r, record, text)
    for pattern in (r"^eglInitialize\(", r"^eglMakeCurrent\(", r"^glClear\(GL_COLOR_BUFFER_BIT\);$",
                    r'^eglGetProcAddress\("glGenBuffers"\) = 0x', r"^glGenBuffers\(1, 0x",
                    r"^// frame 2 end$"):
        check(re.search(pattern, text, re.M), f"no line matching {pattern}")


def check_dlopen_program(r, platform):
    """dlopen_gl PLATFORM: every call it makes through dlsym'd pointers is traced, once, in order."""
    plain = r.run([r.program("dlopen_gl"), platform], traced=False)
    result, text, record = r.trace_and_record([r.program("dlopen_gl"), platform])
    check(plain.returncode == 0 and plain.stdout == "done\n", f"{platform}: fails untraced: {plain.stderr}")
    check(result.returncode == 0 and result.stdout == "done\n", f"{platform}: fails traced: {result.stderr}")
    check(len(record.splitlines()) >= 7, f"{platform}: the program recorded only {len(record.splitlines())} calls")
    check_against_record(r, record, text, f"the {platform} trace")


def case_dlopen(r):
    """Programs that load GL with dlopen and dlsym (RTLD_LOCAL, opened twice,
    closed twice), under OSMesa and EGL; GLX in the glx case."""
    for platform in ("osmesa", "egl"):
        check_dlopen_program(r, platform)


def case_eglinfo(r):
    """Mesa's eglinfo (mesa-utils), which nobody here wrote: every platform it asks
    for has its name, and no value is called invalid."""
    eglinfo = shutil.which("eglinfo")
    check(eglinfo, "eglinfo is not installed (apt-get install mesa-utils)")
    env = dict(os.environ, DISPLAY="")
    plain = r.run([eglinfo], traced=False, env=env)
    result, text = r.trace([eglinfo], env=env)
    # Some platforms (Wayland, X11) have no server here; eglinfo says so in its status.
    check(result.returncode == plain.returncode >= 0,
          f"eglinfo exit {result.returncode} traced, {plain.returncode} plain: {result.stderr[-300:]}")
    platforms = re.findall(r"^eglGetPlatformDisplay(?:EXT)?\(([^,]+),", text, re.M)
    check(len(platforms) >= 4, f"eglinfo asked for {platforms}")
    check(all(p.startswith("EGL_PLATFORM_") for p in platforms), f"unnamed platforms: {platforms}")
    invalid = [l for l in text.splitlines() if "/* invalid" in l]
    check(not invalid, f"values called invalid: {invalid[:5]}")


def case_robustness(r):
    """What a program may do that must not cost the trace a line: each case
    traced, and the trace compared with the program's own record."""
    n = 300
    expected = {  # mode: (exit status, stdout)
        "overflow": (-signal.SIGSEGV, ""),
        "overflow-own": (-signal.SIGSEGV, ""),
        # The handler runs once; sigaction then says SIG_DFL, and the second fault kills.
        "resethand": (-signal.SIGSEGV, "handled 1\nreset\n"),
        "closefds": (0, ""),
        "vfork": (0, ""),
        "execl": (0, ""), "execlp": (0, ""), "execle": (0, ""), "execv": (0, ""), "fexecve": (0, ""),
    }
    failures = []
    for mode, (status, stdout) in expected.items():
        result, text, record = r.trace_and_record([r.program("robustness"), mode, str(n)])
        if (result.returncode, result.stdout) != (status, stdout):
            failures.append(f"{mode}: exit {result.returncode}, stdout {result.stdout!r}; "
                            f"expected {status}, {stdout!r}")
            continue
        differences = trace_record.compare(record, text, r.enums())
        if differences:
            failures.append(f"{mode}: the trace differs from the program's record: {differences[0]}")
    check(not failures, "\n  " + "\n  ".join(failures))


def case_claims(r):
    """What the README says the tracer does, each checked once."""
    n = 50
    # A call that never returns still gets its line.
    result, text = r.trace([r.program("robustness"), "inside", str(n)])
    check(result.returncode == -signal.SIGSEGV, f"inside: exit {result.returncode}")
    check(re.search(r"^glGetIntegerv\(GL_VIEWPORT, 0x10\); // did not return: signal 11$", text, re.M),
          f"no 'did not return' line: {text.splitlines()[-2:]}")
    # The flush on each listed signal: every call before it is in the trace, and the signal still kills.
    for name in ("abrt", "bus", "fpe", "ill", "segv", "term", "int", "hup", "quit"):
        sig = getattr(signal, "SIG" + name.upper())
        result, text = r.trace([r.program("robustness"), "raise-" + name, str(n)])
        check(result.returncode == -sig, f"raise-{name}: exit {result.returncode}")
        check(len(re.findall(r"^glClearColor\(", text, re.M)) == n, f"raise-{name}: calls lost")
    # --break-on-error without a debugger: a breakpoint line, and the program goes on.
    result, text = r.trace([r.program("osmesa_calls")], ["--break-on-error"])
    check(result.returncode == 0, "--break-on-error: the program did not go on")
    check("// breakpoint (error, no debugger attached): glEnable(0x0 /* invalid EnableCap */)" in text,
          "--break-on-error: no breakpoint line")
    # A name outside the registry: said once, passed through.
    result, text = r.trace([r.program("robustness"), "untraced", "1"])
    check(result.returncode == 0, f"untraced: exit {result.returncode}")
    check(text.count("// spyglass: untraced: glNoSuchFunctionInAnyRegistry is not in the registry") == 1,
          "no untraced note")


def case_no_gl(r):
    """A program that uses no GL is unaffected, and its trace is empty."""
    plain = r.run([r.program("no_gl")], traced=False)
    result, text = r.trace([r.program("no_gl")])
    check((result.returncode, result.stdout) == (plain.returncode, plain.stdout), "output changed")
    check(text == "", f"trace not empty: {text[:200]!r}")


def case_launcher_errors(r):
    """Bad command lines end with one error line and a non-zero exit."""
    for argv, code, message in (
            ([], 2, "spyglass: error: PROGRAM: missing"),
            (["--frames", "x", "--", "true"], 2, "spyglass: error: --frames"),
            (["--", "/nonexistent/program"], 127, "spyglass: error: /nonexistent/program: No such file")):
        result = subprocess.run([r.args.launcher, *argv], capture_output=True, text=True, timeout=30)
        check(result.returncode == code, f"{argv}: exit {result.returncode}, expected {code}")
        check(result.stderr.startswith(message) and result.stderr.count("\n") == 1,
              f"{argv}: stderr {result.stderr!r}")


def clear_color_lines(text):
    """The glClearColor calls, without the [Tn] thread prefix."""
    calls = (re.sub(r"^\[T\d+\] ", "", l) for l in text.splitlines())
    return [l for l in calls if l.startswith("glClearColor(")]


def signalled_when_ready(r, name, options, argv, sig):
    """Runs argv under the launcher, sends `sig` once it prints "ready":
    (exit status, trace text)."""
    path = r.trace_path(name + ".txt")
    p = subprocess.Popen([r.args.launcher, *options, "--output", path, "--", *argv],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=r.work)
    try:
        check(p.stdout.readline() == "ready\n", "the program did not start")
        p.send_signal(sig)
        p.wait(timeout=30)
    finally:
        p.kill()
    with open(path, encoding="utf-8") as f:
        return p.returncode, f.read()


def case_killed(r):
    """SIGTERM or SIGINT while the program waits: the trace holds all its calls; it dies of the signal."""
    n = 3000
    for sig in (signal.SIGTERM, signal.SIGINT):
        status, text = signalled_when_ready(r, f"killed-{sig.name}", [], [r.program("signals"), "wait", str(n)], sig)
        check(status == -sig, f"{sig.name}: exit {status}")
        calls = clear_color_lines(text)
        check(len(calls) == n, f"{sig.name}: {len(calls)} glClearColor lines of {n}")


def case_killed_stats(r):
    """--stats ended by SIGTERM, SIGINT, SIGHUP or SIGQUIT still writes the table, once."""
    n = 3000
    for sig in (signal.SIGTERM, signal.SIGINT, signal.SIGHUP, signal.SIGQUIT):
        status, text = signalled_when_ready(r, f"stats-{sig.name}", ["--stats", "--no-trace"],
                                            [r.program("signals"), "wait", str(n)], sig)
        check(status == -sig, f"{sig.name}: exit {status}")
        check(text.count("// spyglass statistics") == 1, f"{sig.name}: {text.count('// spyglass statistics')} tables")
        check(stats_rows(text).get("glClearColor") == n, f"{sig.name}: no glClearColor row with {n} calls")


def case_own_handlers(r):
    """The program's own SIGSEGV (sigaction) and SIGTERM (signal) handlers still run, after the flush."""
    n = 2500
    result, text = r.trace([r.program("signals"), "own-segv", str(n)])
    check(result.returncode == 3 and result.stdout == "handled\n",
          f"own SIGSEGV handler: exit {result.returncode}, stdout {result.stdout!r}")
    check(len(clear_color_lines(text)) == n, f"{len(clear_color_lines(text))} lines of {n} before the fault")
    path = r.trace_path("keep-term.txt")
    p = subprocess.Popen([r.args.launcher, "--output", path, "--", r.program("signals"), "keep-term", str(n)],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=r.work)
    try:
        check(p.stdout.readline() == "ready\n", "the program did not start")
        p.send_signal(signal.SIGTERM)
        p.wait(timeout=30)
    finally:
        p.kill()
    check(p.returncode == 0, f"own SIGTERM handler: exit {p.returncode}")
    with open(path, encoding="utf-8") as f:
        calls = clear_color_lines(f.read())
    check(len(calls) == n + 1 and calls[-1] == "glClearColor(1, 1, 1, 1);", f"{len(calls)} lines, last {calls[-1:]}")


def case_cancelled_thread(r):
    """A GL thread cancelled mid-loop: no deadlock, no torn line, main's calls all traced."""
    for attempt in range(3):
        result, text = r.trace([r.program("cancel"), "500"], ["--no-errors"], timeout=60)
        check(result.returncode == 0 and result.stdout == "done\n", f"exit {result.returncode}: {result.stderr}")
        for line in text.splitlines():
            check(LINE.match(line), f"torn line: {line[:120]!r}")
        main_calls = [l for l in clear_color_lines(text) if ", 2, 0, 1);" in l]
        check(len(main_calls) == 500, f"attempt {attempt}: {len(main_calls)} of main's 500 calls")
        check(any(", 1, 0, 1);" in l for l in clear_color_lines(text)), "the thread's calls are traced")


def strict_json(path):
    """A --dump-state-at file, parsed as strict JSON: NaN and Infinity are refused."""
    def refuse(name):
        raise Failure(f"{path}: {name} is not JSON")
    with open(path, encoding="utf-8") as f:
        return json.load(f, parse_constant=refuse)


def state_table_names(path, table_prefix=""):
    """The state names of registry/gl_state.xml (of the tables whose name starts with
    table_prefix), read here with xml.etree."""
    return [node.get("name") for table in ET.parse(path).getroot().iter("table")
            if table.get("name").startswith(table_prefix) for node in table.iter("state")
            if node.get("plain", "yes") == "yes"]


def indexed_only_names(path):
    """The states of the table asked per index only (plain="no"), with their number of
    indices when the table gives it as a number."""
    return {node.get("name"): int(node.get("indexed")) if node.get("indexed").isdigit() else None
            for node in ET.parse(path).getroot().iter("state") if node.get("plain") == "no"}


def check_dump(r, dump, number, label):
    """The state before the program's second glViewport: what its earlier calls set."""
    call = dump["call"]
    check(call["number"] == number and call["command"] == "glViewport" and
          call["text"].startswith("glViewport(5, 6, 50, 60)"), f"{label}: the dump's call is {call}")
    state = dump["state"]
    check(list(state) == state_table_names(r.args.state_table),
          f"{label}: the dump's keys are not the state table's, in order")
    want = {"GL_VIEWPORT": [1, 2, 30, 40], "GL_BLEND": True, "GL_BLEND_SRC_RGB": "GL_SRC_ALPHA",
            "GL_BLEND_DST_RGB": "GL_ONE_MINUS_SRC_ALPHA", "GL_COLOR_CLEAR_VALUE": [0.25, 0.5, 0.75, 1.0],
            "GL_DEPTH_TEST": False, "GL_DEPTH_FUNC": "GL_LESS", "GL_PACK_ALIGNMENT": 4}
    for name, value in want.items():
        check(state[name] == value, f"{label}: {name} is {state[name]!r}, the program set {value!r}")
    viewports = dump["indexed"]["GL_VIEWPORT"]
    check(len(viewports) == min(state["GL_MAX_VIEWPORTS"], 32) and all(v == [1, 2, 30, 40] for v in viewports),
          f"{label}: the indexed viewports are {viewports}, glViewport set all {state['GL_MAX_VIEWPORTS']}")
    for name, indices in indexed_only_names(r.args.state_table).items():
        check(name not in state and name in dump["indexed"] and
              (indices is None or len(dump["indexed"][name]) == indices),
              f"{label}: {name}, asked per index only, is {state.get(name)!r} / {dump['indexed'].get(name)!r}")
    sizes = dump["indexed"]["GL_MAX_COMPUTE_WORK_GROUP_SIZE"]
    check(all(isinstance(v, int) and v >= 64 for v in sizes[:2]) and sizes[2] >= 64,
          f"{label}: the compute work group's largest size per axis is {sizes} (GL 4.3 asks at least 1024, 1024, 64)")
    masks = dump["indexed"]["GL_COLOR_WRITEMASK"]
    check(len(masks) == state["GL_MAX_DRAW_BUFFERS"] and all(m == [True] * 4 for m in masks),
          f"{label}: the draw buffers' colour masks are {masks}")
    check(dump["pending_errors"] == ["GL_INVALID_ENUM"],
          f"{label}: pending errors {dump['pending_errors']}, the program left GL_INVALID_ENUM")
    check("count_mismatches" not in dump,
          f"{label}: the driver wrote other counts than the table's: {dump.get('count_mismatches')}")
    errors = [name for name, value in state.items() if isinstance(value, dict)]
    errors += [f"{name}[{i}]" for name, values in dump["indexed"].items()
               for i, value in enumerate(values) if isinstance(value, dict)]
    # A compatibility context answers every state of the table. A core one refuses only
    # state of the compatibility profile's (the table's last), at least glIsEnabled's
    # GL_TEXTURE_2D: Mesa 22 still answers the others (GL_MATRIX_MODE, ...) in core.
    if label.endswith("core"):
        compat_only = state_table_names(r.args.state_table, "Compatibility profile only")
        check(errors and set(errors) <= set(compat_only), f"{label}: the context refused {errors}")
        check(state["GL_TEXTURE_2D"] == {"error": "GL_INVALID_ENUM"}, f"{label}: GL_TEXTURE_2D is {state['GL_TEXTURE_2D']}")
    else:
        check(errors == [], f"{label}: the context refused {errors}")
        check(state["GL_MATRIX_MODE"] == "GL_MODELVIEW", f"{label}: GL_MATRIX_MODE is {state['GL_MATRIX_MODE']}")
    return errors


def case_state_dump(r):
    """--dump-state-at N writes, before the program's call N (the Nth call of its own
    record), the state its context answers, as strict JSON: the values its earlier calls
    set, its pending error, an error beside a query the context refuses, and every state
    of the table with the count the driver writes. Nothing the program sees or the trace
    shows changes. --diff of the dumps before and after one glViewport names that key alone."""
    program = r.program("state_scene")
    for platform, profile in (("osmesa", "compat"), ("osmesa", "core"), ("egl", "compat"), ("egl", "core"),
                              ("glx", "compat"), ("glx", "core")):
        scene = [program, platform, profile]
        direct = r.run(scene, traced=False)
        check(direct.returncode == 0 and "first error: 0x0500" in direct.stdout, f"{platform} {profile}: {direct.stdout}")
        result, text, record = r.trace_and_record(scene, ["--deterministic"])
        check_against_record(r, record, text)
        names = [line.split()[2] for line in record.splitlines()]
        second = [i for i, name in enumerate(names, 1) if name == "glViewport"][1]
        paths, stderr_of = {}, {}
        for number, options in ((second, []), (second, ["--no-errors"]), (second + 1, [])):
            path = os.path.join(r.work, f"state-{platform}-{profile}-{number}{'-'.join(options)}.json")
            dumped, dumped_text = r.trace(scene, ["--deterministic", "--dump-state-at", str(number),
                                                               "--state-output", path, *options])
            check(dumped.returncode == 0, f"{platform} {profile}: exit {dumped.returncode}: {dumped.stderr}")
            check(dumped.stdout == direct.stdout, f"{platform} {profile} {options}: the program saw other results with "
                                                  f"the dump:\n{dumped.stdout}---\n{direct.stdout}")
            if not options:
                check(dumped_text == text, f"{platform} {profile}: the trace differs with --dump-state-at")
            paths[number, tuple(options)] = path
            stderr_of[number] = dumped.stderr
        errors = check_dump(r, strict_json(paths[second, ()]), second, f"{platform} {profile}")
        check_dump(r, strict_json(paths[second, ("--no-errors",)]), second, f"{platform} {profile}")
        diff = subprocess.run([r.args.launcher, "--diff", paths[second, ()], paths[second + 1, ()]],
                              capture_output=True, text=True, timeout=30)
        # glViewport sets every viewport (GL 4.6, 13.6.1): the indexed ones change with it.
        named = [line.split(":")[0] for line in diff.stdout.splitlines()]
        check(diff.returncode == 1 and named == ["indexed.GL_VIEWPORT", "state.GL_VIEWPORT"],
              f"{platform} {profile}: --diff across one glViewport: exit {diff.returncode}, named {named}")
        state_line = diff.stdout.splitlines()[1]
        before, after = (json.loads(side) for side in state_line.split(":", 1)[1].split(" -> "))
        check((before, after) == ([1, 2, 30, 40], [5, 6, 50, 60]), f"{platform} {profile}: --diff shows {diff.stdout!r}")
        same = subprocess.run([r.args.launcher, "--diff", paths[second, ()], paths[second, ("--no-errors",)]],
                              capture_output=True, text=True, timeout=30)
        check(same.returncode == 0 and same.stdout == "", f"{platform} {profile}: --diff of equal states: {same.stdout}")
        print(f"{platform} {profile}: the state before call {second} of {len(names)}: {len(dump_keys(paths[second, ()]))} "
              f"values, {len(errors)} refused by the context ({', '.join(errors) or 'none'}); "
              f"{re.search(r'asked in [0-9.]+ ms', stderr_of[second]).group(0)}")

    # A forked child numbers its own calls and writes FILE.<pid>: each file holds the call its
    # process's own record has at that place.
    forked = os.path.join(r.work, "forked.json")
    record_path = r.trace_path("fork-record.txt")
    result = r.run([r.program("forker")], ["--dump-state-at", "4", "--state-output", forked],
                   env=dict(os.environ, SPY_RECORD=record_path))
    check(result.returncode == 0, f"forker: exit {result.returncode}: {result.stderr}")
    calls_of = collections.defaultdict(list)
    with open(record_path, encoding="utf-8") as f:
        for line in f:
            calls_of[int(line.split()[0])].append(line.split()[2])
    files = {int(p.rsplit(".", 1)[1]): p for p in glob.glob(forked + ".*")}
    check(len(files) == 1 and os.path.exists(forked), f"forker: dumps {sorted(files)} besides {forked}")
    (child_pid, child_file), = files.items()
    parent_pid = next(pid for pid in calls_of if pid != child_pid)
    for pid, path in ((parent_pid, forked), (child_pid, child_file)):
        dump = strict_json(path)
        check(dump["call"]["number"] == 4 and dump["call"]["command"] == calls_of[pid][3],
              f"forker: {path} is before {dump['call']}, the record's 4th call of {pid} is {calls_of[pid][3]}")

    beyond = os.path.join(r.work, "never.json")
    late, _ = r.trace([program], ["--dump-state-at", "100000", "--state-output", beyond])
    check(late.returncode == 0 and "--dump-state-at 100000: the program made" in late.stderr,
          f"a call the program never makes: {late.stderr}")
    for argv, where in ((["--dump-state-at", "0", "--", program], "--dump-state-at"),
                        (["--diff", r.args.state_table, r.args.state_table], "--diff"),
                        (["--diff", paths[second, ()], paths[second, ()], program], "--diff")):
        bad = subprocess.run([r.args.launcher, *argv], capture_output=True, text=True, timeout=30)
        lines = bad.stderr.splitlines()
        check(bad.returncode == 2 and len(lines) == 1 and lines[0].startswith(f"spyglass: error: {where}"),
              f"spyglass {' '.join(argv)}: exit {bad.returncode}, {bad.stderr!r}")


def dump_keys(path):
    return strict_json(path)["state"]


CASES = {name[5:]: fn for name, fn in globals().items() if name.startswith("case_")}


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--launcher", required=True)
    p.add_argument("--programs", required=True)
    p.add_argument("--golden", required=True)
    p.add_argument("--work", required=True)
    p.add_argument("--registry", action="append", required=True,
                   help="a registry XML file whose enums name values (repeatable)")
    p.add_argument("--state-table", required=True, help="registry/gl_state.xml")
    p.add_argument("--update", action="store_true", help="rewrite golden traces")
    p.add_argument("case", choices=sorted(CASES))
    args = p.parse_args()
    try:
        CASES[args.case](Runner(args))
    except Failure as e:
        print(f"spy_test: {args.case}: FAILED: {e}")
        return 1
    except subprocess.TimeoutExpired as e:
        print(f"spy_test: {args.case}: FAILED: timed out: {e.cmd}")
        return 1
    print(f"spy_test: {args.case}: passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
