// SPDX-License-Identifier: GPL-3.0-or-later
// Kept so that code written against the first layout still compiles: voxelize() is an entry
// point over the engine, now <CGAL_ext/voxelize.h> beside poisson_shape_signature.h.

#ifndef CGAL_EXT_POISSON_SEGMENTATION_VOXELIZE_H
#define CGAL_EXT_POISSON_SEGMENTATION_VOXELIZE_H

#include <CGAL_ext/voxelize.h>

#endif // CGAL_EXT_POISSON_SEGMENTATION_VOXELIZE_H
