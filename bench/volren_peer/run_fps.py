#!/usr/bin/env python3
"""Frames per second of volren on the stent beside VTK, in the same run.

volren: 512^2 and 1024^2, each target, 1 and 2 slices per voxel, with and
without empty-space skipping. VTK (when this interpreter has vtk, python3-vtk9): its CPU
and GPU ray-cast mappers at the matching sample distances, 1 and 0.5 voxel,
through vtk_peer.py. Medians over an orbit, the first frame excluded. Prints
a CSV and a summary of volren's best against VTK's best as a ratio.
"""
import argparse
import csv
import io
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
MEDIAN = re.compile(r"median frame after the first: ([0-9.]+) ms")


def volren_median(args, size, target, spv, skip):
    cmd = [args.volren, "--input", args.stent, "--tf", "ct-bone", "--size", f"{size}x{size}",
           "--view", "0,20", "--frames", str(args.frames), "--stats", "--target", target, "--keep-target",
           "--slices-per-voxel", str(spv)]
    if not skip:
        cmd.append("--no-skip-empty")
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    m = MEDIAN.search(out)
    if not m:
        sys.exit(f"run_fps: error: volren: no median in its output:\n{out}")
    return float(m.group(1))


def vtk_rows(args):
    peer = os.path.join(HERE, "vtk_peer.py")
    r = subprocess.run([sys.executable, peer, "--input", args.stent, "--frames", str(args.frames),
                        "--sizes", ",".join(map(str, args.sizes)), "--sample-distances", "1.0,0.5"],
                       capture_output=True, text=True)
    if r.returncode != 0:
        print(f"run_fps: warning: vtk_peer: {r.stderr.strip().splitlines()[-1:]}; VTK skipped",
              file=sys.stderr)
        return []
    return list(csv.DictReader(io.StringIO(r.stdout)))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--volren", required=True, help="the volren executable")
    p.add_argument("--stent", required=True, help="stent.nrrd")
    p.add_argument("--frames", type=int, default=24, help="frames per orbit (default 24)")
    p.add_argument("--sizes", default="512,1024", help="square image sizes (default 512,1024)")
    p.add_argument("--no-vtk", action="store_true", help="time volren only")
    args = p.parse_args()
    args.sizes = [int(s) for s in args.sizes.split(",")]
    if not os.path.exists(args.stent):
        print(f"run_fps: skipped: {args.stent} not found")
        return 0

    rows = []
    total = len(args.sizes) * 3 * 2 * 2
    for size in args.sizes:
        for target in ("rgba8", "rgba16f", "rgba32f"):
            for spv in (1, 2):
                for skip in (True, False):
                    ms = volren_median(args, size, target, spv, skip)
                    rows.append({"peer": "volren", "mapper": f"slicing {target} skip={'on' if skip else 'off'}",
                                 "size": size, "sample_distance": 1 / spv, "median_ms": ms})
                    if sys.stderr.isatty():
                        print(f"\rvolren {len(rows)}/{total}", end="", file=sys.stderr, flush=True)
    if sys.stderr.isatty():
        print(file=sys.stderr)
    if not args.no_vtk:
        for r in vtk_rows(args):
            rows.append({"peer": r["peer"], "mapper": r["mapper"], "size": int(r["width"]),
                         "sample_distance": float(r["sample_distance"]), "median_ms": float(r["median_ms"])})

    w = csv.DictWriter(sys.stdout, fieldnames=["peer", "mapper", "size", "sample_distance", "median_ms"])
    w.writeheader()
    w.writerows(rows)
    print("\nsummary: median ms per frame, best of each peer at equal sample distance")
    for size in args.sizes:
        for d in (1.0, 0.5):
            ours = [r for r in rows if r["peer"] == "volren" and r["size"] == size and r["sample_distance"] == d]
            theirs = [r for r in rows if r["peer"] != "volren" and r["size"] == size and r["sample_distance"] == d]
            best = min(ours, key=lambda r: r["median_ms"])
            line = f"  {size}^2, {d:g} voxel: volren {best['median_ms']:.1f} ms ({best['mapper']})"
            if theirs:
                peer = min(theirs, key=lambda r: r["median_ms"])
                line += (f"; VTK {peer['mapper']} {peer['median_ms']:.1f} ms; "
                         f"volren/VTK = {best['median_ms'] / peer['median_ms']:.2f}")
            print(line)
    return 0


if __name__ == "__main__":
    sys.exit(main())
