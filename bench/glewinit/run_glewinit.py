#!/usr/bin/env python3
"""Runs the glewinit benchmarks and prints one table, with ratios to stock GLEW.

Each loader runs in --processes fresh processes per platform: "cold" is the
median first glewInit of a process, "warm" the median of the per-process
medians of --repeats further calls. Timing figures are printed, never judged;
the run fails only if a benchmark fails or the loaders disagree on flags.
"""
import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from xdisplay import x_display  # noqa: E402

LOADERS = ("stock", "full", "subset")


def run(binary, platform, repeats, env):
    out = subprocess.run([binary, platform, str(repeats)], capture_output=True, text=True,
                         env=env, timeout=60)
    if out.returncode != 0:
        raise RuntimeError(f"{os.path.basename(binary)} {platform}: {out.stderr.strip()}")
    _name, _platform, cold, warm, flags = out.stdout.split()
    return float(cold), float(warm), flags


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--bin-dir", required=True)
    p.add_argument("--tables", required=True, help="the full loader's glew_tables.c (names)")
    p.add_argument("--processes", type=int, default=15)
    p.add_argument("--repeats", type=int, default=200)
    args = p.parse_args()

    with x_display() as env:
        rows = {}
        for platform in ("osmesa", "egl", "glx"):
            for loader in LOADERS:
                binary = os.path.join(args.bin_dir, loader)
                # Stock GLEW is a GLX build: it cannot run under OSMesa or EGL.
                if not os.path.exists(binary) or (loader == "stock" and platform != "glx"):
                    continue
                if platform == "glx" and "DISPLAY" not in env:
                    continue
                runs = [run(binary, platform, args.repeats, env) for _ in range(args.processes)]
                rows[(platform, loader)] = (statistics.median(r[0] for r in runs),
                                            statistics.median(r[1] for r in runs),
                                            {r[2] for r in runs})
        experimental = experimental_counts(args, env)

    print(f"glewInit, microseconds (median of {args.processes} processes; "
          f"warm: median of {args.repeats} calls)")
    print(f"{'platform':8} {'loader':7} {'cold us':>9} {'warm us':>9} {'cold/stock':>11} {'warm/stock':>11}")
    status = 0
    for (platform, loader), (cold, warm, flags) in rows.items():
        # Stock GLEW runs under GLX only: OSMesa and EGL are set against its GLX figures.
        stock = rows.get((platform, "stock")) or rows.get(("glx", "stock"))
        ratio = (f"{cold / stock[0]:11.2f} {warm / stock[1]:11.2f}" if stock
                 else f"{'-':>11} {'-':>11}")
        print(f"{platform:8} {loader:7} {cold:9.1f} {warm:9.1f} {ratio}")
        full = rows.get((platform, "full"))
        if loader == "stock" and full and flags != full[2]:
            print(f"run_glewinit: error: {platform}: stock and full loaders disagree on flags "
                  f"{flags} vs {full[2]}", file=sys.stderr)
            status = 1
    if ("glx", "stock") in rows:
        print("(osmesa and egl rows: against stock GLEW under GLX, the only platform its build runs on)")
    if experimental:
        print("\nglewExperimental: GL extensions marked supported that the driver does not report")
        for line in experimental:
            print("  " + line)
    return status


def experimental_counts(args, env):
    """Runs <loader>_experimental with and without glewExperimental on GLX."""
    if "DISPLAY" not in env:
        return []
    with open(args.tables, encoding="utf-8") as f:
        names = sorted(set(re.findall(r'"(GL_[A-Za-z0-9_]+)\\0"', f.read())))
    names = [n for n in names if not n.startswith("GL_VERSION_")]
    lines = []
    with tempfile.NamedTemporaryFile("w", suffix=".txt") as listing:
        listing.write("\n".join(names) + "\n")
        listing.flush()
        for loader in ("stock", "full"):
            binary = os.path.join(args.bin_dir, loader + "_experimental")
            if not os.path.exists(binary):
                continue
            for flag in ("0", "1"):
                out = subprocess.run([binary, "glx", flag, listing.name], capture_output=True,
                                     text=True, env=env, timeout=60)
                if out.returncode != 0:
                    raise RuntimeError(f"{binary}: {out.stderr.strip()}")
                lines.append(out.stdout.strip() + f" (of {len(names)} registry names)")
    return lines


if __name__ == "__main__":
    sys.exit(main())
