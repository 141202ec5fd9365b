#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Writes a copy of an unpacked Princeton Segmentation Benchmark with every triangle split in
four at its edges' midpoints (the surface unchanged, four times the faces), and each human
segmentation's label repeated for the four faces of each face, so that psb_benchmark scores
the copy as it scores the original:

    benchmark/subdivided_psb.py build/psb-data ../shared/data/psb/MANIFEST.tsv build/psb-subdivided
    build/bin/psb_benchmark --psb build/psb-subdivided --methods poisson --jobs 2

(the first argument is psb_benchmark's --cache folder: <id>.off and Benchmark/<id>/<id>_<k>.seg)."""

import os
import sys


def read_off(path):
    with open(path) as f:
        words = f.read().split()
    if words[0] != "OFF":
        raise ValueError(path + ": not an OFF file")
    nv, nf = int(words[1]), int(words[2])
    at = 4
    points = [tuple(words[at + 3 * i: at + 3 * i + 3]) for i in range(nv)]
    at += 3 * nv
    faces = []
    for _ in range(nf):
        k = int(words[at])
        faces.append([int(w) for w in words[at + 1: at + 1 + k]])
        at += 1 + k
    return points, faces


def subdivide(points, faces):
    """Each triangle (a, b, c) becomes (a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca), in
    that order, so that face 4f + i lies on face f."""
    coords = [tuple(float(x) for x in p) for p in points]
    out_points = [" ".join(p) for p in points]
    midpoint = {}

    def mid(u, v):
        key = (min(u, v), max(u, v))
        if key not in midpoint:
            midpoint[key] = len(out_points)
            out_points.append(" ".join(repr((coords[u][i] + coords[v][i]) / 2) for i in range(3)))
        return midpoint[key]

    out_faces = []
    for f in faces:
        if len(f) != 3:
            raise ValueError("a face with %d corners" % len(f))
        a, b, c = f
        ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
        out_faces += [(a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca)]
    return out_points, out_faces


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    source, manifest, target = sys.argv[1:]
    os.makedirs(os.path.join(target, "Benchmark"), exist_ok=True)
    rows = [line.rstrip("\n").split("\t") for line in open(manifest)]
    header, rows = rows[0], rows[1:]
    vertices_column, faces_column = header.index("n_vertices"), header.index("n_faces")
    with open(os.path.join(target, "MANIFEST.tsv"), "w") as out:
        out.write("\t".join(header) + "\n")
        for row in rows:
            model = row[0]
            points, faces = subdivide(*read_off(os.path.join(source, model + ".off")))
            with open(os.path.join(target, model + ".off"), "w") as f:
                f.write("OFF\n%d %d 0\n" % (len(points), len(faces)))
                f.write("\n".join(points) + "\n")
                f.write("\n".join("3 %d %d %d" % t for t in faces) + "\n")
            seg_dir = os.path.join(source, "Benchmark", model)
            os.makedirs(os.path.join(target, "Benchmark", model), exist_ok=True)
            for name in sorted(os.listdir(seg_dir)):
                labels = open(os.path.join(seg_dir, name)).read().split()
                with open(os.path.join(target, "Benchmark", model, name), "w") as f:
                    f.write("".join((label + "\n") * 4 for label in labels))
            row = list(row)
            row[vertices_column], row[faces_column] = str(len(points)), str(len(faces))
            out.write("\t".join(row[:len(header) - 1]) + "\t\n")
            print(model, len(faces), "faces", flush=True)


if __name__ == "__main__":
    main()
