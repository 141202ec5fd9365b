// SPDX-License-Identifier: GPL-3.0-or-later
// Per-face files of the tools, in the input's face order: the benchmark's .seg (one label per
// line), the signature (.sig, one value per line), the hierarchy (JSON), the mesh with its parts
// (PLY with colours and face properties, OBJ with groups) and each part as its own mesh.

#ifndef CGAL_EXT_TOOLS_PER_FACE_FILES_H
#define CGAL_EXT_TOOLS_PER_FACE_FILES_H

#include <tools/input_mesh.h>
#include <tools/output_files.h>

#include <CGAL_ext/Poisson_segmentation/statistics.h>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace tools {

/// Reads a segmentation in the benchmark's .seg format: one 0-based label per line, `faces` of
/// them; throws std::runtime_error with the reason otherwise.
std::vector<std::size_t> read_segmentation(const std::string& path, std::size_t faces);

/// A .seg file of `labels`, staged in `files`.
void stage_segmentation(Output_files& files, const std::string& path, const std::vector<std::size_t>& labels);

/// A signature file of `values` (10 significant digits), staged in `files`.
void stage_signature(Output_files& files, const std::string& path, const std::vector<double>& values);

/// The hierarchy of parts as JSON, staged in `files`: {"levels": L, "parts": [...]}, one part
/// per line and label, {"label", "parent" (-1 at level 1), "level", "w_diff", "faces": the
/// input faces with this very label}; a part of level L stands for its faces and its
/// descendants'. `labels` are the per-input-face labels.
void stage_hierarchy(Output_files& files, const std::string& path, const std::vector<CGAL_ext::Segmented_part>& parts,
                     const std::vector<std::size_t>& labels);

/// An ASCII PLY of the input polygons with one colour per face, staged in `files`; with
/// `parts`, an int face property `part` (the label), with `quality`, a float face property
/// `quality` (the signature: MeshLab reads it as the face quality). Null pointers leave them out.
void stage_ply(Output_files& files, const std::string& path, const Input_mesh& in,
               const std::vector<std::array<unsigned char, 3>>& colour, const std::vector<std::size_t>* parts,
               const std::vector<double>* quality);

/// A Wavefront OBJ of the input polygons, faces in the input's order, with a group `part_L`
/// starting wherever the label changes to L (`g part_L`), staged in `files`.
void stage_obj_with_groups(Output_files& files, const std::string& path, const Input_mesh& in,
                           const std::vector<std::size_t>& labels);

/// Each part as a mesh of its own, `folder/part_L.off` for every label L of `labels` (its input
/// faces in their order, its vertices only), staged in `files`; `folder` is created.
void stage_parts(Output_files& files, const std::string& folder, const Input_mesh& in,
                 const std::vector<std::size_t>& labels);

} // namespace tools

#endif // CGAL_EXT_TOOLS_PER_FACE_FILES_H
