"""Scenes at the extremes end: refused by `check`, stopped by the watchdog with one message naming
the key that changes it, or stopped by a signal within a second whatever the gas does. Each run
is bounded by a wall-clock limit here (a hang fails the test) and by CTest's TIMEOUT.

Run by CTest with Debian's /usr/bin/python3; VIBROBOX names the binary, SOURCE the source tree.
"""
import json
import os
import signal
import subprocess
import tempfile
import time
import unittest

import h5py
import numpy as np

VIBROBOX = os.environ["VIBROBOX"]
SOURCE = os.environ["SOURCE"]
LIMIT = 120  # seconds: far beyond what each run needs; past it, the run hangs


def vibrobox(*args):
    return subprocess.run([VIBROBOX, *args], capture_output=True, text=True, timeout=LIMIT)


def scene(name):
    return os.path.join(SOURCE, "scenes", name + ".toml")


def one_line(test, r):
    lines = r.stderr.strip().splitlines()
    test.assertEqual(len(lines), 1, r.stderr)
    return lines[0]


class Refused(unittest.TestCase):
    def test_single_ball_with_a_collision_counted_warm_up(self):
        # The issue's reproducer: fig4's warm-up counts collisions, a single ball makes none.
        with tempfile.TemporaryDirectory() as tmp:
            r = vibrobox("run", scene("fig4"), "--out", tmp, "--set", "gas.N=1", "--set", "run.collisions=0",
                         "--set", "run.time=1000", "--set", "run.sampling=time")
            self.assertEqual(r.returncode, 2, r.stderr)
            self.assertIn("run.warmup = 120000", one_line(self, r))
            self.assertEqual(os.listdir(tmp), [])

    def test_no_resting_guard_on_an_inelastic_moving_wall(self):
        with tempfile.TemporaryDirectory() as tmp:
            r = vibrobox("run", scene("sine"), "--out", tmp, "--set", "gas.N=1", "--set", "gas.e_wall=0.3",
                         "--set", "gas.wall_rest_speed=0", "--set", "run.time=400", "--set", "run.sampling=time")
            self.assertEqual(r.returncode, 2, r.stderr)
            self.assertIn("gas.wall_rest_speed = 0", one_line(self, r))
        # An elastic moving wall is accepted without the guard; a fixed one has no guard to set.
        r = vibrobox("check", scene("sine"), "--set", "gas.wall_rest_speed=0")
        self.assertEqual(r.returncode, 0, r.stderr)
        r = vibrobox("check", scene("sine"), "--set", "gas.wall_rest_speed=0", "--set", "drive.law=static")
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("applies to moving walls", one_line(self, r))


class Stopped(unittest.TestCase):
    def test_zeno_cascade_on_a_wall_keeps_the_checkpoint(self):
        # A guard too weak to matter: bounces shrink to nothing, the clock stops.
        with tempfile.TemporaryDirectory() as tmp:
            r = vibrobox("run", scene("sine"), "--out", tmp, "--set", "gas.e_wall=0.3",
                         "--set", "gas.wall_rest_speed=1e-300", "--set", "run.warmup=0")
            self.assertEqual(r.returncode, 1, r.stderr)
            line = r.stderr.strip().splitlines()[-1]
            for words in ("stopped during the run", "lower wall", "gas.wall_rest_speed = 1e-300"):
                self.assertIn(words, line)
            # A guard of 1e-300 sets its hops below the clock's resolution: the Zeno stop comes
            # first (the ride's cap is then 2^23 hops; it came first in a clang build when the
            # cap was 2^18): either names the wall and the key.
            self.assertTrue("Zeno cascade" in line or "hops too often" in line, line)
            self.assertEqual(sum("error" in l for l in r.stderr.splitlines()), 1, r.stderr)
            # What was computed so far: the partial file with its checkpoint, finite and inside.
            self.assertEqual(sorted(os.listdir(tmp)), ["sine.partial.h5"])
            with h5py.File(os.path.join(tmp, "sine.partial.h5"), "r") as f:
                self.assertIn("checkpoint", f)
                if "particles" in f:
                    self.assertTrue(np.isfinite(f["particles/all/position/value"][()]).all())

    def test_a_small_guard_rides_through(self):
        # A ball resting on the bi-parabola makes up to ΔW / (2 wall_rest_speed) hops a ride, ΔW =
        # 4 V_e the range of the wall's speed, and the ride watchdog's cap scales with it
        # (sim/stall.h). The run (BP Nsym, N = 4500, e = 0.5, e_wall = 0.05, a guard of
        # 5e-6 V_e: rides of up to 4e5 hops) was stopped at t = 2.78 by a fixed cap of 2^18 hops.
        with tempfile.TemporaryDirectory() as tmp:
            r = vibrobox("run", scene("biparabolic"), "--out", tmp, "--set", "gas.N=4500", "--set", "gas.e=0.5",
                         "--set", "gas.e_wall=0.05", "--set", "gas.wall_rest_speed=5e-6", "--set",
                         "drive.asymmetry=0.25", "--set", "run.collisions=0", "--set", "run.time=4", "--set",
                         "run.sampling=time", "--set", "data.trajectory=false", "--set", "data.stats=false",
                         "--set", "run.warmup=0")
            self.assertEqual(r.returncode, 0, r.stderr)
            line = r.stderr.strip().splitlines()[-1]
            self.assertIn("t = 4.0", line)
            guarded = int(line.split("the resting-contact guard acted ")[1].split()[0])
            self.assertGreater(guarded, 2 ** 18, line)

    def test_a_guard_below_the_clocks_resolution_stops(self):
        # With 1e-300 the hops fall below the clock's resolution: the clock stops and the ride
        # cannot end. Its cap is the clamp, 2^23 hops; the Zeno watchdog's 2^20 events come
        # first. Either names the wall and the key.
        with tempfile.TemporaryDirectory() as tmp:
            r = vibrobox("run", scene("biparabolic"), "--out", tmp, "--quiet", "--set", "gas.e_wall=0.5",
                         "--set", "gas.wall_rest_speed=1e-300", "--set", "run.warmup=0")
            self.assertEqual(r.returncode, 1, r.stderr)
            line = one_line(self, r)
            for words in ("stopped during the run", "lower wall", "gas.wall_rest_speed = 1e-300"):
                self.assertIn(words, line)
            self.assertTrue("Zeno cascade" in line or "hops too often" in line, line)
            self.assertEqual(sorted(os.listdir(tmp)), ["biparabolic.partial.h5"])

    def test_zeno_cascade_during_a_movie_keeps_the_frames(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "zeno.toml")
            with open(path, "w") as f:
                f.write('name = "zeno"\n[gas]\nN = 300\ne_wall = 0.3\nwall_rest_speed = 1e-300\n'
                        '[drive]\nlaw = "sine"\n[run]\nwarmup = 0\n[data]\ntrajectory = false\nstats = false\n'
                        '[[movie]]\nname = "clip"\nsize = [64, 64]\nduration = 4.0\nfps = 10\n'
                        'time_per_second = 1.0\n')
            out = os.path.join(tmp, "out")
            r = vibrobox("run", path, "--out", out, "--quiet")
            self.assertEqual(r.returncode, 1, r.stderr)
            line = one_line(self, r)
            self.assertIn("stopped while making the movies", line)
            self.assertIn("no data file kept", line)
            self.assertEqual(os.listdir(out), ["clip.mp4"])
            probe = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-show_entries",
                                    "stream=nb_read_frames", "-of", "json", os.path.join(out, "clip.mp4")],
                                   capture_output=True, text=True)
            self.assertEqual(probe.returncode, 0, probe.stderr)
            frames = int(json.loads(probe.stdout)["streams"][0]["nb_read_frames"])
            self.assertGreater(frames, 0)
            self.assertLess(frames, 40)  # stopped before the end

    def test_collision_goal_the_gas_cannot_reach(self):
        # Two balls in a huge cell almost never meet: 100 collisions is out of reach.
        with tempfile.TemporaryDirectory() as tmp:
            r = vibrobox("run", scene("static"), "--out", tmp, "--quiet", "--set", "cell.size=[10000, 10000, 60]",
                         "--set", "gas.N=2", "--set", "run.collisions=100")
            self.assertEqual(r.returncode, 1, r.stderr)
            line = one_line(self, r)
            self.assertIn("no ball-ball collision in the last 16777216 events", line)
            self.assertIn("run on time instead (run.time", line)
            # The same gas on time ends normally.
            r = vibrobox("run", scene("static"), "--out", tmp, "--quiet", "--force", "--set",
                         "cell.size=[10000, 10000, 60]", "--set", "gas.N=2", "--set", "run.collisions=0",
                         "--set", "run.time=1000", "--set", "run.sampling=time")
            self.assertEqual(r.returncode, 0, r.stderr)


class Signals(unittest.TestCase):
    def test_sigterm_is_honoured_in_a_run_that_barely_collides(self):
        # One chunk used to be run.time / 200 of simulated time: here 5e9, with almost no
        # collisions in it, during which the stop signal was not looked at.
        with tempfile.TemporaryDirectory() as tmp:
            p = subprocess.Popen([VIBROBOX, "run", scene("static"), "--out", tmp, "--quiet", "--set", "gas.N=2",
                                  "--set", "run.collisions=0", "--set", "run.time=1e12", "--set", "run.sampling=time",
                                  "--set", "run.snapshot_dt=1e9", "--set", "data.trajectory=false"],
                                 stderr=subprocess.PIPE, text=True)
            try:
                time.sleep(2)
                self.assertIsNone(p.poll())
                p.send_signal(signal.SIGTERM)
                _, err = p.communicate(timeout=LIMIT)
            finally:
                p.kill()  # never left running, whatever failed
                p.wait()
            self.assertEqual(p.returncode, 143, err)
            self.assertEqual(sorted(os.listdir(tmp)), ["static.partial.h5"])  # its checkpoint


if __name__ == "__main__":
    unittest.main()
