#!/usr/bin/env python3
"""Plots of an spsph run, drawn from its output directory into PNG files.

    python3 tools/plot_run.py OUT/ [--out DIR] [--case FILE] [--frames N]

Writes into OUT/plots/ (or DIR), as far as the run has the data:

  probes.png            the [[probe]] time series (probes.csv), one panel per quantity
  kinetic_energy.png    kinetic energy over time, its peak and the stop time (flow.csv, summary.json)
  front_and_height.png  run-out front position and maximum height over time (flow.csv)
  fracture.png          fracture indicators: interior gaps and clumped nodes (flow.csv)
  free_surface.png      2D/3D: the nodes of a few frames coloured by displacement, walls in grey and
                        the free surface (output.h5, free_surface.csv)
  profiles.png          1D: displacement and stress along the bar at a few frames (output.h5)

Probe units come from the case's [[probe]] fields: the case file named in summary.json (bundled
cases from cases/ beside this script) or --case. Needs python3-matplotlib, python3-h5py and
python3-numpy (Debian; ci/bootstrap.sh installs them). Exit 2 on bad input, naming the problem.
"""

import argparse
import csv
import json
import os
import sys
from pathlib import Path

PROG = "plot_run.py"


def fail(message):
    print("%s: %s" % (PROG, message), file=sys.stderr)
    sys.exit(2)


try:
    import h5py
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    from matplotlib import colors, ticker
    from matplotlib.lines import Line2D
except ImportError as error:
    fail("needs matplotlib, h5py and numpy (%s); on Debian: apt-get install python3-matplotlib "
         "python3-h5py python3-numpy (ci/bootstrap.sh installs them)" % error)

# What each probe field measures (docs/case-format.md, [[probe]]): quantity and SI unit.
PROBE_QUANTITIES = {
    "u": ("velocity", "m/s"),
    "s": ("stress", "Pa"),
    "eps_p": ("plastic strain", ""),
    "x": ("position", "m"),
    "disp": ("displacement", "m"),
}
PREFIXES = [(1e9, "G"), (1e6, "M"), (1e3, "k"), (1.0, ""), (1e-3, "m"), (1e-6, "µ")]


def probe_quantity(field):
    if field == "eps_p":
        return PROBE_QUANTITIES["eps_p"]
    if field.startswith("disp"):
        return PROBE_QUANTITIES["disp"]
    if field in ("x", "y", "z"):
        return PROBE_QUANTITIES["x"]
    if field[:1] in ("u", "s"):
        return PROBE_QUANTITIES[field[0]]
    return ("probe value", None)


def engineering(values, unit):
    """(factor, unit label): values / factor lie in [1, 1000) for the largest magnitude."""
    if not unit:
        return 1.0, ""
    finite = np.asarray(values, dtype=float)
    finite = finite[np.isfinite(finite)]
    largest = np.max(np.abs(finite)) if finite.size else 0.0
    if largest == 0.0:
        return 1.0, unit
    for factor, prefix in PREFIXES:
        if largest >= factor:
            return factor, prefix + unit
    return PREFIXES[-1][0], PREFIXES[-1][1] + unit


def time_axis(times):
    """Times scaled to s, ms or µs, and the axis label."""
    factor, unit = engineering(times, "s")
    factor = min(factor, 1.0)  # never ks
    return np.asarray(times) / factor, "time t (%s)" % ("s" if factor == 1.0 else unit)


def read_csv(path):
    """(header, columns as float arrays) of a CSV file with a header line."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as error:
        fail("cannot read '%s': %s" % (path, error.strerror))
    if not rows or not rows[0] or rows[0][0] != "time":
        fail("'%s' is not an spsph CSV file (no header starting with 'time')" % path)
    header, body = rows[0], rows[1:]
    try:
        data = np.array([[float(v) for v in row] for row in body], dtype=float).reshape(len(body), len(header))
    except ValueError:
        fail("'%s': a row is not %d numbers" % (path, len(header)))
    return header, {name: data[:, i] for i, name in enumerate(header)}


class Run:
    """An spsph output directory."""

    def __init__(self, directory):
        self.dir = Path(directory)
        if not self.dir.is_dir():
            fail("'%s' is not a directory" % directory)
        present = [name for name in ("summary.json", "output.h5", "probes.csv") if (self.dir / name).is_file()]
        if not present:
            if any(self.dir.glob("*.partial")):
                fail("'%s' holds only .partial files: the run has not finished" % directory)
            fail("'%s' is not an spsph run output (no summary.json, output.h5 or probes.csv)" % directory)
        self.summary = {}
        if (self.dir / "summary.json").is_file():
            try:
                self.summary = json.loads((self.dir / "summary.json").read_text())
            except (OSError, ValueError) as error:
                fail("cannot read '%s': %s" % (self.dir / "summary.json", error))
        self.case = self.summary.get("case", self.dir.name)
        self.metrics = self.summary.get("metrics", {})

    def has(self, name):
        return (self.dir / name).is_file()

    def title(self, what):
        return "%s — %s" % (what, self.case)


def find_case_file(run, given):
    if given:
        if not Path(given).is_file():
            fail("--case: no such file '%s'" % given)
        return Path(given)
    source = run.summary.get("source", "")
    bundled = "<bundled>/"
    if source.startswith(bundled):
        candidate = Path(__file__).resolve().parent.parent / "cases" / source[len(bundled):]
    else:
        candidate = Path(source)
    return candidate if source and candidate.is_file() else None


def probe_table(case_file):
    """name -> (field, point) from the case's [[probe]] tables ({} if unknown)."""
    if case_file is None:
        return {}
    try:
        import tomllib
    except ImportError:  # Python < 3.11
        return {}
    try:
        with open(case_file, "rb") as f:
            case = tomllib.load(f)
    except (OSError, ValueError) as error:
        print("%s: cannot read the case '%s' (%s): probe units unknown" % (PROG, case_file, error), file=sys.stderr)
        return {}
    return {p.get("name"): (p.get("field", ""), p.get("point", [])) for p in case.get("probe", [])}


def save(fig, path, written):
    fig.savefig(path, dpi=110, bbox_inches="tight", pad_inches=0.08)
    plt.close(fig)
    written.append(path)


def plot_probes(run, out, case_file, written):
    header, columns = read_csv(run.dir / "probes.csv")
    names = header[1:]
    if not names or len(columns["time"]) == 0:
        return
    probes = probe_table(case_file)
    if names and not probes:
        print("%s: case file not found: probe units unknown (give it with --case)" % PROG, file=sys.stderr)
    groups = {}  # quantity -> [(name, field, point)]
    for name in names:
        field, point = probes.get(name, ("", []))
        quantity, unit = probe_quantity(field) if field else ("probe value", None)
        groups.setdefault((quantity, unit), []).append((name, field, point))
    t, t_label = time_axis(columns["time"])
    fig, axes = plt.subplots(len(groups), 1, figsize=(8, 2.6 * len(groups) + 0.8), sharex=True, squeeze=False)
    for ax, ((quantity, unit), members) in zip(axes[:, 0], groups.items()):
        factor, unit_label = engineering(np.concatenate([columns[m[0]] for m in members]), unit or "")
        for name, field, point in members:
            where = ""
            if len(point) == 1:
                where = " at x = %g m" % point[0]
            elif point:
                where = " at (%s) m" % ", ".join("%g" % c for c in point)
            label = "%s: %s%s" % (name, field, where) if field else name
            ax.plot(t, columns[name] / factor, label=label, linewidth=1.2)
        ylabel = quantity if unit is None else "%s (%s)" % (quantity, unit_label or "–")
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize="small", loc="best")
    axes[-1, 0].set_xlabel(t_label)
    axes[0, 0].set_title(run.title("Probes"))
    fig.tight_layout()
    save(fig, out / "probes.png", written)


def mark_time(ax, time, t_factor, label, color):
    if time is None or not np.isfinite(time):
        return
    ax.axvline(time / t_factor, color=color, linestyle="--", linewidth=1, label=label)


def plot_flow(run, out, written):
    _, flow = read_csv(run.dir / "flow.csv")
    if len(flow["time"]) == 0:
        return
    t, t_label = time_axis(flow["time"])
    t_factor = flow["time"][-1] / t[-1] if t[-1] else 1.0
    per_length = " per unit thickness" if run_dim(run) == 2 else ""

    # Kinetic energy: its peak, and the stop time (kinetic energy < 1e-3 of the peak), both tracked
    # every step by the run (summary.json); the curve is at the output frames.
    fig, ax = plt.subplots(figsize=(8, 4))
    factor, unit = engineering(flow["kinetic_energy"], "J/m" if run_dim(run) == 2 else "J")
    ax.plot(t, flow["kinetic_energy"] / factor, color="C0", linewidth=1.5, label="at the output frames")
    peak_time = run.metrics.get("peak_kinetic_energy_time")
    if peak_time is not None:
        ax.plot(peak_time / t_factor, run.metrics["peak_kinetic_energy"] / factor, "o", color="C3",
                label="peak %.3g %s at t = %.3g s" % (run.metrics["peak_kinetic_energy"] / factor, unit, peak_time))
    stop = run.metrics.get("stop_time")
    if stop is not None:
        mark_time(ax, stop, t_factor, "at rest (< 1e-3 of the peak) from t = %.3g s" % stop, "C2")
    elif "stop_time" in run.metrics:
        ax.plot([], [], " ", label="not at rest by the end (never < 1e-3 of the peak)")
    ax.set_xlabel(t_label)
    ax.set_ylabel("kinetic energy $E_k$ (%s)" % unit)
    ax.set_title(run.title("Kinetic energy" + per_length))
    ax.set_ylim(bottom=0)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="small")
    fig.tight_layout()
    save(fig, out / "kinetic_energy.png", written)

    # Front position (and run-out) and maximum height.
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 5.5), sharex=True)
    front = flow["front_x"]
    top.plot(t, front, color="C1", linewidth=1.5, label="front $x_f$ (a node with a neighbour within 2 dx)")
    top.axhline(front[0], color="0.5", linestyle=":", linewidth=1, label="initial front %.3g m" % front[0])
    top.set_ylabel("front position $x_f$ (m)")
    top.set_title(run.title("Run-out: %.3g m at t = %.3g s" % (front[-1] - front[0], flow["time"][-1])))
    top.grid(True, alpha=0.3)
    top.legend(fontsize="small", loc="lower right")
    bottom.plot(t, flow["max_height"], color="C4", linewidth=1.5, label="highest node")
    bottom.set_ylabel("maximum height (m)")
    bottom.set_xlabel(t_label)
    bottom.grid(True, alpha=0.3)
    bottom.legend(fontsize="small", loc="upper right")
    fig.tight_layout()
    save(fig, out / "front_and_height.png", written)

    # Fracture indicators, where flow.csv has them.
    indicators = [(name, label) for name, label in
                  (("fracture_gaps", "interior gaps wider than 2.5 dx"),
                   ("clumped_nodes", "clumped nodes (closer than dx/2)")) if name in flow]
    if indicators:
        fig, axes = plt.subplots(len(indicators), 1, figsize=(8, 2.4 * len(indicators) + 0.8), sharex=True,
                                 squeeze=False)
        for ax, (name, label), color in zip(axes[:, 0], indicators, ("C3", "C5")):
            values = flow[name]
            ax.step(t, values, where="post", color=color, linewidth=1.5,
                    label=label if values.max() > 0 else label + ": none")
            first = run.metrics.get("fracture_time" if name == "fracture_gaps" else "clumping_time")
            mark_time(ax, first, t_factor, "first at t = %.3g s" % first if first is not None else "", "0.3")
            ax.set_ylabel("count")
            ax.set_ylim(0, max(1.0, float(values.max())) * 1.15)
            ax.yaxis.set_major_locator(ticker.MaxNLocator(integer=True))
            ax.grid(True, alpha=0.3)
            ax.legend(fontsize="small", loc="upper left")
        axes[0, 0].set_title(run.title("Fracture indicators"))
        axes[-1, 0].set_xlabel(t_label)
        fig.tight_layout()
        save(fig, out / "fracture.png", written)


def run_dim(run):
    cached = getattr(run, "_dim", None)
    if cached is not None:
        return cached
    run._dim = 0
    if run.has("output.h5"):
        with h5py.File(run.dir / "output.h5", "r") as h5:
            frames = sorted(h5.get("frames", {}).keys())
            if frames and "nodes" in h5["frames"][frames[0]]:
                run._dim = int(h5["frames"][frames[0]]["nodes"].attrs["dim"])
    return run._dim


def chosen_frames(groups, count):
    if len(groups) <= count:
        return list(groups)
    picks = np.linspace(0, len(groups) - 1, count).round().astype(int)
    return [groups[i] for i in sorted(set(picks))]


def free_surface_at(run, time):
    """(x, height) of free_surface.csv's rows at `time` (None without the file)."""
    if not run.has("free_surface.csv"):
        return None
    if not hasattr(run, "_surface"):
        _, run._surface = read_csv(run.dir / "free_surface.csv")
    s = run._surface
    rows = np.isclose(s["time"], time, rtol=1e-12, atol=0.0)
    return (s["x"][rows], s["height"][rows]) if rows.any() else None


def plot_frames(run, out, frame_count, written):
    try:
        h5 = h5py.File(run.dir / "output.h5", "r")
    except OSError as error:
        fail("cannot read '%s': %s" % (run.dir / "output.h5", error))
    with h5:
        if "frames" not in h5 or not len(h5["frames"]):
            return
        groups = chosen_frames(sorted(h5["frames"].keys()), frame_count)
        frames = [h5["frames"][g] for g in groups]
        if any("nodes" not in f for f in frames):
            return
        dim = int(frames[0]["nodes"].attrs["dim"])
        if dim == 1:
            plot_profiles(run, out, frames, written)
        else:
            plot_snapshots(run, out, frames, dim, written)


def plot_profiles(run, out, frames, written):
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 5.5), sharex=True)
    cmap = plt.get_cmap("viridis")
    times = [float(f.attrs["time"]) for f in frames]
    scaled_times, t_label = time_axis(times)
    t_unit = t_label[t_label.index("(") + 1:-1]
    disp = [f["nodes"]["displacement"][()][:, 0] if "displacement" in f["nodes"] else None for f in frames]
    stress = [f["nodes"]["stress"][()][:, 0] for f in frames]
    d_factor, d_unit = engineering(np.concatenate([d for d in disp if d is not None] or [np.zeros(1)]), "m")
    s_factor, s_unit = engineering(np.concatenate(stress), "Pa")
    for k, f in enumerate(frames):
        x = f["nodes"]["position"][()][:, 0]
        order = np.argsort(x)
        color = cmap(k / max(1, len(frames) - 1))
        label = "t = %.3g %s" % (scaled_times[k], t_unit)
        if disp[k] is not None:
            top.plot(x[order], disp[k][order] / d_factor, color=color, label=label)
        bottom.plot(x[order], stress[k][order] / s_factor, color=color, label=label)
    top.set_ylabel("displacement $u_x$ (%s)" % d_unit)
    top.set_title(run.title("Along the bar"))
    bottom.set_ylabel("stress $\\sigma_{xx}$ (%s)" % s_unit)
    bottom.set_xlabel("position x (m)")
    for ax in (top, bottom):
        ax.grid(True, alpha=0.3)
    top.legend(fontsize="small", loc="best")
    fig.tight_layout()
    save(fig, out / "profiles.png", written)


def plot_snapshots(run, out, frames, dim, written):
    # Horizontal x, vertical the last coordinate (gravity's axis in the bundled cases).
    vertical = dim - 1
    nodes = [(f["nodes"]["position"][()], f["nodes"]["displacement"][()] if "displacement" in f["nodes"] else None)
             for f in frames]
    magnitude = [np.linalg.norm(d, axis=1) if d is not None else np.zeros(len(p)) for p, d in nodes]
    d_factor, d_unit = engineering(np.concatenate(magnitude), "m")
    norm = colors.Normalize(vmin=0.0, vmax=max(float(np.max(np.concatenate(magnitude))) / d_factor, 1e-300))
    cmap = plt.get_cmap("viridis")
    all_positions = np.concatenate([p for p, _ in nodes])
    dx = spacing(nodes[0][0])
    margin = 3 * dx
    x0, x1 = all_positions[:, 0].min() - margin, all_positions[:, 0].max() + margin
    y0, y1 = all_positions[:, vertical].min() - margin, all_positions[:, vertical].max() + margin
    width_in = 9.0
    panel_h = max(1.2, min(4.0, 0.8 * width_in * (y1 - y0) / (x1 - x0)))
    fig, axes = plt.subplots(len(frames), 1, figsize=(width_in, panel_h * len(frames) + 0.9), sharex=True,
                             squeeze=False, layout="constrained")
    for ax in axes[:, 0]:
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
        ax.set_aspect("equal")
        ax.set_ylabel("%s (m)" % "xyz"[vertical])
    axes[-1, 0].set_xlabel("x (m)")
    fig.suptitle(run.title("Nodes coloured by displacement"))
    fig.colorbar(plt.cm.ScalarMappable(norm=norm, cmap=cmap), ax=axes[:, 0], shrink=min(1.0, 2.5 / len(frames)),
                 label="displacement |u| (%s)" % d_unit)
    fig.canvas.draw()  # lay out, so that the axes' scale is known
    # Discs about one spacing across: marker area in points² from the axes' scale.
    points_per_metre = axes[0, 0].get_window_extent().width * 72.0 / fig.dpi / (x1 - x0)
    size = (0.85 * dx * points_per_metre) ** 2
    for ax, f, (position, _), mag in zip(axes[:, 0], frames, nodes, magnitude):
        if "dummy_nodes" in f:
            walls = f["dummy_nodes"]["position"][()]
            ax.scatter(walls[:, 0], walls[:, vertical], s=size, c="0.78", linewidths=0)
        ax.scatter(position[:, 0], position[:, vertical], s=size, c=mag / d_factor, cmap=cmap, norm=norm,
                   linewidths=0)
        time = float(f.attrs["time"])
        surface = free_surface_at(run, time)
        if surface is not None and len(surface[0]):
            ax.plot(surface[0], surface[1], color="C3", linewidth=1.0)
        ax.text(0.99, 0.95, "t = %.3g s" % time, transform=ax.transAxes, ha="right", va="top")
    legend = [Line2D([], [], marker="o", linestyle="", color="0.78", label="walls (dummy nodes)")]
    if run.has("free_surface.csv"):
        legend.append(Line2D([], [], color="C3", label="free surface (highest node per dx)"))
    if "dummy_nodes" in frames[0] or run.has("free_surface.csv"):
        axes[0, 0].legend(handles=legend if "dummy_nodes" in frames[0] else legend[1:], fontsize="small",
                          loc="upper center", ncol=2)
    save(fig, out / "free_surface.png", written)


def spacing(positions):
    """A typical nearest-neighbour spacing (the median over a sample), for the marker size."""
    sample = positions[:: max(1, len(positions) // 200)]
    distances = np.sqrt(((sample[:, None, :] - positions[None, :, :]) ** 2).sum(axis=2))
    distances[distances == 0] = np.inf
    return float(np.median(distances.min(axis=1)))


def main():
    parser = argparse.ArgumentParser(prog=PROG, description="Plots of an spsph run output directory (PNG files).")
    parser.add_argument("run", help="the run's output directory (spsph run --out)")
    parser.add_argument("--out", help="directory for the PNG files (default: RUN/plots)")
    parser.add_argument("--case", help="the case file, for the probes' units (default: from summary.json)")
    parser.add_argument("--frames", type=int, default=4, help="frames shown in free_surface.png/profiles.png (default 4)")
    args = parser.parse_args()
    if args.frames < 1:
        fail("--frames: must be >= 1, got %d" % args.frames)
    run = Run(args.run)
    out = Path(args.out) if args.out else run.dir / "plots"
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        fail("cannot create '%s': %s" % (out, error.strerror))
    if not os.access(out, os.W_OK):
        fail("'%s' is not writable" % out)

    written = []
    if run.has("probes.csv"):
        plot_probes(run, out, find_case_file(run, args.case), written)
    if run.has("flow.csv"):
        plot_flow(run, out, written)
    if run.has("output.h5"):
        plot_frames(run, out, args.frames, written)
    if not written:
        fail("'%s' has nothing to plot (no probes, flow metrics or frames)" % run.dir)
    for path in written:
        print(path)


if __name__ == "__main__":
    main()
