"""The OpenGL backends (README, "Rendering backends"): images, a movie and thumbnails drawn through
EGL on Mesa's software device (render.backend = "llvmpipe") and through OSMesa agree to one level
per channel, llvmpipe pinned on both sides whatever GPU the machine has; the log line names the
platform that drew and says whether its renderer is software; auto takes an EGL device only where
EGL lists one that is a GPU (asked here of libEGL itself, through ctypes: no GPU here, Mesa's
software device only, so EGL surfaceless on llvmpipe) and says why it draws in software; egl with
no GPU is one error, before the run, naming each try and what to install; a device asked that
EGL does not list is named. Where EGL lists a GPU, its pictures are held to llvmpipe's by
`gpu_agrees`, whose tolerance is derived below and tested here on pictures that differ as a GPU's
would (other antialiasing) and as a bug's would (other shading).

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
        for backend in ("llvmpipe", "osmesa"):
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
        self.assertRegex(rendering_line(self.logs["llvmpipe"]),
                         r"^EGL device \d+ of \d+ \[Mesa's software device\] \(Mesa[^)]*\): OpenGL .*llvmpipe.*; "
                         r"software renderer \(llvmpipe\)$")
        self.assertRegex(rendering_line(self.logs["osmesa"]), r"^OSMesa: OpenGL .*llvmpipe.*; software renderer \(llvmpipe\)$")
        self.assertNotIn("OSMesa", self.logs["llvmpipe"])
        self.assertEqual(len(set(re.findall(r"rendering with .*", self.logs["llvmpipe"]))), 1)  # run and thumbs agree
        for log in self.logs.values():  # software asked: nothing fell back
            self.assertNotIn("rendering in software", log)

    def test_images_agree_to_one_level(self):
        a, b = pixels(self.path("llvmpipe", "backends-perigee.png")), pixels(self.path("osmesa", "backends-perigee.png"))
        self.assertEqual(a.shape, b.shape)
        self.assertLessEqual(np.abs(a - b).max(), 1)
        self.assertGreater(np.ptp(a), 100)  # a picture, not a blank

    def test_thumbnails_agree_to_one_level(self):
        # Named from the scene's whole path: the one PNG of each folder.
        a = pixels(glob.glob(self.path("llvmpipe", "thumbs/*backends.toml.png"))[0])
        b = pixels(glob.glob(self.path("osmesa", "thumbs/*backends.toml.png"))[0])
        self.assertEqual(a.shape, (180, 320, 3))
        self.assertLessEqual(np.abs(a - b).max(), 1)

    def test_movies_have_the_same_frames(self):
        a, b = frames(self.path("llvmpipe", "backends.mp4")), frames(self.path("osmesa", "backends.mp4"))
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
        if egl_gpu_count() == 0:  # in software: the log says so, and why
            why = [l for l in r.stderr.splitlines() if l.startswith("vibrobox: rendering in software, no GPU: ")]
            self.assertEqual(len(why), 1, r.stderr)
            self.assertIn("[Mesa's software device]: not a GPU", why[0])
            self.assertIn("EGL surfaceless renders with llvmpipe", why[0])
        r = vibrobox("thumbs", self.scene, "--out", os.path.join(self.tmp.name, "fallback"),
                     env={"VIBROBOX_EGL_LIBRARY": "/nonexistent/libEGL.so.1"})
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertRegex(rendering_line(r.stderr), r"^OSMesa: .*; software renderer \(llvmpipe\)$")

    def test_a_backend_that_cannot_start_is_one_error_saying_what_to_install(self):
        r = vibrobox("run", self.scene, "--out", os.path.join(self.tmp.name, "noegl"), "--set", "render.backend=llvmpipe",
                     env={"VIBROBOX_EGL_LIBRARY": "/nonexistent/libEGL.so.1"})
        self.assertEqual(r.returncode, 1, r.stderr)
        lines = [l for l in r.stderr.splitlines() if l.startswith("vibrobox: error")]
        self.assertEqual(len(lines), 1, r.stderr)
        self.assertIn('render.backend = "llvmpipe" cannot start', lines[0])
        self.assertIn("apt-get install libegl1 libegl-mesa0", lines[0])
        r = vibrobox("thumbs", self.scene, "--out", os.path.join(self.tmp.name, "none"),
                     env={"VIBROBOX_EGL_LIBRARY": "/nonexistent/libEGL.so.1",
                          "VIBROBOX_OSMESA_LIBRARY": "/nonexistent/libOSMesa.so.8"})
        self.assertNotEqual(r.returncode, 0)
        for tried in ("EGL", "OSMesa", "libosmesa6", "libegl1"):
            self.assertIn(tried, r.stderr)

    def test_egl_without_a_gpu_is_one_error_before_the_run_naming_each_try_and_what_to_do(self):
        if egl_gpu_count() != 0:
            self.skipTest("EGL lists a GPU here")
        out = os.path.join(self.tmp.name, "egl")
        r = vibrobox("run", self.scene, "--out", out, "--set", "render.backend=egl")
        self.assertEqual(r.returncode, 1, r.stderr)
        lines = [l for l in r.stderr.splitlines() if l.startswith("vibrobox: error")]
        self.assertEqual(len(lines), 1, r.stderr)
        for said in ('render.backend = "egl" cannot start', "[Mesa's software device]: not a GPU",
                     "EGL surfaceless: renders with llvmpipe, in software: not a GPU", "NVIDIA_DRIVER_CAPABILITIES",
                     "libegl-mesa0", 'render.backend = "auto" or "llvmpipe"'):
            self.assertIn(said, lines[0])
        self.assertNotIn("warm-up", r.stderr)  # stopped before the simulation
        self.assertEqual(glob.glob(os.path.join(out, "*")), [])  # and wrote nothing
        # thumbs alike, and a device EGL does not list is named with the devices it does.
        t = vibrobox("thumbs", self.scene, "--out", os.path.join(self.tmp.name, "eglthumbs"), "--backend", "egl",
                     "--device", "/dev/dri/renderD131")
        self.assertEqual(t.returncode, 1, t.stderr)
        self.assertIn("render.device = /dev/dri/renderD131: EGL lists no such device (devices: 0 [Mesa's software device])",
                      t.stderr)
        for bad in ("gpu0", "/dev/nvidia0"):
            t = vibrobox("run", self.scene, "--out", os.path.join(self.tmp.name, "eglbad"), env={"VIBROBOX_EGL_DEVICE": bad})
            self.assertEqual(t.returncode, 1, t.stderr)
            self.assertIn(f"VIBROBOX_EGL_DEVICE={bad}: expected a device index", t.stderr)

    def test_a_device_is_asked_by_index_or_drm_node_and_only_for_a_gpu(self):
        r = vibrobox("check", self.scene, "--set", "render.device=gpu1")
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("render.device", r.stderr)
        self.assertIn("/dev/dri/renderD128", r.stderr)
        r = vibrobox("check", self.scene, "--set", "render.device=1", "--set", "render.backend=osmesa")
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("chooses a GPU", r.stderr)
        self.assertEqual(vibrobox("check", self.scene, "--set", "render.device=/dev/dri/renderD129").returncode, 0)

    def test_an_unknown_backend_is_refused_naming_the_key(self):
        r = vibrobox("check", self.scene, "--set", "render.backend=vulkan")
        self.assertEqual(r.returncode, 2)
        self.assertIn("render.backend", r.stderr)
        self.assertIn("osmesa", r.stderr)
        self.assertIn("llvmpipe", r.stderr)


def edges(img, contrast=24):
    """Where a picture has an edge: pixels whose 3x3 neighbourhood spans more than `contrast`
    levels in a channel (a sphere's rim, a line, a letter), grown by one pixel."""
    h, w, _ = img.shape
    pad = np.pad(img, ((1, 1), (1, 1), (0, 0)), mode="edge")
    stack = np.stack([pad[y:y + h, x:x + w] for y in range(3) for x in range(3)])
    edge = (stack.max(axis=0) - stack.min(axis=0)).max(axis=2) > contrast
    grown = np.pad(edge, 1)
    return np.stack([grown[y:y + h, x:x + w] for y in range(3) for x in range(3)]).any(axis=0)


def gpu_agrees(gpu, soft):
    """Whether a GPU's picture is llvmpipe's, up to what may differ between drivers. Off the edges
    a pixel is a shaded surface: the same shader in single precision on both, so the colours agree
    to the rounding of a few float operations, one level, and two where a rounding lands on a
    level's boundary; held in 99.9% of those pixels (a few may fall on a line a driver rasterises
    a pixel away). On the edges, sample positions and coverage rules differ (a GPU's 4 or 8
    samples, llvmpipe's), so a pixel there may take any value between its neighbours'; but the
    coverage of a shape is the same to within its rim's pixels, so each channel's mean over the
    picture agrees to half a level."""
    if gpu.shape != soft.shape:
        return False
    diff = np.abs(gpu.astype(int) - soft.astype(int)).max(axis=2)
    flat = ~edges(soft)
    return bool(np.mean(diff[flat] <= 2) >= 0.999 and
                np.abs(gpu.astype(float).mean(axis=(0, 1)) - soft.astype(float).mean(axis=(0, 1))).max() <= 0.5)


class GpuAgainstLlvmpipe(unittest.TestCase):
    """The comparison, on pictures that differ as a GPU's would and as a bug's would; then, where
    EGL lists a GPU, the GPU's picture against llvmpipe's."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.scene = os.path.join(cls.tmp.name, "compare.toml")
        with open(cls.scene, "w") as f:
            # Balls some 15 pixels across, so that their shaded insides are not all rim.
            f.write(SCENE.replace("[[movie]]\nduration = 0.4\nfps = 10\nsize = [320, 240]\n", "")
                    .replace("size = [320, 400]", "size = [960, 1200]"))

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def picture(self, name, *sets):
        out = os.path.join(self.tmp.name, name)
        args = [a for s in sets for a in ("--set", s)]
        r = vibrobox("run", self.scene, "--out", out, "--quiet", *args)
        self.assertEqual(r.returncode, 0, r.stderr)
        return pixels(os.path.join(out, "backends-perigee.png"))

    def test_the_comparison_passes_other_antialiasing_and_fails_other_shading(self):
        soft = self.picture("one", "render.backend=llvmpipe", "image.1.samples=1")
        self.assertTrue(gpu_agrees(soft, soft))
        # Multisampled edges instead of analytic ones: as a GPU's rims differ from llvmpipe's.
        ms = self.picture("four", "render.backend=llvmpipe", "image.1.samples=4")
        self.assertGreater(np.abs(ms - soft).max(), 40)  # the rims differ much
        self.assertTrue(gpu_agrees(ms, soft))
        # A bug's differences: the balls drawn unlit, or every colour a few levels off.
        self.assertFalse(gpu_agrees(self.picture("flat", "render.backend=llvmpipe", "image.1.lighting=false"), soft))
        self.assertFalse(gpu_agrees(np.clip(soft - 3, 0, 255), soft))
        shifted = soft.copy()
        shifted[300:420, 300:420] = np.clip(shifted[300:420, 300:420] - 4, 0, 255)
        self.assertFalse(gpu_agrees(shifted, soft))

    def test_a_gpu_draws_llvmpipes_picture(self):
        if not egl_gpu_count():
            self.skipTest("EGL lists no GPU here")
        self.assertTrue(gpu_agrees(self.picture("gpu", "render.backend=egl"), self.picture("soft", "render.backend=llvmpipe")))


if __name__ == "__main__":
    unittest.main()
