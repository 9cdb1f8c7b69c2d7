#!/usr/bin/env python3
"""The source folders' include layers, as docs/architecture.md draws them.

Each folder of src/ (and render/) may include its own headers and those of the folders
below it, never one above: the table is the intended dependency graph, a DAG, and each
library links the libraries it names (CMakeLists.txt). The check fails naming each
include that points up or sideways, and any folder-level include cycle.

  layers_test.py SOURCE_DIR
"""
import pathlib
import re
import sys

# folder -> the folders it may include (besides itself)
ALLOWED = {
    "util": set(),
    "friction": {"util"},
    "control": {"util", "friction"},
    "sim": {"util", "control", "friction"},
    "report": {"util", "control", "friction", "sim"},
    "scenario": {"util", "control", "friction", "report", "sim"},
    "sweep": {"util", "control", "friction", "report", "sim", "scenario"},
    "check": {"util", "control", "friction", "report", "sim", "scenario", "sweep"},
    "render": {"util", "sim", "report"},
    "app": {"util", "control", "friction", "report", "sim", "scenario", "sweep", "check",
            "render"},
    "cli": {"util", "control", "friction", "report", "sim", "scenario", "sweep", "check",
            "render", "app"},
}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([a-z_]+)/[^"]+"', re.M)


def folders(root):
    for name in sorted(ALLOWED):
        path = root / "render" if name == "render" else root / "src" / name
        yield name, path


def main():
    root = pathlib.Path(sys.argv[1])
    failures = []
    failing = set()  # folders with a failure
    graph = {}
    for name, path in folders(root):
        if not path.is_dir():
            failures.append(f"{path}: no such folder")
            continue
        graph[name] = set()
        for source in sorted(path.glob("*.[ch]*")):
            for target in INCLUDE.findall(source.read_text(encoding="utf-8")):
                if target == name:
                    continue
                graph[name].add(target)
                if target not in ALLOWED.get(name, set()):
                    failing.add(name)
                    failures.append(f"{source.relative_to(root)}: includes {target}/, "
                                    f"above or beside {name}/")
    unknown = {p.name for p in (root / "src").iterdir() if p.is_dir()} - set(ALLOWED)
    failures += [f"src/{u}: a folder the layer table does not place" for u in sorted(unknown)]
    failing |= unknown
    # a cycle in what is actually included (the table is a DAG, so only a violation adds one)
    state = {}

    def visit(node, trail):
        state[node] = "open"
        for nxt in sorted(graph.get(node, ())):
            if state.get(nxt) == "open":
                failing.add(node)
                failures.append("include cycle: " + " -> ".join(trail + [node, nxt]))
            elif nxt not in state:
                visit(nxt, trail + [node])
        state[node] = "done"

    for node in sorted(graph):
        if node not in state:
            visit(node, [])
    for line in failures:
        print(line)
    # one check per folder: its includes stay within its layer
    print(f"{len(graph) - len(failing & set(graph))} passed, {len(failing)} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
