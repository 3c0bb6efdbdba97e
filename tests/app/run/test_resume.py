"""Checkpoints and `vibrobox run --resume`: a run killed (SIGKILL) at several points leaves a data
file that opens and holds a checkpoint, or none; resumed, it gives data files and images
bit-identical to the uninterrupted run, and a movie with the same frames (the same bytes when the
checkpoints fall at the same frames). Ctrl-C or SIGTERM checkpoints and stops; a changed scene, a broken
partial file or an existing one on a fresh start is refused with a message.

Run by CTest with Debian's /usr/bin/python3; VIBROBOX names the binary.
"""
import os
import random
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

import h5py

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "data"))
import make_hostile  # noqa: E402

VIBROBOX = os.environ["VIBROBOX"]

# In the sanitizer build, LeakSanitizer's stop-the-world tracer now and then crashes as a process
# exits ("Tracer caught signal 11 ... LeakSanitizer has encountered a fatal error", a known fault
# of the tool: github.com/google/sanitizers/issues/1353), which this test's some 60 processes hit
# in CI. So they run without the leak check (AddressSanitizer and UBSan stay on); the resume
# paths are leak-checked by test_hostile.py (refusals and a full resume), test_sweep.py (a
# resumed case) and the checkpoint tests of the gtest binary.
ENV = dict(os.environ)
if "ASAN_OPTIONS" in ENV:
    ENV["ASAN_OPTIONS"] += ":detect_leaks=0"

# Two cells (their files must agree on the checkpoint), trajectory, statistics with phases,
# images taken during the run and one after it; a checkpoint every 12000 collisions over both cells.
SCENE = """
name = "ck"
[gas]
e = 0.8
seed = 5
[run]
collisions = 60000
warmup = 8000
snapshot_every = 400
[stats]
phase_bins = 4
[checkpoint]
every = 12000
[[cell]]
gas.N = 500
[[cell]]
gas.N = 300
drive.law = "biparabolic"
[[image]]
name = "shot"
phases = ["apogee"]
times = [400.0]
size = [160, 120]
[[image]]
name = "end"
phases = ["perigee"]
after = "run"
size = [160, 120]
"""

# A movie made across checkpoints, with a data file to hold them.
MOVIE_SCENE = """
name = "cm"
[gas]
N = 400
seed = 2
[run]
warmup = 4000
collisions = 4000
snapshot_every = 200
[checkpoint]
every = 400
[[movie]]
duration = 30.0
fps = 10
size = [160, 120]
camera = "side"
preset = "ultrafast"
"""


# A run on simulated time, sampled uniformly in time, stopping once converged if it gets there.
TIME_SCENE = """
name = "ct"
[gas]
N = 300
seed = 4
[drive]
law = "sine"
[run]
time = 3000.0
sampling = "time"
snapshot_dt = 2.0
warmup = 3000
until_converged = 0.001
[checkpoint]
every = 20000
"""

# An elastic gas at equilibrium that stops once steady (at about 100 collisions per ball, a fifth
# of its cap), checkpointed often: killed before that, resumed, it stops where it did.
CONVERGED_SCENE = """
name = "cv"
[gas]
N = 300
e = 1.0
[drive]
law = "static"
[run]
collisions = 150000
until_converged = 1.5
[data]
trajectory = false
[checkpoint]
every = 3000
"""


def vibrobox(*args):
    return subprocess.run([VIBROBOX, *args], capture_output=True, text=True, env=ENV)


def write(path, data):
    with open(path, "wb") as f:
        f.write(data)


def datasets(path):
    """Every dataset of a file, by name, as bytes with its shape and type."""
    out = {}
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset):
                value = obj[()]
                out[name] = (getattr(value, "shape", ()), str(getattr(value, "dtype", type(value))),
                             value.tobytes() if hasattr(value, "tobytes") else bytes(value))
        f.visititems(visit)
        out["/parameters/scene"] = f["parameters"].attrs["scene"]
    return out


def contents(folder):
    out = {}
    for n in os.listdir(folder):
        with open(os.path.join(folder, n), "rb") as f:
            out[n] = f.read()
    return out


def kill_at(scene, out, marker, sig=signal.SIGKILL, extra=()):
    """Runs the scene and sends sig once stderr shows marker; returns (returncode, stderr)."""
    p = subprocess.Popen([VIBROBOX, "run", scene, "--out", out, *extra], stderr=subprocess.PIPE, text=True, env=ENV)
    seen = []
    for line in p.stderr:
        seen.append(line)
        if marker in line:
            p.send_signal(sig)
            break
    rest = p.stderr.read()
    p.stderr.close()
    p.wait(timeout=120)
    return p.returncode, "".join(seen) + rest


class Resume(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.scene = os.path.join(cls.tmp.name, "ck.toml")
        with open(cls.scene, "w") as f:
            f.write(SCENE)
        cls.reference = os.path.join(cls.tmp.name, "reference")
        start = time.monotonic()
        r = vibrobox("run", cls.scene, "--out", cls.reference, "--quiet")
        cls.seconds = time.monotonic() - start
        assert r.returncode == 0, r.stderr
        cls.files = sorted(os.listdir(cls.reference))
        assert cls.files == ["ck-cell1.h5", "ck-cell2.h5", "end-perigee.png", "shot-apogee.png", "shot-t400.png"], cls.files

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def assert_same_as_reference(self, out):
        self.assertEqual(sorted(os.listdir(out)), self.files)
        for name in self.files:
            a, b = os.path.join(self.reference, name), os.path.join(out, name)
            if name.endswith(".h5"):
                da, db = datasets(a), datasets(b)
                self.assertEqual(sorted(da), sorted(db), name)
                differ = [k for k in da if da[k] != db[k]]
                self.assertEqual(differ, [], name)
            # The same bytes, data files included (written anew at the end, without checkpoints).
            with open(a, "rb") as fa, open(b, "rb") as fb:
                self.assertTrue(fa.read() == fb.read(), name + " differs from the uninterrupted run's")

    def assert_partial_files_hold_a_checkpoint(self, out):
        for cell in (1, 2):
            path = os.path.join(out, "ck-cell%d.partial.h5" % cell)
            with h5py.File(path, "r") as f:  # opens, as it is after the kill
                serials = sorted(int(n[1:]) for n in f["checkpoint"])
                self.assertTrue(1 <= len(serials) <= 2, serials)
                # The newest is whole, or, killed as HDF5 flushed it (its link written, its data
                # not), the one before is, and --resume reads that one (app/checkpoints.cpp).
                def whole(serial):
                    try:
                        return f["checkpoint/s%d/run.serial" % serial][0] == serial
                    except (KeyError, OSError):
                        return False
                self.assertTrue(whole(serials[-1]) or (len(serials) == 2 and whole(serials[0])), serials)

    def test_killed_at_several_points_resumes_bit_identically(self):
        # Markers in the progress lines: during the warm-up, early, middle and late in each
        # cell's run, and as the run ends (the files being finished).
        points = ["warm-up (cell 2):  50%", "run (cell 1):  10%", "run (cell 1):  60%",
                  "run (cell 2):  30%", "run (cell 2):  90%", "run (cell 2): 100%"]
        killed_mid_run = 0
        for point in points:
            with self.subTest(point=point):
                out = os.path.join(self.tmp.name, "kill-" + point.replace(" ", "_").replace("%", ""))
                code, err = kill_at(self.scene, out, point)
                self.assertIn(point, err)
                self.assertEqual(code, -signal.SIGKILL, err)
                names = os.listdir(out) if os.path.isdir(out) else []
                self.assertFalse([n for n in names if ".part-" in n and n.endswith(".h5")] and
                                 [n for n in names if n.endswith(".partial.h5")], names)
                if point.startswith("warm-up"):
                    self.assertEqual([n for n in names if n.endswith(".h5")], [])  # no file at all
                elif "ck-cell1.partial.h5" in names:
                    self.assert_partial_files_hold_a_checkpoint(out)
                    killed_mid_run += 1
                r = vibrobox("run", self.scene, "--out", out, "--resume", "--quiet")
                self.assertEqual(r.returncode, 0, r.stderr)
                self.assert_same_as_reference(out)
        self.assertGreaterEqual(killed_mid_run, 4)

    def test_killed_at_any_moment_leaves_a_checkpoint_or_no_file(self):
        # Moments drawn over the whole run (a fixed seed; where each lands depends on the machine,
        # and every outcome is checked: no data file, partial files with a checkpoint, or done).
        draw = random.Random(7)
        for trial in range(8):
            with self.subTest(trial=trial):
                out = os.path.join(self.tmp.name, "random-%d" % trial)
                p = subprocess.Popen([VIBROBOX, "run", self.scene, "--out", out, "--quiet"], env=ENV)
                time.sleep(draw.uniform(0.0, 1.1 * self.seconds))
                p.send_signal(signal.SIGKILL)
                code = p.wait(timeout=120)
                names = os.listdir(out) if os.path.isdir(out) else []
                if code == 0:
                    self.assert_same_as_reference(out)
                    continue
                self.assertEqual(code, -signal.SIGKILL)
                partials = [n for n in names if n.endswith(".partial.h5")]
                if "ck-cell1.h5" in names and "ck-cell2.h5" in names and not partials:
                    self.assert_same_as_reference(out)  # killed as it exited
                    continue
                if "ck-cell1.h5" not in names and "ck-cell2.h5" not in names:
                    if partials:
                        self.assert_partial_files_hold_a_checkpoint(out)
                    else:
                        self.assertEqual([n for n in names if n.endswith(".h5") and ".part-" not in n], [], names)
                # (Data files in place and partial files left: killed as it finished; --resume
                # finishes.)
                r = vibrobox("run", self.scene, "--out", out, "--resume", "--quiet")
                self.assertEqual(r.returncode, 0, r.stderr)
                self.assert_same_as_reference(out)

    def test_killed_twice_resumes_bit_identically(self):
        out = os.path.join(self.tmp.name, "twice")
        code, err = kill_at(self.scene, out, "run (cell 1):  30%")
        self.assertEqual(code, -signal.SIGKILL, err)
        # Killed again while resumed, before and after its first new checkpoint.
        for marker in ["resuming from checkpoint", "run (cell 2):  20%"]:
            p = subprocess.Popen([VIBROBOX, "run", self.scene, "--out", out, "--resume"],
                                 stderr=subprocess.PIPE, text=True, env=ENV)
            for line in p.stderr:
                if marker in line:
                    p.send_signal(signal.SIGKILL)
                    break
            p.stderr.close()
            self.assertEqual(p.wait(timeout=120), -signal.SIGKILL, marker)
            self.assert_partial_files_hold_a_checkpoint(out)
        r = vibrobox("run", self.scene, "--out", out, "--resume", "--quiet")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assert_same_as_reference(out)

    def test_ctrl_c_or_sigterm_checkpoints_and_the_run_resumes(self):
        # SIGTERM is what Slurm sends at a job's time limit.
        # The message prints the command that resumes the run, every --set with it, quoted for a
        # shell; run as printed, it resumes (a --set that does not change the scene, with a space).
        import shlex
        for sig, code_expected in [(signal.SIGINT, 130), (signal.SIGTERM, 143)]:
            with self.subTest(signal=sig):
                out = os.path.join(self.tmp.name, "stopped %d" % sig)
                sets = ["--set", "checkpoint.every = 6000", "--set", "checkpoint.minutes=0"]
                code, err = kill_at(self.scene, out, "run (cell 1):  40%", sig, sets)
                self.assertEqual(code, code_expected, err)
                lines = err.splitlines()
                said = [lines[k + 1].strip() for k, line in enumerate(lines[:-1]) if line.endswith("continue with")]
                self.assertEqual(len(said), 1, err)
                words = shlex.split(said[0])
                self.assertEqual(words, ["vibrobox", "run", self.scene, "--resume", "--out", out, *sets], said[0])
                self.assert_partial_files_hold_a_checkpoint(out)
                r = subprocess.run([VIBROBOX, *words[1:]], capture_output=True, text=True, env=ENV)
                self.assertEqual(r.returncode, 0, r.stderr)
                self.assertIn("resuming from checkpoint", r.stderr)
                self.assert_same_as_reference(out)

    def test_refusals_leave_the_partial_files_as_they_are(self):
        out = os.path.join(self.tmp.name, "refusals")
        code, err = kill_at(self.scene, out, "run (cell 1):  50%")
        self.assertEqual(code, -signal.SIGKILL, err)
        before = contents(out)
        # A fresh start over an interrupted run.
        r = vibrobox("run", self.scene, "--out", out, "--quiet")
        self.assertEqual(r.returncode, 1)
        self.assertIn("ck-cell1.partial.h5 exists: an interrupted run; continue it with --resume", r.stderr)
        # Another scene.
        r = vibrobox("run", self.scene, "--out", out, "--resume", "--quiet", "--set", "gas.e=0.7")
        self.assertEqual(r.returncode, 1)
        self.assertIn("was written for another scene (cell.1.gas.e = 0.8 in the file, 0.7 now)", r.stderr)
        r = vibrobox("run", self.scene, "--out", out, "--resume", "--quiet", "--set", "drive.law=sine")
        self.assertEqual(r.returncode, 1)
        self.assertIn("(cell.1.drive.law = 'sawtooth' in the file, 'sine' now)", r.stderr)
        self.assertTrue(before == contents(out), "a refusal changed the partial files")
        # The checkpoint interval is not part of the scene: changed, the run resumes.
        r = vibrobox("run", self.scene, "--out", out, "--resume", "--quiet", "--set", "checkpoint.every=5000")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assert_same_as_reference(out)
        # With --force a fresh start is taken over a partial file.
        code, _ = kill_at(self.scene, out + "2", "run (cell 2):  50%")
        r = vibrobox("run", self.scene, "--out", out + "2", "--quiet", "--force")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assert_same_as_reference(out + "2")

    def test_broken_partial_files_are_refused(self):
        out = os.path.join(self.tmp.name, "broken")
        code, err = kill_at(self.scene, out, "run (cell 2):  50%")
        self.assertEqual(code, -signal.SIGKILL, err)
        good = os.path.join(self.tmp.name, "good.partial.h5")
        shutil.copy(os.path.join(out, "ck-cell2.partial.h5"), good)

        def edit(change):
            shutil.copy(good, os.path.join(out, "ck-cell2.partial.h5"))
            with h5py.File(os.path.join(out, "ck-cell2.partial.h5"), "r+") as f:
                change(f)

        def last(f):
            return "checkpoint/" + sorted(f["checkpoint"], key=lambda n: int(n[1:]))[-1]

        def replace(key, fn, newest_only=False):
            def change(f):
                for name in [last(f)] if newest_only else ["checkpoint/" + n for n in f["checkpoint"]]:
                    g = f[name]
                    value = fn(g[key][()])
                    del g[key]
                    g[key] = value
            return change

        def truncate(fraction):
            # Of the bytes HDF5 uses: a killed run's file goes on past them (see make_hostile.py).
            data = make_hostile.bytes_to_end_of_hdf5(good, self.tmp.name)
            write(os.path.join(out, "ck-cell2.partial.h5"), data[: int(len(data) * fraction)])

        cases = {
            "truncated": lambda: truncate(0.5),
            "truncated header": lambda: truncate(0.001),
            "no checkpoint": lambda: edit(lambda f: f.__delitem__("checkpoint")),
            "a key missing": lambda: edit(lambda f: [f["checkpoint/" + n].__delitem__("kernel.v") for n in f["checkpoint"]]),
            "NaN velocities": lambda: edit(replace("kernel.v", lambda v: v * float("nan"))),
            "a short array": lambda: edit(replace("kernel.r", lambda r: r[:-3])),
            "links out of range": lambda: edit(replace("kernel.grid.head", lambda h: h + 10 ** 9)),
            "stats cut": lambda: edit(replace("stats.pdf_starts", lambda s: s[:-1])),
            "fewer frames than the checkpoint": lambda: edit(replace("cell.frames", lambda n: n + 10 ** 6)),
            "another format": lambda: edit(replace("run.format", lambda n: n + 1)),
            "not HDF5": lambda: write(os.path.join(out, "ck-cell2.partial.h5"), b"no\n"),
        }
        for name, make in cases.items():
            with self.subTest(case=name):
                make()
                r = vibrobox("run", self.scene, "--out", out, "--resume", "--quiet")
                self.assertEqual(r.returncode, 1, name + ": " + r.stderr)
                self.assertIn("cannot resume from", r.stderr, name)
                self.assertIn("ck-cell", r.stderr, name)
                self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)
        # The newest checkpoint unreadable (of another format), the one before is taken.
        keep1 = os.path.join(self.tmp.name, "good1.partial.h5")
        shutil.copy(os.path.join(out, "ck-cell1.partial.h5"), keep1)
        edit(replace("run.format", lambda n: n + 1, newest_only=True))
        r = vibrobox("run", self.scene, "--out", out, "--resume")
        self.assertEqual(r.returncode, 0, r.stderr)
        with h5py.File(good, "r") as f:
            newest = max(int(n[1:]) for n in f["checkpoint"])
        self.assertIn("resuming from checkpoint %d " % (newest - 1), r.stderr)
        self.assert_same_as_reference(out)
        # Put back as it was, it resumes from the newest.
        for n in os.listdir(out):
            os.remove(os.path.join(out, n))
        shutil.copy(keep1, os.path.join(out, "ck-cell1.partial.h5"))
        shutil.copy(good, os.path.join(out, "ck-cell2.partial.h5"))
        r = vibrobox("run", self.scene, "--out", out, "--resume")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("resuming from checkpoint %d " % newest, r.stderr)
        self.assert_same_as_reference(out)

    def test_killed_between_putting_the_data_files_in_place(self):
        # The state such a kill leaves: every data file in place, a partial file not yet removed
        # (its last checkpoint made after the run). --resume removes it and simulates nothing.
        killed = os.path.join(self.tmp.name, "between-killed")
        code, err = kill_at(self.scene, killed, "vibrobox: statistics (cell 1) from")
        self.assertEqual(code, -signal.SIGKILL, err)
        out = os.path.join(self.tmp.name, "between")
        shutil.copytree(self.reference, out)
        shutil.copy(os.path.join(killed, "ck-cell2.partial.h5"), out)
        r = vibrobox("run", self.scene, "--out", out, "--resume")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("the run had completed; removed", r.stderr)
        self.assertNotIn("run (cell", r.stderr)
        self.assert_same_as_reference(out)

    def test_checkpoints_do_not_change_the_data_files(self):
        out = os.path.join(self.tmp.name, "no-checkpoints")
        r = vibrobox("run", self.scene, "--out", out, "--quiet", "--set", "checkpoint.every=0",
                     "--set", "checkpoint.minutes=0")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assert_same_as_reference(out)

    def test_resume_without_a_partial_file_runs_from_the_start(self):
        out = os.path.join(self.tmp.name, "fresh")
        r = vibrobox("run", self.scene, "--out", out, "--resume")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("running from the start", r.stderr)
        self.assert_same_as_reference(out)


class OneScene(unittest.TestCase):
    def run_reference(self, tmp, name, text):
        """Writes the scene into tmp and runs it uninterrupted into tmp/ref."""
        scene = os.path.join(tmp, name + ".toml")
        with open(scene, "w") as f:
            f.write(text)
        ref = os.path.join(tmp, "ref")
        r = vibrobox("run", scene, "--out", ref, "--quiet")
        self.assertEqual(r.returncode, 0, r.stderr)
        return scene, ref


class TimeResume(OneScene):
    def test_a_run_on_time_resumes_bit_identically(self):
        with tempfile.TemporaryDirectory() as tmp:
            scene, ref = self.run_reference(tmp, "ct", TIME_SCENE)
            for point in ["run:  30%", "run:  70%"]:
                out = os.path.join(tmp, point[-3:-1])
                code, err = kill_at(scene, out, point)
                self.assertEqual(code, -signal.SIGKILL, err)
                r = vibrobox("run", scene, "--out", out, "--resume", "--quiet")
                self.assertEqual(r.returncode, 0, r.stderr)
                with open(os.path.join(ref, "ct.h5"), "rb") as a, open(os.path.join(out, "ct.h5"), "rb") as b:
                    self.assertTrue(a.read() == b.read(), point)


class ConvergedResume(OneScene):
    def test_a_run_stopped_once_steady_resumes_to_the_same_stop(self):
        with tempfile.TemporaryDirectory() as tmp:
            scene, ref = self.run_reference(tmp, "cv", CONVERGED_SCENE)
            with h5py.File(os.path.join(ref, "cv.h5"), "r") as f:
                self.assertEqual(f["stats"].attrs["steady"], 1)
                stopped = f["run"].attrs["collisions"]
                self.assertLess(stopped, 150000 / 2)
            out = os.path.join(tmp, "killed")
            code, err = kill_at(scene, out, "run:  10%")
            self.assertEqual(code, -signal.SIGKILL, err)
            self.assertNotIn("converged", err)
            r = vibrobox("run", scene, "--out", out, "--resume")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("vibrobox: converged", r.stderr)
            with open(os.path.join(ref, "cv.h5"), "rb") as a, open(os.path.join(out, "cv.h5"), "rb") as b:
                self.assertTrue(a.read() == b.read())


class MovieResume(OneScene):
    def test_a_movie_killed_midway_resumes_at_the_next_frame(self):
        with tempfile.TemporaryDirectory() as tmp:
            scene, ref = self.run_reference(tmp, "cm", MOVIE_SCENE)
            out = os.path.join(tmp, "out")
            code, err = kill_at(scene, out, "movie:  50%")
            self.assertEqual(code, -signal.SIGKILL, err)
            names = sorted(os.listdir(out))
            self.assertIn("cm.partial.h5", names)
            self.assertTrue([n for n in names if n.startswith("cm.partial-") and n.endswith(".mp4")], names)
            self.assertNotIn("cm.mp4", names)
            r = vibrobox("run", scene, "--out", out, "--resume", "--quiet")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertEqual(sorted(os.listdir(out)), ["cm.h5", "cm.mp4"])
            # The same checkpoints, so the same segments: the same bytes, 300 frames.
            with open(os.path.join(ref, "cm.mp4"), "rb") as a, open(os.path.join(out, "cm.mp4"), "rb") as b:
                self.assertEqual(a.read(), b.read())
            probe = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-show_entries",
                                    "stream=nb_read_frames", "-of", "csv=p=0", os.path.join(out, "cm.mp4")],
                                   capture_output=True, text=True, check=True)
            self.assertEqual(int(probe.stdout.strip()), 300)
            da, db = datasets(os.path.join(ref, "cm.h5")), datasets(os.path.join(out, "cm.h5"))
            self.assertEqual([k for k in da if da[k] != db.get(k)], [])
            with open(os.path.join(ref, "cm.h5"), "rb") as a, open(os.path.join(out, "cm.h5"), "rb") as b:
                self.assertTrue(a.read() == b.read())


if __name__ == "__main__":
    unittest.main()
