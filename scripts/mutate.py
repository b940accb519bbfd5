#!/usr/bin/env python3
"""Mutation testing: applies each edit of a mutants file (default tests/mutation/mutants.txt)
alone to the source, rebuilds, runs the tests that should notice, and restores the file. A
mutant no test notices survives. Fails when more than 1 in 10 survive or any [audit] mutant
survives.

A mutant of src/core (any file not of the web layer) rebuilds the native core tests and tools
in build/mutate (core, tools, no GL) and runs core_tests, tests/cli_test.sh and a short soak.

A mutant of the web layer (a file under web/, or src/app/web_*) names the browser test files
that cover it: `@@ web/embed.js | description | tests: embedding.test.mjs api.test.mjs` (names
in tests/web/). It rebuilds the web build's page (build/web, `cmake --build build/web --target
web_page`: copies web/*.js into it and relinks sumyeon-wasm when C++ changed) and runs
those files one at a time with `node --test` (SUMYEON_WEB=build/web); the first file that
fails kills it. A mutant of another file that names test files (the core's message
formatter, seen in the page) runs the same way. Before the mutants, every named file must
pass unmutated; after them build/web is rebuilt from the restored sources.

usage: scripts/mutate.py [--file PATH] [--only REGEX] [--from K] [--list] [--jobs N]
"""
import argparse, os, re, subprocess, sys, time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BUILD = os.path.join(ROOT, "build", "mutate")
WEB_BUILD = os.path.join(ROOT, "build", "web")
WEB_TESTS = os.path.join(ROOT, "tests", "web")


def is_web(path):
    return path.startswith("web/") or path.startswith("src/app/web_")


def load(mutants_file):
    mutants, cur = [], None
    for line in open(mutants_file):
        line = line.rstrip("\n")
        if line.startswith("@@"):
            path, desc = line[3:].split(" | ", 1)
            cur = {"file": path.strip(), "desc": desc.strip(), "tests": []}
            m = re.match(r"^(.*?) \| tests:(.*)$", cur["desc"])
            if m:
                cur["desc"], cur["tests"] = m.group(1).strip(), m.group(2).split()
            if is_web(cur["file"]) and not cur["tests"]:
                sys.exit("mutate: the web mutant '%s' (%s) names no test files ('| tests: a.test.mjs ...')"
                         % (cur["desc"], cur["file"]))
            # A mutant of the core that names test files (its effect shows in the page: the
            # messages' one formatter) runs as a web mutant: build/web relinks the WASM.
            cur["web"] = is_web(cur["file"]) or bool(cur["tests"])
            for t in cur["tests"]:
                if not os.path.isfile(os.path.join(WEB_TESTS, t)):
                    sys.exit("mutate: '%s' (%s): no test file tests/web/%s" % (cur["desc"], cur["file"], t))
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
    # NOTE: the first failing test is enough to kill a mutant (--gtest_fail_fast).
    if not run([os.path.join(BUILD, "core_tests"), "--gtest_brief=1", "--gtest_fail_fast"], 600):
        return "core_tests"
    if not run(["bash", "tests/cli_test.sh", os.path.join(BUILD, "water-sim")], 300):
        return "cli_test"
    if not run([os.path.join(BUILD, "water-soak"), "--steps", "20000", "--grid", "32", "--seed", "3",
                "--segment", "2000", "--params", "afForm=body"], 120):
        return "soak"
    return None


def web_build(jobs):
    # Debian's emscripten needs Debian's acorn (as scripts/build.sh says) to link sumyeon-wasm.
    node_path = os.pathsep.join(p for p in ["/usr/share/nodejs", os.environ.get("NODE_PATH")] if p)
    return run(["cmake", "--build", WEB_BUILD, "-j", str(jobs), "--target", "web_page"], 900,
               env=dict(os.environ, NODE_PATH=node_path))


def web_suite(tests):
    """The first failing test file's name (with its first failing test's), or None when every
    one passes."""
    env = dict(os.environ, SUMYEON_WEB=WEB_BUILD)
    for t in tests:
        try:
            r = subprocess.run(["node", "--test", os.path.join(WEB_TESTS, t)], cwd=ROOT, timeout=1200, env=env,
                               stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
        except subprocess.TimeoutExpired:
            return t + " (timed out)"
        if r.returncode != 0:
            failed = re.search(r"^not ok \d+ - (.*)$", r.stdout, re.M)
            return t + (": '%s'" % failed.group(1)[:70] if failed else "")
    return None


def mutants_path(path):
    if os.path.isabs(path) or os.path.exists(path):
        return path
    return os.path.join(ROOT, path)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--only", help="run the mutants whose description matches this regex")
    ap.add_argument("--list", action="store_true")
    ap.add_argument("--from", dest="start", type=int, default=1,
                    help="start at the K-th mutant (numbered as --list does), to resume a run")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--file", default="tests/mutation/mutants.txt",
                    help="the mutants file (default tests/mutation/mutants.txt)")
    args = ap.parse_args()
    mutants = load(mutants_path(args.file))
    for m in mutants:
        text = open(os.path.join(ROOT, m["file"])).read()
        if text.count(m["old"]) != 1:
            sys.exit("mutate: '%s' is not exactly once in %s (%s)" % (m["old"], m["file"], m["desc"]))
    if args.only:
        mutants = [m for m in mutants if re.search(args.only, m["desc"])]
    if args.start > 1:
        mutants = mutants[args.start - 1:]
    if args.list:
        for i, m in enumerate(mutants):
            tests = " (tests: %s)" % " ".join(m["tests"]) if m["tests"] else ""
            print("%2d %s: %s%s" % (i + args.start, m["file"], m["desc"], tests))
        return 0
    native = [m for m in mutants if not m["web"]]
    web = [m for m in mutants if m["web"]]
    if native:
        if not os.path.exists(os.path.join(BUILD, "build.ninja")):
            subprocess.run(["cmake", "-S", ROOT, "-B", BUILD, "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
                            "-DSUMYEON_MODULES=", "-DSUMYEON_WEB_BUILD=" + WEB_BUILD],
                           check=True, stdout=subprocess.DEVNULL)
        failed = "the build" if not build(args.jobs) else suite()
        if failed is not None:
            sys.exit("mutate: the unmutated suite does not pass (%s); fix that first" % failed)
    if web:
        if not os.path.exists(os.path.join(WEB_BUILD, "build.ninja")):
            subprocess.run(["bash", os.path.join(ROOT, "scripts", "build.sh"), "web"], cwd=ROOT, check=True,
                           stdout=subprocess.DEVNULL)
        if not web_build(args.jobs):
            sys.exit("mutate: build/web does not build; fix that first")
        files = sorted({t for m in web for t in m["tests"]})
        failing = [f for f in (web_suite([t]) for t in files) if f is not None]
        if failing:
            sys.exit("mutate: unmutated, these browser tests fail: %s; fix that first" % " ".join(failing))
    killed, survived, unbuilt = [], [], []
    start = time.time()
    for i, m in enumerate(mutants):
        path = os.path.join(ROOT, m["file"])
        original = open(path).read()
        web_mutant = m["web"]
        try:
            open(path, "w").write(original.replace(m["old"], m["new"], 1))
            if not (web_build(args.jobs) if web_mutant else build(args.jobs)):
                unbuilt.append(m)
                verdict = "does not build"
            else:
                by = web_suite(m["tests"]) if web_mutant else suite()
                (killed if by else survived).append(m)
                verdict = "killed by " + by if by else "SURVIVED"
        finally:
            open(path, "w").write(original)
        print("%2d/%d %-55s %s" % (i + args.start, len(mutants) + args.start - 1, m["desc"][:55], verdict),
              flush=True)
    if native:
        build(args.jobs)
    if web:
        web_build(args.jobs)
    total = len(killed) + len(survived)
    print("mutation score: %d of %d killed (%d survived, %d did not build) in %.0f s"
          % (len(killed), total, len(survived), len(unbuilt), time.time() - start))
    for m in survived:
        print("  survived: %s: %s" % (m["file"], m["desc"]))
    audit = [m for m in survived if "[audit]" in m["desc"]]
    return 1 if audit or (total and len(survived) * 10 > total) else 0


if __name__ == "__main__":
    sys.exit(main())
