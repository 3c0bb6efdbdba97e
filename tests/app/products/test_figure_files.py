"""Figures as files a journal takes: the page is the style's size, the fonts are embedded, the axes
say their units, titles go when asked, and a bad style is refused with what is allowed.

Run by CTest with Debian's /usr/bin/python3 (poppler-utils: pdfinfo, pdffonts, pdftotext).
"""
import os
import re
import subprocess
import tempfile
import unittest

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


if __name__ == "__main__":
    unittest.main()
