#!/usr/bin/env python3
"""The cost of a `bang` for a 1,000-mass 2-D model in Pd vanilla ([msd2D], Pd's message
dispatch included) against `msdsynth simulate` of the same model (docs/pd.md).

The model: a 40 x 25 grid of masses 1 apart, the first row fixed, each mass linked to its
right and lower neighbours (1,935 links), pulled down by a force on the last row once.
Pd: [realtime] around an [until] loop of BANGS bangs to the object, in -batch mode.
simulate: the CPU time (user + system) of --ticks BANGS + 1 minus that of --ticks 1 (load and
CSV out), with --every BANGS so that it writes two rows: on a shared machine its wall time
measures the other processes too. Prints the median of RUNS runs of each, in microseconds a
bang.

Usage: bang_cost.py MSDSYNTH PD_DIR WORK_DIR [BANGS [RUNS]]"""
import os
import resource
import statistics
import subprocess
import sys

MSDSYNTH, PD_DIR, WORK = sys.argv[1], os.path.abspath(sys.argv[2]), os.path.abspath(sys.argv[3])
BANGS = int(sys.argv[4]) if len(sys.argv) > 4 else 2000
RUNS = int(sys.argv[5]) if len(sys.argv) > 5 else 5
W, H = 40, 25
os.makedirs(WORK, exist_ok=True)


def model():
    m = []
    for j in range(H):
        for i in range(W):
            m.append("mass m %d 1 %d %d" % (0 if j == 0 else 1, i, -j))
    for j in range(H):
        for i in range(W):
            n = j * W + i
            if i + 1 < W:
                m.append("link h %d %d 0.125 0.01" % (n, n + 1))
            if j + 1 < H:
                m.append("link v %d %d 0.125 0.01" % (n, n + W))
    for i in range(W):
        m.append("forceY %d -0.5" % ((H - 1) * W + i))
    return m


def pd_run(msgs):
    path = os.path.join(WORK, "bang_cost.pd")
    box = " \\, ".join(msgs)
    open(path, "w").write("\n".join([
        "#N canvas 0 0 400 300 12;",
        "#X obj 10 10 loadbang;",            # 0
        "#X obj 10 40 t b b b b;",           # 1
        "#X msg 200 70 " + box + ";",        # 2
        "#X obj 10 150 msd2D;",              # 3
        "#X obj 100 100 realtime;",          # 4
        "#X msg 40 70 %d;" % BANGS,          # 5
        "#X obj 40 100 until;",              # 6
        "#X obj 100 130 print T;",           # 7
        "#X msg 300 130 \\; pd quit;",        # 8
        "#X connect 0 0 1 0;",
        "#X connect 1 3 2 0;",
        "#X connect 2 0 3 0;",
        "#X connect 1 2 4 0;",
        "#X connect 1 1 5 0;",
        "#X connect 5 0 6 0;",
        "#X connect 6 0 3 0;",
        "#X connect 1 0 4 1;",
        "#X connect 4 0 7 0;",
        "#X connect 1 0 8 0;",
    ]) + "\n")
    out = subprocess.run(["timeout", "300", "pd", "-nogui", "-nosound", "-nomidi", "-batch",
                          "-stderr", "-noprefs", "-path", PD_DIR, "-open", path],
                         capture_output=True, text=True).stderr
    for line in out.splitlines():
        if line.startswith("T: "):
            return float(line[3:]) * 1000 / BANGS  # ms in all -> us a bang
    raise SystemExit("pd printed no time:\n" + out[-2000:])


def cpu_children():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def simulate_run(script, ticks):
    t = cpu_children()
    subprocess.run([MSDSYNTH, "simulate", script, "--ticks", str(ticks), "--every",
                    str(max(ticks, 1)), "-o", os.devnull], check=True)
    return cpu_children() - t


def main():
    msgs = model()
    script = os.path.join(WORK, "bang_cost.msd")
    open(script, "w").write("dims 2\n" + "\n".join(msgs) + "\n")
    pd, sim = [], []
    for _ in range(RUNS):
        pd.append(pd_run(msgs))
        sim.append((simulate_run(script, BANGS + 1) - simulate_run(script, 1)) * 1e6 / BANGS)
    print("1000 masses, 1935 links, 2-D, %d bangs, %d runs" % (BANGS, RUNS))
    print("pd [msd2D]: median %.1f us a bang (runs: %s)" %
          (statistics.median(pd), " ".join("%.1f" % v for v in pd)))
    print("simulate:   median %.1f us a tick, CPU (runs: %s)" %
          (statistics.median(sim), " ".join("%.1f" % v for v in sim)))


if __name__ == "__main__":
    main()
