#!/usr/bin/env python3
"""The same shape, the same parts? Segments each mesh and transformed copies of it (random
rotations, a translation, a uniform scale, vertex noise along the normals, a mild bend, and with
--remesher a remeshed copy) with poisson_segment and compares each copy's labels with the
original's (1 - Rand index; the copies keep the faces in their order, the remeshed one is
compared face by face with the original face nearest each of its faces). Prints, per method and transformation, the mean and worst
1 - RI and the share of meshes with the same part count, as a Markdown table.

  benchmark/stability.py TOOL MESH.off... [--methods poisson,paper,sdf] [--rotations 3]
      [--noise 0.001] [--sdf-meshes N] [--jobs 2] [--seed 1] [--per-mesh FILE.csv]
      [--remesher build/bin/remesh_mesh] [--tool-args "--no-refine --depth 1"]

MESH may be a folder (its .off files) or a PSB archive folder's unpacked meshes. SDF is slow
(seconds per mesh): --sdf-meshes limits it to the first N meshes (default 20).
"""
import argparse
import concurrent.futures
import math
import os
import random
import subprocess
import sys
import tempfile


def read_off(path):
    """[C][N]OFF: the points and faces (colours and normals after them on a line are skipped)."""
    with open(path) as f:
        lines = [l.split("#", 1)[0].split() for l in f]
    lines = [l for l in lines if l]
    if not lines[0][0].endswith("OFF"):
        raise ValueError(path + ": not an OFF file")
    counts = lines[0][1:] or lines[1]
    start = 1 if lines[0][1:] else 2
    nv, nf = int(counts[0]), int(counts[1])
    points = [[float(w) for w in l[:3]] for l in lines[start:start + nv]]
    faces = [[int(w) for w in l[1:1 + int(l[0])]] for l in lines[start + nv:start + nv + nf]]
    return points, faces


def write_off(path, points, faces):
    with open(path, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(points), len(faces)))
        for p in points:
            f.write("%r %r %r\n" % tuple(p))
        for t in faces:
            f.write("%d %s\n" % (len(t), " ".join(map(str, t))))


def box(points):
    lo = [min(p[a] for p in points) for a in range(3)]
    hi = [max(p[a] for p in points) for a in range(3)]
    return lo, hi


def random_rotation(rng):
    # A uniform random unit quaternion (Shoemake).
    u1, u2, u3 = rng.random(), rng.random(), rng.random()
    a, b = math.sqrt(1 - u1), math.sqrt(u1)
    x, y, z, w = a * math.sin(2 * math.pi * u2), a * math.cos(2 * math.pi * u2), b * math.sin(2 * math.pi * u3), b * math.cos(2 * math.pi * u3)
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]


def rotate(points, r):
    return [[sum(r[i][j] * p[j] for j in range(3)) for i in range(3)] for p in points]


def vertex_normals(points, faces):
    n = [[0.0, 0.0, 0.0] for _ in points]
    for f in faces:
        p0 = points[f[0]]
        for i in range(1, len(f) - 1):
            a = [points[f[i]][k] - p0[k] for k in range(3)]
            b = [points[f[i + 1]][k] - p0[k] for k in range(3)]
            c = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
            for v in f:
                for k in range(3):
                    n[v][k] += c[k]
    for v in n:
        length = math.sqrt(sum(c * c for c in v)) or 1.0
        for k in range(3):
            v[k] /= length
    return n


def bend(points, angle):
    # Along the box's longest axis u, a bend of `angle` radians in all, towards its second axis v.
    lo, hi = box(points)
    order = sorted(range(3), key=lambda a: hi[a] - lo[a], reverse=True)
    u, v = order[0], order[1]
    length = hi[u] - lo[u]
    radius = length / angle
    mid_u, mid_v = 0.5 * (lo[u] + hi[u]), 0.5 * (lo[v] + hi[v])
    out = []
    for p in points:
        q = list(p)
        s, t = p[u] - mid_u, p[v] - mid_v
        q[u] = mid_u + (radius - t) * math.sin(s / radius)
        q[v] = mid_v + radius - (radius - t) * math.cos(s / radius)
        out.append(q)
    return out


def transformed_copies(points, faces, rng, rotations, noise):
    lo, hi = box(points)
    diagonal = math.sqrt(sum((hi[a] - lo[a]) ** 2 for a in range(3)))
    copies = []
    for i in range(rotations):
        copies.append(("rotation", rotate(points, random_rotation(rng))))
    d = [rng.gauss(0, 1) for _ in range(3)]
    norm = math.sqrt(sum(c * c for c in d))
    copies.append(("translation", [[p[k] + diagonal * d[k] / norm for k in range(3)] for p in points]))
    copies.append(("scale 3.7", [[3.7 * c for c in p] for p in points]))
    normals = vertex_normals(points, faces)
    sigma = noise * diagonal
    noisy = []
    for p, n in zip(points, normals):
        e = rng.gauss(0, sigma)
        noisy.append([p[k] + e * n[k] for k in range(3)])
    copies.append(("noise %g" % noise, noisy))
    copies.append(("bend 30 deg", bend(points, math.radians(30))))
    return copies


def rand_error(a, b):
    n = len(a)
    if n < 2:
        return 0.0
    ca, cb, cab = {}, {}, {}
    for x, y in zip(a, b):
        ca[x] = ca.get(x, 0) + 1
        cb[y] = cb.get(y, 0) + 1
        cab[(x, y)] = cab.get((x, y), 0) + 1
    pairs = lambda m: m * (m - 1) / 2
    return (sum(map(pairs, ca.values())) + sum(map(pairs, cb.values())) - 2 * sum(map(pairs, cab.values()))) / pairs(n)


METHOD_FLAGS = {"poisson": [], "paper": ["--strategy", "paper"], "sdf": ["--method", "sdf"]}


def segment(tool, method, mesh, seg, extra=()):
    subprocess.run([tool, "--seg", seg] + METHOD_FLAGS[method] + list(extra) + [mesh], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(seg) as f:
        return [int(line) for line in f]


def one_mesh(args, index, path):
    rng = random.Random(args.seed * 100003 + index)
    points, faces = read_off(path)
    rows = []
    with tempfile.TemporaryDirectory() as work:
        copies = transformed_copies(points, faces, rng, args.rotations, args.noise)
        files = []
        for k, (name, pts) in enumerate(copies):
            f = os.path.join(work, "copy%d.off" % k)
            write_off(f, pts, faces)
            files.append((name, f))
        nearest = None
        if args.remesher:
            remeshed, mapping = os.path.join(work, "remeshed.off"), os.path.join(work, "nearest.txt")
            subprocess.run([args.remesher, path, remeshed, mapping], check=True, stdout=subprocess.DEVNULL)
            with open(mapping) as f:
                nearest = [int(line) for line in f]
        for method in args.methods:
            if method == "sdf" and index >= args.sdf_meshes:
                continue
            extra = args.tool_args.split() if method != "sdf" else []
            original = segment(args.tool, method, path, os.path.join(work, "original.seg"), extra)
            for name, f in files:
                labels = segment(args.tool, method, f, os.path.join(work, "copy.seg"), extra)
                rows.append((method, name, os.path.basename(path), rand_error(original, labels),
                             len(set(original)) == len(set(labels))))
            if nearest is not None:
                labels = segment(args.tool, method, remeshed, os.path.join(work, "copy.seg"), extra)
                rows.append((method, "remeshing", os.path.basename(path),
                             rand_error([original[g] for g in nearest], labels), len(set(original)) == len(set(labels))))
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("tool")
    parser.add_argument("meshes", nargs="+")
    parser.add_argument("--methods", default="poisson,paper,sdf")
    parser.add_argument("--rotations", type=int, default=3)
    parser.add_argument("--noise", type=float, default=0.001, help="sigma, a fraction of the box diagonal")
    parser.add_argument("--sdf-meshes", type=int, default=20)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--per-mesh", help="CSV of every comparison")
    parser.add_argument("--remesher", help="remesh_mesh (built with the benchmarks) for a remeshed copy")
    parser.add_argument("--tool-args", default="", help="more options for poisson and paper, e.g. '--no-refine'")
    args = parser.parse_args()
    args.methods = args.methods.split(",")
    for m in args.methods:
        if m not in METHOD_FLAGS:
            sys.exit("stability.py: unknown method " + m)
    meshes = []
    for m in args.meshes:
        if os.path.isdir(m):
            meshes += sorted((os.path.join(m, f) for f in os.listdir(m) if f.endswith(".off")),
                             key=lambda p: (len(os.path.basename(p)), p))
        else:
            meshes.append(m)
    rows = []
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        for done, r in enumerate(pool.map(lambda im: one_mesh(args, *im), enumerate(meshes)), 1):
            rows += r
            print("[%d/%d]" % (done, len(meshes)), file=sys.stderr)
    if args.per_mesh:
        with open(args.per_mesh, "w") as f:
            f.write("method,transformation,mesh,rand_error,same_part_count\n")
            for r in rows:
                f.write("%s,%s,%s,%.6f,%d\n" % r)
    print("| method | transformation | meshes | mean 1-RI | worst 1-RI | same part count |")
    print("|---|---|---:|---:|---:|---:|")
    for method in args.methods:
        names = []
        for r in rows:
            if r[0] == method and r[1] not in names:
                names.append(r[1])
        for name in names:
            sel = [r for r in rows if r[0] == method and r[1] == name]
            errors = [r[3] for r in sel]
            print("| %s | %s | %d | %.4f | %.4f | %.0f%% |" % (method, name, len(sel), sum(errors) / len(errors),
                                                          max(errors), 100.0 * sum(r[4] for r in sel) / len(sel)))


if __name__ == "__main__":
    main()
