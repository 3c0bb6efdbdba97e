"""A real one-node Slurm for the tests: munged, slurmctld and slurmd of Debian's slurm-wlm and
munge packages, configured for this host (its CPU count and memory), the controller and the node
on free loopback ports, key, state, spool and logs in a temporary folder. Started by start(),
stopped by stop() whatever happened in between (also as a context manager, and at exit).

By hand: `python3 tests/slurm/cluster.py` starts it, prints `export SLURM_CONF=...` and waits;
Ctrl-C stops it.
"""
import atexit
import getpass
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time

DAEMONS = ["munged", "slurmctld", "slurmd"]


def free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def memory_mb():
    with open("/proc/meminfo") as f:
        for line in f:
            if line.startswith("MemTotal:"):
                return int(line.split()[1]) // 1024
    return 1024


class SlurmCluster:
    def __init__(self):
        self.dir = None
        self.procs = {}
        self.env = dict(os.environ)

    def __enter__(self):
        self.start()
        return self

    def __exit__(self, *exc):
        self.stop()

    # The commands the cluster needs, or a message naming what is missing.
    @staticmethod
    def missing():
        need = ["munged", "slurmctld", "slurmd", "sbatch", "squeue", "sinfo"]
        lost = [n for n in need if not shutil.which(n, path=os.environ.get("PATH", "") + ":/usr/sbin:/sbin")]
        return ("not installed: %s (scripts/setup.sh installs slurm-wlm and munge)" % " ".join(lost)) if lost else None

    def start(self, timeout=60):
        problem = self.missing()
        if problem:
            raise RuntimeError(problem)
        self.dir = tempfile.mkdtemp(prefix="vibrobox-slurm-")
        os.chmod(self.dir, 0o700)  # munged refuses folders others can write
        atexit.register(self.stop)
        try:
            self._start_munge()
            self._write_conf()
            self.env["SLURM_CONF"] = self.conf
            self._spawn("slurmctld", ["slurmctld", "-D", "-i", "-f", self.conf])
            self._spawn("slurmd", ["slurmd", "-D", "-f", self.conf, "-N", self.node])
            self._wait_idle(timeout)
        except BaseException:
            self.stop()
            raise

    def _path(self, *parts):
        return os.path.join(self.dir, *parts)

    def _which(self, name):
        return shutil.which(name, path=os.environ.get("PATH", "") + ":/usr/sbin:/sbin")

    def _spawn(self, name, args):
        log = open(self._path(name + ".out"), "w")
        self.procs[name] = subprocess.Popen([self._which(args[0])] + args[1:], stdout=log,
                                            stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                            env=self.env, start_new_session=True)
        log.close()

    def _start_munge(self):
        # A fresh key, readable by its owner only.
        key = self._path("munge.key")
        with open(key, "wb") as f:
            f.write(os.urandom(1024))
        os.chmod(key, 0o400)
        self.munge_socket = self._path("munge.socket")
        self._spawn("munged", ["munged", "-F", "--force", "--socket=" + self.munge_socket, "--key-file=" + key,
                               "--pid-file=" + self._path("munged.pid"), "--log-file=" + self._path("munged.log"),
                               "--seed-file=" + self._path("munged.seed")])
        for _ in range(100):
            if os.path.exists(self.munge_socket):
                return
            if self.procs["munged"].poll() is not None:
                break
            time.sleep(0.1)
        raise RuntimeError("munged did not start: " + self._log("munged.out") + self._log("munged.log"))

    def _write_conf(self):
        self.node = socket.gethostname().split(".")[0]
        user = getpass.getuser()
        for d in ["state", "spool"]:
            os.makedirs(self._path(d), exist_ok=True)
        self.conf = self._path("slurm.conf")
        lines = [
            "ClusterName=vibrobox-test",
            "SlurmctldHost=%s(127.0.0.1)" % self.node,
            "SlurmctldPort=%d" % free_port(),
            "SlurmdPort=%d" % free_port(),
            "AuthType=auth/munge",
            "CredType=cred/munge",
            "AuthInfo=socket=%s" % self.munge_socket,
            "SlurmUser=%s" % user,
            "SlurmdUser=%s" % user,
            "StateSaveLocation=%s" % self._path("state"),
            "SlurmdSpoolDir=%s" % self._path("spool"),
            "SlurmctldPidFile=%s" % self._path("slurmctld.pid"),
            "SlurmdPidFile=%s" % self._path("slurmd.pid"),
            "SlurmctldLogFile=%s" % self._path("slurmctld.log"),
            "SlurmdLogFile=%s" % self._path("slurmd.log"),
            "SlurmctldDebug=info",
            "SlurmdDebug=info",
            "ProctrackType=proctrack/linuxproc",
            "TaskPlugin=task/none",
            "SelectType=select/cons_tres",
            "SelectTypeParameters=CR_CPU",
            "JobAcctGatherType=jobacct_gather/none",
            "AccountingStorageType=accounting_storage/none",
            "JobCompType=jobcomp/none",
            "MpiDefault=none",
            "SwitchType=switch/none",
            "ReturnToService=2",
            "MailProg=/bin/true",
            "SchedulerType=sched/backfill",
            "MinJobAge=600",
            "NodeName=%s NodeAddr=127.0.0.1 CPUs=%d RealMemory=%d State=UNKNOWN"
            % (self.node, os.cpu_count() or 1, int(memory_mb() * 0.8)),
            "PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP",
        ]
        with open(self.conf, "w") as f:
            f.write("\n".join(lines) + "\n")
        # slurmd reads cgroup.conf beside slurm.conf; none of its plugins are used here.
        with open(self._path("cgroup.conf"), "w") as f:
            f.write("CgroupPlugin=autodetect\nIgnoreSystemd=yes\n")

    def _wait_idle(self, timeout):
        end = time.time() + timeout
        state = ""
        while time.time() < end:
            for name, p in self.procs.items():
                if p.poll() is not None:
                    raise RuntimeError("%s exited (%s): %s" % (name, p.returncode, self._log(name + ".out")
                                                               + self._log(name + ".log")))
            r = subprocess.run(["sinfo", "-h", "-N", "-o", "%t"], capture_output=True, text=True, env=self.env)
            state = (r.stdout + r.stderr).strip()
            if r.returncode == 0 and state in ("idle", "mix", "alloc"):
                return
            time.sleep(0.5)
        raise RuntimeError("the node is not idle after %ds (sinfo: %s): %s" % (timeout, state,
                                                                                self._log("slurmd.log")))

    def _log(self, name, tail=2000):
        try:
            with open(self._path(name), errors="replace") as f:
                return "\n[%s]\n%s" % (name, f.read()[-tail:])
        except OSError:
            return ""

    def _drain(self, timeout=15):
        """Cancels the jobs left and waits (bounded) until none is in the queue."""
        if "slurmctld" not in self.procs or self.procs["slurmctld"].poll() is not None:
            return
        run = lambda *a: subprocess.run(list(a), capture_output=True, text=True, env=self.env, timeout=10)
        try:
            run("scancel", "-u", str(os.getuid()))
            end = time.time() + timeout
            while time.time() < end and run("squeue", "-h").stdout.strip():
                time.sleep(0.3)
        except (OSError, subprocess.SubprocessError):
            pass

    def stop(self):
        self._drain()
        # slurmd, then slurmctld, then munged: TERM, and KILL after a few seconds.
        for name in reversed(DAEMONS):
            p = self.procs.pop(name, None)
            if p is None or p.poll() is not None:
                continue
            try:
                os.killpg(p.pid, signal.SIGTERM)
                p.wait(timeout=10)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait()
            except ProcessLookupError:
                pass
        if self.dir and os.environ.get("VIBROBOX_KEEP_SLURM") is None:
            shutil.rmtree(self.dir, ignore_errors=True)
            self.dir = None


if __name__ == "__main__":
    with SlurmCluster() as c:
        print("export SLURM_CONF=%s" % c.conf, flush=True)
        try:
            signal.pause()
        except KeyboardInterrupt:
            pass
