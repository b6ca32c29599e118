"""Runs over_kernels_bench and prints the kernels against the memory bound.

Usage: summarize.py OVER_KERNELS_BENCH [extra Google Benchmark flags]

Every figure is in 1024x1024 image pairs per second on one core; the bound
is the 3-stream loop (read two images, write one) of the same run.
"""
import json
import subprocess
import sys


def main():
    bench, extra = sys.argv[1], sys.argv[2:]
    out = subprocess.run([bench, "--benchmark_format=json", *extra], check=True, capture_output=True, text=True).stdout
    rows = {b["name"]: b for b in json.loads(out)["benchmarks"] if "error_occurred" not in b}
    pairs = {name: b["pairs/s"] for name, b in rows.items()}
    for pixels, stream in (("rgba8", "stream3<uint8_t>"), ("rgba32f", "stream3<float>")):
        bound = pairs[stream]
        print(f"{pixels}: 3-stream bound {bound:.1f} pairs/s "
              f"({rows[stream]['bytes_per_second'] / 1e9:.2f} GB/s)")
        kernels = [(n.split("/")[1], p) for n, p in pairs.items() if n.startswith(f"over_{pixels}/")]
        for isa, p in kernels:
            print(f"  {isa:8s} {p:8.1f} pairs/s  {p / bound:5.2f} of the bound")
        best = max(kernels, key=lambda k: k[1])
        print(f"  best: {best[0]}, {best[1] / bound:.2f} of the bound (target 0.85; the seed thesis: 115 pairs/s)")
        ctype = "uint8_t" if pixels == "rgba8" else "float"
        threads = {n.split("/")[1]: p for n, p in pairs.items() if n.startswith(f"blend_threads<{ctype}>/")}
        if threads:
            print("  strategy blend, 1 and 2 threads: " + ", ".join(f"{t} -> {p:.1f} pairs/s" for t, p in threads.items()))


if __name__ == "__main__":
    main()
