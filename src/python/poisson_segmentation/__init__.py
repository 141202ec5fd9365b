# SPDX-License-Identifier: GPL-3.0-or-later
"""3D mesh segmentation by the Poisson equation (Pan, Chen and Liu 2009), from the CGAL_ext package.

segment, signature, read, defaults and part_colour are the compiled module's (see their help);
`python3 -m poisson_segmentation.batch` segments many meshes, on a Dask cluster or on this
machine (the module poisson_segmentation.batch)."""
from ._native import __version__, defaults, part_colour, read, segment, signature

__all__ = ["defaults", "part_colour", "read", "segment", "signature"]
