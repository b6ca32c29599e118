"""The browser viewer's frame rates: interactive (dragging) and refined.

Usage: run_serve.py --mpirun MPIRUN --volren VOLREN --stent STENT [--quick]

For N = 1 and 2 ranks, `mpirun -np N volren --serve` renders the stent at
512x512 (ct-bone) and one WebSocket client steers it in a closed loop: it
asks for the next view as soon as the last frame arrived, first dragging
(interactive frames: --interactive-scale and --interactive-slices, default
half the side and half the slices), then letting go (refined frames). It
prints frames per second as the client receives them, the median per-stage
times the server reports, and the refined/interactive time ratio. The same
client, the same run: only the quality differs.
"""
import argparse
import os
import statistics
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tests", "volren"))
import viewer_client  # noqa: E402

STAGES = ("render_ms", "readback_ms", "composite_ms", "encode_ms", "frame_ms")


def closed_loop(client, frames, interacting, start_azimuth):
    """Frames per second and median stats of `frames` views in a row."""
    metas = []
    t = time.monotonic()
    for k in range(frames):
        azimuth = (start_azimuth + 7 * k) % 360
        client.view(azimuth, elevation=20, interacting=interacting)
        quality = "interactive" if interacting else "refined"
        meta, image = client.next_frame(lambda m: m["state"]["azimuth"] == azimuth and m["quality"] == quality)
        meta["bytes"] = len(image)
        metas.append(meta)
    seconds = time.monotonic() - t
    medians = {s: statistics.median(m["stats"][s] for m in metas) for s in STAGES}
    medians["kib"] = statistics.median(m["bytes"] for m in metas) / 1024
    return frames / seconds, medians, metas[-1]


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--mpirun", required=True)
    p.add_argument("--volren", required=True)
    p.add_argument("--stent", required=True)
    p.add_argument("--ranks", default="1,2", help="rank counts (default 1,2)")
    p.add_argument("--size", type=int, default=512)
    p.add_argument("--frames", type=int, default=30, help="frames per quality (default 30)")
    p.add_argument("--quick", action="store_true", help="a built-in field, 64x64, 3 frames (smoke test)")
    args = p.parse_args()
    if viewer_client.websocket is None:
        sys.exit("run_serve: error: python3-websocket not installed (scripts/install-deps.sh)")
    if args.quick:
        scene, size, frames = ["--synthetic", "marschner-lobb", "--synthetic-size", "32"], 64, 3
    elif not os.path.exists(args.stent):
        print(f"run_serve: {args.stent} not found; skipped")
        return
    else:
        scene, size, frames = ["--input", args.stent, "--tf", "ct-bone"], args.size, args.frames

    print(f"viewer frame rates, {size}x{size}, {frames} frames per quality, client in a closed loop")
    print(f"{'ranks':>5} {'quality':>11} {'image':>9} {'frames/s':>9} " + " ".join(f"{s[:-3]:>9}" for s in STAGES)
          + f" {'KiB':>7}")
    for ranks in (int(n) for n in args.ranks.split(",")):
        server = viewer_client.Server(args.volren, [*scene, "--size", f"{size}x{size}"], ranks=ranks,
                                      mpirun=args.mpirun)
        try:
            client = server.connect()
            client.next_frame()  # the first, refined frame
            closed_loop(client, 2, True, 0)  # the interactive renderer's setup
            results = {}
            for interacting in (True, False):
                fps, med, last = closed_loop(client, frames, interacting, 100 if interacting else 200)
                results[interacting] = (fps, med)
                quality = "interactive" if interacting else "refined"
                print(f"{ranks:>5} {quality:>11} {last['width']:>4}x{last['height']:<4} {fps:>9.1f} "
                      + " ".join(f"{med[s]:>9.2f}" for s in STAGES) + f" {med['kib']:>7.1f}")
            ratio = results[True][0] / results[False][0]
            print(f"{ranks:>5} interactive/refined frame rate: {ratio:.2f}x")
            client.close()
        finally:
            server.stop()
    print("stage times are the server's medians in ms: render and readback of the slowest rank, composite "
          "and encode at rank 0, frame = request to published frame")


if __name__ == "__main__":
    main()
