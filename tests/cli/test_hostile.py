"""Every command that reads a data file, on every hostile file of the corpus (made by
tests/data/make_hostile.py): a non-zero exit, a message on stderr, never a signal. `run --resume`
gets every file of the corpus, and every broken partial file, as its partial file.

Run by CTest with Debian's /usr/bin/python3; VIBROBOX names the binary, SOURCE the source tree.
"""
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import unittest

VIBROBOX = os.environ["VIBROBOX"]
SOURCE = os.environ["SOURCE"]


# The interrupted run whose partial file the partial corpus is made from, and that every
# `run --resume` below tries to continue.
RESUMED = ["--set", "run.collisions=60000", "--set", "run.warmup=0", "--set", "checkpoint.every=5000", "--quiet"]


def interrupted_run(out):
    """Runs minimal.toml and kills it (SIGKILL) halfway; returns its partial file."""
    scene = os.path.join(SOURCE, "tests/data/minimal.toml")
    p = subprocess.Popen([VIBROBOX, "run", scene, "--out", out] + RESUMED[:-1], stderr=subprocess.PIPE, text=True)
    for line in p.stderr:
        if "run:  50%" in line:
            p.send_signal(signal.SIGKILL)
            break
    p.stderr.close()
    assert p.wait(timeout=120) == -signal.SIGKILL
    return os.path.join(out, "default.partial.h5")


class Hostile(unittest.TestCase):
    def test_every_reading_command_on_every_hostile_file(self):
        with tempfile.TemporaryDirectory() as tmp:
            r = subprocess.run([VIBROBOX, "run", os.path.join(SOURCE, "tests/data/minimal.toml"), "--out", tmp,
                                "--quiet", "--set", "run.collisions=3000", "--set", "run.warmup=0"],
                               capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stderr)
            good = os.path.join(tmp, "default.h5")
            corpus = os.path.join(tmp, "hostile")
            partial = interrupted_run(os.path.join(tmp, "interrupted"))
            names = subprocess.run([sys.executable, os.path.join(SOURCE, "tests/data/make_hostile.py"), good, corpus,
                                    partial], capture_output=True, text=True, check=True).stdout.split()
            partials = [n for n in names if n.startswith("partial_")]
            names = [n for n in names if not n.startswith("partial_")]
            self.assertGreaterEqual(len(partials), 20)
            self.assertGreaterEqual(len(names), 20)
            commands = [["stats"], ["plot", "--figure", "fig4a", "--out", os.path.join(tmp, "figs"), "--force"],
                        ["plot", "--figure", "phase_pdf_vz", "--format", "mp4", "--out", os.path.join(tmp, "figs"),
                         "--force"],
                        ["thumbs", "--out", os.path.join(tmp, "thumbs"), "--force"]]
            for name in names:
                path = os.path.join(corpus, name)
                for cmd in commands:
                    args = [VIBROBOX, cmd[0], path] + cmd[1:]
                    r = subprocess.run(args, capture_output=True, text=True, timeout=60)
                    # Files that keep enough intact may still be drawn by some commands (a missing
                    # trajectory does not stop `stats`); what none may do is crash or say nothing.
                    self.assertGreaterEqual(r.returncode, 0, "%s %s: killed by signal %d" % (cmd[0], name, -r.returncode))
                    if r.returncode != 0:
                        self.assertTrue(r.stderr.strip(), "%s %s: no message" % (cmd[0], name))
                        self.assertNotIn("terminate called", r.stderr, (cmd[0], name))
                        self.assertNotIn("Assertion", r.stderr, (cmd[0], name))
            # run --resume, with each file as the partial file of the interrupted run: refused
            # (a data file holds no checkpoint, a broken partial file is broken), naming it.
            resume_dir = os.path.join(tmp, "resume")
            for name in names + partials:
                shutil.rmtree(resume_dir, ignore_errors=True)
                os.makedirs(resume_dir)
                shutil.copy(os.path.join(corpus, name), os.path.join(resume_dir, "default.partial.h5"))
                r = subprocess.run([VIBROBOX, "run", os.path.join(SOURCE, "tests/data/minimal.toml"), "--out",
                                    resume_dir, "--resume"] + RESUMED, capture_output=True, text=True, timeout=120)
                self.assertEqual(r.returncode, 1, (name, r.stderr))
                self.assertIn("cannot resume from " + os.path.join(resume_dir, "default.partial.h5"), r.stderr, name)
                self.assertEqual(len(r.stderr.strip().splitlines()), 1, (name, r.stderr))
                self.assertNotIn("default.h5", os.listdir(resume_dir), name)
            # The good partial file itself resumes.
            shutil.rmtree(resume_dir)
            os.makedirs(resume_dir)
            shutil.copy(partial, os.path.join(resume_dir, "default.partial.h5"))
            r = subprocess.run([VIBROBOX, "run", os.path.join(SOURCE, "tests/data/minimal.toml"), "--out", resume_dir,
                                "--resume"] + RESUMED, capture_output=True, text=True, timeout=120)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertEqual(os.listdir(resume_dir), ["default.h5"])
            # Broken for every command, or for what a command reads: refused, naming the file.
            everywhere = ["not_hdf5.h5", "truncated_00.h5", "truncated_50.h5", "not_h5md.h5", "newer_version.h5"]
            refused = [(c, n) for c in commands for n in everywhere]
            refused += [(c, n) for c in commands[:3] for n in ["nan_axis.h5", "missing_stats.h5", "negative_counts.h5",
                                                               "wrong_shape_z.h5", "wrong_type_profile.h5",
                                                               "negative_overflow.h5", "wrong_shape_overflow.h5",
                                                               "infinite_speed_axis.h5", "short_window_edges.h5",
                                                               "unordered_window_edges.h5"]]
            refused += [(commands[3], n) for n in ["nan_positions.h5", "missing_positions.h5", "wrong_shape_positions.h5"]]
            for cmd, name in refused:
                r = subprocess.run([VIBROBOX, cmd[0], os.path.join(corpus, name)] + cmd[1:],
                                   capture_output=True, text=True, timeout=60)
                self.assertIn(r.returncode, (1, 2), (cmd[0], name, r.stderr))
                self.assertIn(name, r.stderr, (cmd[0], name))

    def test_the_verdicts_counts_are_read_up_to_1000_and_whole(self):
        # /stats' steady_checks and steady_checks_held are counts in [0, 1000]: read at either
        # end, refused one past it or between two whole numbers, naming the attribute.
        import h5py
        with tempfile.TemporaryDirectory() as tmp:
            r = subprocess.run([VIBROBOX, "run", os.path.join(SOURCE, "tests/data/minimal.toml"), "--out", tmp,
                                "--quiet", "--set", "run.collisions=3000", "--set", "run.warmup=0",
                                "--set", "data.trajectory=false"], capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stderr)
            path = os.path.join(tmp, "default.h5")
            for name in ("steady_checks", "steady_checks_held"):
                for value, ok in ((1000.0, True), (0.0, True), (1001.0, False), (-1.0, False), (2.5, False)):
                    with h5py.File(path, "r+") as f:
                        kept = f["stats"].attrs[name]
                        f["stats"].attrs[name] = value
                    r = subprocess.run([VIBROBOX, "stats", path], capture_output=True, text=True, timeout=60)
                    with h5py.File(path, "r+") as f:
                        f["stats"].attrs[name] = kept
                    if ok:
                        self.assertEqual(r.returncode, 0, (name, value, r.stderr))
                    else:
                        self.assertEqual(r.returncode, 1, (name, value, r.stderr))
                        self.assertIn(name + " is not a count in [0, 1000]", r.stderr)

    def test_files_from_before_the_overflow_was_kept_still_read(self):
        # Data files without /stats/pdf_*/overflow (vibrobox before it counted the balls beyond
        # the speed range): read as no overflow, drawn and summarised.
        import h5py
        with tempfile.TemporaryDirectory() as tmp:
            r = subprocess.run([VIBROBOX, "run", os.path.join(SOURCE, "tests/data/minimal.toml"), "--out", tmp,
                                "--quiet", "--set", "run.collisions=3000", "--set", "run.warmup=0",
                                "--set", "stats.phase_bins=4", "--set", "data.trajectory=false"],
                               capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stderr)
            path = os.path.join(tmp, "default.h5")
            with h5py.File(path, "r+") as f:
                for g in ["stats/pdf_vz", "stats/pdf_vx", "stats/pdf_vy", "stats/phase/pdf_vz"]:
                    del f[g + "/overflow"]
            for cmd in [["stats"], ["plot", "--figure", "fig4a", "--out", tmp, "--force"],
                        ["plot", "--figure", "phase_pdf_vz", "--format", "mp4", "--out", tmp, "--force"]]:
                r = subprocess.run([VIBROBOX, cmd[0], path] + cmd[1:], capture_output=True, text=True, timeout=60)
                self.assertEqual(r.returncode, 0, (cmd, r.stderr))


if __name__ == "__main__":
    unittest.main()
