// SPDX-License-Identifier: GPL-3.0-or-later
// The tools' input mesh: a file read through the checked readers, repaired, triangulated into a
// Surface_mesh, and the way back from its triangles to the file's faces.

#ifndef CGAL_EXT_TOOLS_INPUT_MESH_H
#define CGAL_EXT_TOOLS_INPUT_MESH_H

#include <tools/mesh_readers.h>

#include <CGAL/Surface_mesh.h>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace tools {

using Mesh = CGAL::Surface_mesh<Point>;

/// What reading a file repaired, for the tool's report.
struct Input_repairs
{
  std::size_t merged_points = 0;    ///< vertices at the coordinates of an earlier one, merged
  std::size_t polygons_split = 0;   ///< faces of more than 3 vertices, triangulated
  std::size_t degenerate_faces = 0; ///< faces of fewer than 3 distinct vertices, dropped
  std::size_t duplicate_faces = 0;  ///< faces on the vertices of an earlier face, dropped
  bool reoriented = false;          ///< the soup needed orient_polygon_soup (non-manifold or inconsistent)
  std::size_t points_split = 0;     ///< vertices duplicated by it at non-manifold vertices and edges
};

/// A mesh as read from a file, triangulated: triangle t of `mesh` comes from input face
/// `input_face[t]`, so per-face outputs can be written in the input file's face order. An input
/// face that gave no triangle (degenerate, or a duplicate of an earlier face) takes the outputs
/// of triangle `stand_in[f]`.
struct Input_mesh
{
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons; // as in the file
  Mesh mesh;
  std::vector<std::size_t> input_face;
  std::vector<std::size_t> stand_in; // per input face (its size is their count); meaningful where it gave no triangle
  Input_repairs repairs;
};

/// The triangles of a polygon soup, in order, with what reading them repaired: vertices with
/// equal coordinates merged, polygons fanned into triangles, repeated vertices removed, faces
/// with fewer than 3 distinct vertices and repeats of an earlier face dropped. Throws
/// std::runtime_error for an empty soup, non-finite coordinates or out-of-range indices.
std::vector<std::array<std::size_t, 3>> triangulate_soup(Input_mesh& in, const std::string& name);

/// Whether `triangles` (three distinct vertices each, all below `points`) form a polygon mesh as
/// `CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh` decides it: no oriented edge
/// twice, and around every vertex one fan of triangles (closed or open). Sorts each vertex's
/// corners instead of filling a tree of all edges: about 20 times faster on large meshes.
bool is_triangle_soup_a_polygon_mesh(const std::vector<std::array<std::size_t, 3>>& triangles, std::size_t points);

/// Builds `in.mesh` from the triangles; orients the soup first when it is not a polygon mesh.
void build_mesh(Input_mesh& in, std::vector<std::array<std::size_t, 3>>& triangles, const std::string& name);

/// Reads OFF, OBJ, PLY or STL (by extension, each also as .gz) through the checked readers; throws std::runtime_error with a
/// one-line reason on a missing, unreadable, empty or invalid file, and on one whose bytes (decompressed) would pass
/// `memory_limit` (0: the library's default, 3/4 of the physical memory), which a `.gz` is refused by before it is inflated
/// when its declared size passes it, else as soon as what it inflated does.
Input_mesh read_input_mesh(const std::string& path, double memory_limit = 0);

/// The format of `path` by its extension, in lower case ("off", "obj", "ply" or "stl"), or ""
/// for any other file; a ".gz" after the extension is the file compressed ("mesh.off.gz": "off").
std::string mesh_format(const std::string& path);

/// Why the input can hold no volume when its points are coincident, collinear or coplanar (to
/// the precision of their spread), or "" when they span space.
std::string flat_shape(const Input_mesh& in);

/// The file name without its folder, ".gz" and the format's extension ("a/mesh.off.gz": "mesh").
std::string mesh_name(const std::string& path);

/// The tool's input when given no file: a generated torso with five limbs, its parts known.
Input_mesh generated_input_mesh();

/// Per-triangle values of `in.mesh` back on the input's faces: the mean over a face's triangles.
std::vector<double> per_input_face_mean(const Input_mesh& in, const std::vector<double>& value);

/// Per-triangle labels back on the input's faces: the label most of a face's triangles have
/// (the lowest on ties); a face that gave no triangle takes its stand-in's.
std::vector<std::size_t> per_input_face_label(const Input_mesh& in, const std::vector<std::size_t>& label);

/// The area of each input face (the sum over its triangles).
std::vector<double> input_face_areas(const Input_mesh& in);

} // namespace tools

#endif // CGAL_EXT_TOOLS_INPUT_MESH_H
