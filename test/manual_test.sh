#!/usr/bin/env bash
# The manual builds (Doxygen, the `doc` target), shows its figures, documents every named
# parameter of the public functions, and lists the tool's options as its --help does. Usage: manual_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1
source=$2
cmake --build "$build" --target doc >/dev/null
html="$build/doc/html"
fail=0
for figure in "$source"/doc/figures/*.png; do
  name=$(basename "$figure")
  grep -q "$name" "$html/index.html" || { echo "FAIL: $name not in the user manual"; fail=1; }
  test -s "$html/$name" || { echo "FAIL: $name not copied into the manual"; fail=1; }
done
reference="$html/group__PkgPoissonSegmentationRef.html"
for p in voxel_resolution voxelizer poisson_solver solver_tolerance signature_ring principal_frame interpolated_signature surface_boundary \
         maximum_voxels close_holes \
         memory_limit verbose statistics segmentation_method decomposition_strategy exit_threshold \
         core_face_selection peak_face_rule stump_boundary_ratio max_depth part_exit_threshold segmentation_hierarchy core_region_slack consensus_grids cut_window concave_cut_share \
         min_part_size max_part_fraction refine_boundaries coarse_faces \
         refinement_band refinement_convex_weight refinement_edge_length_weighting refinement_denoised_creases denoised_geodesics gorelick_fraction \
         segmentation_statistics signature_map decomposition_log vertex_point_map; do
  grep -q "<code>[^<]*\b$p\b" "$reference" || { echo "FAIL: named parameter $p not in the reference"; fail=1; }
done
for f in "segment(vertices, faces" "signature(vertices, faces" "read(path)" return_hierarchy ValueError; do
  grep -qF "$f" "$html/index.html" || { echo "FAIL: the Python API's $f not in the manual"; fail=1; }
done
for f in poisson_segmentation poisson_shape_signature voxelize; do
  grep -q "$f" "$reference" || { echo "FAIL: $f not in the reference"; fail=1; }
done
# The tool's option list in the manual is its --help, word for word.
documented=$(awk '/^## poisson_segment/ {section = 1} section && /^```/ {if(inside) exit; inside = 1; next} inside' "$source/doc/tool.md")
if [ "$documented" != "$("$build/bin/poisson_segment" --help)" ]; then
  echo "FAIL: doc/tool.md's option list is not poisson_segment --help:"
  diff <(echo "$documented") <("$build/bin/poisson_segment" --help) | head -20 || true
  fail=1
fi
[ "$fail" -eq 0 ] && echo "manual: $(ls "$source"/doc/figures/*.png | wc -l) figures, every named parameter documented, the tool's --help"
exit "$fail"
