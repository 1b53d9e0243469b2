#!/usr/bin/env python3
"""Lists functions longer than a limit (default 60 lines, signature to closing
brace) in core/, panels/ and viewer/. Exits 1 when there is any: the
project's rule is short functions with one job.

A light C++ reader, not a parser: it strips comments and string literals,
tracks braces, and treats a brace block as a function body when the text
before it ends like a function head `...) [const] [noexcept] [override] {`
at namespace or class level. Lambdas count as part of their function.
Generated code (build/) and Dear ImGui's backends are skipped."""
import os
import re
import sys

ROOTS = ["core", "panels", "viewer"]
SKIP = re.compile(r"imgui_backend_")
HEAD = re.compile(r"\)\s*(const)?\s*(noexcept)?\s*(override)?\s*(->\s*[\w:<>&*\s]+)?\s*$")
NOT_FUNCTION = re.compile(r"\b(if|for|while|switch|catch|return)\s*\(")


def strip(text):
    """Comments and literals out, newlines kept (line numbers stay right)."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("\n" * text.count("\n", i, j))
            i = j
        elif text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = text.find(")" + m.group(1) + '"', i) if m else -1
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append('""' + "\n" * text.count("\n", i, j))
            i = j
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


def functions(text):
    """(name, first line, last line) of each function body in the text."""
    s = strip(text)
    stack = []  # per open brace: (is_function, start line, name)
    found = []
    line = 1
    last_stmt = 0  # index after the last ';', '{' or '}': where a head starts
    for i, c in enumerate(s):
        if c == "\n":
            line += 1
        elif c == "{":
            head = s[last_stmt:i]
            inside_function = any(f for f, _, _ in stack)
            is_fn = (not inside_function and HEAD.search(head.strip()) is not None
                     and not NOT_FUNCTION.search(head))
            name = ""
            if is_fn:
                m = re.search(r"([\w:~]+(?:<[^()]*>)?)\s*\([^()]*(?:\([^()]*\)[^()]*)*\)\s*(const)?", head)
                name = m.group(1) if m else head.strip()[:40]
                start = line - head.count("\n") + (len(head) - len(head.lstrip()) and
                                                   head[:len(head) - len(head.lstrip())].count("\n"))
            stack.append((is_fn, start if is_fn else line, name))
            last_stmt = i + 1
        elif c == "}":
            if stack:
                is_fn, start, name = stack.pop()
                if is_fn:
                    found.append((name, start, line))
            last_stmt = i + 1
        elif c == ";":
            last_stmt = i + 1
    return found


def main():
    limit = int(sys.argv[1]) if len(sys.argv) > 1 else 60
    top = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    long_ones = []
    for root in ROOTS:
        for d, _, files in os.walk(os.path.join(top, root)):
            for f in sorted(files):
                if not f.endswith((".cpp", ".h")) or SKIP.search(f):
                    continue
                path = os.path.join(d, f)
                with open(path, encoding="utf-8") as fh:
                    for name, a, b in functions(fh.read()):
                        if b - a + 1 > limit:
                            long_ones.append((b - a + 1, os.path.relpath(path, top), a, name))
    for n, path, a, name in sorted(long_ones, reverse=True):
        print(f"{path}:{a}: {name} is {n} lines (limit {limit})")
    if long_ones:
        print(f"{len(long_ones)} function(s) over {limit} lines")
        return 1
    print(f"no function over {limit} lines")
    return 0


if __name__ == "__main__":
    sys.exit(main())
