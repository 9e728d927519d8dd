#!/usr/bin/env python3
"""Charts of the benchmarks' CSV files, with matplotlib (the C++ benchmarks write CSV only).

  bench/plot.py throughput DIR   DIR/throughput.csv    -> DIR/throughput.{png,svg}
  bench/plot.py profile DIR      DIR/profile_chart.csv -> DIR/profile.{png,svg}
  bench/plot.py suite DIR        DIR/suite_raw.csv     -> DIR/suite.{png,svg}
                                 DIR/naive.csv         -> DIR/naive.{png,svg}

Every chart says what it measures and in which unit; PNG and SVG are written side by side.
"""
import csv
import os
import statistics
import sys
from collections import OrderedDict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# Reproducible SVG files: no date, fixed ids.
matplotlib.rcParams["svg.hashsalt"] = "gltexlab"
COLORS = ["#4477aa", "#ee6677", "#228833", "#ccbb44", "#66ccee", "#aa3377", "#bbbbbb"]


def save(fig, stem):
    """Writes stem.png and stem.svg; returns both paths."""
    fig.tight_layout()
    paths = [stem + ".png", stem + ".svg"]
    fig.savefig(paths[0], dpi=100)
    fig.savefig(paths[1], metadata={"Date": None})
    plt.close(fig)
    return paths


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def grouped_bars(ax, groups, series, value):
    """One cluster of bars per group, one bar per series; value(group, series) or None."""
    width = 0.8 / max(1, len(series))
    for k, s in enumerate(series):
        xs, hs = [], []
        for g, name in enumerate(groups):
            v = value(name, s)
            if v is not None:
                xs.append(g + (k - (len(series) - 1) / 2) * width)
                hs.append(v)
        ax.bar(xs, hs, width * 0.95, label=s, color=COLORS[k % len(COLORS)])
    ax.set_xticks(range(len(groups)))
    ax.set_xticklabels(groups, rotation=20, ha="right")
    ax.grid(axis="y", color="#dddddd")
    ax.set_axisbelow(True)


def throughput(directory):
    rows = read_rows(os.path.join(directory, "throughput.csv"))
    groups = list(OrderedDict.fromkeys(r["filter"] for r in rows))
    series = list(OrderedDict.fromkeys(r["engine"] for r in rows))
    table = {(r["filter"], r["engine"]): float(r["mpixel_per_s"]) for r in rows}
    size = rows[0]["size"] if rows else "?"
    fig, ax = plt.subplots(figsize=(9, 4.5))
    grouped_bars(ax, groups, series, lambda g, s: table.get((g, s)))
    ax.set_yscale("log")
    ax.set_ylabel("Mpixel/s (log scale; higher is faster)")
    ax.set_title(f"{size}x{size} perspective plane, 256x256 RGBA texture: throughput per filter")
    ax.legend(fontsize=8)
    return save(fig, os.path.join(directory, "throughput"))


def profile(directory):
    rows = read_rows(os.path.join(directory, "profile_chart.csv"))
    groups = list(OrderedDict.fromkeys(r["filter"] for r in rows))
    series = list(OrderedDict.fromkeys(r["series"] for r in rows))
    table = {(r["filter"], r["series"]): float(r["exact_fraction"]) for r in rows}
    renderer = rows[0]["renderer"] if rows else "?"
    fig, ax = plt.subplots(figsize=(10, 4.5))
    grouped_bars(ax, groups, series, lambda g, s: table.get((g, s)))
    ax.set_ylim(0, 1.05)
    ax.set_ylabel("fraction of channels predicted exactly")
    ax.set_title(f"llvmpipe profile and its ablations: channels exact ({renderer})")
    ax.legend(fontsize=8, loc="lower right")
    return save(fig, os.path.join(directory, "profile"))


def suite(directory):
    paths = []
    raw = os.path.join(directory, "suite_raw.csv")
    if os.path.exists(raw):
        rows = read_rows(raw)
        # One dot per variant and configuration: median render ms over the repetitions
        # against the worst error.
        points = OrderedDict()
        for r in rows:
            key = (r["demo"], r["variant"], r["backend"], r["renderer"])
            p = points.setdefault(key, {"ms": [], "err": 0.0})
            p["ms"].append(float(r["render_ms"]))
            p["err"] = max(p["err"], float(r["max_error"]))
        fig, ax = plt.subplots(figsize=(8, 4.5))
        configs = list(OrderedDict.fromkeys((k[2], k[3]) for k in points))
        for n, (backend, renderer) in enumerate(configs):
            xs = [statistics.median(p["ms"]) for k, p in points.items() if k[2:] == (backend, renderer)]
            ys = [p["err"] for k, p in points.items() if k[2:] == (backend, renderer)]
            ax.scatter(xs, ys, label=f"{backend} {renderer}", color=COLORS[n % len(COLORS)],
                       marker="o" if backend == "egl" else "s", alpha=0.7)
        ax.set_xlabel("render time per variant, ms (median over repetitions)")
        ax.set_ylabel("worst error against the reference ideal, /255")
        ax.set_title("gltexlab demos: render time and error of every variant")
        ax.grid(color="#dddddd")
        ax.legend(fontsize=8)
        paths += save(fig, os.path.join(directory, "suite"))
    naive = os.path.join(directory, "naive.csv")
    if os.path.exists(naive):
        rows = read_rows(naive)
        ways = list(OrderedDict.fromkeys(r["way"] for r in rows))
        fig, ax = plt.subplots(figsize=(8, 3.5))
        for k, w in enumerate(ways):
            ms = [float(r["ms"]) for r in rows if r["way"] == w]
            med = statistics.median(ms)
            ax.barh(k, med, color=COLORS[k % len(COLORS)],
                    xerr=[[med - min(ms)], [max(ms) - med]], capsize=4)
            ax.text(max(ms), k - 0.3, f" median {med:.0f} ms", va="center", fontsize=8)
        ax.set_yticks(range(len(ways)))
        ax.set_yticklabels(ways, fontsize=8)
        ax.invert_yaxis()
        ax.set_xlabel("wall time for every variant of every demo, ms (median; bars: min-max)")
        ax.set_title("The suite run against one process per variant (same run)")
        ax.grid(axis="x", color="#dddddd")
        paths += save(fig, os.path.join(directory, "naive"))
    return paths


def main(argv):
    commands = {"throughput": throughput, "profile": profile, "suite": suite}
    if len(argv) != 3 or argv[1] not in commands:
        sys.stderr.write(__doc__)
        return 2
    for p in commands[argv[1]](argv[2]):
        print("wrote", p)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
