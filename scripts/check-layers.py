#!/usr/bin/env python3
"""Fails on an include in kernel/ that goes up a layer (kernel/layers.txt, docs/architecture.md).

A kernel file may include its own folder and any folder listed before it in kernel/layers.txt;
every folder of kernel/ must be listed there. Prints one line per offending include and exits 1.
Usage: scripts/check-layers.py [KERNEL_DIR]
"""
import pathlib
import re
import sys

# "folder/…" or <folder/…>, also through ./ and ../ (resolved against the including file's folder).
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]((?:\.{1,2}/)*)([a-z_0-9]+)/')
LAYER_LINE = re.compile(r'^([a-z]+):(.*)$')  # as kernel/CMakeLists.txt reads it


def read_layers(kernel):
    """The folders in order, and each one's layer."""
    order, layer_of = [], {}
    for line in (kernel / "layers.txt").read_text().splitlines():
        match = LAYER_LINE.match(line)
        if not match:
            continue
        layer, folders = match.groups()
        for folder in folders.split():
            order.append(folder)
            layer_of[folder] = layer.strip()
    return order, layer_of


def main():
    kernel = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).parent.parent / "kernel")
    order, layer_of = read_layers(kernel)
    rank = {folder: i for i, folder in enumerate(order)}
    problems = []
    for folder in sorted(p.name for p in kernel.iterdir() if p.is_dir()):
        if folder not in rank:
            problems.append(f"kernel/{folder}/: in no layer of kernel/layers.txt")
    for source in sorted(kernel.rglob("*")):
        if source.suffix not in (".hpp", ".cpp", ".h", ".cu", ".cuh", ".inl", ".ipp", ".tpp"):
            continue
        own = source.relative_to(kernel).parts[0]
        if own not in rank:
            continue
        for number, line in enumerate(source.read_text(errors="replace").splitlines(), 1):
            match = INCLUDE.match(line)
            if not match:
                continue
            relative, target = match.groups()
            if relative:  # "../session/…" from kernel/sketch/x.hpp names kernel/session
                resolved = (source.parent / relative / target).resolve()
                if resolved.parent != kernel.resolve():
                    continue
                target = resolved.name
            if target not in rank:
                continue
            if rank[target] > rank[own]:
                problems.append(
                    f"kernel/{source.relative_to(kernel)}:{number}: {own}/ ({layer_of[own]}) includes {target}/ "
                    f"({layer_of[target]}), which comes after it")
    for problem in problems:
        print(problem)
    if problems:
        print(f"{len(problems)} include(s) against the layers of kernel/layers.txt")
        return 1
    print(f"kernel/: {len(order)} folders in {len(set(layer_of.values()))} layers, no include goes up")
    return 0


if __name__ == "__main__":
    sys.exit(main())
