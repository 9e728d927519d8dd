#!/usr/bin/env python3
"""The report of bench_filters: perceptual metrics, the table, the plot and the claims.

  bench/filters_report.py DIR

Reads DIR/filters_measured.csv, DIR/truth.csv and the PNGs under DIR/images (bench_filters
writes them) and writes
  DIR/filters.csv       every measured row plus ssim and flip (machine, driver, Mesa on each)
  DIR/filters.md        per scene: time, error and fetches of every method on every engine,
                        the ground truth's convergence, and the lecture's claims in numbers
  DIR/filters_summary.md  per scene: every engine's time, llvmpipe's errors (docs/benchmark.md)
  DIR/filters.{png,svg} RMSE against time per frame (log axis), one panel per scene, the
                        Pareto front of each engine marked (box pixel filter truth)
  DIR/filters_gauss.{png,svg}  the same against the Gaussian pixel filter truth
SSIM: scikit-image's structural_similarity (Debian python3-skimage), 7x7 window, on RGB
against the ground truth rounded to bytes. FLIP: NVIDIA's flip_evaluator (PyPI
flip-evaluator; no Debian package) when it is importable, else the column is empty.
"""
import csv
import math
import os
import sys
from collections import OrderedDict

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

matplotlib.rcParams["svg.hashsalt"] = "gltexlab"

try:
    from skimage.metrics import structural_similarity
except ImportError:  # the table says so
    structural_similarity = None
try:
    import flip_evaluator
except ImportError:
    flip_evaluator = None

ENGINES = OrderedDict([("llvmpipe", ("o", "#4477aa")), ("softpipe", ("s", "#ee6677")),
                       ("reference", ("^", "#228833"))])
SHORT = {"nearest": "N", "linear": "L", "nearest_mipmap_nearest": "NMN",
         "linear_mipmap_nearest": "LMN", "nearest_mipmap_linear": "NML",
         "linear_mipmap_linear": "LML", "aniso2": "A2", "aniso4": "A4", "aniso8": "A8",
         "aniso16": "A16", "supersample2": "SS2", "supersample4": "SS4", "supersample8": "SS8",
         "texel_average": "avg", "truth": "truth"}


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def load(path):
    """An image as float RGB in [0, 1], top row first."""
    im = mpimg.imread(path)
    if im.dtype != np.float32 and im.dtype != np.float64:
        im = im.astype(np.float64) / 255
    return np.asarray(im[:, :, :3], dtype=np.float64)


def perceptual(directory, rows):
    """Adds ssim and flip to every row but the ground truth's."""
    truths = {r["scene"]: load(os.path.join(directory, r["image"])) for r in rows
              if r["method"] == "truth"}
    for r in rows:
        r["ssim"] = r["flip"] = ""
        if r["method"] == "truth":
            continue
        truth = truths[r["scene"]]
        im = load(os.path.join(directory, r["image"]))
        if structural_similarity is not None:
            r["ssim"] = "%.5f" % structural_similarity(truth, im, channel_axis=2, data_range=1.0)
        if flip_evaluator is not None:
            _, mean, _ = flip_evaluator.evaluate(truth.astype(np.float32), im.astype(np.float32),
                                                 "LDR", applyMagma=False)
            r["flip"] = "%.5f" % mean


def pareto(points):
    """The points no other point beats in both time and error, by increasing time."""
    front, best = [], math.inf
    for p in sorted(points, key=lambda p: (p[0], p[1])):
        if p[1] < best:
            front.append(p)
            best = p[1]
    return front


def plot(directory, rows, scenes, key="rmse", stem="filters",
         what="RMSE against the ground truth (box pixel filter), /255"):
    cols = 2
    n = len(scenes)
    fig, axes = plt.subplots((n + cols - 1) // cols, cols, figsize=(13, 4.6 * ((n + 1) // 2)),
                             squeeze=False)
    for ax, scene in zip(axes.flat, scenes):
        for engine, (marker, color) in ENGINES.items():
            pts = [(float(r["ms_median"]), float(r[key]), r) for r in rows
                   if r["scene"] == scene and r["engine"] == engine and r["method"] != "truth"]
            if not pts:
                continue
            xs = [p[0] for p in pts]
            ys = [p[1] for p in pts]
            lo = [p[0] - float(p[2]["ms_min"]) for p in pts]
            hi = [float(p[2]["ms_max"]) - p[0] for p in pts]
            ax.errorbar(xs, ys, xerr=[lo, hi], fmt=marker, color=color, alpha=0.75, ms=6,
                        elinewidth=0.8, capsize=2, label=engine)
            front = pareto([(p[0], p[1], p[2]["method"]) for p in pts])
            ax.plot([p[0] for p in front], [p[1] for p in front], "-", color=color, lw=1.2,
                    alpha=0.6)
            for x, y, method in front:
                ax.annotate(SHORT.get(method, method), (x, y), textcoords="offset points",
                            xytext=(4, 4), fontsize=7, color=color)
        ax.set_xscale("log")
        ax.set_ylim(bottom=0)
        ax.set_title(scene, fontsize=10)
        ax.set_xlabel("time per frame, ms (median; bars: min-max; log scale)")
        ax.set_ylabel(what, fontsize=8)
        ax.grid(color="#dddddd", which="both", lw=0.5)
        ax.legend(fontsize=8, title="lines: Pareto front", title_fontsize=7)
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    size = rows[0]["size"]
    fig.suptitle(f"Every way of filtering a texture: error against time ({size}x{size}, "
                 f"{rows[0]['cpu']}, {rows[0]['cores']} cores, {rows[0]['mesa']})", fontsize=11)
    fig.text(0.5, 0.003, "N NEAREST, L LINEAR, NMN/LMN/NML/LML the MIPMAP filters (LML: trilinear), "
             "A2-A16 trilinear + anisotropy, SS2-SS8 supersampling N x N, avg the texel average; "
             "labelled: the Pareto-front points", ha="center", fontsize=8)
    fig.tight_layout(rect=(0, 0.02, 1, 1))
    paths = [os.path.join(directory, stem + ".png"), os.path.join(directory, stem + ".svg")]
    fig.savefig(paths[0], dpi=80)
    fig.savefig(paths[1], metadata={"Date": None})
    plt.close(fig)
    return paths


def fmt(v, digits=2):
    return "" if v == "" else f"{float(v):.{digits}f}"


def table(rows, truth_rows, scenes):
    out = []
    first = rows[0]
    out.append(f"Machine: {first['cpu']}, {first['cores']} cores; {first['mesa']}; "
               f"{first['size']}x{first['size']} pixels; times are ms per frame, median "
               f"[min-max] over {first['rounds']} round(s); errors in 8-bit units (/255) "
               f"against the ground truth under a box pixel filter (RMSE, max) and a Gaussian "
               f"one (RMSE G, sigma 1/2 pixel)"
               + ("; SSIM (against the box truth) 1 = identical" if structural_similarity else
                  "; SSIM not computed (scikit-image not installed)")
               + ("; FLIP 0 = identical" if flip_evaluator else
                  "; FLIP not computed (flip_evaluator not installed)") + ".\n")
    by = {(r["scene"], r["engine"], r["method"]): r for r in rows}
    methods = list(OrderedDict.fromkeys(r["method"] for r in rows if r["method"] != "truth"))
    engines = [e for e in ENGINES if any(r["engine"] == e for r in rows)]
    for scene in scenes:
        out.append(f"\n### {scene}\n")
        head = ["method", "fetches/px"]
        for e in engines:
            head += [f"{e} ms", "RMSE", "max", "RMSE G", "SSIM"] + (["FLIP"] if flip_evaluator else [])
        out.append("| " + " | ".join(head) + " |")
        out.append("|" + "---|" * len(head))
        for m in methods:
            cells = None
            for e in engines:
                r = by.get((scene, e, m))
                if cells is None:
                    if r is None:
                        r0 = next((by[k] for k in by if k[0] == scene and k[2] == m), None)
                        fetches = fmt(r0["texel_fetches_per_pixel"], 0) if r0 else ""
                    else:
                        fetches = fmt(r["texel_fetches_per_pixel"], 0 if m != "texel_average" else 1)
                    cells = [m, fetches]
                if r is None:
                    cells += [""] * (5 + bool(flip_evaluator))
                    continue
                cells += [f"{float(r['ms_median']):.3g} [{float(r['ms_min']):.3g}-"
                          f"{float(r['ms_max']):.3g}]", fmt(r["rmse"]), fmt(r["max_error"], 1),
                          fmt(r["rmse_gauss"]), fmt(r["ssim"], 3)] + ([fmt(r["flip"], 3)] if flip_evaluator else [])
            out.append("| " + " | ".join(cells) + " |")
        t = next(r for r in rows if r["scene"] == scene and r["method"] == "truth")
        out.append(f"\nGround truth: {fmt(t['ms_median'], 0)} ms, mean footprint "
                   f"{float(t['texel_fetches_per_pixel']):.2g} texels per pixel.")
        for c in truth_rows:
            if c["scene"] == scene:
                out.append(f"{c['truth']} against {c['check']}: RMS difference "
                           f"{float(c['rms_difference']):.2g}, max {float(c['max_difference']):.2g}.")
    return "\n".join(out) + "\n"


def summary(rows, scenes):
    """A compact table per scene: time on every engine, llvmpipe's errors."""
    by = {(r["scene"], r["engine"], r["method"]): r for r in rows}
    methods = list(OrderedDict.fromkeys(r["method"] for r in rows if r["method"] != "truth"))
    out = []
    for scene in scenes:
        out.append(f"\n**{scene}**\n")
        out.append("| method | fetches/px | llvmpipe ms | softpipe ms | reference ms | RMSE box | "
                   "max box | RMSE Gauss | SSIM | FLIP |")
        out.append("|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|")
        for m in methods:
            def ms(e):
                r = by.get((scene, e, m))
                return f"{float(r['ms_median']):.3g}" if r else ""
            err = by.get((scene, "llvmpipe", m)) or by.get((scene, "reference", m))
            if err is None:
                continue
            note = "" if err["engine"] == "llvmpipe" else " (reference)"
            fetches = float(err["texel_fetches_per_pixel"])
            out.append(f"| {m}{note} | {fetches:.3g} | {ms('llvmpipe')} | {ms('softpipe')} | "
                       f"{ms('reference')} | {fmt(err['rmse'])} | {fmt(err['max_error'], 0)} | "
                       f"{fmt(err['rmse_gauss'])} | {fmt(err['ssim'], 3)} | {fmt(err['flip'], 3)} |")
    return "\n".join(out) + "\n"


def claims(rows, truth_rows, scenes, gauss=False):
    """The lecture's claims as ratios measured in this run (same engine, same scene)."""
    by = {(r["scene"], r["engine"], r["method"]): r for r in rows}
    out = ["\n## The lecture's claims, measured" + (" (Gaussian truth)" if gauss else " (box truth)")
           + "\n", "RMSE ratios within one engine and scene, times from this run's medians.\n"]

    def get(s, e, m, key, gauss=False):
        if gauss and key == "rmse":
            key = "rmse_gauss"
        r = by.get((s, e, m))
        return float(r[key]) if r else None

    smallest = min((float(r["rmse"]) for r in rows if r["method"] != "truth"), default=0)
    smallest_gauss = min((float(r["rmse_gauss"]) for r in rows if r["method"] != "truth"),
                         default=0)
    box = max((float(c["rms_difference"]) for c in truth_rows
               if not c["truth"].startswith("Gaussian")), default=0)
    gauss_diff = max((float(c["rms_difference"]) for c in truth_rows
                      if c["truth"].startswith("Gaussian")), default=0)
    if not gauss:
        out.append(f"- Ground truth converged: the box truth's largest RMS difference to another "
                   f"computation is {box:.2g} (the other's error: the exact checkerboard against "
                   f"point sampling), the Gaussian truth's to a 2x coarser one {gauss_diff:.2g};"
                   f" the smallest RMSE in the table is {smallest:.2g} (box), "
                   f"{smallest_gauss:.2g} (Gaussian).")
    for e in ENGINES:
        if not any(r["engine"] == e for r in rows):
            continue
        out.append(f"\n**{e}**\n")
        for s in scenes:
            n, l, tri = (get(s, e, m, "rmse", gauss) for m in ("nearest", "linear", "linear_mipmap_linear"))
            a16, tt, ta = get(s, e, "aniso16", "rmse", gauss), get(s, e, "linear_mipmap_linear", "ms_median"), \
                get(s, e, "aniso16", "ms_median")
            parts = []
            if n and l:
                parts.append(f"LINEAR {l:.2f} vs NEAREST {n:.2f} RMSE ({l / n:.2f}x)")
            if n and tri:
                parts.append(f"trilinear {tri:.2f} vs NEAREST ({tri / n:.2f}x)")
            if a16 and tri and ta and tt:
                parts.append(f"aniso16 {a16:.2f} vs trilinear ({a16 / tri:.2f}x error, "
                             f"{ta / tt:.2f}x time)")
            if a16 is not None:
                ss = [(m, get(s, e, m, "rmse", gauss), get(s, e, m, "ms_median"))
                      for m in ("supersample2", "supersample4", "supersample8")]
                ss = [x for x in ss if x[1] is not None]
                reach = next((x for x in ss if x[1] <= a16), None)
                if reach and ta:
                    parts.append(f"{reach[0]} reaches aniso16's error ({reach[1]:.2f}) at "
                                 f"{reach[2] / ta:.1f}x its time")
                elif ss and ta:
                    parts.append(f"no supersampling reaches aniso16's error; {ss[-1][0]}: "
                                 f"{ss[-1][1]:.2f} at {ss[-1][2] / ta:.1f}x its time")
            avg = get(s, e, "texel_average", "rmse", gauss)
            if avg is not None and tri:
                parts.append(f"texel average {avg:.2f} RMSE, "
                             f"{get(s, e, 'texel_average', 'texel_fetches_per_pixel'):.0f} "
                             f"texels/pixel")
            out.append(f"- {s}: " + "; ".join(parts) + ".")
    return "\n".join(out) + "\n"


def main(argv):
    if len(argv) != 2:
        sys.stderr.write(__doc__)
        return 2
    directory = argv[1]
    rows = read_rows(os.path.join(directory, "filters_measured.csv"))
    truth_rows = read_rows(os.path.join(directory, "truth.csv"))
    perceptual(directory, rows)
    scenes = list(OrderedDict.fromkeys(r["scene"] for r in rows))
    fields = list(rows[0].keys())
    with open(os.path.join(directory, "filters.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        w.writerows(rows)
    with open(os.path.join(directory, "filters.md"), "w") as f:
        f.write("# Filtering a texture: time against error\n\n")
        f.write(table(rows, truth_rows, scenes))
        f.write(claims(rows, truth_rows, scenes))
        f.write(claims(rows, truth_rows, scenes, gauss=True))
    with open(os.path.join(directory, "filters_summary.md"), "w") as f:
        f.write(summary(rows, scenes))
    paths = plot(directory, rows, scenes)
    paths += plot(directory, rows, scenes, "rmse_gauss", "filters_gauss",
                  "RMSE against the Gaussian-filter truth (sigma 1/2 px), /255")
    for p in ["filters.csv", "filters.md", "filters_summary.md"] + [os.path.basename(p) for p in paths]:
        print("wrote", os.path.join(directory, p))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
