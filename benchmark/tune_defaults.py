#!/usr/bin/env python3
"""The measurement behind the package's defaults: 5-fold cross-validation over the PSB
development split, stratified by category (mesh i of a category, by id, is in fold i mod 5: two
meshes of each category per fold). Usage:

  benchmark/tune_defaults.py [--cache DIR] [--out DIR] [--jobs N] PSB_BENCHMARK PSB_DIR [GROUP ...]

A GROUP is the candidate values of one parameter, psb_benchmark options separated by '|', the
defaults written as the empty option: "| --exit-threshold 0.2 | --exit-threshold 0.3". With no
GROUP the sweep below is run. Each setting is run once on all meshes (its per-mesh CSV is kept in
--out and reused when present). A fold's score is the mean over categories of its meshes' 1 - RI.

For every setting the table gives the full-split score, the mean over the 5 folds of its gain on
that fold against the defaults (positive: better) and the spread of that gain over the folds (its
standard deviation); a value is kept only where the mean gain exceeds the spread. For the group,
the cross-validated score of choosing the best value on four folds and scoring it on the fifth
is the honest estimate of what the choice is worth on meshes it was not chosen on."""
import argparse, csv, os, re, statistics, subprocess, sys
from collections import defaultdict

FOLDS = 5
SWEEP = [
    "| --exit-threshold 0.15 | --exit-threshold 0.25",
    "| --part-exit-threshold 0.3 | --part-exit-threshold 0.5",
    "| --concave-share 0 | --concave-share 0.2 | --concave-share 0.4",
    "| --cut-window 0 | --cut-window 0.2",
    "| --core-region-slack 0 | --core-region-slack 0.5",
    "| --min-part-size 0.005 | --min-part-size 0.02",
    "| --band 0.3 | --band 0.6",
    "| --resolution 48 | --resolution 80",
    "| --grids 1 | --grids 3 | --grids 7",
    "| --depth 1 | --depth 3",
]


def run_setting(args, setting):
    name = re.sub(r"[^A-Za-z0-9.]+", "_", setting.strip()) or "defaults"
    out = os.path.join(args.out, f"cv-{name}.csv")
    if not os.path.exists(out):
        subprocess.run([args.tool, "--psb", args.psb, "--cache", args.cache, "--methods", "poisson", "--jobs",
                        str(args.jobs), "--per-mesh", out] + setting.split(),
                       check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    rows = [r for r in csv.DictReader(open(out)) if r["method"] == "poisson"]
    return {int(r["model"]): (r["category"], float(r["rand_error"]) if not r["error"] else 1.0) for r in rows}


def fold_of(results):
    by_category = defaultdict(list)
    for model, (category, _) in results.items():
        by_category[category].append(model)
    fold = {}
    for models in by_category.values():
        for i, m in enumerate(sorted(models)):
            fold[m] = i % FOLDS
    return fold


def score(results, keep):
    per_category = defaultdict(list)
    for model, (category, error) in results.items():
        if keep(model):
            per_category[category].append(error)
    return statistics.fmean(statistics.fmean(v) for v in per_category.values())


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("tool")
    p.add_argument("psb")
    p.add_argument("groups", nargs="*")
    p.add_argument("--cache", default="psb-data")
    p.add_argument("--out", default=".")
    p.add_argument("--jobs", type=int, default=2)
    args = p.parse_args()
    os.makedirs(args.out, exist_ok=True)
    defaults = run_setting(args, "")
    fold = fold_of(defaults)
    fold_score = lambda r, k: score(r, lambda m: fold[m] == k)
    base = [fold_score(defaults, k) for k in range(FOLDS)]
    print(f"defaults: {score(defaults, lambda m: True):.4f} over the split; folds "
          + " ".join(f"{s:.4f}" for s in base) + f" (spread {statistics.stdev(base):.4f})\n")
    print("| setting | full split | mean gain over folds | spread of the gain | kept |")
    print("|---|---:|---:|---:|---|")
    for group in args.groups or SWEEP:
        settings = [s.strip() for s in group.split("|")]
        results = [run_setting(args, s) for s in settings]
        for s, r in zip(settings, results):
            if not s:
                continue
            gain = [base[k] - fold_score(r, k) for k in range(FOLDS)]
            mean, spread = statistics.fmean(gain), statistics.stdev(gain)
            print(f"| {s} | {score(r, lambda m: True):.4f} | {mean:+.4f} | {spread:.4f} | "
                  f"{'yes' if mean > spread else 'no'} |", flush=True)
        # Choosing the value on four folds, scored on the fifth.
        held_out = []
        for k in range(FOLDS):
            train = [score(r, lambda m: fold[m] != k) for r in results]
            best = min(range(len(results)), key=lambda i: (train[i], i))
            held_out.append(fold_score(results[best], k))
        print(f"| choosing the best of `{group.strip()}` on four folds, scored on the fifth | "
              f"{statistics.fmean(held_out):.4f} (cross-validated; spread over folds {statistics.stdev(held_out):.4f}) | | | |",
              flush=True)


if __name__ == "__main__":
    main()
