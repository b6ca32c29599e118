#!/usr/bin/env python3
"""Times VTK's volume mappers on the job volren's benchmark does: stent.nrrd, ct-bone, an orbit.

Run it with Debian's /usr/bin/python3 (python3-vtk9); it needs only the standard library and vtk.
For each mapper (vtkFixedPointVolumeRayCastMapper on the CPU, vtkGPUVolumeRayCastMapper on
Mesa's llvmpipe), sample distance and image size it renders --frames frames of an orbit with a
fresh renderer and mapper in an offscreen render window on an Xvfb display, drops the first
(warm-up: shader compile, volume upload, first ray-cast tables) and prints the median and min of
the rest, in ms, as CSV.
Figures are printed, never judged.
"""
import argparse
import gzip
import importlib
import math
import os
import statistics
import sys
import time
import types

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, ".."))
from xdisplay import x_display  # noqa: E402

PROG = "vtk_peer"
DEFAULT_INPUT = os.path.normpath(os.path.join(HERE, "..", "..", "..", "shared", "data", "stent.nrrd"))
CSV_COLUMNS = "peer,mapper,width,height,sample_distance,frames,median_ms,min_ms"

# volren's ct-bone preset: normalized value v = data / DATA_MAX, straight (not premultiplied)
# colour, alpha = opacity per 1 voxel of path.  (v, r, g, b, a)
DATA_MAX = 2000.0
CT_BONE = ((0.0, 0.0, 0.0, 0.0, 0.0),
           (0.2, 0.9, 0.8, 0.7, 0.0),
           (0.3, 1.0, 0.9, 0.8, 0.3),
           (1.0, 1.0, 1.0, 1.0, 0.8))
ELEVATION_DEG = 20.0
MAPPERS = ("fixed-point", "gpu")


class PeerError(Exception):
    """where, what: printed as 'vtk_peer: error: <where>: <what>', exit status 2."""

    def __init__(self, where, what):
        super().__init__(f"{where}: {what}")


def import_vtk():
    # Only the modules used are imported, not the `vtk` package: `import vtk` loads
    # vtkIOMPIImage too, whose object factory turns every vtkNrrdReader into a
    # vtkPNrrdReader, which fails on this (non-MPI) build with "No MPI Controller available".
    try:
        from vtkmodules import vtkCommonCore, vtkCommonDataModel, vtkIOImage
        from vtkmodules import vtkRenderingCore, vtkRenderingVolume
        # Loaded for their object factories: the OpenGL render window, the GPU mapper.
        importlib.import_module("vtkmodules.vtkRenderingOpenGL2")
        importlib.import_module("vtkmodules.vtkRenderingVolumeOpenGL2")
    except ImportError as e:
        raise PeerError("import vtk", f"{e} (install python3-vtk9 and run /usr/bin/python3)")
    return types.SimpleNamespace(core=vtkCommonCore, data=vtkCommonDataModel, io=vtkIOImage,
                                 render=vtkRenderingCore, volume=vtkRenderingVolume)


# ---------------------------------------------------------------- input


def read_with_vtk(path, vtk):
    reader = vtk.io.vtkNrrdReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    scalars = image.GetPointData().GetScalars()
    if scalars is None or image.GetNumberOfPoints() == 0:
        return None
    return image


NRRD_TYPES = {  # NRRD type name -> (array typecode, vtkImageImport setter suffix)
    "short": ("h", "Short"), "signed short": ("h", "Short"), "short int": ("h", "Short"),
    "signed short int": ("h", "Short"), "int16": ("h", "Short"), "int16_t": ("h", "Short"),
    "ushort": ("H", "UnsignedShort"), "unsigned short": ("H", "UnsignedShort"),
    "unsigned short int": ("H", "UnsignedShort"), "uint16": ("H", "UnsignedShort"),
    "uint16_t": ("H", "UnsignedShort"),
    "uchar": ("B", "UnsignedChar"), "unsigned char": ("B", "UnsignedChar"),
    "uint8": ("B", "UnsignedChar"), "uint8_t": ("B", "UnsignedChar"),
    "float": ("f", "Float"),
}


def read_with_stdlib(path, vtk):
    """A NRRD with inline raw or gzip data, parsed here, copied into vtkImageData."""
    import array
    with open(path, "rb") as f:
        blob = f.read()
    if not blob.startswith(b"NRRD"):
        raise PeerError(path, "not a NRRD file (no NRRD magic)")
    end = blob.find(b"\n\n")
    if end < 0:
        raise PeerError(path, "no blank line ending the NRRD header")
    fields = {}
    for line in blob[:end].decode("ascii", "replace").splitlines()[1:]:
        if line.startswith("#") or ":" not in line:
            continue
        key, _, value = line.partition(":")
        fields[key.strip().lower()] = value.lstrip("=").strip()
    if "data file" in fields or "datafile" in fields:
        raise PeerError(path, "detached NRRD data files are not supported")
    kind = fields.get("type", "").lower()
    if kind not in NRRD_TYPES:
        raise PeerError(path, f"unsupported NRRD type '{kind}'")
    typecode, vtk_type = NRRD_TYPES[kind]
    sizes = [int(s) for s in fields.get("sizes", "").split()]
    if len(sizes) != 3:
        raise PeerError(path, f"expected 3 sizes, got '{fields.get('sizes', '')}'")
    spacings = [float(s) for s in fields.get("spacings", "1 1 1").split()] or [1.0, 1.0, 1.0]
    encoding = fields.get("encoding", "raw").lower()
    payload = blob[end + 2:]
    if encoding in ("gzip", "gz"):
        payload = gzip.decompress(payload)
    elif encoding != "raw":
        raise PeerError(path, f"unsupported NRRD encoding '{encoding}'")
    data = array.array(typecode)
    count = sizes[0] * sizes[1] * sizes[2]
    if len(payload) < count * data.itemsize:
        raise PeerError(path, f"{len(payload)} data bytes, expected {count * data.itemsize}")
    data.frombytes(payload[:count * data.itemsize])
    if data.itemsize > 1 and fields.get("endian", "little").lower() != sys.byteorder:
        data.byteswap()
    raw = data.tobytes()
    imp = vtk.io.vtkImageImport()
    getattr(imp, f"SetDataScalarTypeTo{vtk_type}")()
    imp.SetNumberOfScalarComponents(1)
    imp.SetWholeExtent(0, sizes[0] - 1, 0, sizes[1] - 1, 0, sizes[2] - 1)
    imp.SetDataExtentToWholeExtent()
    imp.SetDataSpacing(*spacings[:3])
    imp.SetDataOrigin(0.0, 0.0, 0.0)
    imp.CopyImportVoidPointer(raw, len(raw))
    imp.Update()
    # The output's scalars only point into the importer's copy, which dies with the importer:
    # without this deep copy the mappers render freed memory.
    image = vtk.data.vtkImageData()
    image.DeepCopy(imp.GetOutput())
    return image


def load_volume(path, how, vtk):
    if not os.path.isfile(path):
        raise PeerError(path, "no such file (pass --input PATH)")
    image = read_with_vtk(path, vtk) if how in ("auto", "vtk") else None
    used = "vtkNrrdReader"
    if image is None:
        if how == "vtk":
            raise PeerError(path, "vtkNrrdReader read no data")
        image = read_with_stdlib(path, vtk)
        used = "stdlib NRRD parser + vtkImageImport"
    lo, hi = image.GetScalarRange()
    info(f"input {path}: read with {used}: {image.GetDimensions()} "
         f"{image.GetPointData().GetScalars().GetDataTypeAsString()}, spacing {image.GetSpacing()}, "
         f"range {lo:g}..{hi:g}")
    return image


# ---------------------------------------------------------------- scene


def volume_property(vtk):
    color = vtk.render.vtkColorTransferFunction()
    opacity = vtk.data.vtkPiecewiseFunction()
    for v, r, g, b, a in CT_BONE:
        color.AddRGBPoint(v * DATA_MAX, r, g, b)
        opacity.AddPoint(v * DATA_MAX, a)
    prop = vtk.render.vtkVolumeProperty()
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetInterpolationTypeToLinear()
    prop.ShadeOff()
    # Opacity given per 1 world unit (= 1 voxel here: unit spacing) of path, as volren's alpha.
    prop.SetScalarOpacityUnitDistance(1.0)
    return prop


def make_mapper(name, sample_distance, vtkRenderingVolume, image):
    if name == "fixed-point":
        mapper = vtkRenderingVolume.vtkFixedPointVolumeRayCastMapper()
        mapper.AutoAdjustSampleDistancesOff()  # else it may cast fewer rays to meet a frame rate
        mapper.SetImageSampleDistance(1.0)     # one ray per pixel
        mapper.SetMinimumImageSampleDistance(1.0)
    else:
        mapper = vtkRenderingVolume.vtkGPUVolumeRayCastMapper()
        mapper.AutoAdjustSampleDistancesOff()  # else it picks its own step from the spacing
    if sample_distance != "default":
        mapper.SetSampleDistance(float(sample_distance))
    mapper.SetBlendModeToComposite()
    mapper.SetInputData(image)
    return mapper


def orbit(camera, center, distance, azimuth_deg):
    """Camera on a circle around the volume's z axis through its centre, 20 degrees up."""
    az, el = math.radians(azimuth_deg), math.radians(ELEVATION_DEG)
    d = (math.cos(el) * math.sin(az), -math.cos(el) * math.cos(az), math.sin(el))
    camera.SetFocalPoint(*center)
    camera.SetPosition(*(c + distance * x for c, x in zip(center, d)))
    camera.SetViewUp(0.0, 0.0, 1.0)


def image_stats(ren_win, vtkCommonCore, width, height):
    """(fraction of non-black pixels, mean RGB level 0..255) of the front buffer."""
    pixels = vtkCommonCore.vtkUnsignedCharArray()
    ren_win.GetPixelData(0, 0, width - 1, height - 1, 1, pixels, 0)
    raw = bytes(memoryview(pixels))
    lit = sum(1 for i in range(0, len(raw), 3) if raw[i] or raw[i + 1] or raw[i + 2])
    return lit / (width * height), sum(raw) / max(1, len(raw))


def save_png(ren_win, path, vtkRenderingCore, vtkIOImage):
    grab = vtkRenderingCore.vtkWindowToImageFilter()
    grab.SetInput(ren_win)
    grab.ReadFrontBufferOn()
    grab.Update()
    writer = vtkIOImage.vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()


# ---------------------------------------------------------------- timing


def run_config(mods, ren_win, image, prop, args, mapper_name, sd, width, height, progress):
    """A fresh renderer, volume and mapper in the one render window of the run."""
    vtkRenderingCore = mods.render
    mapper = make_mapper(mapper_name, sd, mods.volume, image)
    volume = vtkRenderingCore.vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    renderer = vtkRenderingCore.vtkRenderer()
    renderer.SetBackground(0.0, 0.0, 0.0)
    renderer.AddVolume(volume)
    ren_win.SetSize(width, height)
    ren_win.AddRenderer(renderer)
    camera = renderer.GetActiveCamera()
    camera.SetParallelProjection(0 if args.perspective else 1)
    orbit(camera, image.GetCenter(), 1.0, 0.0)
    renderer.ResetCamera()  # fits the volume's bounding sphere: the same fit at every azimuth
    try:
        return time_frames(mods, ren_win, renderer, mapper, image, args, mapper_name, sd,
                           width, height, progress)
    finally:
        volume.ReleaseGraphicsResources(ren_win)  # its 3D texture, shaders, ray-cast buffers
        ren_win.RemoveRenderer(renderer)


def make_render_window(vtkRenderingCore):
    # One window for the whole run, not one per configuration: after a window's Finalize(),
    # VTK 9.1's next window often failed XOpenDisplay on Xvfb ("bad X server connection ...
    # Aborting", an abort() that no Python code can catch). Each configuration still gets a
    # new renderer, volume and mapper, so its untimed first frame still uploads the volume and
    # builds the mapper's state (the window's shader cache may already hold its program).
    ren_win = vtkRenderingCore.vtkRenderWindow()
    ren_win.SetOffScreenRendering(1)
    ren_win.SetMultiSamples(0)
    return ren_win


def time_frames(mods, ren_win, renderer, mapper, image, args, mapper_name, sd, width, height,
                progress):
    camera = renderer.GetActiveCamera()
    center = image.GetCenter()
    distance = camera.GetDistance()
    one_pixel = mods.core.vtkUnsignedCharArray()
    times = []
    for frame in range(args.frames):
        orbit(camera, center, distance, frame * 360.0 / args.frames)
        renderer.ResetCameraClippingRange()
        t0 = time.perf_counter()
        ren_win.Render()
        # Render() on an offscreen window ends by blitting to the display framebuffer, but GL
        # may still be queued (llvmpipe rasterizes on its own threads); reading back one pixel
        # of that front buffer waits for the whole frame, like glFinish, at a negligible cost.
        ren_win.GetPixelData(0, 0, 0, 0, 1, one_pixel, 0)  # front, not stereo-right
        elapsed = (time.perf_counter() - t0) * 1000.0
        if frame == 0:
            after_warmup(mods, ren_win, mapper, mapper_name, sd, width, height, args, elapsed)
        else:
            times.append(elapsed)
        progress(f"{mapper_name} {width}x{height} sd={sd}: frame {frame + 1}/{args.frames}")
    return statistics.median(times), min(times)


_reported_gl = []


def after_warmup(mods, ren_win, mapper, mapper_name, sd, width, height, args, elapsed):
    if not _reported_gl:
        caps = ren_win.ReportCapabilities() or ""
        lines = [ln.strip() for ln in caps.splitlines()
                 if ln.lower().startswith(("opengl vendor", "opengl renderer", "opengl version"))]
        info("GL: " + ("; ".join(lines) if lines else caps.strip()[:300]))
        _reported_gl.append(True)
    effective = mapper.GetSampleDistance()
    extra = (f", image sample distance {mapper.GetImageSampleDistance():g}, "
             f"threads {mapper.GetNumberOfThreads()}") if mapper_name == "fixed-point" else ""
    lit, mean = image_stats(ren_win, mods.core, width, height)
    info(f"{mapper_name} {width}x{height} sd={sd}: sample distance {effective:g}{extra}; "
         f"warm-up frame {elapsed:.0f} ms; {lit * 100:.1f}% of pixels lit, mean level {mean:.1f}")
    if lit == 0.0:
        info(f"warning: {mapper_name} {width}x{height} sd={sd}: the warm-up frame is all black")
    if args.png_dir:
        os.makedirs(args.png_dir, exist_ok=True)
        save_png(ren_win, os.path.join(args.png_dir, f"{mapper_name}_{width}_{sd}.png"),
                 mods.render, mods.io)


# ---------------------------------------------------------------- main


_progress_state = {"shown": False}


def clear_progress():
    if _progress_state["shown"]:
        sys.stderr.write("\r\033[K")
        sys.stderr.flush()
        _progress_state["shown"] = False


def info(message):
    clear_progress()
    print(f"{PROG}: {message}", file=sys.stderr, flush=True)


def make_progress():
    if not sys.stderr.isatty():
        return lambda message: None

    def progress(message):
        sys.stderr.write(f"\r\033[K{PROG}: {message}")
        sys.stderr.flush()
        _progress_state["shown"] = True
    return progress


def int_list(text):
    try:
        values = [int(s) for s in text.split(",") if s.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a comma-separated list of integers: '{text}'")
    if not values or min(values) < 1:
        raise argparse.ArgumentTypeError(f"sizes must be positive: '{text}'")
    return values


def sd_list(text):
    values = []
    for s in (s.strip() for s in text.split(",") if s.strip()):
        if s != "default":
            try:
                if float(s) <= 0:
                    raise ValueError
            except ValueError:
                raise argparse.ArgumentTypeError(f"sample distance '{s}': not 'default' or > 0")
        values.append(s)
    return values


def name_list(text):
    values = [s.strip() for s in text.split(",") if s.strip()]
    bad = [v for v in values if v not in MAPPERS]
    if bad or not values:
        raise argparse.ArgumentTypeError(f"mappers are {','.join(MAPPERS)}, not '{text}'")
    return values


def parse_args(argv):
    p = argparse.ArgumentParser(
        prog="vtk_peer.py", description=__doc__.splitlines()[0],
        epilog="Output columns: " + CSV_COLUMNS + ". 'frames' counts the timed frames "
               "(--frames less the warm-up one).")
    p.add_argument("--input", default=DEFAULT_INPUT, metavar="PATH",
                   help="the NRRD volume (default: %(default)s)")
    p.add_argument("--sizes", type=int_list, default=[512, 1024], metavar="N,N",
                   help="square image sizes in pixels (default: 512,1024)")
    p.add_argument("--frames", type=int, default=24, metavar="N",
                   help="frames per configuration, the first one untimed (default: 24)")
    p.add_argument("--mappers", type=name_list, default=list(MAPPERS), metavar="M,M",
                   help="fixed-point,gpu (default: both)")
    p.add_argument("--sample-distances", type=sd_list, default=["default", "1.0", "0.5"],
                   metavar="D,D", help="'default' or voxels, comma-separated "
                                       "(default: default,1.0,0.5)")
    p.add_argument("--perspective", action="store_true",
                   help="perspective camera (default: parallel projection, as volren)")
    p.add_argument("--csv", metavar="FILE", help="write the CSV here instead of stdout")
    p.add_argument("--png-dir", metavar="DIR", help="save each configuration's warm-up frame")
    p.add_argument("--reader", choices=("auto", "vtk", "stdlib"), default="auto",
                   help="vtkNrrdReader, the standard-library parser, or the first that works")
    args = p.parse_args(argv)
    if args.frames < 2:
        p.error("--frames must be at least 2 (the first one is not timed)")
    return args


def main(argv=None):
    args = parse_args(argv)
    try:
        mods = import_vtk()
        image = load_volume(args.input, args.reader, mods)
        prop = volume_property(mods)
        peer = f"vtk-{mods.core.vtkVersion.GetVTKVersion()}"
        out = open(args.csv, "w") if args.csv else sys.stdout
        progress = make_progress()
        with x_display() as env:
            if "DISPLAY" not in env:
                raise PeerError("X display", "could not start a private Xvfb (apt-get install xvfb)")
            os.environ["DISPLAY"] = env["DISPLAY"]  # VTK opens the display in this process
            print(CSV_COLUMNS, file=out, flush=True)
            ren_win = make_render_window(mods.render)
            configs = [(m, size, sd) for m in args.mappers for size in args.sizes
                       for sd in args.sample_distances]
            try:
                for n, (mapper_name, size, sd) in enumerate(configs, 1):
                    median, best = run_config(
                        mods, ren_win, image, prop, args, mapper_name, sd, size, size,
                        lambda message: progress(f"[{n}/{len(configs)}] {message}"))
                    clear_progress()
                    print(f"{peer},{mapper_name},{size},{size},{sd},{args.frames - 1},"
                          f"{median:.1f},{best:.1f}", file=out, flush=True)
            finally:
                ren_win.Finalize()  # before the private Xvfb display stops
        clear_progress()
        if args.csv:
            out.close()
    except PeerError as e:
        print(f"{PROG}: error: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        print(f"{PROG}: error: {e.filename or 'I/O'}: {e.strerror or e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
