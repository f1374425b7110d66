#!/usr/bin/env python3
"""The layers of docs/design.md, checked on every #include "..." of the tree.

Each area may include itself and the areas listed for it; an include that runs back up a
layer fails with FILE:LINE. tests/ and bench/ may include anything.

The instruments are three areas that run one way: instruments/scene (definitions, loaders,
writers) <- instruments/play (the player and all the audio thread runs) <- instruments/edit (the
control thread's side of an edit). The system includes of toml++ and CGAL are the scene's
alone: instruments/play and instruments/edit may not include them, neither themselves nor
through a header of ours that does (FORBIDDEN_SYSTEM).

Usage: layers.py SOURCE_DIR
       layers.py --self-test   (a tree of wrong includes, each of which must be caught)"""
import os
import re
import shutil
import sys
import tempfile

# From the bottom up. engine (physics), synth (voices) and fileformats (files of sound and
# picture) know nothing else of ours.
ALLOWED = {
    "engine": set(),
    "engine/analysis": {"engine"},
    "synth": set(),
    "synth/io": {"synth"},
    "fileformats": set(),
    # instruments/ holds no file of its own: an include of "instruments/x.h" is a stale path.
    "instruments": set(),
    # fileformats: the mesh and .mdl files (instruments/scene/mesh_generators.cpp, mdl_scene.h);
    # synth/io: a granular voice's sound file (instruments/scene/scene.h).
    "instruments/scene": {"engine", "synth/io", "fileformats"},
    # engine/analysis: polyphony retunes by the linearised modes (instruments/play/retune.cpp).
    "instruments/play": {"instruments/scene", "engine", "engine/analysis", "synth", "synth/io"},
    "instruments/edit": {"instruments/play", "instruments/scene", "engine"},
}
INSTRUMENTS = {"instruments/scene", "instruments/play", "instruments/edit"}
ALLOWED.update({
    "render": INSTRUMENTS | {"engine", "synth", "synth/io", "fileformats"},
    "host": INSTRUMENTS | {"engine", "synth", "synth/io", "fileformats"},
    "lv2": INSTRUMENTS | {"engine", "synth", "synth/io", "fileformats"},
    # pd: msd 0.09's objects for Pd vanilla (docs/pd.md), a host like lv2.
    "pd": INSTRUMENTS | {"engine", "synth", "synth/io", "fileformats"},
    "app/gui": INSTRUMENTS | {"host", "engine", "synth", "synth/io", "fileformats"},
    "app": INSTRUMENTS | {"app/gui", "host", "render", "engine", "engine/analysis", "synth",
                          "synth/io", "fileformats"},
})
# System includes an area may not reach, directly or through our headers.
FORBIDDEN_SYSTEM = {
    "instruments/play": ("toml++/", "CGAL/"),
    "instruments/edit": ("toml++/", "CGAL/"),
}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
SYSTEM_INCLUDE = re.compile(r'^\s*#\s*include\s+<([^>]+)>')


def area_of(path):
    best = None
    for area in ALLOWED:
        if path == area or path.startswith(area + "/"):
            if best is None or len(area) > len(best):
                best = area
    return best


def includes_of(root, path):
    """(line, quoted, system) for each #include of a file of the tree."""
    out = []
    for n, line in enumerate(open(os.path.join(root, path), encoding="utf-8"), 1):
        m = INCLUDE.match(line)
        if m:
            out.append((n, m.group(1), None))
            continue
        m = SYSTEM_INCLUDE.match(line)
        if m:
            out.append((n, None, m.group(1)))
    return out


def forbidden_reach(root, header, prefixes, seen):
    """The first forbidden system include that `header` reaches through our headers, or None."""
    if header in seen or not os.path.isfile(os.path.join(root, header)):
        return None
    seen.add(header)
    for _, quoted, system in includes_of(root, header):
        if system and system.startswith(prefixes):
            return f"{header} includes <{system}>"
        if quoted:
            found = forbidden_reach(root, quoted, prefixes, seen)
            if found:
                return f"{header} -> {found}"
    return None


def check_file(root, area, path):
    """The problems of one file: (line, text)."""
    problems = []
    forbidden = FORBIDDEN_SYSTEM.get(area)
    for n, quoted, system in includes_of(root, path):
        if system:
            if forbidden and system.startswith(forbidden):
                problems.append((n, f"{area} may not include <{system}> (scene/ alone sees it)"))
            continue
        target = area_of(quoted)
        if target is not None and target != area and target not in ALLOWED[area]:
            problems.append((n, f"{area} may not include {quoted} ({target} is not below it)"))
            continue
        if forbidden:
            found = forbidden_reach(root, quoted, forbidden, set())
            if found:
                problems.append((n, f"{area} may not reach toml++ or CGAL: {found}"))
    return problems


def check_tree(root):
    """(problems found, includes checked), the problems printed as FILE:LINE: text."""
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
                checked += sum(1 for _, q, _ in includes_of(root, path) if q and area_of(q))
                for n, text in check_file(root, area, path):
                    print(f"{path}:{n}: {text}")
                    bad += 1
    return bad, checked


SELF_TEST = {
    # each must be caught once
    "instruments/play/direct.cpp": '#include <toml++/toml.h>\n',
    "instruments/edit/direct.cpp": '#include <CGAL/Delaunay_triangulation_2.h>\n',
    "instruments/play/through.cpp": '#include "instruments/scene/fields.h"\n',
    "instruments/scene/upward.cpp": '#include "instruments/play/player.h"\n',
    "instruments/play/upward.cpp": '#include "instruments/edit/gate.h"\n',
    "host/stale.cpp": '#include "instruments/player.h"\n',
    "engine/upward.cpp": '#include "instruments/scene/scene.h"\n',
    # none of these may be
    "instruments/scene/fields.h": '#include <toml++/toml.h>\n',
    "instruments/scene/scene.h": '#include <vector>\n#include "engine/defs.h"\n',
    "instruments/play/player.h": '#include "instruments/scene/scene.h"\n',
    "instruments/edit/gate.h": '#include "instruments/play/player.h"\n',
    "host/door.cpp": '#include "instruments/edit/gate.h"\n',
    "engine/defs.h": '#include <cstdint>\n',
}


def self_test():
    root = tempfile.mkdtemp()
    try:
        for path, text in SELF_TEST.items():
            os.makedirs(os.path.dirname(os.path.join(root, path)), exist_ok=True)
            with open(os.path.join(root, path), "w", encoding="utf-8") as f:
                f.write(text)
        bad, _ = check_tree(root)
    finally:
        shutil.rmtree(root)
    if bad != 7:
        print(f"self-test: {bad} problem(s) found in a tree of 7")
        return 1
    print("self-test: the 7 wrong includes were caught, the 6 right ones passed")
    return 0


def main():
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    bad, checked = check_tree(sys.argv[1])
    if bad:
        print(f"{bad} include(s) run the wrong way")
        return 1
    print(f"{checked} includes checked, every one runs down the layers")
    return 0


if __name__ == "__main__":
    sys.exit(main())
