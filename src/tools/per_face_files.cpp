// SPDX-License-Identifier: GPL-3.0-or-later

#include <tools/per_face_files.h>

#include <tools/json_writer.h>

#include <algorithm>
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
      part.add("w_diff", parts[i].w_diff).add("faces", faces[i]);
      out << part.str() << (i + 1 < parts.size() ? ",\n" : "\n");
    }
    out << "]}\n";
  });
}

void write_coloured_ply(Output_files& files, const std::string& path, const Input_mesh& in,
                               const std::vector<std::array<unsigned char, 3>>& colour)
{
  files.stage(path, [&](std::ostream& out) {
    out << "ply\nformat ascii 1.0\nelement vertex " << in.points.size()
        << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << in.polygons.size()
        << "\nproperty list uchar int vertex_indices\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
    out.precision(9);
    for(const Point& p : in.points) out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    for(std::size_t f = 0; f < in.polygons.size(); ++f) {
      out << in.polygons[f].size();
      for(std::size_t v : in.polygons[f]) out << ' ' << v;
      out << ' ' << int(colour[f][0]) << ' ' << int(colour[f][1]) << ' ' << int(colour[f][2]) << '\n';
    }
  });
}

} // namespace tools
