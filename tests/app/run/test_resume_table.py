"""Every kind of scene a user can ask for, killed and resumed: a table of scenes, each a small base
scene with a few keys changed (smooth and rough; trajectory on and off; phase statistics; images,
movies and figures; several cells; the automatic warm-up, killed in it and after it; until_converged;
time and collision sampling; every wall law; gravity and g-jitter). Each row is run uninterrupted, then killed with
SIGKILL at chosen points and resumed with `run --resume`; every output must be the uninterrupted
run's: each data file's whole HDF5 tree (every group, link, dataset and attribute, bit for bit) and
its bytes, each image's bytes (the pixels compared for the message), each figure's bytes, each
movie's decoded frames.

The kills are deterministic: VIBROBOX_TEST_KILL (app/run/pipeline.cpp) makes the run kill itself
right after its checkpoint K ("checkpoint:K"), or at the first look between chunks of work once the
cells have made C ball-ball collisions together ("collisions:C": between two checkpoints, so that
the resume also cuts off what was recorded after the last one). test_resume.py kills on progress
lines and at random moments, where the kill lands wherever the machine got to.

Run by CTest with Debian's /usr/bin/python3; VIBROBOX names the binary.
"""
import concurrent.futures
import os
import re
import signal
import subprocess
import sys
import tempfile
import unittest

import h5py
import numpy as np

VIBROBOX = os.environ["VIBROBOX"]
ENV = dict(os.environ)
if "ASAN_OPTIONS" in ENV:  # as test_resume.py: LeakSanitizer's tracer crashes now and then at exit
    ENV["ASAN_OPTIONS"] += ":detect_leaks=0"
ENV.pop("VIBROBOX_TEST_KILL", None)

# Nothing in a data file is documented to differ between a resumed run and the uninterrupted one:
# the README ("Checkpoints and --resume") promises the same bytes (the file is written anew at the
# end, without the checkpoints, and holds no wall-clock time or resume note). So no attribute is
# skipped; a name added here must say why it may differ.
ATTRIBUTES_THAT_MAY_DIFFER = {}

# The base scene: 200 balls, a fixed warm-up, 8000 collisions, snapshots every 80, a checkpoint
# every 2000 collisions (so checkpoint 1 after the warm-up, 2-4 in the run, 5 at its end).
BASE = {
    "name": "rt",
    "gas.N": 200,
    "gas.seed": 3,
    "run.warmup": 2000,
    "run.collisions": 8000,
    "run.snapshot_every": 80,
    "checkpoint.every": 2000,
}

IMAGES = """
[[image]]
name = "shot"
phases = ["apogee"]
times = [500.0]
size = [96, 64]
[[image]]
name = "end"
phases = ["perigee"]
after = "run"
size = [96, 64]
"""

# 100 frames over 300 time units, about half the run: the movie is made across checkpoints 2 and 3.
MOVIE = """
[[movie]]
name = "mv"
duration = 10.0
fps = 10
time_per_second = 30.0
size = [96, 64]
preset = "ultrafast"
"""

STROBOSCOPIC_MOVIE = """
[[movie]]
name = "strobe"
frames = "stroboscopic"
phase = 0.25
duration = 6.0
fps = 10
size = [96, 64]
preset = "ultrafast"
"""

# g-jitter: a tone and a random band of 8 tones (its seed the gas's), on the base's saw-tooth.
JITTER = """
[[gravity.jitter]]
amplitude = 0.02
frequency = 0.31
[[gravity.jitter]]
rms = 0.01
band = [0.1, 1.0]
tones = 8
"""

TWO_CELLS = """
[[cell]]
gas.N = 200
[[cell]]
gas.N = 120
size = [20, 20, 40]
drive.law = "biparabolic"
run.collisions = 5000
"""

PLOTS = """
[[plot]]
figure = "profiles"
format = "png"
dpi = 40
[[plot]]
figure = "fig4a"
format = "svg"
"""

ROUGH = {"gas.beta": 0.5, "gas.beta_wall": 0.3}
MID_RUN = [("run", 0.6)]  # between two checkpoints: frames recorded after the last to cut off
AT_AND_BETWEEN = [("checkpoint", 3), ("run", 0.6)]


class Row:
    def __init__(self, name, changes=None, extra="", kills=MID_RUN):
        self.name, self.changes, self.extra = name, changes or {}, extra
        self.kills = [k if len(k) == 3 else (*k, None) for k in kills]

    def scene(self):
        keys = dict(BASE)
        keys.update(self.changes)
        tables = {}
        for key, value in keys.items():
            if value is None:
                continue
            table, _, leaf = key.rpartition(".")
            tables.setdefault(table, []).append((leaf, value))
        lines = []
        for table, entries in tables.items():
            if table:
                lines.append("[%s]" % table)
            lines += ["%s = %s" % (leaf, toml(value)) for leaf, value in entries]
        return "\n".join(lines) + "\n" + self.extra


def toml(value):
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return '"%s"' % value
    if isinstance(value, list):
        return "[" + ", ".join(toml(v) for v in value) + "]"
    return repr(value)


# Each row: the property it checks in its name, the keys changed from the base, the kills.
# A kill is ("checkpoint", K), ("run", f): at the warm-ups' collisions and a fraction f of the
# run's (all cells together, from the uninterrupted run's files), or ("warmup", f): at a fraction f
# of the first cell's warm-up, before any checkpoint (the run leaves no data file and resumes from
# the start); a third element says what else the kill must leave ("movie segments": it fell while
# the movie was made).
TABLE = [
    Row("smooth_sawtooth_collision_sampling_trajectory", kills=AT_AND_BETWEEN),
    Row("smooth_trajectory_off", {"data.trajectory": False}),
    Row("smooth_statistics_off_trajectory_only", {"data.stats": False}),
    Row("rough_trajectory", ROUGH, kills=AT_AND_BETWEEN),
    Row("rough_trajectory_off", dict(ROUGH, **{"data.trajectory": False})),
    Row("phase_statistics", {"stats.phase_bins": 4}),
    Row("rough_phase_statistics_cell_frame", dict(ROUGH, **{"stats.phase_bins": 3, "stats.frame": "cell"})),
    Row("images_at_phases_times_and_after_the_run", extra=IMAGES),
    Row("rough_images_trajectory_kept", dict(ROUGH, **{"data.trajectory": True}), extra=IMAGES),
    Row("rough_images_coloured_by_spin_captured_before_the_kill", ROUGH,
        extra=IMAGES.replace("size = [96, 64]", 'size = [96, 64]\ncolor = "spin"'), kills=[("run", 0.6), ("run", 0.9)]),
    Row("images_coloured_by_speed_captured_before_the_kill",
        extra=IMAGES.replace("size = [96, 64]", 'size = [96, 64]\ncolor = "speed"'), kills=[("run", 0.6), ("run", 0.9)]),
    Row("movie_killed_while_made", extra=MOVIE,
        kills=[("checkpoint", 2, "movie segments"), ("run", 0.15, "movie segments"), ("run", 0.8)]),
    Row("stroboscopic_movie_rough", ROUGH, extra=STROBOSCOPIC_MOVIE, kills=[("run", 0.05), ("run", 0.6)]),
    Row("figures_drawn_at_the_end", extra=PLOTS),
    Row("several_cells_killed_in_each", {"run.collisions": None}, extra=TWO_CELLS + IMAGES,
        kills=[("checkpoint", 2), ("run", 0.3), ("run", 0.8)]),
    Row("automatic_warmup_killed_in_it_and_after_it", {"run.warmup": "auto"},
        kills=[("warmup", 0.5), ("checkpoint", 1), ("run", 0.5)]),
    Row("automatic_warmup_capped", {"run.warmup": "auto", "run.warmup_cap": 5}, kills=[("run", 0.5)]),
    Row("fixed_warmup_killed_in_it", kills=[("warmup", 0.5)]),
    Row("until_converged_stops_where_it_did",
        {"gas.e": 1.0, "drive.law": "static", "run.warmup": None, "run.collisions": 100000, "run.snapshot_every": None,
         "run.until_converged": 1.5, "data.trajectory": False},
        kills=[("run", 0.4), ("run", 0.8)]),
    Row("time_sampling_on_run_time",
        {"run.collisions": None, "run.snapshot_every": None, "run.time": 500.0, "run.sampling": "time",
         "run.snapshot_dt": 1.2345, "stats.phase_bins": 2}),
    Row("run_time_stop_with_collision_sampling", {"run.collisions": None, "run.time": 500.0}),
    Row("wall_law_static_inelastic_walls", {"drive.law": "static", "gas.e_wall": 0.9}),
    Row("wall_law_sawtooth_asymmetric", {"drive.asymmetry": 0.25, "gas.e_wall": 0.8}),
    Row("wall_law_biparabolic_resting_guard", {"drive.law": "biparabolic", "gas.e_wall": 0.7}),
    Row("wall_law_sine", {"drive.law": "sine"}),
    Row("wall_law_thermal", {"drive.law": "thermal"}),
    Row("wall_law_thermal_rough_spin_reemitted", dict(ROUGH, **{"drive.law": "thermal", "gas.beta_wall": None})),
    Row("gravity_fixed_floor_balls_at_rest", {"drive.law": "static", "gas.e_wall": 0.8, "gravity.g": -0.5}),
    Row("gravity_sine_floor_given_by_gamma", {"drive.law": "sine", "gravity.gamma": 4.0}, kills=AT_AND_BETWEEN),
    Row("gravity_jitter_tone_and_band_on_a_sawtooth", {"gravity.g": -0.05}, extra=JITTER, kills=AT_AND_BETWEEN),
]


def vibrobox(args, kill=None):
    env = dict(ENV)
    if kill:
        env["VIBROBOX_TEST_KILL"] = kill
    return subprocess.run([VIBROBOX, *args], capture_output=True, text=True, env=env)


def value_key(v):
    """A value (dataset or attribute) as comparable, NaN-safe bytes with its type and shape."""
    if isinstance(v, (str, bytes)):
        return (type(v).__name__, v)
    a = np.asarray(v)
    if a.dtype.kind == "O":
        return ("O", a.shape, tuple(value_key(x) for x in a.ravel()))
    return (a.dtype.str, a.shape, a.tobytes())


def tree(path):
    """Every link, group, dataset and attribute of a file: path -> what it is and holds. Hard links
    to one object (position's step and time, shared by velocity and the observables) name the
    first path that reaches it."""
    out, first = {}, {}
    with h5py.File(path, "r") as f:
        def attrs(obj):
            return {n: value_key(obj.attrs[n]) for n in sorted(obj.attrs)
                    if n not in ATTRIBUTES_THAT_MAY_DIFFER.get(obj.name, ())}

        def walk(group):
            out[group.name] = ("group", attrs(group))
            for name in group:
                link = group.get(name, getlink=True)
                path = (group.name.rstrip("/") + "/" + name)
                if not isinstance(link, h5py.HardLink):
                    out[path] = (type(link).__name__, getattr(link, "path", None), getattr(link, "filename", None))
                    continue
                obj = group[name]
                address = h5py.h5o.get_info(obj.id).addr
                if address in first:
                    out[path] = ("hard link to", first[address])
                    continue
                first[address] = path
                if isinstance(obj, h5py.Group):
                    walk(obj)
                else:
                    out[path] = ("dataset", obj.shape, obj.dtype.str, obj.chunks, obj.compression,
                                 value_key(obj[()]), attrs(obj))
        walk(f)
    return out


def frames(path):
    """A movie's frames, decoded to raw RGB: (count, bytes)."""
    probe = subprocess.run(["ffprobe", "-v", "error", "-select_streams", "v:0", "-show_entries",
                            "stream=width,height", "-of", "csv=p=0", path],
                           capture_output=True, text=True, check=True)
    w, h = map(int, probe.stdout.strip().split(","))
    raw = subprocess.run(["ffmpeg", "-v", "error", "-i", path, "-f", "rawvideo", "-pix_fmt", "rgb24", "-"],
                         capture_output=True, check=True).stdout
    return len(raw) // (w * h * 3), raw


def pixels(path):
    from PIL import Image
    with Image.open(path) as im:
        return im.size, im.mode, im.tobytes()


def run_row(row, tmp):
    """Runs the row: uninterrupted, then killed at each point and resumed. Returns what the test
    judges: the reference folder and, per kill, (kill, kill spec, the killed run, the partial
    files left, the resumed run, its folder)."""
    folder = os.path.join(tmp, row.name)
    os.makedirs(folder)
    scene = os.path.join(folder, "scene.toml")
    with open(scene, "w") as f:
        f.write(row.scene())
    ref = os.path.join(folder, "reference")
    r = vibrobox(["run", scene, "--out", ref, "--quiet"])
    if r.returncode != 0:
        return {"error": "the uninterrupted run failed: " + r.stderr}
    warmup, run = 0, 0
    files = sorted(n for n in os.listdir(ref) if n.endswith(".h5"))
    for n in files:
        with h5py.File(os.path.join(ref, n), "r") as f:
            warmup += int(f["run"].attrs["warmup_collisions"])
            run += int(f["run"].attrs["collisions"]) - int(f["run"].attrs["warmup_collisions"])
    with h5py.File(os.path.join(ref, files[0]), "r") as f:
        first_warmup = int(f["run"].attrs["warmup_collisions"])
    out = {"ref": ref, "kills": []}
    for kind, at, leaves in row.kills:
        if kind == "checkpoint":
            spec = "checkpoint:%d" % at
        elif kind == "run":
            spec = "collisions:%d" % (warmup + int(at * run))
        else:
            spec = "collisions:%d" % int(at * first_warmup)
        dest = os.path.join(folder, "%s-%s" % (kind, at))
        killed = vibrobox(["run", scene, "--out", dest], kill=spec)
        left = sorted(os.listdir(dest)) if os.path.isdir(dest) else []
        resumed = vibrobox(["run", scene, "--out", dest, "--resume"])
        out["kills"].append(((kind, at, leaves), spec, killed, left, resumed, dest))
    return out


class ResumeTable(unittest.TestCase):
    """One test per row (test_<row>_resumes_bit_identically); the rows run two at a time."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.pool = concurrent.futures.ThreadPoolExecutor(max_workers=max(1, min(2, os.cpu_count() or 1)))
        cls.futures = {row.name: cls.pool.submit(run_row, row, cls.tmp.name) for row in TABLE}

    @classmethod
    def tearDownClass(cls):
        cls.pool.shutdown(wait=True, cancel_futures=True)
        cls.tmp.cleanup()

    def check_row(self, row):
        result = self.futures[row.name].result()
        self.assertNotIn("error", result, result.get("error"))
        ref = result["ref"]
        names = sorted(os.listdir(ref))
        for (kind, at, leaves), spec, killed, left, resumed, dest in result["kills"]:
            with self.subTest(kill=spec):
                self.assertEqual(killed.returncode, -signal.SIGKILL, "%s: not killed: %s" % (spec, killed.stderr[-2000:]))
                self.assertEqual(resumed.returncode, 0, resumed.stderr[-2000:])
                partials = [n for n in left if n.endswith(".partial.h5")]
                if kind == "warmup":
                    # Killed before the first checkpoint: no data file at all; the resume starts over.
                    self.assertIn("warm-up", killed.stderr)
                    self.assertEqual([n for n in left if n.endswith(".h5")], [], left)
                    self.assertIn("running from the start", resumed.stderr)
                else:
                    self.assertTrue(partials, "%s left no partial file: %s" % (spec, left))
                    m = re.search(r"resuming from checkpoint (\d+) ", resumed.stderr)
                    self.assertIsNotNone(m, resumed.stderr[-2000:])
                    if kind == "checkpoint":
                        self.assertEqual(int(m.group(1)), at)
                    # The kill fell inside the run: something was left to do after the checkpoint.
                    self.assertNotIn("the run had completed", resumed.stderr)
                if leaves == "movie segments":
                    self.assertTrue([n for n in left if ".partial-" in n and n.endswith(".mp4")],
                                    "%s: not killed while the movie was made: %s" % (spec, left))
                self.assertEqual(sorted(os.listdir(dest)), names)
                for name in names:
                    self.assert_same(os.path.join(ref, name), os.path.join(dest, name), spec)

    def assert_same(self, a, b, spec):
        name = os.path.basename(a)
        what = "%s after a kill at %s" % (name, spec)
        if name.endswith(".h5"):
            ta, tb = tree(a), tree(b)
            self.assertEqual(sorted(ta), sorted(tb), what + ": other paths")
            differ = [k for k in ta if ta[k] != tb[k]]
            if differ:
                detail = []
                for k in differ[:8]:
                    if ta[k][0] in ("group", "dataset") and ta[k][-1] != tb[k][-1]:
                        detail.append(k + " attributes " + ", ".join(
                            n for n in set(ta[k][-1]) | set(tb[k][-1]) if ta[k][-1].get(n) != tb[k][-1].get(n)))
                    else:
                        detail.append(k)
                self.fail(what + ": differs from the uninterrupted run's at " + "; ".join(detail))
            with open(a, "rb") as fa, open(b, "rb") as fb:
                self.assertTrue(fa.read() == fb.read(), what + ": the same tree, other bytes")
        elif name.endswith(".mp4"):
            # The frames (the bytes depend on where the segments were closed: scenes/README.md).
            na, fa = frames(a)
            nb, fb = frames(b)
            self.assertEqual(na, nb, what + ": another number of frames")
            self.assertTrue(na > 0)
            if fa != fb:
                size = len(fa) // na
                first = next(k for k in range(na) if fa[k * size:(k + 1) * size] != fb[k * size:(k + 1) * size])
                self.fail(what + ": frame %d of %d differs" % (first, na))
        else:
            with open(a, "rb") as fa, open(b, "rb") as fb:
                same = fa.read() == fb.read()
            if not same and name.endswith(".png"):
                self.assertEqual(pixels(a), pixels(b), what + ": other pixels")
            self.assertTrue(same, what + ": other bytes")


def make_test(row):
    def test(self):
        self.check_row(row)
    test.__doc__ = "%s: killed at %s and resumed, every output bit-identical" % (row.name, row.kills)
    return test


for _row in TABLE:
    setattr(ResumeTable, "test_%s_resumes_bit_identically" % _row.name, make_test(_row))


if __name__ == "__main__":
    unittest.main()
