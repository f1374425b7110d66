#!/usr/bin/python3
"""RMS of a float32 or 16-bit WAV between two times: wav_rms.py FILE.wav FROM_S TO_S"""
import math
import struct
import sys

data = open(sys.argv[1], "rb").read()
t0, t1 = float(sys.argv[2]), float(sys.argv[3])
at, fmt, samples = 12, None, None
while at + 8 <= len(data):
    cid, size = data[at:at + 4], struct.unpack("<I", data[at + 4:at + 8])[0]
    body = data[at + 8:at + 8 + size]
    if cid == b"fmt ":
        fmt = struct.unpack("<HHIIHH", body[:16])
    elif cid == b"data":
        samples = body
    at += 8 + size + (size & 1)
tag, channels, rate, _, _, bits = fmt
if tag == 0xFFFE:  # WAVE_FORMAT_EXTENSIBLE: the sub-format's first two bytes
    tag = struct.unpack("<H", data[data.index(b"fmt ") + 8 + 24:][:2])[0]
width = bits // 8
frame = width * channels
first, last = int(t0 * rate), min(int(t1 * rate), len(samples) // frame)
code = "<%d%s" % ((last - first) * channels, "f" if tag == 3 else "h")
values = struct.unpack(code, samples[first * frame:last * frame])
scale = 1.0 if tag == 3 else 1 / 32768.0
print("%.9f" % math.sqrt(sum((v * scale) ** 2 for v in values) / max(1, len(values))))
