"""Compositing figures under mpirun, printed as Markdown tables, and plotted.

Usage: run_composite.py --mpirun MPIRUN --bench COMPOSITE_BENCH --volren VOLREN [--stent FILE]
                        [--plots DIR] [--quick]

1. The sparse/dense crossover: time of sparse over dense layers against the
   share of active pixels (N = 2 and 4, 1024^2), which sets
   sparse_crossover in volren/src/composite/layer.h.
2. Strategies against image size (256^2 to 2048^2, N = 4) and against N
   (2, 3, 4, 6, 8 at 1024^2), for layers with 10%, 50% and 100% of their
   pixels active and (against N) for the stent's real per-rank layers,
   dense and automatic, beside the direct-send model
   (2t + c)(N-1)/N, with t and c measured in the same run; the final gather
   at rank 0, which the model leaves out, apart: the time before it against
   the model; bytes sent per rank beside the active pixels they carry.
   With --plots: the seed thesis's figures 3.4 and 3.5 as PNGs (gnuplot).
3. Radix-k against the better of direct send and binary swap (N = 4, 6, 8,
   1024^2, median of 5 runs), for each k tried.
4. Pairwise MPI_Sendrecv bandwidth against message size, over shared
   memory and over TCP (figure 6.3).
5. The frame breakdown (Table 9.1) for the stent at 1024^2 (its real
   per-rank rectangles), N = 1, 2, 3, 4, 6, 8, for each strategy, sparse and dense.
Figures print; nothing passes or fails on time.
"""
import argparse
import json
import os
import shutil
import subprocess
import tempfile

MPI_FLAGS = ["--allow-run-as-root", "--oversubscribe"]
TRANSPORTS = {"shared memory": ["--mca", "btl", "self,vader"], "TCP": ["--mca", "btl", "self,tcp"]}
CORES = os.cpu_count() or 1


def mpirun(args, ranks, *cmd, mca=()):
    r = subprocess.run([args.mpirun, *MPI_FLAGS, *mca, "-np", str(ranks), *cmd], capture_output=True, text=True,
                       timeout=3600)
    if r.returncode != 0:
        raise SystemExit(f"run_composite: error: {' '.join(cmd[:2])}: {r.stderr.strip()[-400:]}")
    return r.stdout


def json_lines(text):
    return [json.loads(line) for line in text.splitlines() if line.startswith("{")]


def bench(args, ranks, subcommand="strategies", volren=(), **options):
    """composite_bench strategies (or volume, with volren's options) with --name value options
    (lists joined by commas)."""
    cmd = [args.bench, subcommand]
    for name, value in options.items():
        cmd += ["--" + name, ",".join(map(str, value)) if isinstance(value, (list, tuple)) else str(value)]
    if volren:
        cmd += ["--", *volren]
    return json_lines(mpirun(args, ranks, *cmd))


def label(r):
    return r["strategy"] + (str(r["radix"]) if r["radix"] else "")


def crossover(args):
    shares = (0.05, 0.3) if args.quick else (0.02, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7)
    size = 256 if args.quick else 1024
    print(f"\n### Sparse over dense layers, time ratio against the active share ({size}², below 1: sparse faster)\n")
    print("| N | pixels | strategy | " + " | ".join(f"{a:.0%}" for a in shares) + " |")
    print("|---:|---|---|" + "---:|" * len(shares))
    for n in (2,) if args.quick else (2, 4):
        rows = bench(args, n, sizes=size, active=shares, sparse=("off", "on"), reps=3, runs=1 if args.quick else 5)
        ms = {(label(r), r["pixels"], r["active"], r["sparse"]): r["ms"] for r in rows}
        for pixels in ("rgba32f", "rgba8"):
            for strategy in sorted({label(r) for r in rows}):
                cells = [ms[(strategy, pixels, a, "on")] / ms[(strategy, pixels, a, "off")] for a in shares]
                print(f"| {n} | {pixels} | {strategy} | " + " | ".join(f"{c:.2f}" for c in cells) + " |")


def strategy_table(title, rows):
    print(f"\n### {title}\n")
    print("| N | image | active | pixels | strategy | layers | ms | gather ms | ms before the gather | "
          "before the gather / model | ms / model | MB sent per rank | active pixels × bytes, MB | bytes / payload |")
    print("|---:|---:|---:|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for r in rows:
        payload = r["active_pixels_sent_per_rank"] * r["bytes_per_pixel"]
        # N ranks on fewer cores share them: the model's time stretches by N / cores.
        model = r["direct_model_ms"] * max(1.0, r["ranks"] / CORES)
        print(f"| {r['ranks']} | {r['size']}² | {r['active']:.0%} | {r['pixels']} | {label(r)} | {r['sparse']} | "
              f"{r['ms']:.2f} | {r['gather_ms']:.2f} | {r['ms_before_gather']:.2f} | "
              f"{r['ms_before_gather'] / model:.2f} | {r['ms'] / model:.2f} | "
              f"{r['bytes_per_rank'] / 1e6:.2f} | {payload / 1e6:.2f} | "
              f"{r['bytes_per_rank'] / payload if payload else float('nan'):.3f} |")


def plot(args, rows, x_key, x_label, name, title):
    """One panel per pixel type and active share: ms against x, each strategy beside the model."""
    if not args.plots:
        return
    if not shutil.which("gnuplot"):
        print(f"(plot {name} skipped: gnuplot is not installed)")
        return
    os.makedirs(args.plots, exist_ok=True)
    panels = sorted({(r["pixels"], r["active"]) for r in rows})
    with tempfile.TemporaryDirectory() as tmp:
        script = [f"set terminal pngcairo size {420 * len(panels)},420 font 'sans,9'",
                  f"set output '{os.path.join(args.plots, name)}'",
                  f"set multiplot layout 1,{len(panels)} title '{title}'",
                  f"set logscale y; set grid; set xlabel '{x_label}'; set ylabel 'ms'; set key top left font 'sans,8'"]
        if x_key == "size":
            script.append("set logscale x 2")
        for i, (pixels, active) in enumerate(panels):
            mine = [r for r in rows if r["pixels"] == pixels and r["active"] == active]
            series = {}
            for r in mine:
                series.setdefault(f"{label(r)} {r['sparse']}", []).append((r[x_key], r["ms"]))
            # As in the tables: N ranks on fewer cores stretch the model by N / cores.
            model = sorted({(r[x_key], r["direct_model_ms"] * max(1.0, r["ranks"] / CORES)) for r in mine})
            series["direct-send model"] = model
            plots = []
            for j, (title_, points) in enumerate(series.items()):
                path = os.path.join(tmp, f"{i}_{j}.dat")
                with open(path, "w") as f:
                    f.writelines(f"{x} {y}\n" for x, y in sorted(points))
                style = "lines lw 2 dt 2 lc 'black'" if title_ == "direct-send model" else "linespoints"
                plots.append(f"'{path}' using 1:2 with {style} title '{title_}'")
            script.append(f"set title '{pixels}, {active:.0%} active'")
            script.append("plot " + ", ".join(plots))
        script.append("unset multiplot")
        with open(os.path.join(tmp, "plot.gp"), "w") as f:
            f.write("\n".join(script) + "\n")
        subprocess.run(["gnuplot", os.path.join(tmp, "plot.gp")], check=True)
    print(f"\n(plotted {os.path.join(args.plots, name)})")


def strategies(args):
    sizes = (256, 512) if args.quick else (256, 512, 1024, 2048)
    active = (0.1, 1.0) if args.quick else (0.1, 0.5, 1.0)
    runs = 1 if args.quick else 3
    rows = bench(args, 4, sizes=sizes, active=active, sparse=("off", "auto"), reps=2 if args.quick else 3, runs=runs)
    strategy_table("Strategies against image size, N = 4", rows)
    plot(args, rows, "size", "image size (pixels a side)", "composite_size.png",
         "Compositing time against image size, N = 4 (figure 3.4)")
    rows = []
    for n in (2, 4) if args.quick else (2, 3, 4, 6, 8):
        rows += bench(args, n, sizes=256 if args.quick else 1024, active=active, sparse=("off", "auto"),
                      reps=2 if args.quick else 3, runs=runs)
    strategy_table(f"Strategies against N, {256 if args.quick else 1024}² (model × N / {CORES} cores where N > {CORES})",
                   rows)
    plot(args, rows, "ranks", "ranks N", "composite_ranks.png", "Compositing time against N, 1024² (figure 3.5)")
    stent_strategies(args)


def stent_strategies(args):
    """The strategies on the stent's real layers: each rank's brick rendered by volren once."""
    if not args.stent or not os.path.exists(args.stent):
        print(f"\n(strategies on the stent's layers skipped: no stent volume at {args.stent})")
        return
    size = 256 if args.quick else 1024
    rows = []
    for n in (2,) if args.quick else (2, 3, 4, 6, 8):
        rows += bench(args, n, "volume", volren=("--input", args.stent, "--tf", "ct-bone", "--size", f"{size}x{size}"),
                      sparse=("off", "auto"), reps=2 if args.quick else 3, runs=1 if args.quick else 3)
    strategy_table(f"Strategies against N, the stent's layers ({size}², ct-bone, the default view; "
                   f"active: the mean share of a rank's viewport)", rows)


def paired_ratio(runs, against):
    """The median over runs of run i's time over run i of `against`: the runs of all cases are
    interleaved, so a pair ran close together and the machine's drift cancels in the ratio."""
    ratios = sorted(a / b for a, b in zip(runs, against))
    return ratios[len(ratios) // 2]


def radix_k(args):
    print("\n### Radix-k against the better of direct send and binary swap (dense, 100% active, median of 5)\n")
    print("The better of the two is the one of the lower median; a ratio is the median over the 5 runs of "
          "radix-k's run over the better's run of the same round (the cases' runs interleaved).\n")
    print("| N | pixels | direct ms | bswap ms | radix-k k: ms (median of paired ratios to the better) |")
    print("|---:|---|---:|---:|---|")
    for n in (4,) if args.quick else (4, 6, 8):
        rows = bench(args, n, sizes=256 if args.quick else 1024, active=1.0, sparse="off", radix=(0, 2, 4),
                     reps=2 if args.quick else 20, runs=1 if args.quick else 5)
        for pixels in ("rgba32f", "rgba8"):
            mine = {label(r): r for r in rows if r["pixels"] == pixels}
            better = min(("direct", "bswap"), key=lambda k: mine[k]["ms"])
            cells = ", ".join(f"{k[6:] or '8 (default)'}: {r['ms']:.2f} "
                              f"({paired_ratio(r['runs_ms'], mine[better]['runs_ms']):.2f})"
                              for k, r in mine.items() if k.startswith("radixk"))
            print(f"| {n} | {pixels} | {mine['direct']['ms']:.2f} | {mine['bswap']['ms']:.2f} | {cells} |")


def point_to_point(args):
    print("\n### Pairwise MPI_Sendrecv, 2 ranks\n")
    results = {name: json_lines(mpirun(args, 2, args.bench, "p2p", "--max-bytes",
                                       str(1 << 16 if args.quick else 1 << 24), mca=mca))
               for name, mca in TRANSPORTS.items()}
    print("| message | " + " | ".join(f"{n} MB/s" for n in results) + " |")
    print("|---:|" + "---:|" * len(results))
    for i, row in enumerate(next(iter(results.values()))):
        print(f"| {row['bytes'] // 1024} KiB | " + " | ".join(f"{r[i]['MB_per_s']:.0f}" for r in results.values()) + " |")


COLUMNS = ("render_ms", "readback_ms", "sync_wait_ms", "transport_ms", "blend_ms", "collect_ms", "bytes_sent")


def frames(args):
    if not args.stent or not os.path.exists(args.stent):
        print(f"\n(frame breakdown skipped: no stent volume at {args.stent})")
        return
    size = "256x256" if args.quick else "1024x1024"
    print(f"\n### Frames: stent, ct-bone, {size}, mean over frames 1.. of the mean (max) over ranks\n")
    print("| N | strategy | layers | " + " | ".join(COLUMNS) + " |")
    print("|---:|---|---|" + "---:|" * len(COLUMNS))
    cases = [("direct", "auto")] if args.quick else [(s, f) for s in ("direct", "bswap", "radixk") for f in ("off", "on")]
    with tempfile.TemporaryDirectory() as tmp:
        for n in (1, 2) if args.quick else (1, 2, 3, 4, 6, 8):
            for strategy, sparse in cases[:1] if n == 1 else cases:
                out = os.path.join(tmp, f"stats{n}.json")
                mpirun(args, n, args.volren, "--input", args.stent, "--tf", "ct-bone", "--size", size, "--frames",
                       "3" if args.quick else "6", "--composite", strategy, "--composite-sparse", sparse,
                       "--stats-json", out)
                with open(out) as f:
                    later = json.load(f)["frames"][1:]
                cells = []
                for c in COLUMNS:
                    mean = sum(sum(fr[c]) / len(fr[c]) for fr in later) / len(later)
                    worst = sum(max(fr[c]) for fr in later) / len(later)
                    cells.append(f"{mean / 1e6:.2f} MB ({worst / 1e6:.2f})" if c == "bytes_sent"
                                 else f"{mean:.1f} ({worst:.1f})")
                print(f"| {n} | {strategy} | {sparse} | " + " | ".join(cells) + " |")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--mpirun", required=True)
    p.add_argument("--bench", required=True)
    p.add_argument("--volren", required=True)
    p.add_argument("--stent")
    p.add_argument("--plots", help="a folder for the PNG plots (gnuplot)")
    p.add_argument("--quick", action="store_true", help="small sizes, for the bench-smoke test")
    args = p.parse_args()
    crossover(args)
    strategies(args)
    radix_k(args)
    point_to_point(args)
    frames(args)


if __name__ == "__main__":
    main()
