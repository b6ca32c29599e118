"""Compositing figures under mpirun, printed as Markdown tables.

Usage: run_composite.py --mpirun MPIRUN --bench COMPOSITE_BENCH --volren VOLREN [--stent FILE] [--quick]

1. Strategies against image size (256^2 to 2048^2, N = 4) and against N
   (1024^2), beside the direct-send model (2t + c)(N-1)/N (the seed thesis's
   figures 3.4 and 3.5). t and c are measured in the same run.
2. Pairwise MPI_Sendrecv bandwidth against message size, over shared
   memory and over TCP (figure 6.3).
3. The frame breakdown (Table 9.1) for the stent at 1024^2, N = 1, 2, 4.
Figures print; nothing passes or fails on time.
"""
import argparse
import json
import os
import subprocess
import tempfile

MPI_FLAGS = ["--allow-run-as-root", "--oversubscribe"]
TRANSPORTS = {"shared memory": ["--mca", "btl", "self,vader"], "TCP": ["--mca", "btl", "self,tcp"]}


def mpirun(args, ranks, *cmd, mca=()):
    r = subprocess.run([args.mpirun, *MPI_FLAGS, *mca, "-np", str(ranks), *cmd], capture_output=True, text=True,
                       timeout=1200)
    if r.returncode != 0:
        raise SystemExit(f"run_composite: error: {' '.join(cmd[:2])}: {r.stderr.strip()[-400:]}")
    return r.stdout


def json_lines(text):
    return [json.loads(line) for line in text.splitlines() if line.startswith("{")]


def strategy_table(title, rows):
    print(f"\n### {title}\n")
    print("| N | image | pixels | strategy | ms | MB sent per rank | direct-send model ms |")
    print("|---:|---:|---|---|---:|---:|---:|")
    for r in rows:
        print(f"| {r['ranks']} | {r['size']}² | {r['pixels']} | {r['strategy']} | {r['ms']:.2f} | "
              f"{r['bytes_per_rank'] / 1e6:.2f} | {r['direct_model_ms']:.2f} |")


def strategies(args):
    sizes = "256,512" if args.quick else "256,512,1024,2048"
    reps = "2" if args.quick else "5"
    rows = json_lines(mpirun(args, 4, args.bench, "strategies", "--sizes", sizes, "--reps", reps))
    strategy_table("Strategies against image size, N = 4", rows)
    rows = []
    for n in ((2, 4) if args.quick else (2, 3, 4, 6, 8)):
        rows += json_lines(mpirun(args, n, args.bench, "strategies", "--sizes", "256" if args.quick else "1024",
                                  "--reps", reps))
    strategy_table("Strategies against N, 1024²", rows)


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
    print("| N | " + " | ".join(COLUMNS) + " |")
    print("|---:|" + "---:|" * len(COLUMNS))
    with tempfile.TemporaryDirectory() as tmp:
        for n in (1, 2) if args.quick else (1, 2, 4):
            out = os.path.join(tmp, f"stats{n}.json")
            mpirun(args, n, args.volren, "--input", args.stent, "--tf", "ct-bone", "--size", size, "--frames",
                   "3" if args.quick else "6", "--stats-json", out)
            with open(out) as f:
                later = json.load(f)["frames"][1:]
            cells = []
            for c in COLUMNS:
                mean = sum(sum(fr[c]) / len(fr[c]) for fr in later) / len(later)
                worst = sum(max(fr[c]) for fr in later) / len(later)
                cells.append(f"{mean / 1e6:.2f} MB ({worst / 1e6:.2f})" if c == "bytes_sent" else f"{mean:.1f} ({worst:.1f})")
            print(f"| {n} | " + " | ".join(cells) + " |")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--mpirun", required=True)
    p.add_argument("--bench", required=True)
    p.add_argument("--volren", required=True)
    p.add_argument("--stent")
    p.add_argument("--quick", action="store_true", help="small sizes, for the bench-smoke test")
    args = p.parse_args()
    strategies(args)
    point_to_point(args)
    frames(args)


if __name__ == "__main__":
    main()
