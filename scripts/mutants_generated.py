"""Generated mutants (scripts/mutants.sh --generated): a random sample of every mutant of a few
standard kinds over sim/, io/ and app/products (scripts/mutant_sites.py), compiled into one build
as mutant schemata (scripts/mutant_schemata.py) and each judged by the tests that reach it.

  1. The sites are found on libclang's syntax tree (cached by a hash of the sources).
  2. K are drawn with the seed; those that do not compile are replaced by the next ones drawn.
  3. One build. Each gtest test, and each method of each Python test (as CTest runs its file),
     runs once with VB_MUTANT_TRACE set: which mutants it reaches, and how long it takes.
  4. Each mutant runs the gtest tests that reach it (fastest first, stopping at the first
     failure), then the Python methods that reach it, one run per file (those of its folder
     first, then the fastest). A failure, a crash or a run past three times the tests' own
     time kills it; one that no test reaches survives.
Prints `killed K of M` (M: the sample less the mutants tests/mutants/equivalent.toml lists as
equivalent) and each survivor as a diff; writes the result as JSON beside the build.
"""
import concurrent.futures
import difflib
import fcntl
import hashlib
import json
import os
import random
import re
import signal
import subprocess
import sys
import time
import tomllib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mutant_schemata  # noqa: E402
import mutant_sites  # noqa: E402

FOLDERS = ["sim", "io", "app/products"]
# CTest tests not used to judge: what they check, other tests check faster.
NOT_JUDGED = {
    "soak.scenes": "300 random scenes (100 s) checked for no crash, no hang and no NaN, which every test sees",
    "python.slurm": "python.sweep's sweep again, through a Slurm it starts (50 s)",
    "python.docs": "the README's commands; fails in the scratch tree (its sources include the schemata header)",
    "python.layers": "the include graph; fails in the scratch tree (its sources include the schemata header)",
    "python.mutants_generated": "this machinery's own test: runs no vibrobox",
}
# Prints a unittest script's test ids (Class.method), the script's module code run but not its main.
LIST_METHODS = """
import runpy, sys, unittest
path = sys.argv[1]
sys.argv = [path]
g = runpy.run_path(path, run_name="vb_list")
for name, obj in sorted(g.items()):
    if isinstance(obj, type) and issubclass(obj, unittest.TestCase) and obj.__module__ == "vb_list":
        for method in unittest.defaultTestLoader.getTestCaseNames(obj):
            print(name + "." + method)
"""
ENC = "latin-1"  # libclang's offsets count bytes: a one-byte-per-character reading keeps them
ERROR = re.compile(r"^(/[^:\s]+):(\d+):\d+: error:", re.M)


def read(path):
    with open(path, encoding=ENC) as f:
        return f.read()


def write(path, text):
    with open(path, "w", encoding=ENC) as f:
        f.write(text)


def cmake(scratch, build_dir, log):
    if not os.path.exists(os.path.join(build_dir, "compile_commands.json")):
        subprocess.run(["cmake", "-S", scratch, "-B", build_dir, "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
                        "-DPython3_EXECUTABLE=/usr/bin/python3", "-DCMAKE_EXPORT_COMPILE_COMMANDS=ON"],
                       check=True, stdout=log, stderr=log)


def ninja(build_dir, log):
    """The build's output, and whether it built."""
    r = subprocess.run(["ninja", "-C", build_dir, "-k", "0", "-j", str(os.cpu_count() or 2)],
                       capture_output=True, text=True, encoding=ENC)
    log.write(r.stdout.encode(ENC) + r.stderr.encode(ENC))
    return r.stdout + r.stderr, r.returncode == 0


def all_mutants(scratch, build_dir):
    with open(mutant_sites.__file__, "rb") as f:  # the walker's own version too
        walker = hashlib.sha256(f.read()).hexdigest()[:8]
    key = mutant_sites.tree_hash(scratch, FOLDERS) + "-" + walker
    cache = os.path.join(build_dir, f"mutants-generated-{key}.json")
    if os.path.exists(cache):
        with open(cache) as f:
            return json.load(f)
    print("mutants: finding the sites on the syntax tree (a minute or two, once per source tree)", file=sys.stderr)
    found = mutant_sites.generate(scratch, build_dir, FOLDERS)
    with open(cache, "w") as f:
        json.dump(found, f)
    return found


def equivalents(root, mutants):
    """The names of the mutants the list of equivalent ones names (same file, kind and change, and
    the same line text, wherever the line has moved to)."""
    path = os.path.join(root, "tests/mutants/equivalent.toml")
    if not os.path.exists(path):
        return {}
    with open(path, "rb") as f:
        listed = tomllib.load(f).get("equivalent", [])
    lines = {}
    out = {}
    for m in mutants:
        if m["file"] not in lines:
            lines[m["file"]] = read(os.path.join(root, m["file"])).split("\n")
        text = lines[m["file"]][m["line"] - 1].strip()
        change = m["name"].split(":", 3)[3]
        for e in listed:
            if e["file"] == m["file"] and e["change"] == change and e["line"].strip() == text:
                out[m["name"]] = e["why"]
    return out


class Schemata:
    """The sampled mutants written into the tree, rebuilt until every one compiles."""

    def __init__(self, scratch, build_dir, log):
        self.scratch, self.build_dir, self.log = scratch, build_dir, log
        self.header = os.path.join(build_dir, "vb_mutant.h")
        self.originals = {}

    def apply(self, sample):
        files = {}
        for i, m in enumerate(sample):
            m["id"] = i
            files.setdefault(m["file"], []).append(m)
        self.restore()
        for rel, ms in files.items():
            path = os.path.join(self.scratch, rel)
            self.originals[rel] = read(path)
            write(path, mutant_schemata.File(self.originals[rel], ms).rewritten(self.header))

    def restore(self):
        for rel, text in self.originals.items():
            write(os.path.join(self.scratch, rel), text)
        self.originals = {}

    def build(self, order, k):
        """The first k of order that compile together, drawing further ones for those that do not."""
        mutant_schemata.write_header(self.header)
        chosen, pool, dropped = list(order[:k]), iter(order[k:]), []
        for attempt in range(12):
            self.apply(chosen)
            out, ok = ninja(self.build_dir, self.log)
            if ok:
                return chosen, dropped
            bad = set()
            for path, line in ERROR.findall(out):
                bad |= mutant_schemata.blame(path, int(line))
            if not bad:
                self.restore()
                errors = [l for l in out.split("\n") if "error" in l][:8]
                sys.exit("mutants: the schemata build failed where no mutant is to blame (the log: " +
                         os.path.join(self.build_dir, "mutants-generated.log") + "):\n" + "\n".join(errors))
            dropped += [m for m in chosen if m["id"] in bad]
            chosen = [m for m in chosen if m["id"] not in bad]
            chosen += [m for _, m in zip(range(k - len(chosen)), pool)]
            print(f"mutants: {len(bad)} do not compile as schemata (drawn again)", file=sys.stderr)
        self.restore()
        sys.exit("mutants: the schemata build did not settle")


class Outcome:
    """A test run's result: true when it passed; `why` says how it failed ("" when it passed)."""

    def __init__(self, why=""):
        self.why = why

    def __bool__(self):
        return not self.why


def run(cmd, cwd, env, timeout, log):
    """Passes (a true Outcome), or fails, crashes or runs past its time (the Outcome says which:
    a kill by time is told apart, since a loaded machine can cause one)."""
    p = subprocess.Popen(cmd, cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         start_new_session=True)
    try:
        out, _ = p.communicate(timeout=timeout)
        log.write(out[-4000:])
        if p.returncode == 0:
            return Outcome()
        return Outcome("failed" if p.returncode > 0 else f"signal {-p.returncode}")
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        p.communicate()
        return Outcome(f"past {timeout:.0f} s")


class Judge:
    """The tests, what each reaches, and the verdict on each mutant."""

    def __init__(self, build_dir, log, jobs):
        self.build_dir, self.log, self.jobs = build_dir, log, jobs
        self.binary = os.path.join(build_dir, "tests/vibrobox_tests")
        self.gtests = self.list_gtests()
        self.python = self.list_python()
        self.reach, self.seconds = {}, {}

    def list_gtests(self):
        out = subprocess.run([self.binary, "--gtest_list_tests"], capture_output=True, text=True, check=True).stdout
        names, suite = [], None
        for line in out.split("\n"):
            if not line.strip() or line.startswith("Running main"):
                continue
            if not line.startswith(" "):
                suite = line.split("#")[0].strip()
            else:
                names.append(suite + line.split("#")[0].strip())
        return names

    def list_python(self):
        """The ctest names of the tests that are not the gtest binary's (the Python tests, the
        soak), by the folder of tests/ their script lies in."""
        show = subprocess.run(["ctest", "--show-only=json-v1"], cwd=self.build_dir, capture_output=True,
                              text=True, check=True).stdout
        out = {}
        for t in json.loads(show)["tests"]:
            command = t.get("command", [])
            if any(c.endswith("vibrobox_tests") for c in command) or t["name"] in NOT_JUDGED:
                continue
            script = next((c for c in command if c.endswith(".py")), "")
            folder = os.path.dirname(script).split("/tests/", 1)[-1] if "/tests/" in script else ""
            out.setdefault(folder, []).append(t["name"])
        return out

    def list_units(self):
        """Each Python test's methods (unittest ids), each a unit of its own: traced alone, so that a
        mutant is judged by the methods that reach it, not by the whole file. {ctest name: (command,
        cwd, env, [ids])}; a test whose methods cannot be listed stays one unit (ids empty)."""
        show = subprocess.run(["ctest", "--show-only=json-v1"], cwd=self.build_dir, capture_output=True,
                              text=True, check=True).stdout
        wanted = {t for ts in self.python.values() for t in ts}
        out = {}
        for t in json.loads(show)["tests"]:
            if t["name"] not in wanted:
                continue
            props = {q["name"]: q["value"] for q in t.get("properties", [])}
            env = dict(os.environ, **dict(e.split("=", 1) for e in props.get("ENVIRONMENT", [])))
            cwd = props.get("WORKING_DIRECTORY", self.build_dir)
            command = t["command"]
            script = next((c for c in command if c.endswith(".py")), None)
            ids = []
            if script:
                r = subprocess.run([command[0], "-c", LIST_METHODS, script], cwd=cwd, env=env, capture_output=True,
                                   text=True)
                ids = r.stdout.split() if r.returncode == 0 else []
            out[t["name"]] = (command, cwd, env, ids)
        return out

    def command(self, test):
        if test.startswith("py:"):  # py:<ctest name>:<Class.method>[,<Class.method>...]
            name, ids = test[3:].split(":", 1)
            command = self.units[name][0]
            return command + ["-f"] + ids.split(",")
        if test.startswith("ctest:"):
            return ["ctest", "-R", "^" + re.escape(test[6:]) + "$", "--output-on-failure"]
        return [self.binary, "--gtest_filter=" + test, "--gtest_brief=1"]

    def trace(self, tests, trace_dir, key):
        """Each test run once, traced; kept in trace_dir/<key>.json (key: the sources and the
        sample), so that the same sample judged again skips this."""
        os.makedirs(trace_dir, exist_ok=True)
        cache = os.path.join(trace_dir, key + ".json")
        if os.path.exists(cache):
            with open(cache) as f:
                saved = json.load(f)
            self.reach = {t: set(ids) for t, ids in saved["reach"].items()}
            self.seconds = saved["seconds"]
            print("mutants: the trace of this sample from " + cache, file=sys.stderr)
            return

        def one(test):
            path = os.path.join(trace_dir, re.sub(r"[^\w.-]", "_", test) + ".trace")
            if os.path.exists(path):
                os.remove(path)
            cwd, env = self.where(test)
            env = dict(env, VB_MUTANT_TRACE=path)
            env.pop("VB_MUTANT", None)
            t0 = time.time()
            ok = run(self.command(test), cwd, env, 3600, self.log)
            seconds = time.time() - t0
            ids = {int(x) for x in open(path).read().split()} if os.path.exists(path) else set()
            return test, ok, seconds, ids

        with concurrent.futures.ThreadPoolExecutor(self.jobs) as pool:
            for test, ok, seconds, ids in pool.map(one, tests):
                if not ok:
                    print(f"mutants: {test} fails unmutated: left out of the judging", file=sys.stderr)
                    continue
                self.reach[test], self.seconds[test] = ids, seconds
        with open(cache, "w") as f:
            json.dump({"reach": {t: sorted(v) for t, v in self.reach.items()}, "seconds": self.seconds}, f)

    def where(self, test):
        """The folder and environment a test runs in: a Python unit's as CTest gives them."""
        if test.startswith("py:"):
            _, cwd, env, _ = self.units[test[3:].split(":", 1)[0]]
            return cwd, dict(env)
        return self.build_dir, dict(os.environ)

    def traced(self):
        """The units to trace: each gtest test, each method of each Python test (the whole
        test where its methods could not be listed), each other CTest test."""
        self.units = self.list_units()
        out = list(self.gtests)
        for ts in self.python.values():
            for t in ts:
                ids = self.units.get(t, (None, None, None, []))[3]
                out += [f"py:{t}:{i}" for i in ids] if ids else ["ctest:" + t]
        return out

    def verdict(self, m):
        """("killed", by) or ("survived", why)."""
        env = dict(os.environ, VB_MUTANT=str(m["id"]))
        env.pop("VB_MUTANT_TRACE", None)
        gtests = sorted((t for t in self.gtests if m["id"] in self.reach.get(t, ())), key=lambda t: self.seconds[t])
        if gtests:
            limit = 3 * sum(self.seconds[t] for t in gtests) + 30
            cmd = [self.binary, "--gtest_filter=" + ":".join(gtests), "--gtest_fail_fast", "--gtest_brief=1"]
            outcome = run(cmd, self.build_dir, env, limit, self.log)
            if not outcome:
                return "killed", f"gtest ({len(gtests)} reach it; {outcome.why})"
        # The other tests that reach it, each test's reaching methods in one run: those of the
        # mutant's folder first, then the fastest.
        folder = os.path.dirname(m["file"])
        groups, gtest_names = {}, set(self.gtests)
        for unit, ids in self.reach.items():
            if m["id"] in ids and unit not in gtest_names:
                name = unit.split(":")[1]
                groups.setdefault(name, []).append(unit)
        methods = sum(len(v) for v in groups.values())
        order = sorted(groups, key=lambda t: (t not in self.python.get(folder, []),
                                              sum(self.seconds[u] for u in groups[t])))
        for t in order:
            units = groups[t]
            limit = 3 * sum(self.seconds[u] for u in units) + 30
            test = units[0] if units[0].startswith("ctest:") else \
                f"py:{t}:" + ",".join(u.split(":", 2)[2] for u in units)
            cwd, run_env = self.where(test)
            run_env.update(VB_MUTANT=str(m["id"]))
            run_env.pop("VB_MUTANT_TRACE", None)
            outcome = run(self.command(test), cwd, run_env, limit, self.log)
            if not outcome:
                return "killed", f"ctest:{t} ({len(units)} of its methods reach it; {outcome.why})"
        if not gtests and not groups:
            return "survived", "no test reaches it"
        return "survived", f"{len(gtests)} gtest and {methods} Python test methods ({len(groups)} tests) reach it"


class QuickJudge(Judge):
    """CI's rotation: no tracing first. Each mutant runs the whole gtest binary (stopping at the
    first failure) with the trace on, then, if it survives, the CTest tests of its folder; a hang
    is a kill past a fixed bound (the suite's own slowest test takes a tenth of it)."""

    GTEST_LIMIT, CTEST_LIMIT = 600, 400

    def verdict(self, m):
        trace = os.path.join(self.build_dir, f"mutants-quick-{m['id']}.trace")
        if os.path.exists(trace):
            os.remove(trace)
        env = dict(os.environ, VB_MUTANT=str(m["id"]), VB_MUTANT_TRACE=trace)
        if not run([self.binary, "--gtest_fail_fast", "--gtest_brief=1"], self.build_dir, env, self.GTEST_LIMIT,
                   self.log):
            return "killed", "gtest"
        reached = os.path.exists(trace) and str(m["id"]) in open(trace).read().split()
        tests = self.python.get(os.path.dirname(m["file"]), [])
        for t in tests:
            if not run(self.command("ctest:" + t), self.build_dir, env, self.CTEST_LIMIT, self.log):
                return "killed", "ctest:" + t
        return "survived", ("no gtest reaches it" if not reached else "the gtest binary passes") + \
            f"; {len(tests)} tests of its folder pass"


def diff(scratch, m, original):
    after = mutant_schemata.plain(original, m)
    lines = difflib.unified_diff(original.split("\n"), after.split("\n"), "a/" + m["file"], "b/" + m["file"],
                                 n=1, lineterm="")
    return "\n".join(lines)


def main(argv, sync):
    import argparse
    p = argparse.ArgumentParser(prog="mutants.sh --generated", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--sample", type=int, default=200, help="how many mutants to draw (default 200)")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--scratch", default=os.environ.get("VIBROBOX_MUTANTS_GEN_DIR", "/tmp/vibrobox-mutants-gen"))
    p.add_argument("--in-place", action="store_true", help="mutate this tree and its build/ (a throwaway clone)")
    p.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    p.add_argument("--count", action="store_true", help="print how many mutants there are, by kind, and stop")
    p.add_argument("--quick", action="store_true",
                   help="CI's rotation: no tracing; the whole gtest binary, then the tests of the mutant's folder; "
                        "survivors are reported, not fatal (the score is a sample's, docs/mutants.md)")
    a = p.parse_args(argv)
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    scratch = root if a.in_place else a.scratch
    os.makedirs(scratch, exist_ok=True)
    lock = open(os.path.join(scratch, ".mutants.lock"), "w")
    try:  # two runs on one tree would mutate and build each other's files
        fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        sys.exit(f"mutants: another mutation run is using {scratch}: wait for it, or give --scratch")
    if not a.in_place:
        sync(scratch)
    build_dir = os.path.join(scratch, "build")
    os.makedirs(build_dir, exist_ok=True)
    t0 = time.time()
    with open(os.path.join(build_dir, "mutants-generated.log"), "wb") as log:
        cmake(scratch, build_dir, log)
        everything = all_mutants(scratch, build_dir)
        if a.count:
            kinds = {}
            for m in everything:
                kinds[m["kind"]] = kinds.get(m["kind"], 0) + 1
            print(f"{len(everything)} mutants: " + ", ".join(f"{k} {n}" for k, n in sorted(kinds.items())))
            return 0
        order = sorted(everything, key=lambda m: m["name"])
        if a.quick:  # CI's rotation: a header's mutant would rebuild every file that includes it
            order = [m for m in order if m["file"].endswith(".cpp")]
        random.Random(a.seed).shuffle(order)
        schemata = Schemata(scratch, build_dir, log)
        try:
            sample, dropped = schemata.build(order, a.sample)
            originals = dict(schemata.originals)
            return judge(a, root, scratch, build_dir, sample, dropped, len(everything), originals, log, t0)
        finally:
            schemata.restore()
            if a.in_place:
                ninja(build_dir, log)  # build/ back to the unmutated tree


def judge(a, root, scratch, build_dir, sample, dropped, population, originals, log, t0):
    judge = (QuickJudge if a.quick else Judge)(build_dir, log, a.jobs)
    print(f"mutants: {len(sample)} drawn of {population} (seed {a.seed}; {len(dropped)} that do not compile "
          f"as schemata drawn again)", file=sys.stderr, flush=True)
    if not a.quick:
        units = judge.traced()
        print(f"mutants: tracing {len(judge.gtests)} gtest tests and {len(units) - len(judge.gtests)} methods of "
              f"{sum(len(v) for v in judge.python.values())} other CTest tests (which reach which mutant)",
              file=sys.stderr, flush=True)
        key = mutant_sites.tree_hash(scratch, FOLDERS) + "-" + \
            hashlib.sha256("\n".join(["units: methods"] + [m["name"] for m in sample]).encode()).hexdigest()[:12]
        judge.trace(units, os.path.join(build_dir, "mutants-trace"), key)
    equivalent = equivalents(root, sample)
    results = []
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        futures = {pool.submit(judge.verdict, m): m for m in sample}
        verdicts = {}
        for k, done in enumerate(concurrent.futures.as_completed(futures), 1):
            m = futures[done]
            verdict, why = done.result()
            tag = "equivalent" if m["name"] in equivalent and verdict == "survived" else verdict
            verdicts[m["name"]] = (tag, why)
            print(f"[{k}/{len(sample)}] {m['name']:60} {tag}: {equivalent.get(m['name'], why)}", flush=True)
    for m in sample:
        tag, why = verdicts[m["name"]]
        results.append({"name": m["name"], "verdict": tag, "why": why})
    killed = sum(r["verdict"] == "killed" for r in results)
    counted = sum(r["verdict"] != "equivalent" for r in results)
    survivors = [m for m, r in zip(sample, results) if r["verdict"] == "survived"]
    for m in survivors:
        print(diff(scratch, m, originals[m["file"]]))
    minutes = (time.time() - t0) / 60
    print(f"killed {killed} of {counted} ({100 * killed / max(1, counted):.1f}%; "
          f"{len(sample) - counted} equivalent left out; seed {a.seed}; {minutes:.0f} min)")
    with open(os.path.join(build_dir, "mutants-generated-result.json"), "w") as f:
        json.dump({"seed": a.seed, "sample": len(sample), "population": population, "killed": killed,
                   "counted": counted, "minutes": minutes, "results": results}, f, indent=1)
    if a.quick:  # CI's rotation reports; the score is measured on a sample of 200 (docs/mutants.md)
        return 0
    return 1 if survivors else 0
