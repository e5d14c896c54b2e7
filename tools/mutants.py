#!/usr/bin/python3
"""Mutation testing of the fast test suite: applies each mutant of tools/mutant_set.py (one small
edit that breaks a piece of the physics, e.g. the Jaumann sign printed in Eq. (3.53)) to a copy of
the source tree, rebuilds, runs the tests and lists which tests kill it. A mutant that no test kills
is a gap in the suite, unless it is a known equivalent (its entry says why).

    tools/mutants.py                       every mutant against `ctest -L unit`, writes docs/mutants.md
    tools/mutants.py --only av_sign,jaumann_sign
    tools/mutants.py --labels 'unit|app'   a wider test set (a ctest -L regular expression)
    tools/mutants.py --verify              only checks that every mutant still applies (ctest `unit`)
    tools/mutants.py --list                the mutants, one per line
    tools/mutants.py --report              rewrites the document from the results already in --work

The copy (--work, default build/mutants) is the working tree's tracked files; only files whose
contents differ are rewritten, so a second invocation rebuilds only what changed. The copy is
configured once (Release, OpenMP, warnings as errors, without the benchmarks) and built unmutated
first: the unmutated tests must all pass, or nothing is reported. Each mutant then costs one
rebuild of the translation units that include its file (minutes for a header of the solver: every
test binary links the solver library) and one run of the tests. Results are kept in
--work/results.json, keyed on the mutant's text and the tree's commit, so that --only runs add to
them and --report writes the document from all of them. Never touches the working tree.
Exit status: 0 when every mutant is killed, fails to compile or is a known equivalent; 1 when one
survives; 2 on a usage or set-up error.
"""

import argparse
import datetime
import fcntl
import hashlib
import json
import os
import platform
import re
import shutil
import subprocess
import sys
import time

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
sys.path.insert(0, os.path.join(ROOT, "tools"))
from mutant_set import MUTANTS  # noqa: E402


def fail(msg):
    print("mutants.py: " + msg, file=sys.stderr)
    sys.exit(2)


def git(*args):
    return subprocess.run(["git", "-C", ROOT] + list(args), check=True, capture_output=True, text=True).stdout


def mutant_key(m):
    """A mutant's result stays valid while its edit and the tree it was applied to do not change."""
    return hashlib.sha1(json.dumps([m["file"], m["old"], m["new"]]).encode()).hexdigest()[:12]


def check_mutant_set(source_root):
    """Each mutant's `old` text must occur exactly once in its file: a mutant that no longer applies
    (the code moved) is reported by name, so that the set is kept up to date with the code."""
    problems, ids = [], set()
    for m in MUTANTS:
        for key in ("id", "file", "old", "new", "breaks"):
            if not m.get(key):
                problems.append("mutant %r: key '%s' is missing or empty" % (m.get("id"), key))
        if m["id"] in ids:
            problems.append("mutant %s: the id is used twice" % m["id"])
        ids.add(m["id"])
        if m["old"] == m["new"]:
            problems.append("mutant %s: 'new' is the same text as 'old'" % m["id"])
        path = os.path.join(source_root, m["file"])
        if not os.path.isfile(path):
            problems.append("mutant %s: file %s does not exist" % (m["id"], m["file"]))
            continue
        with open(path) as f:
            count = f.read().count(m["old"])
        if count != 1:
            problems.append("mutant %s: its 'old' text occurs %d times in %s (expected exactly once): "
                            "update the mutant to the code" % (m["id"], count, m["file"]))
    return problems


# Files that cannot change a test's verdict: a result stays valid while the rest is unchanged.
NOT_CODE = ("docs/", "tools/mutants.py", "tools/mutant_set.py", "bench/", "README.md", ".ci/")


def sync_copy(src):
    """Copies the working tree's tracked files into src, rewriting only files whose bytes differ (so
    that make rebuilds only what changed). Returns (files rewritten, a hash of the code: every
    tracked file but NOT_CODE)."""
    files = sorted(f for f in git("ls-files", "-z").split("\0") if f)
    changed, code = 0, hashlib.sha1()
    for rel in files:
        a = os.path.join(ROOT, rel)
        if not os.path.isfile(a) or os.path.islink(a):
            continue
        b = os.path.join(src, rel)
        with open(a, "rb") as f:
            data = f.read()
        if not rel.startswith(NOT_CODE):
            code.update(rel.encode() + b"\0" + hashlib.sha1(data).digest())
        if os.path.isfile(b):
            with open(b, "rb") as f:
                if f.read() == data:
                    continue
        os.makedirs(os.path.dirname(b), exist_ok=True)
        with open(b, "wb") as f:
            f.write(data)
        shutil.copymode(a, b)
        changed += 1
    return changed, code.hexdigest()[:16]


def run_logged(cmd, log_path, env=None):
    """Runs cmd with its output in log_path; its exit status (ctest bounds each test's time itself)."""
    with open(log_path, "w") as log:
        return subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT, env=env).returncode


def tail(path, n=12):
    with open(path, errors="replace") as f:
        return "".join(f.readlines()[-n:])


def parse_test_log(path):
    """(tests run, names of the failed ones) from a ctest log. The names are what follows "N - " in
    ctest's list of failures, up to the status in parentheses (typed-test names hold spaces)."""
    text = open(path, errors="replace").read()
    summary = re.search(r"\d+% tests passed, (\d+) tests? failed out of (\d+)", text)
    failed = re.findall(r"^\s*\d+ - (.+?) \((?:Failed|Timeout|SEGFAULT|Subprocess aborted|Exception|Child aborted|"
                        r"ILLEGAL|BUS|OTHER_FAULT|Not Run|NUMERICAL)[^)]*\)\s*$", text, re.M)
    failed = [name.split("  # ")[0].rstrip(".") for name in failed]  # typed tests: without "# TypeParam = ..."
    if summary is None:
        return 0, failed
    n_failed, total = int(summary.group(1)), int(summary.group(2))
    if n_failed != len(failed):
        fail("%s: ctest reports %d failed tests but %d could be read from the list" % (path, n_failed, len(failed)))
    return total, failed


def machine():
    model = "unknown CPU"
    if os.path.isfile("/proc/cpuinfo"):
        found = re.search(r"^model name\s*:\s*(.+)$", open("/proc/cpuinfo").read(), re.M)
        model = found.group(1).strip() if found else model
    return "%s, %d cores, %s" % (model, os.cpu_count() or 0, platform.platform(terse=True))


def kokkos_root():
    if os.environ.get("Kokkos_ROOT"):
        return os.environ["Kokkos_ROOT"]
    out = subprocess.run([os.path.join(ROOT, "ci", "bootstrap.sh")], check=True, capture_output=True,
                         text=True).stdout
    m = re.search(r"^KOKKOS_OPENMP_ROOT=(.*)$", out, re.M)
    if not m:
        fail("ci/bootstrap.sh printed no KOKKOS_OPENMP_ROOT line")
    return m.group(1)


class Workspace:
    def __init__(self, work, jobs, labels, test_timeout):
        self.work, self.jobs, self.labels, self.test_timeout = work, jobs, labels, test_timeout
        self.src, self.build = os.path.join(work, "src"), os.path.join(work, "build")
        self.logs = os.path.join(work, "logs")
        os.makedirs(self.logs, exist_ok=True)

    def prepare(self):
        os.makedirs(self.src, exist_ok=True)
        n, self.code_hash = sync_copy(self.src)
        print("copy: %d files updated in %s" % (n, self.src), flush=True)
        if not os.path.isfile(os.path.join(self.build, "CMakeCache.txt")):
            cmd = ["cmake", "-S", self.src, "-B", self.build, "-DCMAKE_BUILD_TYPE=Release",
                   "-DSPSPH_BACKEND=OpenMP", "-DSPSPH_WERROR=ON", "-DSPSPH_ENABLE_BENCH=OFF",
                   "-DKokkos_ROOT=" + kokkos_root()]
            if run_logged(cmd, os.path.join(self.logs, "configure.log")) != 0:
                fail("configuring the copy failed:\n" + tail(os.path.join(self.logs, "configure.log")))

    def build_tree(self, log_name):
        return run_logged(["cmake", "--build", self.build, "-j", str(self.jobs)], os.path.join(self.logs, log_name))

    def run_tests(self, log_name):
        """Returns (number of tests run, the failed tests' names, seconds)."""
        env = dict(os.environ, OMP_NUM_THREADS="2", OMP_PROC_BIND="false", OMP_WAIT_POLICY="passive")
        log = os.path.join(self.logs, log_name)
        t0 = time.time()
        # Left out: the check that the mutant set applies, which every applied mutant fails.
        rc = run_logged(["ctest", "--test-dir", self.build, "-L", self.labels, "-E", r"^tools\.mutant_set_applies$",
                         "-j", str(self.jobs), "--timeout", str(self.test_timeout)], log, env=env)
        total, failed = parse_test_log(log)
        if rc != 0 and not failed:  # ctest failed without a test failing: not a result
            fail("ctest exited %d with no failed test listed: see %s" % (rc, log))
        return total, failed, time.time() - t0


def apply(path, old, new):
    with open(path) as f:
        text = f.read()
    if text.count(old) != 1:
        fail("%s: the mutant's text does not occur exactly once in the copy" % path)
    with open(path, "w") as f:
        f.write(text.replace(old, new))


def write_report(doc, results, meta):
    """docs/mutants.md from the results; returns the ids of the mutants that survived."""
    rows, survivors, counts, stale = [], [], {}, 0
    for m in MUTANTS:
        r = results.get(m["id"])
        commit = secs = tests = ""
        if r is None or r.get("key") != mutant_key(m):
            verdict = "not run"
        else:
            secs, commit = "%.0f" % (r["build_s"] + r["test_s"]), r.get("commit", "?")
            if r.get("code") != meta["code"]:
                stale += 1
                commit += " (older code)"
            if r["verdict"] == "killed":
                verdict = "killed by %d of %d" % (len(r["failed"]), r["total"])
                tests = ", ".join("`%s`" % t for t in r["failed"][:4]) + (", ..." if len(r["failed"]) > 4 else "")
            elif r["verdict"] == "survived":
                verdict = "**survived**" + (" (known equivalent)" if m.get("equivalent") else "")
                tests = m.get("equivalent", "no test fails: a gap in the suite")
                survivors.append(m["id"])
            else:
                verdict, tests = r["verdict"], r.get("detail", "")
        key = verdict.split(" by ")[0].replace("*", "")  # killed, survived (known equivalent), not run, ...
        counts[key] = counts.get(key, 0) + 1
        rows.append("| `%s` | %s | `%s` | %s | %s | %s | %s |" % (m["id"], m["breaks"], m["file"], verdict, commit, secs,
                                                              tests))
    tally = ", ".join("%d %s" % (n, k) for k, n in sorted(counts.items()))
    gaps = [s for s in survivors if not next(m for m in MUTANTS if m["id"] == s).get("equivalent")]
    lines = [
        "# Mutants of the physics against the fast tests",
        "",
        "Generated by `tools/mutants.py` (never edited by hand); last run on %s, on %s, at commit %s%s." % (
            meta["date"], meta["machine"], meta["commit"], " with uncommitted changes" if meta["dirty"] else ""),
        "Tests: `ctest -L '%s'` (%s tests on the unmutated tree, all passing), 2 OpenMP threads each." % (
            meta["labels"], meta["baseline_total"]),
        "",
        "Each mutant is one small edit of the source (the mutant set: `tools/mutant_set.py`), a plausible "
        "bug or an erratum printed in the thesis. A mutant is **killed** when at least one test fails with it; "
        "one that **survives** is a gap in the suite, unless it is a known equivalent (its entry says why). "
        "Commit: the one the mutant was last run at (`+`: with uncommitted changes; \"older code\": the code has "
        "changed since, rerun it with `--only`). Seconds: its rebuild and its test run.",
        "",
        "**%d mutants: %s.** Survivors that are gaps in the suite: %s.%s" % (
            len(MUTANTS), tally, ", ".join("`%s`" % g for g in gaps) or "none",
            " %d of the results are of an older code." % stale if stale else ""),
        "",
        "| mutant | what it breaks | file | verdict | commit | s | tests that kill it (first four) |",
        "| --- | --- | --- | --- | --- | ---: | --- |",
    ] + rows + [""]
    with open(doc, "w") as f:
        f.write("\n".join(lines))
    return gaps


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--work", default=os.path.join(ROOT, "build", "mutants"))
    ap.add_argument("--only", default="", help="comma-separated mutant ids")
    ap.add_argument("--labels", default="unit", help="ctest -L regular expression (default unit)")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--test-timeout", type=int, default=120,
                    help="seconds per test (ctest --timeout; the slowest unit test takes 10 s unmutated)")
    ap.add_argument("--doc", default=os.path.join(ROOT, "docs", "mutants.md"))
    ap.add_argument("--verify", action="store_true", help="only check that every mutant applies")
    ap.add_argument("--list", action="store_true")
    ap.add_argument("--report", action="store_true", help="only rewrite the document from --work's results")
    args = ap.parse_args()

    problems = check_mutant_set(ROOT)
    if args.list:
        for m in MUTANTS:
            print("%-28s %-58s %s" % (m["id"], m["file"], m["breaks"]))
    if problems:
        fail("the mutant set does not apply to this tree:\n  " + "\n  ".join(problems))
    if args.verify:
        print("mutants.py: all %d mutants apply (each 'old' text occurs once in its file)" % len(MUTANTS))
        return 0
    if args.list:
        return 0
    chosen = MUTANTS
    if args.only:
        ids = [s for s in args.only.split(",") if s]
        unknown = [s for s in ids if s not in {m["id"] for m in MUTANTS}]
        if unknown:
            fail("--only: unknown mutant id(s) %s (see --list)" % ", ".join(unknown))
        chosen = [m for m in MUTANTS if m["id"] in ids]

    ws = Workspace(os.path.abspath(args.work), args.jobs, args.labels, args.test_timeout)
    # One run per copy at a time: two would apply their mutants to the same files (--report only reads).
    lock = open(os.path.join(ws.work, "lock"), "w")
    try:
        if not args.report:
            fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        fail("another tools/mutants.py is using %s (its lock file is held)" % ws.work)
    results_path = os.path.join(ws.work, "results.json")
    state = json.load(open(results_path)) if os.path.isfile(results_path) else {}
    commit = git("rev-parse", "--short", "HEAD").strip()
    dirty = any(not line[3:].startswith(NOT_CODE)  # uncommitted changes to the code
                for line in git("status", "--porcelain", "--untracked-files=no").splitlines())
    if not args.report:
        ws.prepare()
        # Results of another test set are dropped. Those of an earlier code are kept, each with its
        # commit, and the report says which rows are of the current code (rerun the rest with --only).
        if state.get("labels") != args.labels:
            state = {"labels": args.labels, "results": {}}
        state.update(code=ws.code_hash, commit=commit, dirty=dirty, date=datetime.date.today().isoformat())
    elif not state.get("results"):
        fail("--report: no results in %s (run some mutants first)" % results_path)
    last_date = state.get("date") or max((r.get("date", "?") for r in state["results"].values()), default="?")
    meta = {"date": last_date, "commit": state["commit"], "dirty": state["dirty"],
            "labels": state["labels"], "machine": machine()}

    if not args.report:
        t0 = time.time()
        if ws.build_tree("baseline-build.log") != 0:
            fail("the unmutated copy does not build:\n" + tail(os.path.join(ws.logs, "baseline-build.log")))
        t1 = time.time()
        total, failed, test_s = ws.run_tests("baseline-tests.log")
        if total == 0 or failed:
            fail("the unmutated tree fails %d of %d tests (%s): fix those first; log %s" % (
                len(failed), total, ", ".join(failed[:5]), os.path.join(ws.logs, "baseline-tests.log")))
        print("unmutated: built in %.0f s, %d tests pass in %.0f s" % (t1 - t0, total, test_s), flush=True)
        state["baseline_total"] = total
        for m in chosen:
            path = os.path.join(ws.src, m["file"])
            pristine = open(path).read()
            apply(path, m["old"], m["new"])
            try:
                t0 = time.time()
                rc = ws.build_tree("%s-build.log" % m["id"])
                build_s = time.time() - t0
                r = {"key": mutant_key(m), "build_s": build_s, "test_s": 0.0, "failed": [], "total": 0,
                     "code": ws.code_hash, "commit": commit + ("+" if dirty else ""), "date": meta["date"]}
                if rc != 0:
                    r.update(verdict="does not compile", detail="the mutant is a compile error, not a test gap: "
                             "fix its text (log %s-build.log)" % m["id"])
                else:
                    r["total"], r["failed"], r["test_s"] = ws.run_tests("%s-tests.log" % m["id"])
                    r["verdict"] = "killed" if r["failed"] else "survived"
            finally:
                with open(path, "w") as f:
                    f.write(pristine)
            state["results"][m["id"]] = r
            with open(results_path, "w") as f:
                json.dump(state, f, indent=1)
            print("%-28s %-18s build %4.0f s, tests %4.0f s, %d failing" % (
                m["id"], r["verdict"], r["build_s"], r["test_s"], len(r["failed"])), flush=True)
    else:  # the verdicts again from the kept test logs (the parser may have changed since)
        for m in MUTANTS:
            r, log = state["results"].get(m["id"]), os.path.join(ws.logs, "%s-tests.log" % m["id"])
            if r and r["verdict"] in ("killed", "survived") and os.path.isfile(log):
                r["total"], r["failed"] = parse_test_log(log)
                r["verdict"] = "killed" if r["failed"] else "survived"
    meta["baseline_total"] = state.get("baseline_total", "?")
    meta["code"] = state.get("code")
    gaps = write_report(args.doc, state["results"], meta)
    print("wrote %s" % args.doc)
    return 1 if gaps else 0


if __name__ == "__main__":
    sys.exit(main())
