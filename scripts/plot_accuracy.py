#!/usr/bin/env python3
"""Error against cost from `msdsynth accuracy`'s CSV, as a PNG, with the standard library only.

usage: plot_accuracy.py TABLE.csv OUT.png [SUMMARY.md]
x: ns per element-update (log); y: the largest |cents| error over the 2-D chain's modes
(highest ω = 1 rad/tick, log). One point per integrator x precision x substeps; colour is the
integrator, a filled square double, a hollow one float; the label is the substep count.
"""
import csv, math, struct, sys, zlib

FONT = {  # 5x7, rows top to bottom, 5 bits each
    '0': "0E 11 13 15 19 11 0E", '1': "04 0C 04 04 04 04 0E", '2': "0E 11 01 02 04 08 1F",
    '3': "1F 02 04 02 01 11 0E", '4': "02 06 0A 12 1F 02 02", '5': "1F 10 1E 01 01 11 0E",
    '6': "06 08 10 1E 11 11 0E", '7': "1F 01 02 04 08 08 08", '8': "0E 11 11 0E 11 11 0E",
    '9': "0E 11 11 0F 01 02 0C", 'A': "0E 11 11 1F 11 11 11", 'B': "1E 11 11 1E 11 11 1E",
    'C': "0E 11 10 10 10 11 0E", 'D': "1C 12 11 11 11 12 1C", 'E': "1F 10 10 1E 10 10 1F",
    'F': "1F 10 10 1E 10 10 10", 'G': "0E 11 10 17 11 11 0F", 'H': "11 11 11 1F 11 11 11",
    'I': "0E 04 04 04 04 04 0E", 'J': "07 02 02 02 02 12 0C", 'K': "11 12 14 18 14 12 11",
    'L': "10 10 10 10 10 10 1F", 'M': "11 1B 15 15 11 11 11", 'N': "11 11 19 15 13 11 11",
    'O': "0E 11 11 11 11 11 0E", 'P': "1E 11 11 1E 10 10 10", 'Q': "0E 11 11 11 15 12 0D",
    'R': "1E 11 11 1E 14 12 11", 'S': "0F 10 10 0E 01 01 1E", 'T': "1F 04 04 04 04 04 04",
    'U': "11 11 11 11 11 11 0E", 'V': "11 11 11 11 11 0A 04", 'W': "11 11 11 15 15 15 0A",
    'X': "11 11 0A 04 0A 11 11", 'Y': "11 11 11 0A 04 04 04", 'Z': "1F 01 02 04 08 10 1F",
    ' ': "00 00 00 00 00 00 00", '.': "00 00 00 00 00 0C 0C", '-': "00 00 00 1F 00 00 00",
    '(': "02 04 08 08 08 04 02", ')': "08 04 02 02 02 04 08", '/': "01 01 02 04 08 10 10",
    '|': "04 04 04 04 04 04 04", ':': "00 0C 0C 00 0C 0C 00", '=': "00 00 1F 00 1F 00 00",
    '^': "04 0A 11 00 00 00 00", '+': "00 04 04 1F 04 04 00", ',': "00 00 00 00 0C 04 08",
}
COLOURS = {"msd": (200, 30, 30), "centred": (230, 140, 0), "symplectic-euler": (40, 150, 40),
           "verlet": (30, 90, 210), "rk4": (140, 40, 170)}
W, H, L, R, T, B = 900, 620, 90, 200, 40, 70


class Canvas:
    def __init__(self, w, h):
        self.w, self.h = w, h
        self.px = bytearray(b"\xff" * (w * h * 3))

    def set(self, x, y, c):
        if 0 <= x < self.w and 0 <= y < self.h:
            i = (y * self.w + x) * 3
            self.px[i:i + 3] = bytes(c)

    def rect(self, x0, y0, x1, y1, c, fill=True):
        for y in range(y0, y1 + 1):
            for x in range(x0, x1 + 1):
                if fill or x in (x0, x1) or y in (y0, y1):
                    self.set(x, y, c)

    def text(self, x, y, s, c=(0, 0, 0), scale=2):
        for ch in s.upper():
            rows = FONT.get(ch, FONT[' ']).split()
            for j, row in enumerate(rows):
                bits = int(row, 16)
                for i in range(5):
                    if bits & (1 << (4 - i)):
                        self.rect(x + i * scale, y + j * scale, x + i * scale + scale - 1,
                                  y + j * scale + scale - 1, c)
            x += 6 * scale

    def png(self, path):
        raw = b"".join(b"\x00" + bytes(self.px[y * self.w * 3:(y + 1) * self.w * 3])
                       for y in range(self.h))
        def chunk(kind, data):
            return (struct.pack(">I", len(data)) + kind + data +
                    struct.pack(">I", zlib.crc32(kind + data) & 0xffffffff))
        with open(path, "wb") as f:
            f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", self.w, self.h,
                    8, 2, 0, 0, 0)) + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def main(table, out):
    points = {}
    with open(table) as f:
        for row in csv.DictReader(f):
            key = (row["integrator"], row["precision"], int(row["substeps"]))
            try:
                points[key] = (float(row["ns_per_element"]), float(row["modal_max_cents"]))
            except ValueError:
                pass  # unstable
    xs = [math.log10(p[0]) for p in points.values()]
    ys = [math.log10(max(p[1], 1e-6)) for p in points.values()]
    x0, x1 = math.floor(min(xs)), math.ceil(max(xs))
    y0, y1 = math.floor(min(ys)), math.ceil(max(ys))
    c = Canvas(W, H)
    px = lambda lx: int(L + (lx - x0) / (x1 - x0) * (W - L - R))
    py = lambda ly: int(H - B - (ly - y0) / (y1 - y0) * (H - T - B))
    grey = (215, 215, 215)
    for d in range(x0, x1 + 1):
        c.rect(px(d), T, px(d), H - B, grey)
        c.text(px(d) - 18, H - B + 8, "1E%d" % d)
    for d in range(y0, y1 + 1):
        c.rect(L, py(d), W - R, py(d), grey)
        c.text(L - 60, py(d) - 7, "1E%d" % d)
    c.rect(L, T, W - R, H - B, (0, 0, 0), fill=False)
    c.text(L + 120, H - 30, "COST: NS PER ELEMENT-UPDATE (MASS OR LINK, PER TICK)")
    c.text(L, 12, "LARGEST MODAL ERROR, CENTS (2-D CHAIN, TOP MODE 1 RAD/TICK)")
    for (name, prec, s), (ns, cents) in sorted(points.items()):
        x, y = px(math.log10(ns)), py(math.log10(max(cents, 1e-6)))
        col = COLOURS.get(name, (0, 0, 0))
        c.rect(x - 4, y - 4, x + 4, y + 4, col, fill=(prec == "double"))
        if prec == "double":
            c.text(x + 7, y - 3, "X%d" % s, col, scale=1)
    ly = T + 10
    for name, col in COLOURS.items():
        c.rect(W - R + 15, ly, W - R + 25, ly + 10, col)
        c.text(W - R + 32, ly, name, col, scale=1)
        ly += 22
    c.rect(W - R + 15, ly + 10, W - R + 25, ly + 20, (0, 0, 0))
    c.text(W - R + 32, ly + 10, "DOUBLE", scale=1)
    c.rect(W - R + 15, ly + 32, W - R + 25, ly + 42, (0, 0, 0), fill=False)
    c.text(W - R + 32, ly + 32, "FLOAT", scale=1)
    c.text(W - R + 15, ly + 60, "XN: N SUBSTEPS", scale=1)
    c.png(out)


def summary(table, out):
    """The per-configuration summary table of docs/accuracy.md, as Markdown."""
    cfg = {}
    for r in csv.DictReader(open(table)):
        cfg.setdefault((r["integrator"], r["precision"], r["substeps"]), []).append(r)
    def f(v):
        try:
            return "%.3g" % float(v)
        except ValueError:
            return v
    lines = ["| integrator | precision | S | ns/element | modal max ¢ | ¢ K/M=0.01 | ¢ K/M=0.1 |"
             " ¢ K/M=1 | decay % K/M=0.1 | decay % K/M=1 | drift K/M=0.1 | drift K/M=1 |"
             " unstable (K/M, ζ) |", "|" + "---|" * 13]
    for (name, prec, s), rs in cfg.items():
        g = lambda km, z, col: next((r[col] for r in rs if float(r["k_over_m"]) == km and
                                     float(r["zeta"]) == z), "")
        bad = " ".join("%s, %s" % (r["k_over_m"], r["zeta"]) for r in rs if r["status"] != "ok")
        lines.append("| " + " | ".join([name, prec, s, f(rs[0]["ns_per_element"]),
                     f(rs[0]["modal_max_cents"]), f(g(0.01, 0.01, "cents_error")),
                     f(g(0.1, 0.01, "cents_error")), f(g(1, 0.01, "cents_error")),
                     f(g(0.1, 0.1, "decay_error_pct")), f(g(1, 0.1, "decay_error_pct")),
                     f(g(0.1, 0, "energy_drift")), f(g(1, 0, "energy_drift")), bad or "—"]) + " |")
    open(out, "w").write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
    if len(sys.argv) > 3:
        summary(sys.argv[1], sys.argv[3])
