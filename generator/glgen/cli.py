"""The command line: glgen --registry FILES... [select options] --emit WHAT --out-dir DIR."""

import argparse
import dataclasses
import json
import sys
import time

from .errors import GenError, one_line
from .parse import parse
from .select import DEFAULT_APIS, select
from .state_table import parse_state_table

EMITTERS = {}


def _emitter(name):
    """Emitters are imported lazily so one product's emitter never slows another."""
    if name == "loader":
        from .emit_glew import LoaderEmitter
        return LoaderEmitter
    if name == "spyglass":
        from .emit_spyglass import SpyglassEmitter
        return SpyglassEmitter
    if name == "glremote":
        from .emit_glremote import GlremoteEmitter
        return GlremoteEmitter
    raise GenError(f"unknown emitter {name!r}", element="--emit")


def _read_extensions(arg):
    if arg is None:
        return None
    if arg.startswith("@"):
        path = arg[1:]
        try:
            with open(path, encoding="utf-8") as f:
                text = f.read()
        except OSError as e:
            raise GenError(f"cannot read extension list: {e.strerror}", file=path)
        except UnicodeDecodeError as e:
            raise GenError(f"extension list is not UTF-8 text (byte {e.start})", file=path)
        words = []
        for line in text.splitlines():
            words += line.split("#", 1)[0].replace(",", " ").split()
        return words
    return [w for w in arg.replace(",", " ").split() if w]


def build_parser():
    p = argparse.ArgumentParser(
        prog="glgen",
        description="Generate the GLEW-compatible loader, the spyglass tracer and the glremote "
                    "GLX interposer from Khronos registry XML.",
        epilog="example: glgen --registry gl.xml glx.xml egl.xml --api gl --version 3.3 "
               "--profile core --extensions GL_KHR_debug --emit loader --out-dir out")
    p.add_argument("--registry", nargs="+", required=True, metavar="FILE",
                   help="registry XML files, merged into one model")
    p.add_argument("--api", action="append", metavar="API",
                   help=f"API to include; repeatable (default: {' '.join(DEFAULT_APIS)})")
    p.add_argument("--version", metavar="X.Y", help="highest GL version (default: newest)")
    p.add_argument("--profile", default="compat", choices=("compat", "core"),
                   help="GL profile (default: compat)")
    p.add_argument("--extensions", metavar="LIST|@FILE",
                   help="comma or space separated extension names, or @FILE with one per "
                        "line; default: every extension of the selected APIs")
    p.add_argument("--emit", action="append", default=[], metavar="WHAT",
                   help="output to write: loader, spyglass, glremote; repeatable")
    p.add_argument("--out-dir", metavar="DIR", help="where emitters write")
    p.add_argument("--load-all-gl", action="store_true",
                   help="loader: resolve GL 1.0/1.1 commands through the context too, "
                        "so the program needs no libGL (GLEW links them)")
    p.add_argument("--gles-extensions", action="store_true",
                   help="with --api gl: also the extensions the registry lists for GL ES only, "
                        "as GL units (as GLEW 2.2 has them)")
    p.add_argument("--state-table", metavar="FILE",
                   help="spyglass: the glGet state table (registry/gl_state.xml) to emit as spy_states.c")
    p.add_argument("--dump-model", metavar="FILE", help="write the parsed model as JSON")
    p.add_argument("--timing", action="store_true", help="print the time of each stage")
    return p


def _model_json(registry):
    def convert(obj):
        if dataclasses.is_dataclass(obj):
            return {f.name: convert(getattr(obj, f.name)) for f in dataclasses.fields(obj)}
        if isinstance(obj, dict):
            return {("/".join(str(x) for x in k if x) if isinstance(k, tuple) else k): convert(v)
                    for k, v in obj.items()}
        if isinstance(obj, (list, tuple)):
            return [convert(x) for x in obj]
        return obj
    return json.dumps(convert(registry), indent=1, sort_keys=True)


def run(argv):
    args = build_parser().parse_args(argv)
    if args.emit and not args.out_dir:
        raise GenError("--emit needs --out-dir", element="--out-dir")
    t0 = time.perf_counter()
    registry = parse(args.registry)
    t1 = time.perf_counter()
    if args.dump_model:
        with open(args.dump_model, "w", encoding="utf-8") as f:
            f.write(_model_json(registry))
    sel = select(registry, apis=args.api, version=args.version, profile=args.profile,
                 extensions=_read_extensions(args.extensions), gles_extensions=args.gles_extensions)
    t2 = time.perf_counter()
    for name in args.emit:
        emitter = _emitter(name)
        if name == "loader":
            emitter(sel, load_all_gl=args.load_all_gl).write(args.out_dir)
        elif name == "spyglass":
            states = parse_state_table(args.state_table, registry) if args.state_table else None
            emitter(sel, state_table=states).write(args.out_dir)
        else:
            emitter(sel).write(args.out_dir)
    t3 = time.perf_counter()
    if args.timing:
        print(f"glgen: parse {t1 - t0:.3f}s, select {t2 - t1:.3f}s, emit {t3 - t2:.3f}s",
              file=sys.stderr)
    return 0


def main(argv=None):
    try:
        return run(sys.argv[1:] if argv is None else argv)
    except GenError as e:
        print(f"glgen: error: {e}", file=sys.stderr)
        return 1
    except OSError as e:
        print(f"glgen: error: {one_line(str(e.filename or ''))}: {e.strerror}", file=sys.stderr)
        return 1
