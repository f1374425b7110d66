#!/usr/bin/env python3
"""The scene loader's byte-identity check of a refactoring (issue 25): mutates every scene TOML
of the tree one line at a time (the line removed, or its value replaced by each of VALUES) and
appends each of EXTRA to it, loads every variant with two msdsynth binaries (`simulate
--ticks 1`) and compares their exit codes, outputs and error lines (timings masked). The
scenes' folders are copied to WORKDIR first (a scene's sources sit beside it). The two
regress-big-* fuzz scenes are left out (seconds a load); FROM=N starts at the N-th scene.
Usage: scripts/loader_diff.py SRC_ROOT WORKDIR OLD_BIN NEW_BIN"""
import os, re, shutil, subprocess, sys
src, work, old, new = sys.argv[1:5]
if os.path.exists(work): shutil.rmtree(work)
files = []
for d, dn, fn in os.walk(src):
    if "/build" in d or "/.git" in d: continue
    for f in fn:
        if f.endswith(".toml") and not f.endswith(".check.toml"):
            files.append(os.path.relpath(os.path.join(d, f), src))
# copy the folders of those files (sources they name sit beside them)
for rel in files:
    d = os.path.dirname(rel)
    if not os.path.exists(os.path.join(work, d)):
        shutil.copytree(os.path.join(src, d), os.path.join(work, d), dirs_exist_ok=True)
VALUES = ['"x"', '-1', '0', '[1, 2, 3]', '1e9', '"massesPosL"', '"linksPos"', '[0, 1]',
          '"mean_speed"', '"/a b"', '[1.5]', 'true', '"speed"', '"length"', '2', '[]']
EXTRA = ['[[map]]\nfrom = "length"\nto = "amplitude"\nlink = 0\nindex = [0, 1]\n',
         '[[map]]\nfrom = "position"\nmass = 0\naxis = [1, 2]\nto = "amplitude"\n',
         '[[osc]]\nwhat = "linksLengths"\nlink = [0, 99999]\n',
         '[[osc]]\nwhat = "massesPosL"\nmass = 0\n', '[[osc]]\nwhat = "mean_force"\nmass = 0\n',
         '[[osc]]\nwhat = "linksPos"\nmass = 0\n', '[[osc]]\nevery = 3\nwhat = "massesPos"\naddress = "/ok"\n',
         '[osc]\nevery = 2\n', '[osc]\nmass = 1\n', '[[osc]]\nwhat = "massesPos"\naddress = "nope"\n']
n = same = scenes = 0
bad = []
def run(b, path):
    r = subprocess.run([b, "simulate", path, "--ticks", "1", "-o", "/dev/null"], capture_output=True,
                       timeout=60, cwd=work)
    norm = lambda t: re.sub(rb"[0-9]+\.[0-9]+ s\b", b"T s", t.replace(b.encode(), b"BIN"))
    return r.returncode, norm(r.stdout), norm(r.stderr)
for fi, rel in enumerate(sorted(files)):
    if fi < int(os.environ.get('FROM', '0')) or 'regress-big' in rel: continue
    scenes += 1
    print('file', fi, rel, n, len(bad), flush=True)
    text = open(os.path.join(src, rel)).read()
    lines = text.split("\n")
    variants = []
    for i, line in enumerate(lines):
        m = re.match(r"^(\s*[A-Za-z_0-9]+\s*=\s*)(.*)$", line)
        if not m: continue
        variants.append("\n".join(lines[:i] + lines[i + 1:]))
        for v in VALUES:
            variants.append("\n".join(lines[:i] + [m.group(1) + v] + lines[i + 1:]))
    for e in EXTRA: variants.append(text + "\n" + e)
    for k, v in enumerate(variants):
        p = os.path.join(work, os.path.dirname(rel), f"mut_{os.path.basename(rel)}_{k}.toml")
        open(p, "w").write(v)
        a, b2 = run(old, p), run(new, p)
        n += 1
        if a == b2: same += 1
        else:
            bad.append((p, a, b2)); print('DIFF', p, a, b2, flush=True)
        os.remove(p)
print(f"{n} variants of {scenes} scenes: {same} same, {len(bad)} differ")
for p, a, b2 in bad[:10]: print(p, a, b2)
