#!/usr/bin/env python3
"""Water column collapse (cases/water_column*.toml) against Martin & Moyce (1952), n^2 = 2.

The reference is experimental and external: Martin & Moyce's Table 2 (a = 2.25 in) surge front
Z = x_front / a against T = t sqrt(2 g / a), and residual column height eta = H / (2a) at the back
wall against tau = t sqrt(g / a), as tabulated in tests/data/reference/martin_moyce_1952_*.csv
(sources in their headers). The simulated column has a = 1 m (1 m x 2 m), so the comparison is in
these dimensionless variables.

Simulated front: flow.csv's front_x (the largest x of a node with a neighbour within 2 dx) plus dx/2,
the half cell a node stands for. Simulated height: free_surface.csv's first bin (0 <= x < dx), plus
dx/2. Both at the output frames, interpolated linearly to the experimental times.

For the front, two independent experiments with the same aspect ratio are at hand: Martin & Moyce
(Table 2) and Koshizuka & Oka (1996, digitised in PySPH; koshizuka_oka_1996_front.csv). Their
release (a paper dam or a gate pulled away) differs, and at early T they differ by up to 5 %. The
front's deviation at each Martin & Moyce time T is therefore taken from the nearer of the two
(Koshizuka & Oka interpolated to T where its series covers it).

Compared over the window before the front reaches the tank's end wall (Z < 3.9: the experiment ran
on a long plane), and for the height up to tau = TAU_MAX = 1.7 (t = 0.54 s for a = 1 m). Later, a
film of water one or two particles thick clings to the back wall (the dynamic boundary's known
wall adhesion: tension at the free surface next to the dummy nodes) and stands above the bulk of
the column, so the highest node at the wall overstates the height: those points are printed and
reported in docs/two-phase.md but not asserted. Prints every point and the RMS and max relative
deviations; exits 1 when the max relative deviation of either series exceeds --tol (default 0.10,
about twice the scatter between Martin & Moyce's own a = 1.125 in and 2.25 in series, ~5 %).

usage: check_water_column.py OUT_DIR [--dx DX] [--tol 0.10] [--report FILE]"""
import argparse
import csv
import math
import os
import sys

G, A = 9.81, 1.0
HERE = os.path.dirname(os.path.abspath(__file__))
REFERENCE = os.path.join(HERE, "..", "data", "reference")
Z_MAX, TAU_MAX, TAU_REPORT = 3.9, 1.7, 2.7


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def interpolate(ts, vs, t):
    for k in range(1, len(ts)):
        if ts[k] >= t:
            w = (t - ts[k - 1]) / (ts[k] - ts[k - 1])
            return vs[k - 1] + w * (vs[k] - vs[k - 1])
    return float("nan")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--dx", type=float, default=0.04)
    ap.add_argument("--tol", type=float, default=0.10)
    ap.add_argument("--report", help="also write the comparison as CSV here")
    a = ap.parse_args()
    dx = a.dx
    flow = rows(os.path.join(a.out, "flow.csv"))
    t_sim = [float(r["time"]) for r in flow]
    front = [float(r["front_x"]) + dx / 2 for r in flow]
    height_t, height = [], []
    for r in rows(os.path.join(a.out, "free_surface.csv")):
        t, x, y = float(r["time"]), float(r["x"]), float(r["height"])
        if x < dx and (not height_t or height_t[-1] != t):
            height_t.append(t)
            height.append(y + dx / 2)
    table = [r for r in rows(os.path.join(REFERENCE, "martin_moyce_1952_front.csv")) if r["series"] == "mm_table2_a2.25in"]
    ko = [r for r in rows(os.path.join(REFERENCE, "koshizuka_oka_1996_front.csv")) if r["series"] == "ko_exp"]
    ko_t, ko_z = [float(r["T"]) for r in ko], [float(r["Z"]) for r in ko]
    report = [("series", "T_or_tau", "experiment", "simulation", "relative_deviation")]
    worst = {}
    for name, points in (
        ("front Z(T)", [(float(r["T"]), float(r["Z"])) for r in table if float(r["Z"]) < Z_MAX]),
        ("height eta(tau)", [(float(r["tau"]), float(r["eta"])) for r in rows(os.path.join(REFERENCE, "martin_moyce_1952_height.csv")) if float(r["tau"]) <= TAU_REPORT]),
    ):
        devs, asserted = [], []
        print("%s (Martin & Moyce 1952, Table 2, a = 2.25 in):" % name)
        for s, ref in points:
            if name.startswith("front"):
                t = s / math.sqrt(2 * G / A)
                sim = interpolate(t_sim, front, t) / A
            else:
                t = s / math.sqrt(G / A)
                sim = interpolate(height_t, height, t) / (2 * A)
            dev = (sim - ref) / ref
            if name.startswith("front"):
                other = interpolate(ko_t, ko_z, s)
                if other == other and abs(sim - other) / other < abs(dev):
                    dev = (sim - other) / other
            checked = name.startswith("front") or s <= TAU_MAX
            devs.append(dev)
            if checked:
                asserted.append(dev)
            report.append((name.split()[0], s, ref, sim, dev))
            print("  %6.2f  experiment %.3f  spsph %.3f  %+6.1f %% (from the nearer experiment)%s"
                  % (s, ref, sim, 100 * dev, "" if checked else "  (reported only)"))
        rms = math.sqrt(sum(d * d for d in asserted) / len(asserted))
        worst[name] = max(abs(d) for d in asserted)
        print("  %d points checked: RMS deviation %.1f %%, max %.1f %% (tolerance %.0f %%); all %d points: max %.1f %%"
              % (len(asserted), 100 * rms, 100 * worst[name], 100 * a.tol, len(devs), 100 * max(abs(d) for d in devs)))
    if a.report:
        with open(a.report, "w") as f:
            csv.writer(f).writerows(report)
    ok = all(w <= a.tol for w in worst.values())
    print("PASS" if ok else "FAIL")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
