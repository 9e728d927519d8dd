#!/usr/bin/env python3
"""Checks that bench/run.sh's outputs are well formed (no timing is judged):

  bench/check_outputs.py DIR

every CSV has its header and at least one row with the right number of fields, the numeric
columns parse as numbers (empty where a value is not known), every row of filters.csv names
the machine, the engine and the Mesa version, and every plot exists as a valid PNG (its
signature and IHDR chunk) and a valid SVG (XML whose root is <svg>). Exit 1 naming every
problem, 0 if none.
"""
import csv
import os
import struct
import sys
import xml.etree.ElementTree as ET

FILTERS = ["cpu", "cores", "mesa", "engine", "renderer", "scene", "size", "method", "min_filter",
           "mag_filter", "anisotropy", "supersample", "texel_fetches_per_pixel", "frames",
           "rounds", "ms_median", "ms_min", "ms_max", "rmse", "max_error", "mean_abs_error",
           "rmse_gauss", "max_error_gauss", "image", "ssim", "flip"]
NUMERIC = {"cores", "size", "anisotropy", "supersample", "texel_fetches_per_pixel", "frames",
           "rounds", "ms_median", "ms_min", "ms_max", "rmse", "max_error", "mean_abs_error",
           "rmse_gauss", "max_error_gauss", "ssim", "flip", "mpixel_per_s", "ms_per_frame",
           "exact_fraction", "ms", "processes", "variants", "mismatches", "rms_difference",
           "max_difference", "seconds", "check_seconds", "footprint_texels_per_pixel",
           "cpu_ms_per_frame", "mpixel_per_cpu_s", "cpu_ms", "reps", "frames", "ms_p10", "ms_p90",
           "fps_median", "fps_rep_min", "fps_rep_max", "load_start", "load_end", "rep", "frame",
           "width", "height", "cpus", "boids", "step_ms", "draw_ms", "frame_ms", "fps"}
CSVS = {
    "filters/filters.csv": FILTERS,
    "filters/truth.csv": ["scene", "size", "truth", "seconds", "footprint_texels_per_pixel",
                          "check", "check_seconds", "rms_difference", "max_difference"],
    "throughput.csv": ["filter", "engine", "size", "ms_per_frame", "mpixel_per_s",
                       "cpu_ms_per_frame", "mpixel_per_cpu_s"],
    "profile.csv": ["group", "name", "channels", "exact_fraction", "within_one_fraction",
                    "worst_miss"],
    "profile_chart.csv": ["renderer", "filter", "series", "exact_fraction"],
    "suite_raw.csv": None,  # the demos' report.csv columns plus rep, process_ms
    "suite.csv": ["demo", "backend", "renderer", "variants", "process_ms_median",
                  "render_ms_median", "reference_ms_median", "verify_ms_median", "max_error"],
    "naive.csv": ["way", "rep", "ms", "processes", "variants", "mismatches", "cpu_ms"],
    "window_fps.csv": ["demo", "reps", "frames", "ms_median", "ms_p10", "ms_p90", "fps_median",
                       "fps_rep_min", "fps_rep_max", "lp_threads", "load_start", "load_end"],
    "window_frames.csv": ["demo", "rep", "frame", "width", "height", "ms"],
    "boids.csv": ["renderer", "lp_num_threads", "cpus", "boids", "frames", "step_ms", "draw_ms",
                  "frame_ms", "fps", "at_60_fps", "cpu_ms", "at_60_fps_cpu"],
}
# Written only by a full run where xvfb-run exists (bench/run.sh step 5), checked if present.
OPTIONAL_CSVS = {"boids_window.csv": ["boids", "frames", "seconds", "ms_per_frame"]}
PLOTS = ["filters/filters", "filters/filters_gauss", "throughput", "profile", "suite", "naive"]
# The methods every engine must have in filters.csv (texel_average: the reference only).
GL_METHODS = ["nearest", "linear", "nearest_mipmap_nearest", "linear_mipmap_nearest",
              "nearest_mipmap_linear", "linear_mipmap_linear", "aniso2", "aniso4", "aniso8",
              "aniso16", "supersample2", "supersample4", "supersample8"]


def check_csv(path, columns, problems):
    if not os.path.exists(path):
        problems.append(f"{path}: missing")
        return []
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        problems.append(f"{path}: empty")
        return []
    head = rows[0]
    if columns is not None and head != columns:
        problems.append(f"{path}: columns {head}, expected {columns}")
    if len(rows) < 2:
        problems.append(f"{path}: no rows")
    out = []
    for n, r in enumerate(rows[1:], 2):
        if len(r) != len(head):
            problems.append(f"{path}:{n}: {len(r)} fields, header has {len(head)}")
            continue
        d = dict(zip(head, r))
        for k, v in d.items():
            if k in NUMERIC and v != "":
                try:
                    float(v)
                except ValueError:
                    problems.append(f"{path}:{n}: {k} = {v!r} is not a number")
        out.append(d)
    return out


def check_png(path, problems):
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError:
        problems.append(f"{path}: missing")
        return
    if data[:8] != b"\x89PNG\r\n\x1a\n" or data[12:16] != b"IHDR":
        problems.append(f"{path}: not a PNG")
        return
    w, h = struct.unpack(">II", data[16:24])
    if w == 0 or h == 0 or b"IEND" not in data[-12:]:
        problems.append(f"{path}: PNG {w}x{h} without its end")


def check_svg(path, problems):
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as e:
        problems.append(f"{path}: not valid XML ({e})")
        return
    if root.tag not in ("svg", "{http://www.w3.org/2000/svg}svg"):
        problems.append(f"{path}: root element {root.tag}, not svg")


def main(argv):
    if len(argv) != 2:
        sys.stderr.write(__doc__)
        return 2
    d = argv[1]
    problems = []
    tables = {name: check_csv(os.path.join(d, name), cols, problems) for name, cols in CSVS.items()}
    for name, cols in OPTIONAL_CSVS.items():
        if os.path.exists(os.path.join(d, name)):
            tables[name] = check_csv(os.path.join(d, name), cols, problems)
    rows = tables["filters/filters.csv"]
    for n, r in enumerate(rows, 2):
        for k in ("cpu", "cores", "mesa", "engine", "renderer"):
            if not r.get(k):
                problems.append(f"filters.csv:{n}: no {k}")
        if r.get("mesa") and "Mesa" not in r["mesa"]:
            problems.append(f"filters.csv:{n}: mesa = {r['mesa']!r}")
        if r.get("image") and not os.path.exists(os.path.join(d, "filters", r["image"])):
            problems.append(f"filters.csv:{n}: image {r['image']} missing")
    scenes = sorted({r["scene"] for r in rows})
    for engine in ("llvmpipe", "softpipe", "reference"):
        for s in scenes:
            have = {r["method"] for r in rows if r["engine"] == engine and r["scene"] == s}
            missing = [m for m in GL_METHODS if m not in have]
            if missing:
                problems.append(f"filters.csv: {engine} {s} lacks {', '.join(missing)}")
    for stem in PLOTS:
        check_png(os.path.join(d, stem + ".png"), problems)
        check_svg(os.path.join(d, stem + ".svg"), problems)
    md = os.path.join(d, "filters", "filters.md")
    if not os.path.exists(md) or "| method |" not in open(md).read():
        problems.append(f"{md}: missing or without its table")
    for p in problems:
        print("check_outputs:", p)
    print(f"check_outputs: {d}: {len(problems)} problem(s), {len(rows)} filter rows, "
          f"{len(PLOTS)} plots")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
