#!/usr/bin/env python3
"""Fails on an include in kernel/ that goes up a layer or names no layer (kernel/layers.txt,
docs/architecture.md).

Every kernel folder lies under its layer's (kernel/core/io/, kernel/editing/sketch/, …) and is
listed in kernel/layers.txt in order. A kernel file may include its own folder and any folder
listed before it; a kernel include names its folder from the kernel's root, so it begins with its
layer ("core/io/gzip.hpp"). Prints one line per offending include or unlisted folder and exits 1.
Usage: scripts/check-layers.py [KERNEL_DIR]
"""
import pathlib
import re
import sys

# "folder/…/file" or <folder/…/file>, also through ./ and ../ (resolved against the including file).
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^">]+)[">]')
LAYER_LINE = re.compile(r'^([a-z]+):(.*)$')  # as kernel/CMakeLists.txt reads it
SOURCES = (".hpp", ".cpp", ".h", ".cu", ".cuh", ".inl", ".ipp", ".tpp")


def read_layers(kernel):
    """The folders (paths under kernel/) in order, and each one's layer."""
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


def listed_ancestor(folder, rank):
    """The listed folder that `folder` is or lies in (kernel/core/io/dicom/ is core/io's), or `folder`."""
    parts = folder.split("/")
    for n in range(len(parts), 0, -1):
        if "/".join(parts[:n]) in rank:
            return "/".join(parts[:n])
    return folder


def folder_of(path, kernel, rank):
    return listed_ancestor(path.parent.relative_to(kernel).as_posix(), rank)


def included_folder(source, name, kernel, rank):
    """The kernel folder an include names, or None when it is not a kernel header."""
    if name.startswith("."):
        target = (source.parent / name).resolve()
        try:
            return listed_ancestor(target.parent.relative_to(kernel.resolve()).as_posix(), rank)
        except ValueError:
            return None
    folder = name.rsplit("/", 1)[0] if "/" in name else None
    if folder is None:
        return None
    if not (kernel / folder).is_dir():
        return None  # not a kernel header (<lwv/…>, Qt, the standard library)
    return listed_ancestor(folder, rank)


def main():
    kernel = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).parent.parent / "kernel")
    order, layer_of = read_layers(kernel)
    rank = {folder: i for i, folder in enumerate(order)}
    problems = []
    folders = sorted({folder_of(p, kernel, rank) for p in kernel.rglob("*") if p.suffix in SOURCES})
    for folder in folders:
        if folder not in rank:
            problems.append(f"kernel/{folder}/: in no layer of kernel/layers.txt")
    for folder, layer in layer_of.items():
        if folder.split("/")[0] != layer:
            problems.append(f"kernel/layers.txt: {folder}/ is listed in layer {layer} but does not lie under kernel/{layer}/")
    for source in sorted(kernel.rglob("*")):
        if source.suffix not in SOURCES:
            continue
        own = folder_of(source, kernel, rank)
        if own not in rank:
            continue
        for number, line in enumerate(source.read_text(errors="replace").splitlines(), 1):
            match = INCLUDE.match(line)
            if not match:
                continue
            target = included_folder(source, match.group(1), kernel, rank)
            if target is None or target == own:
                continue
            where = f"kernel/{source.relative_to(kernel)}:{number}"
            if target not in rank:
                problems.append(f"{where}: includes {match.group(1)}, whose folder is in no layer")
            elif rank[target] > rank[own]:
                problems.append(f"{where}: {own}/ ({layer_of[own]}) includes {target}/ ({layer_of[target]}), which comes after it")
    for problem in problems:
        print(problem)
    if problems:
        print(f"{len(problems)} problem(s) against the layers of kernel/layers.txt")
        return 1
    print(f"kernel/: {len(order)} folders in {len(set(layer_of.values()))} layers, no include goes up")
    return 0


if __name__ == "__main__":
    sys.exit(main())
