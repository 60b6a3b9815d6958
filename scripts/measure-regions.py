#!/usr/bin/env python3
"""How each simplification measure ranks the branches of real volumes (issue 20's figures).

For every volume given, preprocesses it once per measure (--branches N, the other flags at their
defaults) and prints a Markdown table row per (volume, measure): the kept branches, how many of
them are specks (fewer than 64 labelled voxels), the share of voxels the root keeps, and the
smallest kept branch. Usage: scripts/measure-regions.py [--branches N] [--lwv build/bin/lwv] VOLUME...
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile


def run(lwv, *args):
    out = subprocess.run([lwv, *args], capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"{lwv} {' '.join(args)}: {out.stderr.strip()}")
    return out.stdout


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--branches", default="32")
    parser.add_argument("--lwv", default="build/bin/lwv")
    parser.add_argument("--ties", default="geometry")
    parser.add_argument("volumes", nargs="+")
    a = parser.parse_args()
    print("| volume | measure | kept | specks (< 64 voxels) | root's share | smallest kept | noise floor |")
    print("|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        bundle = os.path.join(tmp, "b.lwv")
        for volume in a.volumes:
            for measure in ("persistence", "volume", "hypervolume"):
                run(a.lwv, "preprocess", volume, "--branches", a.branches, "--measure", measure, "--ties", a.ties, "-o", bundle)
                t = json.loads(run(a.lwv, "topology", bundle, "--json"))
                branches = t["branches"]
                total = sum(b["voxels"] for b in branches)
                others = [b["voxels"] for b in branches if b["kind"] != "root"]
                specks = sum(1 for v in others if v < 64)
                root = next(b["voxels"] for b in branches if b["kind"] == "root")
                print(f"| {os.path.basename(volume)} | {measure} | {len(branches)} | {specks} | {100.0 * root / total:.1f} % | "
                      f"{min(others) if others else '—'} | {t['noise_floor']:.3g} |")


if __name__ == "__main__":
    main()
