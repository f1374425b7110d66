#!/usr/bin/env python3
"""Writes a Faust mi.lib string of N mobile masses between two grounds, springDamper links
K = 0.3, D = 0.002 (as /work/shared/reference/faust-string60.msd), to stdout. The same
structure as msd::bench's Faust comparison string. Usage: faust_string.py N > string.dsp"""
import sys

n = int(sys.argv[1]) if len(sys.argv) > 1 else 100
masses = n + 2  # ground, n mobile masses, ground
links = n + 1
out = ['import("stdfaust.lib");', ""]
# positions -> link inputs: link i joins mass i and i+1; mass 3 (m2) goes out too.
ins = ", ".join(f"m{i}" for i in range(masses))
routes = ", ".join(f"m{i}, m{i + 1}" for i in range(links))
out.append(f"RoutingMassToLink({ins}) = {routes}, m3;")
# link forces -> mass inputs
lins = ", ".join(f"l{i}_f1, l{i}_f2" for i in range(links))
forces = []
for i in range(masses):
    terms = []
    if i > 0:
        terms.append(f"l{i - 1}_f2")
    if i < links:
        terms.append(f"l{i}_f1")
    forces.append(" + ".join(terms))
out.append(f"RoutingLinkToMass({lins}) = {', '.join(forces)};")
elements = ["mi.ground(0)"]
for i in range(n):
    # m7's first step carries the reference's force of 0.01 as an initial speed.
    elements.append("mi.mass(1, 0, 0, %s)" % ("-0.01" if i == 7 else "0"))
elements.append("mi.ground(0)")
sd = ["mi.springDamper(0.3, 0.002, 0, 0)"] * links
out.append("model = (RoutingLinkToMass : " + ", ".join(elements) + " : RoutingMassToLink : "
           + ", ".join(sd) + ", _) ~ par(i, %d, _) : par(i, %d, !), _;" % (2 * links, 2 * links))
out.append("process = model;")
print("\n".join(out))
