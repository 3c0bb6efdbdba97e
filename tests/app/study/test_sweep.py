"""`vibrobox sweep` and `vibrobox thumbs` as a user runs them: the files of a small study, its
manifest and contact sheet (checked in headless Chromium), the cache, a failing case, thumbnails
of good and broken inputs.

Run by CTest with Debian's /usr/bin/python3; VIBROBOX names the binary, SOURCE the source tree.
"""
import html.parser
import json
import os
import re
import shutil
import signal
import subprocess
import tempfile
import unittest

import h5py

VIBROBOX = os.environ["VIBROBOX"]
SOURCE = os.environ["SOURCE"]
SMALL = os.path.join(SOURCE, "tests/data/sweep/small.toml")


def vibrobox(*args, cwd=None):
    return subprocess.run([VIBROBOX, *args], capture_output=True, text=True, cwd=cwd)


def datasets(path):
    out = {}
    with h5py.File(path, "r") as f:
        f.visititems(lambda name, obj: out.__setitem__(name, obj[()].tobytes())
                     if isinstance(obj, h5py.Dataset) else None)
    return out


class Links(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.links, self.images = [], []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "a" and "href" in a:
            self.links.append(a["href"])
        if tag == "img" and "src" in a:
            self.images.append(a["src"])


class Sweep(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.out = os.path.join(self.tmp.name, "study")

    def tearDown(self):
        self.tmp.cleanup()

    def test_small_sweep_files_manifest_index_and_cache(self):
        r = vibrobox("sweep", SMALL, "--out", self.out)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("[4/4]", r.stderr)  # a line per finished case
        cases = sorted(os.listdir(os.path.join(self.out, "cases")))
        self.assertEqual(cases, ["BP_N100_e0.8", "BP_N200_e0.8", "ST_N100_e0.8", "ST_N200_e0.8"])
        for c in cases:
            d = os.path.join(self.out, "cases", c)
            for f in ["fig3b", "fig3c", "fig4a", "fig4b", "fig4c", "profiles"]:
                for ext in ["png", "pdf"]:
                    self.assertTrue(os.path.exists(os.path.join(d, f + "." + ext)), (c, f, ext))
            self.assertTrue(os.path.exists(os.path.join(d, c + ".h5")))
            self.assertTrue(os.path.exists(os.path.join(d, "thumb-perigee.png")))
            # The thumbnail is the settled gas: the first perigee after the run, not after the
            # warm-up (the run's last snapshot is before it, at most a period and a snapshot apart).
            from PIL import Image
            with Image.open(os.path.join(d, "thumb-perigee.png")) as im:
                t, phase = float(im.text["time"]), float(im.text["phase"])
            with h5py.File(os.path.join(d, c + ".h5")) as f:
                last = f["observables/collisions/time"][-1]
                period = float(f["parameters"].attrs["drive.period"])
            self.assertGreaterEqual(t, last, c)
            self.assertLess(t, last + 2 * period, c)
            self.assertLess(min(phase % 1.0, 1.0 - phase % 1.0), 1e-9, c)
        for f in ["summary-T.png", "summary-N.png", "summary-T.pdf", "manifest.json", "index.html"]:
            self.assertTrue(os.path.exists(os.path.join(self.out, f)), f)
        # The manifest lists every case, its parameters, convergence and existing files.
        with open(os.path.join(self.out, "manifest.json")) as f:
            manifest = json.load(f)
        self.assertEqual(len(manifest["cases"]), 4)
        for c in manifest["cases"]:
            self.assertEqual(c["state"], "done")
            # Its own overrides: the N and drive its name says, the fixed ones of [set].
            law, n, e = re.fullmatch(r"(ST|BP)_N(\d+)_e([\d.]+)", c["name"]).groups()
            self.assertIn("gas.N=" + n, c["overrides"])
            self.assertIn("gas.e=" + e, c["overrides"])
            self.assertIn('drive.law="%s"' % ("sawtooth" if law == "ST" else "biparabolic"), c["overrides"])
            for fixed in ("run.collisions=3000", "run.warmup=1000", "data.trajectory=false"):
                self.assertIn(fixed, c["overrides"])
            self.assertIsNotNone(c["convergence"])
            # The data file's verdict (cases this short are not steady), and what it saw.
            with h5py.File(os.path.join(self.out, "cases", c["name"], c["name"] + ".h5")) as f:
                self.assertIs(c["steady"], bool(f["stats"].attrs["steady"]))
            self.assertIs(c["steady"], False)
            self.assertGreater(c["collisions_per_ball"], 0)
            self.assertIsNotNone(c["effective_samples"])
            self.assertGreater(len(c["files"]), 10)
            for f in c["files"]:
                self.assertTrue(os.path.exists(os.path.join(self.out, f)), f)
        # Every link and image of the contact sheet resolves, offline.
        p = Links()
        with open(os.path.join(self.out, "index.html")) as f:
            sheet = f.read()
        p.feed(sheet)
        self.assertEqual(sheet.count("(not steady)"), 4)  # as the manifest says
        self.assertEqual(len([s for s in p.images if "thumb" in s]), 4)
        for ref in p.links + p.images:
            self.assertTrue(os.path.exists(os.path.join(self.out, ref)), ref)
        # In a real browser every image loads.
        chromium = shutil.which("chromium")
        self.assertIsNotNone(chromium, "chromium is installed by scripts/setup.sh")
        dom = subprocess.run([chromium, "--headless", "--no-sandbox", "--disable-gpu",
                              "--virtual-time-budget=10000", "--dump-dom",
                              "file://" + os.path.join(self.out, "index.html")],
                             capture_output=True, text=True, timeout=120).stdout
        m = re.search(r"<title>images: (\d+) loaded, (\d+) broken</title>", dom)
        self.assertIsNotNone(m, dom[:500])
        self.assertEqual(int(m.group(2)), 0)
        self.assertEqual(int(m.group(1)), len(p.images))
        # Again: nothing simulated.
        h5 = os.path.join(self.out, "cases", cases[0], cases[0] + ".h5")
        before = os.path.getmtime(h5)
        r = vibrobox("sweep", SMALL, "--out", self.out)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("4 done already, 0 to run", r.stderr)
        self.assertEqual(os.path.getmtime(h5), before)
        # A changed key re-runs only the cases it touches.
        changed = os.path.join(self.tmp.name, "changed.toml")
        with open(SMALL) as f:
            text = f.read()
        text = text.replace('base = "../minimal.toml"', 'base = "%s"' % os.path.join(SOURCE, "tests/data/minimal.toml"))
        text = text.replace('"drive.law" = "biparabolic"', '"drive.law" = "biparabolic"\n"drive.asymmetry" = 0.3')
        with open(changed, "w") as f:
            f.write(text)
        st = os.path.join(self.out, "cases", "ST_N100_e0.8", "ST_N100_e0.8.h5")
        st_before = os.path.getmtime(st)
        r = vibrobox("sweep", changed, "--out", self.out)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("2 done already, 2 to run", r.stderr)
        self.assertEqual(os.path.getmtime(st), st_before)  # the ST cases were not touched
        self.assertNotEqual(os.path.getmtime(h5), before)  # the BP ones were re-run

    def swept(self, sweep_file):
        """Runs tests/data/sweep/<sweep_file> into self.out: its manifest's cases by name."""
        r = vibrobox("sweep", os.path.join(SOURCE, "tests/data/sweep", sweep_file), "--out", self.out)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(os.path.join(self.out, "manifest.json")) as f:
            return {c["name"]: c for c in json.load(f)["cases"]}

    def index_links(self):
        """The links and images of self.out's index.html."""
        links = Links()
        with open(os.path.join(self.out, "index.html")) as f:
            links.feed(f.read())
        return links

    def test_a_sweep_over_beta_draws_the_spins_of_its_rough_cases(self):
        cases = self.swept("rough.toml")
        self.assertEqual(sorted(cases), ["beta-1.0", "beta0.0", "beta1.0"])
        for name, c in cases.items():
            d = os.path.join(self.out, "cases", name)
            rough = name != "beta-1.0"
            for f in ["rotation.png", "pdf_wx.png", "rotation.pdf"]:
                self.assertEqual(os.path.exists(os.path.join(d, f)), rough, (name, f))
            # R at the centre from the case's own file, and none for the smooth one.
            if rough:
                with h5py.File(os.path.join(d, name + ".h5"), "r") as h:
                    table = h["stats/R_pair"][()]
                self.assertAlmostEqual(c["R_centre"], table[-1, table.shape[1] // 2], places=5)
                self.assertGreater(c["R_centre"], 0.0)
            else:
                self.assertIsNone(c["R_centre"])
        # More roughness, more spin.
        self.assertLess(cases["beta0.0"]["R_centre"], cases["beta1.0"]["R_centre"])
        self.assertTrue(os.path.exists(os.path.join(self.out, "summary-R.png")))
        links = self.index_links()
        self.assertIn("cases/beta1.0/rotation.png", links.links)
        self.assertIn("summary-R.png", links.images)
        self.assertNotIn("cases/beta-1.0/rotation.png", links.links)

    def test_a_sweep_over_gravity_finds_the_bed_and_the_cluster(self):
        # Γ = b ω² / |g| of the minimal scene's saw-tooth (b = 1, T = 4): 2.5 at g = -1 (the
        # ground: a bed on the floor), 2.5·10⁴ at g = -10⁻⁴ (a rocket: the paper's cluster in the
        # middle); none at g = 0.
        cases = self.swept("gravity.toml")
        self.assertEqual(sorted(cases), ["g-1.0", "g-1e-04", "g0.0"])
        for name, c in cases.items():
            d = os.path.join(self.out, "cases", name)
            self.assertEqual(os.path.exists(os.path.join(d, "density.png")), name != "g0.0", name)
            if name == "g0.0":
                self.assertIsNone(c["z_max_over_L"])
                continue
            # The densest bin of the whole run, from the case's own file.
            with h5py.File(os.path.join(d, name + ".h5"), "r") as h:
                n, z = h["stats/n"][()][-1], h["stats/z"][()]
            self.assertAlmostEqual(c["z_max_over_L"], z[n.argmax()] / 60.0, places=5)
        self.assertLess(cases["g-1.0"]["z_max_over_L"], 0.1)
        # 200 balls for 30 collisions each cluster weakly: the maximum wanders over the flat middle.
        self.assertGreater(cases["g-1e-04"]["z_max_over_L"], 0.2)
        self.assertLess(cases["g-1e-04"]["z_max_over_L"], 0.8)
        self.assertTrue(os.path.exists(os.path.join(self.out, "summary-Z.png")))
        links = self.index_links()
        self.assertIn("summary-Z.png", links.images)
        self.assertIn("cases/g-1.0/density.png", links.links)

    def test_jobs_change_no_bit(self):
        # One process at a time or two at once: every case's data file holds the same data.
        serial = os.path.join(self.tmp.name, "serial")
        parallel = os.path.join(self.tmp.name, "parallel")
        for out, jobs in ((serial, "1"), (parallel, "2")):
            r = vibrobox("sweep", SMALL, "--out", out, "--jobs", jobs, "--quiet")
            self.assertEqual(r.returncode, 0, r.stderr)
        cases = sorted(os.listdir(os.path.join(serial, "cases")))
        self.assertEqual(len(cases), 4)
        for c in cases:
            a = datasets(os.path.join(serial, "cases", c, c + ".h5"))
            b = datasets(os.path.join(parallel, "cases", c, c + ".h5"))
            self.assertEqual(a.keys(), b.keys(), c)
            for name in a:
                self.assertEqual(a[name], b[name], (c, name))

    def test_an_interrupted_case_resumes_from_its_checkpoint(self):
        r = vibrobox("sweep", SMALL, "--out", self.out, "--quiet")
        self.assertEqual(r.returncode, 0, r.stderr)
        case = os.path.join(self.out, "cases", "ST_N200_e0.8")
        data = os.path.join(case, "ST_N200_e0.8.h5")
        before = datasets(data)
        with open(data, "rb") as f:
            before_bytes = f.read()
        # The case as a killed run leaves it: no done marker, no data file, its partial file.
        os.remove(os.path.join(case, "done"))
        os.remove(data)
        p = subprocess.Popen([VIBROBOX, "run", os.path.join(case, "scene.toml"), "--out", case, "--force"],
                             stderr=subprocess.PIPE, text=True)
        for line in p.stderr:
            if line.startswith("run: "):  # past the warm-up and the first checkpoint
                p.send_signal(signal.SIGKILL)
                break
        p.stderr.close()
        self.assertEqual(p.wait(), -signal.SIGKILL)
        self.assertTrue(os.path.exists(os.path.join(case, "ST_N200_e0.8.partial.h5")))
        r = vibrobox("sweep", SMALL, "--out", self.out, "--quiet")
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(os.path.join(case, "case.log")) as f:
            self.assertIn("resuming from checkpoint", f.read())
        self.assertEqual(datasets(data), before)  # the datasets of the uninterrupted case
        with open(data, "rb") as f:
            self.assertTrue(f.read() == before_bytes)  # and its bytes
        self.assertFalse(os.path.exists(os.path.join(case, "ST_N200_e0.8.partial.h5")))

    def test_a_failing_case_leaves_the_others_finished(self):
        r = vibrobox("sweep", os.path.join(SOURCE, "tests/data/sweep/one-fails.toml"), "--out", self.out)
        self.assertEqual(r.returncode, 1)
        self.assertIn("failed", r.stderr)
        with open(os.path.join(self.out, "manifest.json")) as f:
            states = {c["name"]: c["state"] for c in json.load(f)["cases"]}
        self.assertEqual(states, {"warmup0_seed1": "done", "warmup20000_seed1": "failed",
                                  "warmup0_seed2": "done", "warmup20000_seed2": "failed"})
        with open(os.path.join(self.out, "cases", "warmup20000_seed1", "case.log")) as f:
            self.assertIn("before the end of the warm-up", f.read())
        for ok in ["warmup0_seed1", "warmup0_seed2"]:
            self.assertTrue(os.path.exists(os.path.join(self.out, "cases", ok, "fig4a.png")))
        # Only the failed cases are run again.
        r = vibrobox("sweep", os.path.join(SOURCE, "tests/data/sweep/one-fails.toml"), "--out", self.out)
        self.assertIn("2 done already, 2 to run", r.stderr)

    def test_bad_sweep_files(self):
        bad = os.path.join(self.tmp.name, "bad.toml")
        with open(bad, "w") as f:
            f.write('base = "%s"\n[vary]\n"gas.N" = [100, 0]\n' % os.path.join(SOURCE, "tests/data/minimal.toml"))
        r = vibrobox("sweep", bad, "--out", self.out)
        self.assertEqual(r.returncode, 2)
        self.assertIn("gas.N = 0", r.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.out, "cases")))  # refused before any work
        with open(bad, "w") as f:
            f.write('[vary]\n"gas.N" = [100]\n')
        r = vibrobox("sweep", bad)
        self.assertEqual(r.returncode, 2)
        self.assertIn("base", r.stderr)


class Thumbs(unittest.TestCase):
    def test_good_and_broken_inputs(self):
        with tempfile.TemporaryDirectory() as tmp:
            r = vibrobox("run", os.path.join(SOURCE, "tests/data/minimal.toml"), "--out", tmp, "--quiet")
            self.assertEqual(r.returncode, 0, r.stderr)
            junk = os.path.join(tmp, "junk.h5")
            with open(junk, "w") as f:
                f.write("not hdf5")
            out = os.path.join(tmp, "thumbs")
            r = vibrobox("thumbs", "default.h5", os.path.join("..", os.path.basename(tmp), "default.h5"),
                         os.path.join(SOURCE, "scenes/fig1.toml"), junk, os.path.join(tmp, "missing.h5"),
                         os.path.join(SOURCE, "tests/data/bad/e_zero.toml"), "--out", out, "--size", "160x90",
                         "--sheet", os.path.join(tmp, "sheet.png"), cwd=tmp)
            self.assertEqual(r.returncode, 1)
            # Named from the whole path: the same file name in two folders does not collide.
            fig1 = "-".join(p for p in os.path.normpath(os.path.join(SOURCE, "scenes/fig1.toml")).split(os.sep) if p)
            up = "up-" + os.path.basename(tmp) + "-default.h5.png"
            self.assertEqual(sorted(os.listdir(out)), sorted(["default.h5.png", up, fig1 + ".png"]))
            for name in ["junk.h5", "missing.h5", "e_zero.toml"]:
                self.assertIn(name, r.stderr)
            from PIL import Image
            with Image.open(os.path.join(out, "default.h5.png")) as im:
                self.assertEqual(im.size, (160, 90))
            # The contact sheet: every thumbnail drawn, with its caption; the HTML links each.
            with Image.open(os.path.join(tmp, "sheet.png")) as im:
                self.assertGreater(im.size[0], 3 * 160)
                self.assertGreater(im.size[1], 90 + 3 * 12)
            html = open(os.path.join(tmp, "sheet.html")).read()
            for name in os.listdir(out):
                self.assertIn('src="thumbs/' + name + '"', html)
            self.assertIn("ST Sym, N = 1200, e = 0.8", html)  # default.h5's drive, N and e
            self.assertIn("3 cells: N = ", html)               # fig1's cells by their labels
            self.assertIn("perigee, phase 0.00, t = ", html)  # fig1: run on to perigee after its warm-ups
            self.assertIn("last snapshot, phase 0.", html)     # a data file: its last snapshot, at its phase
            r = vibrobox("thumbs", os.path.join(tmp, "default.h5"), "--out", out, "--size", "big")
            self.assertNotEqual(r.returncode, 0)
            # Without a trajectory there is nothing to draw, and the message says which key keeps one.
            r = vibrobox("run", os.path.join(SOURCE, "tests/data/minimal.toml"), "--out", os.path.join(tmp, "nt"),
                         "--quiet", "--set", "data.trajectory=false")
            self.assertEqual(r.returncode, 0, r.stderr)
            r = vibrobox("thumbs", os.path.join(tmp, "nt", "default.h5"), "--out", out)
            self.assertEqual(r.returncode, 1)
            self.assertIn("data.trajectory = true", r.stderr)

    def test_thumbnails_lie_as_images_of_their_size_do(self):
        # The same orientation rule as images (camera = "auto"): the wide thumbnail lies, the tall
        # one stands; the wide one's balls span most of its width.
        from PIL import Image
        scene = os.path.join(SOURCE, "tests/data/minimal.toml")
        with tempfile.TemporaryDirectory() as tmp:
            spans = {}
            for size in ("320x180", "180x320"):
                out = os.path.join(tmp, size)
                r = vibrobox("thumbs", "minimal.toml", "--out", out, "--size", size, "--quiet",
                             cwd=os.path.dirname(scene))
                self.assertEqual(r.returncode, 0, r.stderr)
                with Image.open(os.path.join(out, "minimal.toml.png")) as im:
                    rgb = im.convert("RGB")
                    w, h = rgb.size
                    cols = [x for x in range(w) if any(max(rgb.getpixel((x, y))) - min(rgb.getpixel((x, y))) > 60
                                                     for y in range(0, h, 2))]
                    rows = [y for y in range(h) if any(max(rgb.getpixel((x, y))) - min(rgb.getpixel((x, y))) > 60
                                                     for x in range(0, w, 2))]
                    spans[size] = (cols[-1] - cols[0], rows[-1] - rows[0])
            self.assertGreater(spans["320x180"][0], 0.8 * 320)  # lying: z across the width
            self.assertGreater(spans["180x320"][1], 0.8 * 320)  # standing: z up the height
            self.assertGreater(spans["180x320"][1], 2.5 * spans["180x320"][0])  # a 20 x 60 cell

    def test_scene_thumbnails_at_the_asked_phase(self):
        # --phase: the scene is simulated on to the next perigee or apogee after its warm-up.
        from PIL import Image
        scene = os.path.join(SOURCE, "tests/data/minimal.toml")
        with tempfile.TemporaryDirectory() as tmp:
            for phase, expected in (("perigee", 0.0), ("apogee", 0.5)):
                out = os.path.join(tmp, phase)
                r = vibrobox("thumbs", scene, "--out", out, "--size", "160x90", "--phase", phase, "--quiet")
                self.assertEqual(r.returncode, 0, r.stderr)
                with Image.open(os.path.join(out, os.path.normpath(scene).strip(os.sep).replace(os.sep, "-") + ".png")) as im:
                    self.assertAlmostEqual(float(im.text["phase"]) % 1.0, expected, delta=1e-9)
                    self.assertAlmostEqual((float(im.text["time"]) / 4.0) % 1.0, expected, delta=1e-9)


if __name__ == "__main__":
    unittest.main()
