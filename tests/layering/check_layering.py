#!/usr/bin/env python3
"""The layering test (docs/architecture.md, "Layers"): every #include "liftoff/<module>/..." in
src/liftoff/<m>/ must name <m> itself or a module below it in the graph src/CMakeLists.txt links
(the build writes it to <build>/layering.txt, one line per module: "name: deps").

    check_layering.py <build>/layering.txt <source>/src/liftoff
Exit 0 when every include is allowed, 1 with one line per violation otherwise.
"""
import pathlib
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s*"liftoff/([a-z_]+)/([^"]+)"', re.M)

def read_graph(path):
    graph = {}
    for line in pathlib.Path(path).read_text().splitlines():
        if line.strip():
            name, _, deps = line.partition(":")
            graph[name.strip()] = deps.split()
    return graph


def below(graph, module, seen=None):
    """The modules `module` links, directly or through the modules it links."""
    seen = set() if seen is None else seen
    for d in graph.get(module, []):
        if d not in seen:
            seen.add(d)
            below(graph, d, seen)
    return seen


def violations(graph, root):
    root = pathlib.Path(root)
    out = []
    for folder in sorted(p for p in root.iterdir() if p.is_dir()):
        if folder.name not in graph:
            out.append(f"{folder.name}/: a module folder without a library target in src/CMakeLists.txt")
            continue
        allowed = below(graph, folder.name) | {folder.name}
        for f in sorted(folder.rglob("*")):
            if f.suffix not in (".hpp", ".cpp"):
                continue
            rel = f"{folder.name}/{f.relative_to(folder).as_posix()}"
            text = f.read_text()
            for m in INCLUDE.finditer(text):
                target, header = m.group(1), m.group(2)
                line = text.count("\n", 0, m.start()) + 1
                if target not in allowed:
                    out.append(f"src/liftoff/{rel}:{line}: includes liftoff/{target}/{header}, "
                               f"but {folder.name} is not above {target} (it links: "
                               f"{' '.join(sorted(allowed - {folder.name})) or 'nothing'})")
    return out


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    graph = read_graph(argv[1])
    found = violations(graph, argv[2])
    for v in found:
        print(v)
    if not found:
        print(f"layering: {len(graph)} modules, every include goes down the graph")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
