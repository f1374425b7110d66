#!/usr/bin/env python3
"""[msdsynth~ PRESET] in Pd vanilla against `msdsynth render --float`: for every preset, a
batch patch of ours (`pd -nogui -nosound -batch -r 48000`, under `timeout`, ended once the file is whole) plays note 60 at
velocity 100 from the first sample and writes the object's outlets with [writesf~] as 32-bit
float; render plays the same note from a MIDI file. The samples must be equal, bit for bit,
over the second both hold (Pd stops [writesf~] on a block edge).

Usage: synth_vs_render.py MSDSYNTH PD_DIR WORK_DIR [--break] [PRESET...]  (--break: Pd plays
note 60 at velocity 50, and every preset must then differ)"""
import os
import struct
import subprocess
import sys
import time

MSDSYNTH, PD_DIR, WORK = sys.argv[1], os.path.abspath(sys.argv[2]), os.path.abspath(sys.argv[3])
BREAK = "--break" in sys.argv
PRESETS = [a for a in sys.argv[4:] if a != "--break"] or ["additive", "bell", "delaunay", "flock", "granular", "keys",
                           "membrane", "scale13", "sine", "string"]
RATE, SECONDS = 48000, 0.5
os.makedirs(WORK, exist_ok=True)


def midi_file(path):
    # Format 0, 480 ticks a quarter, 120 bpm: note 60 on at 0, off after 2 s (past the end).
    ev = bytes([0x00, 0x90, 60, 100]) + bytes([0x8F, 0x00, 0x80, 60, 0]) + \
        bytes([0x00, 0xFF, 0x2F, 0x00])
    with open(path, "wb") as f:
        f.write(b"MThd" + struct.pack(">IHHH", 6, 0, 1, 480))
        f.write(b"MTrk" + struct.pack(">I", len(ev)) + ev)


def read_float_wav(path):
    data = open(path, "rb").read()
    assert data[:4] == b"RIFF" and data[8:12] == b"WAVE", path
    pos, channels, fmt, bits, samples = 12, 0, 0, 0, None
    while pos + 8 <= len(data):
        cid, size = data[pos:pos + 4], struct.unpack("<I", data[pos + 4:pos + 8])[0]
        body = data[pos + 8:pos + 8 + size]
        if cid == b"fmt ":
            fmt, channels = struct.unpack("<HH", body[:4])
            bits = struct.unpack("<H", body[14:16])[0]
            if fmt == 0xFFFE:  # WAVE_FORMAT_EXTENSIBLE: the sub-format's first two bytes
                fmt = struct.unpack("<H", body[24:26])[0]
        elif cid == b"data":
            samples = body
        pos += 8 + size + (size & 1)
    assert fmt == 3 and bits == 32, "%s: not 32-bit float (format %d, %d bits)" % (path, fmt, bits)
    n = len(samples) // 4
    return channels, struct.unpack("<%df" % n, samples[:4 * n])


def patch(preset, channels, out):
    """Plays from load; after SECONDS it stops [writesf~], then the DSP."""
    lines = [
        "#N canvas 0 0 400 300 12;",
        "#X obj 10 10 loadbang;",                                       # 0
        "#X obj 10 40 t b b b;",                                        # 1
        "#X msg 10 70 \\; pd dsp 1;",                                   # 2
        "#X msg 100 70 note 60 %d;" % (50 if BREAK else 100),           # 3
        "#X msg 200 70 open -bytes 4 %s \\, start;" % out,             # 4
        "#X obj 10 110 msdsynth~ %s;" % preset,                         # 5
        "#X obj 10 150 writesf~ %d;" % channels,                        # 6
        "#X obj 10 190 delay %g;" % (SECONDS * 1000),                   # 7
        "#X obj 10 220 t b b;",                                         # 8
        "#X msg 10 250 stop;",                                          # 9
        "#X msg 100 250 \\; pd dsp 0;",                                 # 10
        "#X connect 0 0 1 0;",
        "#X connect 1 2 2 0;",
        "#X connect 1 1 3 0;",
        "#X connect 1 0 4 0;",
        "#X connect 1 0 7 0;",
        "#X connect 3 0 5 0;",
        "#X connect 4 0 6 0;",
        "#X connect 7 0 8 0;",
        "#X connect 8 1 9 0;",
        "#X connect 9 0 6 0;",
        "#X connect 8 0 10 0;",
    ]
    for c in range(channels):
        lines.append("#X connect 5 %d 6 %d;" % (c, c))
    return "\n".join(lines) + "\n"


def run_pd(ppath, pwav, channels):
    """[writesf~] writes from a thread of its own, which Pd's quit does not wait for: the
    patch stops the recording and the DSP, and this ends Pd (the process it started) once
    the file holds the second and has stopped growing. Returns Pd's output."""
    want = 44 + 4 * channels * int(RATE * SECONDS * 0.95)
    p = subprocess.Popen(["timeout", "50", "pd", "-nogui", "-nosound", "-nomidi", "-batch", "-nrt", "-noprefs",
                          "-stderr", "-r", str(RATE), "-path", PD_DIR, "-open", ppath],
                         cwd=WORK, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    last, deadline = -1, time.monotonic() + 40
    while time.monotonic() < deadline and p.poll() is None:
        time.sleep(0.2)
        size = os.path.getsize(pwav) if os.path.exists(pwav) else -1
        if size >= want and size == last:
            break
        last = size
    p.terminate()
    try:
        out, _ = p.communicate(timeout=10)
    except subprocess.TimeoutExpired:
        p.kill()
        out, _ = p.communicate()
    return out


def main():
    mid = os.path.join(WORK, "note60.mid")
    midi_file(mid)
    failures = 0
    for preset in PRESETS:
        rwav = os.path.join(WORK, preset + ".render.wav")
        r = subprocess.run([MSDSYNTH, "render", preset, "--midi", mid, "--seconds", str(SECONDS + 0.1),
                            "--rate", str(RATE), "--float", "-o", rwav],
                           capture_output=True, text=True)
        if r.returncode != 0:
            print("%s: render failed: %s" % (preset, r.stderr.strip()))
            failures += 1
            continue
        channels, want = read_float_wav(rwav)
        pwav = os.path.join(WORK, preset + ".pd.wav")
        if os.path.exists(pwav):
            os.remove(pwav)
        ppath = os.path.join(WORK, "play_" + preset + ".pd")
        open(ppath, "w").write(patch(preset, channels, pwav))
        # Pd's [writesf~] opens its file from its own thread, and `open, start` at load can
        # lose that race ("soundfiler write wave: Bad file descriptor"): run it again, up to
        # four times, when the file did not fill.
        for _ in range(4):
            if os.path.exists(pwav):
                os.remove(pwav)
            out = run_pd(ppath, pwav, channels)
            if os.path.exists(pwav) and \
                    os.path.getsize(pwav) >= 44 + 4 * channels * int(RATE * SECONDS * 0.95):
                break
        if not os.path.exists(pwav):
            print("%s: pd wrote no file: %s" % (preset, out[-1500:]))
            failures += 1
            continue
        pch, got = read_float_wav(pwav)
        frames = min(len(got) // pch, len(want) // channels)
        if pch != channels or frames < RATE * SECONDS * 0.95:
            print("%s: pd wrote %d channels, %d frames; render %d channels" %
                  (preset, pch, len(got) // pch, channels))
            failures += 1
            continue
        n = frames * channels
        diff = [i for i in range(n) if struct.pack("<f", got[i]) != struct.pack("<f", want[i])]
        peak = max(abs(v) for v in want[:n])
        if diff:
            i = diff[0]
            print("%s: %d of %d samples differ; first at frame %d: pd %r, render %r" %
                  (preset, len(diff), n, i // channels, got[i], want[i]))
            failures += 1
        elif peak == 0:
            print("%s: render is silent: nothing compared" % preset)
            failures += 1
        else:
            print("%s: %d frames x %d channels equal bit for bit (peak %.3g)" %
                  (preset, frames, channels, peak))
    print("%d preset(s) differ" % failures)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
