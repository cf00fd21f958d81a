#!/usr/bin/python3
"""Charts of bench_sweep's CSV tables (docs/BENCHMARKS.md, docs/VALIDATION.md).

    /usr/bin/python3 docs/charts/make_charts.py CSV_DIR CHART_DIR [--page PAGE ...] [--svg]

Reads whichever of sweep.csv, sweep_runs.csv, stability.csv, scaling.csv,
sound_oscillator.csv, sound_radius.csv, knobs.csv exist in CSV_DIR and writes
PNG charts (and SVG with --svg) into CHART_DIR:
  error_vs_cost      error against cost (wall s per simulated s, 2 threads) per case
                     and metric, Pareto front drawn, the default settings ringed
  stability_map      solver x time-step factor x liquid/air density ratio, coloured
                     by verdict, the default cell framed; a row per case (rising
                     bubble, resting pool)
  scaling            time per particle-step against particles, 1 and 2 threads; speed-up
  sound_accuracy     oscillator error (dB) against cost per voice; radius rules' error
  knobs              cost of the same scene with each knob off
  validation         the validation cases against their published references:
                     hydrostatic pressure error against spacing (convergence) and
                     cost, the tank's pressure against rho g d, the dam break's
                     surge front against the experiments, its error against cost,
                     and the reference library's dam break beside ours (anchor)
  validation_capillary  surface tension: a resting bubble's pressure jump against
                     2 sigma / R, an oscillating drop's period and decay against Rayleigh
                     and Lamb, each against spacing and cost (validation_laplace.csv,
                     validation_drop.csv, validation_drop_series.csv)
  validation_voices  rendered bubble voices measured from their WAV against Minnaert's
                     frequency, Devin's damping and the glide model, and the error
                     against the mixer's cost per voice (validation_voices.csv)
  validation_rise    a resolved rising bubble against the spherical-cap terminal speed:
                     centroid against time, speed against resolution, error against
                     cost (validation_rise*.csv; rise_charts.py)
  validation_impact  drop impacts in Froude-Weber space against the regular-entrainment
                     band, and the measured impact numbers' error against cost
                     (validation_impact.csv; impact_chart.py)
With --page (repeatable), the tables between <!-- BEGIN name --> and <!-- END name -->
markers are regenerated from the CSVs in whichever of the pages has the markers (the
rest is left alone): docs/BENCHMARKS.md has the speed tables (sweep, scaling, sound,
knobs), docs/VALIDATION.md the stability map and the validation_* blocks.
A CSV_DIR written by `bench_sweep --only validation` fills the validation_*
blocks (its machine.csv the validation_machine block; the machine_voices.csv of a
`--scenes voices` run the validation_voices_machine block).
Needs Debian's python3-matplotlib (use /usr/bin/python3).
"""
import argparse
import csv
import math
import os
import re
import sys

import matplotlib
import matplotlib.ticker

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import rise_charts  # noqa: E402
import impact_chart  # noqa: E402

plt.rcParams.update({"svg.hashsalt": "minnaert", "font.size": 8, "figure.dpi": 90})
METADATA_PNG = {"Software": None}
METADATA_SVG = {"Date": None, "Creator": None}

SOLVER_COLOURS = {"wcsph": "#1f77b4", "tait": "#2ca02c", "dfsph": "#d62728"}
VERDICT_COLOURS = {"stable": "#8fd18f", "nan": "#e34a33", "escape": "#fdbb84",
                   "runaway_energy": "#fc8d59", "stalled": "#bdbdbd", "restless": "#9e9ac8"}


def read(path):
    if not os.path.exists(path):
        return None
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def num(s):
    try:
        return float(s)
    except (TypeError, ValueError):
        return float("nan")


def finite(x):
    return x is not None and not math.isnan(x) and not math.isinf(x)


WRITE_SVG = False


def save(fig, out_dir, name):
    os.makedirs(out_dir, exist_ok=True)
    fig.savefig(os.path.join(out_dir, name + ".png"), metadata=METADATA_PNG)
    if WRITE_SVG:
        fig.savefig(os.path.join(out_dir, name + ".svg"), metadata=METADATA_SVG)
    plt.close(fig)
    print("wrote", os.path.join(out_dir, name + (".{png,svg}" if WRITE_SVG else ".png")))


def pareto(points):
    """Indices of the non-dominated (cost, error) points, by ascending cost."""
    order = sorted((i for i, (c, e) in enumerate(points) if finite(c) and finite(e)),
                   key=lambda i: (points[i][0], points[i][1]))
    front, best = [], float("inf")
    for i in order:
        if points[i][1] < best:
            front.append(i)
            best = points[i][1]
    return front


def chart_error_vs_cost(rows, out_dir):
    panels = []
    for r in rows:
        key = (r["scene"], r["metric"])
        if key not in panels:
            panels.append(key)
    if not panels:
        return
    cols = 3
    nrows = (len(panels) + cols - 1) // cols
    fig, axes = plt.subplots(nrows, cols, figsize=(11, 3.1 * nrows), squeeze=False)
    for ax in axes.flat[len(panels):]:
        ax.axis("off")
    for ax, (scene, metric) in zip(axes.flat, panels):
        sel = [r for r in rows if r["scene"] == scene and r["metric"] == metric]
        errs = [num(r["error"]) for r in sel if finite(num(r["error"])) and num(r["error"]) > 0]
        floor = min(errs) / 3 if errs else 1e-6
        pts = []
        for r in sel:
            c, e = num(r["cost_2t"]), num(r["error"])
            pts.append((c, max(e, floor) if finite(e) else float("nan")))
        spacings = sorted({num(r["spacing"]) for r in sel})
        for r, (c, e) in zip(sel, pts):
            if not (finite(c) and finite(e)):
                continue
            rank = len(spacings) - 1 - spacings.index(num(r["spacing"])) if num(r["spacing"]) in spacings else 0
            size = 14 + 40 * rank  # finer spacing: larger marker
            ax.scatter(c, e, s=size, color=SOLVER_COLOURS.get(r["solver"], "grey"), alpha=0.75,
                       marker={"0.5": "v", "1": "o", "2": "^"}.get(r["dt_factor"], "s"), linewidths=0)
            if r.get("is_default") == "1":
                ax.scatter(c, e, s=size + 60, facecolors="none", edgecolors="black", linewidths=1.2)
        front = pareto(pts)
        if front:
            ax.plot([pts[i][0] for i in front], [pts[i][1] for i in front], "k--", lw=1, label="Pareto front")
        unstable = sum(1 for r in sel if r["verdict"] != "stable")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_title(f"{scene}: {metric.replace('_', ' ')}" + (f" ({unstable} unstable)" if unstable else ""))
        ax.set_xlabel("cost [wall s per simulated s, 2 threads]")
        ax.set_ylabel("error")
        ax.grid(True, which="both", alpha=0.25)
    handles = [plt.Line2D([], [], marker="o", ls="", color=c, label=s) for s, c in SOLVER_COLOURS.items()]
    handles += [plt.Line2D([], [], marker=m, ls="", color="grey", label=f"dt factor {f}")
                for f, m in (("0.5", "v"), ("1", "o"), ("2", "^"))]
    handles += [plt.Line2D([], [], marker="o", ls="", mfc="none", mec="black", label="default (dfsph, factor 1)"),
                plt.Line2D([], [], ls="--", color="black", label="Pareto front")]
    fig.legend(handles=handles, loc="lower center", ncol=len(handles), frameon=False)
    fig.suptitle("Error against cost (marker size: finer spacing is larger)")
    fig.tight_layout(rect=(0, 0.05, 1, 0.97))
    save(fig, out_dir, "error_vs_cost")


def chart_stability(rows, out_dir):
    scenes = list(dict.fromkeys(r.get("scene", "bubble") for r in rows))
    solvers = list(dict.fromkeys(r["solver"] for r in rows))
    factors = sorted({num(r["dt_factor"]) for r in rows})
    ratios = sorted({num(r["density_ratio"]) for r in rows})
    fig, axes = plt.subplots(len(scenes), len(solvers), figsize=(3.8 * len(solvers), 3.0 * len(scenes) + 0.5),
                             squeeze=False)
    titles = {"bubble": "rising bubble", "rest": "resting pool (calm after 0.5 s)"}
    label = {"stable": "ok", "nan": "NaN", "escape": "esc", "runaway_energy": "E!", "stalled": "slow",
             "restless": "moves"}
    for row, scene in enumerate(scenes):
        for ax, solver in zip(axes[row], solvers):
            for r in rows:
                if r["solver"] != solver or r.get("scene", "bubble") != scene:
                    continue
                x, y = factors.index(num(r["dt_factor"])), ratios.index(num(r["density_ratio"]))
                ax.add_patch(plt.Rectangle((x - 0.5, y - 0.5), 1, 1, color=VERDICT_COLOURS.get(r["verdict"], "white")))
                ax.text(x, y, label.get(r["verdict"], "?"), ha="center", va="center", fontsize=7)
                if r.get("is_default") == "1":
                    ax.add_patch(plt.Rectangle((x - 0.47, y - 0.47), 0.94, 0.94, fill=False, lw=2.2, ec="black"))
            ax.set_xlim(-0.5, len(factors) - 0.5)
            ax.set_ylim(-0.5, len(ratios) - 0.5)
            ax.set_xticks(range(len(factors)), [f"{f:g}" for f in factors])
            ax.set_yticks(range(len(ratios)), [f"{q:.4g}" for q in ratios])
            ax.set_xlabel("time-step factor (1 = default limits)")
            ax.set_ylabel("liquid/air density ratio")
            ax.set_title(f"{solver}: {titles.get(scene, scene)}")
    handles = [plt.Rectangle((0, 0), 1, 1, color=c, label=v) for v, c in VERDICT_COLOURS.items()]
    handles.append(plt.Rectangle((0, 0), 1, 1, fill=False, lw=2, ec="black", label="default"))
    fig.legend(handles=handles, loc="lower center", ncol=len(handles), frameon=False)
    fig.suptitle("Stability map")
    fig.tight_layout(rect=(0, 0.06, 1, 0.96))
    save(fig, out_dir, "stability_map")


def chart_scaling(rows, out_dir):
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 3.6))
    solvers = list(dict.fromkeys(r["solver"] for r in rows))
    for solver in solvers:
        col = SOLVER_COLOURS.get(solver, "grey")
        for threads, style in (("1", "--"), ("2", "-")):
            sel = [r for r in rows if r["solver"] == solver and r["threads"] == threads]
            a.plot([num(r["particles"]) for r in sel], [num(r["us_per_particle_step"]) for r in sel], style,
                   marker="o", ms=3, color=col, label=f"{solver}, {threads} thread{'s' if threads != '1' else ''}")
        sel = [r for r in rows if r["solver"] == solver and r["threads"] == "2"]
        b.plot([num(r["particles"]) for r in sel], [num(r["speedup"]) for r in sel], marker="o", ms=3, color=col,
               label=solver)
    a.set_xscale("log")
    a.set_xlabel("particles")
    a.set_ylabel("time per particle-step [us]")
    a.set_title("Time per particle-step (dam break)")
    a.grid(True, which="both", alpha=0.25)
    a.legend(fontsize=7)
    b.axhline(2.0, color="grey", lw=0.8, ls=":")
    b.axhline(1.0, color="grey", lw=0.8, ls=":")
    b.set_xscale("log")
    b.set_ylim(0, 2.2)
    b.set_xlabel("particles")
    b.set_ylabel("speed-up 1 -> 2 threads")
    b.set_title("Speed-up from 1 to 2 threads")
    b.grid(True, which="both", alpha=0.25)
    b.legend(fontsize=7)
    fig.tight_layout()
    save(fig, out_dir, "scaling")


def chart_sound(osc, radius, out_dir):
    fig, (a, b, c) = plt.subplots(1, 3, figsize=(13, 3.8))
    if osc:
        # One series per interpolation: the tone at 2011.7 Hz without glide (the others are in the table);
        # a point per table length, so the chart shows error against cost for each choice.
        modes = list(dict.fromkeys(r["interpolation"] for r in osc))
        tones = list(dict.fromkeys((r["frequency_hz"], r["damping_per_s"], r["glide"]) for r in osc))
        pick = tones[1 if len(tones) > 1 else 0]
        for mode, m in zip(modes, ("s", "o", "^", "D")):
            sel = [r for r in osc if r["interpolation"] == mode and
                   (r["frequency_hz"], r["damping_per_s"], r["glide"]) == pick]
            sel.sort(key=lambda r: num(r["table_length"]))
            xs = [num(r["ns_per_voice_sample"]) for r in sel]
            ys = [num(r["error_db"]) for r in sel]
            a.plot(xs, ys, marker=m, ms=4, lw=0.6, label=mode)
            for r, x, y in zip(sel, xs, ys):
                a.annotate(r["table_length"], (x, y), fontsize=5, xytext=(3, 2), textcoords="offset points")
        a.set_xlabel("cost [ns per voice-sample, 1024 voices]")
        a.set_ylabel("error against the exact damped sinusoid [dB]")
        a.set_title(f"Wave-table voice, {float(pick[0]):g} Hz (labels: table length)")
        a.grid(True, alpha=0.25)
        a.legend(fontsize=7, title="interpolation", title_fontsize=7)
    if radius:
        for rule, m in (("volume", "o"), ("farthest_exact", "s"), ("farthest_approx", "^")):
            sel = [r for r in radius if r["rule"] == rule]
            b.plot([num(r["radius_over_spacing"]) for r in sel], [100 * num(r["relative_error"]) for r in sel],
                   marker=m, ms=4, label=rule.replace("_", " "))
            c.plot([num(r["particles"]) for r in sel], [num(r["cluster_us"]) for r in sel], marker=m, ms=4,
                   label=rule.replace("_", " "))
        b.axhline(0, color="grey", lw=0.8)
        b.set_xlabel("sphere radius / particle spacing")
        b.set_ylabel("radius error [%]")
        b.set_title("Bubble radius rules on known spheres")
        b.grid(True, alpha=0.25)
        b.legend(fontsize=7)
        c.set_xscale("log")
        c.set_yscale("log")
        c.set_xlabel("air particles in the sphere")
        c.set_ylabel("clustering time [us]")
        c.set_title("Cost (volume radius rides on the cheaper pass)")
        c.grid(True, which="both", alpha=0.25)
        c.legend(fontsize=7)
    fig.tight_layout()
    save(fig, out_dir, "sound_accuracy")


def chart_knobs(rows, out_dir):
    fig, ax = plt.subplots(figsize=(8, 0.35 * len(rows) + 1.2))
    names = [r["configuration"] for r in rows]
    costs = [num(r["cost_2t"]) for r in rows]
    ax.barh(range(len(rows)), [c if finite(c) else 0 for c in costs],
            color=["#d62728" if i == 0 else "#1f77b4" for i in range(len(rows))])
    for i, (r, c) in enumerate(zip(rows, costs)):
        if not finite(c):  # did not run to the end: no cost to draw
            ax.annotate(r["verdict"], (0, i), xytext=(3, -3), textcoords="offset points", fontsize=7)
    ax.set_yticks(range(len(rows)), names)
    ax.invert_yaxis()
    ax.set_xlabel("cost [wall s per simulated s, 2 threads]")
    ax.set_title("What each knob saves (drop into a pool)")
    ax.grid(True, axis="x", alpha=0.25)
    fig.tight_layout()
    save(fig, out_dir, "knobs")


def chart_validation(runs, profile, front, reference, order, anchor, out_dir):
    fig, axes = plt.subplots(2, 3, figsize=(12, 7))
    markers = {"0.25": "<", "0.5": "v", "1": "o", "2": "^"}

    def scatter(ax, sel, x_of, y_of):
        for r in sel:
            x, y = x_of(r), y_of(r)
            if not (finite(x) and finite(y) and y > 0):
                continue
            ax.scatter(x, y, s=30, color=SOLVER_COLOURS.get(r["solver"], "grey"), alpha=0.8,
                       marker=markers.get(r["dt_factor"], "s"), linewidths=0)
            if r.get("is_default") == "1":
                ax.scatter(x, y, s=90, facecolors="none", edgecolors="black", linewidths=1.1)

    def front_line(ax, sel):
        pts = [(num(r["cost_2t"]), num(r["error"])) for r in sel]
        f = pareto(pts)
        if f:
            ax.plot([pts[i][0] for i in f], [pts[i][1] for i in f], "k--", lw=1)

    orders = {(o["case"], o["metric"], o["solver"], o["dt_factor"]): num(o["order"]) for o in (order or [])}
    # (a) hydrostatic pressure error against spacing
    ax = axes[0, 0]
    sel = [r for r in runs if r["case"] == "hydrostatic" and r["metric"] == "pressure_error"]
    scatter(ax, sel, lambda r: num(r["spacing"]), lambda r: num(r["error"]))
    for solver in dict.fromkeys(r["solver"] for r in sel):
        pts = sorted((num(r["spacing"]), num(r["error"])) for r in sel
                     if r["solver"] == solver and r["dt_factor"] == "1" and finite(num(r["error"])))
        if pts:
            q = orders.get(("hydrostatic", "pressure_error", solver, "1"), float("nan"))
            ax.plot([p[0] for p in pts], [p[1] for p in pts], color=SOLVER_COLOURS.get(solver, "grey"), lw=0.8,
                    label=f"{solver}, factor 1" + (f": order {q:.2f}" if finite(q) else ""))
    ax.set_xscale("log"), ax.set_yscale("log")
    ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.set_xlabel("spacing [m]"), ax.set_ylabel("|p - rho g d| / (rho g H)")
    ax.set_title("hydrostatic tank: pressure error")
    ax.legend(fontsize=7)
    ax.grid(True, which="both", alpha=0.25)
    # (b) the tank's pressure against rho g d (finest stable default-factor run per solver)
    ax = axes[0, 1]
    if profile:
        for solver in dict.fromkeys(r["solver"] for r in profile):
            rows = [r for r in profile if r["solver"] == solver and r["dt_factor"] == "1"]
            stable = {(r["solver"], r["spacing"]) for r in sel if finite(num(r["error"]))}
            rows = [r for r in rows if (r["solver"], r["spacing"]) in stable]
            if not rows:
                continue
            s = min(num(r["spacing"]) for r in rows)
            rows = [r for r in rows if num(r["spacing"]) == s]
            ax.plot([num(r["depth"]) for r in rows], [num(r["pressure"]) for r in rows], "o-", ms=3,
                    color=SOLVER_COLOURS.get(solver, "grey"), label=f"{solver}, s = {1e3 * s:.3g} mm")
        dmax = max(num(r["depth"]) for r in profile)
        ax.plot([0, dmax], [0, 998.2 * 9.81 * dmax], "k--", lw=1, label="rho g d")
        ax.legend(fontsize=7)
    ax.set_xlabel("depth d [m]"), ax.set_ylabel("pressure [Pa], time-averaged")
    ax.set_title("hydrostatic tank: pressure profile")
    ax.grid(True, alpha=0.25)
    # (c) hydrostatic error against cost
    ax = axes[0, 2]
    scatter(ax, sel, lambda r: num(r["cost_2t"]), lambda r: num(r["error"]))
    front_line(ax, sel)
    ax.set_xscale("log"), ax.set_yscale("log")
    ax.set_xlabel("cost [wall s per simulated s, 2 threads]"), ax.set_ylabel("pressure error")
    ax.set_title("hydrostatic tank: error against cost")
    ax.grid(True, which="both", alpha=0.25)
    # (d) dam-break front against the experiments
    ax = axes[1, 0]
    for series, mk in (("koshizuka_oka_1996", "s"), ("martin_moyce_1952_a1.125in", "D"),
                       ("martin_moyce_1952_a2.25in", "P")):
        pts = [(num(r["T"]), num(r["Z"])) for r in (reference or []) if r["series"] == series]
        if pts:
            ax.plot([p[0] for p in pts], [p[1] for p in pts], mk, color="black", ms=4, mfc="none",
                    label=series.replace("_", " "))
    if front:
        keys = list(dict.fromkeys((r["solver"], r["spacing"], r["dt_factor"]) for r in front))
        shown = [k for k in keys if k[2] == "1"]
        for k in shown:
            rows = [r for r in front if (r["solver"], r["spacing"], r["dt_factor"]) == k]
            spacings = sorted({num(x[1]) for x in shown if x[0] == k[0]})
            shade = 0.35 + 0.65 * (spacings.index(num(k[1])) / max(1, len(spacings) - 1) if len(spacings) > 1 else 1)
            ax.plot([num(r["T"]) for r in rows], [num(r["Z"]) for r in rows], color=SOLVER_COLOURS.get(k[0], "grey"),
                    lw=0.6 + 1.2 * (1 - shade + 0.35), alpha=shade,
                    label=f"{k[0]} {rows[0]['particles']} particles")
    ax.set_xlim(0, 3.3), ax.set_ylim(0.9, 4.1)
    ax.set_xlabel("T = t sqrt(2 g / a)"), ax.set_ylabel("Z = z / a")
    ax.set_title("dam break: surge front")
    ax.legend(fontsize=6, ncol=2)
    ax.grid(True, alpha=0.25)
    # (e) dam-break front error against cost
    ax = axes[1, 1]
    sel = [r for r in runs if r["case"] == "dambreak" and r["metric"] == "front_rms_vs_ko"]
    scatter(ax, sel, lambda r: num(r["cost_2t"]), lambda r: num(r["error"]))
    front_line(ax, sel)
    ax.set_xscale("log"), ax.set_yscale("log")
    ax.set_xlabel("cost [wall s per simulated s, 2 threads]"), ax.set_ylabel("RMS (Z - Z_exp), Koshizuka & Oka")
    ax.set_title("dam break: front error against cost")
    ax.grid(True, which="both", alpha=0.25)
    # (f) anchor: the reference library's dam break
    ax = axes[1, 2]
    if anchor:
        for r in anchor:
            c, e = num(r["cost_2t"]), num(r["avg_density_error"])
            if finite(c) and finite(e):
                ours = r["code"] == "minnaert"
                ax.scatter(c, 100 * e, s=60, marker="o" if ours else "*", color="#d62728" if ours else "black",
                           label=f"{r['code']} ({fmt(r['particles'], 6)} particles)")
        ax.legend(fontsize=7)
        ax.set_xscale("log")
    ax.set_xlabel("cost [wall s per simulated s, 2 threads]"), ax.set_ylabel("average density error [%]")
    ax.set_title("reference library's dam break (anchor)")
    ax.grid(True, which="both", alpha=0.25)
    handles = [plt.Line2D([], [], marker="o", ls="", color=c, label=s) for s, c in SOLVER_COLOURS.items()
               if any(r["solver"] == s for r in runs)]
    handles += [plt.Line2D([], [], marker=m, ls="", color="grey", label=f"dt factor {f}") for f, m in markers.items()]
    handles += [plt.Line2D([], [], marker="o", ls="", mfc="none", mec="black", label="default (dfsph, factor 1)"),
                plt.Line2D([], [], ls="--", color="black", label="Pareto front")]
    fig.legend(handles=handles, loc="lower center", ncol=len(handles), frameon=False)
    fig.suptitle("Validation against published references")
    fig.tight_layout(rect=(0, 0.04, 1, 0.97))
    save(fig, out_dir, "validation")


def chart_capillary(runs, laplace, drop, series, order, out_dir):
    """Surface tension against Laplace and Rayleigh (validation_laplace.csv, validation_drop*.csv)."""
    fig, axes = plt.subplots(2, 3, figsize=(12, 7))
    markers = {"0.5": "v", "1": "o", "2": "^"}
    runs = runs or []
    orders = {(o["case"], o["metric"], o["solver"], o["dt_factor"]): num(o["order"]) for o in (order or [])}

    def cost_of(case, metric, r):
        for v in runs:
            if v["case"] == case and v["metric"] == metric and v["solver"] == r["solver"] and \
                    v["spacing"] == r["spacing"] and v["dt_factor"] == r["dt_factor"]:
                return num(v["cost_2t"]), num(v["error"]), v.get("is_default") == "1"
        return float("nan"), float("nan"), False

    def against_cost(ax, case, metric, rows):
        pts = []
        for r in rows:
            c, e, default = cost_of(case, metric, r)
            if not (finite(c) and finite(e) and e > 0):
                continue
            pts.append((c, e))
            ax.scatter(c, e, s=30, color=SOLVER_COLOURS.get(r["solver"], "grey"), marker=markers.get(r["dt_factor"], "s"))
            ax.annotate(f"R/s {fmt(r['radius_spacings'], 2)}", (c, e), fontsize=6, xytext=(3, 3),
                        textcoords="offset points")
            if default:
                ax.scatter(c, e, s=90, facecolors="none", edgecolors="black", linewidths=1.1)
        f = pareto(pts)
        if f:
            ax.plot([pts[i][0] for i in f], [pts[i][1] for i in f], "k--", lw=1)
        ax.set_xscale("log"), ax.set_yscale("log")
        ax.set_xlabel("cost [wall s per simulated s, 2 threads]")
        ax.grid(True, which="both", alpha=0.25)

    def ratio_vs_resolution(ax, rows, key, label, colour, q=None):
        sel = sorted((num(r["radius_spacings"]), num(r[key])) for r in rows
                     if r["dt_factor"] == "1" and finite(num(r[key])))
        if sel:
            ax.plot([p[0] for p in sel], [p[1] for p in sel], "o-", color=colour, ms=4,
                    label=label + (f" (error order {q:.2f})" if q is not None and finite(q) else ""))
        for r in rows:
            if r["dt_factor"] != "1" and finite(num(r[key])):
                ax.scatter(num(r["radius_spacings"]), num(r[key]), color=colour, marker=markers.get(r["dt_factor"], "s"))

    # (a) Laplace: jump / (2 sigma / R) against R / spacing
    ax = axes[0, 0]
    laplace = laplace or []
    ratio_vs_resolution(ax, laplace, "ratio", "dfsph, factor 1", SOLVER_COLOURS["dfsph"],
                        orders.get(("laplace", "jump_error", "dfsph", "1")))
    ax.axhline(1, color="black", lw=1, ls="--", label="2 sigma / R (Laplace)")
    ax.axhspan(0.8, 1.2, color="grey", alpha=0.15, label="+-20 %")
    ax.set_xlabel("bubble radius R / spacing"), ax.set_ylabel("jump / (2 sigma / R)")
    ax.set_title("resting bubble: pressure jump")
    ax.legend(fontsize=7)
    ax.grid(True, alpha=0.25)
    # (b) Laplace: error against cost
    ax = axes[0, 1]
    against_cost(ax, "laplace", "jump_error", laplace)
    ax.set_ylabel("|jump / (2 sigma / R) - 1|")
    ax.set_title("resting bubble: error against cost")
    # (c) drop: elongation against time, with Rayleigh's period and Lamb's decay
    ax = axes[0, 2]
    drop = drop or []
    default = [r for r in drop if r["dt_factor"] == "1"]
    shown = sorted(default, key=lambda r: num(r["radius_spacings"]))
    for k, r in enumerate(shown):
        pts = [(num(x["t"]), num(x["elongation"])) for x in (series or [])
               if (x["solver"], x["spacing"], x["dt_factor"]) == (r["solver"], r["spacing"], r["dt_factor"])]
        shade = 0.35 + 0.65 * k / max(1, len(shown) - 1)
        ax.plot([p[0] for p in pts], [p[1] for p in pts], color=SOLVER_COLOURS.get(r["solver"], "grey"), alpha=shade,
                lw=0.8, label=f"{r['solver']} R/s {fmt(r['radius_spacings'], 2)}")
    if shown:
        r = shown[-1]
        w, g, a = 2 * math.pi / num(r["period_rayleigh"]), num(r["decay_lamb"]), num(r["amplitude"])
        tmax = max(num(x["t"]) for x in series) if series else 1
        ts = [tmax * i / 400 for i in range(401)]
        ax.plot(ts, [a * math.exp(-g * t) * math.sin(w * t) for t in ts], "k--", lw=1,
                label="Rayleigh period, Lamb decay")
    ax.set_xlabel("t [s]"), ax.set_ylabel("elongation (I_yy - (I_xx + I_zz)/2) / tr I")
    ax.set_title("oscillating drop (l = 2)")
    ax.legend(fontsize=6)
    ax.grid(True, alpha=0.25)
    # (d) drop: period and decay against Rayleigh and Lamb
    ax = axes[1, 0]
    ratio_vs_resolution(ax, drop, "period_ratio", "period / Rayleigh's", "#d62728",
                        orders.get(("drop", "period_error", "dfsph", "1")))
    ratio_vs_resolution(ax, drop, "decay_ratio", "decay rate / Lamb's", "#9467bd",
                        orders.get(("drop", "decay_error", "dfsph", "1")))
    ax.axhline(1, color="black", lw=1, ls="--")
    ax.set_xlabel("drop radius R / spacing"), ax.set_ylabel("ratio to the reference")
    ax.set_title("oscillating drop: period and decay")
    ax.legend(fontsize=7)
    ax.grid(True, alpha=0.25)
    # (e), (f) drop: errors against cost
    ax = axes[1, 1]
    against_cost(ax, "drop", "period_error", drop)
    ax.set_ylabel("|T / T_Rayleigh - 1|")
    ax.set_title("oscillating drop: period error against cost")
    ax = axes[1, 2]
    against_cost(ax, "drop", "decay_error", drop)
    ax.set_ylabel("|gamma / gamma_Lamb - 1|")
    ax.set_title("oscillating drop: decay error against cost")
    handles = [plt.Line2D([], [], marker=m, ls="", color="grey", label=f"dt factor {f}") for f, m in markers.items()]
    handles += [plt.Line2D([], [], marker="o", ls="", mfc="none", mec="black", label="default (dfsph, factor 1)"),
                plt.Line2D([], [], ls="--", color="black", label="Pareto front")]
    fig.legend(handles=handles, loc="lower center", ncol=len(handles), frameon=False)
    fig.suptitle("Surface tension against Laplace (resting bubble) and Rayleigh / Lamb (oscillating drop)")
    fig.tight_layout(rect=(0, 0.04, 1, 0.97))
    save(fig, out_dir, "validation_capillary")


INTERP_MARKERS = {"none": "s", "linear": "o", "cubic": "D"}


def chart_voices(rows, out_dir):
    """Rendered bubble voices (validation_voices.csv) against their references."""
    fig, axes = plt.subplots(2, 2, figsize=(10, 7.5))
    default = [r for r in rows if r["interpolation"] == "linear" and r["table_length"] == "2048"]
    if not default:
        default = [r for r in rows if r["is_default"] == "1"]
    osc0 = (default[0]["interpolation"], default[0]["table_length"]) if default else None

    def sel(model, glide, src=None):
        return sorted((r for r in (default if src is None else src) if r["damping_model"] == model and num(r["glide"]) == glide),
                      key=lambda r: num(r["radius"]))
    glide_on = max((num(r["glide"]) for r in rows), default=0.0)
    # (a) frequency error against Minnaert
    ax = axes[0, 0]
    cheap = [r for r in rows if r["interpolation"] == "none" and r["table_length"] == "16"]
    for src, colour, name in ((default, "#d62728", f"{osc0[0]}, L {osc0[1]}" if osc0 else ""),
                              (cheap, "grey", "none, L 16")):
        for glide, mk in ((0.0, "o"), (glide_on, "^")):
            pts = [(1e3 * num(r["radius"]), abs(num(r["f_error"]))) for r in sel("devin", glide, src)]
            pts = [p for p in pts if finite(p[1]) and p[1] > 0]
            if pts:
                ax.plot([p[0] for p in pts], [p[1] for p in pts], mk + "-", color=colour, ms=4, lw=0.8,
                        label=f"{name}, glide {glide:g}")
    ax.axhline(0.01, color="black", ls=":", lw=0.8, label="test bound 1 %")
    ax.set_xscale("log"), ax.set_yscale("log")
    ax.set_xlabel("bubble radius R [mm]"), ax.set_ylabel("|f_start / f_Minnaert - 1|")
    ax.set_title("voices: frequency against Minnaert (eq. 2.8)")
    ax.legend(fontsize=7)
    ax.grid(True, which="both", alpha=0.25)
    # (b) decay rate against Devin 1959 and van den Doel's fit
    ax = axes[0, 1]
    dv, vd = sel("devin", 0.0), sel("vanDenDoel", 0.0)
    if dv:
        ax.plot([1e3 * num(r["radius"]) for r in dv], [num(r["decay_devin"]) for r in dv], "k-", lw=1,
                label="Devin 1959 (published total damping)")
    if vd:
        ax.plot([1e3 * num(r["radius"]) for r in vd], [num(r["decay_model"]) for r in vd], "k--", lw=1,
                label="van den Doel 2005 fit")
    for model, colour in (("devin", "#d62728"), ("vanDenDoel", "#1f77b4")):
        for glide, mk in ((0.0, "o"), (glide_on, "^")):
            pts = [(1e3 * num(r["radius"]), num(r["decay_measured"])) for r in sel(model, glide)]
            pts = [p for p in pts if finite(p[1])]
            if pts:
                ax.plot([p[0] for p in pts], [p[1] for p in pts], mk, color=colour, ms=5, mfc="none",
                        label=f"measured, {model} voice, glide {glide:g}")
    ax.set_xscale("log"), ax.set_yscale("log")
    ax.set_xlabel("bubble radius R [mm]"), ax.set_ylabel("amplitude decay rate d [1/s]")
    ax.set_title("voices: decay from the WAV against the damping models")
    ax.legend(fontsize=6)
    ax.grid(True, which="both", alpha=0.25)
    # (c) glide: the rise of the instantaneous frequency
    ax = axes[1, 0]
    for model, colour in (("devin", "#d62728"), ("vanDenDoel", "#1f77b4")):
        g = sel(model, glide_on)
        if g:
            ax.plot([1e3 * num(r["radius"]) for r in g], [num(r["rise_model"]) for r in g], "-", color=colour, lw=1,
                    label=f"model xi d, {model}")
            ax.plot([1e3 * num(r["radius"]) for r in g], [num(r["rise_measured"]) for r in g], "^", color=colour,
                    ms=5, mfc="none", label=f"measured, {model}")
    ax.set_xscale("log"), ax.set_yscale("log")
    ax.set_xlabel("bubble radius R [mm]"), ax.set_ylabel("(df/dt) / f_start [1/s]")
    ax.set_title(f"voices: pitch glide (xi = {glide_on:g}) against f0 (1 + xi d t)")
    ax.legend(fontsize=7)
    ax.grid(True, which="both", alpha=0.25)
    # (d) error against the mixer's cost per voice, per oscillator setting
    ax = axes[1, 1]
    groups = {}
    for r in rows:
        if r["damping_model"] == "devin":
            groups.setdefault((r["interpolation"], r["table_length"]), []).append(r)
    for metric, colour, label in (("f_error", "#9467bd", "max |f error|"),
                                  ("decay_error_model", "#2ca02c", "max |decay error| (vs the voice's model)")):
        pts = []
        for (interp, length), g in groups.items():
            e = max((abs(num(r[metric])) for r in g if finite(num(r[metric]))), default=float("nan"))
            c = num(g[0]["ns_per_voice_sample"])
            if finite(c) and finite(e) and e > 0:
                pts.append((c, e))
                ax.scatter(c, e, s=30, color=colour, marker=INTERP_MARKERS.get(interp, "x"))
                ax.annotate(length, (c, e), fontsize=6, xytext=(3, 2), textcoords="offset points")
                if (interp, length) == osc0:
                    ax.scatter(c, e, s=90, facecolors="none", edgecolors="black", linewidths=1.1)
        f = pareto(pts)
        if f:
            ax.plot([pts[i][0] for i in f], [pts[i][1] for i in f], "--", color=colour, lw=1, label=label)
    ax.set_yscale("log")
    ax.set_xlabel("mixer cost [ns per voice-sample]"), ax.set_ylabel("largest error over radii and glide")
    ax.set_title("voices: error against cost (label: table length)")
    handles = [plt.Line2D([], [], marker=m, ls="", color="grey", label=i) for i, m in INTERP_MARKERS.items()]
    handles += [plt.Line2D([], [], marker="o", ls="", mfc="none", mec="black", label="default")]
    leg = ax.legend(fontsize=7, loc="upper right")
    ax.add_artist(leg)
    ax.legend(handles=handles, fontsize=7, loc="lower left")
    ax.grid(True, which="both", alpha=0.25)
    fig.suptitle("Bubble voices rendered through the audio path, measured from the WAV")
    fig.tight_layout(rect=(0, 0, 1, 0.96))
    save(fig, out_dir, "validation_voices")


# ---------------------------------------------------------------- page tables

def fmt(v, digits=3):
    x = num(v)
    if not finite(x):
        return str(v)
    return f"{x:.{digits}g}"


def table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(out)


def page_tables(d):
    t = {}
    if d.get("machine"):
        m = {r["key"]: r["value"] for r in d["machine"]}
        t["machine"] = (f"Last run: {m.get('configuration', '?')} configuration "
                        f"({m.get('parts', '?')}), on {m.get('cpu', '?')} with "
                        f"{fmt(m.get('hardware threads', '?'))} hardware threads; bench_sweep took "
                        f"{fmt(m.get('run time [s]', '?'))} s.")
    if d.get("sweep"):
        rows = [r for r in d["sweep"] if r["pareto"] == "1"]
        t["pareto"] = table(["case", "metric", "solver", "spacing [m]", "dt factor", "particles", "error",
                             "cost 2 thr", "cost 1 thr"],
                            [[r["scene"], r["metric"].replace("_", " "), r["solver"], fmt(r["spacing"]),
                              fmt(r["dt_factor"]), fmt(r["particles"], 6), fmt(r["error"]), fmt(r["cost_2t"]),
                              fmt(r["cost_1t"])] for r in rows])
        defaults = [r for r in d["sweep"] if r["is_default"] == "1"]
        t["defaults"] = table(["case", "metric", "spacing [m]", "particles", "error", "cost 2 thr", "on front"],
                              [[r["scene"], r["metric"].replace("_", " "), fmt(r["spacing"]), fmt(r["particles"], 6),
                                fmt(r["error"]), fmt(r["cost_2t"]), "yes" if r["pareto"] == "1" else "no"]
                               for r in defaults])
    if d.get("stability"):
        rows = d["stability"]
        unstable = [r for r in rows if r["verdict"] != "stable"]
        counts = []
        for scene in dict.fromkeys(r.get("scene", "bubble") for r in rows):
            sel = [r for r in rows if r.get("scene", "bubble") == scene]
            counts.append(f"{scene}: {sum(r['verdict'] == 'stable' for r in sel)} of {len(sel)}")
        default = [f"{r.get('scene', 'bubble')} {r['verdict']}" for r in rows if r.get("is_default") == "1"]
        t["stability"] = (f"Stable cells: {'; '.join(counts)}. The default cell (dfsph, factor 1, 829): "
                          f"{', '.join(default) or '-'}. Unstable cells:\n\n" +
                          table(["case", "solver", "dt factor", "density ratio", "verdict", "reason"],
                                [[r.get("scene", "bubble"), r["solver"], fmt(r["dt_factor"]), fmt(r["density_ratio"], 4),
                                  r["verdict"], r["reason"].replace("|", "/")] for r in unstable])
                          if unstable else f"All {len(rows)} cells stable.")
    if d.get("scaling"):
        t["scaling"] = table(["solver", "particles", "threads", "ms / step", "us / particle-step", "speed-up",
                              "solver iterations"],
                             [[r["solver"], fmt(r["particles"], 7), r["threads"], fmt(r["ms_per_step"]),
                               fmt(r["us_per_particle_step"]), fmt(r["speedup"]), fmt(r["solver_iterations"])]
                              for r in d["scaling"]])
    if d.get("sound_oscillator"):
        t["oscillator"] = table(["interpolation", "table length", "tone", "error [dB]", "ns / voice-sample",
                                 "voices per core (real time)"],
                                [[r["interpolation"], r["table_length"],
                                  f"{fmt(r['frequency_hz'])} Hz, d {fmt(r['damping_per_s'])}/s, glide {fmt(r['glide'])}",
                                  fmt(r["error_db"]), fmt(r["ns_per_voice_sample"]),
                                  fmt(r["voices_per_core_realtime"], 4)] for r in d["sound_oscillator"]])
    if d.get("sound_radius"):
        t["radius"] = table(["rule", "R / spacing", "particles", "error [%]", "cluster time [us]"],
                            [[r["rule"], fmt(r["radius_over_spacing"]), fmt(r["particles"], 6),
                              fmt(100 * num(r["relative_error"])), fmt(r["cluster_us"])] for r in d["sound_radius"]])
    if d.get("knobs"):
        t["knobs"] = table(["configuration", "particles", "verdict", "cost 2 thr", "saving", "bubbles ms/frame",
                            "surface ms/frame", "bubbles", "mean radius [mm]", "sub-grid spawned"],
                           [[r["configuration"], fmt(r["particles"], 6), r["verdict"], fmt(r["cost_2t"]),
                             (f"{100 * num(r['saving_vs_full']):.0f} %" if finite(num(r['saving_vs_full'])) else "-"), fmt(r["bubbles_ms_per_frame"]),
                             fmt(r["surface_ms_per_frame"]), fmt(r["bubble_count"]),
                             fmt(1e3 * num(r["mean_bubble_radius"])), fmt(r["subgrid_spawned"])]
                            for r in d["knobs"]])
    if d.get("validation"):
        v = d["validation"]

        def runs_of(case):
            out = {}
            for r in v:
                if r["case"] == case:
                    out.setdefault((r["solver"], r["spacing"], r["dt_factor"]), {})[r["metric"]] = r
            return out

        def base(k, m):
            r = next(iter(m.values()))
            return [k[0], fmt(k[1]), fmt(k[2]), fmt(r["particles"], 6)]

        def tail(m):
            r = next(iter(m.values()))
            verdict = r["verdict"] if r["verdict"] == "stable" else r["reason"].replace("|", "/")
            return [fmt(r["cost_2t"]), fmt(r["divergence_iterations"]) + " + " + fmt(r["solver_iterations"]),
                    verdict, "**default**" if r["is_default"] == "1" else ""]

        h = runs_of("hydrostatic")
        t["validation_hydrostatic"] = table(
            ["solver", "spacing [m]", "dt factor", "particles", "pressure error", "density error", "cost 2 thr",
             "iterations a step (div + density)", "verdict", ""],
            [base(k, m) + [fmt(m.get("pressure_error", {}).get("error")), fmt(m.get("density_error", {}).get("error"))]
             + tail(m) for k, m in h.items()])
        b = runs_of("dambreak")
        t["validation_dambreak"] = table(
            ["solver", "spacing [m]", "dt factor", "particles", "front RMS vs K&O [a]", "outside scatter [a]",
             "bias [a]", "density error", "cost 2 thr", "iterations a step (div + density)", "verdict", ""],
            [base(k, m) + [fmt(m.get(x, {}).get("error")) for x in
                           ("front_rms_vs_ko", "front_outside_scatter", "front_bias_vs_ko", "density_error")]
             + tail(m) for k, m in b.items()])
    if d.get("validation_laplace"):
        def cost_row(case, metric, r):
            for v in d.get("validation") or []:
                if v["case"] == case and v["metric"] == metric and v["solver"] == r["solver"] and \
                        v["spacing"] == r["spacing"] and v["dt_factor"] == r["dt_factor"]:
                    return v
            return {}

        rows = []
        for r in d["validation_laplace"]:
            v = cost_row("laplace", "jump_error", r)
            rows.append([r["solver"], fmt(r["spacing"]), fmt(r["dt_factor"]), fmt(r["particles"], 6),
                         fmt(r["radius_spacings"], 2), fmt(r["jump"]), fmt(r["laplace"]), fmt(r["ratio"]),
                         fmt(v.get("error", "nan")), f"{100 * num(r['shape']):.2g} %", fmt(r["max_liquid_speed"], 2),
                         fmt(v.get("cost_2t", "nan")), r["verdict"], "**default**" if v.get("is_default") == "1" else ""])
        t["validation_laplace"] = table(
            ["solver", "spacing [m]", "dt factor", "particles", "R / spacing", "jump [Pa]", "2 sigma / R [Pa]",
             "ratio", "error", "rms radius off a ball's", "liquid's top speed [m/s]", "cost 2 thr", "verdict", ""], rows)
    if d.get("validation_drop"):
        rows = []
        for r in d["validation_drop"]:
            v = cost_row("drop", "period_error", r) if d.get("validation_laplace") else {}
            if not v:
                v = next((x for x in d.get("validation") or [] if x["case"] == "drop" and
                          x["metric"] == "period_error" and x["solver"] == r["solver"] and
                          x["spacing"] == r["spacing"] and x["dt_factor"] == r["dt_factor"]), {})
            rows.append([r["solver"], fmt(r["spacing"]), fmt(r["dt_factor"]), fmt(r["particles"], 6),
                         fmt(r["radius_spacings"], 2), fmt(r["period"]), fmt(r["period_rayleigh"]),
                         fmt(r["period_ratio"]), fmt(r["decay"]), fmt(r["decay_lamb"]), fmt(r["decay_ratio"]),
                         fmt(v.get("cost_2t", "nan")), r["verdict"], "**default**" if v.get("is_default") == "1" else ""])
        t["validation_drop"] = table(
            ["solver", "spacing [m]", "dt factor", "particles", "R / spacing", "period [s]", "Rayleigh [s]",
             "ratio", "decay [1/s]", "Lamb [1/s]", "ratio", "cost 2 thr", "verdict", ""], rows)
    if d.get("validation_order"):
        t["validation_order"] = table(["case", "metric", "solver", "dt factor", "order", "points", "spacings [m]"],
                                      [[r["case"], r["metric"].replace("_", " "), r["solver"], fmt(r["dt_factor"]),
                                        fmt(r["order"]), fmt(r["points"]),
                                        f"{fmt(r['spacing_min'])} to {fmt(r['spacing_max'])}"]
                                       for r in d["validation_order"]])
    if d.get("validation_anchor"):
        t["validation_anchor"] = table(["code", "case", "particles", "cost 2 thr", "average density error [%]",
                                        "source"],
                                       [[r["code"], r["case"], fmt(r["particles"], 6), fmt(r["cost_2t"]),
                                         fmt(100 * num(r["avg_density_error"])), r["source"]]
                                        for r in d["validation_anchor"]])
    if d.get("validation_voices"):
        v = d["validation_voices"]
        default = [r for r in v if r["interpolation"] == "linear" and r["table_length"] == "2048"]

        def pct(x):
            return fmt(100 * num(x))
        t["validation_voices"] = table(
            ["damping model", "glide", "R [mm]", "f Minnaert [Hz]", "f measured [Hz]", "f error [%]",
             "d model [1/s]", "d Devin [1/s]", "d measured [1/s]", "vs model [%]", "vs Devin [%]",
             "rise model [1/s]", "rise measured [1/s]", "rise error [%]", ""],
            [[r["damping_model"], fmt(r["glide"]), fmt(1e3 * num(r["radius"])), fmt(r["f_minnaert"], 5),
              fmt(r["f_measured"], 5), pct(r["f_error"]), fmt(r["decay_model"], 4), fmt(r["decay_devin"], 4),
              fmt(r["decay_measured"], 4), pct(r["decay_error_model"]), pct(r["decay_error_devin"]),
              fmt(r["rise_model"]), fmt(r["rise_measured"]), pct(r["rise_error"]) if num(r["glide"]) > 0 else "-",
              "**default**" if r["is_default"] == "1" else ""] for r in default])
        groups = {}
        for r in v:
            if r["damping_model"] == "devin":
                groups.setdefault((r["interpolation"], r["table_length"]), []).append(r)

        def worst(g, k):
            return fmt(100 * max((abs(num(r[k])) for r in g if finite(num(r[k]))), default=float("nan")))
        t["validation_voices_cost"] = table(
            ["interpolation", "table length", "ns / voice-sample", "max f error [%]", "max decay error [%]",
             "max rise error [%]", "voices", ""],
            [[i, length, fmt(g[0]["ns_per_voice_sample"]), worst(g, "f_error"), worst(g, "decay_error_model"),
              worst([r for r in g if num(r["glide"]) > 0], "rise_error"), str(len(g)),
              "**default**" if any(r["is_default"] == "1" for r in g) else ""]
             for (i, length), g in groups.items()])
    if d.get("machine_voices"):  # bench_sweep --only validation --scenes voices
        m = {r["key"]: r["value"] for r in d["machine_voices"]}
        t["validation_voices_machine"] = (f"Last run: {m.get('configuration', '?')} configuration "
                                          f"(validation, voices only), on {m.get('cpu', '?')} with "
                                          f"{fmt(m.get('hardware threads', '?'))} hardware threads; bench_sweep took "
                                          f"{fmt(m.get('run time [s]', '?'))} s.")
    if d.get("validation_impact"):
        t.update(impact_chart.impact_tables(d["validation_impact"], num, fmt, table))
    if d.get("machine_impact"):  # bench_sweep --only validation --scenes impact
        m = {r["key"]: r["value"] for r in d["machine_impact"]}
        t["validation_impact_machine"] = (f"Last run: {m.get('configuration', '?')} configuration "
                                          f"(validation, impact only), on {m.get('cpu', '?')} with "
                                          f"{fmt(m.get('hardware threads', '?'))} hardware threads; bench_sweep took "
                                          f"{fmt(m.get('run time [s]', '?'))} s.")
    if "machine" in t and d.get("machine") and any(r["key"] == "parts" and r["value"] == "validation"
                                                   for r in d["machine"]):
        t["validation_machine"] = t.pop("machine")
    return t


def update_pages(pages, tables):
    texts = {}
    for page in pages:
        with open(page) as f:
            texts[page] = f.read()
    for name, body in tables.items():
        pattern = re.compile(r"(<!-- BEGIN %s -->\n).*?(<!-- END %s -->)" % (name, name), re.S)
        found = 0
        for page in pages:
            texts[page], n = pattern.subn(lambda m: m.group(1) + body + "\n" + m.group(2), texts[page])
            found += n
        if found == 0:
            print(f"note: no <!-- BEGIN {name} --> marker in {', '.join(pages)}", file=sys.stderr)
    for page in pages:
        with open(page, "w") as f:
            f.write(texts[page])
        print("updated", page)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("csv_dir")
    ap.add_argument("chart_dir")
    ap.add_argument("--page", action="append", default=[],
                    help="Markdown page whose marked tables are regenerated (repeatable)")
    ap.add_argument("--svg", action="store_true", help="also write SVG (larger files; PNG only by default)")
    args = ap.parse_args()
    global WRITE_SVG
    WRITE_SVG = args.svg
    names = ["machine", "sweep", "sweep_runs", "stability", "scaling", "sound_oscillator", "sound_radius", "knobs",
             "validation", "validation_profile", "validation_front", "validation_reference", "validation_order",
             "validation_anchor", "validation_voices", "machine_voices", "validation_rise", "validation_rise_track",
             "validation_rise_order", "validation_laplace", "validation_drop", "validation_drop_series",
             "validation_impact", "machine_impact"]
    d = {n: read(os.path.join(args.csv_dir, n + ".csv")) for n in names}
    if not any(d.values()):
        print(f"make_charts: no bench_sweep CSV in {args.csv_dir}", file=sys.stderr)
        return 1
    if d["sweep"]:
        chart_error_vs_cost(d["sweep"], args.chart_dir)
    if d["stability"]:
        chart_stability(d["stability"], args.chart_dir)
    if d["scaling"]:
        chart_scaling(d["scaling"], args.chart_dir)
    if d["sound_oscillator"] or d["sound_radius"]:
        chart_sound(d["sound_oscillator"], d["sound_radius"], args.chart_dir)
    if d["knobs"]:
        chart_knobs(d["knobs"], args.chart_dir)
    if d["validation"]:
        chart_validation(d["validation"], d["validation_profile"], d["validation_front"], d["validation_reference"],
                         d["validation_order"], d["validation_anchor"], args.chart_dir)
    if d["validation_voices"]:
        chart_voices(d["validation_voices"], args.chart_dir)
    if d["validation_rise"]:
        rise_charts.chart_rise(d["validation_rise"], d["validation_rise_track"], save, args.chart_dir)
    if d["validation_laplace"] or d["validation_drop"]:
        chart_capillary(d["validation"], d["validation_laplace"], d["validation_drop"], d["validation_drop_series"],
                        d["validation_order"], args.chart_dir)
    if d["validation_impact"]:
        impact_chart.chart_impact(d["validation_impact"], args.chart_dir, num, finite, save)
    if args.page:
        tables = page_tables(d)
        tables.update(rise_charts.rise_tables(d["validation_rise"], d["validation_rise_order"]))
        update_pages(args.page, tables)
    return 0


if __name__ == "__main__":
    sys.exit(main())
