"""Figures and movies as a user gets them: `vibrobox plot` in PNG, PDF and SVG; movie scenes checked
with ffprobe and by decoding frames; Ctrl-C during a movie leaves a valid MP4 or none.

Run by CTest with Debian's /usr/bin/python3; VIBROBOX names the binary, SOURCE the source tree.
"""
import json
import os
import signal
import subprocess
import tempfile
import time
import unittest
import xml.etree.ElementTree as ET

from PIL import Image

VIBROBOX = os.environ["VIBROBOX"]
SOURCE = os.environ["SOURCE"]


def vibrobox(*args, **kw):
    return subprocess.run([VIBROBOX, *args], capture_output=True, text=True, **kw)


def ffprobe(path):
    r = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-show_entries",
                        "stream=codec_name,pix_fmt,width,height,nb_read_frames:format=duration",
                        "-of", "json", path], capture_output=True, text=True)
    if r.returncode != 0:
        return None
    info = json.loads(r.stdout)
    return info["streams"][0], float(info["format"]["duration"])


class Figures(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        scene = os.path.join(SOURCE, "tests/data/minimal.toml")
        r = vibrobox("run", scene, "--out", cls.tmp.name, "--quiet", "--set", "run.collisions=24000")
        assert r.returncode == 0, r.stderr
        cls.data = os.path.join(cls.tmp.name, "default.h5")

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_every_single_run_figure_as_png(self):
        for fig in ["fig3a", "fig3b", "fig3c", "fig4a", "fig4b", "fig4c"]:
            r = vibrobox("plot", self.data, "--figure", fig, "--out", self.tmp.name, "--force")
            self.assertEqual(r.returncode, 0, r.stderr)
            with Image.open(os.path.join(self.tmp.name, fig + ".png")) as im:
                self.assertEqual(im.size, (1400, 868))  # a page: 7 in x 4.34 in at 200 dpi
                # Not blank: curves in colour.
                colours = im.convert("RGB").getcolors(1 << 20)
            self.assertGreater(len(colours), 50, fig)

    def test_pdf_renders_with_pdftoppm(self):
        r = vibrobox("plot", self.data, "--figure", "fig4a", "--format", "pdf", "--out", self.tmp.name, "--force")
        self.assertEqual(r.returncode, 0, r.stderr)
        pdf = os.path.join(self.tmp.name, "fig4a.pdf")
        out = os.path.join(self.tmp.name, "page")
        subprocess.run(["pdftoppm", "-png", "-r", "50", pdf, out], check=True)
        page = Image.open(out + "-1.png").convert("RGB")
        self.assertGreater(len(page.getcolors(1 << 20)), 20)

    def test_svg_is_well_formed_xml(self):
        r = vibrobox("plot", self.data, "--figure", "fig4c", "--format", "svg", "--out", self.tmp.name, "--force")
        self.assertEqual(r.returncode, 0, r.stderr)
        root = ET.parse(os.path.join(self.tmp.name, "fig4c.svg")).getroot()
        self.assertTrue(root.tag.endswith("svg"))
        self.assertGreater(len(list(root.iter())), 100)

    def test_a_figure_with_nothing_to_draw_says_so(self):
        # A run without pdf positions: the pdf figures are drawn, saying "no data", and stderr too.
        with tempfile.TemporaryDirectory() as tmp:
            r = vibrobox("run", os.path.join(SOURCE, "tests/data/minimal.toml"), "--out", tmp, "--quiet",
                         "--set", "stats.pdf_z=[]", "--set", "run.collisions=3000")
            self.assertEqual(r.returncode, 0, r.stderr)
            r = vibrobox("plot", os.path.join(tmp, "default.h5"), "--figure", "fig4a", "--out", tmp)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("no data", r.stderr)
            self.assertTrue(os.path.exists(os.path.join(tmp, "fig4a.png")))

    def test_two_run_figures_and_bad_requests(self):
        r = vibrobox("plot", self.data, self.data, "--figure", "fig6", "--out", self.tmp.name, "--force")
        self.assertEqual(r.returncode, 0, r.stderr)
        with Image.open(os.path.join(self.tmp.name, "fig6.png")) as im:
            # A page wide; three rows of panels and the shared legend under them.
            self.assertEqual(im.size[0], 1400)
            self.assertTrue(1260 < im.size[1] < 1540, im.size)
        r = vibrobox("plot", self.data, "--figure", "fig6", "--out", self.tmp.name)
        self.assertEqual(r.returncode, 1)
        self.assertIn("takes 2 data files", r.stderr)
        r = vibrobox("plot", self.data, "--figure", "fig4a", "--out", self.tmp.name, "--force")
        self.assertEqual(r.returncode, 0, r.stderr)
        r = vibrobox("plot", self.data, "--figure", "fig4a", "--out", self.tmp.name)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("--force", r.stderr)  # exists already (this test's own, not another's)
        r = vibrobox("plot", self.data, "--figure", "nope")
        self.assertNotEqual(r.returncode, 0)

    def test_csv_holds_every_plotted_point_in_the_axes_units(self):
        """fig4c as CSV at V_e != 1: each window's T+ and T- are the file's pair profiles over V_e^2,
        at the file's z_pair, with their errors, to the last bit; fig6's six panels are all there."""
        import csv
        import h5py
        with tempfile.TemporaryDirectory() as tmp:
            # The scene's own [[plot]] of it, added from the command line.
            r = vibrobox("run", os.path.join(SOURCE, "tests/data/minimal.toml"), "--out", tmp, "--quiet",
                         "--set", "drive.amplitude=1.5", "--set", "run.collisions=6000", "--set", "run.warmup=0",
                         "--set", "plot.1.figure=fig4c", "--set", "plot.1.format=csv", "--set", "plot.1.name=run-fig4c")
            self.assertEqual(r.returncode, 0, r.stderr)
            data = os.path.join(tmp, "default.h5")
            r = vibrobox("plot", data, "--figure", "fig4c", "--format", "csv", "--out", tmp)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertEqual(r.stdout.strip(), os.path.join(tmp, "fig4c.csv"))
            with open(os.path.join(tmp, "fig4c.csv"), "rb") as f, open(os.path.join(tmp, "run-fig4c.csv"), "rb") as g:
                self.assertEqual(f.read(), g.read())
            with open(os.path.join(tmp, "fig4c.csv"), newline="") as f:
                rows = list(csv.DictReader(f))
            self.assertEqual(list(rows[0]), ["panel", "tag", "title", "x_label", "y_label", "series", "colour", "dash",
                                             "x", "y", "err"])
            with h5py.File(data) as f:
                s = f["stats"]
                ve = float(s.attrs["V_e"])
                self.assertNotAlmostEqual(ve, 1.0)
                z = list(s["z_pair"][()])
                want = {}
                for name, label in (("T_plus", "T_{+}"), ("T_minus", "T_{−}")):
                    for w in range(4):
                        want[f"{label} window {w + 1}"] = (s[name + "_pair"][w], s[name + "_pair_err"][w])
            self.assertEqual(set(r["series"] for r in rows), set(want))
            for series, (value, err) in want.items():
                got = [r for r in rows if r["series"] == series]
                self.assertEqual([float(r["x"]) for r in got], z, series)
                for r, v, e in zip(got, value, err):
                    self.assertEqual(r["panel"], "0")
                    self.assertEqual(r["y_label"], "T_{±} / m V_e^{2}")
                    # The figure's division, read back to the bit (17 digits).
                    self.assertEqual(float(r["y"]), float(v) / (ve * ve), series)
                    self.assertEqual(float(r["err"]), float(e) / (ve * ve), series)
                # Red +, blue -, window k mixed with white (60%, 40%, 20%, 0%: docs/figures.md).
                base = (0.85, 0.10, 0.10) if "+" in series else (0.10, 0.25, 0.85)
                white = (0.6, 0.4, 0.2, 0.0)[int(series.rsplit(" ", 1)[1]) - 1]
                shade = [(c + white * (1 - c)) * 255 for c in base]
                drawn = [int(got[0]["colour"][k:k + 2], 16) for k in (1, 3, 5)]
                for d, w in zip(drawn, shade):
                    self.assertLessEqual(abs(d - w), 0.51, (series, got[0]["colour"]))  # float rounding
            self.assertEqual({r["dash"] for r in rows if r["series"].endswith("window 1")}, {""})
            self.assertEqual({r["dash"] for r in rows if r["series"].endswith("window 2")}, {"5 3"})
            # A figure of two runs: every panel, tagged, its titles quoted (they hold commas).
            r = vibrobox("plot", data, data, "--figure", "fig6", "--format", "csv", "--out", tmp)
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(os.path.join(tmp, "fig6.csv"), newline="") as f:
                rows = list(csv.DictReader(f))
            self.assertEqual(sorted({(r["panel"], r["tag"]) for r in rows}),
                             [(str(i), "(" + "abcdef"[i] + ")") for i in range(6)])
            self.assertIn(", N = 1200", rows[0]["title"])
            # --data: the figure, and beside it the same numbers as --format csv writes alone.
            r = vibrobox("plot", data, data, "--figure", "fig6", "--data", "--no-letters", "--out", tmp, "--force")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertEqual(r.stdout.split(), [os.path.join(tmp, "fig6.png"), os.path.join(tmp, "fig6.csv")])
            with open(os.path.join(tmp, "fig6.csv"), newline="") as f:
                bare = list(csv.DictReader(f))
            self.assertEqual({r["tag"] for r in bare}, {""})  # --no-letters
            self.assertEqual([{k: v for k, v in r.items() if k != "tag"} for r in bare],
                             [{k: v for k, v in r.items() if k != "tag"} for r in rows])
            for fmt in ("csv", "mp4"):
                r = vibrobox("plot", data, "--figure", "fig4c", "--format", fmt, "--data", "--out", tmp, "--force")
                self.assertEqual(r.returncode, 2, r.stderr)
                self.assertIn("vibrobox: --data writes a still figure's numbers beside it", r.stderr)

    def test_a_figure_of_one_run_given_several_files_draws_one_for_each(self):
        import shutil
        with tempfile.TemporaryDirectory() as tmp:
            a, b = os.path.join(tmp, "a"), os.path.join(tmp, "b")
            os.makedirs(a), os.makedirs(b)
            first, second = os.path.join(a, "first.h5"), os.path.join(b, "second.h5")
            shutil.copy(self.data, first), shutil.copy(self.data, second)
            # Beside each file, named after it; the data's own figure, pixel for pixel.
            r = vibrobox("plot", first, second, "--figure", "fig4c")
            self.assertEqual(r.returncode, 0, r.stderr)
            made = [os.path.join(a, "first-fig4c.png"), os.path.join(b, "second-fig4c.png")]
            self.assertEqual(r.stdout.split(), made)
            r = vibrobox("plot", self.data, "--figure", "fig4c", "--out", tmp)
            self.assertEqual(r.returncode, 0, r.stderr)
            with Image.open(os.path.join(tmp, "fig4c.png")) as one:
                for path in made:
                    with Image.open(path) as im:
                        self.assertEqual(list(im.getdata()), list(one.getdata()), path)
            # Into one folder with --out; two files of one name there are refused before any is drawn.
            out = os.path.join(tmp, "figs")
            r = vibrobox("plot", first, second, "--figure", "fig4b", "--format", "svg", "--out", out)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertEqual(sorted(os.listdir(out)), ["first-fig4b.svg", "second-fig4b.svg"])
            shutil.copy(self.data, os.path.join(b, "first.h5"))
            r = vibrobox("plot", first, os.path.join(b, "first.h5"), "--figure", "fig4a", "--out", out)
            self.assertEqual(r.returncode, 2, r.stderr)
            self.assertIn("would both write " + os.path.join(out, "first-fig4a.png"), r.stderr)
            self.assertEqual(sorted(os.listdir(out)), ["first-fig4b.svg", "second-fig4b.svg"])
            # One that exists: refused before the others are drawn, unless --force.
            r = vibrobox("plot", second, first, "--figure", "fig4b", "--format", "svg", "--out", out)
            self.assertEqual(r.returncode, 1, r.stderr)
            self.assertIn("second-fig4b.svg exists; use --force", r.stderr)
            r = vibrobox("plot", second, first, "--figure", "fig4b", "--format", "svg", "--out", out, "--force")
            self.assertEqual(r.returncode, 0, r.stderr)
            # A figure of two runs still takes exactly two.
            r = vibrobox("plot", first, second, self.data, "--figure", "fig6", "--out", out)
            self.assertEqual(r.returncode, 1)
            self.assertIn("figure fig6 takes 2 data files, got 3", r.stderr)


class PhaseAnimations(unittest.TestCase):
    def test_phase_movies_have_the_asked_frames_and_duration(self):
        with tempfile.TemporaryDirectory() as tmp:
            r = vibrobox("run", os.path.join(SOURCE, "tests/data/minimal.toml"), "--out", tmp, "--quiet",
                         "--set", "stats.phase_bins=8")
            self.assertEqual(r.returncode, 0, r.stderr)
            data = os.path.join(tmp, "default.h5")
            for fig in ["phase_pdf_vz", "phase_profiles"]:
                r = vibrobox("plot", data, "--figure", fig, "--format", "mp4", "--cycles", "3", "--fps", "6")
                self.assertEqual(r.returncode, 0, r.stderr)
                stream, duration = ffprobe(os.path.join(tmp, fig + ".mp4"))
                self.assertEqual(int(stream["nb_read_frames"]), 24)  # 8 phase bins x 3 cycles
                self.assertAlmostEqual(duration, 4.0, places=2)
                self.assertEqual((stream["width"], stream["height"]), (1920, 1080))  # a slide
            # Without phase-resolved statistics: a clear refusal.
            r = vibrobox("run", os.path.join(SOURCE, "tests/data/minimal.toml"), "--out",
                         os.path.join(tmp, "flat"), "--quiet")
            r = vibrobox("plot", os.path.join(tmp, "flat/default.h5"), "--figure", "phase_pdf_vz",
                         "--format", "mp4")
            self.assertEqual(r.returncode, 1)
            self.assertIn("stats.phase_bins", r.stderr)
            r = vibrobox("plot", data, "--figure", "fig4a", "--format", "mp4", "--out", tmp)
            self.assertEqual(r.returncode, 1)


MOVIE = """
name = "clip"
[gas]
N = 600
[run]
warmup = 6000
collisions = 600
[data]
trajectory = false
stats = false
[[movie]]
duration = {duration}
fps = 10
size = [320, 240]
camera = "side"
preset = "ultrafast"
"""


class Movies(unittest.TestCase):
    def test_movie_has_the_asked_codec_size_frames_and_duration(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "clip.toml")
            with open(path, "w") as f:
                f.write(MOVIE.format(duration=2.0))
            r = vibrobox("run", path, "--out", tmp)
            self.assertEqual(r.returncode, 0, r.stderr)
            # The log says what it wrote, and how many frames.
            self.assertIn("vibrobox: wrote " + os.path.join(tmp, "clip.mp4") + " (20 frames)", r.stderr)
            stream, duration = ffprobe(os.path.join(tmp, "clip.mp4"))
            self.assertEqual(stream["codec_name"], "h264")
            self.assertEqual(stream["pix_fmt"], "yuv420p")
            self.assertEqual((stream["width"], stream["height"]), (320, 240))
            self.assertEqual(int(stream["nb_read_frames"]), 20)
            self.assertAlmostEqual(duration, 2.0, places=2)
            # A decoded frame shows the balls: saturated colours inside the picture.
            png = os.path.join(tmp, "f.png")
            subprocess.run(["ffmpeg", "-v", "error", "-y", "-ss", "1.0", "-i",
                            os.path.join(tmp, "clip.mp4"), "-frames:v", "1", png], check=True)
            im = Image.open(png).convert("RGB")
            w, h = im.size
            pixels = [im.getpixel((x, y)) for x in range(20, w - 20, 2) for y in range(h // 4, 3 * h // 4, 2)]
            coloured = [p for p in pixels if max(p) - min(p) > 60]
            self.assertGreater(len(coloured), 50)
            self.assertEqual(sorted(os.listdir(tmp)), ["clip.mp4", "clip.toml", "f.png"])
            # --quiet: the same movie, and nothing on stderr.
            r = vibrobox("run", path, "--out", tmp, "--force", "--quiet")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertEqual(r.stderr, "")
            self.assertEqual(int(ffprobe(os.path.join(tmp, "clip.mp4"))[0]["nb_read_frames"]), 20)

    def test_a_movie_scene_keeps_no_trajectory_unless_it_asks(self):
        import h5py
        scene = ('name = "clip"\n[gas]\nN = 100\n[run]\nwarmup = 1000\ncollisions = 2000\n'
                 '[[movie]]\nduration = 0.5\nfps = 10\nsize = [320, 240]\n')
        for extra, kept in [("", False), ("[data]\ntrajectory = true\n", True)]:
            with tempfile.TemporaryDirectory() as tmp:
                path = os.path.join(tmp, "clip.toml")
                with open(path, "w") as f:
                    f.write(scene + extra)
                r = vibrobox("run", path, "--out", tmp)
                self.assertEqual(r.returncode, 0, r.stderr)
                with h5py.File(os.path.join(tmp, "clip.h5"), "r") as f:
                    self.assertEqual("particles/all/position" in f, kept)
                    self.assertIn("stats", f)  # the statistics stay: small, and what figures need
                    self.assertEqual(bool(f["parameters"].attrs["data.trajectory"]), kept)
                said = "no trajectory stored: a scene of images or movies keeps none unless data.trajectory = true"
                self.assertEqual(said in r.stderr, not kept, r.stderr)

    def test_frames_move_and_each_is_the_still_of_its_moment(self):
        # Frame k is the gas at t0 + k dt (dt = time_per_second / fps): consecutive frames
        # differ, and a still rendered at t_k (an [[image]] with the same look) matches frame k
        # within the codec's loss, and matches it better than its neighbours.
        scene = """
name = "moving"
[gas]
N = 600
[run]
collisions = 600
warmup = 0
[data]
trajectory = false
stats = false
[[movie]]
name = "clip"
duration = 1.0
fps = 10
time_per_second = 2.0
size = [320, 240]
camera = "side"
overlay = false
labels = false
legend = false
crf = 10
preset = "ultrafast"
[[image]]
name = "still"
times = [0.6]
size = [320, 240]
camera = "side"
overlay = false
labels = false
legend = false
"""
        import numpy as np
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "moving.toml")
            with open(path, "w") as f:
                f.write(scene)
            r = vibrobox("run", path, "--out", tmp, "--quiet")
            self.assertEqual(r.returncode, 0, r.stderr)
            subprocess.run(["ffmpeg", "-v", "error", "-i", os.path.join(tmp, "clip.mp4"),
                            os.path.join(tmp, "f%02d.png")], check=True)
            frames = [np.asarray(Image.open(os.path.join(tmp, "f%02d.png" % (k + 1))).convert("RGB"), dtype=float)
                      for k in range(10)]
            for a, b in zip(frames, frames[1:]):
                self.assertGreater(np.abs(a - b).mean(), 0.5)  # the gas moves between frames
            still = np.asarray(Image.open(os.path.join(tmp, "still-t0.6.png")).convert("RGB"), dtype=float)
            diff = [np.abs(f - still).mean() for f in frames]
            self.assertEqual(int(np.argmin(diff)), 3)  # t = 0.6 is frame 3 (0, 0.2, 0.4, 0.6, ...)
            self.assertLess(diff[3], 0.5 * min(diff[2], diff[4]))

    def test_odd_size_is_refused(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "clip.toml")
            with open(path, "w") as f:
                f.write(MOVIE.format(duration=1.0).replace("[320, 240]", "[321, 240]"))
            r = vibrobox("check", path)
            self.assertEqual(r.returncode, 2)
            self.assertIn("even width and height", r.stderr)

    def test_ctrl_c_leaves_a_valid_movie_or_none(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "clip.toml")
            with open(path, "w") as f:
                f.write(MOVIE.format(duration=600.0))
            p = subprocess.Popen([VIBROBOX, "run", path, "--out", tmp, "--quiet"],
                                 stderr=subprocess.PIPE, text=True)
            deadline = time.time() + 60
            # Wait until frames are being encoded, then interrupt.
            while time.time() < deadline:
                parts = [n for n in os.listdir(tmp) if n.startswith(".clip.mp4.part")]
                if parts and os.path.getsize(os.path.join(tmp, parts[0])) > 20000:
                    break
                time.sleep(0.1)
            p.send_signal(signal.SIGINT)
            _, err = p.communicate(timeout=60)
            self.assertEqual(p.returncode, 130, err)
            names = os.listdir(tmp)
            self.assertFalse([n for n in names if ".part" in n], names)
            # Interrupted once frames were being encoded: the movie is there, valid, with frames.
            self.assertIn("clip.mp4", names)
            probed = ffprobe(os.path.join(tmp, "clip.mp4"))
            self.assertIsNotNone(probed, "the interrupted movie does not open")
            self.assertGreater(int(probed[0]["nb_read_frames"]), 0)
            self.assertLess(int(probed[0]["nb_read_frames"]), 6000)  # not the whole 600 s


if __name__ == "__main__":
    unittest.main()
