#!/usr/bin/env python3
"""Still water in a tank (cases/water_tank_hydrostatic.toml): after the gravity ramp and settling,
the pressure of the last frame must be hydrostatic, p_w(y) = rho_w g (H - y), within TOL of the
local value at every interior node (more than 2h from the walls, the floor and the free surface);
the kinetic energy must have decayed below KE_BOUND x M g H; no node may be outside the tank.

usage: check_hydrostatic.py OUT_DIR [--tol 0.02]
The reference is analytic (hydrostatics); H is the free surface of the last frame (top node + dx/2).
Exit 0 when all holds, 1 otherwise; prints the measured numbers."""
import argparse
import csv
import sys

import h5py
import numpy as np

RHO, G, DX, H_OVER_DX, WIDTH = 1000.0, 9.81, 0.025, 1.2, 1.0
KE_BOUND = 1e-5


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--tol", type=float, default=0.02)
    a = ap.parse_args()
    with h5py.File(a.out + "/output.h5", "r") as f:
        frames = sorted(f["frames"].keys())
        nodes = f["frames"][frames[-1]]["nodes"]
        x = nodes["position"][:]
        p = nodes["pressure"][:, 0]
        m = None
    rows = [r for r in csv.DictReader(l for l in open(a.out + "/flow.csv") if not l.startswith("#"))]
    ke = float(rows[-1]["kinetic_energy"])
    h = H_OVER_DX * DX
    surface = x[:, 1].max() + DX / 2
    mass = RHO * DX * DX * len(x)
    interior = (x[:, 0] > 2 * h) & (x[:, 0] < WIDTH - 2 * h) & (x[:, 1] > 2 * h) & (x[:, 1] < surface - 2 * h)
    exact = RHO * G * (surface - x[interior, 1])
    rel = np.abs(p[interior] - exact) / exact
    outside = int(np.sum((x[:, 1] < 0) | (x[:, 0] < 0) | (x[:, 0] > WIDTH)))
    ke_ratio = ke / (mass * G * surface)
    print("hydrostatic tank: %d interior nodes, free surface H = %.4f m, t = %s s" % (interior.sum(), surface, rows[-1]["time"]))
    print("  p_w vs rho g (H - y): max relative error %.4f, RMS %.4f (tolerance %.3f)" % (rel.max(), np.sqrt(np.mean(rel ** 2)), a.tol))
    print("  base pressure: %.1f Pa at y = %.4f m (exact %.1f Pa)" % (p[interior][np.argmax(exact)], x[interior, 1].min(), exact.max()))
    print("  kinetic energy %.3e J = %.2e M g H (bound %.0e)" % (ke, ke_ratio, KE_BOUND))
    print("  nodes outside the tank: %d" % outside)
    ok = rel.max() <= a.tol and ke_ratio <= KE_BOUND and outside == 0
    print("PASS" if ok else "FAIL")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
