#!/usr/bin/env python3
"""Writes the bundled example meshes of `[[generate]] type = "mesh"` (docs/scenes.md):

- presets/examples/meshes/icosahedron.off: the regular icosahedron of circumradius 1 (12
  vertices at the cyclic permutations of (0, ±1, ±φ), 20 triangles, so 30 edges);
- presets/examples/meshes/cube.obj: the unit cube (8 vertices, 6 quads, so 12 edges), its
  faces in the v, v/vt, v//vn, v/vt/vn and negative-index forms of .obj.

Usage: make_mesh_examples.py [SOURCE_DIR]"""
import itertools
import math
import os
import sys

root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..")
out = os.path.join(root, "presets", "examples", "meshes")
os.makedirs(out, exist_ok=True)

phi = (1 + math.sqrt(5)) / 2
r = math.sqrt(1 + phi * phi)
verts = []
for a, b in itertools.product((-1, 1), (-phi, phi)):
    for p in ((0, a, b), (a, b, 0), (b, 0, a)):
        verts.append(tuple(c / r for c in p))
edge = 2 / r  # the edge length at circumradius 1
near = lambda i, j: abs(math.dist(verts[i], verts[j]) - edge) < 1e-9
faces = []
for i, j, k in itertools.combinations(range(12), 3):
    if near(i, j) and near(j, k) and near(i, k):
        # Outward order: the normal points away from the centre.
        a, b, c = (verts[n] for n in (i, j, k))
        u = [b[m] - a[m] for m in range(3)]
        v = [c[m] - a[m] for m in range(3)]
        nrm = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
        faces.append((i, j, k) if sum(nrm[m] * a[m] for m in range(3)) > 0 else (i, k, j))
assert len(faces) == 20
with open(os.path.join(out, "icosahedron.off"), "w") as f:
    f.write("OFF\n# The regular icosahedron, circumradius 1 (scripts/make_mesh_examples.py).\n")
    f.write(f"{len(verts)} {len(faces)} 30\n")
    for v in verts:
        f.write(" ".join(f"{c:.17g}" for c in v) + "\n")
    for t in faces:
        f.write("3 " + " ".join(map(str, t)) + "\n")

with open(os.path.join(out, "cube.obj"), "w") as f:
    f.write("# The unit cube (scripts/make_mesh_examples.py): 8 vertices, 6 quads, 12 edges.\n")
    f.write("o cube\n")
    for x, y, z in itertools.product((0, 1), repeat=3):
        f.write(f"v {x} {y} {z}\n")
    f.write("vt 0 0\nvn 0 0 1\n")
    # Vertex n (from 1) is at (x, y, z) = bits of n - 1, x the highest.
    f.write("f 1 2 4 3\n")              # x = 0
    f.write("f 5/1 7/1 8/1 6/1\n")      # x = 1
    f.write("f 1//1 5//1 6//1 2//1\n")  # y = 0
    f.write("f 3/1/1 4/1/1 8/1/1 7/1/1\n")  # y = 1
    f.write("f -8 -6 -2 -4\n")          # z = 0: 1 3 7 5
    f.write("f 2 6 8 4\n")              # z = 1
