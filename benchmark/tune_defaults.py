#!/usr/bin/env python3
"""The measurement behind the package's defaults: psb_benchmark over the PSB development
split for each setting, scored (1 - Rand index, mean over categories) separately on a tuning
split (the first 3 meshes of each category) and a validation split (the other 7). Usage:

  benchmark/tune_defaults.py PSB_BENCHMARK PSB_ARCHIVE_DIR [SETTING ...]

SETTING is a string of psb_benchmark options, e.g. "--exit-threshold 0.35"; with none, the
sweep below is run. Prints a Markdown table; per-setting CSVs go to ./tune-*.csv."""
import csv, os, re, subprocess, sys
from collections import defaultdict

SWEEP = [
    "",
    "--exit-threshold 0.25", "--exit-threshold 0.35", "--exit-threshold 0.4",
    "--min-part-size 0.005", "--min-part-size 0.02",
    "--band 0.15", "--band 0.45", "--band 0.6", "--no-refine", "--edge-length-weighting",
    "--resolution 48", "--resolution 96",
    "--core max-signature", "--last-high-peak",
]


def split_scores(path):
    rows = list(csv.DictReader(open(path)))
    order = defaultdict(list)
    for r in rows:
        order[r["category"]].append(int(r["model"]))
    rank = {}
    for cat, ids in order.items():
        for i, m in enumerate(sorted(ids)):
            rank[m] = i
    result = {}
    for name, keep in (("tune", lambda i: i < 3), ("validation", lambda i: i >= 3), ("all", lambda i: True)):
        per_cat = defaultdict(list)
        parts, secs = [], []
        for r in rows:
            if r["error"] or not keep(rank[int(r["model"])]):
                continue
            per_cat[r["category"]].append(float(r["rand_error"]))
            parts.append(float(r["parts"]))
            secs.append(float(r["seconds"]))
        means = [sum(v) / len(v) for v in per_cat.values()]
        result[name] = (sum(means) / len(means), sum(parts) / len(parts), sum(secs) / len(secs))
    return result


def main():
    tool, psb = sys.argv[1], sys.argv[2]
    settings = sys.argv[3:] or SWEEP
    print("| setting | tune 1-RI | validation 1-RI | all 1-RI | parts | mean s |")
    print("|---|---:|---:|---:|---:|---:|")
    for s in settings:
        name = re.sub(r"[^A-Za-z0-9.]+", "_", s.strip()) or "defaults"
        out = f"tune-{name}.csv"
        subprocess.run([tool, "--psb", psb, "--methods", "poisson", "--jobs", "2", "--per-mesh", out] + s.split(),
                       check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        r = split_scores(out)
        print(f"| {s or '(defaults)'} | {r['tune'][0]:.3f} | {r['validation'][0]:.3f} | {r['all'][0]:.3f} | "
              f"{r['all'][1]:.1f} | {r['all'][2]:.3f} |", flush=True)


if __name__ == "__main__":
    main()
