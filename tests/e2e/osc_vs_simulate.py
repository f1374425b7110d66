#!/usr/bin/python3
"""The OSC stream against `simulate --answers`, with oscdump -L as the receiver: a 30-mass
chain at 100 Hz (a scene including an msd script that pushes two masses at tick 10 and asks
`get massesPos` at every tick), played with `--audio-api none --osc-every K` for 3 s, and
simulated for the same ticks. Checks: one bundle every K ticks with none lost, 30 masses in
each, and every streamed position equal to simulate's answer of the same tick to the 6
decimals oscdump prints (|a - b| <= 1e-6; the stream sends float32, simulate writes the same
double state). Usage: osc_vs_simulate.py MSDSYNTH [K]"""
import csv
import os
import random
import re
import subprocess
import sys
import tempfile
import time

msdsynth = sys.argv[1]
K = int(sys.argv[2]) if len(sys.argv) > 2 else 2
TICKS = 400
work = tempfile.mkdtemp()
rng = random.Random(2005)
lines = ["dims 2"]
for i in range(30):
    lines.append("mass m mobile 1 %.4f %.4f" % (rng.uniform(-0.8, 0.8), rng.uniform(-0.8, 0.8)))
for i in range(29):
    lines.append("link chain %d %d 0.005 0.0005" % (i, i + 1))
lines += ["at 10 forceX 25 0.05", "at 10 forceY 22 0.05", "at 60 speedX 3 0.01"]
lines += ["at %d get massesPos" % t for t in range(TICKS)]
open(os.path.join(work, "chain.msd"), "w").write("\n".join(lines) + "\n")
open(os.path.join(work, "chain.toml"), "w").write(
    '[scene]\nname = "osc-vs-simulate"\n\n[model]\ndims = 2\ntick_rate = 100\n'
    'script = "chain.msd"\n')
scene = os.path.join(work, "chain.toml")


def fail(text):
    print("FAIL:", text)
    sys.exit(1)


answers = os.path.join(work, "answers.csv")
r = subprocess.run([msdsynth, "simulate", scene, "--ticks", str(TICKS), "--answers", answers,
                    "-o", os.devnull], capture_output=True, text=True)
if r.returncode != 0:
    fail("simulate: " + r.stderr)
want = {}  # (tick, id) -> (x, y)
with open(answers) as f:
    rows = list(csv.reader(f))
header = rows[0]
for row in rows[1:]:
    d = dict(zip(header, row))
    want[(int(d["tick"]), int(d["id"]))] = (float(d["v1"]), float(d["v2"]))

port = 20000 + random.randrange(20000)
dump_path = os.path.join(work, "dump.txt")
dump = subprocess.Popen(["oscdump", "-L", str(port + 1)], stdout=open(dump_path, "w"),
                        stderr=subprocess.DEVNULL)
time.sleep(0.3)
p = subprocess.run([msdsynth, "play", scene, "--audio-api", "none", "--osc-in", str(port),
                    "--osc-out", "127.0.0.1:%d" % (port + 1), "--osc-every", str(K), "--quiet",
                    "--seconds", "3.5"], capture_output=True, text=True)
time.sleep(0.3)
dump.terminate()
dump.wait()
if p.returncode != 0:
    fail("play: " + p.stderr)
bundles = {}  # tick -> {id: (x, y)}
current = None
for line in open(dump_path):
    m = re.match(r"\S+ /msd/tick i (\d+)", line)
    if m:
        current = bundles.setdefault(int(m.group(1)), {})
        continue
    m = re.match(r"\S+ /msd/massesPos iff (\d+) (\S+) (\S+)", line)
    if m and current is not None:
        current[int(m.group(1))] = (float(m.group(2)), float(m.group(3)))
ticks = sorted(bundles)
if len(ticks) < 300 // K:
    fail("only %d bundles" % len(ticks))
if any(b - a != K for a, b in zip(ticks, ticks[1:])) or ticks[0] % K != 0:
    fail("the bundles are not every %d ticks: %s" % (K, ticks[:20]))
compared, worst = 0, 0.0
for t in ticks:
    if len(bundles[t]) != 30:
        fail("tick %d: %d masses, not 30" % (t, len(bundles[t])))
    if t >= TICKS:
        continue
    for i, (x, y) in bundles[t].items():
        wx, wy = want[(t, i)]
        worst = max(worst, abs(x - wx), abs(y - wy))
        compared += 1
print("%d bundles, ticks %d..%d every %d, none lost; %d positions compared with simulate "
      "--answers, largest difference %.2g" % (len(ticks), ticks[0], ticks[-1], K, compared, worst))
if compared < 30 * 100 or worst > 1e-6:
    fail("the stream differs from simulate --answers")
print("ok: the stream equals simulate --answers to the printed precision")
