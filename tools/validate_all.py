#!/usr/bin/python3
"""Regenerates docs/validation.md: every validation study, its reference, what we measure, the
tolerance and the verdict, with the plots under docs/validation/.

    tools/validate_all.py                 coarse versions of the cases (about 90 min on 2 cores)
    tools/validate_all.py --full          the thesis's resolutions, and the collapse's convergence
                                          from dx = 0.08 to 0.04 m (days on 2 cores; writes
                                          docs/validation-full.md)
    tools/validate_all.py --full --finest ... and to dx = 0.02 m
    tools/validate_all.py --only collapse_cohesive,material_point_paths
    tools/validate_all.py --check --doc build/openmp/validation.md   (ctest label `validation`)
    tools/validate_all.py --reuse         rewrite the report, rerunning only what changed

--reuse takes a case's earlier run from --work when it was made with the same case, overrides and
spsph binary (size and modification time, stamped in the run directory) and completed; the header
says so. A run of the same stamp that was stopped (a signal, the end of a session) is continued
from its last checkpoint (every CHECKPOINT_EVERY simulated seconds), so that a long --full
invocation can be interrupted and run again with --reuse until it is done. Known disagreements with a reference (KNOWN_DISAGREEMENTS) are reported as such and do
not fail --check; a row that starts to agree does, so that its entry is removed.

The document is generated, never edited by hand: it records the date, machine, commit and mode
it was made with. A study's verdict is PASS when every asserted row holds, FAIL otherwise; rows
without a tolerance are reported (`info`), not asserted. --check exits 1 when any study fails.
Needs Debian's python3 with numpy, h5py and matplotlib (ci/bootstrap.sh installs them) and a
built tree (--build, default build/openmp) with the `spsph` app and the test binaries.
"""

import argparse
import csv
import datetime
import json
import math
import os
import platform
import re
import subprocess
import sys
import time

# Simulated seconds between the runs' checkpoints: a --reuse invocation resumes an interrupted run
# (a signal, a session's end) from its last one instead of starting it again.
CHECKPOINT_EVERY = 0.1
ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
sys.path.insert(0, os.path.join(ROOT, "tools"))  # shear_bands


class Row:
    """One measured quantity: `tolerance` None means reported, not asserted. `known`: the reason a
    disagreement with the reference is known and reported (KNOWN_DISAGREEMENTS); such a row does
    not fail --check while it disagrees, and does fail it once it agrees (remove the entry then)."""

    def __init__(self, quantity, measured, reference, source, tolerance=None, ok=None, known=None):
        self.quantity, self.measured, self.reference = quantity, measured, reference
        self.source, self.tolerance, self.ok, self.known = source, tolerance, ok, known

    def failed(self):
        return (self.ok is False and not self.known) or (self.ok is True and bool(self.known))

    def verdict(self):
        if self.ok is None:
            return "info"
        if self.known:
            return ("**disagrees** (known: %s)" % self.known if not self.ok else
                    "**pass, but listed as a known disagreement**: remove it from KNOWN_DISAGREEMENTS")
        return "pass" if self.ok else "**FAIL**"


# Disagreements with the reference that are measured, understood as far as we can and reported,
# by (mode, study, row quantity prefix). Each is a finding for the notes, not a tolerance to tune.
KNOWN_DISAGREEMENTS = {
    # Standard SPH + AS at the thesis's dx = 0.04 m (measured 2026-12-21, 166,667 steps).
    ("full", "collapse_cohesive", "Standard SPH + artificial stress (eps = 0.5): stop time"):
        "1.85 s (1.65 s at dx = 0.08 m): between the thesis's 1.4 s and Bui et al.'s 2 s",
    ("full", "collapse_cohesive", "Standard SPH + artificial stress (eps = 0.5): front height"):
        "1.20 m (1.34 m at dx = 0.08 m): the front falls by 0.14 m as dx halves, so not converged at 0.08 m",
    ("full", "collapse_cohesive", "Standard SPH + artificial stress (eps = 0.5): fractures"):
        "one interior gap cell, as at dx = 0.08 m",
    ("coarse", "collapse_cohesive", "Standard SPH + artificial stress (eps = 0.5): stop time"):
        "1.65 s at dx = 0.08 m; the thesis's 1.4 s is at dx = 0.04 m, and Bui et al. find 2 s",
    ("coarse", "collapse_cohesive", "Standard SPH + artificial stress (eps = 0.5): fractures"):
        "one interior gap cell from 0.95 s at dx = 0.08 m (8 nodes across the band)",
    # The Stress-Particle runs at the thesis's dx = 0.04 m (the --full run of 82a3e94, 2026-12-24/25).
    # Where the paired nodes lie: tools' own count over the last frame (node pairs closer than dx/2;
    # "floor": y < 0.2 m, "surface": within 2 dx of the top of their dx-wide column).
    ("full", "collapse_cohesive", "outside IIB, velocity vector: fractures"):
        "2 gap cells from 0.40 s and 8 paired nodes from 1.10 s (2 on the floor, 2 at the surface, 4 at x = 3.2 m, "
        "y = 1.2 m, on the shear band: plastic strain 0.73-0.79, where 90 % of the nodes have under 0.47); none at "
        "dx = 0.08 m",
    ("full", "collapse_cohesive", "outside IIB, velocity vector: front height"):
        "1.46 m (1.56 m at dx = 0.08 m): falling as dx halves, as Standard SPH + AS's does (1.34 -> 1.20 m)",
    ("full", "collapse_cohesive", "inside SP1: front height"):
        "1.42 m (1.49 m at dx = 0.08 m): Stress-Particle fronts stand higher than Standard SPH + AS's (1.20 m here; "
        "thesis 5.5.1, values withheld)",
    ("full", "collapse_cohesive", "inside SP2: fractures"):
        "109 paired nodes at 2.5 s (6 at 0.4 s, all on the floor): 42 on the floor (y < 0.2 m), 6 at the surface, 61 "
        "in a cluster above the toe (x = 3.9-4.3 m, y = 0.2-0.4 m, where the deposit still creeps) and 2 next to the "
        "left wall; one gap cell from 0.60 s. At dx = 0.08 m: 42 paired nodes, mostly on the floor",
    ("full", "collapse_cohesive", "inside SP2: front height"): "1.46 m (1.53 m at dx = 0.08 m): as SP1's",
    ("full", "collapse_cohesive", "inside SP3: fractures"):
        "as SP2's: 76 paired nodes at 2.5 s, 41 on the floor, 6 at the surface, 29 above the toe (x = 4.0-4.3 m, "
        "y = 0.2-0.4 m) or by the left wall; one gap cell from 0.65 s",
    ("full", "collapse_cohesive", "inside SP3: front height"):
        "1.52 m (1.52 m at dx = 0.08 m): the highest front, as the thesis finds for SP3 (stiffer)",
    # The inside approach (SP1-SP3) at dx = 0.08 m, the thesis's runs being at 0.04 m.
    ("coarse", "collapse_cohesive", "inside SP1: stop time"):
        "not stopped by 2.5 s: the toe (x = 4.5-4.8 m, y < 0.25 m) still slides at 0.1 m/s, 272 nodes above 1 cm/s",
    ("coarse", "collapse_cohesive", "inside SP3: stop time"):
        "not stopped by 2.5 s: the toe still slides at 0.08 m/s, 247 nodes above 1 cm/s",
    ("coarse", "collapse_cohesive", "inside SP2: stop time"): "2.08 s, nearer Bui et al.'s 2 s than the thesis's 1.4 s",
    ("coarse", "collapse_cohesive", "inside SP2: fractures"):
        "most paired nodes lie along the floor (all of them to 1 s, 26-34 of 32-40 from 1.5 s, y < 0.2 m: the bottom "
        "row, placed 0.5 dx off the wall and lifted by the repulsive force the inside approach needs, meets the row "
        "above); 6-8 higher up from 1.2 s; no gap cells",
    ("coarse", "collapse_cohesive", "inside SP3: fractures"):
        "as SP2's: 25-35 of 33-44 paired nodes along the floor from 1.5 s, 8-10 higher up; one gap cell from 0.30 s",
    ("coarse", "collapse_cohesive", "inside SP1: front height"):
        "1.49 m: Stress-Particle fronts stand higher than Standard SPH + AS's (thesis 5.5.1; values withheld)",
    ("coarse", "collapse_cohesive", "inside SP2: front height"): "1.53 m: as SP1's",
    ("coarse", "collapse_cohesive", "inside SP3: front height"): "1.52 m: as SP1's",
    ("coarse", "collapse_cohesive", "outside IIB, velocity vector: front height"):
        "1.56 m: the thesis's 1.3 m is Standard SPH + AS / Bui; it finds Stress-Particle fronts higher "
        "(SP3 stiffer, its values withheld from our copy)",
}


def known_disagreement(mode, study, quantity):
    for (m, s, prefix), reason in KNOWN_DISAGREEMENTS.items():
        if m == mode and s == study and quantity.startswith(prefix):
            return reason
    return None


def pyplot():
    """matplotlib.pyplot on the file-only Agg backend (no display needed)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


class Context:
    def __init__(self, args):
        self.args = args
        self.spsph = os.path.join(args.build, "apps", "spsph")
        self.work = args.work
        self.runs = {}
        # Figures beside the document, in a folder named after it (docs/validation/, docs/validation-full/),
        # so that the full mode's figures do not replace the coarse ones.
        self.figure_folder = os.path.splitext(os.path.basename(args.doc))[0]
        self.figures = os.path.join(os.path.dirname(os.path.abspath(args.doc)), self.figure_folder)
        os.makedirs(self.work, exist_ok=True)
        os.makedirs(self.figures, exist_ok=True)

    def run_case(self, case, name, sets=(), allow_diverged=False):
        """Runs a bundled case (or a path) into work/NAME; returns the output directory. A run of
        the same case with the same overrides earlier in this invocation is reused. allow_diverged:
        a run that stops as diverged (exit 3, summary.json status "diverged") is a result too."""
        key = (case, tuple(sets))
        if key in self.runs:
            return self.runs[key]
        out = os.path.join(self.work, name)
        st = os.stat(self.spsph)
        stamp = {"case": case, "sets": list(sets), "spsph": [st.st_size, st.st_mtime_ns]}
        stamp_file = os.path.join(out, "validate_all.stamp.json")
        if self.args.reuse and stamp_matches(stamp_file, stamp):
            try:
                status = summary(out)["status"]
                if status == "completed" or (allow_diverged and status == "diverged"):
                    print("  reused %s" % name, flush=True)
                    self.runs[key] = out
                    return out
            except (OSError, ValueError, KeyError):
                pass
        checkpoint = os.path.join(out, "checkpoint.h5")
        if self.args.reuse and os.path.exists(checkpoint) and stamp_matches(stamp_file, stamp) and \
                run_status(out) in ("interrupted", None):
            # A run of this binary stopped (a signal, or killed before its summary): continue it from
            # its last checkpoint, bitwise as if it had never stopped (docs/running.md).
            cmd = [self.spsph, "run", "--restart", checkpoint, "--out", out, "--quiet"]
            print("  resuming %s from its checkpoint" % name, flush=True)
        else:
            cmd = [self.spsph, "run", case, "--out", out, "--overwrite", "--quiet"]
            for s in sets:
                cmd += ["--set", s]
            os.makedirs(out, exist_ok=True)
            with open(stamp_file, "w") as f:  # before the run, so that an interrupted one can be resumed
                json.dump(stamp, f)
        cmd += ["--threads", str(self.args.threads), "--checkpoint-every", str(CHECKPOINT_EVERY)]
        env = dict(os.environ, OMP_WAIT_POLICY="passive", OMP_PROC_BIND="false")
        t0 = time.time()
        proc = subprocess.run(cmd, env=env, capture_output=True, text=True)
        diverged = allow_diverged and proc.returncode != 0 and os.path.exists(os.path.join(out, "summary.json")) \
            and summary(out).get("status") == "diverged"
        if proc.returncode != 0 and not diverged:
            raise RuntimeError("%s failed (%d):\n%s%s" % (" ".join(cmd), proc.returncode, proc.stdout, proc.stderr))
        print("  ran %s in %.0f s" % (name, time.time() - t0), flush=True)
        self.runs[key] = out
        return out

    def runs_record(self):
        """When the spsph runs behind this report were made, and their wall time: with --reuse they
        may span several invocations (and days), which the report's own duration does not show."""
        starts, ends, wall = [], [], 0.0
        for out in self.runs.values():
            try:
                starts.append(os.stat(os.path.join(out, "validate_all.stamp.json")).st_mtime)
                ends.append(os.stat(os.path.join(out, "summary.json")).st_mtime)
                wall += float(summary(out).get("wall_seconds") or 0)
            except (OSError, ValueError):
                pass
        if not starts:
            return ""
        utc = lambda t: datetime.datetime.utcfromtimestamp(t).strftime("%Y-%m-%d %H:%M")
        return (" The %d spsph runs behind it were made between %s and %s UTC; their summaries' wall times "
                "add up to %.1f h (a run resumed from a checkpoint counts from its restart)." %
                (len(self.runs), utc(min(starts)), utc(max(ends)), wall / 3600))

    def save_figure(self, fig, ax, xlabel, ylabel, title, name, legend_size=8):
        """Labels, legend and layout of a study's plot; writes docs/validation/NAME."""
        plt = pyplot()
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.set_title(title)
        ax.legend(fontsize=legend_size)
        fig.tight_layout()
        fig.savefig(os.path.join(self.figures, name), dpi=110)
        plt.close(fig)


# The test binaries the studies run hold 25-300 particles: one thread, and no spinning while
# waiting, or a busy second core slows them a hundredfold (a 1 s test took over 10 min).
TEST_ENV = dict(os.environ, OMP_NUM_THREADS="1", OMP_WAIT_POLICY="passive", OMP_PROC_BIND="false")


def summary(out):
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)


def run_status(out):
    """summary.json's status of the run in `out`; None without a readable summary."""
    try:
        return summary(out).get("status")
    except (OSError, ValueError):
        return None


def stamp_matches(stamp_file, stamp):
    try:
        with open(stamp_file) as f:
            return json.load(f) == stamp
    except (OSError, ValueError):
        return False


def final_free_surface(out):
    """(x, height) of the last time in free_surface.csv."""
    rows = list(csv.DictReader(open(os.path.join(out, "free_surface.csv"))))
    last = max(float(r["time"]) for r in rows)
    pts = [(float(r["x"]), float(r["height"])) for r in rows if float(r["time"]) == last]
    return last, sorted(pts)


def front_height(points, dx):
    """Height of the material front: the top of the free surface over the front-most 10 dx of the
    deposit, i.e. the crest of the material that has moved out, read off the final profile. The
    thesis does not define it (shared/spec/cases-ch5-6.md, 5a); this is our definition."""
    front = max(x for x, _ in points)
    return max(h for x, h in points if x >= front - 10 * dx), front


# ---------------------------------------------------------------------------------------------
# Studies. Each returns (rows, text): rows for the table, text (markdown) around it.


def material_point_bounds():
    """Per plastic path: half of the reference's largest change over one solver step, of the stress
    (relative to the path's stress scale) and of the plastic strain; the bound the test asserts."""
    paths = {}
    for line in open(os.path.join(ROOT, "tests", "data", "material_point_paths.csv")):
        f = line.strip().split(",")
        if f[0] == "ref":
            paths.setdefault(f[1], []).append([float(v) for v in f[2:]])
    bounds = {}
    for name, rows in paths.items():
        scale = max(abs(v) for r in rows for v in r[1:5])
        ds = max(abs(b[c] - a[c]) / (b[0] - a[0]) for a, b in zip(rows, rows[1:]) for c in range(1, 5))
        de = max(abs(b[5] - a[5]) / (b[0] - a[0]) for a, b in zip(rows, rows[1:]))
        bounds[name] = (0.5 * ds / scale, 0.5 * de)
    return bounds


def study_material_point_paths(ctx):
    binary = os.path.join(ctx.args.build, "tests", "TestMaterialPointPaths")
    report = os.path.join(ctx.work, "material_point_paths.json")
    proc = subprocess.run([binary, "--gtest_output=json:" + report], capture_output=True, text=True, env=TEST_ENV)
    results = {}
    for suite in json.load(open(report))["testsuites"]:
        for t in suite["testsuite"]:
            results[t["name"]] = not t.get("failures")
    pattern = re.compile(r"^(\w+), dt / (\d+), (\d+) carriers: stress error (\S+) of (\S+) Pa, "
                         r"plastic strain error (\S+) of (\S+)$")
    bounds = material_point_bounds()
    seen, rows = set(), []
    for line in proc.stdout.splitlines():
        m = pattern.match(line.strip())
        if not m or m.group(2) != "1":
            continue
        name, carriers = m.group(1), int(m.group(3))
        method = "Standard SPH" if carriers == 25 else "Stress-Particle SP2"
        if (name, method) in seen:
            continue
        seen.add((name, method))
        stress_err, plastic_err = float(m.group(4)), float(m.group(6))
        if name.startswith("rotation"):
            rows.append(Row("%s, %s: max stress error / stress scale" % (name, method), m.group(4), "0",
                            "R sigma_0 R^T (analytic)", "1e-8 (RK4)", stress_err < 1e-8))
            continue
        stress_bound, plastic_bound = bounds[name]
        ref = "numpy, Heun, dt/100"
        rows.append(Row("%s, %s: max stress error / stress scale" % (name, method), m.group(4), "0", ref,
                        "%.1e (half a step's change)" % stress_bound, stress_err < stress_bound))
        rows.append(Row("%s, %s: plastic strain error (final eps_p %s)" % (name, method, m.group(7)), m.group(6), "0",
                        ref, "%.1e (half a step's change)" % plastic_bound, plastic_err < plastic_bound))
    passed = sum(results.values())
    rows.append(Row("tests of TestMaterialPointPaths passing", "%d / %d" % (passed, len(results)),
                    "all", "tests/TestMaterialPointPaths.cpp", "all", passed == len(results) and proc.returncode == 0))
    text = ("Material points driven through the solver's RK4 stages (every node's velocity held at "
            "u = L (x - x_c), positions fixed, CSPM / MLS so that every carrier sees L exactly) along a rigid "
            "rotation of a pre-stressed body, plane-strain biaxial compression and simple shear of a "
            "Drucker-Prager soil (c = 5 kPa, phi = 25 deg, psi = 0 and 10 deg), against an independent numpy "
            "integrator (`tests/reference/material_point_paths.py`, Heun sub-steps 100x smaller). The tolerances "
            "(in the test) are RK4 accuracy on the rotation (1e-8 of the stress scale) and half of one step's "
            "change where the yield onset falls inside a step (first order in dt; the test also halves dt "
            "three times).")
    return rows, text


def bar_free_end_velocity(x, t, length=0.1333, v0=-5.0, c=math.sqrt(200e9 / 7833)):
    """d'Alembert solution of the free-free bar with its left quarter at v0 (Section 5.2):
    v = [V(x - ct) + V(x + ct)] / 2, V the even 2L-periodic extension of the initial velocity."""

    def extension(y):
        y = math.fmod(y, 2 * length)
        y = y + 2 * length if y < 0 else y
        y = 2 * length - y if y > length else y
        return v0 if y < length / 4 else 0.0

    return 0.5 * (extension(x - c * t) + extension(x + c * t))


def study_bar(ctx):
    plt = pyplot()
    rows, curves, rms_of = [], {}, {}
    for method, case in (("Standard SPH", "bar1d_dyka1995_std"), ("Stress-Particle (IIB)", "bar1d_dyka1995_sp")):
        for moving in (False, True):
            for h in (1.0, 1.2):
                name = "bar_%s_%s_h%s" % (case.split("_")[-1], "moving" if moving else "fixed", h)
                out = ctx.run_case(case, name, ("method.update_positions=%s" % str(moving).lower(),
                                                "method.h_over_dx=%s" % h))
                probes = list(csv.DictReader(open(os.path.join(out, "probes.csv"))))
                t = [float(r["time"]) for r in probes]
                u = [float(r["ux_x0"]) for r in probes]
                rms = math.sqrt(sum((ui - bar_free_end_velocity(0.0, ti)) ** 2 for ti, ui in zip(t, u)) / len(t))
                status = summary(out)["status"]
                label = "%s, positions %s, h = %s dx" % (method, "moving" if moving else "fixed", h)
                curves[label] = (t, u)
                rms_of[(case.split("_")[-1], moving, h)] = rms
                rows.append(Row(label + ": RMS error of u(0, t) over 120 us [m/s]%s" %
                                ("" if status == "completed" else " (" + status + ")"), "%.3f" % rms, "0",
                                "d'Alembert (analytic)", None))
    fig, ax = plt.subplots(figsize=(8, 3.5))
    tt = [k * 1e-7 for k in range(1201)]
    ax.plot([1e6 * x for x in tt], [bar_free_end_velocity(0.0, x) for x in tt], "k-", lw=1, label="analytic")
    for label, (t, u) in curves.items():
        if "fixed" in label:
            ax.plot([1e6 * x for x in t], u, lw=0.9, label=label)
    ctx.save_figure(fig, ax, "t [us]", "u(0, t) [m/s]",
                    "1D bar (Dyka et al. 1995), free-end velocity, 41 nodes, positions fixed",
                    "bar_free_end_velocity.png", legend_size=7)
    text = ("Thesis Section 5.2, Fig. 5.1 (Dyka et al. 1995): a steel bar, 41 nodes, its left quarter at -5 m/s, no "
            "AV. The thesis shows Stress-Particle SPH tracking the analytic free-end velocity and Standard SPH "
            "failing. We find them close: with fixed positions the RMS errors are %.2f (Standard) and %.2f m/s "
            "(Stress-Particle) at h = dx, %.2f and %.2f m/s at h = 1.2 dx, which contradicts the figure. The dispersion analysis (`tests/TestBarDispersion.cpp`) says why: at h = dx "
            "both schemes have the same phase error at moderate wavenumbers (omega / theta = 0.85 at k dx = 1), "
            "and differ only at the shortest waves (k dx near pi: the stress-points propagate the odd-even mode, "
            "omega / theta about 0.76, where Standard SPH's is about 0.14). The rows with moving positions and "
            "h = 1.2 dx are the runs the issue asks for; none is asserted (no outside number to hold them to)."
            "\n\n![free-end velocity](validation/bar_free_end_velocity.png)") % (
                rms_of[("std", False, 1.0)], rms_of[("sp", False, 1.0)], rms_of[("std", False, 1.2)],
                rms_of[("sp", False, 1.2)])
    return rows, text


COLLAPSE_VARIANTS = {
    # name: (coarse case, full case, --set overrides, label)
    "std": ("collapse_cohesive_coarse", "collapse_cohesive", (), "Standard SPH, no treatment"),
    "std_as": ("collapse_cohesive_coarse", "collapse_cohesive", ("method.artificial_stress.epsilon=0.5",),
               "Standard SPH + artificial stress (eps = 0.5)"),
    "iib": ("collapse_cohesive_coarse_sp", "collapse_cohesive_sp", (), "outside IIB, velocity vector"),
}
# The inside approach needs node-centred blocks: the non-cohesive inside case's nodes made cohesive
# (as bench/whole_run.sh's sp1-sp3), i.e. the same block, material, walls and repulsive force.
for _n in (1, 2, 3):
    COLLAPSE_VARIANTS["sp%d" % _n] = (
        "collapse_noncohesive_coarse_inside", "collapse_noncohesive_inside",
        ("material.cohesion=5000.0", "stress_points.configuration=SP%d" % _n), "inside SP%d" % _n)


def collapse_measures(out, dx):
    """What the collapse studies report of a run: the final free surface's points and time, the
    front height and front x, the height next to the left wall (x <= 2 dx), run-out, stop time."""
    m = summary(out)["metrics"]
    t_end, points = final_free_surface(out)
    height, front = front_height(points, dx)
    return {"metrics": m, "points": points, "t_end": t_end, "height": height, "front": front,
            "wall_height": max(h for x, h in points if x <= 2 * dx), "runout": m["runout"],
            "stop": m.get("stop_time")}


def study_collapse_cohesive(ctx):
    plt = pyplot()
    rows = []
    dx = 0.04 if ctx.args.full else 0.08
    fig, ax = plt.subplots(figsize=(8, 3.2))
    heights, wall_heights = {}, {}
    for name, (coarse, full, sets, label) in COLLAPSE_VARIANTS.items():
        out = ctx.run_case(full if ctx.args.full else coarse, "collapse_" + name, sets)
        c = collapse_measures(out, dx)
        m, t_end, points, height, front = c["metrics"], c["t_end"], c["points"], c["height"], c["front"]
        heights[name] = height
        wall_heights[name] = c["wall_height"]
        ax.plot([p[0] for p in points], [p[1] for p in points], label=label)
        stop = m.get("stop_time")
        cracked = (m.get("fracture_gaps_max") or 0) > 0 or (m.get("clumped_nodes_max") or 0) > 0
        found = "yes: %d gap cells%s, %d nodes paired closer than dx/2%s" % (
            m.get("fracture_gaps_max") or 0, " from %.2f s" % m["fracture_time"] if m.get("fracture_time") else "",
            m.get("clumped_nodes_max") or 0, " from %.2f s" % m["clumping_time"] if m.get("clumping_time") else "")
        if name == "std":
            rows.append(Row(label + ": fractures or clumping", found if cracked else "no",
                            "yes, fractures visible from 0.6 s", "thesis 5.5.1, Fig. 5.18", "yes", cracked))
        elif name == "sp1":  # the thesis: "very small free-surface fractures" at 2.5 s (Fig. 5.22a)
            rows.append(Row(label + ": fractures or clumping", found if cracked else "no",
                            "no clumping; very small free-surface fractures by 2.5 s", "thesis 5.5.1, Fig. 5.22a",
                            None))
        else:
            rows.append(Row(label + ": fractures or clumping", found if cracked else "no", "no",
                            "thesis 5.5.1 (Figs. 5.19-5.23), 6.3", "no", not cracked))
        if name != "std":
            rows.append(Row(label + ": stop time [s]", "%.2f" % stop if stop else "not stopped by %.1f s" % t_end,
                            "1.4 (Bui et al. 2008: 2)", "thesis 5.5.1", "+-0.2 s", bool(stop) and abs(stop - 1.4) <= 0.2))
            rows.append(Row(label + ": front height [m] (crest of the front-most 10 dx)", "%.2f" % height, "about 1.3",
                            "spec 5a success criterion (thesis values withheld)", "+-%.2f m (1 dx)" % dx,
                            abs(height - 1.3) <= dx))
        rows.append(Row(label + ": run-out [m], front x [m]", "%.2f, %.2f" % (m["runout"], front), "-",
                        "no number in the thesis", None))
    # The thesis's orderings between methods (5.5.1), the values themselves being withheld.
    rows.append(Row("front height: inside SP3 against Standard SPH + AS [m]",
                    "%.3f against %.3f" % (heights["sp3"], heights["std_as"]), "SP3 higher (stiffer)",
                    "thesis 5.5.1: Standard SPH + AS 'around ... less than for the SP3 results'", "SP3 > Std + AS",
                    heights["sp3"] > heights["std_as"]))
    rows.append(Row("height next to the left wall (x <= 2 dx): inside SP1 against SP2 [m]",
                    "%.3f against %.3f" % (wall_heights["sp1"], wall_heights["sp2"]), "SP1 lower",
                    "thesis 5.5.1: 'SP1 is lower next to the left wall (compression)'", "SP1 < SP2",
                    wall_heights["sp1"] < wall_heights["sp2"]))
    ctx.save_figure(fig, ax, "x [m]", "free surface [m]", "Cohesive collapse, final free surface (dx = %.2f m)" % dx,
                    "collapse_cohesive_free_surface.png")
    text = ("Thesis Section 5.5.1 (after Bui et al. 2008): a 4 m x 2 m Drucker-Prager block (c = 5 kPa, "
            "phi = 25 deg, psi = 0) collapsing against a no-slip wall, %s. Stress-free start with full gravity. "
            "The inside-approach runs (SP1-SP3) use the node-centred block of `collapse_noncohesive*_inside` made "
            "cohesive (the inside approach fills the quads between nodes), with its repulsive wall force and the "
            "isolated-node treatment; the outside IIB run the cell-centred block of `collapse_cohesive*_sp`. "
            "Front height is defined here (the thesis does not): the highest point of the final free surface "
            "over the front-most 10 dx of the deposit.\n\n![final free surfaces](validation/"
            "collapse_cohesive_free_surface.png)" % ("dx = 0.04 m (the thesis's)" if ctx.args.full else
                                                     "dx = 0.08 m (coarse; the thesis uses 0.04 m)"))
    return rows, text


# The resolutions of the convergence study: dx [m], the case (coarse or full) and the overrides.
# dx = 0.02 m keeps the thesis's Courant number (dt halved with dx) and the same 4 m x 2 m block.
CONVERGENCE_LEVELS = [
    (0.08, "coarse", ()),
    (0.04, "full", ()),
    (0.02, "full", ("dx=0.02", "block[0].count=[200,100]", "time.dt=7.5e-6")),
]
CONVERGENCE_INSIDE_ORIGIN = {0.02: "block[0].origin=[0.01,0.01]"}  # node-centred: half a dx in


def study_collapse_convergence(ctx):
    """The cohesive collapse of every method at dx = 0.08 and 0.04 m (and 0.02 m with --finest):
    how far front height, run-out and stop time move with the resolution."""
    plt = pyplot()
    levels = [lv for lv in CONVERGENCE_LEVELS if lv[0] >= 0.04 or ctx.args.finest]
    methods = ctx.args.convergence_methods.split(",") if ctx.args.convergence_methods else list(COLLAPSE_VARIANTS)
    rows = []
    fig, ax = plt.subplots(figsize=(6, 3.6))
    for method in methods:
        coarse, full, base_sets, label = COLLAPSE_VARIANTS[method]
        results = []
        for dx, which, sets in levels:
            extra = tuple(sets)
            if method.startswith("sp") and dx in CONVERGENCE_INSIDE_ORIGIN:
                extra += (CONVERGENCE_INSIDE_ORIGIN[dx],)
            # At dx = 0.04 m the run of the cohesive-collapse study itself (same name, so --reuse finds it).
            name = "collapse_" + method + ("" if which == "full" and not extra else "_dx%g" % dx)
            out = ctx.run_case(coarse if which == "coarse" else full, name, base_sets + extra)
            results.append((dx, collapse_measures(out, dx)))
        for dx, c in results:
            rows.append(Row("%s, dx = %g m: front height, run-out, height at the left wall [m]; stop time [s]" % (
                label, dx), "%.3f, %.3f, %.3f; %s" % (c["height"], c["runout"], c["wall_height"], "%.2f" % c["stop"]
                                                      if c["stop"] else "not stopped by %.1f s" % c["t_end"]),
                "-", "thesis 5.5.1 runs at dx = 0.04 m only", None))
        changes = [(results[k][0], results[k + 1][0], results[k + 1][1]["height"] - results[k][1]["height"],
                    results[k + 1][1]["runout"] - results[k][1]["runout"]) for k in range(len(results) - 1)]
        for coarse_dx, fine_dx, dh, dr in changes:
            rows.append(Row("%s: change from dx = %g to %g m: front height, run-out [m]" % (label, coarse_dx, fine_dx),
                            "%+.3f, %+.3f" % (dh, dr), "-", "convergence (no reference)", None))
        if len(changes) >= 2:  # three levels: does the change shrink as dx halves?
            shrinks = abs(changes[1][2]) < abs(changes[0][2])
            rows.append(Row("%s: front height changes less from 0.04 to 0.02 m than from 0.08 to 0.04 m" % label,
                            "%.3f against %.3f" % (abs(changes[1][2]), abs(changes[0][2])), "yes (converging)",
                            "convergence", "smaller", shrinks))
        ax.plot([dx for dx, _ in results], [c["height"] for _, c in results], "o-", label=label)
    ax.set_xscale("log")
    ctx.save_figure(fig, ax, "dx [m]", "front height [m]", "Cohesive collapse: front height against dx",
                    "collapse_convergence.png")
    text = ("The cohesive collapse of the previous sections at each resolution, every method with its bundled "
            "set-up: dx = 0.08 m (the coarse cases, dt = 1e-4 s), 0.04 m (the thesis's, dt = 1.5e-5 s)%s. The "
            "thesis reports dx = 0.04 m only, so there is no reference: the rows say how far each measure moves "
            "when dx halves.\n\n![front height against dx](validation/collapse_convergence.png)" %
            (" and 0.02 m (dt = 7.5e-6 s, 20,000 nodes)" if ctx.args.finest else
             "; 0.02 m is run with `--finest` (about 8x the cost of 0.04 m)"))
    return rows, text


def study_collapse_sensitivity(ctx):
    """What moves the cohesive collapse's front: the time step, a gravity ramp, continuity density,
    a K0 start (Standard SPH + AS); the time step also for inside SP2 and outside IIB."""
    dx = 0.04 if ctx.args.full else 0.08
    dt = 1.5e-5 if ctx.args.full else 1e-4
    other_dt = 5e-5  # the second step; coarse: half the bundled 1e-4, full: above the thesis's 1.5e-5
    time_step = ("dt = %g s" % other_dt, ("time.dt=%g" % other_dt,), "time-step convergence")
    as_bundled = ("as bundled (dt = %g s, full gravity from t = 0, constant density)" % dt, (), "-")
    methods = [
        ("std_as", [as_bundled, time_step,
                    ("gravity ramped over 0.5 s", ("gravity.ramp_time=0.5",),
                     "thesis 5.5.1: Bui's later stop (2 s), perhaps damping such as a gravity ramp"),
                    ("continuity density", ('method.density="continuity"',),
                     "thesis 5.5.1: density 'has little effect'"),
                    ("K0 geostatic initial stress (Jaky: K0 = 1 - sin phi = 0.577)", ("initial_stress.state=geostatic",),
                     "the usual geotechnical start (at rest before the wall is removed)")]),
        ("sp2", [as_bundled, time_step]),
        ("iib", [as_bundled, time_step]),
    ]
    rows = []
    for method, variants in methods:
        coarse, full, base_sets, label = COLLAPSE_VARIANTS[method]
        case = full if ctx.args.full else coarse
        base = None
        for name, sets, source in variants:
            out = ctx.run_case(case, "collapse_" + method + ("" if not sets else "_" + re.sub(r"\W+", "_", sets[0])),
                               base_sets + sets)
            c = collapse_measures(out, dx)
            height, stop = c["height"], c["stop"]
            values = (height, c["runout"], stop)
            if base is None:
                base = values
            delta = "" if values is base else " (%+.3f m, %+.3f m)" % (height - base[0], c["runout"] - base[1])
            rows.append(Row("%s, %s: front height, run-out [m]; stop time [s]" % (label, name),
                            "%.3f, %.3f%s; %s" % (height, c["runout"], delta, "%.2f" % stop if stop else "not stopped"),
                            "-", source, None))
    text = ("Standard SPH + artificial stress (the thesis's comparison for Bui et al.), %s, one change at a time "
            "against the bundled set-up; the differences to it in brackets. The thesis finds its material "
            "deforming faster than Bui's and names RK4 against leapfrog, or extra damping such as a gravity ramp, "
            "as possible causes; it says continuity density has little effect. The K0 start (`[initial_stress]`, "
            "docs/case-format.md) puts the block at rest under full gravity before the wall goes, instead of "
            "stress-free. The time step is also varied for inside SP2 and outside IIB. Not yet run: dx = 0.02 m "
            "(`--full` runs dx = 0.04 m only; at 2 cores a dx = 0.02 m run would take about 8x a dx = 0.04 one)."
            % ("dx = 0.04 m" if ctx.args.full else "dx = 0.08 m (coarse)"))
    return rows, text

LOCALISATION_DX = 0.0125  # the thesis's spacing (41 x 81 nodes); there is no coarser version
MOVING = ("method.update_positions=true", "method.h_over_dx=1.2")
LOCALISATION_RUNS = [
    # (group, label, case, overrides)
    ("fixed", "Standard SPH", "strain_localisation_std", ()),
    ("fixed", "SP1", "strain_localisation", ()),
    ("fixed", "SP2", "strain_localisation", ("stress_points.configuration=SP2",)),
    ("fixed", "SP3", "strain_localisation", ("stress_points.configuration=SP3",)),
    ("fixed", "SP2 reflected", "strain_localisation", ("stress_points.configuration=SP2_reflected",)),
    ("fixed", "SP4", "strain_localisation", ("stress_points.configuration=SP4",)),
    ("moving", "Standard SPH + AV (alpha = beta = 1)", "strain_localisation_std",
     MOVING + ("method.artificial_viscosity.alpha=1", "method.artificial_viscosity.beta=1")),
    ("moving", "SP1", "strain_localisation", MOVING),
    ("moving", "SP2", "strain_localisation", MOVING + ("stress_points.configuration=SP2",)),
    ("moving", "SP3", "strain_localisation", MOVING + ("stress_points.configuration=SP3",)),
    ("free", "SP1", "strain_localisation_free_sides", ()),
    ("free", "SP2", "strain_localisation_free_sides", ("stress_points.configuration=SP2",)),
    ("free", "SP3", "strain_localisation_free_sides", ("stress_points.configuration=SP3",)),
    ("free", "SP2 reflected", "strain_localisation_free_sides", ("stress_points.configuration=SP2_reflected",)),
    ("free", "SP4", "strain_localisation_free_sides", ("stress_points.configuration=SP4",)),
]
LOCALISATION_GROUPS = {
    "fixed": "symmetry, positions fixed, h = dx, t = 0.02 s (Figs. 5.11-5.13)",
    "moving": "symmetry, positions updated, h = 1.2 dx, t = 0.02 s (Fig. 5.14)",
    "free": "both sides free, load removed at 0.02 s, positions updated, h = 1.2 dx, t = 0.035 s (Fig. 5.16)",
}


def final_nodes(out):
    """Positions and plastic strain of the nodes in the last frame of output.h5."""
    import h5py

    with h5py.File(os.path.join(out, "output.h5"), "r") as f:
        frame = f["frames"][sorted(f["frames"].keys())[-1]]["nodes"]
        x = frame["position"][:]
        return x[:, 0], x[:, 1], frame["plastic_strain"][:, 0]


def describe_band(band):
    return "%.1f deg (%d rows, ridge RMS %.1f mm, median eps_p %.3g)" % (band.angle, band.rows, 1e3 * band.rms,
                                                                          band.strength)


def study_strain_localisation(ctx):
    """Section 5.4: shear-band angles and where the bands meet, fitted to the plastic-strain field."""
    import shear_bands

    plt = pyplot()
    dx = LOCALISATION_DX
    rows, fits = [], []

    def straight_band(x, y, e, y_range, x_range):
        # A band spans at least 10 rows (0.125 m) of the window and is straight within dx.
        band = shear_bands.fit_band(x, y, e, y_range, x_range, dx, min_rows=10)
        if band is None or band.rms > dx:
            return None
        band.window = y_range  # drawn over its window only
        return band

    for group, label, case, sets in LOCALISATION_RUNS:
        name = "localisation_%s_%s" % (group, re.sub(r"\W+", "_", label).strip("_"))
        out = ctx.run_case(case, name, sets)
        x, y, e = final_nodes(out)
        tag = "%s, %s" % ({"fixed": "fixed", "moving": "moving", "free": "free sides"}[group], label)
        if group in ("fixed", "moving"):
            lower = straight_band(x, y, e, (0.1, 0.4), (dx, 0.5 - 2 * dx))
            upper = straight_band(x, y, e, (0.6, 0.9), (dx, 0.5 - 2 * dx))
            bands = [b for b in (lower, upper) if b]
            for which, band, start in (("lower", lower, "(0.5, 0)"), ("upper", upper, "(0.5, 1)")):
                asserted = group == "fixed" and label == "SP1"
                rows.append(Row("%s: %s band (from %s), inclination" % (tag, which, start),
                                describe_band(band) if band else "no straight band",
                                "45 deg" + (" (thesis: SP1 and Standard SPH about 45, SP2 and SP3 visibly different)"
                                            if group == "fixed" else ""),
                                "Sluys (1992) plane strain; thesis 5.4", "+-5 deg" if asserted else None,
                                (band is not None and abs(band.angle - 45) <= 5) if asserted else None))
            meet = shear_bands.intersection(lower, upper) if lower and upper else None
            reach = ", ".join("%s reaches x = 0 at y = %.3f m" % (w, b.y_at(0.0))
                              for w, b in (("lower", lower), ("upper", upper)) if b)
            asserted = group == "fixed" and label == "SP1"
            rows.append(Row("%s: where the bands meet [m]" % tag,
                            ("(%.3f, %.3f); %s" % (meet[0], meet[1], reach)) if meet else (reach or "-"),
                            "(0, 0.5)", "thesis 5.4 (45 deg bands meet half way along the symmetry line)",
                            "+-0.05 m (4 dx)" if asserted else None,
                            (meet is not None and math.hypot(meet[0], meet[1] - 0.5) <= 0.05) if asserted else None))
            side = e[(x >= 0.5 - 0.5 * dx) & (y >= 0.15) & (y <= 0.85)]
            ref = max([b.strength for b in bands], default=float("nan"))
            rows.append(Row("%s: largest eps_p on the free side (x = 0.5, 0.15 <= y <= 0.85) / band's" % tag,
                            "%.3g / %.3g" % (side.max(), ref), "small for Stress-Particle SPH; Standard SPH "
                            "'excessive plastic strain at the right boundary'", "thesis 5.4", None))
        else:
            bands = []
            for half, y_range in (("lower", (0.05, 0.45)), ("upper", (0.55, 0.95))):
                left = straight_band(x, y, e, y_range, (dx, 0.25))
                right = straight_band(x, y, e, y_range, (0.25, 0.5 - dx))
                bands += [b for b in (left, right) if b]
                cross = shear_bands.intersection(left, right) if left and right else None
                rows.append(Row("%s: %s half, bands (left; right) and their crossing [m]" % (tag, half),
                                "%s; %s%s" % (describe_band(left) if left else "none", describe_band(right) if right
                                              else "none", "; cross at (%.3f, %.3f)" % cross if cross else ""),
                                "lower half: two bands from the bottom corners, 45 deg only with SP1 (cross at "
                                "(0.25, 0.25)); SP3 lower; SP2 two different angles; SP4 equal, below 45",
                                "thesis 5.4, Fig. 5.16", None))
        fits.append((group, label, x, y, e, bands))
    # One panel per run: the plastic strain with the fitted lines.
    fig, axes = plt.subplots(3, 6, figsize=(13, 8.2))
    col = {"fixed": 0, "moving": 0, "free": 0}
    for group, label, x, y, e, bands in fits:
        r = {"fixed": 0, "moving": 1, "free": 2}[group]
        ax = axes[r][col[group]]
        col[group] += 1
        # A power-law colour scale, so that bands 50 times weaker than the strongest still show.
        from matplotlib.colors import PowerNorm

        ax.scatter(x, y, c=e, s=1.2, cmap="viridis", norm=PowerNorm(0.35, vmin=0, vmax=max(float(e.max()), 1e-12)))
        for b in bands:
            ax.plot([b.x_at(v) for v in b.window], list(b.window), "r-", lw=0.9)
        ax.set_xlim(-0.02, 0.52)
        ax.set_ylim(-0.02, 1.04)
        ax.set_aspect("equal")
        ax.set_xticks([0, 0.25, 0.5])
        ax.set_title("%s\n%s" % (group, label), fontsize=7)
        ax.tick_params(labelsize=6)
    for r in range(3):
        for c in range({0: col["fixed"], 1: col["moving"], 2: col["free"]}[r], 6):
            axes[r][c].axis("off")
    fig.suptitle("Strain localisation: plastic strain at the end (colour ~ eps_p^0.35), fitted band lines (red)",
                 fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(ctx.figures, "strain_localisation_bands.png"), dpi=110)
    plt.close(fig)
    text = ("Thesis Section 5.4 (after Mabssout & Herreros 2013): half of a 1 m square sample pulled at its top, "
            "Perzyna / von Mises with linear softening (Table 5.2), 41 x 81 nodes, dx = 0.0125 m, dt = 1e-5 s, no AV "
            "unless stated; the thesis's own resolution (coarse and full modes are the same). Cases: "
            "`cases/strain_localisation.toml` (Stress-Particle), `_std.toml`, `_free_sides.toml`. Our choices where "
            "the thesis is silent or its set-up fails here (each explained in the case files): "
            "nu = 0.3; the base fixed; the top pulled at 0.5 m/s (the round value at which the first plastic "
            "strain appears at the bottom-right corner, as the thesis describes; at 0.75 m/s and above the whole "
            "base yields first); **no CSPM** (with the thesis's CSPM the free side grows an odd-even velocity mode "
            "that diverges even for an elastic sample, at t = 6.4 ms with Standard SPH and 7.4 ms with SP1); and a "
            "**residual strength of 2.5e4 Pa** (5 %% of Y0): the thesis's softening to zero strength makes the "
            "overstress relax at the rate 3 G gamma / f_c, which RK4 at dt = 1e-5 s follows only while "
            "f_c >= 1.66e4 Pa; without a floor every run diverges where a point has fully softened (rows below). "
            "Bands are fitted, not read by eye (`tools/shear_bands.py`): per row of nodes the x of the largest "
            "plastic strain (parabola-refined), rows weaker than 30 %% of the strongest left out, a least-squares "
            "line through the rest, refitted without ridge points farther than 2 dx from it (rows that peak on a "
            "crossing band); a band counts when at least 10 rows (0.125 m) remain and their ridge is straight "
            "within dx (RMS). Windows: lower band "
            "0.1 <= y <= 0.4, upper band 0.6 <= y <= 0.9, x from dx to 0.5 - 2 dx (the free side's own strain "
            "excluded); free sides: each half of the sample split at x = 0.25. The square lattice has lines at "
            "45 deg, which favours that angle (the mesh alignment the thesis discusses for SP2/SP4).\n\n"
            "What we find. Symmetry variant: SP1 gives both bands at 45 +- 2 deg; the lower band reaches the "
            "symmetry line at y = 0.50 m, the upper band (from the top-right corner, where the pulled top meets "
            "the free side) about 0.07 m higher, so the two lines cross just outside the sample near (-0.03, "
            "0.53). SP2 and SP4 are close to SP1, not 'visibly different'; SP3 loses the lower band; Standard SPH "
            "(no AV) puts plastic strain along the free side, as the thesis says (its free-side strain exceeds "
            "its band's). With moving positions the Stress-Particle bands persist; Standard SPH needs AV, which "
            "leaves horizontal stripes and no band at all (the thesis's artificial shear strength, which it "
            "finds to suppress the upper band only). Free sides: the two bands from the bottom corners appear at "
            "44-48 deg and cross at (0.25, 0.23-0.24), as the thesis describes, but weakly (eps_p about "
            "0.006): once the load is removed at 0.02 s the sample's momentum drives much stronger bands (eps_p "
            "0.3) from the top corners, which the thesis's Fig. 5.16 does not show. SP2 and SP2 reflected are "
            "exact mirror images (every angle swaps sides), the anti-symmetry the thesis reports.\n\n"
            "![bands](validation/strain_localisation_bands.png)")
    # Without the residual strength (the thesis's model): when and where it blows up.
    for label, case in (("Standard SPH", "strain_localisation_std"), ("SP1", "strain_localisation")):
        out = ctx.run_case(case, "localisation_no_residual_" + label.split()[0], (
            "material.residual_yield_stress=0", "time.force_dt=true"), allow_diverged=True)
        sm = summary(out)
        rows.append(Row("fixed, %s, no residual strength (softening to zero, the thesis's Eq. (3.27)): run" % label,
                        "%s at t = %.4f s" % (sm["status"], sm["final_time"]), "runs to 0.02 s", "thesis 5.4", None))
    return rows, text


def study_slopes_and_patch(ctx):
    """Section 5.3's slopes (lithostatic stress, failure time / FoS) and the Stress-Particle patch test."""
    rows = []
    rho_g = 2000 * 9.81
    for sp in ("SP1", "SP2", "SP3"):
        out = ctx.run_case("slope_elastic_sp", "slope_elastic_" + sp, ('stress_points.configuration="%s"' % sp,))
        m = summary(out)["metrics"]
        for probe, y in (("syy_x0_y7p5", 7.5), ("syy_x0_y5", 5.0), ("syy_x0_y2p5", 2.5)):
            ref = -rho_g * (10 - y)
            got = m["probe.%s.final" % probe]
            rows.append(Row("elastic slope, %s: sigma_yy at (0, %g) [kPa]" % (sp, y), "%.1f (%+.1f %%)" % (
                got / 1e3, 100 * (got - ref) / abs(ref)), "%.1f" % (ref / 1e3), "lithostatic -rho g (10 - y)",
                "+-5 %", abs(got - ref) <= 0.05 * abs(ref)))
        rows.append(Row("elastic slope, %s: sigma_yy roughness / rho g H" % sp, "%.2f %%" % (
            100 * m["syy_roughness"] / (rho_g * 10)), "smooth (thesis Figs. 5.4-5.5)", "thesis 5.3.1", "< 1.5 %",
            m["syy_roughness"] < 0.015 * rho_g * 10))
    out = ctx.run_case("slope_elastic_std", "slope_elastic_std")
    rows.append(Row("elastic slope, Standard SPH (h = 0.8 dx): sigma_yy roughness / rho g H", "%.2f %%" % (
        100 * summary(out)["metrics"]["syy_roughness"] / (rho_g * 10)),
        "singular, zero-energy modes", "thesis 5.3.1, Fig. 5.4", None))
    for label, case, sets in (("SP1", "slope_viscoplastic_sp", ('stress_points.configuration="SP1"',)),
                              ("SP2", "slope_viscoplastic_sp", ()),
                              ("SP3", "slope_viscoplastic_sp", ('stress_points.configuration="SP3"',)),
                              ("Standard SPH (h = 0.8 dx)", "slope_viscoplastic_std", ())):
        out = ctx.run_case(case, "slope_viscoplastic_" + label.split()[0], sets)
        t_fail = summary(out)["metrics"]["probe.eps_p_x1_y10.first_nonzero_time"]
        fos = (1 - 0.1 * t_fail) * 2e5 / (math.sqrt(3.0) * rho_g * 10)
        asserted = label.startswith("SP")
        rows.append(Row("viscoplastic slope, %s: failure (plastic strain at (1, 10)) [s]; FoS" % label,
                        "%.2f; %.3f" % (t_fail, fos), "5.58 s, 0.26 (Blanc 2011); 0.25 (Taylor 1937)",
                        "thesis 5.3.2, Eq. (5.2)", "FoS +-0.02" if asserted else None,
                        abs(fos - 0.255) <= 0.02 if asserted else None))
    binary = os.path.join(ctx.args.build, "tests", "TestStressParticlePatch")
    report = os.path.join(ctx.work, "patch_test.json")
    proc = subprocess.run([binary, "--gtest_output=json:" + report], capture_output=True, text=True, env=TEST_ENV)
    tests = [t for suite in json.load(open(report))["testsuites"] for t in suite["testsuite"]]
    passed = sum(1 for t in tests if not t.get("failures"))
    worst = {}
    for line in proc.stdout.splitlines():
        f = line.split()
        if len(f) == 7 and f[2:6] == ["worst", "relative", "gradient", "error"]:
            worst.setdefault(f[0], []).append((f[1], float(f[6])))
    for method, values in sorted(worst.items()):
        name, value = max(values, key=lambda v: v[1])
        rows.append(Row("patch test, %s transfer + CSPM: worst relative velocity-gradient error (12 configurations)"
                        % method, "%.1e (%s)" % (value, name), "0 (exact for a linear field)",
                        "Eq. (4.153) with CSPM", "1e-4 (Shepard), 5e-3 (Average)",
                        value < (1e-4 if method == "shepard" else 5e-3)))
    rows.append(Row("tests of TestStressParticlePatch passing (MLS exact to 1e-12 everywhere)", "%d / %d" % (
        passed, len(tests)), "all", "tests/TestStressParticlePatch.cpp", "all",
        passed == len(tests) and proc.returncode == 0))
    text = ("Thesis Section 5.3 (Blanc 2011 set-up): a 10 m vertical slope, 21 x 21 nodes (dx = 0.5 m), symmetry "
            "on the left, the bundled cases `slope_elastic_sp` / `_std` (gravity ramped over 1 s, damping "
            "50 1/s, h = 0.8 dx, t = 2 s) and `slope_viscoplastic_sp` / `_std` (Perzyna, Y = (1 - 0.1 t) Y0; "
            "failure = the first plastic strain at the node (1, 10), FoS = Y_f / (sqrt(3) rho g H), Eq. (5.2)). "
            "The patch test (`tests/TestStressParticlePatch.cpp`): a linear velocity field on a uniform "
            "lattice, every inside and outside configuration, the velocity gradient on interior stress-points "
            "against the exact one. At h = 0.8 dx our Standard SPH shows no zero-energy singularities in the "
            "elastic slope (the thesis's does); at h = dx it blows up (`TestStressParticleSlopes`).")
    return rows, text


def water_study(case_coarse, case_full, script, args_coarse, args_full, about):
    def study(ctx):
        out = ctx.run_case(case_full if ctx.args.full else case_coarse, os.path.basename(script)[:-3])
        script_args = args_full if ctx.args.full else args_coarse
        proc = subprocess.run([sys.executable, os.path.join(ROOT, "tests", "water", script), out, *script_args],
                              capture_output=True, text=True)
        lines = [l for l in proc.stdout.splitlines() if l.strip() and l.strip() not in ("PASS", "FAIL")]
        rows = [Row("checks of `tests/water/%s`" % script, "exit %d" % proc.returncode, "exit 0", about, "all",
                    proc.returncode == 0)]
        text = "%s\n\n```\n%s\n```" % (about, "\n".join(lines[-25:]))
        return rows, text

    return study


def debris_flow_geometry(full):
    """check_debris_flow.py's arguments for the coarse or full cases (their header comments)."""
    dx = 0.00125 if full else 0.01
    args = ["--dx", str(dx), "--h", str(1.2 * dx), "--gravity", "5.0525", "-8.4089", "--gate-x", "0.24",
            "--gate-time", "2.0", "--bed-end", "2.15", "--surface", "0", "0.0395", "--window", "1.317", "1.367",
            "--tolerance", "0.02"]
    if not full:
        args += ["--soil-block", "24", "15", "0", "0", "0.24", "0.14422"]
    return args


def study_debris_flow(ctx):
    """The lock-gate debris flow on the 31 degree flume (thesis 8.5.3): variant (a) without drag,
    (b) with the quadratic drag, each with a Standard SPH and a Stress-Particle (outside IIB) soil."""
    full = ctx.args.full
    geometry = debris_flow_geometry(full)
    script = os.path.join(ROOT, "tests", "water", "check_debris_flow.py")
    rows, logs = [], []
    number = r"([-+]?[0-9.]+(?:e[-+]?[0-9]+)?)"
    for soil, suffix in (("Standard SPH soil", ""), ("outside IIB soil", "_sp")):
        outs = {}
        for variant in ("a", "b"):
            case = "debris_flow_%s%s%s" % ("" if full else "coarse_", variant, suffix)
            outs[variant] = ctx.run_case(case, "debris_%s%s" % (variant, suffix))
            extra = ["--compare", outs["a"], "--closer-than-compared"] if variant == "b" else []
            proc = subprocess.run([sys.executable, script, outs[variant], *geometry, *extra], capture_output=True,
                                  text=True)
            text = proc.stdout
            logs.append("== %s, variant (%s)\n%s" % (soil, variant, text.strip()))
            label = "%s, (%s) %s" % (soil, variant, "no drag" if variant == "a" else "quadratic drag")
            what = ("settled hydrostatic p_w within 2 %, at rest behind the gate; walls hold; kinetic energy <= "
                    "potential energy released (+2 %); soil reaches the camera window" +
                    ("; the drag keeps the water front nearer the soil front than (a) does" if variant == "b" else ""))
            rows.append(Row(label + ": `tests/water/check_debris_flow.py`", "exit %d" % proc.returncode, "exit 0",
                            "analytic (hydrostatics, energy balance): " + what, "all", proc.returncode == 0))
            hydro = re.search(r"max \|error\| %s %%" % number, text)
            energy = re.search(r"kinetic energy at most %s %%" % number, text)
            arrival = re.search(r"soil arrives at t = %s s, water at %s s \(%s and %s s after the release\)"
                                % ((number,) * 4), text)
            peak = re.search(r"peak soil u_x: %s m/s anywhere \(pit included\), %s m/s in the window" % (number, number),
                             text)
            rows.append(Row(label + ": settled p_w, largest error [% of rho_w g H]; KE / PE released, peak [%]",
                            "%s; %s" % (hydro.group(1) if hydro else "-", energy.group(1) if energy else "-"),
                            "0; <= 100 (asserted above within 2 % and 102 %)", "analytic", None))
            if arrival:
                after = float(arrival.group(3))
                rows.append(Row(label + ": soil front at the camera window (1.102 m past the gate) [s after the "
                                "release, to the frame interval of 0.05 s]; mean front speed [m/s]",
                                "%.3f; %.2f" % (after, 1.102 / after),
                                "front 1-1.2 m/s; Run 1 reached the camera 0.43 s after its trigger",
                                "experiment (thesis Ch. 7; the gate's sync with the camera is uncertain)", None))
            if peak:
                rows.append(Row(label + ": peak soil u_x in the window [m/s]", peak.group(2),
                                "thesis about 3 (dx = 1.25 mm); experiment about 1.2",
                                "thesis 8.5.3 [L2975]", None))
    text = ("The lock-gate debris flow of thesis Section 8.5.3 (Table 8.2) on the 31 degree flume, run the thesis's "
            "way (gravity ramped over 1 s, the gate held to 2 s, then 1.5 s of flow), %s. The asserted checks are "
            "physics with analytic references (`tests/water/check_debris_flow.py`); the thesis's and the "
            "experiment's velocities are reported beside ours, not asserted: the thesis's own model reaches "
            "about 3 m/s against the experiment's 1.2 m/s, and our reservoir is our reading of its figures "
            "(docs/two-phase.md).\n\n```\n%s\n```" % (
                "at the thesis's dx = 1.25 mm" if full else "coarse (dx = 10 mm; the thesis: 1.25 mm)",
                "\n".join(logs)))
    return rows, text


def study_cspm_free_side(ctx):
    """Why CSPM diverges at a free side: spsph's growing odd-even mode against the eigenvalues of
    the linearised equations (tools/cspm_modes.py), on the same lattice and conditions."""
    import numpy as np
    import cspm_modes

    case = os.path.join(ROOT, "tests", "data", "cases", "cspm_free_side_elastic.toml")
    out = ctx.run_case(case, "cspm_free_side_elastic", allow_diverged=True)
    rows_csv = list(csv.DictReader(open(os.path.join(out, "probes.csv"))))
    t = np.array([float(r["time"]) for r in rows_csv])
    mode = np.array([max(abs(float(r["ux_a"]) - float(r["ux_b"])), abs(float(r["uy_a"]) - float(r["uy_b"]))) / 2
                     for r in rows_csv])
    # The exponential phase: from 1 m/s (the pull's own response is 0.1-0.3 m/s) to 100 m/s.
    start = int(np.flatnonzero(mode >= 1.0)[0]) if (mode >= 1.0).any() else len(t)
    end = int(np.flatnonzero(mode > 100.0)[0]) if (mode > 100.0).any() else len(t)
    c_over_dx = math.sqrt(8e7 / 2000.0) / 0.0125  # c_bar / dx of the case
    measured = np.polyfit(t[start:end], np.log(mode[start:end]), 1)[0] / c_over_dx if end - start > 20 else float("nan")
    predicted = {label: cspm_modes.largest_growth(9, 25, 1.0, cg, cd)[0] for label, cg, cd in cspm_modes.VARIANTS}
    both = cspm_modes.VARIANTS[1][0]
    rows = [Row("linearised equations, %s: largest growth rate [c_bar / dx]" % label, "%.4f" % rate, "-",
                "eigenvalues (tools/cspm_modes.py)", None) for label, rate in predicted.items()]
    rows.append(Row("spsph, CSPM both: growth rate of the free side's odd-even mode [c_bar / dx] (fit of "
                    "log amplitude from 1 to 100 m/s)", "%.4f" % measured, "%.4f" % predicted[both],
                    "eigenvalues of the same lattice (tools/cspm_modes.py)", "+-10 %",
                    abs(measured - predicted[both]) <= 0.1 * predicted[both]))
    status = summary(out)
    rows.append(Row("spsph, CSPM both: the elastic sample diverges at [s]", "%.4f" % status["final_time"] if
                    status.get("status") == "diverged" else "did not diverge (%s)" % status.get("status"), "-",
                    "-", None))
    text = ("Why the strain-localisation sample runs without the thesis's CSPM (Section 5.4 above). With "
            "positions fixed and an elastic material the semi-discrete equations are linear, du/dt = D sigma, "
            "dsigma/dt = C G u; `tools/cspm_modes.py` builds D and G from the pair sums in numpy (independently "
            "of spsph's kernels, the cubic spline written out, the face nodes' half volumes) and finds their "
            "eigenvalues on a 9 x 25 lattice with the sample's conditions (base fixed, symmetry side, free side "
            "at zero traction, pulled top). The plain form (Eqs. (4.18), (4.37)) makes D the negative adjoint "
            "of G, and with the free side's tractions held it grows only weakly; CSPM's corrected gradient and "
            "difference-form divergence (Section 4.6) break that symmetry at the free side and grow an "
            "odd-even mode of the free side's nodes without oscillation (a negative stiffness). spsph's elastic "
            "sample (`tests/data/cases/cspm_free_side_elastic.toml`, CSPM on) grows at that rate and diverges: "
            "the instability is the discretisation's, not a defect of our implementation. (Checked by hand on "
            "2026-12-21: one RK4 step of the numpy model from a velocity pulse at the free side matched "
            "spsph's to 1e-4 relative, the rest being the Jaumann term the linear model leaves out.) The thesis reports no such growth; "
            "its sample's exact conditions are not given (Fig. 5.9 is an image).")
    return rows, text


STUDIES = [
    ("bar_1d", "1D elastic bar (thesis 5.2, Fig. 5.1)", study_bar),
    ("material_point_paths", "Material points along strain paths (RK4, return, Jaumann)", study_material_point_paths),
    ("collapse_cohesive", "Cohesive soil collapse (thesis 5.5.1, 6.3)", study_collapse_cohesive),
    ("collapse_sensitivity", "Cohesive collapse: what moves the front", study_collapse_sensitivity),
    ("collapse_convergence", "Cohesive collapse: convergence in dx (--full only)", study_collapse_convergence),
    ("slopes_and_patch", "Vertical slopes (thesis 5.3) and the patch test", study_slopes_and_patch),
    ("strain_localisation", "Strain localisation with softening (thesis 5.4)", study_strain_localisation),
    ("cspm_free_side", "CSPM at a free side: the growing mode against the linearised equations", study_cspm_free_side),
    ("water_tank_hydrostatic", "Hydrostatic tank (analytic)",
     water_study("water_tank_hydrostatic", "water_tank_hydrostatic", "check_hydrostatic.py", [], [],
                 "Still water after a gravity ramp: p_w = rho_w g (H - y) at every interior node (analytic).")),
    ("water_column", "Water column collapse vs Martin & Moyce (1952)",
     water_study("water_column_coarse", "water_column", "check_water_column.py", ["--dx", "0.04"], ["--dx", "0.01"],
                 "Surge front and residual height against Martin & Moyce's Table 2 and Koshizuka & Oka (1996), "
                 "dimensionless (published experiments).")),
    ("submerged_soil", "Submerged elastic soil (thesis Eqs. (8.57)-(8.58))",
     water_study("submerged_soil", "submerged_soil", "check_submerged_soil.py", ["--dx", "0.2"], ["--dx", "0.2"],
                 "Pore pressure and effective stress of a soil layer under water against the analytic profiles "
                 "(Stress-Particle soil, the thesis's dx = 0.2 m).")),
    ("debris_flow", "Debris flow on the 31 degree flume (thesis 8.5.3)", study_debris_flow),
]


FULL_ONLY = {"collapse_convergence"}  # studies that need more than one resolution


def machine():
    cpu = "unknown CPU"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return "%s, %d cores (%s), %s" % (platform.node() or "host", os.cpu_count() or 0, cpu, platform.platform())


def commit():
    try:
        rev = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True,
                             text=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", ROOT, "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True).stdout.strip()
        return rev + (" (with uncommitted changes)" if dirty else "")
    except OSError:
        return "unknown"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--full", action="store_true", help="the thesis's resolutions (hours)")
    ap.add_argument("--only", default="", help="comma-separated study ids: " + ", ".join(s[0] for s in STUDIES))
    ap.add_argument("--build", default=os.path.join(ROOT, "build", "openmp"), help="built tree (default build/openmp)")
    ap.add_argument("--work", default=None,
                    help="run directory (default BUILD/validation-work, with --full BUILD/validation-work-full)")
    ap.add_argument("--doc", default=None,
                    help="document to write (default docs/validation.md, with --full docs/validation-full.md)")
    ap.add_argument("--finest", action="store_true", help="with --full: the convergence study also at dx = 0.02 m")
    ap.add_argument("--convergence-methods", default="",
                    help="the convergence study's methods, comma-separated (default all: %s)" %
                    ", ".join(COLLAPSE_VARIANTS))
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--check", action="store_true", help="exit 1 when any study fails")
    ap.add_argument("--reuse", action="store_true",
                    help="reuse a completed run in --work of the same case, overrides and spsph binary, "
                    "and continue a stopped one from its checkpoint")
    args = ap.parse_args()
    # The full mode's runs go to their own directory: the same run names hold other resolutions.
    args.work = args.work or os.path.join(args.build, "validation-work-full" if args.full else "validation-work")
    args.doc = args.doc or os.path.join(ROOT, "docs", "validation-full.md" if args.full else "validation.md")
    if args.finest and not args.full:
        ap.error("--finest: only with --full")
    for m in [m for m in args.convergence_methods.split(",") if m]:
        if m not in COLLAPSE_VARIANTS:
            ap.error("--convergence-methods: unknown method '%s' (known: %s)" % (m, ", ".join(COLLAPSE_VARIANTS)))
    known = {s[0] for s in STUDIES}
    only = [s for s in args.only.split(",") if s]
    for s in only:
        if s not in known:
            ap.error("--only: unknown study '%s' (known: %s)" % (s, ", ".join(sorted(known))))
    try:
        import h5py, matplotlib, numpy  # noqa: F401  (the studies' checks and plots)
    except ImportError as e:
        print("validate_all.py: skipped: %s (Debian's python3-h5py, python3-matplotlib)" % e)
        return 77
    if not os.access(os.path.join(args.build, "apps", "spsph"), os.X_OK):
        ap.error("--build: no spsph app in %s (build the project first)" % args.build)
    ctx = Context(args)
    started = time.time()
    sections, failed, known = [], [], 0
    for sid, title, fn in STUDIES:
        if (only and sid not in only) or (sid in FULL_ONLY and not args.full):
            continue
        print("== %s" % sid, flush=True)
        t0 = time.time()
        try:
            rows, text = fn(ctx)
            text = text.replace("](validation/", "](%s/" % ctx.figure_folder)  # the figures' folder of this doc
        except Exception as e:  # a study that cannot run is a failure, reported as such
            rows, text = [Row("study ran", "no: %s" % str(e).splitlines()[0], "yes", "-", "yes", False)], ""
        mode = "full" if args.full else "coarse"
        for r in rows:
            r.known = r.known or known_disagreement(mode, sid, r.quantity)
        ok = not any(r.failed() for r in rows)
        known += sum(1 for r in rows if r.known and r.ok is False)
        if not ok:
            failed.append(sid)
        table = ["| quantity | measured | reference | source | tolerance | verdict |", "| --- | --- | --- | --- | --- | --- |"]
        for r in rows:
            table.append("| %s | %s | %s | %s | %s | %s |" % (r.quantity, r.measured, r.reference, r.source,
                                                              r.tolerance or "-", r.verdict()))
        sections.append("## %s\n\n**%s** (%.0f s)\n\n%s\n\n%s\n" % (title, "PASS" if ok else "FAIL", time.time() - t0,
                                                                 text, "\n".join(table)))
        print("   %s" % ("PASS" if ok else "FAIL"), flush=True)
    built = datetime.datetime.utcfromtimestamp(os.stat(ctx.spsph).st_mtime).strftime("%Y-%m-%d %H:%M")
    header = ("# Validation report\n\nGenerated by `tools/validate_all.py%s%s%s` (do not edit by hand) on %s UTC, "
              "commit %s (the runs: the spsph binary of --build, built %s UTC), %s mode, %d OpenMP threads, "
              "%.0f min in all, on %s\n\n%s\n" %
              (" --full" if args.full else "", " --reuse" if args.reuse else "",
               " --only " + ",".join(only) if only else "", datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M"), commit(),
               built,
               "full (thesis resolutions)" if args.full else "coarse", args.threads, (time.time() - started) / 60,
               machine() + "." + ctx.runs_record(),
               ("Studies failing: " + ", ".join(failed) if failed else "Every study passes.") +
               (" Known disagreements with the references (reported, not hidden): %d, marked **disagrees** below."
                % known if known else "")))
    with open(args.doc, "w") as f:
        f.write(header + "\n" + "\n".join(sections))
    print("wrote %s" % args.doc)
    return 1 if (args.check and failed) else 0


if __name__ == "__main__":
    sys.exit(main())
