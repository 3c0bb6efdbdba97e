"""The data file: written by `vibrobox run`, read without our code by h5py and MDAnalysis.

Run by CTest with Debian's /usr/bin/python3; VIBROBOX names the binary.
"""
import os
import subprocess
import tempfile
import unittest
import warnings

import h5py
import numpy as np

VIBROBOX = os.environ["VIBROBOX"]
SCENE = """
name = "tiny"
[gas]
N = 300
e = 0.9
seed = 3
[drive]
law = "biparabolic"
[run]
collisions = 3000
snapshot_every = 100
"""


def run(workdir, *args):
    scene = os.path.join(workdir, "tiny.toml")
    with open(scene, "w") as f:
        f.write(SCENE)
    out = os.path.join(workdir, "out")
    subprocess.run([VIBROBOX, "run", scene, "--out", out, "--quiet", *args], check=True)
    return os.path.join(out, "tiny.h5")


class H5mdLayout(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.path = run(cls.tmp.name)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_h5md_header(self):
        with h5py.File(self.path, "r") as f:
            self.assertEqual(list(f["h5md"].attrs["version"]), [1, 1])
            self.assertEqual(f["h5md/creator"].attrs["name"], b"vibrobox")
            self.assertIn("name", f["h5md/author"].attrs)

    def test_parameters_hold_the_resolved_scene(self):
        with h5py.File(self.path, "r") as f:
            p = f["parameters"].attrs
            self.assertIn(b"law = 'biparabolic'", p["scene"])
            self.assertEqual(p["gas.N"], 300)
            self.assertAlmostEqual(p["gas.e"], 0.9)
            self.assertAlmostEqual(p["V_e"], 1.0)

    def test_trajectory_shapes_and_links(self):
        with h5py.File(self.path, "r") as f:
            pos = f["particles/all/position"]
            vel = f["particles/all/velocity"]
            frames = 3000 // 100
            self.assertEqual(pos["value"].shape, (frames, 300, 3))
            self.assertEqual(vel["value"].shape, (frames, 300, 3))
            self.assertEqual(list(pos["step"][:]), list(range(100, 3001, 100)))
            self.assertTrue(np.all(np.diff(pos["time"][:]) > 0))
            # step and time are hard links: the same objects everywhere.
            for g in ["particles/all/velocity", "particles/all/box/edges",
                      "observables/wall_offset", "observables/drive_phase",
                      "observables/collisions", "observables/wall_events"]:
                self.assertEqual(f[g + "/step"].id, pos["step"].id, g)
                self.assertEqual(f[g + "/time"].id, pos["time"].id, g)
            box = f["particles/all/box"]
            self.assertEqual(box.attrs["dimension"], 3)
            self.assertEqual([b.strip(b"\0") for b in box.attrs["boundary"]], [b"none"] * 3)
            self.assertTrue(np.all(box["edges/value"][:] == [20.0, 20.0, 60.0]))

    def test_observables_one_value_per_frame_and_consistent(self):
        with h5py.File(self.path, "r") as f:
            n = f["particles/all/position/value"].shape[0]
            for name in ["wall_offset", "drive_phase", "collisions", "wall_events"]:
                self.assertEqual(f["observables/" + name + "/value"].shape, (n,), name)
            self.assertEqual(list(f["observables/collisions/value"][:]),
                             list(f["particles/all/position/step"][:]))
            # Every ball inside the cell where the wall offset puts it; no overlap.
            s = f["observables/wall_offset/value"][:]
            z = f["particles/all/position/value"][:, :, 2]
            self.assertTrue(np.all(z >= s[:, None] + 0.5 - 1e-9))
            self.assertTrue(np.all(z <= s[:, None] + 59.5 + 1e-9))
            phase = f["observables/drive_phase/value"][:]
            self.assertTrue(np.all((phase >= 0) & (phase < 1)))
            r = f["particles/all/position/value"][-1]
            d2 = ((r[:, None, :] - r[None, :, :]) ** 2).sum(-1) + np.eye(len(r)) * 10
            self.assertGreaterEqual(np.sqrt(d2.min()), 1 - 1e-9)

    def test_stats_layout(self):
        names = ["n", "N_plus", "N_minus", "F_plus", "F_minus", "P_plus", "P_minus", "T_plus",
                 "T_minus", "Vz_mean", "Tx", "Ty", "Tz"]
        with h5py.File(self.path, "r") as f:
            s = f["stats"]
            self.assertEqual(s["z"].shape, (59,))
            self.assertEqual(s["z_pair"].shape, (58,))
            for name in names:
                self.assertEqual(s[name].shape, (5, 59), name)
                self.assertEqual(s[name + "_err"].shape, (5, 59), name)
                self.assertEqual(s[name + "_pair"].shape, (5, 58), name)
            for pdf in ["pdf_vz", "pdf_vx", "pdf_vy"]:
                g = s[pdf]
                self.assertEqual(g["value"].shape, (5, len(g["z"]), len(g["v"])))
                self.assertEqual(g["count"].shape, g["value"].shape)
                dv = g["v"][1] - g["v"][0]
                sums = g["value"][4].sum(axis=1) * dv
                np.testing.assert_allclose(sums[g["count"][4].sum(axis=1) > 0], 1.0, rtol=1e-12)
            self.assertEqual(s.attrs["sampling"], b"collisions")
            self.assertEqual(s.attrs["frame"], b"lab")
            self.assertEqual(s.attrs["samples"], 30)
            self.assertAlmostEqual(s.attrs["V_e"], 1.0)
            self.assertIn("convergence", s.attrs)
            # The steady verdict and what it asked for (a run of 30 snapshots: not steady).
            self.assertEqual(s.attrs["steady"], 0)
            for name in ["effective_samples", "collisions_per_ball", "steady_checks_held",
                         "steady_threshold", "steady_min_effective_samples",
                         "steady_min_collisions_per_ball", "steady_checks", "convergence_from"]:
                self.assertIn(name, s.attrs)
            # The whole-run density adds up to N.
            self.assertAlmostEqual(s["n"][4].sum(), 300.0, places=9)
            # Nothing but per-frame elements under /observables.
            self.assertEqual(sorted(f["observables"].keys()),
                             ["collisions", "drive_phase", "wall_events", "wall_offset"])

    def test_mdanalysis_reads_it(self):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            import MDAnalysis as mda
            u = mda.Universe.empty(300, trajectory=True).load_new(
                self.path, format="H5MD", convert_units=False)
        self.assertEqual(u.trajectory.n_frames, 30)
        with h5py.File(self.path, "r") as f:
            last = f["particles/all/position/value"][-1]
            wall = f["observables/wall_offset/value"][:]
        u.trajectory[-1]
        np.testing.assert_allclose(u.atoms.positions, last, rtol=1e-6)
        np.testing.assert_allclose(u.trajectory.ts.data["wall_offset"], wall[-1])

    def test_same_seed_same_file_content_other_seed_differs(self):
        with tempfile.TemporaryDirectory() as a, tempfile.TemporaryDirectory() as b, \
                tempfile.TemporaryDirectory() as c:
            pa, pb = run(a), run(b)
            pc = run(c, "--set", "gas.seed=4")
            with h5py.File(pa) as fa, h5py.File(pb) as fb, h5py.File(pc) as fc:
                for d in ["particles/all/position/value", "particles/all/velocity/value",
                          "observables/wall_offset/value"]:
                    self.assertTrue(np.array_equal(fa[d][:], fb[d][:]), d)
                self.assertFalse(np.array_equal(fa["particles/all/position/value"][:],
                                                fc["particles/all/position/value"][:]))


if __name__ == "__main__":
    unittest.main()
