#!/usr/bin/env python3
"""Checks the include layers of src/: every #include "..." of a file under src/ must name a
file of its own folder or of a layer below it, and no two files may include each other in a
cycle. Prints one line per violation and exits 1 if there is any.

    scripts/check_layers.py [SOURCE_ROOT]   (default: the checkout this script is in)
"""

import pathlib
import re
import sys

# The layers, stated once: each folder of src/ and the folders directly below it. A folder may
# include from itself and from everything below it, directly or through other folders, and
# from nothing else. A path under src/ is named by its first folder ("main.cpp" for the file
# at the top); include paths that resolve under shaders/ (shared/gpu_types.h,
# embedded_shaders.hpp) are "shaders". vk/ and shading/ are separate branches under render/:
# the Vulkan wrappers know nothing of scenes or shading, the CPU reference nothing of Vulkan.
BELOW = {
    "main.cpp": ["cli"],
    "cli": ["app"],
    "app": ["render"],
    "render": ["vk", "shading"],
    "vk": ["shaders", "util"],
    "shaders": [],
    "shading": ["scene"],
    "scene": ["io"],
    "io": ["util"],
    "util": [],
}


def reachable(unit):
    """Every folder `unit` may include from: itself and all folders below it."""
    seen, todo = {unit}, [unit]
    while todo:
        for lower in BELOW[todo.pop()]:
            if lower not in seen:
                seen.add(lower)
                todo.append(lower)
    return seen


INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.MULTILINE)


def unit_of_include(include, src, shaders):
    """The layer unit an include path names, and the file it resolves to (or None)."""
    if (src / include).is_file():
        first = include.split("/")[0]
        return (first if "/" in include else "main.cpp"), src / include
    if (shaders / include).is_file():
        return "shaders", shaders / include
    return None, None


def find_cycle(graph):
    """One include cycle of the file graph as a list of files, or None (iterative DFS)."""
    state = {}
    for root in graph:
        if root in state:
            continue
        stack = [(root, iter(graph.get(root, ())))]
        path = [root]
        state[root] = "open"
        while stack:
            node, children = stack[-1]
            child = next(children, None)
            if child is None:
                stack.pop()
                path.pop()
                state[node] = "done"
                continue
            if state.get(child) == "open":
                return path[path.index(child):] + [child]
            if child not in state:
                state[child] = "open"
                path.append(child)
                stack.append((child, iter(graph.get(child, ()))))
    return None


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).parents[1])
    src, shaders = root / "src", root / "shaders"
    problems = []
    graph = {}
    files = sorted(p for p in src.rglob("*") if p.suffix in (".cpp", ".hpp", ".h"))
    if not files:
        print(f"check_layers: no sources under {src}")
        return 1
    for path in files:
        relative = path.relative_to(src)
        unit = relative.parts[0] if len(relative.parts) > 1 else "main.cpp"
        if unit not in BELOW:
            problems.append(f"{relative}: folder {unit}/ is not in BELOW of scripts/check_layers.py")
            continue
        for include in INCLUDE.findall(path.read_text(encoding="utf-8", errors="replace")):
            target_unit, target = unit_of_include(include, src, shaders)
            if target is None:
                continue  # a system or third-party header on the include path
            graph.setdefault(path, set()).add(target)
            if target_unit not in reachable(unit):
                problems.append(f"{relative}: includes \"{include}\": {unit}/ may not include "
                                f"{target_unit}/ (not below it)")
    cycle = find_cycle(graph)
    if cycle:
        problems.append("include cycle: " + " -> ".join(str(p.relative_to(root)) for p in cycle))
    for problem in problems:
        print(problem)
    if not problems:
        print(f"check_layers: {len(files)} files, every include runs downward, no cycle")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
