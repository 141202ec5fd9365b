// SPDX-License-Identifier: GPL-3.0-or-later
// psb_evaluate: scores a segmentation against reference segmentations with the Princeton
// Segmentation Benchmark's metrics and prints one JSON object.

#include <tools/input_mesh.h>
#include <tools/json_writer.h>
#include <tools/per_face_files.h>

#include <CGAL_ext/Segmentation_evaluation/segmentation_metrics.h>

#include <iostream>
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
    std::vector<std::vector<std::size_t>> references;
    for(int i = 3; i < argc; ++i) references.push_back(tools::read_segmentation(argv[i], faces));
    // Scores by input face; the cut discrepancy runs on the triangulated mesh.
    const CGAL_ext::Segmentation_scores mean =
        CGAL_ext::mean_over_references(in.mesh, prediction, references, tools::input_face_areas(in), in.input_face);
    std::cout << tools::Json_object(8)
                     .add("rand_error", mean.rand_error)
                     .add("hamming", mean.hamming)
                     .add("hamming_rm", mean.hamming_rm)
                     .add("hamming_rf", mean.hamming_rf)
                     .add("gce", mean.gce)
                     .add("lce", mean.lce)
                     .add("cut_discrepancy", mean.cut_discrepancy)
                     .add("faces", faces)
                     .add("parts", CGAL_ext::number_of_parts(prediction))
                     .add("references", references.size())
                     .str()
              << '\n';
  } catch(const std::exception& e) {
    std::cerr << "psb_evaluate: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
