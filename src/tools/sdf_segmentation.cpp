// SPDX-License-Identifier: GPL-3.0-or-later

#include <tools/sdf_segmentation.h>
#include <tools/stopwatch.h>

#include <CGAL/mesh_segmentation.h>

namespace tools {

Sdf_segmentation sdf_segmentation(Mesh& mesh, std::size_t number_of_clusters)
{
  using Face = Mesh::Face_index;
  Sdf_segmentation r;
  auto sdf = mesh.add_property_map<Face, double>("f:tools_sdf", 0.0).first;
  auto segment = mesh.add_property_map<Face, std::size_t>("f:tools_sdf_segment", 0).first;
  // What segmentation_via_sdf_values does, with its defaults, in its two stages.
  Stopwatch clock;
  CGAL::sdf_values(mesh, sdf);
  r.seconds_sdf_values = clock.seconds();
  clock.restart();
  r.parts = CGAL::segmentation_from_sdf_values(mesh, sdf, segment, number_of_clusters);
  r.seconds_segmentation = clock.seconds();
  r.labels.resize(mesh.number_of_faces());
  for(Face f : mesh.faces()) r.labels[f.idx()] = segment[f];
  mesh.remove_property_map(segment);
  mesh.remove_property_map(sdf);
  return r;
}

} // namespace tools
