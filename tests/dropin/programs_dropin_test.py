#!/usr/bin/env python3
"""Debian programs linked against libglew2.2 render on our libGLEW.so.2.2 with
the same pixels as on stock GLEW, each on a private Xvfb (GLX).

- vtk: Debian's VTK through python3-vtk9 (libvtkRenderingOpenGL2 loads
  libGLEW.so.2.2 and calls glewInit): a lit sphere and a volume, offscreen
  (tests/dropin/vtk_scene.py).
- openscad: OpenSCAD calls glewInit itself and renders a model to a PNG (-o).

Each program runs twice, on stock GLEW and with LD_LIBRARY_PATH naming a
folder where libGLEW.so.2.2 is ours. Checked: both exit 0; the dynamic linker
resolves libGLEW.so.2.2 to ours in the second run (ldd, and for VTK the
process's own /proc/self/maps); the two PNGs have the same size and every
pixel equal; and the image is not blank.

programs_dropin_test.py --libglew LIB --program vtk|openscad
Exits 77 (skipped) when the program is not installed.
"""
import argparse
import glob
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "oracle"))
from png import read_png  # noqa: E402
from xserver import PrivateXvfb  # noqa: E402

# Debian's VTK is for Debian's interpreter, whichever python3 comes first in PATH.
DEBIAN_PYTHON = "/usr/bin/python3"
SCAD = "difference() { cube(10, center = true); sphere(6.5, $fn = 48); }\n"


def vtk_program(tmp):
    """(command writing PNG to {out}, the ELF whose libGLEW.so.2.2 ldd resolves), or None."""
    if subprocess.run([DEBIAN_PYTHON, "-c", "import vtk"], capture_output=True).returncode != 0:
        return None
    module = glob.glob("/usr/lib/*/libvtkRenderingOpenGL2-9.*.so.1") or glob.glob(
        "/usr/lib/*/libvtkRenderingOpenGL2*.so*")
    return [DEBIAN_PYTHON, os.path.join(HERE, "vtk_scene.py"), "{out}"], module[0]


def openscad_program(tmp):
    binary = shutil.which("openscad")
    if not binary:
        return None
    scad = os.path.join(tmp, "model.scad")
    with open(scad, "w", encoding="utf-8") as f:
        f.write(SCAD)
    return [binary, "--imgsize=160,120", "-o", "{out}", scad], binary


PROGRAMS = {"vtk": (vtk_program, "python3-vtk9"), "openscad": (openscad_program, "openscad")}


def render(command, out, env, what):
    result = subprocess.run([a.replace("{out}", out) for a in command], capture_output=True,
                            text=True, env=env, timeout=300)
    if result.returncode != 0 or not os.path.exists(out):
        raise SystemExit(f"programs_dropin_test: error: {what} exited {result.returncode}: "
                         f"{(result.stderr or result.stdout).strip()[-400:]}")
    return result.stdout


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--libglew", required=True)
    parser.add_argument("--program", required=True, choices=sorted(PROGRAMS))
    args = parser.parse_args()
    find, package = PROGRAMS[args.program]
    problems = []
    with tempfile.TemporaryDirectory(prefix=f"glew-dropin-{args.program}-") as tmp:
        found = find(tmp)
        if not found:
            print(f"programs_dropin_test: SKIPPED: {args.program} is not installed (apt-get install {package})")
            return 77
        command, elf = found
        dropin = os.path.join(tmp, "lib")
        os.mkdir(dropin)
        ours_path = os.path.join(dropin, "libGLEW.so.2.2")
        os.symlink(os.path.abspath(args.libglew), ours_path)
        xvfb = PrivateXvfb(tmp)
        try:
            stock_env = dict(os.environ, DISPLAY=xvfb.display, HOME=tmp)
            stock_env.pop("LD_LIBRARY_PATH", None)
            ours_env = dict(stock_env, LD_LIBRARY_PATH=dropin)
            resolved = subprocess.run(["ldd", elf], capture_output=True, text=True, env=ours_env).stdout
            if f"libGLEW.so.2.2 => {ours_path}" not in resolved:
                problems.append(f"{elf} does not resolve libGLEW.so.2.2 to {ours_path}")
            stock_png, ours_png = os.path.join(tmp, "stock.png"), os.path.join(tmp, "ours.png")
            render(command, stock_png, stock_env, f"{args.program} on stock GLEW")
            said = render(command, ours_png, ours_env, f"{args.program} on our libGLEW")
            # The maps name the file, the link resolved.
            if args.program == "vtk" and os.path.realpath(args.libglew) not in said:
                problems.append(f"the VTK process did not map {os.path.realpath(args.libglew)}: {said.strip()}")
        finally:
            xvfb.stop()
        (w1, h1, c1, stock), (w2, h2, c2, ours) = read_png(stock_png), read_png(ours_png)
        if (w1, h1, c1) != (w2, h2, c2):
            problems.append(f"images of {w1}x{h1}x{c1} (stock) and {w2}x{h2}x{c2} (ours)")
        else:
            pixel = lambda row, x: row[x * c1:(x + 1) * c1]  # noqa: E731
            differing = sum(pixel(a, x) != pixel(b, x) for a, b in zip(stock, ours) for x in range(w1))
            background = pixel(stock[0], 0)
            drawn = sum(pixel(row, x) != background for row in stock for x in range(w1))
            print(f"programs_dropin_test: {args.program}: {w1}x{h1}, {drawn} pixels drawn, "
                  f"{differing} differ between stock GLEW and ours")
            if differing:
                problems.append(f"{differing} pixels differ")
            if drawn < w1 * h1 // 50:
                problems.append(f"only {drawn} pixels differ from the background: nothing was drawn")
    for p in problems:
        print(f"programs_dropin_test: error: {args.program}: {p}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
