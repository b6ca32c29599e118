#!/usr/bin/env python3
"""ns per glUniform1f call: native, under spyglass (excluded, stats, full trace, --ui), and apitrace.

The settings run in turn, --runs rounds of each (alternately, so a slower stretch of the
machine falls on all of them); the table shows the median ns/call and the cost over the
native run of the same platform. Below it, what --ui costs with no breakpoint set: ns per
call over the all-excluded setting, and the ratio to the text trace. Figures are printed,
never judged; the run fails only when a program fails.
"""
import argparse
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from xdisplay import x_display  # noqa: E402



def ns_per_call(cmd, env):
    out = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=600)
    m = re.search(r"ns_per_call=([0-9.]+)", out.stdout)
    if out.returncode != 0 or not m:
        raise RuntimeError(f"{' '.join(cmd)}: exit {out.returncode}: {out.stderr.strip()[-300:]}")
    return float(m.group(1))


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--program", required=True, help="spy_uniform_loop")
    p.add_argument("--launcher", required=True, help="spyglass")
    p.add_argument("--calls", type=int, default=1000000)
    p.add_argument("--runs", type=int, default=5)
    args = p.parse_args()

    apitrace = shutil.which("apitrace")
    rows, ui_costs = [], []
    with x_display() as env, tempfile.TemporaryDirectory() as tmp:
        trace = os.path.join(tmp, "trace.txt")
        settings = [
            ("native", []),
            ("spyglass, all excluded", [args.launcher, "--exclude", "*", "--"]),
            ("spyglass --stats", [args.launcher, "--stats", "--no-trace", "--no-errors",
                                  "--output", trace, "--"]),
            ("spyglass, text trace", [args.launcher, "--output", trace, "--"]),
            # The debugger's server runs, with no breakpoint, step or pause set.
            ("--ui, all excluded", [args.launcher, "--ui", "--exclude", "*", "--"]),
            ("--ui, text trace", [args.launcher, "--ui", "--output", trace, "--"]),
        ]
        if apitrace:
            settings.append(("apitrace trace", [apitrace, "trace", "--output",
                                                os.path.join(tmp, "a.trace")]))
        for platform in ("osmesa", "glx"):
            if platform == "glx" and "DISPLAY" not in env:
                continue
            chosen = [(name, prefix) for name, prefix in settings
                      # apitrace cannot trace OSMesa: its pointers bypass it.
                      if not (name.startswith("apitrace") and platform == "osmesa")]
            runs = {name: [] for name, _ in chosen}
            for _ in range(args.runs):
                for name, prefix in chosen:
                    runs[name].append(ns_per_call(prefix + [args.program, str(args.calls), platform], env))
            median = {name: statistics.median(values) for name, values in runs.items()}
            for name, _ in chosen:
                rows.append((platform, name, median[name], median[name] - median["native"]))
            ui_costs.append((platform, median["--ui, all excluded"] - median["spyglass, all excluded"],
                             median["--ui, text trace"] / median["spyglass, text trace"]))

    print(f"glUniform1f, ns per call (median of {args.runs} runs of {args.calls} calls)")
    print(f"{'platform':8} {'setting':24} {'ns/call':>9} {'over native':>12}")
    for platform, name, value, over in rows:
        print(f"{platform:8} {name:24} {value:9.1f} {over:12.1f}")
    for platform, over_excluded, over_trace in ui_costs:
        print(f"{platform}: --ui with nothing set costs {over_excluded:+.1f} ns per call over all excluded "
              f"(target: at most 5) and {over_trace:.3f} x the text trace (target: at most 1.05)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
