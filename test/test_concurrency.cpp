// SPDX-License-Identifier: GPL-3.0-or-later
// Concurrent calls: the library keeps no state between calls and writes nothing into the mesh,
// so segmentations run on several threads at once (different meshes, and one mesh shared read
// only) give the labels of serial calls. scripts/sanitize runs this file under ThreadSanitizer.

#include "test_support.h"

#include <CGAL_ext/poisson_segmentation.h>

#include <CGAL/property_map.h>

#include <cstddef>
#include <exception>
#include <string>
#include <thread>
#include <vector>

namespace {

using test_support::Mesh;

// The labels of one call on `mesh`, written into a vector of the call's own, by face index.
std::vector<std::size_t> labels_of(const Mesh& mesh, int threads)
{
  std::vector<std::size_t> label(mesh.number_of_faces());
  CGAL_ext::poisson_segmentation(mesh, CGAL::make_property_map(label), CGAL_ext::parameters::threads(threads));
  return label;
}

// The meshes: CGAL's samples where libcgal-demo is installed, generated shapes otherwise.
std::vector<Mesh> concurrency_meshes()
{
  std::vector<Mesh> meshes;
  for(const std::string name : {"elephant.off", "dino.off", "camel.off", "bull.off"}) {
    Mesh m;
    if(test_support::read_sample_mesh(name, m)) meshes.push_back(std::move(m));
  }
  if(meshes.size() < 4) {
    meshes.clear();
    for(int limbs : {3, 4, 5, 6})
      meshes.push_back(test_support::to_mesh(
          tools::make_articulated_shape_mesh(tools::make_standard_articulated_shape(limbs), 0.08)));
  }
  return meshes;
}

} // namespace

TEST(Concurrency, EightCallsOnFourThreadsGiveTheSerialLabels)
{
  const std::vector<Mesh> meshes = concurrency_meshes();
  std::vector<std::vector<std::size_t>> serial;
  for(const Mesh& m : meshes) serial.push_back(labels_of(m, 1));

  // Each mesh twice, four threads at once, each call with two threads of its own.
  const std::size_t calls = 2 * meshes.size();
  std::vector<std::vector<std::size_t>> concurrent(calls);
  std::vector<std::string> failure(calls);
  std::vector<std::thread> workers;
  for(std::size_t w = 0; w < 4; ++w)
    workers.emplace_back([&, w]() {
      for(std::size_t c = w; c < calls; c += 4) {
        try {
          concurrent[c] = labels_of(meshes[c % meshes.size()], 2);
        } catch(const std::exception& e) {
          failure[c] = e.what();
        }
      }
    });
  for(std::thread& t : workers) t.join();
  for(std::size_t c = 0; c < calls; ++c) {
    EXPECT_EQ(failure[c], "") << "call " << c;
    EXPECT_EQ(concurrent[c], serial[c % meshes.size()]) << "call " << c << " on mesh " << c % meshes.size();
  }
}

TEST(Concurrency, OneMeshReadByFourThreadsAtOnce)
{
  const std::vector<Mesh> meshes = concurrency_meshes();
  const Mesh& shared = meshes.front();
  const std::vector<std::size_t> serial = labels_of(shared, 1);
  std::vector<std::vector<std::size_t>> concurrent(4);
  std::vector<std::thread> workers;
  for(std::size_t w = 0; w < concurrent.size(); ++w)
    workers.emplace_back([&, w]() { concurrent[w] = labels_of(shared, 1); });
  for(std::thread& t : workers) t.join();
  for(std::size_t w = 0; w < concurrent.size(); ++w) EXPECT_EQ(concurrent[w], serial) << "thread " << w;
}
