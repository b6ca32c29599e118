#!/usr/bin/env python3
"""libGLEW is a binary drop-in for GLEW 2.2: its SONAME, and every symbol GLEW 2.2
exports with the same nm kind and size.

check_glew_abi.py LIBRARY ORACLE SONAME [STOCK]

ORACLE is glew/abi/glew-2.2.symbols (name, kind, size), made once from Debian's
library and never from ours. STOCK, when given and present, is Debian's
libGLEW.so.2.2 itself: its table must be the oracle's, so ours a superset of it.
"""
import os
import subprocess
import sys

from check_symbols import soname  # beside this file

LINKER_SYMBOLS = {"_edata", "_end", "__bss_start", "_init", "_fini"}


def dynamic_symbols(library):
    """{name: (kind, size)} of the defined dynamic symbols, as nm -D -S prints them."""
    out = subprocess.run(["nm", "-D", "-S", "--defined-only", library], check=True,
                         capture_output=True, text=True).stdout
    table = {}
    for line in out.splitlines():
        fields = line.split()
        if len(fields) == 4:          # value size kind name
            name, kind, size = fields[3], fields[2], int(fields[1], 16)
        elif len(fields) == 3:        # value kind name: no size
            name, kind, size = fields[2], fields[1], 0
        else:
            continue
        if name not in LINKER_SYMBOLS:
            table[name] = (kind, size)
    return table


def read_oracle(path):
    table = {}
    with open(path, encoding="utf-8") as f:
        for line in f:
            if line.strip() and not line.startswith("#"):
                name, kind, size = line.split()
                table[name] = (kind, int(size))
    return table


def differences(expected, actual, what):
    """One line per name of `expected` that `actual` lacks or has otherwise. A
    function's size is its code's, no part of the ABI; an object's size is
    (an executable's copy relocation reserves that many bytes)."""
    lines = []
    for name, (kind, size) in sorted(expected.items()):
        got = actual.get(name)
        if got is None:
            lines.append(f"{what}: {name} is missing (GLEW 2.2: {kind} {size})")
        elif got[0] != kind or (kind != "T" and got[1] != size):
            lines.append(f"{what}: {name} is {got[0]} {got[1]}, GLEW 2.2 has {kind} {size}")
    return lines


def main(argv):
    if len(argv) not in (4, 5):
        sys.exit(__doc__)
    library, oracle_path, want_soname = argv[1:4]
    oracle = read_oracle(oracle_path)
    ours = dynamic_symbols(library)
    errors = differences(oracle, ours, library)
    if soname(library) != want_soname:
        errors.append(f"{library}: SONAME is {soname(library)}, expected {want_soname}")
    stock = argv[4] if len(argv) == 5 else None
    if stock and os.path.exists(stock):
        stock_table = dynamic_symbols(stock)
        errors += differences(stock_table, oracle, f"{oracle_path} against {stock}")
        errors += [f"{oracle_path}: {name} is not exported by {stock}"
                   for name in sorted(set(oracle) - set(stock_table))]
        print(f"check_glew_abi: compared with {stock} ({len(stock_table)} symbols) too")
    elif stock:
        print(f"check_glew_abi: {stock} is not installed; the oracle file alone is compared")
    for line in errors[:40]:
        print(f"check_glew_abi: error: {line}")
    if len(errors) > 40:
        print(f"check_glew_abi: ... and {len(errors) - 40} more")
    added = len(set(ours) - set(oracle))
    print(f"check_glew_abi: GLEW 2.2 exports {len(oracle)}; {library} exports {len(ours)} "
          f"({added} of them our own additions); {len(errors)} problems")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
