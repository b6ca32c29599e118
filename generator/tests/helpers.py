"""Shared helpers for the generator's unit tests: paths, running the CLI, fixtures.

The registry is found through the environment, as CTest sets it:
  GLGEN_REGISTRY     folder with the Khronos gl.xml and glx.xml
                     (default /usr/share/khronos-api)
  GLGEN_SUPPLEMENTS  folder with the project's egl.xml, osmesa.xml and glew.xml
                     (default ../../registry relative to this file)
"""

import contextlib
import functools
import io
import os
import re
import subprocess
import sys
import textwrap
import time
import traceback

TESTS_DIR = os.path.dirname(os.path.abspath(__file__))
GENERATOR_DIR = os.path.dirname(TESTS_DIR)
GLGEN = os.path.join(GENERATOR_DIR, "glgen.py")

if GENERATOR_DIR not in sys.path:
    sys.path.insert(0, GENERATOR_DIR)

from glgen import cli  # noqa: E402  (needs the sys.path entry above)
from glgen.parse import parse  # noqa: E402

REGISTRY_DIR = os.environ.get("GLGEN_REGISTRY") or "/usr/share/khronos-api"
SUPPLEMENTS_DIR = (os.environ.get("GLGEN_SUPPLEMENTS")
                   or os.path.normpath(os.path.join(TESTS_DIR, "..", "..", "registry")))

GL_XML = os.path.join(REGISTRY_DIR, "gl.xml")
GLX_XML = os.path.join(REGISTRY_DIR, "glx.xml")
EGL_XML = os.path.join(SUPPLEMENTS_DIR, "egl.xml")
OSMESA_XML = os.path.join(SUPPLEMENTS_DIR, "osmesa.xml")
GLEW_XML = os.path.join(SUPPLEMENTS_DIR, "glew.xml")
# In the order the build merges them (registry/CMakeLists.txt).
REGISTRY_FILES = [GL_XML, GLX_XML, EGL_XML, OSMESA_XML, GLEW_XML]
# The APIs the build generates the loader for (cmake/GlgenLoader.cmake).
BUILD_APIS = ["gl", "glx", "egl"]

for _path in REGISTRY_FILES:
    if not os.path.isfile(_path):
        raise RuntimeError(f"registry file {_path} not found; set GLGEN_REGISTRY (gl.xml, "
                           f"glx.xml) or GLGEN_SUPPLEMENTS (egl.xml, osmesa.xml)")

ERROR_PREFIX = "glgen: error: "


@functools.lru_cache(maxsize=None)
def full_registry():
    """The whole registry, parsed once per test process. Treat it as read-only."""
    return parse(REGISTRY_FILES)


def run_cli(args):
    """Runs cli.main(args) in this process: (exit code, stdout, stderr).

    An exception escaping main() is turned into what the interpreter would
    print and return (a traceback, exit code 1), so callers check both paths
    the same way.
    """
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            rc = cli.main(list(args))
        except SystemExit as e:  # argparse usage errors
            rc = e.code if isinstance(e.code, int) else 1
        except Exception:  # noqa: BLE001  (reported like the interpreter does)
            err.write(traceback.format_exc())
            rc = 1
    return rc, out.getvalue(), err.getvalue()


def run_glgen(args, timeout=120, env=None):
    """Runs glgen.py as a subprocess: (exit code, stdout, stderr, wall seconds).

    `env` adds to (or overrides) this process's environment.
    """
    full_env = dict(os.environ, **(env or {}))
    t0 = time.perf_counter()
    p = subprocess.run([sys.executable, GLGEN] + list(args), capture_output=True, text=True,
                       timeout=timeout, env=full_env)
    return p.returncode, p.stdout, p.stderr, time.perf_counter() - t0


def build_args(out_dir, *select_args, registry=None):
    """The command line the build uses (cmake/GlgenLoader.cmake), plus `select_args`."""
    return (["--registry"] + list(registry or REGISTRY_FILES)
            + [a for api in BUILD_APIS for a in ("--api", api)]
            + list(select_args) + ["--emit", "loader", "--out-dir", out_dir])


def write_file(folder, name, content):
    """Writes str (UTF-8) or bytes content to folder/name; returns the path."""
    path = os.path.join(folder, name)
    data = content.encode("utf-8") if isinstance(content, str) else content
    with open(path, "wb") as f:
        f.write(data)
    return path


def registry_text(body):
    """A registry file: the XML declaration on line 1, <registry> on line 2, then `body`."""
    body = textwrap.dedent(body).strip("\n")
    return f'<?xml version="1.0" encoding="UTF-8"?>\n<registry>\n{body}\n</registry>\n'


# The few GL types most hand-made registries need.
BASIC_TYPES = """\
<types>
    <type>typedef unsigned int <name>GLenum</name>;</type>
    <type>typedef int <name>GLint</name>;</type>
</types>"""


def line_of(text, needle, nth=1):
    """The 1-based line of the nth occurrence of `needle` in `text`."""
    pos = -1
    for _ in range(nth):
        pos = text.index(needle, pos + 1)
    return text.count("\n", 0, pos) + 1


def word_re(name):
    """A regex for `name` as a whole C identifier (glBegin, not glBeginQuery)."""
    return re.compile(r"(?<![A-Za-z0-9_])" + re.escape(name) + r"(?![A-Za-z0-9_])")


def read_text(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def all_files(folder):
    """Every file below `folder`, as sorted paths relative to it."""
    found = []
    for root, _dirs, files in os.walk(folder):
        for name in files:
            found.append(os.path.relpath(os.path.join(root, name), folder))
    return sorted(found)


GENERATED_FILES = sorted(["include/GL/glew.h", "include/GL/glxew.h", "include/GL/eglew.h",
                          "src/glew_tables.c"])


def words_in(text, names):
    """The subset of `names` that occur in `text` as whole C identifiers."""
    names = sorted(set(names), key=len, reverse=True)
    if not names:
        return set()
    pattern = re.compile(r"(?<![A-Za-z0-9_])(" + "|".join(map(re.escape, names))
                         + r")(?![A-Za-z0-9_])")
    return set(pattern.findall(text))


def gl_core_removed(registry, kind="commands"):
    """Every command (or enum) in the <remove profile="core"> blocks of the GL features."""
    return {name for f in registry.features if f.api == "gl"
            for r in f.requirements if r.kind == "remove" and r.profile == "core"
            for name in getattr(r, kind)}
