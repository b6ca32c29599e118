#!/usr/bin/env python3
"""Debian's own glewinfo and visualinfo (glew-utils) on our libGLEW, and our
glewinfo beside Debian's, on one GLX context of a private Xvfb.

1. Debian's glewinfo and visualinfo, loading our library as libGLEW.so.2.2
   (LD_LIBRARY_PATH), run to the end, with and without -experimental. Every
   section they print OK is, by the oracle, a version the context has or an
   extension it reports, with every entry point listed under it resolving.
   The oracle is context_probe, asking the context with no loader in the
   process (the same probe as the loader oracle). Stock GLEW's false OKs with
   -experimental are counted by the same oracle, and there must be some: they
   show the check can fail. visualinfo prints what it prints on stock GLEW.
2. Our glewinfo's output is GLEW's format line for line: the same header and
   section lines, in the same order, as Debian's glewinfo on stock GLEW. The
   differences allowed: a section stock GLEW prints OK that the oracle says
   is not (its false positives, with their entry points); sections of units
   GLEW 2.2 lacks (from glew/abi/glew-2.2.symbols); entry points listed under
   a unit by one side only (GLEW's lists are hand-written, ours the
   registry's). Each kind is counted. Entry-point lines both print are equal
   whole (padding and status), ours are in ASCII order, and ours prints at
   least 95 % of GLEW's.

glewinfo_dropin_test.py --libglew LIB --glewinfo OURS --probe PROBE --abi SYMBOLS
Exits 77 (skipped) when glew-utils is not installed.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "oracle"))
from xserver import PrivateXvfb  # noqa: E402

SECTION = re.compile(r"^(\w+):\s*(OK|MISSING) (?:\[(?:OK|MISSING)\] ?)?(?:\[(?:OK|MISSING)\])?$")
ENTRY = re.compile(r"^  (\w+):\s*(OK|MISSING)$")
VERSION = re.compile(r"^(GLX?)_VERSION_(\d+)_(\d+)(?:_\d+)?$")
HEADER_LINES = 8  # the banner, GLEW's version, display and visual, renderer, GL version


class Report:
    """A glewinfo output: its header lines, and its sections in order."""

    def __init__(self, text, what):
        lines = text.splitlines()
        self.header = lines[:HEADER_LINES]
        self.sections = {}  # name -> {"line", "ok", "entries": {name: "OK"|"MISSING"}}
        current = None
        for number, line in enumerate(lines[HEADER_LINES:], HEADER_LINES + 1):
            if not line or set(line) == {"-"}:
                continue
            section, entry = SECTION.match(line), ENTRY.match(line)
            if section:
                current = {"line": line, "ok": section.group(2) == "OK", "entries": {}}
                self.sections[section.group(1)] = current
            elif entry and current is not None:
                current["entries"][entry.group(1)] = line
            else:
                raise SystemExit(f"glewinfo_dropin_test: error: {what}:{number}: not glewinfo's format: {line!r}")


class Context:
    """What the context says, asked by context_probe with no loader in the process."""

    def __init__(self, probe, env):
        self.probe, self.env = probe, env
        info = self.ask("")
        self.versions = {"GL": info["gl_version"], "GLX": info["glx_version"]}
        self.extensions = info["extensions"]

    def ask(self, requests):
        out = subprocess.run([self.probe, "glx", "compat", "0", "0", "context"], input=requests,
                             capture_output=True, text=True, env=self.env, timeout=120, check=True).stdout
        info = {"extensions": set(), "resolves": {}}
        for words in (line.split() for line in out.splitlines()):
            if words and words[0].endswith("_version"):
                info[words[0]] = (int(words[1]), int(words[2]))
            elif words and words[0].endswith("_extension"):
                info["extensions"].add(words[1])
            elif words and words[0] in ("exported", "getter"):
                info["resolves"][words[1]] = info["resolves"].get(words[1], False) or words[2] == "1"
        return info

    def has(self, unit):
        version = VERSION.match(unit)
        if version:
            return (int(version.group(2)), int(version.group(3))) <= self.versions[version.group(1)]
        return unit in self.extensions

    def false_oks(self, report):
        """Sections printed OK that the context does not have, or whose entry points do not resolve."""
        had = [name for name, s in report.sections.items() if s["ok"] and self.has(name)]
        names = sorted({e for name in had for e in report.sections[name]["entries"]})
        # The getter is asked only for entry points of units the context has:
        # Mesa's getters hand a stub to any name.
        resolves = self.ask("".join(f"getter {n}\nexported {n}\n" for n in names))["resolves"]
        false = [name for name, s in report.sections.items() if s["ok"] and not self.has(name)]
        false += [name for name in had if not all(resolves[e] for e in report.sections[name]["entries"])]
        return sorted(false)

    def true_oks(self, report):
        return {name for name, s in report.sections.items() if s["ok"]} - set(self.false_oks(report))


def glew_units(abi_path):
    """GLEW 2.2's units, from its exported flags (__GLEW_x, __GLXEW_x)."""
    units = set()
    for line in open(abi_path, encoding="utf-8"):
        name = line.split()[0] if line.strip() and not line.startswith("#") else ""
        for prefix, unit in (("__GLEW_", "GL_"), ("__GLXEW_", "GLX_")):
            if name.startswith(prefix):
                units.add(unit + name[len(prefix):])
    return units


def run(command, env, what):
    result = subprocess.run(command, capture_output=True, text=True, env=env, timeout=300)
    if result.returncode != 0:
        raise SystemExit(f"glewinfo_dropin_test: error: {what} exited {result.returncode}: "
                         f"{result.stderr.strip()[:300]}")
    return result.stdout


def compare(ours, stock, context, glew_has):
    """Our glewinfo against Debian's on stock GLEW: the differences that are not allowed, and counts."""
    problems = [f"header line {i + 1}: ours {a!r}, GLEW's {b!r}"
                for i, (a, b) in enumerate(zip(ours.header, stock.header)) if a != b]
    common = [n for n in ours.sections if n in glew_has]
    counts = {"sections": len(stock.sections), "stock false positives": 0, "units GLEW lacks": 0,
              "entry points both print": 0, "entry points GLEW alone lists": 0,
              "entry points the registry alone lists": 0}
    counts["units GLEW lacks"] = len(ours.sections) - len(common)
    if common != list(stock.sections):
        missing = [n for n in stock.sections if n not in ours.sections]
        problems.append(f"sections differ in order or membership (GLEW's that ours lacks: {missing[:5]})")
    for name in (n for n in common if n in stock.sections):
        mine, theirs = ours.sections[name], stock.sections[name]
        if mine["line"] != theirs["line"]:
            if theirs["ok"] and not mine["ok"] and not context.has(name):
                counts["stock false positives"] += 1
                continue
            problems.append(f"{name}: ours {mine['line']!r}, GLEW's {theirs['line']!r}")
            continue
        if list(mine["entries"]) != sorted(mine["entries"]):
            problems.append(f"{name}: entry points not in ASCII order")
        for entry in set(mine["entries"]) | set(theirs["entries"]):
            if entry not in mine["entries"]:
                counts["entry points GLEW alone lists"] += 1
            elif entry not in theirs["entries"]:
                counts["entry points the registry alone lists"] += 1
            elif mine["entries"][entry] != theirs["entries"][entry]:  # the whole line: padding and status
                problems.append(f"{name}: ours {mine['entries'][entry]!r}, GLEW's {theirs['entries'][entry]!r}")
            else:
                counts["entry points both print"] += 1
    # The lists may differ, but only at the edges: ours prints nearly all of GLEW's.
    glew_entries = counts["entry points both print"] + counts["entry points GLEW alone lists"]
    if counts["entry points both print"] < 0.95 * glew_entries:
        problems.append(f"ours prints {counts['entry points both print']} of GLEW's {glew_entries} entry points")
    return problems, counts


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    for option in ("--libglew", "--glewinfo", "--probe", "--abi"):
        parser.add_argument(option, required=True)
    args = parser.parse_args()
    stock_glewinfo, stock_visualinfo = shutil.which("glewinfo"), shutil.which("visualinfo")
    if not stock_glewinfo or not stock_visualinfo:
        print("glewinfo_dropin_test: SKIPPED: Debian's glewinfo and visualinfo are not installed "
              "(apt-get install glew-utils)")
        return 77
    problems = []
    with tempfile.TemporaryDirectory(prefix="glew-dropin-") as tmp:
        dropin = os.path.join(tmp, "lib")
        os.mkdir(dropin)
        os.symlink(os.path.abspath(args.libglew), os.path.join(dropin, "libGLEW.so.2.2"))
        xvfb = PrivateXvfb(tmp)
        try:
            stock_env = dict(os.environ, DISPLAY=xvfb.display)
            stock_env.pop("LD_LIBRARY_PATH", None)
            ours_env = dict(stock_env, LD_LIBRARY_PATH=dropin)
            loaded = run(["ldd", stock_glewinfo], ours_env, "ldd glewinfo")
            if os.path.join(dropin, "libGLEW.so.2.2") not in loaded:
                problems.append(f"glewinfo does not load {dropin}/libGLEW.so.2.2:\n{loaded}")
            context = Context(args.probe, stock_env)

            # 1. Debian's binaries on our library.
            for flags in ([], ["-experimental"]):
                what = " ".join(["glewinfo"] + flags)
                on_ours = Report(run([stock_glewinfo] + flags, ours_env, what + " on ours"), what + " on ours")
                on_stock = Report(run([stock_glewinfo] + flags, stock_env, what), what)
                false_ours, false_stock = context.false_oks(on_ours), context.false_oks(on_stock)
                problems += [f"{what} on our library prints {n} OK; the context does not have it"
                             for n in false_ours]
                # And no false negative: what stock GLEW rightly prints OK, ours prints OK too.
                problems += [f"{what} on our library prints {n} MISSING; stock GLEW rightly prints it OK"
                             for n in sorted(context.true_oks(on_stock) - context.true_oks(on_ours))]
                print(f"glewinfo_dropin_test: {what}: {len(on_ours.sections)} sections; OK and false: "
                      f"{len(false_ours)} on our library, {len(false_stock)} on stock GLEW"
                      + (f" (for example {', '.join(false_stock[:4])})" if false_stock else ""))
                if flags and not false_stock:
                    problems.append("stock GLEW printed no false OK with -experimental: "
                                    "the oracle would not have caught one")
            visual_ours = run([stock_visualinfo], ours_env, "visualinfo on ours")
            visual_stock = run([stock_visualinfo], stock_env, "visualinfo")
            if visual_ours != visual_stock or not visual_ours.strip():
                problems.append("visualinfo on our library prints otherwise than on stock GLEW")
            print(f"glewinfo_dropin_test: visualinfo: {len(visual_ours.splitlines())} lines, "
                  "the same on both libraries")

            # 2. Our glewinfo in GLEW's format, on the visual stock glewinfo chose.
            stock = Report(run([stock_glewinfo], stock_env, "glewinfo"), "glewinfo")
            visual = re.search(r"visual (0x[0-9a-f]+)", stock.header[5]).group(1)
            ours = Report(run([args.glewinfo, "-visual", visual], stock_env, "our glewinfo"), "our glewinfo")
            found, counts = compare(ours, stock, context, glew_units(args.abi))
            problems += found
            print("glewinfo_dropin_test: our glewinfo against GLEW's: "
                  + ", ".join(f"{v} {k}" for k, v in counts.items()) + f", {len(found)} other differences")
        finally:
            xvfb.stop()
    for p in problems[:30]:
        print(f"glewinfo_dropin_test: error: {p}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
