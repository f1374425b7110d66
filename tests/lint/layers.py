#!/usr/bin/env python3
"""The layers of docs/design.md, checked on every #include "..." of the tree.

Each area may include itself and the areas listed for it; an include that runs back up a
layer fails with FILE:LINE. tests/ and bench/ may include anything.

Usage: layers.py SOURCE_DIR"""
import os
import re
import sys

# From the bottom up. engine (physics), synth (voices) and fileformats (files of sound and
# picture) know nothing else of ours.
ALLOWED = {
    "engine": set(),
    "engine/analysis": {"engine"},
    "synth": set(),
    "synth/io": {"synth"},
    "fileformats": set(),
    # engine/analysis: polyphony retunes by the linearised modes (instruments/retune.cpp).
    # fileformats: the mesh files of `[[generate]] type = "mesh"` (instruments/mesh_generators.cpp).
    "instruments": {"engine", "engine/analysis", "synth", "synth/io", "fileformats"},
    "render": {"instruments", "engine", "synth", "synth/io", "fileformats"},
    "host": {"instruments", "engine", "synth", "synth/io", "fileformats"},
    "lv2": {"instruments", "engine", "synth", "synth/io", "fileformats"},
    # pd: msd 0.09's objects for Pd vanilla (docs/pd.md), a host like lv2.
    "pd": {"instruments", "engine", "synth", "synth/io", "fileformats"},
    "app/gui": {"host", "instruments", "engine", "synth", "synth/io", "fileformats"},
    "app": {"app/gui", "host", "render", "instruments", "engine", "engine/analysis", "synth",
            "synth/io", "fileformats"},
}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def area_of(path):
    best = None
    for area in ALLOWED:
        if path == area or path.startswith(area + "/"):
            if best is None or len(area) > len(best):
                best = area
    return best


def main():
    root = sys.argv[1]
    bad = 0
    checked = 0
    for area in ALLOWED:
        for folder, _, names in os.walk(os.path.join(root, area)):
            for name in names:
                if not name.endswith((".h", ".cpp")):
                    continue
                path = os.path.relpath(os.path.join(folder, name), root)
                if area_of(path) != area:
                    continue  # a sub-area's file is checked under it
                for n, line in enumerate(open(os.path.join(root, path), encoding="utf-8"), 1):
                    m = INCLUDE.match(line)
                    if not m:
                        continue
                    target = area_of(m.group(1))
                    if target is None:
                        continue  # a file beside it, or not ours
                    checked += 1
                    if target != area and target not in ALLOWED[area]:
                        print(f"{path}:{n}: {area} may not include {m.group(1)} ({target} is not below it)")
                        bad += 1
    if bad:
        print(f"{bad} include(s) run the wrong way")
        return 1
    print(f"{checked} includes checked, every one runs down the layers")
    return 0


if __name__ == "__main__":
    sys.exit(main())
