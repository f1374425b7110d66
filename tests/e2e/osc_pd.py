#!/usr/bin/python3
"""The Pd vanilla patch docs/pd/msd_mapping.pd against `play --audio-api none --tick external`,
headless (pd -nogui -nosound under a timeout; not -batch, which quits before packets arrive).
The patch pushes mass 25 from its slider (/msd/forceX ,ff 25 0.5: Pd's floats), clocks the
model with /msd/bang every 20 ms, reads the stream's positions into the array msd-x, asks
/msd/get massesSpeeds 25 after each bang (answered /msd/massesSpeedsNo, as msd names it) and drives a phasor~ from |x speed| (110 Hz +
20000 Hz per unit a tick). Checks, against `simulate --answers` of the same model with the
same push: every position and speed Pd received at tick N (to the 6 digits Pd prints), the
phasor~'s frequency, and the array's final contents. Prints the round trip (bang to answer,
median over the run). Usage: osc_pd.py MSDSYNTH PATCH"""
import csv
import os
import random
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

msdsynth, patch = sys.argv[1], sys.argv[2]
if shutil.which("pd") is None:
    print("SKIP: pd not installed (puredata-core)")
    sys.exit(77)
work = tempfile.mkdtemp()


def fail(text):
    print("FAIL:", text)
    sys.exit(1)


# The patch names the scene it is wired to (docs/pd/msd_mapping.toml, beside it in the
# repository): that scene's own script is the model here.
m = re.search(r"play (docs/pd/\S+\.toml)", open(patch).read())
if not m:
    fail("the patch does not name the scene it expects (play docs/pd/NAME.toml)")
root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(patch))))
scene = os.path.join(root, m.group(1))
script = os.path.join(os.path.dirname(scene), re.search(r'script = "(\S+)"', open(scene).read()).group(1))
model = [line for line in open(script).read().splitlines() if line and not line.startswith("#")]
if sum(line.startswith("mass ") for line in model) != 30:
    fail("%s: not the 30-mass scene the patch is wired to" % script)
TICKS = 400
sim = model + ["at 0 forceX 25 0.5"]
sim += ["at %d get massesPos" % t for t in range(TICKS)]
sim += ["at %d get massesSpeeds 25" % t for t in range(TICKS)]  # massesSpeedsNo 25
open(os.path.join(work, "sim.msd"), "w").write("\n".join(sim) + "\n")
open(os.path.join(work, "sim.toml"), "w").write(
    '[scene]\nname = "pd"\n\n[model]\ndims = 2\ntick_rate = 100\nscript = "sim.msd"\n')


answers = os.path.join(work, "answers.csv")
r = subprocess.run([msdsynth, "simulate", os.path.join(work, "sim.toml"), "--ticks", str(TICKS),
                    "--answers", answers, "-o", os.devnull], capture_output=True, text=True)
if r.returncode != 0:
    fail("simulate: " + r.stderr)
pos, speed = {}, {}
with open(answers) as f:
    for d in csv.DictReader(f):
        into = pos if d["selector"] == "massesPos" else speed
        into[(int(d["tick"]), int(d["id"]))] = (float(d["v1"]), float(d["v2"]))

port = 20000 + random.randrange(20000)
log = open(os.path.join(work, "play.log"), "w+")
play = subprocess.Popen([msdsynth, "play", scene, "--audio-api", "none",
                         "--tick", "external", "--osc-in", str(port), "--osc-out",
                         "127.0.0.1:%d" % (port + 1), "--osc-every", "1", "--quiet",
                         "--seconds", "8"], stderr=log)
for _ in range(100):
    time.sleep(0.05)
    log.seek(0)
    if " on none, " in log.read():
        break
t0 = time.monotonic()
pd = subprocess.run(["timeout", "4", "pd", "-nogui", "-nosound", "-stderr", "-send",
                     "msd-config %d %d" % (port, port + 1), "-send", "msd-slider 0.5", "-send",
                     "msd-run 1", "-send", "msd-autostop bang", "-open", patch],
                    capture_output=True, text=True)
play.terminate()
play.wait()
# Without msd-autostop the patch keeps running: nothing stops it or prints the array at 2.3 s.
alone = subprocess.run(["timeout", "3", "pd", "-nogui", "-nosound", "-stderr", "-send",
                        "msd-config %d %d" % (port, port + 1), "-send", "msd-run 1", "-open",
                        patch], capture_output=True, text=True)
if "msd-array" in alone.stderr:
    fail("the patch stopped itself without msd-autostop")
out = pd.stderr.splitlines()
tick, checked, worst, hz, vxs, rtt, array = None, 0, 0.0, [], [], [], None
last = {}
for line in out:
    m = re.match(r"msd-tick: (\S+)$", line)
    if m:
        tick = int(float(m.group(1)))
        continue
    m = re.match(r"msd-pos: (\S+) (\S+) (\S+)$", line)
    if m and tick is not None:
        i, x, y = int(float(m.group(1))), float(m.group(2)), float(m.group(3))
        wx, wy = pos[(tick, i)]
        worst = max(worst, abs(x - wx) / max(1.0, abs(wx)), abs(y - wy) / max(1.0, abs(wy)))
        last[i] = x
        checked += 1
        continue
    m = re.match(r"msd-speed: 25 (\S+) (\S+)$", line)
    if m and tick is not None:
        vx, vy = float(m.group(1)), float(m.group(2))
        wvx, wvy = speed[(tick, 25)]
        vxs.append(abs(vx))
        worst = max(worst, abs(vx - wvx), abs(vy - wvy))
        checked += 1
        continue
    m = re.match(r"phasor-hz: (\S+)$", line)
    if m:
        hz.append(float(m.group(1)))
        continue
    m = re.match(r"msd-rtt-ms: (\S+)$", line)
    if m:
        rtt.append(float(m.group(1)))
        continue
    m = re.match(r"msd-array: (.*)$", line)
    if m:
        array = [float(v) for v in m.group(1).split()]
ticks_seen = tick
print("Pd received %d positions and speeds up to tick %s; largest difference from simulate "
      "--answers %.2g (relative, Pd prints 6 digits)" % (checked, ticks_seen, worst))
if checked < 30 * 20 or worst > 2e-5:
    print("\n".join(out[:40]))
    fail("Pd's received values do not match")
# Each answer prints its frequency and its speed (in either order: a fan-out).
bad = [h for h, v in zip(hz, vxs) if abs(h - (110 + 20000 * v)) > 1e-4 * h + 0.01]
if not hz or len(hz) != len(vxs) or bad:
    fail("phasor~ frequencies: %d, %d wrong" % (len(hz), len(bad)))
if array is None or len(array) != 30 or any(abs(array[i] - last[i]) > 1e-5 * max(1, abs(last[i]))
                                             for i in range(30)):
    fail("the array msd-x does not hold the last positions: %s" % array)
if len(rtt) != len(hz):
    fail("%d round trips timed for %d answers" % (len(rtt), len(hz)))
print("round trip Pd -> msdsynth -> Pd (bang + get sent, answer parsed; Pd's [realtime]): "
      "median %.2f ms, min %.2f, max %.2f over %d" % (statistics.median(rtt), min(rtt), max(rtt),
                                                      len(rtt)))
print("ok: Pd's positions, speeds, phasor~ frequency (%d values, last %.2f Hz) and array match"
      % (len(hz), hz[-1]))
