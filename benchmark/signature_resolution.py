#!/usr/bin/env python3
"""Signature stage versus voxel resolution on PSB meshes: how far each resolution's signature
is from a fine reference (Pearson correlation), how many faces get no signature (0: parts thinner
than a voxel), and the time. Usage:

  benchmark/signature_resolution.py TOOL PSB_DIR [PER_CATEGORY]

PSB_DIR holds <id>.off (unpacked from ../shared/data/psb/off/*.tar.xz); the MANIFEST beside the
archives names the categories. Prints a Markdown table on stdout, progress on stderr."""
import json, math, os, subprocess, sys, tempfile

RESOLUTIONS = [32, 48, 64, 96, 128]
REFERENCE = 192


def correlation(a, b):
    n = len(a)
    ma, mb = sum(a) / n, sum(b) / n
    sab = sum((x - ma) * (y - mb) for x, y in zip(a, b))
    saa = sum((x - ma) ** 2 for x in a)
    sbb = sum((y - mb) ** 2 for y in b)
    return sab / math.sqrt(saa * sbb) if saa > 0 and sbb > 0 else 0.0


def run(tool, mesh, resolution, out):
    r = subprocess.run([tool, "--json", "--resolution", str(resolution), "--signature", out, mesh],
                       capture_output=True, text=True, check=True)
    info = json.loads(r.stdout)
    with open(out) as f:
        return [float(x) for x in f], info["seconds"]["total"] - info["seconds"]["read"]


def main():
    tool, psb = sys.argv[1], sys.argv[2]
    per_category = int(sys.argv[3]) if len(sys.argv) > 3 else 3
    manifest = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "shared", "data", "psb", "MANIFEST.tsv")
    manifest = os.environ.get("PSB_MANIFEST", manifest)
    meshes, seen = [], {}
    with open(manifest) as f:
        next(f)
        for line in f:
            cols = line.rstrip("\n").split("\t")
            if seen.get(cols[1], 0) < per_category:
                seen[cols[1]] = seen.get(cols[1], 0) + 1
                meshes.append(os.path.join(psb, cols[0] + ".off"))
    stats = {r: {"corr": [], "zero": [], "sec": []} for r in RESOLUTIONS}
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "s.txt")
        for i, mesh in enumerate(meshes):
            print(f"[{i + 1}/{len(meshes)}] {mesh}", file=sys.stderr)
            ref, _ = run(tool, mesh, REFERENCE, out)
            for r in RESOLUTIONS:
                w, sec = run(tool, mesh, r, out)
                stats[r]["corr"].append(correlation(w, ref))
                stats[r]["zero"].append(sum(1 for x in w if x == 0) / len(w))
                stats[r]["sec"].append(sec)
    print(f"| resolution | mean correlation with {REFERENCE} | worst | faces with signature 0 (mean %) | worst % | mean s | worst s |")
    print("|---:|---:|---:|---:|---:|---:|---:|")
    for r in RESOLUTIONS:
        s = stats[r]
        print(f"| {r} | {sum(s['corr']) / len(s['corr']):.3f} | {min(s['corr']):.3f} | "
              f"{100 * sum(s['zero']) / len(s['zero']):.2f} | {100 * max(s['zero']):.2f} | "
              f"{sum(s['sec']) / len(s['sec']):.3f} | {max(s['sec']):.3f} |")
    print(f"\n{len(meshes)} PSB meshes ({per_category} per category)")


if __name__ == "__main__":
    main()
