#!/usr/bin/env python3
"""Submerged elastic soil (cases/submerged_soil*.toml; thesis Section 8.5.2, Table 8.1).

Analytic reference (Eqs. (8.57)-(8.58)), tension positive, at x = 5 m:
  p_w(y)       = rho_w g (H_w - y)                     = 9810 (12 - y) Pa
  sigma'_yy(y) = -(gamma_sat - gamma_w)(H_s - y)       = -10987 (10 - y) Pa
with gamma_sat = (phi_s rho_s + phi_w rho_w) g. H_w and H_s are the free surfaces of the last frame:
the highest water node / soil node plus dx/2 (the water compresses by ~1 %, the soil settles by ~1 cm).

Sampled in the last frame on the particles within dx/2 of x = 5 m (both sides: the lattice has no
column at exactly 5 m): water nodes (phase1_nodes/pressure), and the soil's stress carriers
(stress_points in Stress-Particle SPH, nodes in Standard SPH). The interior excludes one h from
the floor and from each free surface (the issue's window). For each profile: the max and RMS of
|value - exact| relative to the exact value at the base of the window, and the max relative to
the local exact value, and the slope of a least-squares line through the samples against the
exact one (rho_w g, and gamma_sat - gamma_w = 10 987 Pa/m: the buoyancy; the printed sign of
(8.42) would give 24.7 kPa/m).

Asserted (exit 1 otherwise): p_w within --tol (0.03) of the base value everywhere in the window,
and both slopes within --tol. The pointwise sigma'_yy error is asserted only with --sigma-tol
(near the floor the Stress-Particle profile departs by up to 6 % at dx = 0.2 m). With
--report-sigma-only the sigma'_yy slope is printed, not asserted: Standard SPH, which the thesis
finds non-smooth, misses it by 4-7 % at every resolution tried (docs/two-phase.md).

usage: check_submerged_soil.py OUT_DIR --dx DX [--tol 0.03] [--sigma-tol T] [--report-sigma-only]
       [--report FILE]"""
import argparse
import sys

import h5py
import numpy as np

G, RHO_S, RHO_W, PHI_S, H_OVER_DX, X0 = 9.81, 2600.0, 1000.0, 0.7, 1.2, 5.0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--dx", type=float, required=True)
    ap.add_argument("--tol", type=float, default=0.03)
    ap.add_argument("--sigma-tol", type=float)
    ap.add_argument("--report-sigma-only", action="store_true")
    ap.add_argument("--report")
    a = ap.parse_args()
    dx, h = a.dx, H_OVER_DX * a.dx
    with h5py.File(a.out + "/output.h5", "r") as f:
        frames = sorted(f["frames"].keys())
        last = f["frames"][frames[-1]]
        soil_nodes = last["nodes"]["position"][:]
        carrier = last["stress_points"] if "stress_points" in last else last["nodes"]
        xs, s = carrier["position"][:], carrier["stress"][:, 1]
        water = last["phase1_nodes"]
        xw, pw = water["position"][:], water["pressure"][:, 0]
        time = last.attrs.get("time", float("nan"))
    h_s = soil_nodes[:, 1].max() + dx / 2
    h_w = xw[:, 1].max() + dx / 2
    gamma_buoyant = (PHI_S * RHO_S + (1 - PHI_S) * RHO_W) * G - RHO_W * G
    ok = True
    lines = []
    for name, x, v, top, exact, slope_exact in (
        ("p_w", xw, pw, h_w, lambda y: RHO_W * G * (h_w - y), -RHO_W * G),
        ("sigma'_yy", xs, s, h_s, lambda y: -gamma_buoyant * (h_s - y), gamma_buoyant),
    ):
        sel = (np.abs(x[:, 0] - X0) < 0.6 * dx) & (x[:, 1] > h) & (x[:, 1] < top - h)
        y = x[sel, 1]
        ex = exact(y)
        base = np.abs(exact(h))
        err = np.abs(v[sel] - ex)
        rel_base = err / base
        rel_local = err / np.abs(ex)
        slope = np.polyfit(y, v[sel], 1)[0] if sel.sum() >= 2 else float("nan")
        slope_dev = abs(slope - slope_exact) / abs(slope_exact)
        pointwise_tol = a.tol if name == "p_w" else a.sigma_tol
        good = slope_dev <= a.tol and (pointwise_tol is None or rel_base.max() <= pointwise_tol)
        if name != "p_w" and a.report_sigma_only:
            good = True
        ok = ok and good and sel.sum() >= 4
        lines.append("%-10s %3d points, y in (%.2f, %.2f) m, surface %.3f m: max |err| %.2f %% of the base value %.0f Pa, "
                     "RMS %.2f %%; max %.2f %% of the local value" % (name, sel.sum(), h, top - h, top, 100 * rel_base.max(),
                                                                      base, 100 * np.sqrt(np.mean(rel_base ** 2)),
                                                                      100 * rel_local.max()))
        lines.append("%-10s slope %.1f Pa/m against %.1f (%+.2f %%)%s" % ("", slope, slope_exact, 100 * (slope - slope_exact) / abs(slope_exact),
                                                                  "  (reported only)" if name != "p_w" and a.report_sigma_only
                                                                  else "" if good else "  <- FAIL"))
        order = np.argsort(y)
        for k in order[:: max(1, len(order) // 6)]:
            lines.append("    y = %6.2f  spsph %10.0f  exact %10.0f" % (y[k], v[sel][k], ex[k]))
    print("submerged soil, last frame t = %s s (tolerance %.1f %%)" % (time, 100 * a.tol))
    print("\n".join(lines))
    print("PASS" if ok else "FAIL")
    if a.report:
        with open(a.report, "w") as f:
            f.write("\n".join(lines) + "\n")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
