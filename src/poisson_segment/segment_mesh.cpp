// SPDX-License-Identifier: GPL-3.0-or-later

#include "segment_mesh.h"

#include <tools/output_files.h>
#include <tools/per_face_files.h>
#include <tools/sdf_segmentation.h>
#include <tools/stopwatch.h>

#include <CGAL_ext/Poisson_segmentation/colours.h>
#include <CGAL_ext/poisson_segmentation.h>

#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include <algorithm>
#include <array>
#include <iterator>
#include <utility>
#include <vector>

#include <sys/resource.h>

namespace poisson_segment {

Mesh_result segment_mesh(const Options& o)
{
  const tools::Stopwatch clock;
  tools::Input_mesh in = o.mesh.empty() ? tools::generated_input_mesh() : tools::read_input_mesh(o.mesh, o.memory_limit());
  Mesh_result result;
  result.seconds_read = clock.seconds();
  using Face = tools::Mesh::Face_index;
  namespace P = CGAL_ext::parameters;
  const auto np = tools::named_parameters(o.parameters) | P::verbose(o.verbose);

  CGAL_ext::Poisson_segmentation_statistics& stats = result.statistics;
  std::vector<double> triangle_signature(in.mesh.number_of_faces(), 0.0);
  std::vector<std::size_t> triangle_label(in.mesh.number_of_faces(), 0);
  // The mesh's own signature only where an output holds it: a large mesh is decomposed on a
  // simplified copy, and the mesh's own would cost a voxelization of all its faces.
  const bool with_signature =
      o.signature_only || !o.signature_file.empty() || (!o.ply_file.empty() && o.method != "sdf");
  // A flat shape encloses nothing: the grid could still put voxel centres on its plane.
  const std::string flat = tools::flat_shape(in);
  if(!flat.empty()) throw std::runtime_error((o.mesh.empty() ? std::string("input") : o.mesh) + ": " + flat);
  result.faces = in.stand_in.size();
  result.vertices = in.points.size();
  // The file's own polygons and points are written back only by --ply, --obj and --parts-dir;
  // without those they go before the segmentation (a vector per face: 4 MB of PSB 305's peak).
  if(o.ply_file.empty() && o.obj_file.empty() && o.parts_dir.empty()) {
    std::vector<std::vector<std::size_t>>().swap(in.polygons);
    std::vector<tools::Point>().swap(in.points);
  }
  const bool poisson_labels = o.method != "sdf" && !o.signature_only;
  auto segment = [&](const auto& parameters) {
    auto label_map = in.mesh.add_property_map<Face, std::size_t>("f:poisson_label", 0).first;
    result.parts = CGAL_ext::poisson_segmentation(
        in.mesh, label_map,
        parameters | P::segmentation_hierarchy(&result.hierarchy) | P::segmentation_statistics(&stats));
    for(Face f : in.mesh.faces()) triangle_label[f.idx()] = label_map[f];
  };
  if(with_signature) {
    auto signature_map = in.mesh.add_property_map<Face, double>("f:poisson_signature", 0.0).first;
    if(poisson_labels)
      segment(np | P::signature_map(signature_map));
    else
      CGAL_ext::poisson_shape_signature(in.mesh, signature_map, np | P::statistics(&stats.signature));
    for(Face f : in.mesh.faces()) triangle_signature[f.idx()] = signature_map[f];
  } else if(poisson_labels) {
    segment(np);
  }
  if(o.method == "sdf" && !o.signature_only) {
    tools::Sdf_segmentation sdf = tools::sdf_segmentation(in.mesh);
    result.parts = sdf.parts;
    result.seconds_sdf_values = sdf.seconds_sdf_values;
    result.seconds_sdf_segmentation = sdf.seconds_segmentation;
    triangle_label = std::move(sdf.labels);
  }

  const std::vector<double> signature = tools::per_input_face_mean(in, triangle_signature);
  const std::vector<std::size_t> label = tools::per_input_face_label(in, triangle_label);
  result.max_signature = !with_signature  ? stats.signature.max_signature
                         : signature.empty() ? 0.0
                                             : *std::max_element(signature.begin(), signature.end());

  const tools::Stopwatch write_clock;
  tools::Output_files files;
  if(!o.signature_file.empty()) tools::stage_signature(files, o.signature_file, signature);
  if(!o.seg_file.empty() && !o.signature_only) tools::stage_segmentation(files, o.seg_file, label);
  if(!o.hierarchy_file.empty() && !o.signature_only) {
    if(result.hierarchy.empty()) // SDF: one level, no cuts to report
      for(std::size_t l = 0; l < result.parts; ++l) {
        CGAL_ext::Segmented_part part;
        part.label = l;
        result.hierarchy.push_back(part);
      }
    tools::stage_hierarchy(files, o.hierarchy_file, result.hierarchy, label);
  }
  if(!o.ply_file.empty()) {
    std::vector<std::array<unsigned char, 3>> colour(signature.size());
    for(std::size_t f = 0; f < signature.size(); ++f)
      colour[f] = o.signature_only ? CGAL_ext::heat_colour(result.max_signature > 0 ? signature[f] / result.max_signature : 0)
                                   : CGAL_ext::label_colour(label[f]);
    tools::stage_ply(files, o.ply_file, in, colour, o.signature_only ? nullptr : &label,
                     with_signature ? &signature : nullptr);
  }
  if(!o.obj_file.empty() && !o.signature_only) tools::stage_obj_with_groups(files, o.obj_file, in, label);
  if(!o.parts_dir.empty() && !o.signature_only) {
    tools::stage_parts(files, o.parts_dir, in, label);
  }
  files.commit();
  result.seconds_write = write_clock.seconds();
  result.seconds_total = clock.seconds();
  if(o.check) {
    std::vector<std::pair<Face, Face>> pairs;
    CGAL::Polygon_mesh_processing::self_intersections(in.mesh, std::back_inserter(pairs));
    result.self_intersections = pairs.size();
  }
  result.triangles = in.mesh.number_of_faces();
  result.repairs = in.repairs;
  rusage usage{};
  if(getrusage(RUSAGE_SELF, &usage) == 0) result.peak_memory_mb = usage.ru_maxrss / 1024.0; // kilobytes on Linux
  return result;
}

} // namespace poisson_segment
