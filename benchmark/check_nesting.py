#!/usr/bin/env python3
"""Checks that the hierarchy nests: for every mesh, `poisson_segment --depth d` labels refine the
`--depth d-1` labels (every depth-d part lies inside one depth-(d-1) part), and the `--hierarchy`
tree written with the deepest run gives every shallower run's labels when cut at that depth.

  benchmark/check_nesting.py [--depths 3] [--jobs 2] [--tool-args "..."] TOOL MESH...

Prints one line per mesh that fails and a summary; exits 1 if any mesh fails."""
import argparse, json, os, shlex, subprocess, sys, tempfile
from concurrent.futures import ThreadPoolExecutor


def run(tool, mesh, depth, extra, work):
    seg = os.path.join(work, f"d{depth}.seg")
    tree = os.path.join(work, f"d{depth}.json")
    subprocess.run([tool, mesh, "--depth", str(depth), "--seg", seg, "--hierarchy", tree] + extra, check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    labels = [int(x) for x in open(seg).read().split()]
    parts = json.load(open(tree))["parts"]
    return labels, {p["label"]: p for p in parts}


def cut_at(labels, parts, depth):
    def ancestor(l):
        while parts[l]["level"] > depth:
            l = parts[l]["parent"]
        return l
    memo = {}
    return [memo.setdefault(l, ancestor(l)) for l in labels]


def same_partition(a, b):
    """Whether two labelings group the faces alike, whatever the numbers."""
    ab, ba = {}, {}
    return all(ab.setdefault(x, y) == y and ba.setdefault(y, x) == x for x, y in zip(a, b))


def check(args, mesh):
    with tempfile.TemporaryDirectory() as work:
        runs = [run(args.tool, mesh, d, shlex.split(args.tool_args), work) for d in range(1, args.depths + 1)]
    problems = []
    for d in range(1, args.depths):
        coarse, fine = runs[d - 1][0], runs[d][0]
        outside = {}
        for c, f in zip(coarse, fine):
            outside.setdefault(f, {}).setdefault(c, 0)
            outside[f][c] += 1
        stray = sum(sum(v.values()) - max(v.values()) for v in outside.values())
        if stray:
            problems.append(f"depth {d + 1} -> {d}: {stray} faces outside their part's depth-{d} part")
    deep_labels, deep_parts = runs[-1]
    for d in range(1, args.depths):
        if not same_partition(cut_at(deep_labels, deep_parts, d), runs[d - 1][0]):
            problems.append(f"the depth-{args.depths} hierarchy cut at depth {d} is not the depth-{d} labels")
    return mesh, problems, [max(r[0]) + 1 for r in runs]


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("tool")
    p.add_argument("meshes", nargs="+")
    p.add_argument("--depths", type=int, default=3)
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--tool-args", default="--threads 1")
    args = p.parse_args()
    failed = 0
    with ThreadPoolExecutor(args.jobs) as pool:
        for mesh, problems, counts in pool.map(lambda m: check(args, m), args.meshes):
            if problems:
                failed += 1
                print(f"{mesh}: parts per depth {counts}: " + "; ".join(problems), flush=True)
    print(f"{len(args.meshes) - failed} of {len(args.meshes)} meshes nest at depths 1-{args.depths}")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
