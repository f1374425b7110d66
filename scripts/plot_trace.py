#!/usr/bin/env python3
"""Plots columns of a `msdsynth render --trace` CSV against time as a PNG (fig. 5.4, bottom).

    plot_trace.py TRACE.csv OUT.png [--columns v1,v2] [--labels "x speed,y speed"]
                  [--title TEXT] [--mark SECONDS]

Python 3 standard library only: the PNG is written with zlib. A tiny 5x7 font labels the
axes; the curves are drawn in the order given, each in its own colour, with a legend.
"""
import argparse
import csv
import math
import struct
import zlib

W, H = 640, 300
LEFT, RIGHT, TOP, BOTTOM = 64, 16, 26, 40
COLOURS = [(31, 119, 180), (255, 127, 14), (44, 160, 44), (214, 39, 40)]

# 5x7 glyphs, one string of 7 rows of 5 bits each.
FONT = {
    "0": "01110 10001 10011 10101 11001 10001 01110", "1": "00100 01100 00100 00100 00100 00100 01110",
    "2": "01110 10001 00001 00010 00100 01000 11111", "3": "11110 00001 00001 01110 00001 00001 11110",
    "4": "00010 00110 01010 10010 11111 00010 00010", "5": "11111 10000 11110 00001 00001 10001 01110",
    "6": "00110 01000 10000 11110 10001 10001 01110", "7": "11111 00001 00010 00100 01000 01000 01000",
    "8": "01110 10001 10001 01110 10001 10001 01110", "9": "01110 10001 10001 01111 00001 00010 01100",
    ".": "00000 00000 00000 00000 00000 00110 00110", "-": "00000 00000 00000 11111 00000 00000 00000",
    "(": "00010 00100 01000 01000 01000 00100 00010", ")": "01000 00100 00010 00010 00010 00100 01000",
    "/": "00001 00010 00010 00100 01000 01000 10000", ",": "00000 00000 00000 00000 00110 00100 01000",
    "=": "00000 00000 11111 00000 11111 00000 00000", " ": "00000 00000 00000 00000 00000 00000 00000",
    "a": "00000 00000 01110 00001 01111 10001 01111", "c": "00000 00000 01110 10000 10000 10001 01110",
    "d": "00001 00001 01101 10011 10001 10001 01111", "e": "00000 00000 01110 10001 11111 10000 01110",
    "f": "00110 01001 01000 11100 01000 01000 01000", "g": "00000 01111 10001 10001 01111 00001 01110",
    "h": "10000 10000 10110 11001 10001 10001 10001", "i": "00100 00000 01100 00100 00100 00100 01110",
    "k": "10000 10000 10010 10100 11000 10100 10010", "l": "01100 00100 00100 00100 00100 00100 01110",
    "m": "00000 00000 11010 10101 10101 10001 10001", "n": "00000 00000 10110 11001 10001 10001 10001",
    "o": "00000 00000 01110 10001 10001 10001 01110", "p": "00000 00000 11110 10001 11110 10000 10000",
    "r": "00000 00000 10110 11001 10000 10000 10000", "s": "00000 00000 01110 10000 01110 00001 11110",
    "t": "01000 01000 11100 01000 01000 01001 00110", "u": "00000 00000 10001 10001 10001 10011 01101",
    "v": "00000 00000 10001 10001 10001 01010 00100", "w": "00000 00000 10001 10001 10101 10101 01010",
    "x": "00000 00000 10001 01010 00100 01010 10001", "y": "00000 10001 10001 01111 00001 10001 01110",
    "z": "00000 00000 11111 00010 00100 01000 11111", "b": "10000 10000 10110 11001 10001 10001 11110",
}


class Canvas:
    def __init__(self, w, h):
        self.w, self.h = w, h
        self.px = bytearray(b"\xff" * (w * h * 3))

    def set(self, x, y, c):
        if 0 <= x < self.w and 0 <= y < self.h:
            i = (y * self.w + x) * 3
            self.px[i:i + 3] = bytes(c)

    def line(self, x0, y0, x1, y1, c, width=1):
        n = max(abs(x1 - x0), abs(y1 - y0), 1)
        for k in range(int(n) + 1):
            x = round(x0 + (x1 - x0) * k / n)
            y = round(y0 + (y1 - y0) * k / n)
            for dx in range(width):
                for dy in range(width):
                    self.set(x + dx, y + dy, c)

    def text(self, x, y, s, c=(0, 0, 0)):
        for ch in s:
            rows = FONT.get(ch, FONT[" "]).split()
            for r, bits in enumerate(rows):
                for b, bit in enumerate(bits):
                    if bit == "1":
                        self.set(x + b, y + r, c)
            x += 6

    def save(self, path):
        raw = b"".join(b"\x00" + bytes(self.px[y * self.w * 3:(y + 1) * self.w * 3])
                       for y in range(self.h))

        def chunk(kind, data):
            return (struct.pack(">I", len(data)) + kind + data +
                    struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

        png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", self.w, self.h, 8, 2, 0, 0, 0)) +
               chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))
        with open(path, "wb") as f:
            f.write(png)


def nice_step(span, target):
    raw = span / max(target, 1)
    mag = 10 ** math.floor(math.log10(raw))
    for m in (1, 2, 5, 10):
        if m * mag >= raw:
            return m * mag
    return 10 * mag


def fmt(v, step):
    decimals = max(0, -int(math.floor(math.log10(step))))
    return "%.*f" % (decimals, v)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("trace")
    ap.add_argument("out")
    ap.add_argument("--columns", default="v1,v2")
    ap.add_argument("--labels", default="")
    ap.add_argument("--title", default="")
    ap.add_argument("--ylabel", default="speed (units/tick)")
    ap.add_argument("--mark", type=float, action="append", default=[],
                    help="draw a dashed vertical line at this time")
    a = ap.parse_args()
    cols = a.columns.split(",")
    labels = a.labels.split(",") if a.labels else cols
    t, series = [], [[] for _ in cols]
    with open(a.trace, newline="") as f:
        for row in csv.DictReader(f):
            t.append(float(row["seconds"]))
            for s, c in zip(series, cols):
                s.append(float(row[c]))
    t0, t1 = t[0], t[-1]
    lo = min(min(s) for s in series)
    hi = max(max(s) for s in series)
    pad = 0.05 * (hi - lo or 1.0)
    lo, hi = lo - pad, hi + pad
    cv = Canvas(W, H)
    pw, ph = W - LEFT - RIGHT, H - TOP - BOTTOM
    X = lambda v: LEFT + (v - t0) / (t1 - t0) * pw
    Y = lambda v: TOP + (hi - v) / (hi - lo) * ph
    grey, black = (220, 220, 220), (0, 0, 0)
    ys = nice_step(hi - lo, 6)
    v = math.ceil(lo / ys) * ys
    while v <= hi:
        cv.line(LEFT, Y(v), LEFT + pw, Y(v), grey)
        s = fmt(v, ys)
        cv.text(LEFT - 6 - 6 * len(s), round(Y(v)) - 3, s)
        v += ys
    xs = nice_step(t1 - t0, 8)
    v = math.ceil(t0 / xs) * xs
    while v <= t1 + 1e-9:
        cv.line(X(v), TOP, X(v), TOP + ph, grey)
        s = fmt(v, xs)
        cv.text(round(X(v)) - 3 * len(s), TOP + ph + 6, s)
        v += xs
    if lo < 0 < hi:
        cv.line(LEFT, Y(0), LEFT + pw, Y(0), (150, 150, 150))
    for m in a.mark:
        for y in range(TOP, TOP + ph, 6):
            cv.line(X(m), y, X(m), y + 3, (120, 120, 120))
    cv.line(LEFT, TOP, LEFT, TOP + ph, black)
    cv.line(LEFT, TOP + ph, LEFT + pw, TOP + ph, black)
    for i, s in enumerate(series):
        c = COLOURS[i % len(COLOURS)]
        for k in range(1, len(t)):
            cv.line(X(t[k - 1]), Y(s[k - 1]), X(t[k]), Y(s[k]), c, 2)
        lx = LEFT + pw - 130
        ly = TOP + 6 + 12 * i
        cv.line(lx, ly + 3, lx + 16, ly + 3, c, 2)
        cv.text(lx + 22, ly, labels[i])
    cv.text(LEFT + pw // 2 - 24, H - 14, "time (s)")
    cv.text(4, 8, a.ylabel)
    if a.title:
        cv.text(LEFT + pw // 2 - 3 * len(a.title), 8, a.title)
    cv.save(a.out)


if __name__ == "__main__":
    main()
