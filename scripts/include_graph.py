#!/usr/bin/python3
"""The include graph between the concern folders of permeate
(include/permeate/<concern>/ and source/<concern>/): prints every
folder -> folder edge with the number of #include lines behind it, then the
cycles (strongly connected components of more than one folder) and the
edges that the allowed list below does not name, and exits with 1 if there
is either (issues 10 and 17: the concerns form a layered graph, and a new
dependency between two concerns is a decision written down here and in
doc/architecture.md, not an accident), 0 otherwise.

  scripts/include_graph.py [ROOT]"""
import os
import re
import sys
from collections import defaultdict
from script_help import answer_help  # noqa: E402

answer_help(__doc__)

root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..")
# Which concern may include which (the floors of doc/architecture.md): the
# ground floor core/ includes nothing of the project; dem/ (the deal.II-free
# DEM library) only core/; the simulator/ on top may include every concern.
ALLOWED = {
    "core": set(),
    "dem": {"core"},
    "geometry": {"core"},
    "fluid": {"core", "geometry"},
    "coupling": {"core", "dem", "fluid", "geometry"},
    "io": {"core", "dem", "fluid", "geometry"},
    "postprocess": {"core", "fluid", "geometry", "io"},
    "reference": {"core", "fluid", "geometry", "io", "postprocess"},
    "simulator": {"core", "coupling", "dem", "fluid", "geometry", "io",
                  "postprocess", "reference"},
}
pattern = re.compile(r'^\s*#\s*include\s*[<"]permeate/([a-z_]+)/')
edges = defaultdict(int)
folders = set()
for top in ("include/permeate", "source"):
    base = os.path.join(root, top)
    for folder in sorted(os.listdir(base)):
        path = os.path.join(base, folder)
        if not os.path.isdir(path):
            continue
        folders.add(folder)
        for dirpath, _, files in os.walk(path):
            for name in files:
                if not name.endswith((".h", ".cc")):
                    continue
                for line in open(os.path.join(dirpath, name), errors="replace"):
                    m = pattern.match(line)
                    if m and m.group(1) != folder:
                        edges[(folder, m.group(1))] += 1

print("folder -> folder (number of #include lines)")
for (a, b), n in sorted(edges.items()):
    print(f"  {a} -> {b} ({n})")

# Strongly connected components (Tarjan).
graph = defaultdict(set)
for a, b in edges:
    graph[a].add(b)
index, low, stack, on_stack, components = {}, {}, [], set(), []


def visit(v, counter=[0]):
    index[v] = low[v] = counter[0]
    counter[0] += 1
    stack.append(v)
    on_stack.add(v)
    for w in graph[v]:
        if w not in index:
            visit(w)
            low[v] = min(low[v], low[w])
        elif w in on_stack:
            low[v] = min(low[v], index[w])
    if low[v] == index[v]:
        c = []
        while True:
            w = stack.pop()
            on_stack.discard(w)
            c.append(w)
            if w == v:
                break
        components.append(sorted(c))


for v in sorted(folders | set(graph)):
    if v not in index:
        visit(v)
cycles = [c for c in components if len(c) > 1]
if cycles:
    print("cycles (folders that include each other, directly or not):")
    for c in cycles:
        print("  " + " <-> ".join(c))
not_allowed = [(a, b) for (a, b) in sorted(edges) if b not in ALLOWED.get(a, set())]
if not_allowed:
    print("edges the allowed list (scripts/include_graph.py, ALLOWED) does not name:")
    for a, b in not_allowed:
        print(f"  {a} -> {b} ({edges[(a, b)]} #include lines)")
unknown = sorted(folders - set(ALLOWED))
if unknown:
    print("concern folders the allowed list does not know: " + ", ".join(unknown))
if cycles or not_allowed or unknown:
    sys.exit(1)
print("no cycle, and every edge is on the allowed list: the concern folders "
      "form the layered graph of doc/architecture.md")
