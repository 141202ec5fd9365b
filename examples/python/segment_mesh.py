#!/usr/bin/env python3
"""Segments a mesh from Python: NumPy arrays in, one label per face out.

  segment_mesh.py MESH [OUT.seg]

The arrays could come from anywhere (trimesh, Open3D, libigl); here they are read from a file."""
import sys

import numpy as np
import poisson_segmentation as ps

vertices, faces = ps.read(sys.argv[1])          # (n, 3) float64, (m, 3) int64 (or polygons)
labels, parts, stats = ps.segment(vertices, faces, return_hierarchy=True, return_statistics=True)
print(f"{sys.argv[1]}: {len(labels)} faces, {labels.max() + 1} parts, {stats['levels']} levels, "
      f"{stats['signature']['inside_voxels']} inside voxels")
for p in parts:
    print(f"  part {p['label']}: level {p['level']}, parent {p['parent']}, {len(p['faces'])} faces, w_diff {p['w_diff']:.3f}")
w = ps.signature(vertices, faces)               # the Poisson signature per face
print(f"signature in [{w.min():.3g}, {w.max():.3g}]")
if len(sys.argv) > 2:
    np.savetxt(sys.argv[2], labels, fmt="%d")    # the PSB .seg format, as poisson_segment --seg
