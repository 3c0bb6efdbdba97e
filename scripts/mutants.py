#!/usr/bin/env python3
"""The mutation run: apply each mutant of tests/mutants/mutants.toml in turn to a scratch copy of
the source tree, build it incrementally, run the tests that should catch it, and count the kills.

  scripts/mutants.sh                 every mutant
  scripts/mutants.sh --only ID,ID    these
  scripts/mutants.sh --rotate K      K mutants chosen by the commit count (CI: a rotating handful)
  scripts/mutants.sh --list          the mutants, one line each
  scripts/mutants.sh --in-place ...  mutate this tree and build/ itself, restoring each file
                                     (CI's throwaway clone: no second full build)
  scripts/mutants.sh --generated --sample K --seed S [--in-place]
                                     a random sample of the generated mutants instead
                                     (scripts/mutants_generated.py; docs/mutants.md)

A mutant is killed when one of its tests fails or hangs past its `timeout` (seconds, in the list;
default --timeout); one that does not build is
reported as stillborn (fix its text). Prints `killed K of M` and the survivors; exits 1 if any
mutant survived or was stillborn.
"""
import argparse
import os
import shutil
import signal
import subprocess
import sys
import time
import tomllib

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def load():
    with open(os.path.join(ROOT, "tests/mutants/mutants.toml"), "rb") as f:
        mutants = tomllib.load(f)["mutant"]
    ids = [m["id"] for m in mutants]
    if len(ids) != len(set(ids)):
        sys.exit("mutants.toml: an id is used twice")
    for m in mutants:
        for key in ("id", "file", "find", "replace", "why", "tests"):
            if key not in m:
                sys.exit(f"mutants.toml: mutant {m.get('id', '?')} has no {key}")
        # Its text must occur once in its file: a text that moved would make a stillborn mutant,
        # found only when the CI rotation comes to it.
        path = os.path.join(ROOT, m["file"])
        count = open(path).read().count(m["find"]) if os.path.isfile(path) else 0
        if count != 1:
            sys.exit(f"mutants.toml: mutant {m['id']}: its find occurs {count} times in {m['file']}, not once")
    return mutants


def sync(scratch):
    """The tracked and untracked (not ignored) files of the tree, copied over the scratch copy."""
    files = subprocess.run(["git", "ls-files", "-co", "--exclude-standard", "-z"], cwd=ROOT, check=True,
                           capture_output=True).stdout.decode().split("\0")
    for rel in filter(None, files):
        src, dst = os.path.join(ROOT, rel), os.path.join(scratch, rel)
        if not os.path.isfile(src):
            continue
        os.makedirs(os.path.dirname(dst), exist_ok=True)
        if not os.path.exists(dst) or open(src, "rb").read() != open(dst, "rb").read():
            shutil.copy2(src, dst)


def build(scratch, log):
    build_dir = os.path.join(scratch, "build")
    if not os.path.exists(os.path.join(build_dir, "build.ninja")):
        subprocess.run(["cmake", "-S", scratch, "-B", build_dir, "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
                        "-DPython3_EXECUTABLE=/usr/bin/python3"], check=True, stdout=log, stderr=log)
    jobs = str(os.cpu_count() or 2)
    return subprocess.run(["cmake", "--build", build_dir, "-j", jobs], stdout=log, stderr=log).returncode == 0


def run_test(scratch, test, timeout, log):
    """True when the test passes (the mutant survives it)."""
    build_dir = os.path.join(scratch, "build")
    kind, _, name = test.partition(":")
    if kind == "gtest":
        cmd = [os.path.join(build_dir, "tests/vibrobox_tests"), "--gtest_filter=" + name, "--gtest_brief=1"]
        cwd = build_dir
        # A filter that selects no test passes, and would count its mutant a survivor of nothing.
        listed = subprocess.run(cmd[:2] + ["--gtest_list_tests"], cwd=cwd, capture_output=True, text=True).stdout
        if not any(line.startswith("  ") for line in listed.splitlines()):
            sys.exit(f"{test}: the filter selects no test of {cmd[0]}")
    elif kind == "ctest":
        cmd = ["ctest", "-R", "^" + name + "$", "--output-on-failure", "--no-tests=error"]
        cwd = build_dir
    else:
        sys.exit(f"unknown test kind in {test}: use gtest:FILTER or ctest:NAME")
    # In a session of its own, so that a hanging test is killed with every process it started.
    p = subprocess.Popen(cmd, cwd=cwd, stdout=log, stderr=log, start_new_session=True)
    try:
        return p.wait(timeout=timeout) == 0
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        p.wait()
        log.write(f"\n== {test}: past {timeout} s: killed by the time limit\n".encode())
        return False


def main():
    if "--generated" in sys.argv[1:]:
        sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
        import mutants_generated
        return mutants_generated.main([x for x in sys.argv[1:] if x != "--generated"], sync)
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--only", help="comma-separated mutant ids")
    p.add_argument("--rotate", type=int, help="run this many mutants, chosen by the commit count")
    p.add_argument("--list", action="store_true")
    p.add_argument("--scratch", default=os.environ.get("VIBROBOX_MUTANTS_DIR", "/tmp/vibrobox-mutants"))
    p.add_argument("--in-place", action="store_true", help="mutate this tree and its build/ (a throwaway clone)")
    p.add_argument("--timeout", type=int, default=600, help="seconds a test may take (a mutant's own timeout may lower it)")
    a = p.parse_args()
    mutants = load()
    if a.list:
        for m in mutants:
            print(f"{m['id']:32} {m['file']:28} {m['why']}")
        return 0
    if a.only:
        wanted = a.only.split(",")
        unknown = set(wanted) - {m["id"] for m in mutants}
        if unknown:
            sys.exit("unknown mutant ids: " + ", ".join(sorted(unknown)))
        mutants = [m for m in mutants if m["id"] in wanted]
    if a.rotate:
        count = int(subprocess.run(["git", "rev-list", "--count", "HEAD"], cwd=ROOT, capture_output=True,
                                   text=True).stdout.strip() or "0")
        start = (count * a.rotate) % len(mutants)
        mutants = [mutants[(start + k) % len(mutants)] for k in range(min(a.rotate, len(mutants)))]
    if a.in_place:
        a.scratch = ROOT
    else:
        os.makedirs(a.scratch, exist_ok=True)
        sync(a.scratch)
    log_path = os.path.join(a.scratch, "build" if a.in_place else "", "mutants.log")
    os.makedirs(os.path.dirname(log_path), exist_ok=True)
    survivors, stillborn, killed = [], [], 0
    with open(log_path, "wb") as log:
        if not build(a.scratch, log):
            sys.exit(f"the unmutated tree does not build: see {log_path}")
        for m in mutants:
            path = os.path.join(a.scratch, m["file"])
            original = open(path, encoding="utf-8").read()
            if original.count(m["find"]) != 1:
                stillborn.append((m, f"its text occurs {original.count(m['find'])} times in {m['file']}"))
                continue
            t0 = time.time()
            log.write(f"\n==== mutant {m['id']}\n".encode())
            log.flush()
            try:
                with open(path, "w", encoding="utf-8") as f:
                    f.write(original.replace(m["find"], m["replace"]))
                if not build(a.scratch, log):
                    stillborn.append((m, "it does not build"))
                    continue
                limit = min(a.timeout, m.get("timeout", a.timeout))
                caught = [t for t in m["tests"] if not run_test(a.scratch, t, limit, log)]
            finally:
                with open(path, "w", encoding="utf-8") as f:
                    f.write(original)
            verdict = "killed by " + caught[0] if caught else "SURVIVED"
            print(f"{m['id']:32} {verdict} ({time.time() - t0:.0f} s)", flush=True)
            if caught:
                killed += 1
            else:
                survivors.append(m)
        build(a.scratch, log)  # the scratch copy back to the unmutated tree
    total = len(mutants)
    print(f"killed {killed} of {total}")
    for m in survivors:
        print(f"survivor: {m['id']} ({m['file']}): {m['why']}")
    for m, why in stillborn:
        print(f"stillborn: {m['id']}: {why}")
    return 1 if survivors or stillborn else 0


if __name__ == "__main__":
    sys.exit(main())
