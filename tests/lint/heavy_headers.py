#!/usr/bin/env python3
"""Keeps Boost and Eigen out of the headers that most units include (issue 25, finding 8).

engine/defs.h preprocessed to 72,000 lines, 17,000 of them Boost's small_vector, in 178 units;
fileformats/spectrogram.h brought Eigen/Core (132,000 lines) to 49. Boost now lives in
engine/mass_def.h and Eigen in spectrogram.cpp. This check follows each header's includes of
our own files ("...") and fails when one of them includes a library it must not.

Usage: heavy_headers.py SOURCE_ROOT   (prints one line per finding; exit 1 on any)
"""

import os
import re
import sys

# Header -> the libraries (include-path prefixes) none of its own includes may reach.
RULES = {
    "engine/defs.h": ("boost/", "Eigen/", "unsupported/Eigen/"),
    "engine/model.h": ("boost/", "Eigen/", "unsupported/Eigen/"),
    "fileformats/spectrogram.h": ("Eigen/", "unsupported/Eigen/"),
    "fileformats/spectral_features.h": ("Eigen/", "unsupported/Eigen/"),
    "fileformats/spectrogram_compare.h": ("Eigen/", "unsupported/Eigen/"),
    "fileformats/sound_compare.h": ("Eigen/", "unsupported/Eigen/"),
    "fileformats/spectrogram_png.h": ("Eigen/", "unsupported/Eigen/"),
    "fileformats/spectrogram_csv.h": ("Eigen/", "unsupported/Eigen/"),
}
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]', re.MULTILINE)


def includes(root, header):
    """(kind, path) of every include of `header`, `kind` '<' or '"'."""
    with open(os.path.join(root, header), encoding="utf-8") as f:
        return INCLUDE.findall(f.read())


def findings(root, header, banned):
    """The chains header -> ... -> <library header> that reach a banned library."""
    out, seen, stack = [], set(), [(header, [header])]
    while stack:
        current, chain = stack.pop()
        if current in seen:
            continue
        seen.add(current)
        for kind, path in includes(root, current):
            if kind == "<" and path.startswith(banned):
                out.append(" -> ".join(chain + [f"<{path}>"]))
            elif kind == '"' and os.path.exists(os.path.join(root, path)):
                stack.append((path, chain + [path]))
    return out


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else "."
    failures = []
    for header, banned in RULES.items():
        if not os.path.exists(os.path.join(root, header)):
            failures.append(f"{header}: missing (update tests/lint/heavy_headers.py)")
            continue
        failures += [f"{header}: includes {c}" for c in findings(root, header, banned)]
    for line in failures:
        print(line)
    print(f"heavy_headers: {len(RULES)} headers checked, {len(failures)} findings")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
