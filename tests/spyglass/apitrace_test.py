#!/usr/bin/env python3
"""Oracle 2: spyglass against apitrace, Debian's tracer (a peer, never a dependency).

apitrace_test.py --launcher SPYGLASS --programs DIR --work DIR

Each program runs once under spyglass and once under `apitrace trace`, with
the same arguments, on a private Xvfb; both traces are cut at the third
glXSwapBuffers and their sequences of function names must be equal.
`apitrace dump -v` is read: without -v it hides calls that spyglass rightly
shows (glxgears's four glXQueryExtensionsString). Where the two disagree,
apitrace is the one that is wrong, for two reasons the comparison allows for:
- apitrace writes calls of its own, marked "// fake" (a glViewport and a
  glScissor after each first glXMakeCurrent), which the program never made;
- apitrace adds the extensions it emulates (GL_AMD_debug_output,
  GL_ARB_debug_output, GL_EXT_debug_label, GL_EXT_debug_marker) to what the
  driver reports, so a program that lists extensions with glGetStringi makes
  more calls under apitrace than without it: a run of glGetStringi counts as one.
glxgears runs 3 s and is then stopped: by SIGTERM under spyglass, by SIGINT
under apitrace, which writes nothing when SIGTERM ends a program. A run that
has not swapped three times by then (a loaded machine) is run again for 6, 12
and then 24 s.
Then glretrace (apitrace's replayer, which loads libGL with dlopen, a program
nobody here wrote) replays a trace under spyglass: every GL call apitrace
recorded must be in spyglass's trace of the replay, in order.
"""
import argparse
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "oracle"))
from xserver import PrivateXvfb  # noqa: E402

SPYGLASS_CALL = re.compile(r"^(?:\[T\d+\] )?([A-Za-z_]\w*)\(.*;(?: // (.*))?$")
APITRACE_CALL = re.compile(r"^\d+ ([A-Za-z_]\w*)\(.*?(// fake)?$")


class Failure(Exception):
    pass


def spyglass_names(text):
    names = []
    for line in text.splitlines():
        m = SPYGLASS_CALL.match(line)
        if m and not (m.group(2) or "").startswith("nested"):
            names.append(m.group(1))
    return names


def apitrace_names(apitrace, trace):
    dump = subprocess.run([apitrace, "dump", "-v", "--color=never", trace], capture_output=True, text=True,
                          timeout=120)
    if dump.returncode != 0:
        raise Failure(f"apitrace dump failed: {dump.stderr.strip()}")
    return [m.group(1) for m in map(APITRACE_CALL.match, dump.stdout.splitlines()) if m and not m.group(2)]


def cut_at_third_swap(names):
    swaps = [i for i, n in enumerate(names) if n == "glXSwapBuffers"]
    return names[:swaps[2] + 1] if len(swaps) >= 3 else names


def runs_collapsed(names, name="glGetStringi"):
    return [n for i, n in enumerate(names) if n != name or i == 0 or names[i - 1] != name]


def descendants(pid):
    children = {}
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                with open(f"/proc/{entry}/stat") as f:
                    ppid = int(f.read().rsplit(")", 1)[1].split()[1])
                children.setdefault(ppid, []).append(int(entry))
            except (OSError, ValueError, IndexError):
                pass
    found, todo = [], [pid]
    while todo:
        for child in children.get(todo.pop(), []):
            found.append(child)
            todo.append(child)
    return found


def signal_all(pids, sig):
    for target in pids:
        try:
            os.kill(target, sig)
        except ProcessLookupError:
            pass


class Session:
    def __init__(self, args, env, work):
        self.args, self.env, self.work = args, env, work
        self.apitrace = shutil.which("apitrace")

    def run(self, argv, seconds=None, stop=signal.SIGTERM):
        """Runs argv to its end, or for `seconds` and then sends it `stop`."""
        with open(os.path.join(self.work, "stderr.txt"), "a") as stderr:
            p = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=stderr, env=self.env, cwd=self.work)
        tree = [p.pid]
        try:
            if seconds is None:
                p.wait(timeout=120)
            else:
                try:
                    p.wait(timeout=seconds)
                except subprocess.TimeoutExpired:
                    # `apitrace trace` is a launcher whose child, the program,
                    # runs in a process group of its own: signal them all.
                    tree = descendants(p.pid) + [p.pid]
                    signal_all(tree, stop)
                    p.wait(timeout=30)
        finally:
            for _ in range(100):  # nothing of it outlives the check
                if not any(os.path.exists(f"/proc/{pid}") for pid in tree[:-1]):
                    break
                time.sleep(0.1)
            signal_all(tree + descendants(p.pid), signal.SIGKILL)
            p.wait()
        return p.returncode

    def spyglass(self, name, argv, seconds=None):
        out = os.path.join(self.work, name + ".spyglass.txt")
        self.run([self.args.launcher, "--no-errors", "-o", out, "--", *argv], seconds)
        with open(out, encoding="utf-8", errors="replace") as f:
            return f.read()

    def apitrace_trace(self, name, argv, seconds=None):
        out = os.path.join(self.work, name + ".trace")
        if os.path.exists(out):
            os.remove(out)
        # apitrace writes nothing when SIGTERM ends the program (its handler
        # covers SIGINT and SIGHUP); spyglass keeps its trace on either.
        self.run([self.apitrace, "trace", "-o", out, *argv], seconds, stop=signal.SIGINT)
        if not os.path.exists(out):
            raise Failure(f"{name}: apitrace wrote no trace")
        return out

    def traced_names(self, trace, name, argv, seconds):
        """Function names of one traced run, cut at the third swap. A program
        stopped by a signal is given twice the time, up to three times, until
        it has swapped three times: on a loaded machine 3 s may not be enough
        to start it under a tracer."""
        names = trace(name, argv, seconds)
        while seconds is not None and names.count("glXSwapBuffers") < 3 and seconds < 24:
            seconds *= 2
            print(f"{name}: fewer than 3 swaps traced; again for {seconds} s")
            names = trace(name, argv, seconds)
        return runs_collapsed(cut_at_third_swap(names))

    def compare(self, name, argv, seconds=None):
        mine = self.traced_names(lambda *a: spyglass_names(self.spyglass(*a)), name, argv, seconds)
        theirs = self.traced_names(lambda *a: apitrace_names(self.apitrace, self.apitrace_trace(*a)),
                                   name, argv, seconds)
        if mine != theirs:
            i = next((k for k, (a, b) in enumerate(zip(mine, theirs)) if a != b), min(len(mine), len(theirs)))
            raise Failure(f"{name}: call {i + 1} differs: spyglass {mine[i:i + 4]}, apitrace {theirs[i:i + 4]} "
                          f"({len(mine)} and {len(theirs)} calls)")
        if not mine:
            raise Failure(f"{name}: both traces are empty")
        print(f"{name}: {len(mine)} calls, the same in both")

    def replay(self):
        """glretrace loads GL with dlopen; spyglass must see every call it replays."""
        recorded = self.apitrace_trace("replayed", [os.path.join(self.args.programs, "spy_glx_frames"), "3"])
        wanted = [n for n in apitrace_names(self.apitrace, recorded) if n.startswith("gl") and
                  not n.startswith("glX") and n != "glGetError"]
        replayed = spyglass_names(self.spyglass("glretrace", [shutil.which("glretrace"), recorded]))
        position = 0
        for want in wanted:
            try:
                position = replayed.index(want, position) + 1
            except ValueError:
                raise Failure(f"glretrace: the recorded {want} is not in spyglass's trace of the replay "
                              f"(looked from call {position + 1} of {len(replayed)})")
        swaps = (replayed.count("glXSwapBuffers"), apitrace_names(self.apitrace, recorded).count("glXSwapBuffers"))
        if swaps[0] != swaps[1]:
            raise Failure(f"glretrace: {swaps[0]} glXSwapBuffers traced, {swaps[1]} recorded")
        print(f"glretrace: all {len(wanted)} recorded GL calls traced in order, among {len(replayed)}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--launcher", required=True)
    parser.add_argument("--programs", required=True)
    parser.add_argument("--work", required=True)
    args = parser.parse_args()
    args.launcher, args.programs, args.work = map(os.path.abspath, (args.launcher, args.programs, args.work))
    missing = [t for t in ("apitrace", "glretrace", "glxgears", "glxinfo", "Xvfb") if not shutil.which(t)]
    if missing:
        print(f"apitrace_test: skipped: {', '.join(missing)} not installed (scripts/install-deps.sh)")
        return 77
    os.makedirs(args.work, exist_ok=True)
    programs = [("glx_frames", [os.path.join(args.programs, "spy_glx_frames"), "3"], None),
                ("dlopen_gl", [os.path.join(args.programs, "spy_dlopen_gl"), "glx"], None),
                ("glxinfo", [shutil.which("glxinfo"), "-B"], None),
                ("glxgears", [shutil.which("glxgears")], 3)]
    failed = 0
    with tempfile.TemporaryDirectory(prefix="apitrace-test-") as tmp:
        xvfb = PrivateXvfb(tmp)
        try:
            env = dict(os.environ, DISPLAY=xvfb.display)
            env.pop("SPYGLASS_OUTPUT", None)
            session = Session(args, env, args.work)
            checks = [lambda p=p: session.compare(*p) for p in programs] + [session.replay]
            for check in checks:
                try:
                    check()
                except Failure as e:
                    print(f"FAILED: {e}")
                    failed += 1
        finally:
            xvfb.stop()
    print(f"{len(programs) + 1 - failed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
