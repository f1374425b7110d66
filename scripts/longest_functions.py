#!/usr/bin/env python3
"""The longest functions of the tree, by lines from the line of the name to the closing brace.

A brace-matching parser, not a compiler: comments, string and character literals and
preprocessor lines are blanked first; then a '{' at namespace or class scope whose text since
the last ';', '{' or '}' holds a '(' (and no '=' outside parentheses, and no class, struct,
enum, union, namespace or extern keyword) opens a function, and its matching '}' closes it.
Lambdas and local classes count in the function that holds them. Member functions defined in a
class body count on their own.

Usage: longest_functions.py [--top N] [--ext .cpp,.h] [--exclude DIR,...] [ROOT]
       (defaults: 5, .cpp, build,tests,bench; ROOT: the current folder)"""
import argparse
import os
import re
import sys

SCOPE_WORDS = re.compile(r"\b(namespace|class|struct|union|enum|extern)\b")
NAME = re.compile(r"([A-Za-z_~][A-Za-z_0-9]*(?:\s*::\s*~?[A-Za-z_][A-Za-z_0-9]*)*"
                  r"(?:\s*operator\s*[^\s(]+)?)\s*$")


def blank(text):
    """The text with comments, literals and preprocessor lines turned to spaces (lines kept)."""
    out = []
    i, n = 0, len(text)
    line_start = True
    while i < n:
        c = text[i]
        if line_start and c == "#":  # a preprocessor line, with its continuations
            while i < n and not (text[i] == "\n" and text[i - 1] != "\\"):
                out.append("\n" if text[i] == "\n" else " ")
                i += 1
            continue
        if c == "/" and text.startswith("//", i):
            while i < n and text[i] != "\n":
                out.append(" ")
                i += 1
            continue
        if c == "/" and text.startswith("/*", i):
            end = text.find("*/", i + 2)
            end = n if end < 0 else end + 2
            out.extend("\n" if ch == "\n" else " " for ch in text[i:end])
            i = end
            continue
        if c == "R" and text.startswith('R"', i) and (i == 0 or not text[i - 1].isalnum()):
            delim_end = text.find("(", i + 2)
            delim = text[i + 2:delim_end]
            end = text.find(")" + delim + '"', delim_end)
            end = n if end < 0 else end + len(delim) + 2
            out.extend("\n" if ch == "\n" else " " for ch in text[i:end])
            i = end
            continue
        if c in "\"'":
            if c == "'" and i > 0 and text[i - 1].isalnum():  # a digit separator: 1'000
                out.append(" ")
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            out.extend(" " for _ in text[i:j + 1])
            i = j + 1
            continue
        if c == "\n":
            line_start = True
        elif not c.isspace():
            line_start = False
        out.append(c)
        i += 1
    return "".join(out)


def opens_function(header):
    if SCOPE_WORDS.search(header) or "(" not in header:
        return False
    depth = 0
    text = re.sub(r"operator\s*\S+?\s*\(", "operator(", header)
    for ch in text:
        depth += ch == "("
        depth -= ch == ")"
        if ch == "=" and depth == 0:
            return False
    return True


def name_of(header):
    depth = 0
    for i, ch in enumerate(header):  # the first '(' at depth 0 follows the name
        if ch == "(" and depth == 0:
            m = NAME.search(header[:i])
            return re.sub(r"\s+", "", m.group(1)) if m else "?"
        depth += ch in "<"
        depth -= ch in ">" and depth > 0
    return "?"


def functions(path):
    """(lines, first line, name) of each function defined in the file."""
    text = blank(open(path, encoding="utf-8", errors="replace").read())
    found = []
    stack = []  # per open brace: "scope", "function" or "block"
    header_start = 0
    line = 1
    starts = []  # the first line of each open function
    header_line = None
    for i, ch in enumerate(text):
        if ch == "\n":
            line += 1
            continue
        if header_line is None and not ch.isspace() and ch not in ";{}":
            header_line = line
        if ch == ";":
            if "function" not in stack:
                header_start, header_line = i + 1, None
        elif ch == "{":
            if "function" in stack:
                stack.append("block")
            else:
                header = text[header_start:i]
                if opens_function(header):
                    stack.append("function")
                    starts.append((header_line or line, name_of(header.strip())))
                else:
                    stack.append("scope")
            header_start, header_line = i + 1, None
        elif ch == "}":
            kind = stack.pop() if stack else "scope"
            if kind == "function":
                first, name = starts.pop()
                found.append((line - first + 1, first, name))
            if "function" not in stack:
                header_start, header_line = i + 1, None
        elif ch == ":" and "function" not in stack:
            # access specifiers (public:) end a header; a ctor's initialiser list does not
            head = text[header_start:i].strip()
            if head in ("public", "private", "protected"):
                header_start, header_line = i + 1, None
    return found


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("root", nargs="?", default=".")
    ap.add_argument("--top", type=int, default=5)
    ap.add_argument("--ext", default=".cpp")
    ap.add_argument("--exclude", default="build,tests,bench")
    a = ap.parse_args()
    exts = tuple(a.ext.split(","))
    skip = set(filter(None, a.exclude.split(",")))
    rows = []
    for folder, dirs, names in os.walk(a.root):
        rel = os.path.relpath(folder, a.root)
        dirs[:] = sorted(d for d in dirs if not d.startswith(".") and
                         os.path.normpath(os.path.join(rel, d)) not in skip and
                         not (rel == "." and d.startswith("build")))
        for name in sorted(names):
            if name.endswith(exts):
                path = os.path.join(folder, name)
                for length, first, fn in functions(path):
                    rows.append((length, os.path.relpath(path, a.root), first, fn))
    rows.sort(key=lambda r: (-r[0], r[1], r[2]))
    for length, path, first, fn in rows[:a.top]:
        print(f"{length:5d}  {path}:{first}  {fn}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
