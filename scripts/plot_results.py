#!/usr/bin/env python3
"""Draws the figures of a `lamas reproduce` output directory.

Reads DIR/summary.json (its "figures" list names each PNG, its CSV, axis labels
and the CSV columns of every curve) and writes one PNG per entry: the mean over
runs as a line and its 95% confidence interval as a shaded band, a second metric
(Experiment 7) on a right-hand axis. Optional keys of an entry (the scaling
study's figures): "x" (the x column, default "episode"), "x_ticks" (a list of
{"value", "label"}), "smooth" (false: no moving average), "y_min"/"y_max" (the
possible range: bands are clipped to it), "legend_outside" (legend below the
plot), and empty cells for series without a value at that x. Uses only matplotlib (Debian's
python3-matplotlib) with the Agg backend, so it runs without a display.

Usage: scripts/plot_results.py DIR
"""
import csv
import json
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


def draw(figure, directory):
    columns = read_columns(os.path.join(directory, figure["csv"]))
    episodes = columns[figure.get("x", "episode")]
    width = SMOOTHING if len(episodes) >= 200 and figure.get("smooth", True) else 1
    outside = figure.get("legend_outside", False)
    low_limit = figure.get("y_min", float("-inf"))
    high_limit = figure.get("y_max", float("inf"))
    fig, left = plt.subplots(figsize=(7.0, 5.6 if outside else 4.2), dpi=110)
    axes = [left]
    if figure.get("y2_label"):
        axes.append(left.twinx())
    lines = []
    for index, series in enumerate(figure["series"]):
        axis = axes[min(series["axis"], len(axes) - 1)]
        prefix = series["column"]
        mean = smooth(columns[prefix + " mean"], width)
        low = clip(smooth(columns[prefix + " lo"], width), low_limit, high_limit)
        high = clip(smooth(columns[prefix + " hi"], width), low_limit, high_limit)
        label = series["label"]
        if len(axes) > 1:
            label += " (" + (figure["y_label"] if series["axis"] == 0 else figure["y2_label"]) + ")"
        style = "-" if series["axis"] == 0 else "--"
        marker = "o" if figure.get("x_ticks") else None
        (line,) = axis.plot(episodes, mean, style, color="C%d" % index, linewidth=1.3, label=label,
                            marker=marker, markersize=3)
        axis.fill_between(episodes, low, high, color=line.get_color(), alpha=0.18, linewidth=0)
        lines.append(line)
    left.set_xlabel(figure["x_label"])
    left.set_ylabel(figure["y_label"])
    if len(axes) > 1:
        axes[1].set_ylabel(figure["y2_label"])
    title = figure["title"]
    if outside:
        title = "\n".join(textwrap.wrap(title, 90))
    left.set_title(title, fontsize=9)
    left.grid(True, alpha=0.3)
    if figure.get("x_ticks"):
        left.set_xticks([t["value"] for t in figure["x_ticks"]])
        left.set_xticklabels([t["label"] for t in figure["x_ticks"]], fontsize=8)
    if figure.get("y_max") is not None and figure.get("y_min") is not None:
        left.set_ylim(figure["y_min"], figure["y_max"] * 1.02)
    elif figure.get("y_min") is not None:
        left.set_ylim(bottom=figure["y_min"])
    if outside:
        left.legend(lines, [line.get_label() for line in lines], fontsize=7, loc="upper center",
                    bbox_to_anchor=(0.5, -0.16 if figure.get("x_ticks") else -0.12), ncol=2)
    else:
        left.legend(lines, [line.get_label() for line in lines], fontsize=8, loc="best")
    note = "mean over runs, shaded: 95% CI"
    if width > 1:
        note += ", %d-episode moving average" % width
    fig.text(0.99, 0.005, note, ha="right", va="bottom", fontsize=7, color="0.4")
    fig.tight_layout()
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
