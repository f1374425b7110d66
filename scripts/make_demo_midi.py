#!/usr/bin/env python3
"""Writes presets/scale13/scale13-demo.mid, the evolving scale's demo (fig. 5.7).

A type-0 Standard MIDI File at 120 bpm (480 pulses a quarter): a melody on the 13 degrees
C4..C5 (notes 60..72), with notes close enough that earlier pitches are still displaced
when the next one comes. The same file plays through the plain sine preset for the
comparison of fig. 5.7 (bottom).
"""
import struct
import sys

PPQ = 480
# (start in quarter notes, duration in quarters, note, velocity)
MELODY = [
    (1.0, 0.5, 60, 110), (2.0, 0.5, 64, 100), (3.0, 0.5, 67, 100), (4.0, 1.0, 72, 120),
    (6.0, 0.5, 62, 90), (6.5, 0.5, 65, 90), (7.0, 0.5, 69, 100), (7.5, 0.5, 71, 110),
    (9.0, 0.5, 60, 120), (9.5, 0.5, 61, 80), (10.0, 0.5, 66, 100), (11.0, 2.0, 67, 127),
]

def vlq(n):
    out = [n & 0x7F]
    n >>= 7
    while n:
        out.append(0x80 | (n & 0x7F))
        n >>= 7
    return bytes(reversed(out))

def main(path):
    events = [(0, b"\xff\x51\x03" + (500000).to_bytes(3, "big"))]  # 120 bpm
    for start, dur, note, vel in MELODY:
        events.append((int(start * PPQ), bytes([0x90, note, vel])))
        events.append((int((start + dur) * PPQ), bytes([0x80, note, 0])))
    events.sort(key=lambda e: (e[0], e[1][0] == 0x90))  # note-offs before note-ons
    track = b""
    now = 0
    for t, data in events:
        track += vlq(t - now) + data
        now = t
    track += vlq(PPQ) + b"\xff\x2f\x00"
    with open(path, "wb") as f:
        f.write(b"MThd" + struct.pack(">IHHH", 6, 0, 1, PPQ))
        f.write(b"MTrk" + struct.pack(">I", len(track)) + track)

if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "presets/scale13/scale13-demo.mid")
