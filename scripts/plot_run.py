#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Plot a Shatter run folder's CSV output as PNG files in RUN_DIR/plots/.

Usage: python3 scripts/plot_run.py RUN_DIR

Reads RUN_DIR/gauges/*.csv, RUN_DIR/energy.csv, RUN_DIR/history.csv and
RUN_DIR/summary.json (each optional) and writes RUN_DIR/plots/NAME.png for each
gauge, RUN_DIR/plots/energy.png, and RUN_DIR/plots/QUANTITY.png for each column of
the history (a wall's force, broken joints). A 2D run whose frames (RUN_DIR/fields.pvd)
carry broken joints as line cells also gets RUN_DIR/plots/cracks.png: the crack network
drawn over the triangles at three times, the last frame's among them. A run with
fragment tables (RUN_DIR/fragments/) gets RUN_DIR/plots/fragments_BODY.png for each body
with fitted fragments (the last frame's cumulative number N(>m) on log axes with the
maximum-likelihood fits of summary.json) and RUN_DIR/plots/fragment_spray.png (the speed
of each fragment against the polar angle of its velocity, from the last axis) and
RUN_DIR/plots/fragment_snapshot.png (the last frame coloured by fragment).
"""
import csv
import json
import math
import os
import sys
import xml.etree.ElementTree as ET

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

DPI = 130
FIGSIZE = (7.0, 4.5)

# Column-name unit suffix -> (display unit, scale factor), longest suffixes first.
UNITS = [
    ("m_per_s", "m/s", 1.0), ("J_per_m", "J/m", 1.0), ("kg_per_m3", "kg/m³", 1.0),
    ("N_per_m2", "MN/m²", 1e-6), ("N_per_m", "kN/m", 1e-3), ("per_s", "1/s", 1.0),
    ("N", "kN", 1e-3), ("GPa", "MPa", 1e3), ("MPa", "MPa", 1.0),
    ("Pa", "MPa", 1e-6), ("J", "J", 1.0), ("K", "K", 1.0), ("kg", "kg", 1.0),
    ("mm", "mm", 1.0), ("m", "m", 1.0), ("s", "s", 1.0),
]


def split_column(name):
    """Return (readable quantity, display unit, scale) for a column name."""
    for suffix, unit, scale in UNITS:
        if name.endswith("_" + suffix):
            return pretty_quantity(name[: -len(suffix) - 1]), unit, scale
    return pretty_quantity(name), "", 1.0


def pretty_quantity(q):
    """'vy' -> 'v_y' (mathtext subscript), 'plastic_strain' -> 'plastic strain'."""
    if len(q) == 2 and q[0].isalpha() and q[1] in "xyzr":
        return "$%s_%s$" % (q[0], q[1])
    return q.replace("_", " ")


def label(name):
    q, unit, _ = split_column(name)
    return "%s (%s)" % (q, unit) if unit else q


def read_csv(path):
    """Read a header + float CSV into (names, 2-D array); None if unusable."""
    try:
        with open(path, newline="") as f:
            rows = [r for r in csv.reader(f) if r and any(c.strip() for c in r)]
    except OSError:
        return None
    if len(rows) < 2:
        return None
    names = [c.strip() for c in rows[0]]
    data = []
    for r in rows[1:]:
        vals = []
        for i in range(len(names)):
            try:
                vals.append(float(r[i]))
            except (IndexError, ValueError):
                vals.append(math.nan)
        data.append(vals)
    return names, np.array(data, dtype=float)


def load_summary(run_dir):
    try:
        with open(os.path.join(run_dir, "summary.json")) as f:
            s = json.load(f)
        return s if isinstance(s, dict) else {}
    except (OSError, ValueError):
        return {}


def title(text, summary):
    problem = summary.get("problem")
    return "%s — %s" % (problem, text) if problem else text


def annotate_spall(ax, spall):
    """Mark V_max / V_min on the VISAR plot and print the spall strength."""
    sign = spall.get("sign", 1.0)
    for v_key, t_key, tag, off, ha in (("v_max_m_per_s", "t_max_s", "$V_{max}$", (-9, -2), "right"),
                                       ("v_min_m_per_s", "t_min_s", "$V_{min}$", (8, -8), "left")):
        v, t = spall.get(v_key), spall.get(t_key)
        if isinstance(v, (int, float)) and isinstance(t, (int, float)):
            v = v * sign
            ax.plot([t * 1e6], [v], "o", ms=7, mfc="none", mec="crimson", mew=1.5, zorder=5)
            ax.annotate("%s = %.1f m/s" % (tag, abs(v)), (t * 1e6, v), xytext=off, textcoords="offset points",
                        ha=ha, va="top", fontsize=9, color="crimson")
    lines = []
    sim, exp = spall.get("spall_strength_Pa"), spall.get("experiment_spall_strength_Pa")
    if isinstance(sim, (int, float)):
        lines.append("spall strength: %.0f MPa (sim)" % (sim * 1e-6))
    if isinstance(exp, (int, float)):
        lines.append("experiment: %.0f MPa" % (exp * 1e-6))
    if lines:
        ax.text(0.98, 0.04, "\n".join(lines), transform=ax.transAxes, ha="right", va="bottom",
                fontsize=9, bbox=dict(boxstyle="round", fc="white", ec="0.7", alpha=0.9))


def plot_gauge(path, out_dir, summary):
    gauge = os.path.splitext(os.path.basename(path))[0]
    table = read_csv(path)
    if table is None or table[0][0] != "time_s":
        return None
    names, data = table
    t_us = data[:, 0] * 1e6
    fig, ax = plt.subplots(figsize=FIGSIZE)
    units = set()
    for i, name in enumerate(names[1:], start=1):
        _, unit, scale = split_column(name)
        units.add(unit)
        ax.plot(t_us, data[:, i] * scale, lw=1.6, label=label(name))
    if gauge == "visar" and isinstance(summary.get("spall"), dict):
        annotate_spall(ax, summary["spall"])
    ax.margins(y=0.08)
    ax.set_xlabel("time (µs)")
    if len(names) == 2:
        ax.set_ylabel(label(names[1]))
    elif len(units) == 1 and "" not in units:
        unit = units.pop()
        ax.set_ylabel({"m/s": "velocity (m/s)", "MPa": "stress (MPa)"}.get(unit, unit))
    ax.set_title(title("gauge: %s" % gauge, summary))
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=9)
    fig.tight_layout()
    out = os.path.join(out_dir, gauge + ".png")
    fig.savefig(out, dpi=DPI)
    plt.close(fig)
    return out


def plot_history(path, out_dir, summary):
    """One plot per column of history.csv (sph_anvil_force_N -> sph_anvil_force.png)."""
    table = read_csv(path)
    if table is None or table[0][0] != "time_s":
        return []
    names, data = table
    t_us = data[:, 0] * 1e6
    written = []
    for i, name in enumerate(names[1:], start=1):
        q, unit, scale = split_column(name)
        fig, ax = plt.subplots(figsize=FIGSIZE)
        ax.plot(t_us, data[:, i] * scale, lw=1.6)
        ax.margins(y=0.08)
        ax.set_xlabel("time (µs)")
        ax.set_ylabel(label(name))
        ax.set_title(title(q, summary))
        ax.grid(True, alpha=0.3)
        fig.tight_layout()
        stem = name[: -len(unit_suffix(name)) - 1] if unit_suffix(name) else name
        out = os.path.join(out_dir, stem + ".png")
        fig.savefig(out, dpi=DPI)
        plt.close(fig)
        written.append(out)
    return written


def unit_suffix(name):
    for suffix, _, _ in UNITS:
        if name.endswith("_" + suffix):
            return suffix
    return ""


def plot_energy(path, out_dir, summary):
    table = read_csv(path)
    if table is None or table[0][0] != "time_s":
        return None
    names, data = table
    t_us = data[:, 0] * 1e6
    fig, (ax, ax_err) = plt.subplots(2, 1, figsize=FIGSIZE, sharex=True,
                                     gridspec_kw=dict(height_ratios=[2.2, 1]))
    units = set()
    total = None
    for i, name in enumerate(names[1:], start=1):
        q, unit, scale = split_column(name)
        units.add(unit)
        ax.plot(t_us, data[:, i] * scale, lw=1.6, label=q)
        if q == "total":
            total = data[:, i]
    ax.set_ylabel("energy (%s)" % units.pop() if len(units) == 1 and "" not in units else "energy")
    ax.set_title(title("energy", summary))
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=9)
    finite = total[np.isfinite(total)] if total is not None else np.array([])
    if finite.size and np.max(np.abs(finite)) > 0:
        err = (total - finite[0]) / np.max(np.abs(finite))
        ax_err.plot(t_us, err, color="tab:red", lw=1.4)
        ax_err.axhline(0.0, color="0.5", lw=0.8)
        ax_err.ticklabel_format(axis="y", style="sci", scilimits=(-2, 2))
    else:
        ax_err.text(0.5, 0.5, "no total energy column", transform=ax_err.transAxes,
                    ha="center", va="center", color="0.4")
    ax_err.set_ylabel("rel. error\n$(E-E_0)/E_{max}$", fontsize=9)
    ax_err.set_xlabel("time (µs)")
    ax_err.grid(True, alpha=0.3)
    fig.tight_layout()
    out = os.path.join(out_dir, "energy.png")
    fig.savefig(out, dpi=DPI)
    plt.close(fig)
    return out


def frames_of(run_dir):
    """(time, path) of each frame listed in RUN_DIR/fields.pvd, in time order."""
    try:
        root = ET.parse(os.path.join(run_dir, "fields.pvd")).getroot()
    except (OSError, ET.ParseError):
        return []
    out = []
    for d in root.iter("DataSet"):
        try:
            out.append((float(d.get("timestep")), os.path.join(run_dir, d.get("file"))))
        except (TypeError, ValueError):
            continue
    return sorted(out)


def plot_cracks(run_dir, out_dir, summary):
    """The broken joints (line cells) over the triangles, in three frames."""
    if "fdem" not in summary.get("solvers", {}):  # only FDEM bodies have joints
        return None
    frames = frames_of(run_dir)
    if not frames:
        return None
    from plot_frame import read_vtu  # meshio, only for runs with frames
    n = len(frames)
    picks = sorted({int(round(k)) for k in np.linspace(0, n - 1, 4)[1:]})
    shown = []
    for i in picks:
        t, path = frames[i]
        try:
            a = read_vtu(path)
        except Exception:  # a frame that meshio cannot read is left out, not fatal
            continue
        if "types" not in a or not np.any(a["types"] == 3) or np.ptp(a["Points"][:, 2]) > 0:
            continue
        shown.append((t, a))
    if not shown:
        return None
    span = np.ptp(shown[-1][1]["Points"][:, :2], axis=0) + 1e-30
    width = min(6.0, max(1.8, 4.4 * span[0] / span[1]))  # one panel, for a plot 5.2 in tall
    fig, axes = plt.subplots(1, len(shown), figsize=(width * len(shown) + 1.0, 5.2), squeeze=False)
    for ax, (t, a) in zip(axes[0], shown):
        pts, conn, off, types = a["Points"] * 1e3, a["connectivity"], a["offsets"], a["types"]
        start = np.concatenate([[0], off[:-1]])
        tri = np.array([conn[s:s + 3] for s, k in zip(start, types) if k == 5], dtype=int)
        seg = np.array([conn[s:s + 2] for s, k in zip(start, types) if k == 3], dtype=int)
        body = a.get("body")
        if len(tri):
            colours = body[types == 5] if body is not None else np.zeros(len(tri))
            ax.tripcolor(pts[:, 0], pts[:, 1], tri, facecolors=colours, cmap="Pastel1",
                         edgecolors="none", vmin=0, vmax=8)
        if len(seg):
            from matplotlib.collections import LineCollection
            ax.add_collection(LineCollection(pts[seg][:, :, :2], colors="black", linewidths=0.7))
        ax.set_aspect("equal")
        ax.set_xlabel("x (mm)")
        ax.set_title("%.3g µs\nbroken joints: %d" % (t * 1e6, len(seg)), fontsize=10)
    axes[0][0].set_ylabel("y (mm)")
    fig.suptitle(title("cracks (broken joints)", summary), fontsize=11)
    fig.tight_layout()
    out = os.path.join(out_dir, "cracks.png")
    fig.savefig(out, dpi=DPI)
    plt.close(fig)
    return out


def last_fragment_table(run_dir):
    """The rows (dicts) of the last RUN_DIR/fragments/frame_*.csv, or None."""
    folder = os.path.join(run_dir, "fragments")
    try:
        tables = sorted(f for f in os.listdir(folder) if f.startswith("frame_") and f.endswith(".csv"))
    except OSError:
        return None
    if not tables:
        return None
    with open(os.path.join(folder, tables[-1]), newline="") as f:
        return list(csv.DictReader(f))


def fitted_count(fit, law, m):
    """N(>m) of one fit of summary.json's fragments block."""
    mass_key = next((k for k in fit if (k.startswith("mu_kg") or k.startswith("median_kg"))
                     and not k.endswith("_interval")), None)
    if mass_key is None:
        return None
    scale = fit[mass_key]
    if law == "lognormal":
        z = np.log(m / scale) / fit["sigma"] / math.sqrt(2.0)
        return fit["n0"] * 0.5 * np.array([math.erfc(v) for v in z])
    return fit["n0"] * np.exp(-(m / scale) ** fit["lambda"])


def plot_fragments(run_dir, out_dir, summary):
    """N(>m) with the fits, per body; the fragments' speed against their polar angle."""
    rows = last_fragment_table(run_dir)
    block = summary.get("fragments", {})
    if not rows or not block:
        return []
    # A fragment on a symmetry plane is one fragment with its image: its whole mass.
    mass_col = next((k for k in rows[0] if k.startswith("whole_mass_kg")),
                    next((k for k in rows[0] if k.startswith("mass_kg")), None))
    written = []
    for body, fits in block.get("bodies", {}).items():
        masses = np.array(sorted((float(r[mass_col]) for r in rows if r["body"] == body), reverse=True))
        if len(masses) < 3:
            continue
        fig, ax = plt.subplots(figsize=FIGSIZE)
        ax.step(masses, np.arange(1, len(masses) + 1), where="post", color="black",
                label="fragments (%d resolved, %d censored)" % (fits["resolved"], fits["censored"]))
        grid = np.geomspace(masses[-1] * 0.5, masses[0] * 2.0, 200)
        for law, fit in fits.get("fits", {}).items():
            if not fit.get("valid", True):
                continue
            n = fitted_count(fit, law, grid)
            if n is None:
                continue
            shape = fit.get("lambda", fit.get("sigma"))
            ax.plot(grid, n, label="%s (%s = %.3g, AIC %.1f)" % (
                law, "σ" if law == "lognormal" else "λ", shape, fit["aic"]))
        ax.set_xscale("log")
        ax.set_yscale("log")
        top = max([len(masses)] + [f.get("n0", 0) for f in fits.get("fits", {}).values()])
        ax.set_ylim(0.8, 2.0 * top)
        ax.set_xlabel("fragment mass m (%s)" % mass_col.split("mass_", 1)[1].replace("_per_", "/"))
        ax.set_ylabel("N(>m)")
        ax.legend(fontsize=8)
        ax.set_title(title("fragments of %s at %.3g µs" % (body, block["time_s"] * 1e6), summary),
                     fontsize=10)
        fig.tight_layout()
        safe = "".join(c if c.isalnum() or c in "-_" else "_" for c in body)
        out = os.path.join(out_dir, "fragments_%s.png" % safe)
        fig.savefig(out, dpi=DPI)
        plt.close(fig)
        written.append(out)
    vcols = [k for k in rows[0] if k.startswith("v") and k.endswith("_m_per_s")]
    v = np.array([[float(r[k]) for k in vcols] for r in rows])
    if len(v):
        axial = v[:, -1]
        lateral = np.sqrt(np.sum(v[:, :-1] ** 2, axis=1))
        angle = np.degrees(np.arctan2(lateral, axial))
        fig, ax = plt.subplots(figsize=FIGSIZE)
        for body in sorted({r["body"] for r in rows}):
            pick = np.array([r["body"] == body for r in rows])
            ax.scatter(angle[pick], np.hypot(axial[pick], lateral[pick]), s=8, label=body)
        ax.set_xlabel("polar angle of the velocity from +%s (deg)" % "xyz"[len(vcols) - 1])
        ax.set_ylabel("fragment speed (m/s)")
        ax.set_xlim(0, 180)
        ax.legend(fontsize=8)
        ax.set_title(title("fragment spray at %.3g µs" % (block["time_s"] * 1e6), summary), fontsize=10)
        fig.tight_layout()
        out = os.path.join(out_dir, "fragment_spray.png")
        fig.savefig(out, dpi=DPI)
        plt.close(fig)
        written.append(out)
    return written


def plot_fragment_snapshot(run_dir, out_dir, summary):
    """The last frame coloured by fragment id (the frames' `fragment` cell field): 2D cells as
    polygons, particles as dots; in 3D the cells' centres seen along the axis of least extent
    (a tube seen along its axis). Debris and eroded cells grey. None without such a frame."""
    if not summary.get("fragments"):
        return None
    frames = frames_of(run_dir)
    if not frames:
        return None
    from plot_frame import read_vtu  # meshio, only for runs with frames
    t, path = frames[-1]
    try:
        a = read_vtu(path)
    except Exception:  # a frame that meshio cannot read is left out, not fatal
        return None
    if "fragment" not in a or "types" not in a:
        return None
    pts, conn, off, types = a["Points"] * 1e3, a["connectivity"], a["offsets"], a["types"]
    start = np.concatenate([[0], off[:-1]])
    frag = np.asarray(a["fragment"], dtype=float)
    live = np.ones(len(types), dtype=bool) if "eroded" not in a else np.asarray(a["eroded"]) == 0
    cells = [conn[s:e] for s, e in zip(start, off)]
    flat = np.ptp(pts[:, 2]) == 0
    from matplotlib import colormaps
    from matplotlib.collections import PolyCollection
    cmap = colormaps["tab20"]
    colour = lambda f: (0.75, 0.75, 0.75, 1.0) if f < 0 else cmap(int(f) % 20)  # noqa: E731
    fig, ax = plt.subplots(figsize=(6.4, 6.0))
    if flat:
        polys = [pts[c][:, :2] for c, k, ok in zip(cells, types, live) if k != 1 and ok]
        cols = [colour(f) for f, k, ok in zip(frag, types, live) if k != 1 and ok]
        ax.add_collection(PolyCollection(polys, facecolors=cols, edgecolors="none"))
        dots = np.array([pts[c[0], :2] for c, k in zip(cells, types) if k == 1]).reshape(-1, 2)
        dcol = [colour(f) for f, k in zip(frag, types) if k == 1]
        if len(dots):
            ax.scatter(dots[:, 0], dots[:, 1], s=1.0, c=dcol, linewidths=0)
        u, w = 0, 1
    else:
        centre = np.array([pts[c].mean(axis=0) for c in cells])
        keep = live & (np.asarray(types) != 1)
        if not np.any(keep):
            keep = live
        depth = int(np.argmin(np.ptp(centre[keep], axis=0)))
        u, w = [d for d in range(3) if d != depth]
        order = np.argsort(centre[keep][:, depth])
        ax.scatter(centre[keep][order, u], centre[keep][order, w], s=2.0,
                   c=[colour(f) for f in frag[keep][order]], linewidths=0)
    ax.autoscale()
    ax.set_aspect("equal")
    ax.set_xlabel("%s (mm)" % "xyz"[u])
    ax.set_ylabel("%s (mm)" % "xyz"[w])
    ax.set_title(title("fragments at %.3g µs (colour: fragment id; grey: debris)" % (t * 1e6),
                       summary), fontsize=10)
    fig.tight_layout()
    out = os.path.join(out_dir, "fragment_snapshot.png")
    fig.savefig(out, dpi=DPI)
    plt.close(fig)
    return out


def main(argv):
    if len(argv) != 2:
        print("usage: plot_run.py RUN_DIR", file=sys.stderr)
        return 2
    run_dir = argv[1]
    if not os.path.isdir(run_dir):
        print("not a directory: %s" % run_dir, file=sys.stderr)
        return 2
    summary = load_summary(run_dir)
    out_dir = os.path.join(run_dir, "plots")
    os.makedirs(out_dir, exist_ok=True)
    written = []
    gauge_dir = os.path.join(run_dir, "gauges")
    if os.path.isdir(gauge_dir):
        for fname in sorted(os.listdir(gauge_dir)):
            if fname.endswith(".csv"):
                written.append(plot_gauge(os.path.join(gauge_dir, fname), out_dir, summary))
    energy = os.path.join(run_dir, "energy.csv")
    if os.path.isfile(energy):
        written.append(plot_energy(energy, out_dir, summary))
    history = os.path.join(run_dir, "history.csv")
    if os.path.isfile(history):
        written.extend(plot_history(history, out_dir, summary))
    written.append(plot_cracks(run_dir, out_dir, summary))
    written.extend(plot_fragments(run_dir, out_dir, summary))
    written.append(plot_fragment_snapshot(run_dir, out_dir, summary))
    written = [w for w in written if w]
    for w in written:
        print(w)
    if not written:
        print("no plots written (no usable gauges/*.csv or energy.csv in %s)" % run_dir)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
