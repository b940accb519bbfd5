#!/usr/bin/env python3
"""Mutation testing of src/core: applies each edit of tests/mutation/mutants.txt alone to the
source, rebuilds the native core tests and tools in build/mutate (core, tools, no GL), runs
core_tests, tests/cli_test.sh and a short soak, and restores the file. A mutant no test
notices survives. Fails when more than 1 in 10 survive or any [audit] mutant survives.

usage: scripts/mutate.py [--file PATH] [--only REGEX] [--list] [--jobs N]

--file reads another list of mutants (default tests/mutation/mutants.txt; a relative path is
taken from the repository root).
"""
import argparse, os, re, subprocess, sys, time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BUILD = os.path.join(ROOT, "build", "mutate")


def load(path):
    mutants, cur = [], None
    for line in open(os.path.join(ROOT, path)):
        line = line.rstrip("\n")
        if line.startswith("@@"):
            path, desc = line[3:].split(" | ", 1)
            cur = {"file": path.strip(), "desc": desc.strip()}
        elif line.startswith("- ") and cur:
            cur["old"] = line[2:]
        elif line.startswith("+ ") and cur:
            cur["new"] = line[2:]
            mutants.append(cur)
            cur = None
    return mutants


def run(cmd, timeout, **kw):
    try:
        return subprocess.run(cmd, cwd=ROOT, timeout=timeout, stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL, **kw).returncode == 0
    except subprocess.TimeoutExpired:
        return False


def build(jobs):
    return run(["cmake", "--build", BUILD, "-j", str(jobs), "--target", "core_tests", "water-sim",
                "water-soak"], 900)


def suite():
    """The first failing part's name, or None when everything passes."""
    if not run([os.path.join(BUILD, "core_tests"), "--gtest_brief=1"], 300):
        return "core_tests"
    if not run(["bash", "tests/cli_test.sh", os.path.join(BUILD, "water-sim")], 300):
        return "cli_test"
    if not run([os.path.join(BUILD, "water-soak"), "--steps", "20000", "--grid", "32", "--seed", "3",
                "--segment", "2000", "--params", "afForm=body"], 120):
        return "soak"
    return None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--file", default=os.path.join("tests", "mutation", "mutants.txt"),
                    help="the list of mutants (default tests/mutation/mutants.txt)")
    ap.add_argument("--only", help="run the mutants whose description matches this regex")
    ap.add_argument("--list", action="store_true")
    ap.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args()
    mutants = load(args.file)
    for m in mutants:
        text = open(os.path.join(ROOT, m["file"])).read()
        if text.count(m["old"]) != 1:
            sys.exit("mutate: '%s' is not exactly once in %s (%s)" % (m["old"], m["file"], m["desc"]))
    if args.only:
        mutants = [m for m in mutants if re.search(args.only, m["desc"])]
    if args.list:
        for i, m in enumerate(mutants):
            print("%2d %s: %s" % (i + 1, m["file"], m["desc"]))
        return 0
    if not os.path.exists(os.path.join(BUILD, "build.ninja")):
        subprocess.run(["cmake", "-S", ROOT, "-B", BUILD, "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
                        "-DSUMYEON_MODULES=", "-DSUMYEON_WEB_BUILD=" + os.path.join(ROOT, "build", "web")],
                       check=True, stdout=subprocess.DEVNULL)
    if not build(args.jobs) or suite() is not None:
        sys.exit("mutate: the unmutated suite does not pass; fix that first")
    killed, survived, unbuilt = [], [], []
    start = time.time()
    for i, m in enumerate(mutants):
        path = os.path.join(ROOT, m["file"])
        original = open(path).read()
        try:
            open(path, "w").write(original.replace(m["old"], m["new"], 1))
            if not build(args.jobs):
                unbuilt.append(m)
                verdict = "does not build"
            else:
                by = suite()
                (killed if by else survived).append(m)
                verdict = "killed by " + by if by else "SURVIVED"
        finally:
            open(path, "w").write(original)
        print("%2d/%d %-55s %s" % (i + 1, len(mutants), m["desc"][:55], verdict), flush=True)
    build(args.jobs)
    total = len(killed) + len(survived)
    print("mutation score: %d of %d killed (%d survived, %d did not build) in %.0f s"
          % (len(killed), total, len(survived), len(unbuilt), time.time() - start))
    for m in survived:
        print("  survived: %s: %s" % (m["file"], m["desc"]))
    audit = [m for m in survived if "[audit]" in m["desc"]]
    return 1 if audit or (total and len(survived) * 10 > total) else 0


if __name__ == "__main__":
    sys.exit(main())
