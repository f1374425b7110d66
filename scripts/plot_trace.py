#!/usr/bin/python3
"""Plots columns of a `msdsynth render --trace` CSV against time as a PNG (fig. 5.4, bottom).

    plot_trace.py TRACE.csv OUT.png [--columns v1,v2] [--labels "x speed,y speed"]
                  [--title TEXT] [--ylabel TEXT] [--xlabel TEXT] [--mark SECONDS]...

Drawn with matplotlib (Debian's python3-matplotlib, which scripts/setup.sh installs): one
curve per column, in the order given, with a legend; each --mark adds a dashed vertical line.
"""
import argparse
import csv

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402


def read_trace(path, cols):
    """The `seconds` column and the named columns, as lists of floats."""
    t, series = [], [[] for _ in cols]
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            t.append(float(row["seconds"]))
            for s, c in zip(series, cols):
                s.append(float(row[c]))
    return t, series


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("trace")
    ap.add_argument("out")
    ap.add_argument("--columns", default="v1,v2")
    ap.add_argument("--labels", default="")
    ap.add_argument("--title", default="")
    ap.add_argument("--ylabel", default="speed (units/tick)")
    ap.add_argument("--xlabel", default="time (s)")
    ap.add_argument("--mark", type=float, action="append", default=[],
                    help="draw a dashed vertical line at this time")
    a = ap.parse_args()
    cols = a.columns.split(",")
    labels = a.labels.split(",") if a.labels else cols
    if len(labels) != len(cols):
        ap.error("--labels needs one label per column of --columns")
    t, series = read_trace(a.trace, cols)

    fig, ax = plt.subplots(figsize=(6.4, 3.2), dpi=100)
    for s, label in zip(series, labels):
        ax.plot(t, s, linewidth=1.5, label=label)
    for m in a.mark:
        ax.axvline(m, color="0.45", linestyle="--", linewidth=1,
                   label="t = %g s" % m)
    ax.axhline(0, color="0.6", linewidth=0.8)
    ax.set_xlim(t[0], t[-1])
    ax.set_xlabel(a.xlabel)
    ax.set_ylabel(a.ylabel)
    if a.title:
        ax.set_title(a.title)
    ax.grid(True, color="#dcdcdc")
    ax.legend(loc="upper right", fontsize=9)
    fig.tight_layout()
    fig.savefig(a.out)
    plt.close(fig)


if __name__ == "__main__":
    main()
