#!/usr/bin/env python3
"""Counts the public members of a C++ class (issue 25, finding 6: "Model is too wide").

    scripts/public_members.py                       # class Model in engine/model.h
    scripts/public_members.py --rev 8955bb8         # the same file at a commit (git show)
    scripts/public_members.py --class MassView --list engine/model_views.h

A small parser, enough for this project's headers: comments and string literals are
dropped, then the class body is cut into declarations at depth one (a `;`, or the closing
brace of a function body). Each declaration in a public section counts once: a function
(each overload and constructor apart), a data member, a constant (static constexpr), or a
type (a nested struct, enum or using). Friends are not members and are not counted.
"""

import argparse
import re
import subprocess
import sys


def strip_comments(text):
    """Drops // and /* */ comments and the contents of string and char literals."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            i = n if j < 0 else j + 2
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(c + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def class_body(text, name):
    """The text between the braces of `class NAME {` (or struct), and its default access."""
    m = re.search(r"\b(class|struct)\s+" + re.escape(name) + r"\b[^;{]*\{", text)
    if not m:
        sys.exit(f"public_members.py: no class {name}")
    start, depth, i = m.end(), 1, m.end()
    while depth:
        if i >= len(text):
            sys.exit(f"public_members.py: class {name} does not close")
        depth += {"{": 1, "}": -1}.get(text[i], 0)
        i += 1
    return text[start : i - 1], ("public" if m.group(1) == "struct" else "private")


def declarations(body, access):
    """Yields (access, declaration text) for every declaration at the body's top level."""
    depth, paren, cur = 0, 0, []
    i = 0
    while i < len(body):
        c = body[i]
        if depth == 0 and paren == 0:
            m = re.match(r"\s*(public|private|protected)\s*:(?!:)", body[i:])
            if m and not "".join(cur).strip():
                access = m.group(1)
                i += m.end()
                continue
        cur.append(c)
        if c == "(":
            paren += 1
        elif c == ")":
            paren -= 1
        elif c == "{":
            depth += 1
        elif c == "}":
            depth -= 1
            if depth == 0 and paren == 0:
                decl = "".join(cur)
                head = decl[: decl.find("{")]
                # A function body ends the declaration; a struct, enum or brace initialiser
                # goes on to its `;`.
                if "(" in head and not re.search(r"\b(struct|class|enum|union)\b", head):
                    yield access, decl.strip()
                    cur = []
        elif c == ";" and depth == 0 and paren == 0:
            decl = "".join(cur).strip()
            if decl != ";":
                yield access, decl
            cur = []
        i += 1


def kind_of(decl):
    head = decl.split("{", 1)[0]
    if re.match(r"\s*friend\b", head):
        return None
    if re.match(r"\s*(template\s*<[^>]*>\s*)?(struct|class|enum|union)\b", head) and "(" not in head:
        return "type"
    if re.match(r"\s*(template\s*<[^>]*>\s*)?using\b", head) or re.match(r"\s*typedef\b", head):
        return "type"
    if re.match(r"\s*(struct|class)\b", head):
        return "type"  # a nested struct with member functions
    if re.search(r"\bstatic\s+(inline\s+)?constexpr\b", head) and "(" not in head.split("=")[0]:
        return "constant"
    if "(" in head.split("=")[0]:
        return "function"
    return "data"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("header", nargs="?", default="engine/model.h")
    ap.add_argument("--class", dest="cls", default="Model")
    ap.add_argument("--rev", help="read the header at this commit (git show REV:HEADER)")
    ap.add_argument("--list", action="store_true", help="print each public member")
    a = ap.parse_args()
    if a.rev:
        text = subprocess.run(["git", "show", f"{a.rev}:{a.header}"], check=True,
                              capture_output=True, text=True).stdout
    else:
        with open(a.header, encoding="utf-8") as f:
            text = f.read()
    body, access = class_body(strip_comments(text), a.cls)
    counts = {"function": 0, "data": 0, "constant": 0, "type": 0}
    for acc, decl in declarations(body, access):
        kind = kind_of(decl)
        if acc != "public" or kind is None:
            continue
        counts[kind] += 1
        if a.list:
            first = " ".join(decl.split("{", 1)[0].split())
            print(f"  {kind:8} {first[:100]}")
    total = sum(counts.values())
    where = f"{a.header}@{a.rev}" if a.rev else a.header
    detail = ", ".join(f"{v} {k}s" for k, v in counts.items())
    print(f"{a.cls} ({where}): {total} public members ({detail})")


if __name__ == "__main__":
    main()
