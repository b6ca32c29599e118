"""volren's command line: malformed inputs get one clean error line and a
non-zero exit (acceptance 4); --help lists every option; the demo runs.

Usage: cli_test.py VOLREN  (run by ctest)
"""
import gzip
import math
import os
import re
import struct
import subprocess
import sys
import tempfile
import time
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "oracle"))
from images import worst_difference  # noqa: E402

VOLREN = None


def run(*args):
    return subprocess.run([VOLREN, *args], capture_output=True, text=True, timeout=120)


class MalformedInputTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory(prefix="volren-cli-")
        cls.dir = cls.tmp.name

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def path(self, name, data):
        p = os.path.join(self.dir, name)
        with open(p, "wb") as f:
            f.write(data)
        return p

    def expect_error(self, args, fragment):
        r = run(*args)
        self.assertGreater(r.returncode, 0, f"exit status {r.returncode}; stderr: {r.stderr!r}")
        lines = r.stderr.splitlines()
        self.assertEqual(len(lines), 1, f"one line expected, got {r.stderr!r}")
        self.assertRegex(lines[0], r"^volren: error: \S[^ ]*: .+")
        self.assertIn(fragment, lines[0])
        return lines[0]

    def nrrd(self, header, payload):
        return b"NRRD0004\n" + header.encode() + b"\n" + payload

    def test_truncated_gzip_nrrd(self):
        data = gzip.compress(bytes(range(256)) * 256)
        p = self.path("truncated.nrrd", self.nrrd(
            "type: uchar\ndimension: 3\nsizes: 64 32 32\nencoding: gzip\n", data[: len(data) // 2]))
        self.expect_error(["--input", p, "-o", os.path.join(self.dir, "x.png")], "truncated.nrrd")

    def test_nrrd_header_with_wrong_sizes(self):
        p = self.path("sizes.nrrd", self.nrrd(
            "type: uchar\ndimension: 3\nsizes: 64 64 64\nencoding: raw\n", bytes(1000)))
        self.expect_error(["--input", p], "truncated")

    def test_nrrd_with_unknown_type(self):
        p = self.path("type.nrrd", self.nrrd(
            "type: int24\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n", bytes(24)))
        self.expect_error(["--input", p], "type.nrrd")

    def test_raw_size_mismatch(self):
        p = self.path("short.raw", bytes(1000))
        line = self.expect_error(["--input", p, "--dims", "16,16,16", "--type", "uint8"], "1000")
        self.assertIn("4096", line)

    def test_raw_unknown_type(self):
        p = self.path("any.raw", bytes(8))
        self.expect_error(["--input", p, "--dims", "2,2,2", "--type", "int24"], "--type")

    def test_nan_in_a_float_volume(self):
        values = [0.5] * 27
        values[13] = float("nan")
        p = self.path("nan.raw", struct.pack("<27f", *values))
        line = self.expect_error(["--input", p, "--dims", "3,3,3", "--type", "float32"], "NaN")
        self.assertIn("1", line)

    def test_transfer_function_with_a_bad_line(self):
        tf = self.path("bad.tf", b"0 0 0 0 0\n0.5 1 1 oops 0.3\n1 1 1 1 1\n")
        self.expect_error(["--demo", "--tf", tf], "bad.tf:2")

    def test_unknown_preset(self):
        self.expect_error(["--demo", "--tf", "ct-lung"], "--tf")

    def test_out_of_range_options(self):
        for args, where in [(["--slices-per-voxel", "0"], "--slices-per-voxel"),
                            (["--size", "0x10"], "--size"),
                            (["--size", "100000x2"], "--size"),
                            (["--size", "10000x10000"], "--size"),
                            (["--fov", "180"], "--fov"),
                            (["--zoom", "-1"], "--zoom"),
                            (["--view", "abc,1"], "--view"),
                            (["--target", "rgba4"], "--target"),
                            (["--classify", "best"], "--classify"),
                            (["--texture-format", "half"], "--texture-format"),
                            (["--background", "2,0,0"], "--background"),
                            (["--range", "5,1"], "--range"),
                            (["--context", "vulkan"], "--context"),
                            (["--composite", "radix"], "--composite"),
                            (["--partition", "kd"], "--partition"),
                            (["--composite", "bswap", "--radix", "4"], "--radix"),
                            (["--composite", "radixk", "--radix", "1"], "--radix"),
                            (["--composite-pixels", "rgba16"], "--composite-pixels"),
                            (["--composite-sparse", "yes"], "--composite-sparse"),
                            (["--stats-json", "s.json"], "--stats-json"),
                            (["--zoom", "nan"], "--zoom"),
                            (["--view", "nan,0"], "--view"),
                            (["--view", "0,inf"], "--view"),
                            (["--fov", "nan"], "--fov"),
                            (["--slices-per-voxel", "nan"], "--slices-per-voxel"),
                            (["--range", "0,inf"], "--range"),
                            (["--background", "nan,0,0"], "--background"),
                            (["--texture-budget", "1", "--synthetic-size", "128", "--classify", "preintegrated",
                              "--slices-per-voxel", "0.015625"], "--texture-budget")]:
            with self.subTest(args=args):
                self.expect_error(["--demo", *args], where)

    def test_a_fifo_is_refused_not_waited_on(self):
        fifo = os.path.join(self.dir, "tf.fifo")
        os.mkfifo(fifo)
        self.expect_error(["--demo", "--tf", fifo], "not a regular file")
        self.expect_error(["--input", fifo], "tf.fifo")

    def test_control_characters_in_a_path_stay_on_one_line(self):
        self.expect_error(["--input", os.path.join(self.dir, "bad\nname.nrrd")], "name.nrrd")

    def test_missing_input_and_no_input(self):
        self.expect_error(["--input", os.path.join(self.dir, "absent.nrrd")], "absent.nrrd")
        self.expect_error([], "no volume")

    def test_unwritable_output(self):
        self.expect_error(["--demo", "--synthetic-size", "8", "--size", "8x8", "-o",
                           os.path.join(self.dir, "no-such-dir", "x.png")], "x.png")


class CommandLineTest(unittest.TestCase):
    def test_help_lists_every_option(self):
        r = run("--help")
        self.assertEqual(r.returncode, 0)
        for option in ["--input", "--dims", "--type", "--endian", "--spacing", "--synthetic", "--demo",
                       "--range", "--tf", "--classify", "--target", "--slices-per-voxel", "--lighting",
                       "--no-skip-empty", "--texture-budget", "--size", "--view", "--zoom", "--fov",
                       "--background", "--context", "--output", "--png-bits", "--nrrd", "--stats",
                       "--frames", "--reference", "--keep-target", "--texture-format"]:
            self.assertIn(option, r.stdout)

    def test_demo_writes_a_png_and_stats(self):
        with tempfile.TemporaryDirectory(prefix="volren-demo-") as d:
            out = os.path.join(d, "demo.png")
            r = run("--demo", "--size", "64x64", "--stats", "--frames", "2", "-o", out)
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(out, "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
            self.assertRegex(r.stdout, r"frame 1: geometry [0-9.]+ ms, upload [0-9.]+ ms, draw [0-9.]+ ms")
            self.assertIn("median frame after the first", r.stdout)

    def test_egl_context_renders_what_osmesa_renders(self):
        def floats(path):
            with open(path, "rb") as f:
                data = f.read()
            body = data[data.index(b"\n\n") + 2:]
            return struct.unpack(f"<{len(body) // 4}f", body)

        with tempfile.TemporaryDirectory(prefix="volren-egl-") as d:
            images = {}
            for context in ("osmesa", "egl", "egl-device"):
                out = os.path.join(d, context + ".nrrd")
                r = run("--demo", "--size", "96x64", "--context", context, "--nrrd", out)
                if context.startswith("egl") and r.returncode != 0 and "context" in r.stderr:
                    if context == "egl":
                        self.skipTest(f"no EGL here: {r.stderr.strip()}")
                    continue  # no EGL device here (EGL_EXT_device_enumeration)
                self.assertEqual(r.returncode, 0, r.stderr)
                images[context] = floats(out)
            self.assertEqual(len(images["osmesa"]), 96 * 64 * 4)
            for context in images:
                worst = worst_difference(images["osmesa"], images[context])
                self.assertLessEqual(worst * 255, 1.0, context)
                self.assertGreater(max(images[context]), 0.1, f"{context}: the demo is not empty")

    def test_the_faint_cube_warns_and_is_promoted(self):
        """32^3 voxels of 255 in a one-voxel border of 0, white to alpha 5/255
        per voxel, 8 slices per voxel along an axis: rgba8 is 14/255 too
        bright at the centre. The exact colour there is 1 - exp(-tau), where
        the centre ray crosses 29 voxels at 1 and a linear ramp at each end:
        tau = 29 s(1) + 2 int_0^1 s(t) dt, s(t) = -ln(1 - t c), c = 5/255."""
        c = 5 / 255
        tau = -29 * math.log1p(-c) + 2 * ((1 - c) * math.log1p(-c) + c) / c
        exact = 255 * -math.expm1(-tau)
        self.assertAlmostEqual(exact, 114.2, delta=0.05)
        voxels = bytearray(32 ** 3)
        for z in range(1, 31):
            for y in range(1, 31):
                voxels[(z * 32 + y) * 32 + 1:(z * 32 + y) * 32 + 31] = b"\xff" * 30
        with tempfile.TemporaryDirectory(prefix="volren-faint-") as d:
            cube = os.path.join(d, "cube.nrrd")
            with open(cube, "wb") as f:
                f.write(b"NRRD0004\ntype: uint8\ndimension: 3\nsizes: 32 32 32\nencoding: raw\n\n" + voxels)
            tf = os.path.join(d, "faint.tf")
            with open(tf, "w") as f:
                f.write("0 1 1 1 0\n1 1 1 1 0.0196078431\n")
            args = ["--input", cube, "--tf", tf, "--view", "0,0", "--size", "64x64", "--slices-per-voxel", "8",
                    "--target", "rgba8", "--range", "0,255"]

            def centre(*extra):
                out = os.path.join(d, "out.nrrd")
                r = run(*args, *extra, "--nrrd", out)
                self.assertEqual(r.returncode, 0, r.stderr)
                with open(out, "rb") as f:
                    data = f.read()
                body = data[data.index(b"\n\n") + 2:]
                return r, 255 * struct.unpack_from("<f", body, 4 * 4 * (32 * 64 + 32))[0]

            warning = r"^volren: warning: --target rgba8: its rounding is predicted to move the image by " \
                      r"([0-9.]+)/255 \(data value [0-9.e-]+, after \d+ slices\), over the 1/255 limit; "
            r, promoted = centre()
            m = re.match(warning + r"rendering to (rgba16f|rgba32f)\n$", r.stderr)
            self.assertTrue(m, r.stderr)
            self.assertLessEqual(abs(promoted - exact), 1.0)
            r, kept = centre("--keep-target")
            m = re.match(warning + r"kept as asked \(--keep-target\); within the limit: rgba(16|32)f\n$", r.stderr)
            self.assertTrue(m, r.stderr)
            self.assertGreater(kept - exact, 10)
            self.assertGreaterEqual(float(m.group(1)), kept - exact)
            r, _ = centre("--stats")
            self.assertRegex(r.stdout, r"\ntarget error: rgba8 predicted [0-9.]+/255 .*; rendered to rgba(16|32)f "
                                       r"predicted [0-9.e-]+/255")


def thp_mode():
    """The kernel's transparent huge page mode, read here, not by volren."""
    try:
        with open("/sys/kernel/mm/transparent_hugepage/enabled") as f:
            return re.search(r"\[(\w+)\]", f.read()).group(1)
    except (OSError, AttributeError):
        return ""


class HugePagesTest(unittest.TestCase):
    """volren executes itself once with glibc.malloc.hugetlb=1 where the kernel gives huge pages
    only on request; the kernel's own count (AnonHugePages) says whether it took."""

    SETUP = re.compile(r"^setup: ([0-9.]+) ms since the program started: .*; huge pages "
                       r"(on|off|not asked for \(AddressSanitizer's allocator\)) \(([0-9]+) MB in use\)$", re.M)

    def setup_line(self, env_changes):
        env = dict(os.environ)
        env.pop("GLIBC_TUNABLES", None)
        env.update(env_changes)
        with tempfile.TemporaryDirectory(prefix="volren-thp-") as d:
            r = subprocess.run([VOLREN, "--demo", "--size", "1024x1024", "--stats", "-o", os.path.join(d, "f.png")],
                               capture_output=True, text=True, timeout=120, env=env)
        self.assertEqual(r.returncode, 0, r.stderr)
        m = self.SETUP.search(r.stdout)
        self.assertTrue(m, r.stdout)
        return float(m.group(1)), m.group(2), int(m.group(3))

    def test_huge_pages_where_the_kernel_gives_them_on_request(self):
        if thp_mode() != "madvise":
            self.skipTest(f"transparent huge pages are {thp_mode() or 'absent'} here, not madvise")
        _, state, mb = self.setup_line({})
        if state.startswith("not asked for"):
            self.skipTest("an AddressSanitizer build: malloc is the sanitizer's")
        self.assertEqual(state, "on")
        self.assertGreater(mb, 0, "the kernel holds none of volren's memory on huge pages")
        _, state, mb = self.setup_line({"GLIBC_TUNABLES": "glibc.malloc.hugetlb=0"})
        self.assertEqual(state, "off", "the user's glibc.malloc.hugetlb=0 was not kept")
        self.assertEqual(mb, 0)

    def test_setup_counts_from_the_first_process_start(self):
        # A start 3 s ago, passed on as the re-executed process is told it.
        started = time.monotonic_ns() - 3_000_000_000
        setup_ms, _, _ = self.setup_line({"VOLREN_PROGRAM_START_NS": str(started)})
        self.assertGreaterEqual(setup_ms, 3000)
        self.assertLess(setup_ms, 60000)

if __name__ == "__main__":
    VOLREN = sys.argv.pop(1)
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    import unittest_main
    unittest_main.main(sys.modules[__name__])
