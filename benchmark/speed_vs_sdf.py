#!/usr/bin/env python3
"""Whole-process (wall clock, as a user runs it) and per-stage times and peak memory of poisson_segment (ours, defaults) and
CGAL's SDF segmentation (poisson_segment --method sdf, CGAL's defaults) on the same meshes,
interleaved run by run, medians. Usage:

  benchmark/speed_vs_sdf.py TOOL MESH [MESH ...]      (.gz meshes are unpacked to a temp dir)

Options: --repeat N (default 3; meshes over 100k faces run once), --markdown FILE,
--sdf-max-faces N (SDF only on meshes of at most N faces: it takes minutes on a million),
--plot FILE (whole-process time and peak memory against the face count, ours and SDF, log-log).
Prints a Markdown table, the time per face and the growth exponents (time ~ faces^b, least
squares in log-log).

  benchmark/speed_vs_sdf.py --batch JOBS TOOL MESH|FOLDER [...]

Batch throughput instead: the meshes in one batch run (--output-dir, --jobs JOBS) of ours, then
one of SDF (--method sdf), each timed from outside; prints meshes per second for both."""
import gzip, json, math, os, shutil, statistics, subprocess, sys, tempfile, time


def run(tool, mesh, method):
    start = time.perf_counter()
    r = subprocess.run(["/usr/bin/time", "-f", "%M %U %S", tool, "--json", "--method", method, mesh],
                       capture_output=True, text=True)
    wall = time.perf_counter() - start  # what a user waits for: start, read, segment, exit
    if r.returncode != 0:
        raise RuntimeError(f"{mesh} ({method}): {r.stderr.strip()}")
    info = json.loads(r.stdout.strip().splitlines()[-1])
    peak, user, system = r.stderr.strip().splitlines()[-1].split()
    info["peak_mb"] = int(peak) / 1024
    info["cpu"] = float(user) + float(system)
    info["wall"] = wall
    return info


def slope(xs, ys):
    lx, ly = [math.log(x) for x in xs], [math.log(y) for y in ys]
    mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sum((a - mx) ** 2 for a in lx)


def batch(jobs, tool, inputs):
    rows = []
    for method in ("poisson", "sdf"):
        out = tempfile.mkdtemp()
        try:
            start = time.perf_counter()
            r = subprocess.run([tool, "--output-dir", out, "--jobs", str(jobs), "--method", method] + inputs,
                               capture_output=True, text=True)
            wall = time.perf_counter() - start
            lines = [json.loads(l) for l in open(os.path.join(out, "summary.jsonl")) if l.strip()]
        finally:
            shutil.rmtree(out)
        ok = sum(1 for l in lines if l.get("status") == "ok")
        rows.append((method, len(lines), ok, wall, r.returncode))
        print(f"{method}: {len(lines)} meshes ({ok} ok) in {wall:.1f} s", file=sys.stderr, flush=True)
    print(f"| batch, --jobs {jobs} | meshes | ok | wall s | meshes per second |")
    print("|---|---:|---:|---:|---:|")
    for method, n, ok, wall, _ in rows:
        print(f"| {'ours' if method == 'poisson' else 'SDF'} | {n} | {ok} | {wall:.1f} | {n / wall:.2f} |")
    print(f"\nThroughput ours / SDF: {rows[1][3] / rows[0][3]:.0f}x")


def draw(rows, path):
    """Whole-process wall time and peak memory against the face count, ours and SDF."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rows = sorted(rows, key=lambda r: r["faces"])
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4))
    for key, mb, name, style in (("ours_wall", "ours_mb", "ours", "o-"), ("sdf_wall", "sdf_mb", "CGAL's SDF", "s--")):
        kept = [r for r in rows if not math.isnan(r[key])]
        left.loglog([r["faces"] for r in kept], [r[key] for r in kept], style, label=name)
        right.loglog([r["faces"] for r in kept], [r[mb] for r in kept], style, label=name)
    left.set(xlabel="faces", ylabel="whole process, s", title="time")
    right.set(xlabel="faces", ylabel="peak memory, MB", title="memory")
    for axis in (left, right):
        axis.grid(True, which="both", alpha=0.3)
        axis.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=100)


def main():
    args = sys.argv[1:]
    if not args or args[0] in ("-h", "--help"):
        print(__doc__)
        sys.exit(0 if args else 2)
    if args[0] == "--batch":
        batch(int(args[1]), args[2], args[3:])
        return
    repeat, markdown, sdf_max_faces, plot = 3, None, None, None
    if "--sdf-max-faces" in args:
        i = args.index("--sdf-max-faces"); sdf_max_faces = int(args[i + 1]); del args[i:i + 2]
    if "--plot" in args:
        i = args.index("--plot"); plot = args[i + 1]; del args[i:i + 2]
    if "--repeat" in args:
        i = args.index("--repeat"); repeat = int(args[i + 1]); del args[i:i + 2]
    if "--markdown" in args:
        i = args.index("--markdown"); markdown = args[i + 1]; del args[i:i + 2]
    tool, meshes = args[0], args[1:]
    if not meshes:
        sys.exit("speed_vs_sdf.py: no mesh given (--help for the usage)")
    tmp = tempfile.mkdtemp()
    rows = []
    try:
        for path in meshes:
            mesh = path
            if path.endswith(".gz"):
                mesh = os.path.join(tmp, os.path.basename(path)[:-3])
                with gzip.open(path, "rb") as src, open(mesh, "wb") as dst:
                    shutil.copyfileobj(src, dst)
            runs = {"poisson": [], "sdf": []}
            first = run(tool, mesh, "poisson")
            n = repeat if first["faces"] <= 100000 else 1
            runs["poisson"].append(first)
            with_sdf = sdf_max_faces is None or first["faces"] <= sdf_max_faces
            for k in range(n):
                if with_sdf:
                    runs["sdf"].append(run(tool, mesh, "sdf"))
                if k + 1 < n:
                    runs["poisson"].append(run(tool, mesh, "poisson"))
            nan = float("nan")
            med = lambda m, key: statistics.median(r["seconds"][key] for r in runs[m]) if runs[m] else nan
            wall = lambda m: statistics.median(r["wall"] for r in runs[m]) if runs[m] else nan
            row = {
                "mesh": os.path.basename(mesh), "faces": first["faces"], "runs": n,
                "ours": med("poisson", "total"), "sdf": med("sdf", "total"),
                "read": med("poisson", "read"),
                "ours_wall": wall("poisson"), "sdf_wall": wall("sdf"),
                "ours_cpu": statistics.median(r["cpu"] for r in runs["poisson"]),
                "stages": {k: med("poisson", k) for k in ("voxelize", "solve", "signature", "dual_graph", "decomposition", "refinement")},
                "sdf_values": med("sdf", "sdf_values"), "sdf_segmentation": med("sdf", "sdf_segmentation"),
                "ours_mb": statistics.median(r["peak_mb"] for r in runs["poisson"]),
                "sdf_mb": statistics.median(r["peak_mb"] for r in runs["sdf"]) if runs["sdf"] else nan,
                "parts": first["parts"], "sdf_parts": runs["sdf"][0]["parts"] if runs["sdf"] else "-",
                "simplified": first.get("simplified_faces", 0),
            }
            rows.append(row)
            print(f"{row['mesh']}: ours {row['ours']:.3f} s, SDF {row['sdf']:.3f} s", file=sys.stderr, flush=True)
    finally:
        shutil.rmtree(tmp)
    out = []
    out.append("| mesh | faces | ours s (read excluded) | SDF s (read excluded) | SDF / ours | ours: voxelize + solve + signature / dual graph / decomposition / refinement | SDF: values / segmentation | peak MB ours / SDF | parts ours / SDF | read s | whole process s ours / SDF | whole SDF / ours | ours: CPU s, us per face, decomposed on |")
    out.append("|---|---:|---:|---:|---:|---|---|---:|---:|---:|---:|---:|---|")
    for r in rows:
        ours, sdf = r["ours"] - r["read"], r["sdf"] - r["read"]
        st = r["stages"]
        out.append(f"| {r['mesh']} | {r['faces']} | {ours:.3f} | {sdf:.2f} | {sdf / ours:.0f}x | "
                   f"{st['voxelize'] + st['solve'] + st['signature']:.3f} / {st['dual_graph']:.3f} / {st['decomposition']:.3f} / {st['refinement']:.3f} | "
                   f"{r['sdf_values']:.2f} / {r['sdf_segmentation']:.2f} | {r['ours_mb']:.0f} / {r['sdf_mb']:.0f} | {r['parts']} / {r['sdf_parts']} | "
                   f"{r['read']:.3f} | {r['ours_wall']:.3f} / {r['sdf_wall']:.2f} | {r['sdf_wall'] / r['ours_wall']:.0f}x | "
                   f"{r['ours_cpu']:.2f}, {1e6 * r['ours_wall'] / r['faces']:.1f}, "
                   f"{'a copy of ' + str(r['simplified']) + ' faces' if r['simplified'] else 'the mesh'} |")
    both = [r for r in rows if not math.isnan(r["sdf"])]  # the meshes SDF ran on
    if len(both) >= 2:
        faces = [r["faces"] for r in both]
        out.append("")
        out.append(f"Growth with the face count (time ~ faces^b): ours b = {slope(faces, [r['ours'] - r['read'] for r in both]):.2f}, "
                   f"SDF b = {slope(faces, [r['sdf'] - r['read'] for r in both]):.2f}; "
                   f"median SDF/ours {statistics.median((r['sdf'] - r['read']) / (r['ours'] - r['read']) for r in both):.0f}x, "
                   f"smallest {min((r['sdf'] - r['read']) / (r['ours'] - r['read']) for r in both):.0f}x. "
                   f"Whole process (as a user runs it, read and process start included): median SDF/ours "
                   f"{statistics.median(r['sdf_wall'] / r['ours_wall'] for r in both):.0f}x, "
                   f"smallest {min(r['sdf_wall'] / r['ours_wall'] for r in both):.0f}x.")
    if plot:
        draw(rows, plot)
    text = "\n".join(out) + "\n"
    print(text)
    if markdown:
        open(markdown, "w").write(text)


if __name__ == "__main__":
    main()
