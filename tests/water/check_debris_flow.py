#!/usr/bin/env python3
"""Checks a debris-flow run (cases/debris_flow*.toml, thesis Section 8.5.3) against physics.

The references are analytic, not earlier runs:
  settled (the frame at the gate's removal): the gate held (no node beyond it), the reservoir at
  rest (every node slower than --rest-speed), and the water hydrostatic under the tilted gravity,
  p_w = rho_w |g| (z_s - z) with z the height against g and z_s that of the case's horizontal free
  surface (through the point --surface), within --tolerance of rho_w |g| H (H the deepest node's
  depth) at every node more than h from the free surface and the walls;
  flowing (every later frame): no node below the bed (walls hold); the kinetic energy of both
  phases at most the potential energy released since the settled frame (+2 % for the time
  integration: gravity drives the flow, walls, viscosity and drag only dissipate); the soil
  reaches the camera window.
Prints the peak soil u_x (the thesis: about 3 m/s; the experiment: 1.2 m/s), the window arrival
times and, with --compare OTHER, the gap between the water and soil fronts in both runs.
"""
import argparse
import csv
import math
import os
import sys

import h5py
import numpy as np


def rows(path):
    with open(path) as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(l for l in f if not l.startswith("#"))]


def frames(out):
    f = h5py.File(os.path.join(out, "output.h5"), "r")
    keys = sorted(f["frames"].keys(), key=int)
    return f, keys


def front_gap(out, t):
    """Water front minus soil front [m] at the frame nearest to time t (fronts on the bed only)."""
    f, keys = frames(out)
    best = min(keys, key=lambda k: abs(f["frames"][k].attrs["time"] - t))
    fr = f["frames"][best]
    fronts = []
    for s in ("nodes", "phase1_nodes"):
        x = fr[s + "/position"][:]
        on_bed = x[:, 1] >= 0
        fronts.append(x[on_bed, 0].max())
    return fronts[1] - fronts[0], fr.attrs["time"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--dx", type=float, required=True)
    ap.add_argument("--h", type=float, required=True)
    ap.add_argument("--gravity", type=float, nargs=2, required=True)
    ap.add_argument("--water-density", type=float, default=997.0)
    ap.add_argument("--gate-x", type=float, required=True)
    ap.add_argument("--gate-time", type=float, required=True)
    ap.add_argument("--bed-end", type=float, required=True, help="x where the bed ends (the catch pit)")
    ap.add_argument("--surface", type=float, nargs=2, required=True, help="a point of the free surface")
    ap.add_argument("--window", type=float, nargs=2, required=True)
    ap.add_argument("--tolerance", type=float, default=0.03)
    ap.add_argument("--rest-speed", type=float, default=0.02)
    ap.add_argument("--soil-block", type=float, nargs=6, metavar=("NX", "NY", "X0", "Y0", "X1", "Y1"),
                    help="the soil block's cell counts and top_surface line: its nodes at t = 0 are checked "
                    "against a brute-force count of the cell centres on or under the line")
    ap.add_argument("--compare", help="another run's directory: print both front gaps")
    ap.add_argument("--closer-than-compared", action="store_true",
                    help="fail unless this run's water front stays nearer its soil front (0.5 s after the "
                    "release) than the compared run's: the drag couples the phases")
    a = ap.parse_args()

    g = np.array(a.gravity)
    gn = np.linalg.norm(g)
    height = lambda x: -(x @ g) / gn  # height against gravity
    failures = []
    f, keys = frames(a.out)
    times = np.array([f["frames"][k].attrs["time"] for k in keys])

    if a.soil_block:
        nx, ny, x0, y0, x1, y1 = a.soil_block
        expected_nodes = sum(1 for i in range(int(nx)) for j in range(int(ny))
                             if (j + 0.5) * a.dx <= y0 + (y1 - y0) * ((i + 0.5) * a.dx - x0) / (x1 - x0) + 1e-9 * a.dx)
        placed = f["frames"][keys[0]]["nodes/position"].shape[0]
        print(f"soil nodes at t = 0: {placed} (cell centres under the top surface: {expected_nodes})")
        if placed != expected_nodes:
            failures.append(f"the clipped soil block has {placed} nodes, the brute-force count is {expected_nodes}")

    # --- settled: the last frame before the gate opens
    settled = keys[int(np.nonzero(times <= a.gate_time + 1e-9)[0][-1])]
    fr = f["frames"][settled]
    t_settled = fr.attrs["time"]
    x_s, u_s = fr["nodes/position"][:], fr["nodes/velocity"][:]
    x_w, u_w = fr["phase1_nodes/position"][:], fr["phase1_nodes/velocity"][:]
    p_w = fr["phase1_nodes/pressure"][:].ravel()
    beyond = max(x_s[:, 0].max(), x_w[:, 0].max())
    speed = max(np.linalg.norm(u_s, axis=1).max(), np.linalg.norm(u_w, axis=1).max())
    print(f"settled frame t = {t_settled:.3f} s: furthest node x = {beyond:.4f} m (gate at {a.gate_x}), "
          f"fastest node {speed:.4f} m/s")
    if beyond > a.gate_x:
        failures.append(f"a node passed the gate while it stood (x = {beyond:.4f} m)")
    if speed > a.rest_speed:
        failures.append(f"the reservoir is not at rest: {speed:.4f} m/s > {a.rest_speed} m/s")
    z_s = height(np.array(a.surface))
    z = height(x_w)
    depth = z_s - z
    expected = a.water_density * gn * depth
    normal_depth = depth / (-g[1] / gn)  # depth along the bed normal of a horizontal surface
    interior = (normal_depth > a.h) & (x_w[:, 0] > a.h) & (x_w[:, 0] < a.gate_x - a.h) & (x_w[:, 1] > a.h)
    scale = a.water_density * gn * depth.max()
    err = (p_w[interior] - expected[interior]) / scale
    print(f"hydrostatic p_w over {interior.sum()} interior water nodes: max |error| {100 * np.abs(err).max():.2f} %, "
          f"RMS {100 * math.sqrt(np.mean(err ** 2)):.2f} %, mean {100 * err.mean():+.2f} % of rho_w |g| H = {scale:.0f} Pa")
    if interior.sum() < 10:
        failures.append(f"only {interior.sum()} interior water nodes to check")
    if np.abs(err).max() > a.tolerance:
        failures.append(f"p_w off the hydrostatic line by {100 * np.abs(err).max():.2f} % > {100 * a.tolerance} %")

    # The water phase's probe at the gate's foot (probes.csv, the per-phase probes): -p_w there.
    probes = rows(os.path.join(a.out, "probes.csv"))
    if probes and "water_syy_gate_foot" in probes[0]:
        row = [r for r in probes if r["time"] <= a.gate_time + 1e-9][-1]
        foot = np.array([0.235, 0.005])
        nearest = np.argmin(np.linalg.norm(f["frames"][keys[0]]["phase1_nodes/position"][:] - foot, axis=1))
        x0 = x_w[nearest]  # where the probed node is at the settled frame
        expected_foot = -a.water_density * gn * (z_s - height(x0))
        probe_err = (row["water_syy_gate_foot"] - expected_foot) / scale
        print(f"probe water_syy_gate_foot at t = {row['time']:.3f} s: {row['water_syy_gate_foot']:.1f} Pa "
              f"(hydrostatic {expected_foot:.1f} Pa, {100 * probe_err:+.2f} %); soil_syy_gate_foot "
              f"{row['soil_syy_gate_foot']:.1f} Pa")
        if abs(probe_err) > a.tolerance:
            failures.append(f"the water probe reads {row['water_syy_gate_foot']:.1f} Pa, not {expected_foot:.1f} Pa")

    # --- flowing: walls hold, and the energy balance. The kinetic energy of both phases (flow_*.csv,
    # J/m) cannot exceed the potential energy released since the settled frame: the flow is driven
    # by gravity alone, and the walls, the viscosity and the drag only take energy out. The node
    # masses come from a checkpoint (they never change); the node order is stable.
    soil = rows(os.path.join(a.out, "flow_soil.csv"))
    water = rows(os.path.join(a.out, "flow_water.csv"))
    checkpoint = next(os.path.join(a.out, c) for c in ("checkpoint.h5", "checkpoint.previous.h5")
                      if os.path.exists(os.path.join(a.out, c)))
    with h5py.File(checkpoint, "r") as c:
        masses = [c["state/phase0/nodes/mass"][:].ravel(), c["state/phase1/nodes/mass"][:].ravel()]
    sets = ("nodes", "phase1_nodes")
    potential = lambda fr: sum(gn * float(m @ height(fr[s + "/position"][:])) for s, m in zip(sets, masses))
    kinetic_at = {round(q["time"], 9): q["kinetic_energy"] for q in soil}
    for q in water:
        kinetic_at[round(q["time"], 9)] = kinetic_at.get(round(q["time"], 9), 0) + q["kinetic_energy"]
    pe_settled = potential(f["frames"][settled])
    ke_settled = kinetic_at[round(t_settled, 9)]
    worst_bed, worst_ratio, worst_t, fastest, fastest_t = 0.0, 0.0, 0.0, 0.0, 0.0
    for k, t in zip(keys, times):
        if t <= a.gate_time:
            continue
        fr = f["frames"][k]
        for s in sets:
            x = fr[s + "/position"][:]
            on_bed = (x[:, 0] > 0) & (x[:, 0] < a.bed_end)
            if on_bed.any():
                worst_bed = min(worst_bed, x[on_bed, 1].min())
        released = pe_settled - potential(fr)
        ke = kinetic_at.get(round(t, 9), float("nan"))
        if released > 0 and (ke - ke_settled) / released > worst_ratio:
            worst_ratio, worst_t = (ke - ke_settled) / released, t
        # The fastest soil node on the bed against free fall from the reservoir's top (a dam-break
        # front may exceed it: Ritter's 2 sqrt(g H) against sqrt(2 g H); reported, not asserted).
        x, u = fr["nodes/position"][:], fr["nodes/velocity"][:]
        on_bed = (x[:, 0] < a.bed_end) & (x[:, 1] >= 0)
        if on_bed.any():
            bound = np.sqrt(2 * gn * np.maximum(z_s - height(x[on_bed]), 1e-12))
            r = (np.linalg.norm(u[on_bed], axis=1) / bound).max()
            if r > fastest:
                fastest, fastest_t = r, t
    print(f"after the release: lowest node over the bed y = {worst_bed:+.4f} m; kinetic energy at most "
          f"{100 * worst_ratio:.1f} % of the potential energy released (t = {worst_t:.2f} s); fastest soil node "
          f"on the bed at {100 * fastest:.0f} % of free fall from the reservoir's top (t = {fastest_t:.2f} s)")
    if worst_bed < -0.25 * a.dx:
        failures.append(f"a node went through the bed (y = {worst_bed:.4f} m)")
    if worst_ratio > 1.02:
        failures.append(f"the kinetic energy reached {100 * worst_ratio:.1f} % of the potential energy released")

    arrival = lambda r: next((q["time"] for q in r if q["window_nodes"] > 0), float("nan"))
    t_soil, t_water = arrival(soil), arrival(water)
    peak = max(q["max_velocity_x"] for q in soil)
    peak_window = max((q["window_max_velocity_x"] for q in soil if q["window_nodes"] > 0), default=float("nan"))
    print(f"camera window {a.window}: soil arrives at t = {t_soil:.3f} s, water at {t_water:.3f} s "
          f"({t_soil - a.gate_time:.3f} and {t_water - a.gate_time:.3f} s after the release)")
    print(f"peak soil u_x: {peak:.2f} m/s anywhere (pit included), {peak_window:.2f} m/s in the window "
          f"(thesis about 3 m/s, experiment about 1.2 m/s)")
    if math.isnan(t_soil):
        failures.append("the soil never reached the camera window")

    if a.compare:
        gaps = {}
        for run in (a.out, a.compare):
            for dt in (0.3, 0.5):
                gap, t = front_gap(run, a.gate_time + dt)
                gaps[run, dt] = gap
                print(f"{run}: water front - soil front at t = {t:.2f} s: {gap:+.3f} m")
        if a.closer_than_compared and not abs(gaps[a.out, 0.5]) < abs(gaps[a.compare, 0.5]):
            failures.append(f"the fronts are {gaps[a.out, 0.5]:+.3f} m apart, not nearer than in {a.compare} "
                            f"({gaps[a.compare, 0.5]:+.3f} m)")

    if failures:
        for m in failures:
            print("FAIL:", m)
        sys.exit(1)
    print("debris flow checks passed")


if __name__ == "__main__":
    main()
