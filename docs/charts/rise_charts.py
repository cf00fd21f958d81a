"""The rising-bubble validation case's chart and tables (make_charts.py imports this).

validation_rise.csv (one row per run) and validation_rise_track.csv (the air's
centroid height and mean vertical speed against time) -> charts/validation_rise.png
and the page blocks validation_rise (runs) and validation_rise_order (convergence,
validation_rise_order.csv).
"""
import math

import matplotlib.pyplot as plt

SOLVER_COLOURS = {"wcsph": "#1f77b4", "tait": "#2ca02c", "dfsph": "#d62728"}
MARKERS = {"0.5": "v", "1": "o", "2": "^"}


def _num(s):
    try:
        return float(s)
    except (TypeError, ValueError):
        return float("nan")


def _finite(x):
    return isinstance(x, float) and math.isfinite(x)


def _fmt(v, digits=3):
    x = _num(v)
    return f"{x:.{digits}g}" if _finite(x) else ("-" if v in (None, "", "nan") else str(v))


def _table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(out)


def chart_rise(rise, track, save, out_dir):
    """Three panels: height against time (default factor), U / U_ref against spacing, error against cost."""
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.6))
    ax = axes[0]
    keys = list(dict.fromkeys((r["solver"], r["spacing"], r["dt_factor"]) for r in (track or [])))
    dfsph = sorted({_num(k[1]) for k in keys if k[0] == "dfsph" and k[2] == "1"})
    for k in keys:
        if k[2] != "1":
            continue
        rows = [r for r in track if (r["solver"], r["spacing"], r["dt_factor"]) == k]
        shade = 0.35 + 0.65 * (1 - dfsph.index(_num(k[1])) / max(1, len(dfsph) - 1)) if k[0] == "dfsph" else 0.6
        ax.plot([_num(r["t"]) for r in rows], [_num(r["height"]) for r in rows],
                color=SOLVER_COLOURS.get(k[0], "grey"), alpha=shade, lw=1.0,
                label=f"{k[0]} s = {1e3 * _num(k[1]):.3g} mm")
    ref = next((r for r in (rise or []) if _finite(_num(r["u_ref"]))), None)
    if ref:
        lo, hi = _num(ref["window_low"]), _num(ref["window_high"])
        ax.axhspan(lo, hi, color="grey", alpha=0.12, lw=0, label="fit window")
        # The reference's slope through the window's bottom at the finest default run's crossing time.
        fine = [r for r in rise if r["solver"] == "dfsph" and r["dt_factor"] == "1" and _finite(_num(r["u"]))]
        if fine and track:
            f = min(fine, key=lambda r: _num(r["spacing"]))
            rows = [r for r in track if (r["solver"], r["spacing"], r["dt_factor"]) == ("dfsph", f["spacing"], "1")]
            t0 = next((_num(r["t"]) for r in rows if _num(r["height"]) >= lo), None)
            if t0 is not None:
                u = _num(f["u_ref"])
                ax.plot([t0, t0 + (hi - lo) / u], [lo, hi], "k--", lw=1, label="U_ref (Davies & Taylor x Collins)")
    ax.set_xlabel("t [s]"), ax.set_ylabel("air centroid above the floor [m]")
    ax.set_title("rising bubble: centroid (dt factor 1)")
    ax.legend(fontsize=6)
    ax.grid(True, alpha=0.25)

    ax = axes[1]
    for r in rise or []:
        x, y = _num(r["d_e_over_spacing"]), _num(r["u_over_u_ref"])
        if _finite(x) and _finite(y):
            ax.scatter(x, y, s=30, color=SOLVER_COLOURS.get(r["solver"], "grey"),
                       marker=MARKERS.get(r["dt_factor"], "s"), linewidths=0)
            if r["is_default"] == "1":
                ax.scatter(x, y, s=90, facecolors="none", edgecolors="black", linewidths=1.1)
    ax.axhline(1.0, color="black", lw=1)
    ax.axhspan(0.8, 1.2, color="#8fd18f", alpha=0.25, lw=0, label="within 20 %")
    ax.set_xlabel("bubble diameter / spacing"), ax.set_ylabel("U / U_ref")
    ax.set_ylim(0, 1.4)
    ax.set_title("rising bubble: speed against resolution")
    ax.legend(fontsize=7)
    ax.grid(True, alpha=0.25)

    ax = axes[2]
    for r in rise or []:
        x, y = _num(r["cost_2t"]), _num(r["error"])
        if _finite(x) and _finite(y) and y > 0:
            ax.scatter(x, y, s=30, color=SOLVER_COLOURS.get(r["solver"], "grey"),
                       marker=MARKERS.get(r["dt_factor"], "s"), linewidths=0)
            if r["is_default"] == "1":
                ax.scatter(x, y, s=90, facecolors="none", edgecolors="black", linewidths=1.1)
    ax.set_xscale("log"), ax.set_yscale("log")
    ax.set_xlabel("cost [wall s per simulated s, 2 threads]"), ax.set_ylabel("|U / U_ref - 1|")
    ax.set_title("rising bubble: error against cost")
    ax.grid(True, which="both", alpha=0.25)
    handles = [plt.Line2D([], [], marker="o", ls="", color=c, label=s) for s, c in SOLVER_COLOURS.items()
               if any(r["solver"] == s for r in (rise or []))]
    handles += [plt.Line2D([], [], marker=m, ls="", color="grey", label=f"dt factor {f}") for f, m in MARKERS.items()]
    handles.append(plt.Line2D([], [], marker="o", ls="", mfc="none", mec="black", label="default (dfsph, factor 1)"))
    fig.legend(handles=handles, loc="lower center", ncol=len(handles), frameon=False)
    fig.tight_layout(rect=(0, 0.08, 1, 1))
    save(fig, out_dir, "validation_rise")


def rise_tables(rise, order):
    t = {}
    if rise:
        t["validation_rise"] = _table(
            ["solver", "spacing [m]", "dt factor", "particles", "air particles", "d_e [cm]", "d_e / spacing",
             "U [m/s]", "U_inf [m/s]", "wall factor", "U / U_ref", "volume kept", "aspect", "cost 2 thr",
             "verdict", ""],
            [[r["solver"], _fmt(r["spacing"]), _fmt(r["dt_factor"]), _fmt(r["particles"], 6),
              _fmt(r["air_particles"]), _fmt(100 * _num(r["d_e"])), _fmt(r["d_e_over_spacing"], 2), _fmt(r["u"]),
              _fmt(r["u_inf"]), _fmt(r["wall_factor"]), _fmt(r["u_over_u_ref"]), _fmt(r["volume_kept"], 2),
              _fmt(r["aspect"], 2), _fmt(r["cost_2t"]),
              r["verdict"] if r["verdict"] == "stable" and _finite(_num(r["u"])) else r["reason"].replace("|", "/"),
              "**default**" if r["is_default"] == "1" else ""] for r in rise])
    rows = [o for o in (order or []) if o["case"] == "rise"]
    if rows:
        t["validation_rise_order"] = _table(
            ["metric", "solver", "dt factor", "order", "points", "spacings [m]"],
            [[o["metric"].replace("_", " "), o["solver"], _fmt(o["dt_factor"]), _fmt(o["order"]), _fmt(o["points"]),
              f"{_fmt(o['spacing_min'])} to {_fmt(o['spacing_max'])}"] for o in rows])
    return t
