"""Every command that reads a data file, on every hostile file of the corpus (made by
tests/data/make_hostile.py): a non-zero exit, a message on stderr, never a signal.

Run by CTest with Debian's /usr/bin/python3; VIBROBOX names the binary, SOURCE the source tree.
"""
import os
import subprocess
import sys
import tempfile
import unittest

VIBROBOX = os.environ["VIBROBOX"]
SOURCE = os.environ["SOURCE"]


class Hostile(unittest.TestCase):
    def test_every_reading_command_on_every_hostile_file(self):
        with tempfile.TemporaryDirectory() as tmp:
            r = subprocess.run([VIBROBOX, "run", os.path.join(SOURCE, "tests/data/minimal.toml"), "--out", tmp,
                                "--quiet", "--set", "run.collisions=3000", "--set", "run.warmup=0"],
                               capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stderr)
            good = os.path.join(tmp, "default.h5")
            corpus = os.path.join(tmp, "hostile")
            names = subprocess.run([sys.executable, os.path.join(SOURCE, "tests/data/make_hostile.py"), good, corpus],
                                   capture_output=True, text=True, check=True).stdout.split()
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
            # Broken for every command, or for what a command reads: refused, naming the file.
            everywhere = ["not_hdf5.h5", "truncated_00.h5", "truncated_50.h5", "not_h5md.h5", "newer_version.h5"]
            refused = [(c, n) for c in commands for n in everywhere]
            refused += [(c, n) for c in commands[:3] for n in ["nan_axis.h5", "missing_stats.h5", "negative_counts.h5",
                                                               "wrong_shape_z.h5", "wrong_type_profile.h5"]]
            refused += [(commands[3], n) for n in ["nan_positions.h5", "missing_positions.h5", "wrong_shape_positions.h5"]]
            for cmd, name in refused:
                r = subprocess.run([VIBROBOX, cmd[0], os.path.join(corpus, name)] + cmd[1:],
                                   capture_output=True, text=True, timeout=60)
                self.assertIn(r.returncode, (1, 2), (cmd[0], name, r.stderr))
                self.assertIn(name, r.stderr, (cmd[0], name))


if __name__ == "__main__":
    unittest.main()
