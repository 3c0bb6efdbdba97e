"""The data file: written by `vibrobox run`, read without our code by h5py and MDAnalysis.

Run by CTest with Debian's /usr/bin/python3; VIBROBOX names the binary.
"""
import os
import re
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
warmup = 0
"""


TWO_CELLS = """
name = "two"
[gas]
N = 200
seed = 4
[run]
collisions = 2000
snapshot_every = 100
warmup = 0
[data]
trajectory = false
[[cell]]
size = [20, 20, 60]
[[cell]]
size = [20, 20, 30]
[cell.drive]
law = "biparabolic"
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
            self.assertEqual(f["h5md/creator"].attrs["name"], "vibrobox")  # str: variable-length UTF-8
            self.assertIn("name", f["h5md/author"].attrs)

    def test_every_time_series_is_chunked_by_whole_records_of_a_sensible_size(self):
        """A chunk holds whole records along the time axis: 1024 of a scalar series (the
        observables), as many of an array record as make 4096 values (at least one), so that a
        reader of one frame reads a few KiB, and no chunk grows with the run's length."""
        import numpy as np
        seen = {"scalar": 0, "array": 0}
        with h5py.File(self.path, "r") as f:
            def visit(name, obj):
                if not isinstance(obj, h5py.Dataset) or not obj.maxshape or obj.maxshape[0] is not None:
                    return
                chunk, record = obj.chunks, obj.shape[1:]
                self.assertEqual(chunk[1:], record, name)  # whole records
                size = int(np.prod(record, dtype=np.int64))
                if not record:
                    seen["scalar"] += 1
                    self.assertEqual(chunk[0], 1024, name)
                else:
                    seen["array"] += 1
                    self.assertEqual(chunk[0], max(1, 4096 // size), name)
            f.visititems(visit)
        self.assertGreater(seen["scalar"], 3)
        self.assertGreater(seen["array"], 1)

    def test_parameters_hold_the_resolved_scene(self):
        with h5py.File(self.path, "r") as f:
            p = f["parameters"].attrs
            self.assertIn("law = 'biparabolic'", p["scene"])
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
                self.assertEqual(g["overflow"].shape, (5, len(g["z"]), 2))  # below, above the range
                # The bi-parabola's default range: +-9 V_e in bins of 0.1 V_e.
                self.assertAlmostEqual(g["v"][-1], 9.0 - 0.05)
                self.assertEqual(len(g["v"]), 180)
                dv = g["v"][1] - g["v"][0]
                # The density of all the balls at each position: it integrates to 1 less the
                # fraction beyond the range.
                count = g["count"][4].sum(axis=1)
                out = g["overflow"][4].sum(axis=1)
                sums = g["value"][4].sum(axis=1) * dv
                seen = count + out > 0
                np.testing.assert_allclose(sums[seen], (count / (count + out))[seen], rtol=1e-12)
            self.assertEqual(s.attrs["sampling"], "collisions")
            self.assertEqual(s.attrs["frame"], "lab")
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

    def test_stats_recomputed_from_the_trajectory(self):
        # /stats is what the stored snapshots say: every profile of the whole run and the pdf
        # counts, recomputed here from positions, velocities and wall offsets alone.
        with h5py.File(self.path, "r") as f:
            r = f["particles/all/position/value"][()]
            v = f["particles/all/velocity/value"][()]
            s = f["observables/wall_offset/value"][()]
            st = f["stats"]
            lz = f["particles/all/box/edges/value"][0][2]
            bins = st["z"].shape[0]
            self.assertEqual(st.attrs["samples"], r.shape[0])
            self.assertEqual(st.attrs["frame"], "lab")
            width = (lz - 1.0) / bins
            k = np.clip(np.floor((r[:, :, 2] - s[:, None] - 0.5) / width).astype(int), 0, bins - 1)
            vz, m = v[:, :, 2], r.shape[0]
            plus, minus = vz > 0, vz < 0

            def per_bin(weights):
                return np.bincount(k.ravel(), weights=weights.ravel(), minlength=bins)

            n, n_plus, n_minus = per_bin(np.ones_like(vz)), per_bin(plus * 1.0), per_bin(minus * 1.0)
            p_plus, p_minus = per_bin(plus * vz * vz), per_bin(minus * vz * vz)
            expect = {"n": n / m, "N_plus": n_plus / m, "N_minus": n_minus / m,
                      "F_plus": per_bin(plus * vz) / m, "F_minus": per_bin(minus * vz) / m,
                      "P_plus": p_plus / m, "P_minus": p_minus / m, "flux": per_bin(vz) / m,
                      "Tx": per_bin(v[:, :, 0] ** 2) / n, "Tz": (p_plus + p_minus) / n}
            with np.errstate(invalid="ignore", divide="ignore"):
                expect["T_plus"], expect["T_minus"] = p_plus / n_plus, p_minus / n_minus
            for name, value in expect.items():
                stored = st[name][4]
                both = np.isfinite(value)
                self.assertTrue((np.isfinite(stored) == both).all(), name)
                np.testing.assert_allclose(stored[both], value[both], rtol=1e-12, atol=1e-12, err_msg=name)
            # The pdf counts of vz at each position: the snapshots' vz in that bin, histogrammed.
            pdf = st["pdf_vz"]
            centres, vs = pdf["z"][()], pdf["v"][()]
            dv = vs[1] - vs[0]
            edges = np.append(vs - dv / 2, vs[-1] + dv / 2)
            for p, z in enumerate(centres):
                kz = int(np.clip(np.floor((z - 0.5) / width), 0, bins - 1))
                counts, _ = np.histogram(vz[k == kz], bins=edges)
                np.testing.assert_array_equal(pdf["count"][4][p], counts, err_msg="z = %g" % z)

    def test_stats_command_prints_the_files_numbers(self):
        # `vibrobox stats`: N+, N-, T+, T- next to each wall and at the centre, per window and
        # for the whole run, as /stats holds them (to the 3 decimals printed).
        out = subprocess.run([VIBROBOX, "stats", self.path], capture_output=True, text=True, check=True).stdout
        rows = re.findall(r"(lower wall|centre|upper wall)\s+z =\s*([\d.]+)\s+N\+\s+(\S+)\s+N-\s+(\S+)"
                          r"\s+T\+\s+(\S+)\s+T-\s+(\S+)", out)
        self.assertEqual(len(rows), 15, out)  # 3 places x (4 windows + whole run)
        with h5py.File(self.path, "r") as f:
            st = f["stats"]
            bins = st["z"].shape[0]
            column = {"lower wall": 0, "centre": bins // 2, "upper wall": bins - 1}
            self.assertIn("%d snapshots" % st.attrs["samples"], out)
            for i, (place, z, *values) in enumerate(rows):
                row, c = i // 3, column[place]
                self.assertAlmostEqual(float(z), st["z"][c], delta=0.05)
                for name, text in zip(("N_plus", "N_minus", "T_plus", "T_minus"), values):
                    stored = st[name][row][c]
                    if np.isnan(stored):
                        self.assertEqual(text, "-")
                    else:
                        self.assertAlmostEqual(float(text), stored, delta=5e-4, msg=(place, row, name))

    def test_each_cell_bins_its_own_height(self):
        # Two cells, 60 and 30 high: each data file's /stats has the bins and pdf positions of
        # its own cell (before, the second got 59 bins of 0.49 and positions clamped at 29.25).
        with tempfile.TemporaryDirectory() as tmp:
            scene = os.path.join(tmp, "two.toml")
            with open(scene, "w") as f:
                f.write(TWO_CELLS)
            subprocess.run([VIBROBOX, "run", scene, "--out", tmp, "--quiet"], check=True)
            with h5py.File(os.path.join(tmp, "two-cell1.h5"), "r") as a, \
                    h5py.File(os.path.join(tmp, "two-cell2.h5"), "r") as b:
                for f, lz in [(a, 60.0), (b, 30.0)]:
                    z = f["stats/z"][:]
                    self.assertEqual(len(z), lz - 1)
                    np.testing.assert_allclose(np.diff(z), 1.0)
                    self.assertAlmostEqual(z[0], 1.0)
                    self.assertAlmostEqual(z[-1], lz - 1)
                    self.assertEqual(f["stats/n"].shape, (5, lz - 1))
                    # The paper's positions as fractions of this cell's height (bin centres).
                    np.testing.assert_allclose(f["stats/pdf_vz/z"][[0, -1]], [round(lz / 30), round(0.9 * lz)])
                    self.assertAlmostEqual(f["parameters"].attrs["stats.bins"], lz - 1)
                # Each cell's speed range from its own drive: saw-tooth +-7, bi-parabola +-9 V_e.
                self.assertAlmostEqual(a["stats/pdf_vz/v"][-1], 7.0 - 0.05)
                self.assertAlmostEqual(b["stats/pdf_vz/v"][-1], 9.0 - 0.05)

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


class RoughSpheres(unittest.TestCase):
    def test_a_rough_gas_stores_its_spins_and_a_smooth_one_nothing_new(self):
        with tempfile.TemporaryDirectory() as tmp:
            smooth = run(tmp)
            with h5py.File(smooth, "r") as f:
                self.assertNotIn("angular_velocity", f["particles/all"])
                self.assertNotIn("orientation", f["particles/all"])
                self.assertNotIn("gas.beta", f["parameters"].attrs)
                self.assertNotIn("beta", f["parameters"].attrs["scene"])
                self.assertNotIn("T_rot", f["stats"])
                self.assertNotIn("model", f["run"].attrs)
                self.assertNotIn("pdf_wx", f["stats"])
            rough = os.path.join(tmp, "rough")
            os.makedirs(rough)
            path = run(rough, "--set", "gas.beta=0.5", "--set", "gas.beta_wall=0.2")
            with h5py.File(path, "r") as f:
                a = f["parameters"].attrs
                self.assertIn("rough hard spheres", f["run"].attrs["model"])
                self.assertGreater(f["run"].attrs["rotational_energy"], 0.0)
                self.assertLess(f["run"].attrs["rotational_energy"], f["run"].attrs["kinetic_energy"])
                self.assertEqual(a["gas.beta"], 0.5)
                self.assertEqual(a["gas.beta_wall"], 0.2)
                self.assertEqual(a["gas.beta_side"], -1.0)
                self.assertAlmostEqual(a["gas.inertia_q"], 0.4)
                v = f["particles/all/velocity/value"][()]
                w = f["particles/all/angular_velocity/value"][()]
                q = f["particles/all/orientation/value"][()]
                self.assertEqual(w.shape, v.shape)
                self.assertEqual(q.shape, v.shape[:2] + (4,))
                np.testing.assert_allclose(np.linalg.norm(q, axis=2), 1.0, atol=1e-12)  # unit quaternions
                self.assertTrue(np.all(np.isfinite(w)))
                # Linked to the positions' clock, as the velocities are.
                self.assertTrue(np.array_equal(f["particles/all/angular_velocity/time"][()],
                                               f["particles/all/position/time"][()]))
                # Spins change between snapshots, and turn the balls.
                self.assertGreater(np.abs(w[-1] - w[0]).max(), 0.1)
                self.assertGreater(np.abs(q[-1] - q[0]).max(), 0.1)
                # The rotational statistics beside the translational ones: T_rot the mean of the
                # axes, T_tr that of Tx, Ty, Tz, R their ratio, and omega_x's pdfs.
                st = f["stats"]
                for name in ("Trot_x", "Trot_y", "Trot_z", "T_rot", "T_rot_plus", "T_rot_minus",
                             "T_tr", "R", "T_rot_pair", "R_err"):
                    self.assertEqual(st[name].shape[1], st["n"].shape[1] - name.endswith("_pair"), name)
                t_rot = (st["Trot_x"][()] + st["Trot_y"][()] + st["Trot_z"][()]) / 3
                np.testing.assert_allclose(st["T_rot"][()], t_rot, rtol=1e-12)
                np.testing.assert_allclose(st["T_tr"][()], (st["Tx"][()] + st["Ty"][()] + st["Tz"][()]) / 3, rtol=1e-12)
                np.testing.assert_allclose(st["R"][()], st["T_rot"][()] / st["T_tr"][()], rtol=1e-12)
                self.assertGreater(np.nanmax(st["T_rot"][()]), 0.0)
                wx = st["pdf_wx"]
                self.assertEqual(wx["value"].shape[:2], st["pdf_vx"]["value"].shape[:2])
                # Over the velocities' span at equal temperature, in bins as wide as theirs.
                dv, dw = st["pdf_vx"]["v"][1] - st["pdf_vx"]["v"][0], wx["v"][1] - wx["v"][0]
                inertia = 0.4 / 4
                self.assertAlmostEqual(wx["v"][-1] + dw / 2, (st["pdf_vx"]["v"][-1] + dv / 2) / inertia ** 0.5)
                self.assertLess(abs(dw / dv - 1), 0.01)
                total = wx["count"][()].sum(axis=2) + wx["overflow"][()].sum(axis=2)
                np.testing.assert_allclose(wx["value"][()].sum(axis=2) * dw,
                                           wx["count"][()].sum(axis=2) / total, rtol=1e-12)
                # `vibrobox stats`: a line of the rotational numbers under each place's, naming its
                # place and window, as /stats holds them (to the 3 decimals printed).
                summary = subprocess.run([VIBROBOX, "stats", path], check=True, capture_output=True, text=True).stdout
                lines = re.findall(r"T_rot\s+(\S+)\s+T_rot\+\s+(\S+)\s+T_rot-\s+(\S+)\s+T_tr\s+(\S+)\s+R\s+(\S+)"
                                   r"\s+\((lower wall|centre|upper wall), (window \d|whole run)\)", summary)
                self.assertEqual(len(lines), 15, summary)  # 3 places x (4 windows + whole run)
                bins = st["z"].shape[0]
                column = {"lower wall": 0, "centre": bins // 2, "upper wall": bins - 1}
                for i, (*values, place, window) in enumerate(lines):
                    row = i // 3
                    self.assertEqual(place, ("lower wall", "centre", "upper wall")[i % 3])
                    self.assertEqual(window, "whole run" if row == 4 else "window %d" % (row + 1))
                    for name, text in zip(("T_rot", "T_rot_plus", "T_rot_minus", "T_tr", "R"), values):
                        stored = st[name][row][column[place]]
                        if np.isnan(stored):
                            self.assertEqual(text, "-")
                        else:
                            self.assertAlmostEqual(float(text), stored, delta=5e-4, msg=(place, window, name))
                axes = re.findall(r"Trot_x\s+(\S+)\s+Trot_y\s+(\S+)\s+Trot_z\s+(\S+)\s+\((lower wall|centre|upper wall), "
                                  r"whole run\)", summary)
                self.assertEqual(len(axes), 3, summary)
                for *values, place in axes:
                    for name, text in zip(("Trot_x", "Trot_y", "Trot_z"), values):
                        self.assertAlmostEqual(float(text), st[name][4][column[place]], delta=5e-4, msg=(place, name))

    def test_a_ball_caught_in_a_rough_corner_stops_the_run_naming_beta_side(self):
        with tempfile.TemporaryDirectory() as tmp:
            scene = os.path.join(tmp, "s.toml")
            with open(scene, "w") as f:
                f.write("[gas]\nN = 2\ne = 0.8\nseed = 1\nbeta_wall = 1.0\nbeta_side = 1.0\n"
                        "[drive]\nlaw = \"sawtooth\"\n[run]\ncollisions = 22000\nwarmup = 0\n")
            r = subprocess.run([VIBROBOX, "run", scene, "--out", tmp, "--quiet"], capture_output=True, text=True)
            self.assertEqual(r.returncode, 1, r.stderr)
            self.assertIn("caught in a corner", r.stderr)
            self.assertIn("gas.beta_side = 1", r.stderr)
            self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)

    def test_rough_keys_are_checked(self):
        with tempfile.TemporaryDirectory() as tmp:
            scene = os.path.join(tmp, "s.toml")
            for body, message in [("[gas]\ninertia_q = 0.5\n", "applies to rough gases only"),
                                  ("[gas]\nbeta = 1.5\n", "beta = 1.5"),
                                  ("[gas]\nbeta = 0.5\nbeta_wall = 0.3\n[drive]\nlaw = \"thermal\"\n",
                                   "re-emit the spin at their temperature"),
                                  ("[gas]\nbeta = 0.5\ninertia_q = 0\n", "inertia_q"),
                                  ("[[plot]]\nfigure = \"rotation\"\n", "draws the spins of a rough gas"),
                                  ("[[plot]]\nfigure = \"pdf_wx\"\n", "draws the spins of a rough gas"),
                                  ("[[image]]\ncolor = \"spin\"\n", "colours balls by their spin"),
                                  ("[[image]]\nmarking = false\n", "applies to rough gases only"),
                                  ("[gas]\nbeta = 0.5\n[[image]]\nmarking = 1\n", "marking")]:
                with open(scene, "w") as f:
                    f.write(body)
                r = subprocess.run([VIBROBOX, "check", scene], capture_output=True, text=True)
                self.assertEqual(r.returncode, 2, body)
                self.assertIn(message, r.stderr, body)
            with open(scene, "w") as f:
                f.write("[gas]\nbeta = 0.5\ninertia_q = 0.6\n[drive]\nlaw = \"thermal\"\n")
            r = subprocess.run([VIBROBOX, "check", scene], capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stderr)


if __name__ == "__main__":
    unittest.main()
