// SPDX-License-Identifier: GPL-3.0-or-later
// Google Benchmark of each stage of the signature at resolutions 64, 128 and 256 on CGAL's
// sample meshes: the three voxelizers, the three solvers (with their peak heap), the signature.
//
//   bench_stages [--benchmark_filter=...]      (meshes from $MESH_DIR or the build's data/meshes)

#include <tools/parameter_options.h>

#include <CGAL_ext/Poisson_segmentation/internal/face_signature.h>
#include <CGAL_ext/Poisson_segmentation/poisson_solver.h>
#include <CGAL_ext/voxelize.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <benchmark/benchmark.h>
#include <malloc.h>

#include <atomic>
#include <cstdlib>
#include <iostream>
#include <map>
#include <new>
#include <string>
#include <vector>

// Heap accounting: the live and the peak number of bytes allocated through operator new.
static std::atomic<std::size_t> live_bytes{0}, peak_bytes{0};
void* operator new(std::size_t n)
{
  void* p = std::malloc(n == 0 ? 1 : n);
  if(!p) throw std::bad_alloc();
  const std::size_t now = live_bytes += malloc_usable_size(p);
  std::size_t peak = peak_bytes.load();
  while(now > peak && !peak_bytes.compare_exchange_weak(peak, now)) {}
  return p;
}
void operator delete(void* p) noexcept
{
  if(p) live_bytes -= malloc_usable_size(p);
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept { operator delete(p); }

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace P = CGAL_ext::parameters;

std::string mesh_dir()
{
  if(const char* env = std::getenv("MESH_DIR")) return env;
  return CGAL_EXT_SAMPLE_MESH_DIR;
}

const Mesh& mesh(const std::string& name)
{
  static std::map<std::string, Mesh> cache;
  auto it = cache.find(name);
  if(it == cache.end()) {
    Mesh m;
    if(!CGAL::IO::read_polygon_mesh(mesh_dir() + "/" + name, m)) std::cerr << "cannot read " << name << '\n';
    it = cache.emplace(name, std::move(m)).first;
  }
  return it->second;
}

void voxelize(benchmark::State& state, std::string name, CGAL_ext::Voxelizer method)
{
  const Mesh& m = mesh(name);
  const int resolution = static_cast<int>(state.range(0));
  std::size_t inside = 0;
  for(auto _ : state) {
    const auto g = CGAL_ext::voxelize(m, P::experimental::voxelizer(method) | P::voxel_resolution(resolution));
    inside = g.number_of_inside_voxels();
    benchmark::DoNotOptimize(inside);
  }
  state.counters["faces"] = static_cast<double>(m.number_of_faces());
  state.counters["inside_voxels"] = static_cast<double>(inside);
}

void solve(benchmark::State& state, std::string name, CGAL_ext::Poisson_solver solver)
{
  const auto g = CGAL_ext::voxelize(mesh(name), P::voxel_resolution(static_cast<int>(state.range(0))));
  CGAL_ext::Poisson_solution s;
  std::size_t peak = 0;
  for(auto _ : state) {
    const std::size_t before = live_bytes;
    peak_bytes = before;
    s = CGAL_ext::solve_poisson(g, solver);
    peak = peak_bytes - before;
    benchmark::DoNotOptimize(s.max_potential);
  }
  state.counters["inside_voxels"] = static_cast<double>(g.number_of_inside_voxels());
  state.counters["iterations"] = s.iterations;
  state.counters["peak_MB"] = peak / 1e6;
  state.counters["bytes_per_inside_voxel"] = static_cast<double>(peak) / g.number_of_inside_voxels();
}

void signature(benchmark::State& state, std::string name)
{
  const Mesh& m = mesh(name);
  const auto g = CGAL_ext::voxelize(m, P::voxel_resolution(static_cast<int>(state.range(0))));
  const auto s = CGAL_ext::solve_poisson(g);
  const auto geometry = CGAL_ext::internal::read_mesh_geometry(m, CGAL::parameters::default_values());
  for(auto _ : state) {
    const auto w = CGAL_ext::internal::face_signature(geometry, CGAL_ext::internal::vertex_signature(geometry.points, g, s.potential, 2));
    benchmark::DoNotOptimize(w.data());
  }
}

void register_all()
{
  using CGAL_ext::Poisson_solver;
  using CGAL_ext::Voxelizer;
  for(const std::string name : {"elephant.off", "armadillo.off"}) {
    const std::string stem = name.substr(0, name.find('.'));
    // The spellings of the tool's --voxelizer and --solver.
    const std::vector<std::string>& voxelizers = tools::find_parameter_option("voxelizer")->choices;
    for(std::size_t v = 0; v < voxelizers.size(); ++v)
      benchmark::RegisterBenchmark(("voxelize/" + stem + "/" + voxelizers[v]).c_str(), voxelize, name,
                                   static_cast<Voxelizer>(v))
          ->Arg(64)->Arg(128)->Arg(256)->Unit(benchmark::kMillisecond);
    const std::vector<std::string>& solvers = tools::find_parameter_option("poisson_solver")->choices;
    for(const Poisson_solver s : {Poisson_solver::MULTIGRID, Poisson_solver::CONJUGATE_GRADIENT})
      benchmark::RegisterBenchmark(("solve/" + stem + "/" + solvers[static_cast<std::size_t>(s)]).c_str(), solve, name, s)
          ->Arg(64)->Arg(128)->Arg(256)->Unit(benchmark::kMillisecond);
    // Sparse Cholesky's fill-in grows fast: 16 s for the elephant at 128, minutes beyond.
    auto* cholesky = benchmark::RegisterBenchmark(("solve/" + stem + "/" + solvers[static_cast<std::size_t>(Poisson_solver::CHOLESKY)]).c_str(), solve, name, Poisson_solver::CHOLESKY)
        ->Arg(64)->Unit(benchmark::kMillisecond)->Iterations(1);
    if(stem == "elephant") cholesky->Arg(128);
    benchmark::RegisterBenchmark(("signature/" + stem).c_str(), signature, name)
        ->Arg(64)->Arg(128)->Arg(256)->Unit(benchmark::kMillisecond);
  }
}

} // namespace

int main(int argc, char** argv)
{
  register_all();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
