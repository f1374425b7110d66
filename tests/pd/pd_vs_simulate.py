#!/usr/bin/env python3
"""Pd vanilla against `msdsynth simulate --answers`: each of our objects ([msd], [msd2D],
[msd3D], [msdND N]) driven through every msd 0.09 message by a patch of ours, in
`pd -nogui -nosound -batch` under `timeout`; the answers it prints (left outlet) and infosL's
echoes (right outlet) must equal simulate's answers to the same messages as an msd script.

Values are dyadic (exact in a Pd float), so Pd's model and simulate's are the same doubles;
Pd prints floats to 6 significant digits, so numbers agree within a relative 1e-5 (abs 1e-9).

Usage: pd_vs_simulate.py MSDSYNTH PD_DIR WORK_DIR [--break]  (--break: the script's setK of
link `spring` is changed, and the comparison must then fail)"""
import csv
import os
import re
import subprocess
import sys

MSDSYNTH, PD_DIR, WORK = sys.argv[1], os.path.abspath(sys.argv[2]), os.path.abspath(sys.argv[3])
BREAK = "--break" in sys.argv
os.makedirs(WORK, exist_ok=True)


def vec(d, first, rest=0):
    return " ".join([str(first)] + [str(rest)] * (d - 1))


def messages(d):
    """Every message msd 0.09 registers, for a model of d dimensions; "bang" steps."""
    axes = "XYZ"[: min(d, 3)]
    m = [
        "mass fix 0 1 " + vec(d, 0),
        "mass mob 1 1 " + vec(d, 1),
        "mass mob 1 1 " + vec(d, 2),
        "mass m3 1 2 " + vec(d, 0.5, 0.25),
        "link spring 0 1 0.125 0.0625",
        "link l2 1 2 0.25 0.03125 1 0 16",
        "iLink chain mob mob 0.0625 0",
        "tLink tl 0 3 0.125 0.0625 " + vec(d, 1),
        "nLink nl 1 3 0.125 0.0625 " + vec(d, 0, 1) if d > 1 else "nLink nl 1 3 0.125 0.0625 1",
        "tabLink tab 2 3 1 0.0625 table.txt",
        "bang",
    ]
    m += ["force%s mob 0.5" % a for a in axes] + ["forceN %d m3 0.25" % d, "bang"]
    m += ["pos%s 1 1.5" % a for a in axes] + ["posN %d m3 0.75" % d]
    m += ["setK spring 0.25", "setD spring 0.03125", "setD2 chain 0.0078125", "setL spring 1",
          "setLMin l2 0", "setLMax l2 32", "setM mob 2", "setFixed 2", "setMobile 2",
          "setMassId 3 tip", "setLinkId 0 main"]
    m += ["%smin -64" % a for a in axes] + ["%smax 64" % a for a in axes]
    m += ["Nmin %d -60" % d, "Nmax %d 60" % d, "bang", "bang", "bang"]
    for s in ["massesPos", "massesSpeeds", "massesForces"]:
        m += ["get " + s, "get %sName" % s, "get %sMean" % s, "get %sStd" % s]
    m += ["get massesPos 1 tip", "get massesSpeeds mob", "get massesForces 0 3",
          "get linksPos", "get linksPosName", "get linksPos main 1", "get linksLenghts",
          "get linksLengths", "get linksLenghtsMean", "get linksLenghtsStd",
          "get linksLenghts chain 1", "massesPosL"]
    m += ["massesPos%sL" % a for a in axes] + ["massesForcesL", "infosL"]
    if d >= 2:
        m += ["grabMass %s 1" % vec(d, 1.25), "bang", "grabMass %s 1" % vec(d, 1.5), "bang",
              "grabMass %s 0" % vec(d, 1.5), "bang", "get massesPos"]
    m += ["deleteLink 1", "bang", "get linksLenghts", "deleteMass 2", "bang",
          "link new 0 1 0.125 0", "mass new 1 1 " + vec(d, 3), "bang", "get massesPos",
          "get linksPos", "infosL", "reset", "mass again 1 1 " + vec(d, 0.5), "bang",
          "get massesPos", "infosL"]
    return m


def script(d, msgs):
    lines, tick = ["dims %d" % d], 0
    for msg in msgs:
        if msg == "bang":
            tick += 1
            continue
        if BREAK and msg == "setK spring 0.25":
            msg = "setK spring 0.5"
        lines.append("at %d %s" % (tick, msg))
    return "\n".join(lines) + "\n", tick


def patch(creation, msgs):
    box = " \\, ".join(msgs)
    return "\n".join([
        "#N canvas 0 0 400 300 12;",
        "#X obj 10 10 loadbang;",
        "#X obj 10 40 t b b;",
        "#X msg 10 70 " + box + ";",
        "#X obj 10 100 " + creation + ";",
        "#X obj 10 130 print L;",
        "#X obj 150 130 print R;",
        "#X msg 200 70 \\; pd quit;",
        "#X connect 0 0 1 0;",
        "#X connect 1 1 2 0;",
        "#X connect 1 0 6 0;",
        "#X connect 2 0 3 0;",
        "#X connect 3 0 4 0;",
        "#X connect 3 1 5 0;",
    ]) + "\n"


def run_pd(path):
    r = subprocess.run(["timeout", "60", "pd", "-nogui", "-nosound", "-nomidi", "-batch", "-stderr",
                        "-noprefs", "-path", PD_DIR, "-open", path], cwd=WORK,
                       capture_output=True, text=True)
    return r.returncode, r.stdout + r.stderr


def pd_lines(out, tag):
    got = []
    for line in out.splitlines():
        if line.startswith(tag + ": "):
            got.append(line[len(tag) + 2:].replace("\\ ", "\x00").split())
    return [[t.replace("\x00", " ") for t in g] for g in got]


def expected(answers_csv, one_outlet=False):
    """simulate's answers as Pd prints them: (left outlet, right outlet: infosL's echoes), or
    with one_outlet (msdsynth~'s single answers outlet) every answer in order on the left."""
    left, right = [], []
    with open(answers_csv) as f:
        rows = list(csv.reader(f))[1:]
    last_list = None
    for row in rows:
        tick, sel, ident, name = row[:4]
        vals = [v for v in row[4:] if v != ""]
        if sel.endswith("L"):  # a flat list: one message of consecutive rows
            if last_list is not None and last_list[0] == (tick, sel):
                last_list[1].extend(vals)
                continue
            last_list = ((tick, sel), [sel] + vals)
            left.append(last_list[1])
            continue
        last_list = None
        if sel in ("Mass", "Link"):
            (left if one_outlet else right).append([sel, ident, name] + vals)
        elif sel.endswith(("Mean", "Std")):
            left.append([sel] + vals)
        elif sel.endswith(("Name", "Id")):
            left.append([sel, name] + vals)
        else:
            left.append([sel, ident] + vals)
    return left, right


def same(a, b):
    if len(a) != len(b):
        return False
    for x, y in zip(a, b):
        try:
            fx, fy = float(x), float(y)
        except ValueError:
            if x != y:
                return False
            continue
        if abs(fx - fy) > 1e-5 * max(abs(fx), abs(fy)) + 1e-9:
            return False
    return True


def compare(what, got, want):
    bad = 0
    for i in range(max(len(got), len(want))):
        g = got[i] if i < len(got) else None
        w = want[i] if i < len(want) else None
        if g is None or w is None or not same(g, w):
            print("%s %d: pd %s, simulate %s" % (what, i, g and " ".join(g), w and " ".join(w)))
            bad += 1
            if bad > 5:
                break
    return bad


def main():
    with open(os.path.join(WORK, "table.txt"), "w") as f:
        f.write("-1 -0.5\n0 0\n1 0.5\n2 2\n")
    failures = 0
    total = 0
    for creation, d in [("msd", 1), ("msd2D", 2), ("msd3D", 3), ("msdND 5", 5), ("msdND 13", 13)]:
        tag = creation.replace(" ", "")
        msgs = messages(d)
        text, ticks = script(d, msgs)
        spath = os.path.join(WORK, tag + ".msd")
        open(spath, "w").write(text)
        apath = os.path.join(WORK, tag + ".answers.csv")
        r = subprocess.run([MSDSYNTH, "simulate", spath, "--ticks", str(ticks + 1), "-o",
                            os.devnull, "--answers", apath], capture_output=True, text=True)
        if r.returncode != 0:
            print("%s: simulate failed: %s" % (tag, r.stderr.strip()))
            failures += 1
            continue
        ppath = os.path.join(WORK, "drive_" + tag + ".pd")  # not msd2D.pd: Pd would load it
        open(ppath, "w").write(patch(creation, msgs + ["setLtab tab 2"]))
        rc, out = run_pd(ppath)
        if rc != 0:
            print("%s: pd exited %d:\n%s" % (tag, rc, out[-2000:]))
            failures += 1
            continue
        errors = [l for l in out.splitlines() if "error" in l.lower() or "couldn't create" in l]
        # setLtab is refused (docs/pd.md): the one error line the patch may print.
        if len(errors) != 1 or "setLtab" not in errors[0]:
            print("%s: Pd's errors: %s" % (tag, errors))
            failures += 1
        left, right = expected(apath)
        gl, gr = pd_lines(out, "L"), pd_lines(out, "R")
        # The control outlet also echoes creations and deletions: infosL's echoes are the
        # Mass and Link lines that follow each other after the last creation message.
        infos = [g for g in gr if g and g[0] in ("Mass", "Link")]
        bad = compare(tag + " left", gl, left)
        it = iter(infos)
        missing = [w for w in right if not any(same(g, w) for g in it)]
        if missing:
            print("%s right: infosL echo not printed by pd: %s" % (tag, " ".join(missing[0])))
            bad += 1
        resets = sum(1 for g in gr if g == ["Reset"])
        if resets != 1:
            print("%s right: %d Reset lines, want 1" % (tag, resets))
            bad += 1
        creations = sum(1 for g in gr if g and g[0] in ("Mass", "Link", "iLink", "tLink", "nLink", "tabLink"))
        if creations < 10:
            print("%s right: %d creation echoes" % (tag, creations))
            bad += 1
        total += len(gl)
        print("%s: %d answers, %d control lines, %d differences" % (tag, len(gl), len(gr), bad))
        failures += bad > 0
    print("%d answers compared, %d object(s) differ" % (total, failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
