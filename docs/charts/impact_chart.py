"""The drop-impact validation case (validation_impact.csv): chart and page tables.

Used by make_charts.py; not run alone. Chart validation_impact:
  left   Froude-Weber plane (log-log) with Oguz & Prosperetti's regular-entrainment
         band, rain drops of 0.8 to 1.2 mm at terminal speed, the resolved runs
         (filled: the SPH closed liquid over air after contact) and the pipeline runs
         (set numbers, with the sub-grid model's measured numbers and the regime it fired)
  middle error against cost: the pipeline's measured We and Fr against the set ones
         (|ln| of the ratio) per spacing
  right  the resolved runs' cost against the drop's diameter in spacings
"""
import math

import matplotlib.pyplot as plt


def band(fr):
    """Oguz & Prosperetti 1990: 41.3 Fr^0.179 <= We <= 48.3 Fr^0.247."""
    return 41.3 * fr ** 0.179, 48.3 * fr ** 0.247


# Terminal speed of water drops in air (Gunn & Kinzer 1949): diameter [mm] -> [m/s].
RAIN = [(0.8, 3.27), (1.0, 4.03), (1.2, 4.64)]


def face(r):
    """Marker face: air after the contact window, air at contact only, none."""
    if r["entrained"] != "1":
        return "none"
    return "#d62728" if r["entrained_later"] == "1" else "#f4a6a6"


def chart_impact(rows, out_dir, num, finite, save):
    fig, (ax, bx, cx) = plt.subplots(1, 3, figsize=(15, 4.6))
    fr = [10 ** (k / 20) for k in range(0, 81)]
    lo = [band(f)[0] for f in fr]
    hi = [band(f)[1] for f in fr]
    ax.fill_between(fr, lo, hi, color="#9ecae1", alpha=0.6, label="regular band (Oguz & Prosperetti 1990)")
    rain = [(v * v / (9.81 * d * 1e-3), 998.2 * v * v * d * 1e-3 / 0.0728) for d, v in RAIN]
    ax.plot([p[0] for p in rain], [p[1] for p in rain], "k^-", ms=5, label="rain 0.8-1.2 mm at terminal speed")
    res = [r for r in rows if r["part"] == "resolved"]
    for r in res:
        ax.plot(num(r["froude"]), num(r["weber"]), "o", ms=7, mfc=face(r), mec="#d62728",
                mew=2 if r["is_default"] == "1" else 1)
    ax.plot([], [], "o", mfc="#d62728", mec="#d62728", label="SPH, water: resolved air, also after 2 d/V")
    ax.plot([], [], "o", mfc="#f4a6a6", mec="#d62728", label="SPH, water: resolved air at contact only")
    ax.plot([], [], "o", mfc="none", mec="#d62728", label="SPH, water: no resolved air")
    colours = {"none": "#636363", "regular": "#2ca02c", "irregular": "#ff7f0e", "-": "#000000"}
    for r in rows:
        if r["part"] != "pipeline":
            continue
        x0, y0, x1, y1 = num(r["froude"]), num(r["weber"]), num(r["froude_measured"]), num(r["weber_measured"])
        c = colours.get(r["regime_measured"], "#000000")
        ax.plot(x0, y0, "x", color=c, ms=6)
        if finite(x1) and finite(y1):
            ax.plot([x0, x1], [y0, y1], "-", color=c, lw=0.8)
            ax.plot(x1, y1, ".", color=c, ms=5)
    for k, c in colours.items():
        if k != "-":
            ax.plot([], [], "x", color=c, label=f"pipeline (scaled): fired {k}")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("Fr = V^2 / (g d)")
    ax.set_ylabel("We = rho V^2 d / sigma")
    ax.set_title("Drop impacts in Froude-Weber space")
    ax.set_ylim(10, 5e4)
    ax.legend(fontsize=6, loc="upper right")
    ax.grid(True, which="both", alpha=0.2)

    pipe = [r for r in rows if r["part"] == "pipeline" and finite(num(r["weber_log_error"]))]
    for s in sorted({r["spacing"] for r in pipe}, key=num):
        g = [r for r in pipe if r["spacing"] == s]
        across = num(g[0]["diameter"]) / num(s)
        bx.plot([num(r["cost_2t"]) for r in g], [abs(num(r["weber_log_error"])) for r in g], "s",
                label=f"pipeline |ln We_measured / We_set|, d = {across:.0f} spacings")
        bx.plot([num(r["cost_2t"]) for r in g], [abs(num(r["froude_log_error"])) for r in g], "v",
                label=f"pipeline |ln Fr_measured / Fr_set|, d = {across:.0f} spacings")
    bx.set_xscale("log")
    bx.set_yscale("log")
    bx.set_xlabel("cost [wall s per simulated s, 2 threads]")
    bx.set_ylabel("error of the measured impact numbers")
    bx.set_title("Pipeline: measured impact numbers against cost")
    for r in res:
        if finite(num(r["cost_2t"])):
            cx.plot(num(r["particles_across"]), num(r["cost_2t"]), "o", ms=7, mfc=face(r), mec="#d62728",
                    mew=2 if r["is_default"] == "1" else 1)
            cx.annotate(f"{num(r['diameter']) * 1e3:.0f} mm, {num(r['speed']):.1f} m/s",
                        (num(r["particles_across"]), num(r["cost_2t"])), fontsize=6, xytext=(4, 2),
                        textcoords="offset points")
    cx.set_yscale("log")
    cx.set_xlabel("drop diameter [spacings]")
    cx.set_ylabel("cost [wall s per simulated s, 2 threads]")
    cx.set_title("Resolved water impacts: cost (faces as left; thick: default spacing)")
    cx.grid(True, which="both", alpha=0.2)
    bx.legend(fontsize=6, loc="upper left")
    bx.grid(True, which="both", alpha=0.2)
    fig.tight_layout()
    save(fig, out_dir, "validation_impact")


def impact_tables(rows, num, fmt, table):
    t = {}

    def yes(x):
        return "yes" if x == "1" else "no"
    res = [r for r in rows if r["part"] in ("resolved", "pool")]
    t["validation_impact_resolved"] = table(
        ["spacing [m]", "d [m]", "d / spacing", "V [m/s]", "Fr", "We", "band", "particles", "cost 2 thr",
         "contact [s]", "first air [s]", "air depth [d]", "first void radius [d]", "air made by 2 d/V", "air made",
         "more after 2 d/V", "sub-grid regime", ""],
        [[fmt(r["spacing"]), fmt(r["diameter"]), fmt(r["particles_across"]), fmt(r["speed"]), fmt(r["froude"]),
          fmt(r["weber"]), r["band"] if r["part"] == "resolved" else "pool, no drop", fmt(r["particles"], 6),
          fmt(r["cost_2t"]), fmt(r["contact_time"]), fmt(r["first_entrainment"]), fmt(r["air_depth"], 2),
          fmt(r["air_radius"], 2), fmt(r["air_early"]), fmt(r["air_created"]), yes(r["entrained_later"]),
          r["regime_measured"],
          "**default**" if r["is_default"] == "1" else ""] for r in res])
    pipe = [r for r in rows if r["part"] == "pipeline"]
    t["validation_impact_pipeline"] = table(
        ["spacing [m]", "d / spacing", "g [m/s^2]", "sigma [N/m]", "Fr set", "We set", "band", "V measured [m/s]",
         "d measured [m]", "Fr measured", "We measured", "regime fired", "bubbles", "ln We error", "agrees",
         "cost 2 thr"],
        [[fmt(r["spacing"]), fmt(r["particles_across"]), fmt(r["gravity"]), fmt(r["sigma"]), fmt(r["froude"]),
          fmt(r["weber"]), r["band"], fmt(r["speed_measured"]), fmt(r["diameter_measured"]),
          fmt(r["froude_measured"]), fmt(r["weber_measured"]), r["regime_measured"], fmt(r["spawned"]),
          fmt(r["weber_log_error"], 2), yes(r["agrees"]), fmt(r["cost_2t"])] for r in pipe])
    agree = [r for r in pipe if r["agrees"] in ("0", "1")]
    res_drops = [r for r in rows if r["part"] == "resolved"]
    n_ok = sum(r["agrees"] == "1" for r in agree)
    t["validation_impact_summary"] = (
        f"Pipeline: {n_ok} of {len(agree)} impacts fired the band's regime for their set numbers; "
        f"largest |ln We_measured / We_set| {fmt(max((abs(num(r['weber_log_error'])) for r in pipe), default=float('nan')), 2)}, "
        f"|ln Fr_measured / Fr_set| {fmt(max((abs(num(r['froude_log_error'])) for r in pipe), default=float('nan')), 2)}. "
        f"Resolved: {sum(r['entrained'] == '1' for r in res_drops)} of {len(res_drops)} water impacts closed "
        f"liquid over air ({sum(r['entrained_later'] == '1' for r in res_drops)} also after 2 d/V), "
        + ", ".join(f"{sum(r['band'] == b for r in res_drops)} {b} the band" for b in ("below", "in", "above"))
        + f"; agreement with the band where it predicts (below: none, in: one): "
        f"{sum(r['agrees'] == '1' for r in res_drops)} of {sum(r['agrees'] in ('0', '1') for r in res_drops)}; "
        f"the pools without a drop made {fmt(sum(num(r['air_created']) for r in rows if r['part'] == 'pool'))} air particles.")
    return t
