"""Issue 29's scaling plot: one 3-D plate's tick from ~1,000 to ~100,000 elements on 1 and 2
threads, as a share of real time at 48 kHz (bench_speed's threads/N/SIDE medians).
Usage: /usr/bin/python3 bench/issue29_plot.py THREADS_JSON OUT_PNG"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

runs = {}
for b in json.load(open(sys.argv[1]))["benchmarks"]:
    if b.get("aggregate_name") != "median":
        continue
    _, threads, _side = b["run_name"].split("/")[:3]
    runs.setdefault(int(threads), []).append((b["elements"], b["x_realtime"]))
fig, ax = plt.subplots(figsize=(7, 4.2))
for threads, points in sorted(runs.items()):
    points.sort()
    ax.plot([p[0] for p in points], [p[1] for p in points], "o-",
            label="%d thread%s" % (threads, "s" if threads > 1 else ""))
ax.axhline(1.0, color="grey", linestyle="--", linewidth=1)
ax.text(1100, 1.05, "real time (48 kHz)", color="grey")
ax.set_xscale("log")
ax.set_yscale("log")
ax.set_xlabel("elements (masses + links) of the 3-D plate")
ax.set_ylabel("tick time x 48,000 (share of real time)")
ax.set_title("One model on 1 and 2 threads (gathered layout, medians)")
ax.grid(True, which="both", alpha=0.3)
ax.legend()
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=110)
# Where two threads start to pay, and the largest model that keeps real time.
one = dict(runs.get(1, []))
two = dict(runs.get(2, []))
pays = [e for e in sorted(two) if e in one and two[e] < one[e]]
print("two threads pay from %s elements" % (pays[0] if pays else "(nowhere measured)"))
for threads, points in sorted(runs.items()):
    ok = [e for e, x in points if x <= 1.0]
    print("%d thread(s): largest measured model in real time: %s elements" % (
        threads, max(ok) if ok else "none"))
print("wrote %s" % sys.argv[2])
