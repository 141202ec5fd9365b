// SPDX-License-Identifier: GPL-3.0-or-later

#include "batch.h"

#include "report.h"
#include "segment_mesh.h"

#include <tools/input_mesh.h>
#include <tools/json_writer.h>
#include <tools/output_files.h>
#include <tools/stopwatch.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>
#include <new>
#include <string>
#include <thread>
#include <vector>

namespace poisson_segment {

namespace {

// The meshes of the inputs: files as given, folders' mesh files (sorted, not recursive).
std::vector<std::string> expand_inputs(const std::vector<std::string>& inputs)
{
  namespace fs = std::filesystem;
  std::vector<std::string> meshes;
  for(const std::string& input : inputs) {
    std::error_code ec;
    if(!fs::is_directory(input, ec)) {
      meshes.push_back(input);
      continue;
    }
    std::vector<std::string> found;
    for(const auto& entry : fs::directory_iterator(input, ec)) {
      if(entry.is_regular_file() && !tools::mesh_format(entry.path().string()).empty())
        found.push_back(entry.path().string());
    }
    if(ec) throw Usage_error("cannot list the folder " + input + ": " + ec.message());
    std::sort(found.begin(), found.end());
    meshes.insert(meshes.end(), found.begin(), found.end());
  }
  return meshes;
}

std::string format_seconds(double s)
{
  char buffer[32];
  if(s < 60) std::snprintf(buffer, sizeof buffer, "%.1f s", s);
  else if(s < 3600) std::snprintf(buffer, sizeof buffer, "%d min %02d s", int(s) / 60, int(s) % 60);
  else std::snprintf(buffer, sizeof buffer, "%d h %02d min", int(s) / 3600, (int(s) % 3600) / 60);
  return buffer;
}

} // namespace

// Batch mode: every mesh an independent job on a pool of --jobs threads, outputs into
// --output-dir, progress on stderr, a JSON line per mesh; a bad mesh is reported and skipped.
int run_batch(const Options& o)
{
  namespace fs = std::filesystem;
  const std::vector<std::string> meshes = expand_inputs(o.inputs);
  if(meshes.empty()) throw Usage_error("no mesh files (.off, .obj, .ply, .stl) in the inputs");
  std::error_code ec;
  fs::create_directories(o.output_dir, ec);
  if(!fs::is_directory(o.output_dir, ec))
    throw std::runtime_error(o.output_dir + ": cannot create the output folder");
  // One output name per mesh: two inputs of the same name would overwrite each other.
  std::map<std::string, std::string> stem_of;
  for(const std::string& m : meshes) {
    const std::string stem = tools::mesh_name(m);
    const auto found = stem_of.emplace(stem, m);
    if(!found.second) throw Usage_error("'" + found.first->second + "' and '" + m + "' would both write " + stem + ".*");
  }

  const std::size_t n = meshes.size();
  std::vector<std::string> lines(n), failures(n);
  std::atomic<std::size_t> next{0};
  std::mutex progress_mutex;
  std::size_t done = 0, failed = 0;
  const tools::Stopwatch clock;
  auto worker = [&]() {
    for(std::size_t i; (i = next++) < n;) {
      Options one = o;
      one.mesh = meshes[i];
      one.memory_limit = o.memory_limit / o.jobs; // the jobs share the machine
      const std::string base = (fs::path(o.output_dir) / tools::mesh_name(meshes[i])).string();
      if(o.formats.count("seg")) one.seg_file = base + ".seg";
      if(o.formats.count("ply")) one.ply_file = base + ".ply";
      if(o.formats.count("signature")) one.signature_file = base + ".sig";
      if(o.formats.count("hierarchy")) one.hierarchy_file = base + ".hierarchy.json";
      std::string text;
      try {
        const Mesh_result r = segment_mesh(one);
        print_notes(one, r);
        lines[i] = json_report(one, r).add("status", "ok").str();
        text = text_report(one, r);
      } catch(const std::bad_alloc&) {
        failures[i] = "out of memory (lower --resolution)";
      } catch(const std::exception& e) {
        failures[i] = message_with_flag(e);
      }
      if(!failures[i].empty())
        lines[i] = tools::Json_object().add("mesh", meshes[i]).add("status", "error").add("error", failures[i]).str();
      const std::lock_guard<std::mutex> lock(progress_mutex);
      ++done;
      failed += !failures[i].empty();
      const double elapsed = clock.seconds();
      std::cerr << "poisson_segment: [" << done << "/" << n << "] "
                << (failures[i].empty() ? text : meshes[i] + ": FAILED: " + failures[i]) << "; "
                << format_seconds(elapsed) << " elapsed, about " << format_seconds(elapsed / done * (n - done))
                << " left\n";
    }
  };
  std::vector<std::thread> pool;
  const int threads = static_cast<int>((std::min)(static_cast<std::size_t>(o.jobs), n));
  for(int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for(std::thread& t : pool) t.join();

  const std::string summary = o.summary_file.empty() ? (fs::path(o.output_dir) / "summary.jsonl").string() : o.summary_file;
  tools::write_file_atomically(summary, [&](std::ostream& out) {
    for(const std::string& line : lines) out << line << '\n';
  });
  if(o.json)
    for(const std::string& line : lines) std::cout << line << '\n';
  std::cerr << "poisson_segment: " << n - failed << " of " << n << " meshes segmented in "
            << format_seconds(clock.seconds()) << "; summary in " << summary << '\n';
  if(failed > 0) {
    std::cerr << "poisson_segment: " << failed << " failed:\n";
    for(std::size_t i = 0; i < n; ++i)
      if(!failures[i].empty()) std::cerr << "  " << failures[i] << '\n';
  }
  return failed > 0 ? 1 : 0;
}

} // namespace poisson_segment
