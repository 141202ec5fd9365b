// SPDX-License-Identifier: GPL-3.0-or-later

#include "batch.h"

#include "child_processes.h"
#include "report.h"
#include "segment_mesh.h"

#include <tools/input_mesh.h>
#include <tools/json_writer.h>
#include <tools/output_files.h>
#include <tools/stopwatch.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <new>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <utility>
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

// The output files of one mesh in batch mode, as --formats asks.
Options options_for(const Options& o, const std::string& mesh)
{
  namespace fs = std::filesystem;
  Options one = o;
  one.mesh = mesh;
  one.parameters.memory_limit = o.memory_limit() / o.jobs; // the jobs share the machine
  if(!one.parameters.threads)
    one.parameters.threads = static_cast<int>((std::max)(1u, std::thread::hardware_concurrency() / static_cast<unsigned>(o.jobs)));
  const std::string base = (fs::path(o.output_dir) / tools::mesh_name(mesh)).string();
  if(o.formats.count("seg")) one.seg_file = base + ".seg";
  if(o.formats.count("ply")) one.ply_file = base + ".ply";
  if(o.formats.count("signature")) one.signature_file = base + ".sig";
  if(o.formats.count("hierarchy")) one.hierarchy_file = base + ".hierarchy.json";
  if(o.formats.count("obj")) one.obj_file = base + ".obj";
  if(o.formats.count("parts")) one.parts_dir = base + ".parts";
  return one;
}

std::vector<std::string> output_files(const Options& one)
{
  std::vector<std::string> files;
  for(const std::string* f : {&one.seg_file, &one.ply_file, &one.signature_file, &one.hierarchy_file, &one.obj_file})
    if(!f->empty()) files.push_back(*f);
  return files;
}

// A mesh that did not end "ok" has no outputs: neither a stale one from an earlier run nor one
// that a killed process left half-written.
void remove_outputs(const Options& one)
{
  for(const std::string& f : output_files(one)) {
    std::remove(f.c_str());
    std::remove((f + ".tmp~").c_str());
  }
  std::error_code ec;
  if(!one.parts_dir.empty()) std::filesystem::remove_all(one.parts_dir, ec); // the tool's own folder
}

// --resume: the summary lines of the meshes that an earlier run segmented and whose outputs are
// all there, by mesh. A line cut short (the run was killed) is not complete.
std::map<std::string, std::string> finished_meshes(const Options& o, const std::string& summary)
{
  namespace fs = std::filesystem;
  std::map<std::string, std::string> finished;
  std::ifstream in(summary);
  for(std::string line; std::getline(in, line);) {
    const std::optional<nlohmann::json> object = tools::parse_json_object(line);
    if(!object || !object->contains("mesh") || !(*object)["mesh"].is_string() || object->value("status", "") != "ok")
      continue;
    const std::string mesh = (*object)["mesh"].get<std::string>();
    const Options one = options_for(o, mesh);
    std::error_code ec;
    bool outputs_complete = one.parts_dir.empty() || fs::is_directory(one.parts_dir, ec);
    for(const std::string& f : output_files(one)) {
      outputs_complete = outputs_complete && fs::is_regular_file(f, ec) && fs::file_size(f, ec) > 0;
    }
    if(outputs_complete) finished[mesh] = line;
  }
  return finished;
}

// What a child process sends back: the summary line, the failure (empty if none), the progress text.
std::string join(const std::string& line, const std::string& failure, const std::string& text)
{
  return line + '\0' + failure + '\0' + text;
}

void split(const std::string& message, std::string& line, std::string& failure, std::string& text)
{
  const std::size_t a = message.find('\0'), b = message.find('\0', a + 1);
  line = message.substr(0, a);
  failure = message.substr(a + 1, b - a - 1);
  text = message.substr(b + 1);
}

// Segments one mesh in a child process: the three parts of its report.
std::string segment_in_child(const Options& one)
{
  std::string failure;
  try {
    const Mesh_result r = segment_mesh(one);
    std::ostringstream notes; // one write, not interleaved with another process's lines
    print_notes(one, r, notes);
    std::cerr << notes.str();
    return join(json_report(one, r).add("status", "ok").str(), "", text_report(one, r));
  } catch(const std::bad_alloc&) {
    failure = "out of memory (lower --resolution)";
  } catch(const std::exception& e) {
    failure = tools::message_with_flag(e);
  }
  return join(tools::Json_object().add("mesh", one.mesh).add("status", "error").add("error", failure).str(), failure, "");
}

// The summary line and the failure of a mesh whose process did not finish.
std::pair<std::string, std::string> unfinished_report(const Options& o, const std::string& mesh, const Child_outcome& c)
{
  tools::Json_object j;
  j.add("mesh", mesh);
  std::string failure;
  switch(c.end) {
  case Child_outcome::End::TIMED_OUT: {
    std::ostringstream limit;
    limit << o.timeout;
    failure = "stopped after " + limit.str() + " s (--timeout)";
    j.add("status", "timeout");
    break;
  }
  case Child_outcome::End::INTERRUPTED:
    failure = "stopped: the batch was interrupted";
    j.add("status", "interrupted");
    break;
  default:
    j.add("status", "crashed");
    if(c.signal != 0) {
      failure = "crashed: its process was killed by " + signal_name(c.signal) + " (" + strsignal(c.signal) + ")";
      j.add("signal", signal_name(c.signal));
    } else if(c.exit_status >= 0) {
      failure = "crashed: its process exited with status " + std::to_string(c.exit_status) + " before it reported";
      j.add("exit_status", c.exit_status);
    } else
      failure = "crashed: no process could be started for it";
  }
  j.add("error", failure).add("seconds", c.seconds).add("peak_memory_mb", c.peak_memory_mb);
  return {j.str(), failure};
}

} // namespace

// Batch mode: every mesh in a child process of its own, --jobs at once, outputs into
// --output-dir, progress on stderr, a JSON line per mesh; a bad, crashing or slow mesh is
// reported and skipped. The summary is appended to as meshes end (what --resume reads after a
// kill) and rewritten in input order at the end.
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
  const std::string summary = o.summary_file.empty() ? (fs::path(o.output_dir) / "summary.jsonl").string() : o.summary_file;

  const std::size_t n = meshes.size();
  std::vector<std::string> lines(n), failures(n);
  std::vector<std::size_t> to_segment;
  const std::map<std::string, std::string> earlier = o.resume ? finished_meshes(o, summary) : std::map<std::string, std::string>();
  for(std::size_t i = 0; i < n; ++i) {
    const auto found = earlier.find(meshes[i]);
    if(found != earlier.end()) lines[i] = found->second;
    else to_segment.push_back(i);
  }
  if(o.resume)
    std::cerr << "poisson_segment: resuming: " << n - to_segment.size() << " of " << n
              << " meshes already segmented (" << summary << ")\n";

  std::ofstream journal(summary, std::ios::trunc);
  if(!journal) throw std::runtime_error(summary + ": cannot write here (" + std::strerror(errno) + ")");
  for(const std::string& line : lines)
    if(!line.empty()) journal << line << '\n';
  journal.flush();

  std::size_t done = 0, failed = 0;
  const tools::Stopwatch clock;
  auto finished = [&](std::size_t i, const Child_outcome& c) {
    const Options one = options_for(o, meshes[i]);
    std::string text;
    if(c.end == Child_outcome::End::FINISHED) split(c.message, lines[i], failures[i], text);
    else std::tie(lines[i], failures[i]) = unfinished_report(o, meshes[i], c);
    if(!failures[i].empty()) remove_outputs(one);
    journal << lines[i] << '\n' << std::flush;
    ++done;
    failed += !failures[i].empty();
    const double elapsed = clock.seconds();
    std::cerr << "poisson_segment: [" << done << "/" << to_segment.size() << "] "
              << (failures[i].empty() ? text : meshes[i] + ": FAILED: " + failures[i]) << "; "
              << format_seconds(elapsed) << " elapsed, about "
              << format_seconds(elapsed / done * (to_segment.size() - done)) << " left\n";
  };
  const int stopped_by = run_in_child_processes(
      to_segment, o.jobs, o.timeout, [&](std::size_t i) { return segment_in_child(options_for(o, meshes[i])); },
      finished);
  journal.close();

  tools::write_file_atomically(summary, [&](std::ostream& out) {
    for(const std::string& line : lines)
      if(!line.empty()) out << line << '\n';
  });
  if(o.json)
    for(const std::string& line : lines)
      if(!line.empty()) std::cout << line << '\n';
  const std::size_t segmented = n - to_segment.size() + done - failed;
  if(stopped_by != 0) {
    std::cerr << "poisson_segment: interrupted by " << signal_name(stopped_by) << ": " << segmented << " of " << n
              << " meshes segmented; summary in " << summary << "; run again with --resume to go on\n";
    return 128 + stopped_by;
  }
  std::cerr << "poisson_segment: " << segmented << " of " << n << " meshes segmented in "
            << format_seconds(clock.seconds()) << "; summary in " << summary << '\n';
  if(failed > 0) {
    std::cerr << "poisson_segment: " << failed << " failed:\n";
    for(std::size_t i = 0; i < n; ++i)
      if(!failures[i].empty())
        std::cerr << "  " << (failures[i].rfind(meshes[i], 0) == 0 ? "" : meshes[i] + ": ") << failures[i] << '\n';
  }
  return failed > 0 ? 1 : 0;
}

} // namespace poisson_segment
