#!/usr/bin/python3
"""Time tags with a real client (python3-liblo): `play additive --audio-api none` streams
every tick, each bundle stamped with the OSC time of its tick. Checks:
1. a bundle timed 0.4 s ahead (/msd/posY ,if 5 50) lands on the first tick at or after its
   time tag: the first stream bundle showing mass 5 at y > 25 carries a time tag >= T, and
   the bundle before it one < T;
2. a late bundle (a time tag 1 s in the past) applies at once;
3. 1,100 future messages from one sender, who may hold a quarter of the pool's 1,024 slots
   (issue 28, H24): 256 held, 844 refused, counted as overflow (was 1,024 and 76).
Usage: osc_timetag.py MSDSYNTH"""
import os
import random
import socket
import struct
import subprocess
import sys
import threading
import time

try:
    import liblo
except ImportError:
    print("SKIP: python3-liblo not installed")
    sys.exit(77)

msdsynth = sys.argv[1]
port_in = 20000 + random.randrange(20000)
port_out = port_in + 1


def fail(text):
    print("FAIL:", text)
    sys.exit(1)


def pad4(n):
    return (n + 4) & ~3  # a string and its NUL, to 4 bytes


def parse_message(data):
    end = data.index(b"\0")
    path = data[:end].decode()
    at = pad4(end)
    tend = data.index(b"\0", at)
    tags = data[at + 1:tend].decode()
    at = pad4(tend)
    args = []
    for t in tags:
        if t == "i":
            args.append(struct.unpack(">i", data[at:at + 4])[0])
            at += 4
        elif t == "f":
            args.append(struct.unpack(">f", data[at:at + 4])[0])
            at += 4
        elif t == "s":
            e = data.index(b"\0", at)
            args.append(data[at:e].decode())
            at = pad4(e)
    return path, args


def parse_bundle(data):
    """(time tag in seconds since 1970, [(path, args)]) of one bundle datagram."""
    if not data.startswith(b"#bundle\0"):
        return None, [parse_message(data)]
    sec, frac = struct.unpack(">II", data[8:16])
    tt = sec - 2208988800 + frac / 2**32
    at, msgs = 16, []
    while at < len(data):
        (n,) = struct.unpack(">i", data[at:at + 4])
        msgs.append(parse_message(data[at + 4:at + 4 + n]))
        at += 4 + n
    return tt, msgs


sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 1 << 22)
sock.bind(("127.0.0.1", port_out))
sock.settimeout(0.2)
bundles = []  # (tick, timetag, y of mass 5)
errors = []
stop = False


def receive():
    while not stop:
        try:
            data = sock.recv(65536)
        except socket.timeout:
            continue
        tt, msgs = parse_bundle(data)
        tick, y5 = None, None
        for path, args in msgs:
            if path == "/msd/tick":
                tick = args[0]
            elif path == "/msd/massesPos" and args[0] == 5:
                y5 = args[2]
            elif path == "/msd/error":
                errors.append(args[0])
        if tick is not None:
            bundles.append((tick, tt, y5))


rx = threading.Thread(target=receive)
rx.start()
play = subprocess.Popen([msdsynth, "play", "additive", "--audio-api", "none", "--osc-in",
                         str(port_in), "--osc-out", "127.0.0.1:%d" % port_out, "--osc-every",
                         "1", "--quiet", "--seconds", "3.5"], stderr=subprocess.PIPE, text=True)
try:
    target = liblo.Address("127.0.0.1", port_in, liblo.UDP)
    for _ in range(200):  # until the stream runs (a loaded machine starts slowly)
        if bundles:
            break
        time.sleep(0.05)
    time.sleep(0.5)
    # 1. a future bundle.
    T = liblo.time() + 0.4
    liblo.send(target, liblo.Bundle(T, liblo.Message("/msd/posY", 5, 50.0)))
    time.sleep(0.8)
    # 2. a late bundle: y of mass 5 to -50 at once.
    sent_late = liblo.time()
    liblo.send(target, liblo.Bundle(sent_late - 1.0, liblo.Message("/msd/posY", 5, -50.0)))
    time.sleep(0.5)
    # 3. overflow: 1,100 messages 30 s ahead (never due in this run).
    far = liblo.time() + 30
    for chunk in range(11):
        b = liblo.Bundle(far)
        for _ in range(100):
            b.add(liblo.Message("/msd/forceX", 3, 0.0))
        liblo.send(target, b)
        time.sleep(0.05)
    _, log = play.communicate(timeout=20)
finally:
    stop = True
    rx.join()
    if play.poll() is None:
        play.kill()
if play.returncode != 0:
    fail("play exited with %d: %s" % (play.returncode, log))

bundles.sort()
ticks = [b[0] for b in bundles]
if len(bundles) < 200 or ticks != list(range(ticks[0], ticks[0] + len(ticks))):
    fail("the stream lost bundles: %d bundles" % len(bundles))
first = next((i for i, b in enumerate(bundles) if b[2] is not None and b[2] > 25), None)
if first is None or first == 0:
    fail("the timed posY never showed")
T -= 2208988800  # liblo.time() counts from 1900, as NTP
for b in bundles[max(0, first - 3):first + 2]:
    print("  tick %d at %.6f y5 %s" % b)
tick, tt, _ = bundles[first]
before = bundles[first - 1][1]
print("timed bundle for %.6f: first tick showing it %d at %.6f, the one before at %.6f"
      % (T, tick, tt, before))
if not (tt >= T - 1e-6 and before < T):
    fail("the bundle did not land on the first tick at or after its time tag")
late = next((b for b in bundles if b[2] is not None and b[2] < -25), None)
if late is None:
    fail("the late bundle never applied")
delay = late[1] - (sent_late - 2208988800)
print("late bundle: applied on tick %d, %.1f ms after it was sent" % (late[0], delay * 1e3))
if delay > 0.25:
    fail("the late bundle waited %.3f s" % delay)
if "timed 257 held 844 overflow" not in log:
    fail("pool counts: %s" % log)
full = [e for e in errors if "this sender holds 256 messages" in e]
if len(full) != 844:
    fail("expected 844 'this sender holds 256 messages' answers, got %d" % len(full))
print("ok: timed bundle on its tick, late bundle at once, 844 of 1,100 refused (256 a sender)")
