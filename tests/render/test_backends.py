"""The OpenGL backends (README, "Rendering backends"): images, a movie and thumbnails drawn through
EGL and through OSMesa agree to one level per channel; the log line names the platform that drew
and says whether its renderer is software; auto takes an EGL device only where EGL lists one that
is a GPU (asked here of libEGL itself, through ctypes: no GPU here, Mesa's software device only, so
EGL surfaceless on llvmpipe); a backend that cannot start is one error naming what was tried and
what to install, and auto falls back past it.

Run by CTest with Debian's /usr/bin/python3; VIBROBOX names the binary, SOURCE the source tree.
"""
import ctypes
import glob
import os
import re
import subprocess
import tempfile
import unittest

import numpy as np
from PIL import Image

VIBROBOX = os.environ["VIBROBOX"]
SOURCE = os.environ["SOURCE"]

SCENE = """name = "backends"
[gas]
N = 300
[run]
collisions = 3000
[[image]]
phases = ["perigee"]
size = [320, 400]
camera = "oblique"
[[movie]]
duration = 0.4
fps = 10
size = [320, 240]
"""


def egl_gpu_count():
    """How many EGL devices are GPUs, as libEGL lists them: those without EGL_MESA_device_software
    (Mesa's llvmpipe device). None when EGL cannot list devices."""
    try:
        egl = ctypes.CDLL("libEGL.so.1")
    except OSError:
        return None
    egl.eglGetProcAddress.restype = ctypes.c_void_p
    egl.eglGetProcAddress.argtypes = [ctypes.c_char_p]
    query, string = egl.eglGetProcAddress(b"eglQueryDevicesEXT"), egl.eglGetProcAddress(b"eglQueryDeviceStringEXT")
    if not query or not string:
        return None
    query = ctypes.CFUNCTYPE(ctypes.c_uint, ctypes.c_int, ctypes.POINTER(ctypes.c_void_p),
                             ctypes.POINTER(ctypes.c_int))(query)
    string = ctypes.CFUNCTYPE(ctypes.c_char_p, ctypes.c_void_p, ctypes.c_int)(string)
    devices, n = (ctypes.c_void_p * 32)(), ctypes.c_int()
    if not query(32, devices, ctypes.byref(n)):
        return None
    return sum(b"EGL_MESA_device_software" not in (string(devices[i], 0x3055) or b"").split() for i in range(n.value))


def rendering_line(log):
    """The log's `rendering with ...` line (the same for every picture of a run)."""
    lines = [l for l in log.splitlines() if l.startswith("vibrobox: rendering with ")]
    assert lines, log
    return lines[0][len("vibrobox: rendering with "):]


def vibrobox(*args, env=None):
    e = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    e.update(env or {})
    return subprocess.run([VIBROBOX, *args], capture_output=True, text=True, env=e)


def frames(mp4):
    """The movie's frames as RGB arrays (ffmpeg decodes)."""
    out = subprocess.run(["ffmpeg", "-v", "error", "-i", mp4, "-f", "rawvideo", "-pix_fmt", "rgb24", "-"],
                         capture_output=True, check=True).stdout
    probe = subprocess.run(["ffprobe", "-v", "error", "-select_streams", "v:0", "-show_entries",
                            "stream=width,height", "-of", "csv=p=0", mp4], capture_output=True, text=True, check=True)
    w, h = map(int, probe.stdout.strip().split(","))
    return np.frombuffer(out, np.uint8).reshape(-1, h, w, 3)


def pixels(path):
    return np.asarray(Image.open(path).convert("RGB")).astype(int)


class Backends(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.scene = os.path.join(cls.tmp.name, "backends.toml")
        with open(cls.scene, "w") as f:
            f.write(SCENE)
        cls.logs = {}
        for backend in ("egl", "osmesa"):
            out = os.path.join(cls.tmp.name, backend)
            r = vibrobox("run", cls.scene, "--out", out, "--set", f"render.backend={backend}")
            assert r.returncode == 0, r.stderr
            t = vibrobox("thumbs", cls.scene, "--out", os.path.join(out, "thumbs"), "--backend", backend)
            assert t.returncode == 0, t.stderr
            cls.logs[backend] = r.stderr + t.stderr

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def path(self, backend, name):
        return os.path.join(self.tmp.name, backend, name)

    def assert_what_egl_takes_here(self, line):
        gpus = egl_gpu_count()
        if gpus == 0:  # this machine: Mesa's software device only
            self.assertRegex(line, r"^EGL surfaceless \(Mesa[^)]*\): OpenGL .*llvmpipe.*; software renderer \(llvmpipe\)$")
        elif gpus:
            self.assertRegex(line, r"^EGL device \d+ of \d+ \[.*\] \(.*\): OpenGL .*; GPU$")

    def test_each_says_which_platform_drew_and_that_llvmpipe_is_software(self):
        self.assert_what_egl_takes_here(rendering_line(self.logs["egl"]))
        self.assertRegex(rendering_line(self.logs["osmesa"]), r"^OSMesa: OpenGL .*llvmpipe.*; software renderer \(llvmpipe\)$")
        self.assertNotIn("OSMesa", self.logs["egl"])
        self.assertEqual(len(set(re.findall(r"rendering with .*", self.logs["egl"]))), 1)  # run and thumbs agree

    def test_images_agree_to_one_level(self):
        a, b = pixels(self.path("egl", "backends-perigee.png")), pixels(self.path("osmesa", "backends-perigee.png"))
        self.assertEqual(a.shape, b.shape)
        self.assertLessEqual(np.abs(a - b).max(), 1)
        self.assertGreater(np.ptp(a), 100)  # a picture, not a blank

    def test_thumbnails_agree_to_one_level(self):
        # Named from the scene's whole path: the one PNG of each folder.
        a = pixels(glob.glob(self.path("egl", "thumbs/*backends.toml.png"))[0])
        b = pixels(glob.glob(self.path("osmesa", "thumbs/*backends.toml.png"))[0])
        self.assertEqual(a.shape, (180, 320, 3))
        self.assertLessEqual(np.abs(a - b).max(), 1)

    def test_movies_have_the_same_frames(self):
        a, b = frames(self.path("egl", "backends.mp4")), frames(self.path("osmesa", "backends.mp4"))
        self.assertEqual(a.shape, b.shape)
        self.assertEqual(len(a), 4)
        # The same rendered frames give the same encoding; one level of rendering difference may
        # move an encoder decision, so the decoded frames are held to one level on average.
        self.assertLessEqual(np.abs(a.astype(int) - b.astype(int)).mean(), 1.0)
        self.assertGreater(np.abs(a[0].astype(int) - a[-1].astype(int)).mean(), 0.1)  # the gas moves

    def test_auto_takes_a_gpu_only_where_egl_lists_one_and_falls_back_to_osmesa(self):
        r = vibrobox("thumbs", self.scene, "--out", os.path.join(self.tmp.name, "auto"))
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotEqual(egl_gpu_count(), None, "libEGL here lists its devices")
        self.assert_what_egl_takes_here(rendering_line(r.stderr))
        r = vibrobox("thumbs", self.scene, "--out", os.path.join(self.tmp.name, "fallback"),
                     env={"VIBROBOX_EGL_LIBRARY": "/nonexistent/libEGL.so.1"})
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertRegex(rendering_line(r.stderr), r"^OSMesa: .*; software renderer \(llvmpipe\)$")

    def test_a_backend_that_cannot_start_is_one_error_saying_what_to_install(self):
        r = vibrobox("run", self.scene, "--out", os.path.join(self.tmp.name, "noegl"), "--set", "render.backend=egl",
                     env={"VIBROBOX_EGL_LIBRARY": "/nonexistent/libEGL.so.1"})
        self.assertEqual(r.returncode, 1, r.stderr)
        lines = [l for l in r.stderr.splitlines() if l.startswith("vibrobox: error")]
        self.assertEqual(len(lines), 1, r.stderr)
        self.assertIn('render.backend = "egl" cannot start', lines[0])
        self.assertIn("apt-get install libegl1 libegl-mesa0", lines[0])
        r = vibrobox("thumbs", self.scene, "--out", os.path.join(self.tmp.name, "none"),
                     env={"VIBROBOX_EGL_LIBRARY": "/nonexistent/libEGL.so.1",
                          "VIBROBOX_OSMESA_LIBRARY": "/nonexistent/libOSMesa.so.8"})
        self.assertNotEqual(r.returncode, 0)
        for tried in ("EGL", "OSMesa", "libosmesa6", "libegl1"):
            self.assertIn(tried, r.stderr)

    def test_an_unknown_backend_is_refused_naming_the_key(self):
        r = vibrobox("check", self.scene, "--set", "render.backend=vulkan")
        self.assertEqual(r.returncode, 2)
        self.assertIn("render.backend", r.stderr)
        self.assertIn("osmesa", r.stderr)


if __name__ == "__main__":
    unittest.main()
