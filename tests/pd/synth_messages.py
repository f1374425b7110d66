#!/usr/bin/env python3
"""[msdsynth~ SCENE]'s msd messages and answers in Pd vanilla against `msdsynth simulate
--answers`: a patch of ours (`pd -nogui -nosound -batch`, under `timeout`; the DSP stays off,
so the model does not step) sends tests/pd/data/messages.toml's model msd's messages (get in
every form, the flat lists, infosL, positions, parameters, renaming, a creation and a
deletion, reset and restore) and prints the answers outlet; simulate runs the same messages
as `at 0 MESSAGE` lines after the scene's script. Pd prints 6 significant digits: numbers
agree within a relative 1e-5 (pd_vs_simulate.py's comparison). `note`, `cc` and `bend` are
sent too, and no error line may be printed.

Usage: synth_messages.py MSDSYNTH PD_DIR WORK_DIR [--break]  (--break: Pd's posX gives 2.25
where the script gives 2.5, and the comparison must then fail)"""
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pd_vs_simulate as pvs  # noqa: E402  (the same MSDSYNTH PD_DIR WORK_DIR arguments)

DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data")
SCENE = os.path.join(DATA, "messages.toml")
MESSAGES = [
    "get massesPos", "get massesPosName", "get massesPosMean", "get massesPosStd",
    "get massesSpeeds 1 m", "get massesForces 0", "get linksLenghts", "get linksLengths",
    "get linksLenghtsMean", "get linksPos 0 chain", "get linksPosName", "massesPosL",
    "massesPosXL", "massesPosYL", "massesForcesL", "infosL",
    "posX 1 2.5", "posY m 0.75", "setK chain 0.375", "setL spring 0.5", "setMassId 2 tip",
    "get massesPosName", "get massesPos tip", "mass extra 1 1 0.5 0.5", "link lx 0 extra 0.125 0",
    "get massesPos extra", "get linksLenghts lx", "infosL", "deleteMass extra", "get massesPos",
    "get linksLenghts", "reset", "get massesPos", "infosL", "restore", "get massesPos",
    "get massesPosName", "infosL",
]
MIDI = ["note 60 100", "cc 74 100", "bend 4096", "note 60 0"]


def patch(msgs):
    box = " \\, ".join(msgs)
    return "\n".join([
        "#N canvas 0 0 400 300 12;",
        "#X obj 10 10 loadbang;",
        "#X obj 10 40 t b b;",
        "#X msg 10 70 " + box + ";",
        "#X obj 10 100 msdsynth~ " + SCENE + ";",
        "#X obj 10 130 print A;",
        "#X msg 200 70 \\; pd quit;",
        "#X connect 0 0 1 0;",
        "#X connect 1 1 2 0;",
        "#X connect 1 0 5 0;",
        "#X connect 2 0 3 0;",
        "#X connect 3 1 4 0;",
    ]) + "\n"


def main():
    base = [l for l in open(os.path.join(DATA, "messages.msd")).read().splitlines()
            if l and not l.startswith("#")]
    spath = os.path.join(pvs.WORK, "messages.msd")
    open(spath, "w").write("\n".join(base + ["at 0 " + m for m in MESSAGES]) + "\n")
    apath = os.path.join(pvs.WORK, "messages.answers.csv")
    r = subprocess.run([pvs.MSDSYNTH, "simulate", spath, "--ticks", "1", "-o", os.devnull,
                        "--answers", apath], capture_output=True, text=True)
    if r.returncode != 0:
        print("simulate failed: " + r.stderr.strip())
        return 1
    sent = [m.replace("posX 1 2.5", "posX 1 2.25") if pvs.BREAK else m for m in MESSAGES]
    ppath = os.path.join(pvs.WORK, "drive_msdsynth.pd")
    open(ppath, "w").write(patch(MIDI + sent))
    rc, out = pvs.run_pd(ppath)
    if rc != 0:
        print("pd exited %d:\n%s" % (rc, out[-2000:]))
        return 1
    errors = [l for l in out.splitlines() if "error" in l.lower() or "couldn't create" in l]
    want, _ = pvs.expected(apath, one_outlet=True)
    got = pvs.pd_lines(out, "A")
    bad = pvs.compare("answers", got, want) + len(errors)
    for e in errors:
        print("Pd printed: " + e)
    kinds = sorted({w[0] for w in want})
    print("%d answers compared (%s), %d error lines, %d differences" %
          (len(got), " ".join(kinds), len(errors), bad))
    return 1 if bad or len(want) < 40 else 0


if __name__ == "__main__":
    sys.exit(main())
