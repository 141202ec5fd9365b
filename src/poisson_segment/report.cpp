// SPDX-License-Identifier: GPL-3.0-or-later

#include "report.h"

#include <cmath>
#include <ostream>
#include <sstream>
#include <vector>

namespace poisson_segment {

std::string mesh_name(const Options& o) { return o.mesh.empty() ? std::string("generated shape") : o.mesh; }

tools::Json_object json_report(const Options& o, const Mesh_result& r)
{
  const auto& sig = r.statistics.signature;
  const auto& stats = r.statistics;
  // The values in force, as the library reports them.
  const bool segmented = o.method != "sdf" && !o.signature_only; // poisson_segmentation() ran
  tools::Json_object j;
  j.add("mesh", o.mesh.empty() ? "generated:torso+5 limbs" : o.mesh)
      .add("faces", r.faces)
      .add("triangles", r.triangles)
      .add("vertices", r.vertices)
      .add("method", o.signature_only ? "signature" : o.method);
  if(!o.signature_only) j.add("parts", r.parts);
  if(o.method == "poisson" && !o.signature_only)
    j.add("strategy", tools::spelling("decomposition_strategy", static_cast<int>(stats.strategy)))
        .add("components", stats.components)
        .add("decomposition_steps", stats.decomposition_steps)
        .add("max_depth", stats.max_depth)
        .add("levels", stats.levels)
        .add("consensus_grids", static_cast<int>(stats.consensus_grids))
        .add("consensus_resolution", stats.consensus_resolution)
        .add("consensus_spread", stats.consensus_spread)
        .add("simplified_faces", stats.simplified_faces)
        .add("crease_denoising_steps", stats.crease_denoising_steps);
  j.add("resolution", segmented ? stats.voxel_resolution : sig.resolution)
      .add("grid", std::vector<int>(sig.grid_size, sig.grid_size + 3))
      .add("voxel_size", sig.voxel_size)
      .add("inside_voxels", sig.inside_voxels)
      .add("voxelizer", tools::spelling("voxelizer", static_cast<int>(sig.voxelizer)))
      .add("solver", tools::spelling("poisson_solver", static_cast<int>(sig.solver)))
      .add("solver_iterations", sig.solver_iterations)
      .add("solver_relative_residual", sig.solver_relative_residual)
      .add("ring", sig.ring)
      .add("principal_frame", sig.principal_frame)
      .add("interpolated_signature", sig.interpolated_signature)
      .add("surface_boundary", sig.surface_boundary)
      .add("threads", sig.threads)
      .add("max_signature", r.max_signature)
      .add("max_potential", sig.max_potential)
      .add("zero_signature_faces", sig.zero_signature_faces)
      .add("holes_closed", sig.holes_closed)
      .add("border_edges", sig.border_edges)
      .add("estimated_memory_bytes", static_cast<long long>(sig.estimated_bytes))
      .add("peak_memory_mb", r.peak_memory_mb);
  tools::Json_object repairs;
  repairs.add("merged_points", r.repairs.merged_points)
      .add("polygons_triangulated", r.repairs.polygons_split)
      .add("degenerate_faces", r.repairs.degenerate_faces)
      .add("duplicate_faces", r.repairs.duplicate_faces)
      .add("non_manifold_points_split", r.repairs.points_split)
      .add("reoriented", r.repairs.reoriented);
  j.add("repairs", repairs);
  if(o.check) j.add("self_intersections", r.self_intersections);
  tools::Json_object seconds;
  seconds.add("total", r.seconds_total)
      .add("read", r.seconds_read)
      .add("voxelize", sig.seconds_voxelize)
      .add("solve", sig.seconds_solve)
      .add("signature", sig.seconds_signature)
      .add("dual_graph", stats.seconds_dual_graph)
      .add("decomposition", stats.seconds_decomposition)
      .add("refinement", stats.seconds_refinement)
      .add("consensus", stats.seconds_consensus)
      .add("simplification", stats.seconds_simplification);
  if(o.method == "sdf") seconds.add("sdf_values", r.seconds_sdf_values).add("sdf_segmentation", r.seconds_sdf_segmentation);
  seconds.add("write", r.seconds_write);
  return j.add("seconds", seconds);
}

std::string text_report(const Options& o, const Mesh_result& r)
{
  std::ostringstream t;
  t << (o.mesh.empty() ? std::string("generated torso with 5 limbs") : o.mesh) << ": " << r.faces << " faces, ";
  if(o.signature_only)
    t << r.statistics.signature.inside_voxels << " inside voxels, signature in [0, " << r.max_signature << "]";
  else
    t << r.parts << " parts (" << o.method << ")";
  t << ", " << r.seconds_total << " s";
  return t.str();
}

void print_notes(const Options& o, const Mesh_result& r, std::ostream& out)
{
  const std::string name = mesh_name(o);
  const auto& sig = r.statistics.signature;
  auto note = [&](std::size_t count, const std::string& what) {
    if(count > 0) out << "poisson_segment: note: " << name << ": " << count << ' ' << what << '\n';
  };
  note(r.repairs.merged_points, "vertices at the position of another merged");
  note(r.repairs.degenerate_faces, "faces with fewer than 3 distinct vertices dropped (labelled as a neighbour)");
  note(r.repairs.duplicate_faces, "duplicate faces dropped (labelled as their twin)");
  note(r.repairs.points_split, "vertices split where the surface is not manifold");
  note(sig.holes_closed, "holes closed for the inside test");
  note(r.self_intersections, "pairs of faces intersect (their overlap counts as inside)");
  // U of a ball of r voxels peaks at r^2/6: under 0.75, nothing is 5 voxels across (the
  // thinnest PSB meshes, glasses, reach 0.8 at the default resolution).
  if(sig.inside_voxels > 0 && sig.max_potential < 0.75)
    out << "poisson_segment: warning: " << name << ": the shape is at most "
              << static_cast<int>(std::ceil(2 * std::sqrt(6 * sig.max_potential) - 1e-9))
              << " voxels across at its thickest, too few for a meaningful signature; raise --resolution\n";
  if(sig.zero_signature_faces * 100 > r.triangles)
    out << "poisson_segment: warning: " << name << ": " << sig.zero_signature_faces << " of " << r.triangles
              << " faces are thinner than a voxel (signature 0); raise --resolution\n";
}

} // namespace poisson_segment
