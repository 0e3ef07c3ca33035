#!/usr/bin/env python3
"""Trade-curve plots of a criminowl-bench results folder: error against time, one curve per knob.

    python3 bench/plot.py bench/results/llvmpipe-llvm15

Reads the CSVs criminowl-bench wrote there (lines starting with '#' name the device) and writes
trade_<table>.png beside them, each through a temporary file renamed into place. A table that is
missing is skipped with a note (a run with --only); a folder with none of them is an error (exit 2).
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after choosing the backend)


def read_table(folder, name):
    """(rows as dicts, device line) or (None, None) when the CSV is not there."""
    path = os.path.join(folder, name + ".csv")
    if not os.path.exists(path):
        return None, None
    device = ""
    with open(path, newline="") as f:
        lines = []
        for line in f:
            if line.startswith("#"):
                if line.startswith("# device:"):
                    device = line[len("# device:"):].strip()
                continue
            lines.append(line)
    rows = list(csv.DictReader(lines))
    for i, row in enumerate(rows):
        if None in row or None in row.values():
            raise ValueError(f"{path}: data row {i + 1} has the wrong number of fields")
    return rows, device


def number(row, key, path):
    try:
        return float(row[key])
    except (KeyError, ValueError):
        raise ValueError(f"{path}: column {key!r}: {row.get(key)!r} is not a number")


def positive(values):
    return [v if v > 0 else float("nan") for v in values]


def save(fig, folder, name, device):
    fig.suptitle(device, fontsize=7)
    fig.tight_layout()
    target = os.path.join(folder, f"trade_{name}.png")
    temp = os.path.join(folder, f".trade_{name}.png.tmp")
    fig.savefig(temp, dpi=110, format="png")
    plt.close(fig)
    os.replace(temp, target)
    print(f"plot.py: wrote {target}")


def curves(ax, groups, xlabel, ylabel, annotate=None):
    # Points stay in the CSV's order, the knob's (samples, size, resolution: increasing).
    for label, points in groups.items():
        xs = [p[0] for p in points]
        ys = positive([p[1] for p in points])
        ax.plot(xs, ys, marker="o", label=label)
        if annotate:
            for p in points:
                ax.annotate(p[2], (p[0], p[1] if p[1] > 0 else float("nan")), fontsize=6,
                            textcoords="offset points", xytext=(3, 3))
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)


def plot_prefilter(folder):
    rows, device = read_table(folder, "ibl_prefilter")
    if rows is None:
        return False
    path = "ibl_prefilter.csv"
    groups = {}
    for r in rows:
        key = f"{r['method']}, roughness {r['roughness']}"
        groups.setdefault(key, []).append(
            (number(r, "prefilter_ms", path), number(r, "mean_rel", path), r["samples"]))
    fig, ax = plt.subplots(figsize=(7, 5))
    curves(ax, groups, "prefilter pass, ms (median)", "mean relative error vs double reference", annotate=True)
    # Colour by roughness, line style by method: twelve curves would repeat the colour cycle.
    roughness = sorted({label.split("roughness ")[1] for label in groups}, key=float)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    styles = {"plain": "-", "filtered": "--", "mis": ":"}
    for line, label in zip(ax.get_lines(), groups):
        method, rough = label.split(", roughness ")
        line.set_color(colours[roughness.index(rough) % len(colours)])
        line.set_linestyle(styles.get(method, "-."))
    ax.legend(fontsize=7)
    ax.set_title("IBL prefilter: GGX samples (labels); plain (solid), filtered (dashed), mis (dotted)", fontsize=9)
    save(fig, folder, "ibl_prefilter", device)
    return True


def plot_lut(folder):
    rows, device = read_table(folder, "ibl_lut")
    if rows is None:
        return False
    path = "ibl_lut.csv"
    groups = {"mean abs": [], "max abs": []}
    for r in rows:
        t = number(r, "lut_ms", path)
        groups["mean abs"].append((t, number(r, "mean_abs", path), r["size"]))
        groups["max abs"].append((t, number(r, "max_abs", path), r["size"]))
    fig, ax = plt.subplots(figsize=(7, 5))
    curves(ax, groups, "LUT pass, ms (median)", "abs error of the bilinear lookup", annotate=True)
    ax.set_title("IBL split-sum LUT: size n (labels: n x n)", fontsize=9)
    save(fig, folder, "ibl_lut", device)
    return True


def plot_irradiance(folder):
    rows, device = read_table(folder, "ibl_irradiance")
    if rows is None:
        return False
    path = "ibl_irradiance.csv"
    groups = {}
    for r in rows:
        groups.setdefault(r["method"], []).append((number(r, "ms", path), number(r, "max_rel", path), r["source"]))
    fig, ax = plt.subplots(figsize=(7, 5))
    curves(ax, groups, "stage, ms (median)", "max relative error vs double reference", annotate=True)
    ax.set_title("Irradiance: convolution vs SH9, source texels per face edge (labels)", fontsize=9)
    save(fig, folder, "ibl_irradiance", device)
    return True


def plot_bake(folder):
    rows, device = read_table(folder, "bake")
    if rows is None:
        return False
    path = "bake.csv"
    by_time, by_memory = {}, {}
    for r in rows:
        key = f"{r['format']} {r['layout']}"
        e = number(r, "albedo_mean", path)
        by_time.setdefault(key, []).append((number(r, "bake_s", path), e, r["resolution"]))
        by_memory.setdefault(key, []).append((number(r, "mib", path), e, r["resolution"]))
    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 5))
    curves(a, by_time, "bake time, s", "albedo mean abs error vs live", annotate=True)
    a.set_title("Bake: resolution (labels) by format and layout: time", fontsize=9)
    curves(b, by_memory, "GPU memory, MiB", "albedo mean abs error vs live", annotate=True)
    b.set_title("Bake: memory", fontsize=9)
    save(fig, folder, "bake", device)
    return True


def plot_render(folder):
    rows, device = read_table(folder, "render")
    if rows is None:
        return False
    path = "render.csv"
    groups = {}
    live_ms = None
    for r in rows:
        if r["texture"] == "live":
            live_ms = number(r, "frame_ms", path)
            continue
        key = f"{r['format']} {r['layout']}"
        groups.setdefault(key, []).append((number(r, "frame_ms", path), number(r, "mean_abs", path), r["resolution"]))
    fig, ax = plt.subplots(figsize=(7, 5))
    curves(ax, groups, "frame time, ms (median)", "mean abs error vs live, display sRGB", annotate=True)
    if live_ms is not None:
        ax.axvline(live_ms, color="k", linestyle="--", linewidth=1, label="live")
    ax.axhline(1 / 255, color="grey", linestyle=":", linewidth=1, label="1/255")
    ax.legend(fontsize=7)
    ax.set_title("Baked vs live: bake resolution (labels) by format and layout", fontsize=9)
    save(fig, folder, "render", device)
    return True


def plot_aa(folder):
    rows, device = read_table(folder, "aa")
    if rows is None:
        return False
    path = "aa.csv"
    distances = []
    for r in rows:
        if r["distance"] not in distances:
            distances.append(r["distance"])
    fig, axes = plt.subplots(1, len(distances), figsize=(4.2 * len(distances), 4.2), squeeze=False)
    for ax, distance in zip(axes[0], distances):
        groups = {}
        for r in rows:
            if r["distance"] != distance:
                continue
            label = "analytic" if r["aa"] == "analytic" else "unfiltered"
            groups.setdefault(label, []).append(
                (number(r, "draw_ms", path), number(r, "mean_abs", path), r["samples"] + " spp"))
        curves(ax, groups, "draw time, ms (median)", "mean abs error vs 64 spp, display sRGB", annotate=True)
        ax.axhline(1 / 255, color="grey", linestyle=":", linewidth=1, label="1/255")
        ax.legend(fontsize=7)
        ax.set_title(f"{distance} camera: shading samples per pixel (labels)", fontsize=9)
    save(fig, folder, "aa", device)
    return True


def plot_datasheet(folder):
    rows, device = read_table(folder, "datasheet")
    if rows is None:
        return False
    path = "datasheet.csv"
    fig, ax = plt.subplots(figsize=(9, 6))
    topics = {}
    for r in rows:
        topics.setdefault(r["topic"], []).append(r)
    for topic, rs in sorted(topics.items()):
        xs = [max(number(r, "ns_per_eval", path), 1e-3) for r in rs]
        ys = [max(number(r, "error_over_tolerance", path), 1e-4) for r in rs]
        ax.scatter(xs, ys, label=topic, s=14)
        for r, x, y in zip(rs, xs, ys):
            ax.annotate(r["function"], (x, y), fontsize=5, textcoords="offset points", xytext=(2, 2))
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("GPU ns per evaluation (overhead subtracted; floored at 1e-3)")
    ax.set_ylabel("worst error vs cpu64 / the function's tolerance (floored at 1e-4)")
    ax.axhline(1, color="grey", linestyle=":", linewidth=1, label="tolerance")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    ax.set_title("Datasheet: cost against error of every registered function", fontsize=9)
    save(fig, folder, "datasheet", device)
    return True


def plot_cpu(folder):
    rows, device = read_table(folder, "cpu_throughput")
    if rows is None:
        return False
    path = "cpu_throughput.csv"
    labels = [f"{r['kernel']} {r['path']} {r['scalar']} x{r['threads']}" for r in rows]
    values = [number(r, "msamples_per_s", path) for r in rows]
    fig, ax = plt.subplots(figsize=(8, 0.3 * len(rows) + 1.5))
    ax.barh(range(len(rows)), values)
    ax.set_yticks(range(len(rows)))
    ax.set_yticklabels(labels, fontsize=7)
    ax.invert_yaxis()
    ax.set_xscale("log")
    ax.set_xlabel("Msamples/s (median)")
    ax.set_title("CPU: the C++ mirror's throughput", fontsize=9)
    save(fig, folder, "cpu", device)
    return True


def main(argv):
    if len(argv) != 2:
        print("usage: plot.py RESULTS_DIR", file=sys.stderr)
        return 2
    folder = argv[1]
    if not os.path.isdir(folder):
        print(f"plot.py: error: {folder} is not a directory", file=sys.stderr)
        return 2
    plots = [plot_datasheet, plot_prefilter, plot_lut, plot_irradiance, plot_cpu, plot_bake, plot_render, plot_aa]
    made = 0
    try:
        for plot in plots:
            if plot(folder):
                made += 1
            else:
                print(f"plot.py: note: {plot.__name__[5:]}: no CSV in {folder}, skipped")
    except ValueError as e:
        print(f"plot.py: error: {e}", file=sys.stderr)
        return 2
    if made == 0:
        print(f"plot.py: error: no criminowl-bench CSV in {folder}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
