"""`vibrobox sweep --backend slurm`: the scripts it writes and its errors (no Slurm needed), then a
real one-node Slurm (tests/slurm/cluster.py: munged, slurmctld, slurmd in a temporary folder,
stopped whatever the outcome) running a small sweep through sbatch: every data file bit-identical
to the local backend's, manifest and index complete, the cache (a second submission submits
nothing), a failing case shown by --status and alone resubmitted, and a task stopped by SIGTERM
(as at a time limit) whose case the next submission resumes from its checkpoint.

Run by CTest with Debian's /usr/bin/python3; VIBROBOX names the binary, SOURCE the source tree.
"""
import filecmp
import json
import os
import re
import subprocess
import sys
import tempfile
import time
import unittest

VIBROBOX = os.environ["VIBROBOX"]
SOURCE = os.environ["SOURCE"]
SMALL = os.path.join(SOURCE, "tests/data/sweep/small.toml")
ONE_FAILS = os.path.join(SOURCE, "tests/data/sweep/slurm-one-fails.toml")
LONG = os.path.join(SOURCE, "tests/data/sweep/slurm-long.toml")
CASES = ["BP_N100_e0.8", "BP_N200_e0.8", "ST_N100_e0.8", "ST_N200_e0.8"]
sys.path.insert(0, os.path.join(SOURCE, "tests/slurm"))
from cluster import SlurmCluster  # noqa: E402


def vibrobox(*args, env=None):
    return subprocess.run([VIBROBOX, *args], capture_output=True, text=True, env=env, timeout=300)


class WithoutSlurm(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.out = os.path.join(self.tmp.name, "study")

    def tearDown(self):
        self.tmp.cleanup()

    def path_with(self, script=None):
        """A PATH of one folder, holding a fake sbatch if a script is given."""
        bin_dir = os.path.join(self.tmp.name, "bin")
        os.makedirs(bin_dir, exist_ok=True)
        if script:
            with open(os.path.join(bin_dir, "sbatch"), "w") as f:
                f.write("#!/bin/sh\n" + script)
            os.chmod(os.path.join(bin_dir, "sbatch"), 0o755)
        return dict(os.environ, PATH=bin_dir)

    def test_emit_script(self):
        job = os.path.join(self.tmp.name, "job.sh")
        r = vibrobox("sweep", SMALL, "--out", self.out, "--emit-script", job, "--cases-per-task", "3",
                     "--partition", "short", "--time", "00:10:00", "--mem", "2G")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("sbatch --parsable", r.stdout)  # how to submit it
        with open(job) as f:
            text = f.read()
        self.assertTrue(text.startswith("#!/bin/bash\n"))
        self.assertIn("#SBATCH --array=0-1\n", text)  # 4 cases, 3 per task: 2 tasks
        for line in ["#SBATCH --partition=short", "#SBATCH --time=00:10:00", "#SBATCH --mem=2G"]:
            self.assertIn(line + "\n", text)
        self.assertIn("--cases-per-task 3", text)
        self.assertIn('--task "$SLURM_ARRAY_TASK_ID"', text)
        self.assertIn("'%s'" % os.path.realpath(VIBROBOX), text)  # the binary by its absolute path
        m = re.search(r"--run-cases '([^']+)'", text)
        with open(m.group(1)) as f:
            self.assertEqual(sorted(f.read().split()), CASES)
        with open(job + ".assemble") as f:
            self.assertIn("--assemble", f.read())
        for c in CASES:  # prepared for the nodes
            self.assertTrue(os.path.exists(os.path.join(self.out, "cases", c, "scene.toml")))
        # Without --partition etc., no such lines.
        r = vibrobox("sweep", SMALL, "--out", self.out, "--emit-script", job)
        with open(job) as f:
            text = f.read()
        self.assertIn("#SBATCH --array=0-3\n", text)
        self.assertNotIn("--partition", text)
        self.assertNotIn("--mem", text)

    def test_no_sbatch_on_path(self):
        r = vibrobox("sweep", SMALL, "--out", self.out, "--backend", "slurm", env=self.path_with())
        self.assertEqual(r.returncode, 1)
        self.assertIn("sbatch is not on PATH", r.stderr)
        self.assertFalse(os.path.exists(self.out))  # nothing written

    def test_rejected_submission_shows_slurms_message(self):
        env = self.path_with('echo "sbatch: error: Batch job submission failed: Invalid partition name specified" >&2\n'
                             "exit 1\n")
        r = vibrobox("sweep", SMALL, "--out", self.out, "--backend", "slurm", "--partition", "nope", env=env)
        self.assertEqual(r.returncode, 1)
        self.assertIn("sbatch refused the job array", r.stderr)
        self.assertIn("Invalid partition name specified", r.stderr)
        # Nothing recorded as submitted: every case still pending.
        r = vibrobox("sweep", SMALL, "--out", self.out, "--status", env=env)
        self.assertIn("4 cases: 0 done, 0 running, 0 queued, 0 failed, 4 pending", r.stdout)

    def test_unwritable_output_folder(self):
        env = self.path_with("echo 1\n")
        blocker = os.path.join(self.tmp.name, "file")
        open(blocker, "w").close()
        for out in ["/proc/vibrobox-study", os.path.join(blocker, "study")]:
            r = vibrobox("sweep", SMALL, "--out", out, "--backend", "slurm", env=env)
            self.assertEqual(r.returncode, 1, out)
            self.assertIn("the output folder " + out, r.stderr)

    def test_slurm_options_need_the_slurm_backend(self):
        r = vibrobox("sweep", SMALL, "--out", self.out, "--partition", "short")
        self.assertEqual(r.returncode, 1)
        self.assertIn("--partition is for --backend slurm", r.stderr)


class RealSlurm(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.cluster = SlurmCluster()
        cls.cluster.start()  # stopped by tearDownClass, or at exit if a test crashes
        cls.tmp = tempfile.TemporaryDirectory()

    @classmethod
    def tearDownClass(cls):
        cls.cluster.stop()  # cancels what is left first
        cls.tmp.cleanup()

    def run_env(self, *args):
        return vibrobox(*args, env=self.cluster.env)

    def wait_for_queue(self, timeout=240):
        """Until squeue is empty: the array and the assembling job have ended."""
        end = time.time() + timeout
        while time.time() < end:
            q = subprocess.run(["squeue", "-h"], capture_output=True, text=True, env=self.cluster.env)
            if q.returncode == 0 and not q.stdout.strip():
                return
            time.sleep(0.5)
        self.fail("jobs still queued after %ds: %s" % (timeout, q.stdout))

    def submit(self, sweep, out):
        r = self.run_env("sweep", sweep, "--out", out, "--backend", "slurm", "--cases-per-task", "2")
        self.assertEqual(r.returncode, 0, r.stderr)
        return r.stdout

    def local_then_submit(self, sweep, name):
        """The sweep run locally (the reference), then submitted: both folders and sbatch's answer."""
        local = os.path.join(self.tmp.name, name + "-local")
        r = vibrobox("sweep", sweep, "--out", local, "--quiet")
        self.assertEqual(r.returncode, 0, r.stderr)
        out = os.path.join(self.tmp.name, name)
        return local, out, self.submit(sweep, out)

    def test_sweep_through_sbatch_is_the_local_sweep(self):
        local, out, stdout = self.local_then_submit(SMALL, "slurm")
        self.assertRegex(stdout, r"submitted job array \d+: 4 cases in 2 tasks")
        self.assertRegex(stdout, r"submitted assembling job \d+")
        self.wait_for_queue()
        # Every data file bit-identical to the local backend's; the same case folders.
        for c in CASES:
            a, b = (os.path.join(d, "cases", c, c + ".h5") for d in (local, out))
            self.assertTrue(filecmp.cmp(a, b, shallow=False), c)
            self.assertEqual(sorted(os.listdir(os.path.join(out, "cases", c))),
                             sorted(os.listdir(os.path.join(local, "cases", c))))
        # The manifest and the contact sheet are complete, and the same as the local ones.
        with open(os.path.join(out, "manifest.json")) as f:
            manifest = json.load(f)
        with open(os.path.join(local, "manifest.json")) as f:
            self.assertEqual(manifest, json.load(f))
        self.assertEqual(sorted(c["name"] for c in manifest["cases"]), CASES)
        self.assertTrue(all(c["state"] == "done" for c in manifest["cases"]))
        self.assertTrue(filecmp.cmp(os.path.join(out, "index.html"), os.path.join(local, "index.html"), shallow=False))
        for f in ["summary-T.png", "summary-N.png", "summary-T.pdf", "summary-N.pdf"]:
            self.assertTrue(os.path.exists(os.path.join(out, f)), f)
        r = self.run_env("sweep", SMALL, "--out", out, "--status")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("4 cases: 4 done, 0 running, 0 queued, 0 failed, 0 pending", r.stdout)
        # Again: nothing pending, no job.
        stdout = self.submit(SMALL, out)
        self.assertIn("nothing pending", stdout)
        self.assertNotIn("submitted job", stdout)
        with open(os.path.join(out, "slurm", "jobs")) as f:
            self.assertEqual(len(f.read().splitlines()), 1)

    def test_a_failed_case_is_shown_and_alone_resubmitted(self):
        out = os.path.join(self.tmp.name, "fails")
        self.assertRegex(self.submit(ONE_FAILS, out), r"4 cases in 2 tasks")
        self.wait_for_queue()
        r = self.run_env("sweep", ONE_FAILS, "--out", out, "--status")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertRegex(r.stdout, r"late\s+failed \(exit code \d+\)")
        self.assertIn("4 cases: 3 done, 0 running, 0 queued, 1 failed, 0 pending", r.stdout)
        with open(os.path.join(out, "manifest.json")) as f:
            states = {c["name"]: c["state"] for c in json.load(f)["cases"]}
        self.assertEqual(states, {"seed1": "done", "seed2": "done", "seed3": "done", "late": "failed"})
        # The next submission takes the failed case only; it waits in a closed partition, and
        # while it is queued a further submission takes nothing.
        self.partition("DOWN")
        try:
            self.assertRegex(self.submit(ONE_FAILS, out), r"1 cases in 1 tasks \(3 done already\)")
            with open(os.path.join(out, "slurm", "submit-2.cases")) as f:
                self.assertEqual(f.read().split(), ["late"])
            r = self.run_env("sweep", ONE_FAILS, "--out", out, "--status")
            self.assertRegex(r.stdout, r"late\s+queued")
            self.assertIn("4 cases: 3 done, 0 running, 1 queued, 0 failed, 0 pending", r.stdout)
            self.assertIn("nothing pending: 3 done, 1 queued or running", self.submit(ONE_FAILS, out))
        finally:
            self.partition("UP")
        self.wait_for_queue()
        r = self.run_env("sweep", ONE_FAILS, "--out", out, "--status")
        self.assertIn("4 cases: 3 done, 0 running, 0 queued, 1 failed, 0 pending", r.stdout)

    def test_a_task_stopped_by_sigterm_resumes_its_case(self):
        local, out, stdout = self.local_then_submit(LONG, "long")
        array = re.search(r"submitted job array (\d+)", stdout).group(1)
        # Once the case has checkpointed (its partial file is there), SIGTERM to the whole task.
        partial = os.path.join(out, "cases", "long", "long.partial.h5")
        end = time.time() + 120
        while not os.path.exists(partial) and time.time() < end:
            time.sleep(0.1)
        self.assertTrue(os.path.exists(partial), "the case never checkpointed")
        time.sleep(0.5)
        r = subprocess.run(["scancel", "--signal=TERM", "--full", array], capture_output=True, text=True,
                           env=self.cluster.env)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.wait_for_queue()
        with open(os.path.join(out, "cases", "long", "case.log")) as f:
            self.assertIn("interrupted during the run; checkpoint", f.read())
        self.assertTrue(os.path.exists(partial))
        r = self.run_env("sweep", LONG, "--out", out, "--status")
        self.assertRegex(r.stdout, r"long\s+failed \(exit code 143 \(stopped by SIGTERM")
        # Submitted again, the case resumes from its checkpoint: the local backend's bytes.
        self.assertRegex(self.submit(LONG, out), r"1 cases in 1 tasks")
        self.wait_for_queue()
        with open(os.path.join(out, "cases", "long", "case.log")) as f:
            self.assertIn("resuming from checkpoint", f.read())
        self.assertTrue(filecmp.cmp(os.path.join(local, "cases", "long", "long.h5"),
                                    os.path.join(out, "cases", "long", "long.h5"), shallow=False))
        self.assertFalse(os.path.exists(partial))

    def partition(self, state):
        r = subprocess.run(["scontrol", "update", "PartitionName=test", "State=" + state], capture_output=True,
                           text=True, env=self.cluster.env)
        self.assertEqual(r.returncode, 0, r.stderr)

if __name__ == "__main__":
    unittest.main()
