#!/usr/bin/python3
"""No function in src/ longer than a limit (issue 25): a brace counter, no compiler needed.

Usage: check_function_length.py [--limit N] [--report K] PATH...
PATH: files or directories (every .cpp/.hpp/.h/.cc below them). A function is a brace block opened at
namespace, class or file scope whose declaration has a parameter list; its length runs from the first
line of its declaration (template line included) to its closing brace. Lambdas and local classes count
towards the function that holds them. Comments, strings and preprocessor lines are ignored.
Exits 1 and names every function over the limit; --report K also prints the K longest.
"""
import os
import re
import sys

SCOPE_WORDS = re.compile(r"\b(namespace|class|struct|union|enum)\b")
TRAILING_KEYWORDS = {"const", "override", "final", "noexcept", "mutable", "try", "volatile"}


def strip_source(text):
    """Comments, string and character literals blanked to spaces (newlines kept); preprocessor lines dropped."""
    out = []
    i, n = 0, len(text)
    at_line_start = True
    while i < n:
        c = text[i]
        if at_line_start and c == "#":
            # preprocessor line (with continuations)
            while i < n and text[i] != "\n":
                if text[i] == "\\" and i + 1 < n and text[i + 1] == "\n":
                    out.append("\n")
                    i += 2
                    continue
                i += 1
            continue
        if c == "/" and text.startswith("//", i):
            while i < n and text[i] != "\n":
                i += 1
            continue
        if c == "/" and text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("".join("\n" if ch == "\n" else " " for ch in text[i:j]))
            i = j
            continue
        m = re.match(r'R"([^(\s]*)\(', text[i:i + 20]) if c == "R" and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")) else None
        if m:
            end = ")" + m.group(1) + '"'
            j = text.find(end, i + m.end())
            j = n if j < 0 else j + len(end)
            out.append('""' + "".join("\n" for ch in text[i:j] if ch == "\n"))
            i = j
            continue
        if c in "\"'":
            if c == "'" and i > 0 and text[i - 1].isalnum() and i + 1 < n and text[i + 1].isalnum():
                out.append(" ")  # digit separator 1'000
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(c + c)
            i = j + 1
            continue
        out.append(c)
        if c == "\n":
            at_line_start = True
        elif not c.isspace():
            at_line_start = False
        i += 1
    return "".join(out)


def functions(text):
    """(name, first line, last line) of every function body at namespace/class/file scope."""
    src = strip_source(text)
    stack = []  # kinds: 'scope', 'func', 'init', 'other'
    stmt_start = 0  # index where the current declaration's text begins
    found = []
    line = 1
    func_start_line = None
    func_name = None
    for i, c in enumerate(src):
        if c == "\n":
            line += 1
            continue
        at_scope = all(k == "scope" for k in stack)
        if c in ";" and at_scope:
            stmt_start = i + 1
        elif c == "{":
            if not at_scope:
                stack.append("other")
                continue
            stmt = src[stmt_start:i]
            flat = " ".join(stmt.split())
            last_tok = re.search(r"([A-Za-z_][A-Za-z_0-9]*|\S)\s*$", stmt)
            last = last_tok.group(1) if last_tok else ""
            if SCOPE_WORDS.search(flat) and "(" not in flat.split("{")[0].split(":")[0] or flat.startswith("extern"):
                stack.append("scope")
                stmt_start = i + 1
            elif "(" in flat and re.search(r"\)\s*:[^:]", flat) and re.match(r"[A-Za-z_]", last) and last not in TRAILING_KEYWORDS:
                stack.append("init")  # a member initialiser braced: x_{a} in Foo() : x_{a} {
            elif "(" in flat and not flat.rstrip().endswith("="):
                stack.append("func")
                first = stmt_start + (len(stmt) - len(stmt.lstrip()))
                func_start_line = src.count("\n", 0, first) + 1
                m = re.search(r"([A-Za-z_~][A-Za-z_0-9:<>~]*(?:operator\s*\S+)?)\s*\(", flat)
                func_name = m.group(1) if m else flat[:40]
            else:
                stack.append("other")
        elif c == "}":
            if not stack:
                continue
            kind = stack.pop()
            if kind == "func" and all(k == "scope" for k in stack):
                found.append((func_name, func_start_line, line))
                stmt_start = i + 1
            elif kind == "scope":
                stmt_start = i + 1
            elif kind == "other" and all(k == "scope" for k in stack):
                pass  # an initialiser: the declaration goes on to its ';'
    return found


def main(argv):
    limit, report, paths = 100, 0, []
    it = iter(argv)
    for a in it:
        if a == "--limit":
            limit = int(next(it))
        elif a == "--report":
            report = int(next(it))
        else:
            paths.append(a)
    files = []
    for p in paths:
        if os.path.isdir(p):
            for root, _, names in os.walk(p):
                files += [os.path.join(root, f) for f in names if f.endswith((".cpp", ".hpp", ".h", ".cc"))]
        else:
            files.append(p)
    rows = []
    for f in sorted(files):
        with open(f, encoding="utf-8") as fh:
            for name, a, b in functions(fh.read()):
                rows.append((b - a + 1, f, a, name))
    rows.sort(reverse=True)
    for n, f, a, name in rows[:report]:
        print(f"{n:5d}  {f}:{a}  {name}")
    over = [r for r in rows if r[0] > limit]
    for n, f, a, name in over:
        print(f"FAIL: {f}:{a}: {name} is {n} lines (limit {limit})")
    if not rows:
        print("FAIL: no functions found")
        return 1
    print(f"{len(rows)} functions in {len(files)} files; {len(over)} over {limit} lines; longest {rows[0][0]} lines")
    return 1 if over else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
