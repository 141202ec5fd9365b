// SPDX-License-Identifier: GPL-3.0-or-later

#include <tools/per_face_files.h>

#include <tools/json_writer.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <stdexcept>

namespace tools {

std::vector<std::size_t> read_segmentation(const std::string& path, std::size_t faces)
{
  std::ifstream in(path);
  if(!in) throw std::runtime_error(path + ": cannot read");
  std::vector<std::size_t> labels;
  std::string token;
  while(in >> token) {
    std::size_t used = 0;
    long long v = -1;
    try {
      v = std::stoll(token, &used);
    } catch(...) {
      used = 0;
    }
    if(used != token.size() || v < 0)
      throw std::runtime_error(path + ": line " + std::to_string(labels.size() + 1) + " is not a label ('" + token + "')");
    labels.push_back(static_cast<std::size_t>(v));
  }
  if(labels.size() != faces)
    throw std::runtime_error(path + ": " + std::to_string(labels.size()) + " labels for a mesh of " + std::to_string(faces) +
                             " faces");
  return labels;
}


void stage_segmentation(Output_files& files, const std::string& path, const std::vector<std::size_t>& labels)
{
  files.stage(path, [&](std::ostream& out) {
    for(std::size_t l : labels) out << l << '\n';
  });
}

void stage_signature(Output_files& files, const std::string& path, const std::vector<double>& values)
{
  files.stage(path, [&](std::ostream& out) {
    out.precision(10);
    for(double w : values) out << w << '\n';
  });
}

void stage_hierarchy(Output_files& files, const std::string& path, const std::vector<CGAL_ext::Segmented_part>& parts,
                     const std::vector<std::size_t>& labels)
{
  std::vector<std::vector<int>> faces(parts.size());
  for(std::size_t f = 0; f < labels.size(); ++f)
    if(labels[f] < faces.size()) faces[labels[f]].push_back(static_cast<int>(f));
  int levels = 0;
  for(const CGAL_ext::Segmented_part& p : parts) levels = (std::max)(levels, p.level);
  files.stage(path, [&](std::ostream& out) {
    out << "{\"levels\": " << levels << ", \"parts\": [\n";
    for(std::size_t i = 0; i < parts.size(); ++i) {
      Json_object part;
      part.add("label", parts[i].label).add("parent", parts[i].parent).add("level", parts[i].level);
      part.add("w_diff", parts[i].w_diff).add("support", parts[i].support).add("faces", faces[i]);
      out << part.str() << (i + 1 < parts.size() ? ",\n" : "\n");
    }
    out << "]}\n";
  });
}

void stage_ply(Output_files& files, const std::string& path, const Input_mesh& in,
               const std::vector<std::array<unsigned char, 3>>& colour, const std::vector<std::size_t>* parts,
               const std::vector<double>* quality)
{
  files.stage(path, [&](std::ostream& out) {
    out << "ply\nformat ascii 1.0\nelement vertex " << in.points.size()
        << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << in.polygons.size()
        << "\nproperty list uchar int vertex_indices\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n";
    if(parts != nullptr) out << "property int part\n";
    if(quality != nullptr) out << "property float quality\n";
    out << "end_header\n";
    out.precision(9);
    for(const Point& p : in.points) out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    for(std::size_t f = 0; f < in.polygons.size(); ++f) {
      out << in.polygons[f].size();
      for(std::size_t v : in.polygons[f]) out << ' ' << v;
      out << ' ' << int(colour[f][0]) << ' ' << int(colour[f][1]) << ' ' << int(colour[f][2]);
      if(parts != nullptr) out << ' ' << (*parts)[f];
      if(quality != nullptr) out << ' ' << (*quality)[f];
      out << '\n';
    }
  });
}

void stage_obj_with_groups(Output_files& files, const std::string& path, const Input_mesh& in,
                           const std::vector<std::size_t>& labels)
{
  files.stage(path, [&](std::ostream& out) {
    out << "# " << in.points.size() << " vertices, " << in.polygons.size() << " faces; a group per part\n";
    out.precision(9);
    for(const Point& p : in.points) out << "v " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    for(std::size_t f = 0; f < in.polygons.size(); ++f) {
      if(f == 0 || labels[f] != labels[f - 1]) out << "g part_" << labels[f] << '\n';
      out << 'f';
      for(std::size_t v : in.polygons[f]) out << ' ' << v + 1;
      out << '\n';
    }
  });
}

void stage_parts(Output_files& files, const std::string& folder, const Input_mesh& in,
                 const std::vector<std::size_t>& labels)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(folder, ec);
  if(!fs::is_directory(folder, ec)) throw std::runtime_error(folder + ": cannot create the folder");
  std::vector<std::vector<std::size_t>> faces_of;
  for(std::size_t f = 0; f < labels.size(); ++f) {
    if(labels[f] >= faces_of.size()) faces_of.resize(labels[f] + 1);
    faces_of[labels[f]].push_back(f);
  }
  // Parts of an earlier run that this one does not have.
  for(const auto& entry : fs::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if(name.rfind("part_", 0) != 0 || entry.path().extension() != ".off") continue;
    const std::string number = name.substr(5, name.size() - 9);
    if(number.empty() || number.find_first_not_of("0123456789") != std::string::npos) continue;
    const bool kept = number.size() < 19 && std::stoull(number) < faces_of.size() && !faces_of[std::stoull(number)].empty();
    if(!kept) files.remove_on_commit(entry.path().string());
  }
  std::vector<std::size_t> new_index(in.points.size());
  for(std::size_t label = 0; label < faces_of.size(); ++label) {
    if(faces_of[label].empty()) continue;
    std::vector<std::size_t> used;
    for(std::size_t f : faces_of[label])
      for(std::size_t v : in.polygons[f]) used.push_back(v);
    std::sort(used.begin(), used.end());
    used.erase(std::unique(used.begin(), used.end()), used.end());
    for(std::size_t k = 0; k < used.size(); ++k) new_index[used[k]] = k;
    files.stage((fs::path(folder) / ("part_" + std::to_string(label) + ".off")).string(), [&](std::ostream& out) {
      out << "OFF\n" << used.size() << ' ' << faces_of[label].size() << " 0\n";
      out.precision(9);
      for(std::size_t v : used) out << in.points[v].x() << ' ' << in.points[v].y() << ' ' << in.points[v].z() << '\n';
      for(std::size_t f : faces_of[label]) {
        out << in.polygons[f].size();
        for(std::size_t v : in.polygons[f]) out << ' ' << new_index[v];
        out << '\n';
      }
    });
  }
}

} // namespace tools
