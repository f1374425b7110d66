#!/usr/bin/env python3
"""Plots a flock's trajectories from `msdsynth simulate --what pos` CSV (tick,mass,name,x1,x2):
every bird's path as a thin line, the centre of gravity (the §5.2 mean position) bold.
Usage: plot_flock.py IN.csv OUT.png [--name bird] [--title TEXT]"""
import argparse
import collections
import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("csv")
    ap.add_argument("png")
    ap.add_argument("--name", default="bird")
    ap.add_argument("--title", default="")
    a = ap.parse_args()
    paths = collections.defaultdict(list)
    by_tick = collections.defaultdict(list)
    for r in csv.DictReader(open(a.csv)):
        if r["name"] != a.name:
            continue
        p = (float(r["x1"]), float(r["x2"]))
        paths[int(r["mass"])].append(p)
        by_tick[int(r["tick"])].append(p)
    fig, ax = plt.subplots(figsize=(6, 6), dpi=100)
    for path in paths.values():
        ax.plot([p[0] for p in path], [p[1] for p in path], lw=0.4, alpha=0.5, color="tab:blue")
        ax.plot(path[-1][0], path[-1][1], ".", ms=3, color="tab:blue")
    ticks = sorted(by_tick)
    cx = [sum(p[0] for p in by_tick[t]) / len(by_tick[t]) for t in ticks]
    cy = [sum(p[1] for p in by_tick[t]) / len(by_tick[t]) for t in ticks]
    ax.plot(cx, cy, lw=2.0, color="tab:red", label="centre of gravity")
    ax.plot(cx[0], cy[0], "o", color="tab:red")
    ax.set_aspect("equal")
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.legend(loc="upper right")
    if a.title:
        ax.set_title(a.title)
    fig.tight_layout()
    fig.savefig(a.png)


if __name__ == "__main__":
    main()
