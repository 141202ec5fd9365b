#!/usr/bin/env python3
"""Parts and time of poisson_segment at its defaults on CGAL's sample meshes (median of 3 runs,
reading the file excluded). Usage:

  benchmark/segment_sample_meshes.py TOOL MESH_DIR [NAME ...]   (default names below)"""
import json, os, statistics, subprocess, sys

NAMES = ["elephant", "dino", "camel", "hand", "armadillo", "cactus", "cow", "bull"]


def main():
    tool, folder = sys.argv[1], sys.argv[2]
    names = sys.argv[3:] or NAMES
    print("| mesh | faces | parts | decomposition passes | seconds (read excluded) |")
    print("|---|---:|---:|---:|---:|")
    for name in names:
        path = os.path.join(folder, name + ".off")
        runs = []
        for _ in range(3):
            r = subprocess.run([tool, "--json", path], capture_output=True, text=True, check=True)
            runs.append(json.loads(r.stdout))
        sec = statistics.median(x["seconds"]["total"] - x["seconds"]["read"] for x in runs)
        x = runs[0]
        print(f"| {name} | {x['faces']} | {x['parts']} | {x['decomposition_steps']} | {sec:.3f} |")


if __name__ == "__main__":
    main()
