"""volren under faults: no partial output, clean interrupts, dead ranks.

Usage: fault_test.py MPIRUN VOLREN  (run by ctest, labels unit and mpi)

- an output past a file-size limit (RLIMIT_FSIZE, as a full disk) is an
  error, and neither the output nor a temporary is left (an existing file
  keeps its old contents);
- SIGINT during a long --frames run ends it between frames: exit 130, one
  line saying how many frames finished, and every finished frame written;
- a rank killed mid-run ends every other rank within 30 s.
"""
import glob
import os
import resource
import signal
import subprocess
import sys
import tempfile
import time
import unittest

MPIRUN = VOLREN = None
MPI_FLAGS = ["--allow-run-as-root", "--oversubscribe"]
SCENE = ["--synthetic", "marschner-lobb", "--synthetic-size", "32", "--size", "128x128"]


def limit_file_size(limit):
    return lambda: resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))


def wait_for(predicate, seconds):
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        if predicate():
            return True
        time.sleep(0.05)
    return False


class FaultTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory(prefix="volren-fault-")
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def leftovers(self):
        return glob.glob(os.path.join(self.dir, "*.partial-*"))

    def test_output_past_a_file_size_limit_leaves_nothing(self):
        for flag, name in (("-o", "big.png"), ("--nrrd", "big.nrrd")):
            with self.subTest(flag=flag):
                out = os.path.join(self.dir, name)
                r = subprocess.run([VOLREN, *SCENE, flag, out], capture_output=True, text=True, timeout=60,
                                   preexec_fn=limit_file_size(100))
                self.assertNotEqual(r.returncode, 0)
                lines = r.stderr.strip().splitlines()
                self.assertEqual(len(lines), 1, r.stderr)
                self.assertRegex(lines[0], r"^volren: error: .*" + name + r": cannot write")
                self.assertFalse(os.path.exists(out))
                self.assertEqual(self.leftovers(), [])

    def test_a_failed_write_keeps_the_old_file(self):
        out = os.path.join(self.dir, "kept.png")
        with open(out, "wb") as f:
            f.write(b"old contents")
        r = subprocess.run([VOLREN, *SCENE, "-o", out], capture_output=True, text=True, timeout=60,
                           preexec_fn=limit_file_size(100))
        self.assertNotEqual(r.returncode, 0)
        with open(out, "rb") as f:
            self.assertEqual(f.read(), b"old contents")
        self.assertEqual(self.leftovers(), [])

    def test_an_output_is_written_whole_with_the_usual_permissions(self):
        out = os.path.join(self.dir, "fine.png")
        r = subprocess.run([VOLREN, *SCENE, "-o", out], capture_output=True, text=True, timeout=60)
        self.assertEqual(r.returncode, 0, r.stderr)
        mask = os.umask(0)
        os.umask(mask)
        self.assertEqual(os.stat(out).st_mode & 0o777, 0o666 & ~mask)
        self.assertEqual(self.leftovers(), [])

    def interrupt_long_run(self, cmd, pattern, sig=signal.SIGINT):
        p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        try:
            self.assertTrue(wait_for(lambda: len(glob.glob(pattern)) >= 2, 60), "two frames within 60 s")
            p.send_signal(sig)
            _, err = p.communicate(timeout=30)
        finally:
            p.kill()
        return p.returncode, err

    def expect_finished_frames_written(self, err, pattern):
        lines = [line for line in err.splitlines() if line.startswith("volren:")]
        self.assertEqual(len(lines), 1, err)
        finished = int(lines[0].split("interrupted: ")[1].split(" of ")[0])
        self.assertGreaterEqual(finished, 2)
        files = sorted(glob.glob(pattern))
        self.assertEqual(len(files), finished)
        for path in files:
            with open(path, "rb") as f:
                data = f.read()
            self.assertTrue(data.startswith(b"\x89PNG") and data.endswith(b"IEND\xaeB`\x82"), path)
        self.assertEqual(self.leftovers(), [])

    def test_sigint_ends_a_long_run_between_frames(self):
        pattern = os.path.join(self.dir, "f_%05d.png")
        for sig in (signal.SIGINT, signal.SIGTERM):
            with self.subTest(signal=sig.name):
                for old in glob.glob(os.path.join(self.dir, "f_*.png")):
                    os.remove(old)
                code, err = self.interrupt_long_run([VOLREN, *SCENE, "--frames", "100000", "-o", pattern],
                                                    os.path.join(self.dir, "f_*.png"), sig)
                self.assertEqual(code, 128 + sig, err)
                self.assertRegex(err, r"volren: interrupted: \d+ of 100000 frames finished, each written")
                self.expect_finished_frames_written(err, os.path.join(self.dir, "f_*.png"))

    def three_ranks_then(self, act):
        """Starts a long run on 3 ranks, then act(mpirun, rank pids); checks
        that every rank ends within 30 s. Returns mpirun's stderr."""
        p = subprocess.Popen([MPIRUN, *MPI_FLAGS, "-np", "3", VOLREN, *SCENE, "--frames", "1000000"],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        try:
            ranks = []
            self.assertTrue(wait_for(lambda: len(ranks_of(p.pid, ranks)) == 3, 60), "three ranks start")
            time.sleep(1.0)
            act(p, ranks)
            start = time.monotonic()
            _, err = p.communicate(timeout=30)
            self.assertLess(time.monotonic() - start, 30)
            self.assertNotEqual(p.returncode, 0)
            gone = lambda: all(not os.path.exists(f"/proc/{pid}") or "zombie" in state_of(pid) for pid in ranks)
            self.assertTrue(wait_for(gone, 10), "every rank has ended")
            return err
        finally:
            p.kill()

    def test_sigint_under_mpirun_ends_every_rank(self):
        # Ctrl-C at the terminal: mpirun passes SIGINT on, and the ranks stop together.
        err = self.three_ranks_then(lambda mpirun, ranks: mpirun.send_signal(signal.SIGINT))
        self.assertRegex(err, r"volren: interrupted: \d+ of 1000000 frames finished")

    def test_a_killed_rank_ends_every_other_rank(self):
        self.three_ranks_then(lambda mpirun, ranks: os.kill(ranks[1], signal.SIGKILL))


def ranks_of(parent, found):
    """Fills `found` with the pids of volren processes below `parent`."""
    found.clear()
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                with open(f"/proc/{entry}/stat") as f:
                    fields = f.read().rsplit(")", 1)[1].split()
                with open(f"/proc/{entry}/comm") as f:
                    comm = f.read().strip()
            except OSError:
                continue
            if int(fields[1]) == parent and comm == "volren":
                found.append(int(entry))
    return found


def state_of(pid):
    try:
        with open(f"/proc/{pid}/status") as f:
            return f.read()
    except OSError:
        return "zombie"


if __name__ == "__main__":
    MPIRUN, VOLREN = sys.argv[1], sys.argv[2]
    del sys.argv[1:3]
    unittest.main(verbosity=2)
