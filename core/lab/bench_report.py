"""The benchmark's table (text) and chart (PNG: log time against log error, the Pareto front).
core/lab/bench.py measures and imports this module; this one imports no other part of the lab."""

ERROR_FLOOR = 1e-5       # an error of 0 (the point equals the reference) is drawn here


def pareto(points):
    """The points that no other point beats in both time and error, by increasing time."""
    front, best = [], float("inf")
    for p in sorted(points, key=lambda p: (p["ms"], p["rmse"])):
        if p["rmse"] < best:
            front.append(p)
            best = p["rmse"]
    return front


def label_groups(points, key, near=1.5):
    """One label for the points that fall on the same spot (equal error, times within 50%)."""
    groups = []
    order = {id(p): n for n, p in enumerate(points)}             # the default first within a spot
    for p in sorted(points, key=lambda p: (p[key], p["ms"])):
        y = max(p[key], ERROR_FLOOR)
        if groups and groups[-1][0][1] == y and p["ms"] <= groups[-1][0][0] * near:
            groups[-1][1].append(p["method"])
        else:
            groups.append([(p["ms"], y), [p["method"]]])
    rank = {p["method"]: order[id(p)] for p in points}
    return [(xy, sorted(names, key=rank.get)) for xy, names in groups]


def table(rows, goals, cross, povray_runs):
    """The text of bench.txt: the method sweep, the targets, the ray kinds and the BVH crossover
    (`povray_runs`: how many POV-Ray runs each POV-Ray time is the median of)."""
    out = ["Method sweep (time: median kernel ms; error against the float64 robust 8x8 reference at depth 8,",
           "bailout 0; off: share of pixels with a channel more than 1/255 off; * on the Pareto front)", ""]
    for scene in dict.fromkeys(r["scene"] for r in rows):
        mine = [r for r in rows if r["scene"] == scene]
        front = {id(p) for p in pareto(mine)}
        out.append(f"{scene} at density {mine[0]['density']}:")
        out.append(f"  {'method':16s} {'ms':>9s} {'min':>8s} {'rmse':>9s} {'off':>7s}   against the default: {'rmse':>9s} {'off':>7s}")
        for r in mine:
            mark = "*" if id(r) in front else " "
            out.append(f"{mark} {r['method']:16s} {r['ms']:9.2f} {r['min_ms']:8.2f} {r['rmse']:9.2e} {r['share_off']:7.2%}"
                       f"   {'':21s}{r['rmse_vs_default']:9.2e} {r['share_off_vs_default']:7.2%}")
        out.append("")
    out.append("Targets, 1 sample per pixel (float32 error against float64 at the same settings):")
    out.append(f"  {'scene':10s} {'density':>7s} {'target':>7s} {'float64':>9s} {'(min)':>7s} {'float32':>9s}"
               f" {'f32 rmse':>9s} {'f32 off':>8s} {'POV-Ray s':>9s} {'ratio':>6s} {'numpy x':>8s}")
    for g in goals:
        pov = f"{g['povray_s']:9.3f} {g['povray_ratio']:6.3f}" if g["povray_s"] != "" else f"{'-':>9s} {'-':>6s}"
        npx = f"{1 / g['numpy_ratio']:8.0f}"
        target = f"{g['target_ms']:7d}" if g["target_ms"] != "" else f"{'-':>7s}"
        out.append(f"  {g['scene']:10s} {g['density']:7d} {target} {g['float64_ms']:9.1f} "
                   f"{g['float64_min_ms']:7.1f} "
                   f"{g['float32_ms']:9.1f} {g['float32_rmse']:9.2e} {g['float32_share_off']:8.3%} {pov} {npx}")
    out.append("  (ms: median, min: fastest run; ratio: Rayscope's median kernel time over the median of POV-Ray's")
    out.append(f"   printed trace time in {povray_runs} runs; numpy x: how many times faster than")
    out.append("   core/render/numpy_renderer.py, whose time is measured at a small density and scaled by the pixel count)")
    out.append("")
    out.append("Where the float64 time goes, by ray kind (ms, and millions of rays cast):")
    out.append(f"  {'scene':10s} {'density':>7s} {'primary':>16s} {'secondary':>16s} {'shadow+lighting':>16s}")
    for g in goals:
        out.append(f"  {g['scene']:10s} {g['density']:7d} " + " ".join(
            f"{g[k + '_ms']:7.1f} ({g[k + '_rays'] / 1e6:5.2f}M)" for k in ("primary", "secondary", "shadow")))
    out.append("  (primary: the scene without lights at depth 1; secondary: what its depth adds without lights;")
    out.append("   shadow+lighting: what the lights add; the three add up to the fastest float64 run;")
    out.append("   each scene timed by its fastest run, the three rendered in turn)")
    out.append("")
    out.append("BVH crossover (random scenes, kernel ms):")
    for c in cross:
        out.append(f"  {c['spheres']:4d} spheres at {c['density']}: loop {c['loop_ms']:8.2f}  bvh {c['bvh_ms']:8.2f}")
    return "\n".join(out) + "\n"


# where a label may go from its point, in points: beside it first, then further out
OFFSETS = [(4, 3), (4, -9), (-4, 3), (-4, -9), (0, 8), (0, -14)] + \
    [(dx * k, dy * k) for k in (2, 3, 4) for dx, dy in ((4, 5), (4, -7), (-4, 5), (-4, -7), (0, 6), (0, -8))]


def place_labels(ax, items, fontsize=6.5):
    """Each (point, text) labelled where its box covers no other label, the legend nor a point,
    inside the axes; moved away from its point with a thin leader line. A label with no free
    place is left out (the table has every method)."""
    fig = ax.figure
    renderer = fig.canvas.get_renderer()
    inside = ax.get_window_extent(renderer)
    legend = ax.get_legend()
    taken = [legend.get_window_extent(renderer)] if legend is not None else []
    dots = [ax.transData.transform(xy) for xy, _ in items]
    for (xy, text), dot in zip(items, dots):
        for dx, dy in OFFSETS:
            far = abs(dx) > 4 or abs(dy) > 14
            label = ax.annotate(text, xy, fontsize=fontsize, xytext=(dx, dy), textcoords="offset points",
                                ha="left" if dx > 0 else "right" if dx < 0 else "center",
                                arrowprops=dict(arrowstyle="-", lw=0.5, color="0.4") if far else None)
            box = label.get_window_extent(renderer).expanded(1.04, 1.15)
            clear = (inside.x0 <= box.x0 and box.x1 <= inside.x1 and inside.y0 <= box.y0 and box.y1 <= inside.y1
                     and not any(box.overlaps(t) for t in taken)
                     and not any(box.contains(*d) for d in dots))
            if clear:
                taken.append(box)
                break
            label.remove()


def chart(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter
    scenes = list(dict.fromkeys(r["scene"] for r in rows))
    fig, axes = plt.subplots(2, len(scenes), figsize=(6.5 * len(scenes), 11), squeeze=False)
    groups = list(dict.fromkeys(r["group"] for r in rows))
    colors = dict(zip(groups, plt.cm.tab10.colors))
    panels = (("rmse", "RMSE against float64 robust 8x8, depth 8, bailout 0", groups),
              ("rmse_vs_default", "RMSE against the default (float64 robust, 1 sample)",
               [g for g in groups if g != "antialiasing"]))
    for axrow, (key, ylabel, shown) in zip(axes, panels):
        for ax, scene in zip(axrow, scenes):
            mine = [r for r in rows if r["scene"] == scene and r["group"] in shown]
            for g in shown:
                pts = [r for r in mine if r["group"] == g]
                ax.scatter([r["ms"] for r in pts], [max(r[key], ERROR_FLOOR) for r in pts],
                           color=colors[g], label=g, s=22, zorder=3)
            front = pareto([dict(r, rmse=r[key]) for r in mine])
            ax.step([r["ms"] for r in front], [max(r["rmse"], ERROR_FLOOR) for r in front], where="post",
                    color="black", lw=1, alpha=0.6, label="Pareto front", zorder=2)
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.xaxis.set_minor_formatter(NullFormatter())   # a span under a decade labels its minor ticks, overlapping
            lo, hi = ax.get_xlim()
            if hi < 10 * lo:                                # so it gets majors at 1, 2 and 5 instead
                ax.xaxis.set_major_locator(LogLocator(subs=(1.0, 2.0, 5.0)))
                ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
            ax.set_xlabel("kernel time, ms (median, after compilation)")
            ax.set_ylabel(ylabel + f"\n(0 drawn at {ERROR_FLOOR:g})", fontsize=8)
            ax.set_title(f"{scene}, {mine[0]['density']} x {mine[0]['density']}")
            ax.grid(True, which="both", alpha=0.25)
        axrow[0].legend(fontsize=8, loc="best")
    fig.tight_layout()
    for axrow, (key, _, shown) in zip(axes, panels):   # once the axes are where they stay
        for ax, scene in zip(axrow, scenes):
            mine = [r for r in rows if r["scene"] == scene and r["group"] in shown]
            place_labels(ax, [((x, y), ", ".join(names[:2]) + (f" +{len(names) - 2} more" if len(names) > 2 else ""))
                              for (x, y), names in label_groups(mine, key)])
    fig.savefig(path, dpi=110)
    plt.close(fig)
