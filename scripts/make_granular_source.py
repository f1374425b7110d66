#!/usr/bin/env python3
"""Writes presets/granular/source.wav, the granular instrument's source sound.

Made by this project, no outside material: a 110 Hz harmonic tone whose brightness rises
steadily from start to end (partial k has amplitude k^-(3 - 2t/T)), so a read head's
position in the file sets the timbre while the fundamental stays 110 Hz (fig. 5.6).
Mono, 44.1 kHz, 16-bit: the engine resamples it to its own rate with libsamplerate.
"""
import math
import struct
import sys
import wave

RATE = 44100
SECONDS = 4.0
F0 = 110.0
PARTIALS = 30

def main(path):
    n = int(RATE * SECONDS)
    out = []
    peak = 0.0
    for i in range(n):
        t = i / RATE
        b = t / SECONDS
        s = 0.0
        for k in range(1, PARTIALS + 1):
            if k * F0 >= RATE / 2:
                break
            s += k ** -(3.0 - 2.0 * b) * math.sin(2 * math.pi * k * F0 * t)
        out.append(s)
        peak = max(peak, abs(s))
    scale = 0.8 / peak
    with wave.open(path, "wb") as w:
        w.setnchannels(1)
        w.setsampwidth(2)
        w.setframerate(RATE)
        w.writeframes(b"".join(struct.pack("<h", int(round(x * scale * 32767))) for x in out))

if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "presets/granular/source.wav")
