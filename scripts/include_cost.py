#!/usr/bin/env python3
"""What the heavy headers cost the build (issue 25, finding 8).

Preprocesses every translation unit of a configured build (its compile_commands.json, as
CMake writes it with -DCMAKE_EXPORT_COMPILE_COMMANDS=ON) with the unit's own flags and
prints:
  - the units, and how many of them include Boost, Eigen, CGAL, toml++ and GoogleTest
    (read from the preprocessor's line markers, so an indirect include counts);
  - the preprocessed lines of all units, and of the Boost and Eigen parts of them;
  - the preprocessed lines of engine/defs.h, engine/mass_def.h and fileformats/spectrogram.h
    on their own ("absent" where the tree has no such header).

Usage: scripts/include_cost.py [BUILD_DIR]   (build/ by default; run from the source root)
    cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DCMAKE_EXPORT_COMPILE_COMMANDS=ON
    python3 scripts/include_cost.py build
The figures depend on the compiler and the library versions, not on the machine's load.
"""

import json
import os
import re
import shlex
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

LIBRARIES = {
    "boost": re.compile(r"/boost/"),
    "eigen": re.compile(r"/eigen3/|/Eigen/"),
    "cgal": re.compile(r"/CGAL/"),
    "toml++": re.compile(r"/toml\+\+/"),
    "gtest": re.compile(r"/gtest/"),
}
# MSD_INCLUDE_COST_HEADER=REGEX also counts the units that include a path matching REGEX.
if os.environ.get("MSD_INCLUDE_COST_HEADER"):
    LIBRARIES["header"] = re.compile(os.environ["MSD_INCLUDE_COST_HEADER"])
MARKER = re.compile(rb'^# \d+ "([^"]*)"')


def preprocess_command(entry):
    """The unit's compile command with -E in place of -c and no output file or launcher."""
    args = shlex.split(entry["command"]) if "command" in entry else list(entry["arguments"])
    if os.path.basename(args[0]) == "ccache":
        args = args[1:]
    out, skip = [], False
    for a in args:
        if skip:
            skip = False
            continue
        if a in ("-o", "-MF", "-MT", "-MQ"):
            skip = True
            continue
        if a in ("-c", "-MD", "-MMD") or a.startswith("-Werror"):
            continue
        out.append(a)
    return out + ["-E"]


def measure(entry):
    """(file, total lines, {library: lines}) for one unit."""
    result = subprocess.run(preprocess_command(entry), cwd=entry["directory"],
                            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, check=False)
    if result.returncode != 0:
        return entry["file"], None, {}
    lines = result.stdout.split(b"\n")
    per_library = {name: 0 for name in LIBRARIES}
    current = None
    for line in lines:
        m = MARKER.match(line)
        if m:
            path = m.group(1).decode(errors="replace")
            current = next((n for n, p in LIBRARIES.items() if p.search(path)), None)
            continue
        if current:
            per_library[current] += 1
    return entry["file"], len(lines), per_library


def header_lines(root, header, flags):
    cmd = ["c++", "-std=c++20", "-E", "-x", "c++", "-I", root] + flags + [
        os.path.join(root, header)]
    result = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, check=False)
    if result.returncode != 0 or not os.path.exists(os.path.join(root, header)):
        return "absent"
    return str(result.stdout.count(b"\n"))


def main():
    build = sys.argv[1] if len(sys.argv) > 1 else "build"
    root = os.getcwd()
    with open(os.path.join(build, "compile_commands.json"), encoding="utf-8") as f:
        entries = [e for e in json.load(f) if e["file"].endswith((".cpp", ".cc", ".cxx"))]
    with ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
        results = list(pool.map(measure, entries))
    failed = [f for f, n, _ in results if n is None]
    ok = [(f, n, libs) for f, n, libs in results if n is not None]
    print(f"translation units: {len(entries)} ({len(failed)} failed to preprocess)")
    total = sum(n for _, n, _ in ok)
    print(f"preprocessed lines, all units: {total:,}")
    for name in LIBRARIES:
        units = [f for f, _, libs in ok if libs[name] > 0]
        lines = sum(libs[name] for _, _, libs in ok)
        print(f"units including {name}: {len(units)} ({lines:,} preprocessed lines of it)")
    eigen_flags = ["-I/usr/include/eigen3"]
    for header in ("engine/defs.h", "engine/mass_def.h", "fileformats/spectrogram.h"):
        print(f"preprocessed lines of {header}: {header_lines(root, header, eigen_flags)}")
    if os.environ.get("MSD_INCLUDE_COST_LIST"):
        for name in ("boost", "eigen"):
            for f, _, libs in ok:
                if libs[name] > 0:
                    print(f"  {name}: {os.path.relpath(f, root)}")
    for f in failed:
        print(f"  failed: {os.path.relpath(f, root)}", file=sys.stderr)


if __name__ == "__main__":
    main()
