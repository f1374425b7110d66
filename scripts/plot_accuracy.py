#!/usr/bin/python3
"""Error against cost from `msdsynth accuracy`'s CSV, as a PNG drawn with matplotlib.

usage: plot_accuracy.py TABLE.csv OUT.png [SUMMARY.md]
x: ns per element-update (log); y: the largest |cents| error over the 2-D chain's modes
(highest ω = 1 rad/tick, log). One point per integrator x precision x substeps; colour and
marker are the integrator, a filled marker double, a hollow one float; the label is the
substep count. With SUMMARY.md it also writes the per-configuration table of docs/accuracy.md.
Needs Debian's python3-matplotlib (scripts/setup.sh installs it).
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

STYLE = {  # integrator: (colour, marker, where its labels go in points from the marker)
    "msd": ("#c81e1e", "s", (0, 9)),
    "centred": ("#e68c00", "D", (0, -15)),
    "symplectic-euler": ("#289628", "^", (0, 9)),
    "verlet": ("#1e5ad2", "v", (0, -15)),
    "rk4": ("#8c28aa", "o", (9, -3)),
}
FLOOR = 1e-6  # cents: an exact result still gets a place on the log axis


def read_points(table):
    """(integrator, precision, substeps) -> (ns per element, modal max cents); unstable rows skipped."""
    points = {}
    with open(table, newline="") as f:
        for row in csv.DictReader(f):
            key = (row["integrator"], row["precision"], int(row["substeps"]))
            try:
                points[key] = (float(row["ns_per_element"]), float(row["modal_max_cents"]))
            except ValueError:
                pass  # unstable: no numbers
    return points


def main(table, out):
    points = read_points(table)
    fig, ax = plt.subplots(figsize=(9, 6), dpi=100)
    for (name, prec, s), (ns, cents) in sorted(points.items()):
        colour, marker, offset = STYLE.get(name, ("black", "o", (9, -3)))
        double = prec == "double"
        ax.plot(ns, max(cents, FLOOR), marker=marker, markersize=8, linestyle="none",
                markeredgecolor=colour, markeredgewidth=1.5,
                markerfacecolor=colour if double else "white")
        if double:
            ax.annotate("×%d" % s, (ns, max(cents, FLOOR)), xytext=offset,
                        textcoords="offset points", fontsize=8, color=colour,
                        ha="left" if offset[0] else "center")
    ax.set_xscale("log")
    ax.set_yscale("log")
    lo, hi = ax.get_ylim()
    ax.set_ylim(lo, hi * 2.5)  # room for the labels above the top row
    ax.set_xlabel("cost: ns per element-update (a mass or a link, per tick)")
    ax.set_ylabel("largest modal error (cents)")
    ax.set_title("Error against cost: 2-D chain, top mode at 1 rad/tick")
    ax.grid(True, which="major", color="#d7d7d7")
    ax.grid(True, which="minor", color="#eeeeee", linewidth=0.5)
    handles = [Line2D([], [], linestyle="none", marker=m, color=c, markersize=8, label=n)
               for n, (c, m, _) in STYLE.items()]
    handles += [
        Line2D([], [], linestyle="none", marker="s", color="black", markersize=8, label="double"),
        Line2D([], [], linestyle="none", marker="s", markerfacecolor="white",
               markeredgecolor="black", markersize=8, label="float"),
        Line2D([], [], linestyle="none", label="×N: N substeps"),
    ]
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1), frameon=False)
    fig.tight_layout()
    fig.savefig(out)
    plt.close(fig)


def summary(table, out):
    """The per-configuration summary table of docs/accuracy.md, as Markdown."""
    cfg = {}
    with open(table, newline="") as f:
        for r in csv.DictReader(f):
            cfg.setdefault((r["integrator"], r["precision"], r["substeps"]), []).append(r)

    def f(v):
        try:
            return "%.3g" % float(v)
        except ValueError:
            return v

    lines = ["| integrator | precision | S | ns/element | modal max ¢ | ¢ K/M=0.01 | ¢ K/M=0.1 |"
             " ¢ K/M=1 | decay % K/M=0.1 | decay % K/M=1 | drift K/M=0.1 | drift K/M=1 |"
             " unstable (K/M, ζ) |", "|" + "---|" * 13]
    for (name, prec, s), rs in cfg.items():
        def g(km, z, col):
            return next((r[col] for r in rs if float(r["k_over_m"]) == km and
                         float(r["zeta"]) == z), "")
        bad = " ".join("%s, %s" % (r["k_over_m"], r["zeta"]) for r in rs if r["status"] != "ok")
        lines.append("| " + " | ".join([name, prec, s, f(rs[0]["ns_per_element"]),
                     f(rs[0]["modal_max_cents"]), f(g(0.01, 0.01, "cents_error")),
                     f(g(0.1, 0.01, "cents_error")), f(g(1, 0.01, "cents_error")),
                     f(g(0.1, 0.1, "decay_error_pct")), f(g(1, 0.1, "decay_error_pct")),
                     f(g(0.1, 0, "energy_drift")), f(g(1, 0, "energy_drift")), bad or "—"]) + " |")
    with open(out, "w") as f_out:
        f_out.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__.strip().splitlines()[2])
    main(sys.argv[1], sys.argv[2])
    if len(sys.argv) > 3:
        summary(sys.argv[1], sys.argv[3])
