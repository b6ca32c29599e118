"""Golden GL traces of volren on 1 and 2 MPI ranks, taken by spyglass.

Usage: golden_trace_test.py MPIRUN SPYGLASS VOLREN GOLDEN_DIR WORK_DIR [--update]

A tiny fixed scene (an 8^3 sphere, 16x16 pixels, one frame) runs under
`mpirun -np N spyglass --deterministic -o trace.%r`; each rank's trace must
equal tests/golden/volren_np<N>_rank<r>.trace byte for byte. glGetString*
answers name the CPU (llvmpipe's vector width), so they are left out.
--update rewrites the golden files after a deliberate change.
"""
import difflib
import os
import subprocess
import sys

SCENE = ["--synthetic", "sphere", "--synthetic-size", "8", "--size", "16x16", "--view", "30,20"]


def trace(mpirun, spyglass, volren, work, ranks):
    os.makedirs(work, exist_ok=True)
    pattern = os.path.join(work, f"np{ranks}.%r.trace")
    cmd = [mpirun, "--allow-run-as-root", "--oversubscribe", "-np", str(ranks), spyglass, "--deterministic",
           "--exclude", "glGetString*", "-o", pattern, "--", volren, *SCENE]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    if r.returncode != 0:
        sys.exit(f"golden_trace_test: error: {' '.join(cmd)} failed: {r.stderr.strip()}")
    texts = []
    for rank in range(ranks):
        with open(pattern.replace("%r", str(rank))) as f:
            texts.append(f.read())
    return texts


def main():
    mpirun, spyglass, volren, golden, work = sys.argv[1:6]
    update = "--update" in sys.argv[6:]
    failed = False
    for ranks in (1, 2):
        texts = trace(mpirun, spyglass, volren, work, ranks)
        again = trace(mpirun, spyglass, volren, work, ranks)
        if texts != again:
            print(f"np {ranks}: two --deterministic runs differ")
            failed = True
        for rank, text in enumerate(texts):
            path = os.path.join(golden, f"volren_np{ranks}_rank{rank}.trace")
            if update:
                with open(path, "w") as f:
                    f.write(text)
                print(f"wrote {path} ({text.count(chr(10))} lines)")
                continue
            with open(path) as f:
                expected = f.read()
            if text != expected:
                failed = True
                diff = difflib.unified_diff(expected.splitlines(), text.splitlines(), path, "this run", lineterm="")
                print("\n".join(list(diff)[:40]))
            else:
                print(f"np {ranks} rank {rank}: matches {os.path.basename(path)} ({text.count(chr(10))} lines)")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
