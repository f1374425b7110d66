#!/usr/bin/env python3
"""Writes the N-mass string of tests/cli/data/faust-string60.msd as an msd script: N mobile
masses (M = 1) spaced 1 apart between two fixed ends, links K = 0.3, D = 0.002, a force of
0.01 on m7 before step 0. The same string as bench/engine/faust_string.py writes in mi.lib.
Usage: make_faust_string.py N > faust-stringN.msd"""
import sys

n = int(sys.argv[1]) if len(sys.argv) > 1 else 100
print(f"# {n}-mass string (scripts/make_faust_string.py {n}); mi.lib twin: bench/engine/faust_string.py")
print("dims 1")
print("mass g0 fixed 1 0")
for i in range(n):
    print(f"mass m{i} mobile 1 {i + 1}")
print(f"mass g1 fixed 1 {n + 1}")
print("link s0 g0 m0 0.3 0.002")
for i in range(1, n):
    print(f"link s{i} m{i - 1} m{i} 0.3 0.002")
print(f"link s{n} m{n - 1} g1 0.3 0.002")
print("at 0 forceX m7 0.01")
