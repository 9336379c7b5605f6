#!/usr/bin/env python3
"""Draws the figures of a `lamas reproduce` output directory.

Reads DIR/summary.json (its "figures" list names each PNG, its CSV, axis labels
and the CSV columns of every curve) and writes one PNG per entry: the mean over
runs as a line and its 95% confidence interval as a shaded band, a second metric
(Experiment 7) on a right-hand axis. Optional keys of an entry (the scaling
study's figures): "x" (the x column, default "episode"), "x_ticks" (a list of
{"value", "label"}), "smooth" (false: no moving average), "y_min"/"y_max" and "y2_min"/"y2_max" (the possible range of each axis: bands are clipped to it),
and empty cells for series without a value at that x. The legend goes below the
plot; three or more series whose bands overlap are drawn apart, one panel each,
with the other series' means in grey behind. Uses only matplotlib (Debian's
python3-matplotlib) with the Agg backend, so it runs without a display.

Usage: scripts/plot_results.py DIR
"""
import csv
import json
import math
import os
import sys
import textwrap

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)

# Long runs are smoothed for readability with a centred moving average of this
# many episodes (the CSVs keep every episode).
SMOOTHING = 10


def read_columns(path):
    with open(path, newline="") as handle:
        rows = list(csv.reader(handle))
    header, body = rows[0], rows[1:]
    return {name: [float(row[i]) if row[i] != "" else float("nan") for row in body]
            for i, name in enumerate(header)}


def clip(values, low, high):
    return [min(max(v, low), high) for v in values]


def smooth(values, width):
    if width <= 1 or len(values) < 2 * width:
        return values
    half = width // 2
    out = []
    for i in range(len(values)):
        window = values[max(0, i - half): i + half + 1]
        out.append(sum(window) / len(window))
    return out


def series_curves(figure, columns, width):
    """Per series: (label, axis, mean, low, high), bands clipped to their axis's possible range."""
    limits = [(figure.get("y_min", float("-inf")), figure.get("y_max", float("inf"))),
              (figure.get("y2_min", float("-inf")), figure.get("y2_max", float("inf")))]
    curves = []
    for series in figure["series"]:
        axis = min(series["axis"], 1 if figure.get("y2_label") else 0)
        low_limit, high_limit = limits[axis]
        prefix = series["column"]
        mean = smooth(columns[prefix + " mean"], width)
        low = clip(smooth(columns[prefix + " lo"], width), low_limit, high_limit)
        high = clip(smooth(columns[prefix + " hi"], width), low_limit, high_limit)
        curves.append((series["label"], axis, mean, low, high))
    return curves


def band_overlap(curves):
    """The largest fraction of x values at which two series' bands intersect."""
    worst = 0.0
    for i in range(len(curves)):
        for j in range(i + 1, len(curves)):
            if curves[i][1] != curves[j][1]:
                continue
            pairs = list(zip(curves[i][3], curves[i][4], curves[j][3], curves[j][4]))
            both = [p for p in pairs if not any(math.isnan(v) for v in p)]
            if both:
                hits = sum(1 for lo1, hi1, lo2, hi2 in both if lo1 <= hi2 and lo2 <= hi1)
                worst = max(worst, hits / len(both))
    return worst


def y_limits(figure, curves, axis):
    """The data's extent (means and clipped bands), padded, within the possible range plus the pad."""
    values = [v for c in curves if c[1] == axis for part in c[2:] for v in part if not math.isnan(v)]
    if not values:
        return None
    low, high = min(values), max(values)
    pad = 0.04 * (high - low) if high > low else 1.0
    key = "y2_" if axis == 1 else "y_"
    possible_low, possible_high = figure.get(key + "min"), figure.get(key + "max")
    low = low - pad if possible_low is None else max(low, possible_low) - pad
    high = high + pad if possible_high is None else min(high, possible_high) + pad
    return low, high


def wrapped_title(figure, width):
    return "\n".join(textwrap.wrap(figure["title"], width))


def set_x_ticks(figure, axis, small=False):
    if figure.get("x_ticks"):
        axis.set_xticks([t["value"] for t in figure["x_ticks"]])
        labels = [t["label"].replace("\n", " ") if small else t["label"] for t in figure["x_ticks"]]
        axis.set_xticklabels(labels, fontsize=6 if small else 8,
                             rotation=50 if small else 0, ha="right" if small else "center")


def draw_together(figure, episodes, curves, note):
    """One plot; the legend below it, outside the curves."""
    fig, left = plt.subplots(figsize=(7.0, 5.4), dpi=110)
    axes = [left, left.twinx()] if figure.get("y2_label") else [left]
    lines = []
    marker = "o" if figure.get("x_ticks") else None
    for index, (label, axis_index, mean, low, high) in enumerate(curves):
        axis = axes[axis_index]
        if len(axes) > 1:
            label += " (" + (figure["y_label"] if axis_index == 0 else figure["y2_label"]) + ")"
        style = "-" if axis_index == 0 else "--"
        (line,) = axis.plot(episodes, mean, style, color="C%d" % index, linewidth=1.3, label=label,
                            marker=marker, markersize=3)
        axis.fill_between(episodes, low, high, color=line.get_color(), alpha=0.18, linewidth=0)
        lines.append(line)
    for axis_index, axis in enumerate(axes):
        limits = y_limits(figure, curves, axis_index)
        if limits:
            axis.set_ylim(*limits)
    left.set_xlabel(figure["x_label"])
    left.set_ylabel(figure["y_label"])
    if len(axes) > 1:
        axes[1].set_ylabel(figure["y2_label"])
    left.set_title(wrapped_title(figure, 80), fontsize=9)
    left.grid(True, alpha=0.3)
    set_x_ticks(figure, left)
    fig.legend(lines, [line.get_label() for line in lines], fontsize=8, loc="lower center",
               ncol=2, frameon=False, bbox_to_anchor=(0.5, 0.03))
    fig.text(0.99, 0.005, note, ha="right", va="bottom", fontsize=7, color="0.4")
    rows = (len(lines) + 1) // 2
    fig.tight_layout(rect=(0, 0.06 + 0.045 * rows, 1, 1))
    return fig


def draw_apart(figure, episodes, curves, note):
    """Small multiples: one panel per series with its band, the other series' means in grey behind it,
    all on the same axes, so that overlapping bands cannot hide each other."""
    count = len(curves)
    ncol = 2 if count <= 4 else 3
    nrow = (count + ncol - 1) // ncol
    fig, grid = plt.subplots(nrow, ncol, figsize=(7.0 if ncol == 2 else 8.4, 1.2 + 2.4 * nrow), dpi=110, sharex=True, sharey=True,
                             squeeze=False)
    limits = y_limits(figure, curves, 0)
    marker = "o" if figure.get("x_ticks") else None
    for index, (label, _, mean, low, high) in enumerate(curves):
        axis = grid[index // ncol][index % ncol]
        for other, (_, _, other_mean, _, _) in enumerate(curves):
            if other != index:
                axis.plot(episodes, other_mean, "-", color="0.72", linewidth=0.8)
        (line,) = axis.plot(episodes, mean, "-", color="C%d" % index, linewidth=1.4, marker=marker, markersize=3)
        axis.fill_between(episodes, low, high, color=line.get_color(), alpha=0.25, linewidth=0)
        axis.set_title("\n".join(textwrap.wrap(label, 34 if ncol == 3 else 50)), fontsize=8, color=line.get_color())
        axis.grid(True, alpha=0.3)
        axis.tick_params(labelsize=7)
        if limits:
            axis.set_ylim(*limits)
        set_x_ticks(figure, axis, small=True)
    for index in range(count, nrow * ncol):
        grid[index // ncol][index % ncol].axis("off")
    for row in grid:
        row[0].set_ylabel(figure["y_label"], fontsize=8)
    for column in range(ncol):
        bottom = max(r for r in range(nrow) if r * ncol + column < count)
        grid[bottom][column].set_xlabel(figure["x_label"], fontsize=8)
        grid[bottom][column].tick_params(labelbottom=True)
    fig.suptitle(wrapped_title(figure, 80), fontsize=9)
    fig.text(0.99, 0.005, note + "; grey: the other series' means", ha="right", va="bottom", fontsize=7,
             color="0.4")
    fig.tight_layout(rect=(0, 0.02, 1, 1))
    return fig


# Three or more series whose bands meet at more than this fraction of the x values
# are drawn apart, one panel each.
OVERLAP_APART = 0.3


def draw(figure, directory):
    columns = read_columns(os.path.join(directory, figure["csv"]))
    episodes = columns[figure.get("x", "episode")]
    width = SMOOTHING if len(episodes) >= 200 and figure.get("smooth", True) else 1
    curves = series_curves(figure, columns, width)
    note = "mean over runs, shaded: 95% CI"
    if width > 1:
        note += ", %d-episode moving average" % width
    one_axis = not figure.get("y2_label")
    if one_axis and len(curves) >= 3 and band_overlap(curves) > OVERLAP_APART:
        fig = draw_apart(figure, episodes, curves, note)
    else:
        fig = draw_together(figure, episodes, curves, note)
    fig.savefig(os.path.join(directory, figure["file"]))
    plt.close(fig)


def main(argv):
    if len(argv) != 2:
        print("usage: plot_results.py DIR", file=sys.stderr)
        return 2
    directory = argv[1]
    with open(os.path.join(directory, "summary.json")) as handle:
        summary = json.load(handle)
    for figure in summary["figures"]:
        draw(figure, directory)
    print("drew %d figures in %s" % (len(summary["figures"]), directory))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
