#!/usr/bin/env python3
"""Writes presets/bowed/bowed-demo.mid, the bowed preset's MPE demo (docs/mpe.md).

A type-0 Standard MIDI File at 120 bpm (480 pulses a quarter) in the MPE lower zone: an MPE
Configuration Message (RPN 6, 15 members, on channel 1), then notes on member channels 2, 3
and 4, each bowed by its own channel pressure (a swell every 10 ms), the first bent a fifth
up and back (member bend range 48 semitones), the third with a CC 74 sweep.
"""
import struct
import sys

PPQ = 480
SECOND = 2 * PPQ  # 120 bpm: a second is two quarters


def vlq(n):
    out = [n & 0x7F]
    n >>= 7
    while n:
        out.append(0x80 | (n & 0x7F))
        n >>= 7
    return bytes(reversed(out))


def at(seconds):
    return int(round(seconds * SECOND))


def ramp(events, t0, t1, v0, v1, make, step=0.01):
    n = max(1, int(round((t1 - t0) / step)))
    for i in range(n + 1):
        t = t0 + (t1 - t0) * i / n
        events.append((at(t), make(v0 + (v1 - v0) * i / n)))


def pressure(ch):
    return lambda v: bytes([0xD0 | ch, int(round(v))])


def bend(ch):
    def make(semitones):
        value = 8192 + int(round(semitones / 48.0 * 8192))
        value = max(0, min(16383, value))
        return bytes([0xE0 | ch, value & 0x7F, value >> 7])
    return make


def slide(ch):
    return lambda v: bytes([0xB0 | ch, 74, int(round(v))])


def note(events, ch, key, t0, t1, peak):
    events.append((at(t0), bytes([0x90 | ch, key, 90])))
    ramp(events, t0, t0 + 0.4, 0, peak, pressure(ch))
    ramp(events, t1 - 0.3, t1, peak, 0, pressure(ch))
    events.append((at(t1), bytes([0x80 | ch, key, 64])))


def main(path):
    events = [(0, b"\xff\x51\x03" + (500000).to_bytes(3, "big"))]  # 120 bpm
    # MPE Configuration Message: RPN 6 = 15 member channels, on the lower zone's master.
    for cc, v in ((101, 0), (100, 6), (6, 15)):
        events.append((0, bytes([0xB0, cc, v])))
    note(events, 1, 55, 0.2, 3.6, 110)          # G3 on channel 2
    ramp(events, 1.6, 2.1, 0, 7, bend(1))        # up a fifth
    ramp(events, 2.6, 3.1, 7, 0, bend(1))        # and back
    note(events, 2, 62, 1.0, 4.4, 80)            # D4 on channel 3
    note(events, 3, 67, 3.0, 5.4, 100)           # G4 on channel 4, its slide swept
    ramp(events, 3.5, 5.0, 0, 127, slide(3))
    events.sort(key=lambda e: e[0])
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
    main(sys.argv[1] if len(sys.argv) > 1 else "presets/bowed/bowed-demo.mid")
