#!/usr/bin/env python3
"""[msdsynth~ PRESET] in Pd vanilla against `msdsynth render --float`: for every preset, a
patch of ours sends `note 60 100`, `cc 74 100` and `bend 4096` for the first sample and writes the object's
outlets with [writesf~] as 32-bit float; render plays the same note from a MIDI file. The
samples must be equal, bit for bit, over the half second both hold. Besides the presets,
tests/pd/data/string_cc_bend.toml maps CC 74 and the bend, and render of it with and without
them must differ, so that the equality shows Pd's `cc` and `bend` reached the scene.

Pd runs in real time with no audio device (`pd -nogui -nosound -nomidi`, not -batch, under
`timeout`): [writesf~] writes from a thread of its own, which in batch mode (DSP as fast as the
CPU goes) fell behind, lost the race to open its file ("Bad file descriptor") or was cut
short at quit; one run took 606 s. In real time the thread has a block's time for each block.
The patch opens the file at load, and 300 ms later turns the DSP on, sends the note and
starts the recording in one logical time; it stops the recording after SECONDS, and quits
one second later.

Usage: synth_vs_render.py MSDSYNTH PD_DIR WORK_DIR [--break] [PRESET...]  (--break: Pd plays
note 60 at velocity 50, and every preset must then differ)"""
import os
import struct
import subprocess
import sys

MSDSYNTH, PD_DIR, WORK = sys.argv[1], os.path.abspath(sys.argv[2]), os.path.abspath(sys.argv[3])
BREAK = "--break" in sys.argv
CC_BEND = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data", "string_cc_bend.toml")
PRESETS = [a for a in sys.argv[4:] if a != "--break"] or [
    "additive", "bell", "delaunay", "flock", "granular", "keys", "membrane", "scale13", "sine",
    "string", CC_BEND]
BEND = 4096  # Pd's bend -8192..8191; MIDI's 14 bits are BEND + 8192
RATE, SECONDS = 48000, 0.5
os.makedirs(WORK, exist_ok=True)


def midi_file(path, controls=True):
    # Format 0, 480 ticks a quarter, 120 bpm: note 60 on, CC 74 = 100 and the bend at 0 (the
    # order Pd sends them in), note off after 2 s (past the end).
    bend = BEND + 8192
    ev = bytes([0x00, 0x90, 60, 100])
    if controls:
        ev += bytes([0x00, 0xB0, 74, 100]) + bytes([0x00, 0xE0, bend & 0x7F, bend >> 7])
    ev += bytes([0x8F, 0x00, 0x80, 60, 0]) + bytes([0x00, 0xFF, 0x2F, 0x00])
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
    """Opens OUT at load; 300 ms later: DSP on, the note, start; SECONDS later: stop, DSP off;
    one second later: quit."""
    lines = [
        "#N canvas 0 0 400 300 12;",
        "#X obj 10 10 loadbang;",                                       # 0
        "#X msg 200 40 open -bytes 4 %s;" % out,                       # 1
        "#X obj 10 40 delay 300;",                                      # 2
        "#X obj 10 70 t b b b b;",                                      # 3
        "#X msg 10 100 \\; pd dsp 1;",                                # 4
        "#X msg 100 100 note 60 %d \\, cc 74 100 \\, bend %d;" % (50 if BREAK else 100, BEND),  # 5
        "#X msg 200 100 start;",                                        # 6
        "#X obj 10 130 msdsynth~ %s;" % preset,                         # 7
        "#X obj 10 170 writesf~ %d;" % channels,                        # 8
        "#X obj 10 200 delay %g;" % (SECONDS * 1000),                   # 9
        "#X obj 10 230 t b b b;",                                       # 10
        "#X msg 10 260 stop;",                                          # 11
        "#X msg 100 260 \\; pd dsp 0;",                               # 12
        "#X obj 200 260 delay 1000;",                                   # 13
        "#X msg 200 290 \\; pd quit;",                                # 14
        "#X connect 0 0 1 0;",
        "#X connect 0 0 2 0;",
        "#X connect 1 0 8 0;",
        "#X connect 2 0 3 0;",
        "#X connect 3 3 4 0;",
        "#X connect 3 2 5 0;",
        "#X connect 3 1 6 0;",
        "#X connect 3 0 9 0;",
        "#X connect 5 0 7 0;",
        "#X connect 6 0 8 0;",
        "#X connect 9 0 10 0;",
        "#X connect 10 2 11 0;",
        "#X connect 10 1 12 0;",
        "#X connect 10 0 13 0;",
        "#X connect 11 0 8 0;",
        "#X connect 13 0 14 0;",
    ]
    for c in range(channels):
        lines.append("#X connect 7 %d 8 %d;" % (c, c))
    return "\n".join(lines) + "\n"


def run_pd(ppath):
    """Pd in real time with no audio device; the patch quits itself. Returns Pd's output."""
    r = subprocess.run(["timeout", "30", "pd", "-nogui", "-nosound", "-nomidi", "-noprefs",
                        "-stderr", "-r", str(RATE), "-path", PD_DIR, "-open", ppath],
                       cwd=WORK, capture_output=True, text=True)
    return r.stdout + r.stderr


def render(scene, mid, wav):
    """render SCENE --midi MID --float; returns (channels, samples) or None (printed)."""
    r = subprocess.run([MSDSYNTH, "render", scene, "--midi", mid, "--seconds", str(SECONDS + 0.1),
                        "--rate", str(RATE), "--float", "-o", wav], capture_output=True, text=True)
    if r.returncode != 0:
        print("%s: render failed: %s" % (scene, r.stderr.strip()))
        return None
    return read_float_wav(wav)


def main():
    mid = os.path.join(WORK, "note60.mid")
    midi_file(mid)
    plain = os.path.join(WORK, "note60-only.mid")
    midi_file(plain, controls=False)
    failures = 0
    for preset in PRESETS:
        tag = os.path.basename(preset).replace(".toml", "")
        rwav = os.path.join(WORK, tag + ".render.wav")
        want = render(preset, mid, rwav)
        if want is None:
            failures += 1
            continue
        channels, want = want
        if preset == CC_BEND:  # the controls must change the sound, or Pd's are not tested
            alone = render(preset, plain, os.path.join(WORK, tag + ".plain.wav"))
            if alone is None or alone[1] == want:
                print("%s: render without the CC and the bend gives the same samples" % tag)
                failures += 1
                continue
        pwav = os.path.join(WORK, tag + ".pd.wav")
        if os.path.exists(pwav):
            os.remove(pwav)
        ppath = os.path.join(WORK, "play_" + tag + ".pd")
        open(ppath, "w").write(patch(preset, channels, pwav))
        out = run_pd(ppath)
        if not os.path.exists(pwav):
            print("%s: pd wrote no file: %s" % (tag, out[-1500:]))
            failures += 1
            continue
        pch, got = read_float_wav(pwav)
        frames = min(len(got) // pch, len(want) // channels)
        if pch != channels or frames < RATE * SECONDS:
            print("%s: pd wrote %d channels, %d frames; render %d channels" %
                  (tag, pch, len(got) // pch, channels))
            failures += 1
            continue
        n = frames * channels
        diff = [i for i in range(n) if struct.pack("<f", got[i]) != struct.pack("<f", want[i])]
        peak = max(abs(v) for v in want[:n])
        if diff:
            i = diff[0]
            print("%s: %d of %d samples differ; first at frame %d: pd %r, render %r" %
                  (tag, len(diff), n, i // channels, got[i], want[i]))
            failures += 1
        elif peak == 0:
            print("%s: render is silent: nothing compared" % tag)
            failures += 1
        else:
            print("%s: %d frames x %d channels equal bit for bit (peak %.3g)" %
                  (tag, frames, channels, peak))
    print("%d preset(s) differ" % failures)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
