#!/usr/bin/env python3
"""The include graph of src/CSPH follows the layers listed in src/CSPH/README and has no cycle.

Usage: check_layers.py REPOSITORY_ROOT

The README's "Layers." paragraph lists, in order, lines "  name: file patterns (comment)";
a file may include only files of its own layer or of a layer listed before it. Includes of
headers outside src/CSPH (LAMMPS, Eigen, the standard library) are not checked. Every file of
src/CSPH must belong to exactly one layer.
"""
import fnmatch
import pathlib
import re
import sys

LAYER_LINE = re.compile(r"^  ([a-z]+): (.*)$")
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def layers(readme):
    """[(name, [patterns])] from the Layers paragraph; text in parentheses is a comment"""
    text = readme.read_text()
    found, depth = [], 0
    for line in text[text.index("Layers."):].splitlines()[1:]:
        if not line.strip():
            if found:
                break
            continue
        match = LAYER_LINE.match(line) if depth == 0 else None
        if match:
            found.append((match.group(1), []))
            line = match.group(2)
        elif not found:
            continue
        for char in "()":
            line = line.replace(char, f" {char} ")
        for word in line.split():
            depth += (word == "(") - (word == ")")
            if depth == 0 and word not in "()":
                found[-1][1].append(word)
    return found


def layer_of(name, table):
    hits = [i for i, (_, patterns) in enumerate(table)
            if any(fnmatch.fnmatch(name, p) for p in patterns)]
    return hits


def main(root):
    package = pathlib.Path(root) / "src" / "CSPH"
    table = layers(package / "README")
    files = sorted(str(p.relative_to(package)) for p in package.rglob("*")
                   if p.suffix in (".h", ".cpp"))
    problems = []
    level, graph = {}, {}
    for name in files:
        hits = layer_of(name, table)
        if len(hits) != 1:
            problems.append(f"{name}: in {len(hits)} layers of src/CSPH/README (needs one)")
            continue
        level[name] = hits[0]
    by_base = {pathlib.Path(f).name: f for f in files}
    for name in files:
        graph[name] = []
        for line in (package / name).read_text().splitlines():
            match = INCLUDE.match(line)
            if match and match.group(1) in by_base:
                graph[name].append(by_base[match.group(1)])
    for name, targets in graph.items():
        for target in targets:
            if name in level and target in level and level[target] > level[name]:
                problems.append(f"{name} ({table[level[name]][0]}) includes {target} "
                                f"({table[level[target]][0]}), a later layer")
    problems += cycles(graph)
    for problem in problems:
        print(problem)
    print(f"{len(files)} files in {len(table)} layers: "
          f"{'no' if not problems else len(problems)} problem(s)")
    return 1 if problems else 0


def cycles(graph):
    """one message per include cycle found by depth-first search"""
    state, found = {}, []

    def visit(node, path):
        state[node] = "open"
        for target in graph.get(node, []):
            if state.get(target) == "open":
                loop = path[path.index(target):] + [target]
                found.append("include cycle: " + " -> ".join(loop))
            elif target not in state:
                visit(target, path + [target])
        state[node] = "done"

    for node in graph:
        if node not in state:
            visit(node, [node])
    return found


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
