"""The generator's output depends on its input only: byte-identical across runs,
not rewritten when unchanged, and quick enough to run on every build."""

import json
import os
import sys
import tempfile
import unittest

from helpers import (GENERATED_FILES, REGISTRY_DIR, REGISTRY_FILES, SUPPLEMENTS_DIR, all_files,
                     build_args, run_glgen)

# Different hash seeds, so output that follows set or dict-of-str iteration
# order would differ between the two runs.
SEEDS = ("1", "2")


class DeterminismTest(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        tmp = tempfile.TemporaryDirectory(prefix="glgen-determinism-")
        cls.addClassCleanup(tmp.cleanup)
        cls.root = tmp.name
        cls.out = [os.path.join(cls.root, f"run{i}") for i in (1, 2)]
        cls.walls = []
        for out, seed in zip(cls.out, SEEDS):
            cls.generate(out, seed)
        # A figure, not a limit: the machine may be shared with a build, and a
        # test does not pass or fail on time.
        sys.stderr.write(f"\nglgen: full generation wall time {', '.join(f'{w:.2f}' for w in cls.walls)} s\n")

    @classmethod
    def generate(cls, out, seed="0", *extra):
        rc, _stdout, err, wall = run_glgen(build_args(out, *extra),
                                           env={"PYTHONHASHSEED": seed})
        if rc != 0 or err:
            raise AssertionError(f"glgen failed ({rc}):\n{err}")
        cls.walls.append(wall)

    def read(self, out, rel):
        with open(os.path.join(out, rel), "rb") as f:
            return f.read()

    def test_every_file_written(self):
        for out in self.out:
            self.assertEqual(all_files(out), GENERATED_FILES)
            for rel in GENERATED_FILES:
                self.assertGreater(os.path.getsize(os.path.join(out, rel)), 1000, rel)

    def test_runs_are_byte_identical(self):
        first, second = self.out
        self.assertEqual(all_files(first), all_files(second))
        for rel in all_files(first):
            with self.subTest(file=rel):
                a, b = self.read(first, rel), self.read(second, rel)
                if a != b:   # not assertEqual on megabytes: say where they part
                    at = next((i for i, (x, y) in enumerate(zip(a, b)) if x != y),
                              min(len(a), len(b)))
                    self.fail(f"{rel} differs from byte {at}: "
                              f"{a[at:at + 60]!r} vs {b[at:at + 60]!r}")

    def test_output_names_no_path(self):
        # The output must not depend on where the registry or the output lie.
        for rel in GENERATED_FILES:
            data = self.read(self.out[0], rel)
            self.assertNotIn(self.root.encode(), data, rel)
            for folder in (REGISTRY_DIR, SUPPLEMENTS_DIR):
                self.assertNotIn(os.path.abspath(folder).encode() + b"/", data, rel)

    def stats(self, out):
        """(inode, mtime) of every generated file: both change when a file is rewritten."""
        return {rel: (st.st_ino, st.st_mtime_ns)
                for rel in GENERATED_FILES for st in [os.stat(os.path.join(out, rel))]}

    def test_third_run_rewrites_nothing(self):
        # Files that already hold the output keep their inode and mtime, so
        # the build sees nothing new.
        out = self.out[0]
        before = self.stats(out)
        self.generate(out, "3")
        self.assertEqual(self.stats(out), before)
        self.assertEqual(all_files(out), GENERATED_FILES)   # no stray .tmp files

    def test_damaged_file_is_rewritten(self):
        out = self.out[1]
        damaged = os.path.join("include", "GL", "glxew.h")
        with open(os.path.join(out, damaged), "ab") as f:
            f.write(b"/* edited by hand */\n")
        before = self.stats(out)
        self.generate(out, "4")
        after = self.stats(out)
        self.assertEqual(all_files(out), GENERATED_FILES)
        for rel in GENERATED_FILES:
            with self.subTest(file=rel):
                self.assertEqual(self.read(out, rel), self.read(self.out[0], rel))
                self.assertEqual(before[rel] != after[rel], rel == damaged)

    def test_tracer_and_interposer_are_byte_identical(self):
        # The other two emitters, whose output follows the command and enum order too.
        outputs = []
        for seed in SEEDS:
            out = os.path.join(self.root, f"tools-{seed}")
            rc, _out, err, _wall = run_glgen(
                ["--registry"] + REGISTRY_FILES + ["--api", "gl", "--api", "glx", "--emit", "spyglass",
                                                   "--emit", "glremote", "--out-dir", out],
                env={"PYTHONHASHSEED": seed})
            self.assertEqual((rc, err), (0, ""))
            outputs.append({rel: self.read(out, rel) for rel in all_files(out)})
        self.assertEqual(sorted(outputs[0]), ["glr_entries.c", "glr_enums.h", "glr_gl_entries.c", "glr_types.h", "spy_enums.c",
                                              "spy_types.h", "spy_wrappers.c"])
        for rel in outputs[0]:
            with self.subTest(file=rel):
                self.assertTrue(outputs[0][rel] == outputs[1][rel], f"{rel} differs between runs")

    def test_dump_model_is_stable_json(self):
        dumps = []
        for seed in SEEDS:
            path = os.path.join(self.root, f"model-{seed}.json")
            rc, _out, err, _wall = run_glgen(["--registry"] + REGISTRY_FILES + ["--dump-model", path],
                                             env={"PYTHONHASHSEED": seed})
            self.assertEqual((rc, err), (0, ""))
            with open(path, "rb") as f:
                dumps.append(f.read())
        self.assertEqual(dumps[0], dumps[1])
        model = json.loads(dumps[0])
        self.assertEqual(model["files"], ["gl.xml", "glx.xml", "egl.xml", "osmesa.xml", "glew.xml"])
        begin = model["commands"]["glBegin"]
        self.assertEqual(begin["params"][0]["group"], "PrimitiveType")
        self.assertEqual(begin["loc"]["file"], "gl.xml")
        self.assertIn("GL_POINTS", model["enums"])
        self.assertIn("GL_ACTIVE_PROGRAM_EXT/gles2", model["enums"])
        self.assertIn("eglGetDisplay", model["commands"])
        self.assertTrue(any(f["name"] == "GL_VERSION_4_6" for f in model["features"]))


if __name__ == "__main__":
    unittest.main()
