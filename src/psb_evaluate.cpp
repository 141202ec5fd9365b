// SPDX-License-Identifier: GPL-3.0-or-later
// psb_evaluate: scores a segmentation against reference segmentations with the Princeton
// Segmentation Benchmark's metrics and prints one JSON object.

#include "mesh_io.h"

#include <CGAL_ext/Poisson_segmentation/segmentation_metrics.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

const char* const usage_text =
    "usage: psb_evaluate MESH PRED.seg GT.seg [GT.seg ...]\n"
    "\n"
    "Scores PRED against each GT with the benchmark's metrics and prints one JSON object:\n"
    "rand_error, hamming, hamming_rm, hamming_rf, gce, lce, cut_discrepancy (each the mean over\n"
    "the given GT files; cut_discrepancy over those where it is defined, null if none), faces,\n"
    "parts (of PRED) and references. A .seg file has one 0-based label per line, one line per face\n"
    "of MESH in file order. Exit status: 0 success, 1 unreadable or mismatched input, 2 usage error.\n";

std::string number(double v)
{
  if(!std::isfinite(v)) return "null";
  std::ostringstream s;
  s.precision(8);
  s << v;
  return s.str();
}

} // namespace

int main(int argc, char** argv)
{
  if(argc == 2 && std::string(argv[1]) == "--help") {
    std::cout << usage_text;
    return 0;
  }
  if(argc < 4) {
    std::cerr << "psb_evaluate: needs a mesh, a segmentation and at least one reference\n" << usage_text;
    return 2;
  }
  try {
    const tools::Input_mesh in = tools::read_input_mesh(argv[1]);
    const std::size_t faces = in.polygons.size();
    const std::vector<std::size_t> prediction = tools::read_segmentation(argv[2], faces);
    // Areas by input face; the cut discrepancy runs on the triangulated mesh.
    const std::vector<double> triangle_area = CGAL_ext::face_areas(in.mesh);
    std::vector<double> area(faces, 0.0);
    for(std::size_t t = 0; t < triangle_area.size(); ++t) area[in.input_face[t]] += triangle_area[t];
    auto per_triangle = [&](const std::vector<std::size_t>& labels) {
      std::vector<std::size_t> r(in.input_face.size());
      for(std::size_t t = 0; t < r.size(); ++t) r[t] = labels[in.input_face[t]];
      return r;
    };
    const std::vector<std::size_t> prediction_triangles = per_triangle(prediction);

    CGAL_ext::Segmentation_scores mean;
    double cd_sum = 0;
    int cd_count = 0;
    const int references = argc - 3;
    for(int i = 3; i < argc; ++i) {
      const std::vector<std::size_t> reference = tools::read_segmentation(argv[i], faces);
      CGAL_ext::Segmentation_scores s;
      s.rand_error = CGAL_ext::rand_index_error(prediction, reference);
      s.hamming = CGAL_ext::hamming_distance(prediction, reference, area, s.hamming_rm, s.hamming_rf);
      CGAL_ext::consistency_errors(prediction, reference, s.gce, s.lce);
      const double cd = CGAL_ext::cut_discrepancy(in.mesh, prediction_triangles, per_triangle(reference));
      mean.rand_error += s.rand_error / references;
      mean.hamming += s.hamming / references;
      mean.hamming_rm += s.hamming_rm / references;
      mean.hamming_rf += s.hamming_rf / references;
      mean.gce += s.gce / references;
      mean.lce += s.lce / references;
      if(std::isfinite(cd)) {
        cd_sum += cd;
        ++cd_count;
      }
    }
    std::vector<std::size_t> compact;
    const std::size_t parts = CGAL_ext::internal::compact_labels(prediction, compact);
    std::cout << "{\"rand_error\": " << number(mean.rand_error) << ", \"hamming\": " << number(mean.hamming)
              << ", \"hamming_rm\": " << number(mean.hamming_rm) << ", \"hamming_rf\": " << number(mean.hamming_rf)
              << ", \"gce\": " << number(mean.gce) << ", \"lce\": " << number(mean.lce)
              << ", \"cut_discrepancy\": " << number(cd_count ? cd_sum / cd_count : std::nan(""))
              << ", \"faces\": " << faces << ", \"parts\": " << parts << ", \"references\": " << references << "}\n";
  } catch(const std::exception& e) {
    std::cerr << "psb_evaluate: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
