#!/usr/bin/env python3
"""The loader against an oracle it did not produce.

For each cell (platform x context x glewExperimental) the registry is read
here (tests/oracle/registry.py, xml.etree only), the context is asked directly by
context_probe (version, profile, extensions, and for each command whether the
platform library exports it and what its getter answers), and libGLEW's flags
are read by name from the same process after glewInit. A unit's expected flag:
the context reports it (or its version is at least the unit's) and every
command it needs resolves, meaning exported, or non-NULL from the getter for a
command of a unit the context supports (Mesa's getters hand a stub to any
name, so a pointer alone proves nothing for an unreported extension).

loader_oracle_test.py --probe PATH --libglew PATH --gl-xml PATH --glx-xml PATH
                      --egl-xml PATH --glew-xml PATH [--cell PLATFORM/CONTEXT/EXPERIMENTAL ...]
CONTEXT: compat (the platform's default context), core33, core45. Without
--cell, all 18. A GLX cell runs on an Xvfb this test starts on a free display.
"""
import argparse
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "oracle"))
from registry import read_units  # noqa: E402
from xserver import PrivateXvfb  # noqa: E402

CONTEXTS = {"compat": ("compat", 0, 0), "core33": ("core", 3, 3), "core45": ("core", 4, 5)}
PLATFORMS = ("osmesa", "egl", "glx")
WINDOW_API = {"glx": "glx", "egl": "egl", "osmesa": None}


def parse_probe(text):
    info = {"extensions": {"gl": set(), "glx": set(), "egl": set()},
            "exported": {}, "getter": {}, "units": {}}
    for line in text.splitlines():
        words = line.split()
        if not words:
            continue
        key = words[0]
        if key.endswith("_version"):
            info[key] = (int(words[1]), int(words[2]))
        elif key == "gl_profile":
            info["profile"] = words[1]
        elif key.endswith("_extension"):
            info["extensions"][key[:-len("_extension")]].add(words[1])
        elif key in ("exported", "getter"):
            info[key][words[1]] = words[2] == "1"
        elif key == "unit":
            info["units"][words[1]] = tuple(w == "1" for w in words[2:5])
        elif key == "glew_init":
            info["glew_init"] = int(words[1])
    return info


class Cell:
    def __init__(self, args, platform, context, experimental, env):
        self.args, self.platform, self.context = args, platform, context
        self.experimental, self.env = experimental, env
        self.name = f"{platform}/{context}/{'experimental' if experimental else 'plain'}"

    def probe(self, mode, requests):
        profile, major, minor = CONTEXTS[self.context]
        cmd = [self.args.probe, self.platform, profile, str(major), str(minor), mode]
        if mode == "glew":
            cmd += [str(int(self.experimental)), self.args.libglew]
        result = subprocess.run(cmd, input=requests, capture_output=True, text=True,
                                env=self.env, timeout=120)
        if result.returncode != 0:
            raise RuntimeError(f"{self.name}: probe failed ({result.returncode}): {result.stderr.strip()}")
        return parse_probe(result.stdout)

    def run(self):
        """The differences between libGLEW and the oracle, and a summary."""
        # The context's version and profile decide what each unit needs, so ask them first.
        first = self.probe("context", "")
        version, profile = first["gl_version"], first["profile"]
        want_profile = CONTEXTS[self.context][0]
        differences = []
        if self.context != "compat" and profile != want_profile:
            differences.append(f"asked for a {want_profile} context, got {profile}")
        files = [self.args.gl_xml, self.args.glx_xml, self.args.egl_xml, self.args.glew_xml]
        units = dict(read_units(files, "gl", profile, version))
        apis = {"gl": version}
        window_api = WINDOW_API[self.platform]
        if window_api:
            apis[window_api] = first[f"{window_api}_version"]
            units.update(read_units(files, window_api, "compat", apis[window_api]))

        def on(unit):
            if unit.version is not None:
                return unit.version <= apis[unit.api]
            return unit.name in first["extensions"][unit.api]

        # The getter is asked only for commands of supported units: its answer
        # for any other name proves nothing, and asking could use up stubs.
        supported_commands = sorted({c for u in units.values() if on(u) for c in u.commands})
        all_commands = sorted({c for u in units.values() for c in u.commands})
        requests = "".join(f"getter {c}\n" for c in supported_commands)
        requests += "".join(f"exported {c}\n" for c in all_commands)
        context = self.probe("context", requests)
        glew = self.probe("glew", "".join(f"unit {name}\n" for name in sorted(units)))
        if glew.get("glew_init") != 0:
            differences.append(f"glewInit returned {glew.get('glew_init')}")

        def resolves(command):
            return context["exported"][command] or context["getter"].get(command, False)

        count_on = 0
        for name in sorted(units):
            unit = units[name]
            missing = [c for c in unit.commands if not resolves(c)]
            expected = on(unit) and not missing
            count_on += expected
            defined, flag, supported = glew["units"][name]
            if not defined:
                differences.append(f"{name}: libGLEW has no flag for it")
                continue
            why = ("reported" if on(unit) else "not reported") + (f", {missing[0]} does not resolve"
                                                                   if missing and on(unit) else "")
            if flag != expected:
                differences.append(f"{name}: flag {int(flag)}, oracle {int(expected)} ({why})")
            if supported != expected:
                differences.append(f"{name}: IsSupported {int(supported)}, oracle {int(expected)} ({why})")
        summary = (f"{self.name}: GL {version[0]}.{version[1]} {profile}"
                   + "".join(f", {a.upper()} {v[0]}.{v[1]}" for a, v in apis.items() if a != "gl")
                   + f"; {len(units)} units, {len(all_commands)} commands, {count_on} supported;"
                   f" {len(differences)} differences")
        return differences, summary


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    for option in ("--probe", "--libglew", "--gl-xml", "--glx-xml", "--egl-xml", "--glew-xml"):
        parser.add_argument(option, required=True)
    parser.add_argument("--cell", action="append", help="PLATFORM/CONTEXT/EXPERIMENTAL (0|1)")
    args = parser.parse_args()
    cells = [c.split("/") for c in args.cell] if args.cell else [
        (p, c, e) for p in PLATFORMS for c in CONTEXTS for e in ("0", "1")]

    failed = 0
    with tempfile.TemporaryDirectory(prefix="loader-oracle-") as tmp:
        xvfb = None
        try:
            for platform, context, experimental in cells:
                env = dict(os.environ)
                if platform == "glx":
                    xvfb = xvfb or PrivateXvfb(tmp)
                    env["DISPLAY"] = xvfb.display
                cell = Cell(args, platform, context, experimental == "1", env)
                differences, summary = cell.run()
                print(summary)
                for d in differences[:25]:
                    print("  " + d)
                if len(differences) > 25:
                    print(f"  ... and {len(differences) - 25} more")
                failed += bool(differences)
        finally:
            if xvfb:
                xvfb.stop()
    print(f"{len(cells) - failed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
