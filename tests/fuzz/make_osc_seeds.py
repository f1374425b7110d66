#!/usr/bin/env python3
"""Writes the seed corpus of fuzz_osc_packet (tests/fuzz/corpus/osc_packet/) from the examples
of docs/osc.md: each seed is a run of datagrams, each a 2-byte big-endian length and its bytes.
OSC 1.0 encoding: padded strings, a ',' type-tag string, big-endian arguments."""
import os
import struct
import sys


def pad(b):
    return b + b"\0" * (4 - len(b) % 4)


def message(path, tags="", *args):
    out = pad(path.encode()) + pad(("," + tags).encode())
    for t, a in zip(tags, args):
        if t == "i":
            out += struct.pack(">i", a)
        elif t == "h":
            out += struct.pack(">q", a)
        elif t == "f":
            out += struct.pack(">f", a)
        elif t == "d":
            out += struct.pack(">d", a)
        elif t in "sS":
            out += pad(a.encode())
    return out


def bundle(timetag, *elements):
    out = pad(b"#bundle") + struct.pack(">Q", timetag)
    for e in elements:
        out += struct.pack(">i", len(e)) + e
    return out


def run(*datagrams):
    return b"".join(struct.pack(">H", len(d)) + d for d in datagrams)


SEEDS = {
    "docs-examples": run(
        message("/msd/forceX", "if", 25, 0.1),
        message("/msd/setK", "sf", "string", 0.3),
        message("/msd/link", "sssff", "l9", "m3", "m4", 0.2, 0.01),
        message("/msd/deleteMass", "s", "m4"),
        message("/msd/bang"),
        message("/msd/reset"),
        message("/msd/get", "s", "massesPos"),
        message("/msd/get", "s", "linksLengthsL"),
        message("/note", "ii", 60, 100),
        message("/cc", "ii", 74, 100),
        message("/tonic", "i", 62),
        message("/tickrate", "f", 500.0),
        message("/integrator", "si", "rk4", 2),
    ),
    "bundle": run(
        bundle(1, message("/note", "ii", 64, 90), message("/msd/forceX", "if", 3, 0.5)),
        bundle(1, bundle(1, message("/msd/get", "s", "massesSpeeds"))),
    ),
    "types": run(
        message("/msd/posX", "hd", 2, 0.25),
        message("/msd/speedX", "sS", "m", "1"),
        message("/cc", "if", 1, float("nan")),
        message("/nope", "s", "x"),
    ),
    # liblo's argv is 4-byte aligned in the datagram: reading lo_arg's 8-byte members through
    # it was a misaligned access (UBSan), found by fuzz_osc_packet's first run.
    "regress-misaligned-args": run(
        message("/msd/posX", "hd", 2, 0.25),
        message("/msd/forceX", "id", 1, -0.5),
    ),
    # Issue 28 (the second hostile run). H03: a timed bundle's empty string argument was
    # memcpy'd from a null pointer. H24: bundles far ahead held the pool for ever.
    "regress-timed-empty-text": run(
        bundle(0x0000000000100000, message("/msd/mass", "ssff", "", "mobile", 1.0, 0.0)),
        bundle(0x0000000100000010, message("/msd/forceX", "if", 1, 0.5)),
        bundle(0xFFFFFFFF00000000, message("/msd/bang")),
        message("/msd/reset"),
    ),
    # H02: a get range to 2^31 - 1 overflowed and never ended on the audio thread.
    "regress-get-range": run(
        message("/msd/get", "sii", "massesPos", 0, 2147483647),
        message("/msd/get", "sii", "linksLengths", 0, 2147483646),
        message("/msd/get", "sii", "massesSpeeds", 2147483647, 2147483647),
    ),
    # H01: nested undelete, 1,000 levels in one datagram (the stack overflowed).
    "regress-nested-undelete": run(
        message("/msd/undelete", "is" * 1000 + "sff",
                *sum(([5, "undelete"] for _ in range(1000)), []), "a", 1.0, 0.0),
    ),
    "regress-unaffordable-clock": run(
        message("/tickrate", "f", 192000.0),
        message("/integrator", "si", "rk4", 64),
    ),
}

if __name__ == "__main__":
    folder = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
        os.path.dirname(__file__), "corpus", "osc_packet")
    os.makedirs(folder, exist_ok=True)
    for name, data in SEEDS.items():
        with open(os.path.join(folder, name + ".bin"), "wb") as f:
            f.write(data)
