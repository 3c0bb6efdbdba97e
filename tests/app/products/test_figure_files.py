"""Figures as files a journal takes: the page is the style's size, the fonts are embedded, the axes
say their units, titles go when asked, and a bad style is refused with what is allowed. At units
that are not the paper's (b = 1.5, T = 2.4: V_e = 2.5; a 12 x 12 x 40 cell) the axes' ticks span
the data in the units the axes name (V_z / V_e, T / m V_e^2, z / D, s / b), as the data file holds
them divided by V_e.

Run by CTest with Debian's /usr/bin/python3 (poppler-utils: pdfinfo, pdffonts, pdftotext).
"""
import os
import re
import subprocess
import tempfile
import unittest

import h5py
import numpy as np

VIBROBOX = os.environ["VIBROBOX"]
SOURCE = os.environ["SOURCE"]


def vibrobox(*args):
    return subprocess.run([VIBROBOX, *args], capture_output=True, text=True)


def tool(*args):
    return subprocess.run(args, capture_output=True, text=True, check=True).stdout


def page_size(pdf):
    m = re.search(r"Page size:\s+([0-9.]+) x ([0-9.]+) pts", tool("pdfinfo", pdf))
    return float(m.group(1)), float(m.group(2))


class FigureFiles(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.dir = cls.tmp.name
        scene = os.path.join(cls.dir, "styled.toml")
        with open(scene, "w") as f:
            f.write('name = "styled"\n[gas]\nN = 600\ne = 0.8\nseed = 2\n'
                    '[run]\nwarmup = 12000\ncollisions = 36000\n[data]\ntrajectory = false\n'
                    '[[plot]]\nfigure = "fig4c"\nformat = "pdf"\nstyle = "column"\ntitle = false\n'
                    '[[plot]]\nfigure = "fig4a"\nformat = "png"\nstyle = "slide"\n'
                    '[[plot]]\nfigure = "profiles"\nformat = "pdf"\nwidth = "12cm"\nheight = "15cm"\nfont_size = 9\n')
        r = vibrobox("run", scene, "--out", cls.dir, "--quiet")
        assert r.returncode == 0, r.stderr
        cls.data = os.path.join(cls.dir, "styled.h5")

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_scene_styles_set_the_page(self):
        w, h = page_size(os.path.join(self.dir, "fig4c.pdf"))
        self.assertAlmostEqual(w, 3.4 * 72, delta=0.1)  # a journal column
        self.assertAlmostEqual(h, 0.75 * 3.4 * 72, delta=0.1)
        w, h = page_size(os.path.join(self.dir, "profiles.pdf"))
        self.assertAlmostEqual(w, 12 / 2.54 * 72, delta=0.1)
        self.assertAlmostEqual(h, 15 / 2.54 * 72, delta=0.1)
        # The slide PNG: 10 in x 5.625 in at 192 dpi.
        with open(os.path.join(self.dir, "fig4a.png"), "rb") as f:
            head = f.read(24)
        self.assertEqual(int.from_bytes(head[16:20], "big"), 1920)
        self.assertEqual(int.from_bytes(head[20:24], "big"), 1080)

    def test_fonts_are_embedded_and_axes_have_units(self):
        for style in ("column", "page", "slide"):
            out = os.path.join(self.dir, style)
            for figure in ("fig4a", "fig4b", "fig4c", "profiles", "fig3a"):
                r = vibrobox("plot", self.data, "--figure", figure, "--format", "pdf", "--style", style, "--out", out)
                self.assertEqual(r.returncode, 0, r.stderr)
                pdf = os.path.join(out, figure + ".pdf")
                fonts = tool("pdffonts", pdf).splitlines()[2:]
                self.assertTrue(fonts, figure)
                for line in fonts:
                    self.assertEqual(line.split()[-5], "yes", line)  # the "emb" column
                text = tool("pdftotext", "-raw", pdf, "-")
                units = {"fig4a": ["V_z / V_e".replace("_", ""), "Ve p(Vz | z)"], "fig4b": ["per bin", "z / D"],
                         "fig4c": ["m Ve", "z / D"], "profiles": ["balls per bin", "m Ve", "z / D"],
                         "fig3a": ["t / T", "s(t) / b"]}[figure]
                flat = re.sub(r"\s+", " ", text)
                for unit in units:
                    self.assertIn(unit, flat.replace("V z", "Vz").replace("V e", "Ve"), (figure, style, flat[:300]))
            w, _ = page_size(os.path.join(out, "fig4a.pdf"))
            self.assertAlmostEqual(w, {"column": 3.4, "page": 7.0, "slide": 10.0}[style] * 72, delta=0.1)

    def test_title_off_and_sizes_from_the_command_line(self):
        text = tool("pdftotext", os.path.join(self.dir, "fig4c.pdf"), "-")
        self.assertNotIn("N = 600", text)  # title = false in the scene
        out = os.path.join(self.dir, "cli")
        r = vibrobox("plot", self.data, "--figure", "fig4c", "--format", "pdf", "--width", "90mm",
                     "--height", "2.5in", "--font-size", "7", "--out", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        w, h = page_size(os.path.join(out, "fig4c.pdf"))
        self.assertAlmostEqual(w, 90 / 25.4 * 72, delta=0.1)
        self.assertAlmostEqual(h, 2.5 * 72, delta=0.1)
        self.assertIn("N = 600", tool("pdftotext", os.path.join(out, "fig4c.pdf"), "-"))
        r = vibrobox("plot", self.data, "--figure", "fig4b", "--format", "png", "--dpi", "100", "--style", "column",
                     "--no-title", "--out", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(os.path.join(out, "fig4b.png"), "rb") as f:
            self.assertEqual(int.from_bytes(f.read(24)[16:20], "big"), 340)  # 3.4 in at 100 dpi

    def test_bad_styles_are_refused(self):
        for args, message in [(["--width", "3.4"], "--width 3.4: expected a number with a unit"),
                              (["--width", "-2in"], "expected a number with a unit"),
                              (["--style", "poster"], "--style"),
                              (["--dpi", "300", "--format", "pdf"], "--dpi applies to --format png and mp4 only")]:
            r = vibrobox("plot", self.data, "--figure", "fig4c", "--out", os.path.join(self.dir, "bad"), *args)
            self.assertNotEqual(r.returncode, 0, args)
            self.assertIn(message, r.stderr, args)
        scene = os.path.join(self.dir, "bad.toml")
        for line, message in [('width = "7"', "width = \"7\": expected a number with a unit"),
                              ('style = "poster"', "style"),
                              ('format = "pdf"\ndpi = 300', "applies to format = \"png\" only"),
                              ('font_size = 100', "font_size")]:
            with open(scene, "w") as f:
                f.write('[gas]\nN = 20\n[[plot]]\nfigure = "fig4c"\n' + line + "\n")
            r = vibrobox("check", scene)
            self.assertEqual(r.returncode, 2, line)
            self.assertIn(message, r.stderr, line)
            self.assertIn("bad.toml:", r.stderr, line)


def ticks(pdf, axis):
    """The numbers of a figure's axis ticks, from the PDF's words and their boxes: the x axis's are
    the lowest row of three or more numbers, the y axis's the right-aligned column of three or more."""
    html = tool("pdftotext", "-bbox", pdf, "-")
    words = []
    for m in re.finditer(r'<word xMin="([0-9.]+)" yMin="([0-9.]+)" xMax="([0-9.]+)" yMax="([0-9.]+)">([^<]*)</word>', html):
        try:
            words.append((float(m.group(1)), float(m.group(2)), float(m.group(3)), float(m.group(5).replace("\u2212", "-"))))
        except ValueError:
            pass
    key = (lambda w: round(w[1])) if axis == "x" else (lambda w: round(w[2]))
    groups = {}
    for w in words:
        groups.setdefault(key(w), []).append(w[3])
    groups = {k: v for k, v in groups.items() if len(v) >= 3}
    return sorted(groups[max(groups)] if axis == "x" else groups[min(groups)])


class FigureFilesAtOtherUnits(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.dir = cls.tmp.name
        scene = os.path.join(cls.dir, "units.toml")
        with open(scene, "w") as f:
            f.write('name = "units"\n[cell]\nsize = [12, 12, 40]\n[gas]\nN = 300\ne = 0.8\nseed = 5\n'
                    '[drive]\nlaw = "sawtooth"\namplitude = 1.5\nperiod = 2.4\n'
                    '[run]\nwarmup = 6000\ncollisions = 24000\n[data]\ntrajectory = false\n')
        r = vibrobox("run", scene, "--out", cls.dir, "--quiet")
        assert r.returncode == 0, r.stderr
        cls.data = os.path.join(cls.dir, "units.h5")
        with h5py.File(cls.data, "r") as f:
            cls.v_e = float(f["stats"].attrs["V_e"])
            cls.vmax = float(np.max(np.abs(f["stats/pdf_vz/v"][()])))
            cls.t_max = max(float(np.nanmax(f["stats/" + q + "_pair"][()][:4])) for q in ("T_plus", "T_minus"))
            cls.z_pair = f["stats/z_pair"][()]

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def plot(self, figure):
        r = vibrobox("plot", self.data, "--figure", figure, "--format", "pdf", "--out", self.dir, "--force")
        self.assertEqual(r.returncode, 0, r.stderr)
        return os.path.join(self.dir, figure + ".pdf")

    def test_the_data_file_and_stats_say_the_scenes_ve(self):
        self.assertAlmostEqual(self.v_e, 2.5, places=12)
        self.assertIn("V_e = 2.5", vibrobox("stats", self.data).stdout)

    def test_pdf_speeds_are_plotted_in_ve(self):
        x = ticks(self.plot("fig4a"), "x")
        # The axis ends at the speeds drawn (in V_e): above the fastest of the slowest position's
        # balls, and no further than a quarter step past the fastest of any position's.
        with h5py.File(self.data, "r") as f:
            v = f["stats/pdf_vz/v"][()] / self.v_e
            count = f["stats/pdf_vz/count"][()][-1]  # the whole run, [position][bin]
        reach = [max(abs(v[count[k] > 0])) for k in range(count.shape[0]) if count[k].any()]
        step = x[1] - x[0]
        self.assertLessEqual(max(x), max(reach) + step / 4, (x, reach))
        self.assertGreaterEqual(max(x) + step, min(reach), (x, reach))
        self.assertLess(max(reach), self.vmax / self.v_e)  # the data end inside the range: a real test
        self.assertAlmostEqual(min(x), -max(x), delta=2 * step)

    def test_temperatures_are_plotted_in_m_ve2_along_z_over_d(self):
        pdf = self.plot("fig4c")
        y, x = ticks(pdf, "y"), ticks(pdf, "x")
        top = self.t_max / self.v_e ** 2
        step = y[1] - y[0]
        self.assertGreaterEqual(max(y) + step, top, y)  # the curves (and bands) reach the top tick
        self.assertLessEqual(max(y) - 2 * step, top, y)
        self.assertLessEqual(max(x) - (x[1] - x[0]), self.z_pair[-1], x)  # z / D up to 40, not 60
        self.assertGreaterEqual(max(x) + (x[1] - x[0]), self.z_pair[-1], x)

    def test_the_drive_is_plotted_as_s_over_b_with_b_and_t_in_its_title(self):
        pdf = self.plot("fig3a")
        self.assertIn("b = 1.5 D, T = 2.4", tool("pdftotext", pdf, "-"))
        y = ticks(pdf, "y")
        self.assertLessEqual(max(y), 1.5, y)  # the axis holds [-1.15, 1.15]
        self.assertGreaterEqual(max(y), 1.0, y)


if __name__ == "__main__":
    unittest.main()
