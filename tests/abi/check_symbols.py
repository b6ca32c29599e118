#!/usr/bin/env python3
"""The exported ABI of libGLEW only grows, and its SONAME stays put.

check_symbols.py LIBRARY LIST SONAME         fails if a listed symbol is gone
check_symbols.py LIBRARY LIST SONAME --update rewrites LIST with today's symbols
"""
import subprocess
import sys


def exported(library):
    out = subprocess.run(["nm", "-D", "--defined-only", library], check=True,
                         capture_output=True, text=True).stdout
    return {line.split()[-1] for line in out.splitlines() if line.strip()} - {
        "_edata", "_end", "__bss_start", "_init", "_fini"}


def soname(library):
    out = subprocess.run(["objdump", "-p", library], check=True, capture_output=True,
                         text=True).stdout
    for line in out.splitlines():
        if line.split()[:1] == ["SONAME"]:
            return line.split()[1]
    return None


def main(argv):
    library, listing, want_soname = argv[1:4]
    now = exported(library)
    if "--update" in argv:
        with open(listing, "w", encoding="utf-8") as f:
            f.write("".join(f"{s}\n" for s in sorted(now)))
        print(f"check_symbols: wrote {len(now)} symbols to {listing}")
        return 0
    with open(listing, encoding="utf-8") as f:
        promised = {line.strip() for line in f if line.strip() and not line.startswith("#")}
    gone = sorted(promised - now)
    added = sorted(now - promised)
    status = 0
    if soname(library) != want_soname:
        print(f"check_symbols: error: {library}: SONAME is {soname(library)}, expected {want_soname}")
        status = 1
    for s in gone:
        print(f"check_symbols: error: {library}: exported symbol {s} disappeared")
    if gone:
        status = 1
    print(f"check_symbols: {len(promised)} promised, {len(gone)} gone, {len(added)} new"
          + (" (run with --update to promise them)" if added else ""))
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv))
