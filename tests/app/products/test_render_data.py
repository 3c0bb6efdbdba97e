"""`vibrobox render DATA.h5`: movies and images of a stored run, drawn frame for frame as the
simulated run draws the same states; no frame invented, and only the drawing keys changed."""
import os
import signal
import subprocess
import tempfile
import time
import unittest

import numpy as np
from PIL import Image

VIBROBOX = os.environ.get("VIBROBOX", "build/vibrobox")

# A rough gas (spins, marking) with a snapshot every 0.1 from t = 0; the period 3.7 keeps the
# frames' phases off the overlay's rounding edges (a stored time and a movie's differ by ulps).
BASE = """
name = "m"
[gas]
N = 300
beta = 0.5
[drive]
period = 3.7
[run]
warmup = 0
time = 2.2
sampling = "time"
snapshot_dt = 0.1
[data]
stats = false
trajectory = true
"""

RUN_MOVIE = """
[[movie]]
name = "clip"
duration = 1.0
fps = 10
time_per_second = 1.0
size = [320, 240]
camera = "side"
crf = 10
preset = "ultrafast"
"""

# The same run's movie with another camera, colour and time range, and a still of one of its frames.
OTHER_MOVIE = """
[[movie]]
name = "other"
from = 0.5
to = 1.5
fps = 10
time_per_second = 1.0
size = [320, 240]
camera = "oblique"
color = "spin"
crf = 10
preset = "ultrafast"
[[image]]
name = "still"
times = [0.7]
size = [320, 240]
camera = "oblique"
color = "spin"
"""

OTHER_SET = ["--set", "movie.1.camera=oblique", "--set", "movie.1.color=spin", "--set", "movie.1.name=other",
             "--from", "0.5", "--to", "1.5"]


def vibrobox(*args):
    return subprocess.run([VIBROBOX, *args], capture_output=True, text=True, timeout=600)


def frame_md5s(path):
    """Each decoded frame's MD5 (ffmpeg's framemd5), in order."""
    out = subprocess.run(["ffmpeg", "-v", "error", "-i", path, "-f", "framemd5", "-"], capture_output=True, text=True,
                         check=True).stdout
    return [line.rsplit(",", 1)[1].strip() for line in out.splitlines() if line and not line.startswith("#")]


def pixels(path):
    return np.asarray(Image.open(path).convert("RGB"))


class RenderData(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.dir = cls.tmp.name

        def run(name, text):
            scene = os.path.join(cls.dir, name + ".toml")
            with open(scene, "w") as f:
                f.write(text)
            r = vibrobox("run", scene, "--out", os.path.join(cls.dir, name), "--quiet")
            assert r.returncode == 0, r.stderr
            return os.path.join(cls.dir, name)

        cls.stored = run("stored", BASE + RUN_MOVIE)  # the run: its data file and its own movie
        cls.simulated = run("simulated", BASE + OTHER_MOVIE)  # the other look, simulated again
        cls.data = os.path.join(cls.stored, "m.h5")

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def render(self, *args):
        out = os.path.join(self.dir, "render")
        return vibrobox("render", self.data, "--out", out, "--force", "--quiet", *args), out

    def test_a_stored_runs_movie_of_another_look_and_range_is_the_simulated_one_frame_for_frame(self):
        r, out = self.render(*OTHER_SET)
        self.assertEqual(r.returncode, 0, r.stderr)
        made, simulated = frame_md5s(os.path.join(out, "other.mp4")), frame_md5s(os.path.join(self.simulated, "other.mp4"))
        self.assertEqual(len(made), 11)  # t = 0.5, 0.6, ..., 1.5
        self.assertEqual(made, simulated)
        # And not the run's own movie: its camera and colours were changed.
        own = frame_md5s(os.path.join(self.stored, "clip.mp4"))
        self.assertFalse(set(made) & set(own))
        self.assertGreater(len(set(made)), 5)  # the frames move

    def test_a_preview_is_that_frame_as_a_still(self):
        r, out = self.render(*OTHER_SET, "--preview", "3")
        self.assertEqual(r.returncode, 0, r.stderr)
        preview = os.path.join(out, "other-frame3.png")
        self.assertTrue((pixels(preview) == pixels(os.path.join(self.simulated, "still-t0.7.png"))).all())
        with Image.open(preview) as im:
            self.assertAlmostEqual(float(im.text["time"]), 0.7, places=12)
        self.assertEqual(vibrobox("render", self.data, *OTHER_SET, "--preview", "12", "--out", out).returncode, 2)

    def test_a_scene_without_a_movie_gets_one_frame_per_snapshot(self):
        scene = os.path.join(self.dir, "bare.toml")
        with open(scene, "w") as f:
            f.write(BASE.replace('name = "m"', 'name = "bare"'))
        self.assertEqual(vibrobox("run", scene, "--out", os.path.join(self.dir, "bare"), "--quiet").returncode, 0)
        out = os.path.join(self.dir, "bare", "render")
        r = vibrobox("render", os.path.join(self.dir, "bare", "bare.h5"), "--set", "movie.1.size=[160,120]", "--quiet")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(len(frame_md5s(os.path.join(out, "bare.mp4"))), 22)  # t = 0.1 ... 2.2
        # --snapshots over a range: the snapshots in it, both ends included.
        r = vibrobox("render", self.data, "--snapshots", "--from", "0.5", "--to", "1.0", "--set", "movie.1.name=range",
                     "--out", out, "--quiet")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(len(frame_md5s(os.path.join(out, "range.mp4"))), 6)  # t = 0.5 ... 1.0
        # And an image at perigee: the first snapshot within 0.05 of a period of phase 0.
        r = vibrobox("render", os.path.join(self.dir, "bare", "bare.h5"), "--image", "--force", "--quiet")
        self.assertEqual(r.returncode, 0, r.stderr)
        with Image.open(os.path.join(out, "bare-perigee.png")) as im:
            self.assertLessEqual(float(im.text["phase"]), 0.05)

    def test_frames_are_never_invented_and_the_message_says_which_key_makes_them_meet(self):
        cases = [
            (["--from", "0.55"], 1, ["between the snapshots at 0.5 and 0.6", "--from 0.5", "time_per_second"]),
            (["--set", "movie.1.duration=5"], 1, ["asks 50 frames", "it has 22", "movie.1.duration = 2.2", "--to 2.2"]),
            (["--set", "movie.1.time_per_second=0.7"], 1, ["one every 0.07", "run.snapshot_dt = 0.07"]),
            (["--from", "1.5T"], 1, ["asks", "frames"]),
            (["--from", "soon"], 2, ["--from soon", "10T"]),
            (["--set", "gas.N=5"], 2, ["--set gas.N=5", "image., movie. and render. keys"]),
            (["--image", "--from", "1"], 2, ["--from", "not to --image"]),
        ]
        for args, code, words in cases:
            with self.subTest(args=args):
                r, out = self.render(*args)
                self.assertEqual(r.returncode, code, r.stderr)
                line = [l for l in r.stderr.splitlines() if l.startswith("vibrobox:")][-1]
                for w in words:
                    self.assertIn(w, line)
        self.assertFalse(os.path.exists(os.path.join(self.dir, "render", "clip.mp4")), "a refused movie was written")

    def test_a_scene_of_two_cells_is_drawn_from_its_two_files_as_it_was_simulated(self):
        two = BASE.replace("[gas]\nN = 300\nbeta = 0.5\n[drive]\nperiod = 3.7\n", "") + \
            '[[cell]]\n[cell.gas]\nN = 200\n[cell.drive]\nperiod = 3.7\n' + \
            '[[cell]]\n[cell.gas]\nN = 250\n[cell.drive]\nlaw = "thermal"\nperiod = 3.7\n' + \
            RUN_MOVIE.replace("duration = 1.0", "from = 0.1\nto = 1.0")
        scene = os.path.join(self.dir, "two.toml")
        with open(scene, "w") as f:
            f.write(two.replace('name = "m"', 'name = "two"'))
        r = vibrobox("run", scene, "--out", os.path.join(self.dir, "two"), "--quiet")
        self.assertEqual(r.returncode, 0, r.stderr)
        files = [os.path.join(self.dir, "two", "two-cell%d.h5" % k) for k in (1, 2)]
        out = os.path.join(self.dir, "two", "render")
        r = vibrobox("render", *files, "--quiet")
        self.assertEqual(r.returncode, 0, r.stderr)
        made = frame_md5s(os.path.join(out, "clip.mp4"))
        self.assertEqual(len(made), 10)  # t = 0.1 ... 1.0, the scene's range
        self.assertEqual(made, frame_md5s(os.path.join(self.dir, "two", "clip.mp4")))
        # One file of the two: its cell alone, a picture unlike the pair's.
        r = vibrobox("render", files[1], "--out", os.path.join(out, "one"), "--quiet")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertFalse(set(frame_md5s(os.path.join(out, "one", "clip.mp4"))) & set(made))

    def test_a_simulated_movie_from_before_its_warm_up_is_refused(self):
        scene = os.path.join(self.dir, "early.toml")
        with open(scene, "w") as f:
            movie = OTHER_MOVIE.split("[[image]]")[0]
            f.write((BASE + movie).replace('name = "m"', 'name = "early"').replace("warmup = 0", "warmup = 3000"))
        r = vibrobox("run", scene, "--out", os.path.join(self.dir, "early"), "--quiet")
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("movie other: from = 0.5 is before the end of the warm-up", r.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.dir, "early", "other.mp4")))

    def test_ctrl_c_stops_between_two_frames_and_keeps_no_partial_movie(self):
        scene = os.path.join(self.dir, "long.toml")
        with open(scene, "w") as f:
            f.write(BASE.replace('name = "m"', 'name = "long"').replace("time = 2.2", "time = 40.0"))
        self.assertEqual(vibrobox("run", scene, "--out", os.path.join(self.dir, "long"), "--quiet").returncode, 0)
        out = os.path.join(self.dir, "long", "render")
        p = subprocess.Popen([VIBROBOX, "render", os.path.join(self.dir, "long", "long.h5"), "--set",
                              "movie.1.size=[1920,1080]", "--set", "movie.1.samples=4", "--out", out],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        # Signalled once it is encoding (its first progress line), it ends within a second.
        for line in p.stderr:
            if line.startswith("movie:"):
                break
        p.send_signal(signal.SIGINT)
        start = time.monotonic()
        _, err = p.communicate(timeout=30)
        self.assertLess(time.monotonic() - start, 1.0)
        self.assertEqual(p.returncode, 130, err)
        self.assertIn("not kept", err)
        self.assertEqual(os.listdir(out), [])  # no movie, no temporary file


if __name__ == "__main__":
    unittest.main()
