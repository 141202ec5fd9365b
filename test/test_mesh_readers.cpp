// SPDX-License-Identifier: GPL-3.0-or-later
// The tools' readers: the same polygon soup from a mesh written in each encoding, CGAL's
// readers as the reference, and malformed files refused with their reason.

#include <tools/mesh_readers.h>

#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

namespace {

using Soup_points = std::vector<tools::Point>;
using Soup_faces = std::vector<std::vector<std::size_t>>;

std::string read(const std::string& bytes, const std::string& format, Soup_points& points, Soup_faces& faces)
{
  std::istringstream is(bytes);
  return tools::read_polygon_soup(is, format, bytes.size(), points, faces);
}

// The soup CGAL's reader `cgal_read(is, points, faces, np)` reads from `bytes`: the reference.
template <typename Cgal_reader>
void expect_cgal_soup(const std::string& bytes, const Cgal_reader& cgal_read, const Soup_points& points,
                      const Soup_faces& faces, const std::string& what)
{
  std::istringstream is(bytes);
  CGAL::IO::set_mode(is, CGAL::IO::BINARY);
  Soup_points cgal_points;
  Soup_faces cgal_faces;
  ASSERT_TRUE(cgal_read(is, cgal_points, cgal_faces)) << what;
  EXPECT_EQ(points, cgal_points) << what;
  EXPECT_EQ(faces, cgal_faces) << what;
}

// A tetrahedron and a quad on its side, with coordinates that are not floats exactly.
const std::vector<std::array<double, 3>> corners = {{0.1, 0.2, 0.3}, {1.7, 0, 0}, {0, 1.3, -0.25}, {0, 0, 1e-3}, {2, 2, 2}};
const std::vector<std::vector<int>> polygons = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}, {1, 4, 2, 3}};

// PLY with extra properties and elements that a reader must read past.
std::string ply(const std::string& format)
{
  std::ostringstream h;
  h << "ply\nformat " << format << " 1.0\ncomment test\nelement vertex " << corners.size()
    << "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\nproperty double quality\n"
    << "element face " << polygons.size() << "\nproperty list uchar int vertex_indices\nproperty short flags\n"
    << "element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n";
  std::string s = h.str();
  const bool ascii = format == "ascii", big = format == "binary_big_endian";
  auto put = [&](const void* p, std::size_t n) {
    const char* c = static_cast<const char*>(p);
    for(std::size_t i = 0; i < n; ++i) s += c[big ? n - 1 - i : i]; // this host is little-endian
  };
  std::ostringstream a;
  a.precision(9);
  for(const auto& c : corners) {
    for(double x : c) {
      const float f = static_cast<float>(x);
      if(ascii) a << x << ' ';
      else put(&f, 4);
    }
    const unsigned char red = 200;
    const double quality = -1.5;
    if(ascii) a << 200 << ' ' << quality << '\n';
    else {
      put(&red, 1);
      put(&quality, 8);
    }
  }
  for(const auto& p : polygons) {
    const unsigned char n = static_cast<unsigned char>(p.size());
    const std::int16_t flags = -7;
    if(ascii) a << int(n);
    else put(&n, 1);
    for(int v : p) {
      if(ascii) a << ' ' << v;
      else put(&v, 4);
    }
    if(ascii) a << ' ' << flags << '\n';
    else put(&flags, 2);
  }
  const std::int32_t edge[2] = {0, 1};
  if(ascii) a << "0 1\n";
  else {
    put(&edge[0], 4);
    put(&edge[1], 4);
  }
  return s + (ascii ? a.str() : std::string());
}

} // namespace

TEST(Readers, PlyInEveryEncodingGivesTheSoupCgalReads)
{
  const std::uint16_t one = 1;
  unsigned char first;
  std::memcpy(&first, &one, 1);
  if(first != 1) GTEST_SKIP() << "the test writes little-endian data";
  for(const std::string format : {"ascii", "binary_little_endian", "binary_big_endian"}) {
    const std::string bytes = ply(format);
    Soup_points points;
    Soup_faces faces;
    ASSERT_EQ(read(bytes, "ply", points, faces), "") << format;
    ASSERT_EQ(points.size(), corners.size()) << format;
    ASSERT_EQ(faces.size(), polygons.size()) << format;
    for(std::size_t f = 0; f < faces.size(); ++f)
      EXPECT_EQ(faces[f], std::vector<std::size_t>(polygons[f].begin(), polygons[f].end())) << format;
    for(std::size_t v = 0; v < points.size(); ++v)
      for(int a = 0; a < 3; ++a) EXPECT_EQ(points[v][a], double(float(corners[v][a]))) << format; // read as float
    // CGAL's reader, which ours replaced, reads the same points and faces.
    expect_cgal_soup(bytes, [](std::istream& is, Soup_points& p, Soup_faces& f) {
      return CGAL::IO::read_PLY(is, p, f, CGAL::parameters::verbose(false));
    }, points, faces, format);
  }
}

TEST(Readers, MalformedPlyIsRefusedWithItsReason)
{
  const std::string header = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                             "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  Soup_points points;
  Soup_faces faces;
  EXPECT_EQ(read(header + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "ply", points, faces), "");
  EXPECT_NE(read(header + "0 0 0\n1 0 0\n", "ply", points, faces).find("truncated: 2 of 3 rows of element vertex"),
            std::string::npos);
  EXPECT_NE(read(header + "0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n", "ply", points, faces).find("'zero' is not a number"),
            std::string::npos);
  EXPECT_NE(read(header + "0 0 0\n1 0 0\n0 1 0\n200 0 1 2\n", "ply", points, faces).find("a PLY list longer than"),
            std::string::npos);
  EXPECT_NE(read(header + "0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n", "ply", points, faces).find("refers to vertex -1"),
            std::string::npos);
  // A coordinate beyond float's range is infinite (the repairs refuse it), not silently 0.
  ASSERT_EQ(read(header + "0 0 0\n1e400 0 0\n0 1 0\n3 0 1 2\n", "ply", points, faces), "");
  EXPECT_TRUE(std::isinf(points[1].x()));
  // Binary: a list count of 2e9 in a file of a hundred bytes is refused before anything is allocated.
  std::string binary = "ply\nformat binary_little_endian 1.0\nelement vertex 0\nproperty float x\nproperty float y\n"
                       "property float z\nelement face 1\nproperty list int int vertex_indices\nend_header\n";
  const std::int32_t count = 2000000000;
  binary.append(reinterpret_cast<const char*>(&count), 4);
  binary.append(8, '\0');
  EXPECT_NE(read(binary, "ply", points, faces).find("a PLY list longer than"), std::string::npos);
}

TEST(Readers, ObjGivesTheSoupCgalReads)
{
  // Every face form, negative (relative) indices, comments, groups, normals and texture
  // coordinates, a fourth coordinate, carriage returns.
  const std::string obj = "# a comment\nmtllib x.mtl\no thing\nv 0.1 0.2 0.3\nv 1.7 0 0 1.0\nv 0 1.3 -0.25\r\n"
                          "vt 0.5 0.5\nvn 0 0 1\ng part_0\ns off\nusemtl m\nf 1 3 2\nf 1/1 2/1 -1/1\n"
                          "v 0 0 1e-3\nf 2//1 3//1 4//1\nf 1/1/1 4/1/1 -2/1/1\r\n";
  Soup_points points;
  Soup_faces faces;
  ASSERT_EQ(read(obj, "obj", points, faces), "");
  expect_cgal_soup(obj, [](std::istream& is, Soup_points& p, Soup_faces& f) {
    return CGAL::IO::read_OBJ(is, p, f, CGAL::parameters::verbose(false));
  }, points, faces, "obj");
  EXPECT_EQ(faces.size(), 4u);
  EXPECT_EQ(faces[1], (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(faces[3], (std::vector<std::size_t>{0, 3, 2}));
}

TEST(Readers, MalformedObjIsRefusedWithItsReason)
{
  Soup_points points;
  Soup_faces faces;
  const std::string v = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  EXPECT_EQ(read(v + "f 1 2 3\nl 1 2\n", "obj", points, faces), ""); // a line statement is not an error
  EXPECT_NE(read("v 0 0\n", "obj", points, faces).find("line 1: a vertex needs 3 coordinates"), std::string::npos);
  EXPECT_NE(read("v 0 x 0\n", "obj", points, faces).find("'x' is not a number"), std::string::npos);
  EXPECT_NE(read(v + "f 1 2 a\n", "obj", points, faces).find("'a' is not a vertex index"), std::string::npos);
  EXPECT_NE(read(v + "f 0 1 2\n", "obj", points, faces).find("refers to vertex 0"), std::string::npos);
  EXPECT_NE(read(v + "f 1 2 -4\n", "obj", points, faces).find("before the first"), std::string::npos);
}

namespace {

// The tetrahedron and quad above as triangles, one with -0 where another has 0, in binary STL.
std::string stl(bool ascii)
{
  std::vector<std::array<std::array<float, 3>, 3>> triangles;
  for(const auto& p : polygons)
    for(std::size_t i = 1; i + 1 < p.size(); ++i) {
      std::array<std::array<float, 3>, 3> t;
      const int v[3] = {p[0], p[i], p[i + 1]};
      for(int k = 0; k < 3; ++k)
        for(int a = 0; a < 3; ++a) t[k][a] = static_cast<float>(corners[v[k]][a]);
      triangles.push_back(t);
    }
  triangles[2][0][2] = -0.0f; // corners[1].z is 0
  std::ostringstream out;
  if(ascii) {
    out.precision(9);
    out << "solid test\n";
    for(const auto& t : triangles) {
      out << "  facet normal 0 0 1\n    outer loop\n";
      for(const auto& v : t) out << "      vertex " << v[0] << ' ' << v[1] << ' ' << v[2] << '\n';
      out << "    endloop\n  endfacet\n";
    }
    out << "endsolid test\n";
    return out.str();
  }
  std::string s(80, 'x');
  const std::uint32_t n = static_cast<std::uint32_t>(triangles.size());
  s.append(reinterpret_cast<const char*>(&n), 4);
  for(const auto& t : triangles) {
    s.append(12, '\0');
    for(const auto& v : t) s.append(reinterpret_cast<const char*>(v.data()), 12);
    s.append(2, '\0');
  }
  return s;
}

} // namespace

TEST(Readers, StlInBothEncodingsGivesTheSoupCgalReads)
{
  for(bool ascii : {false, true}) {
    const std::string bytes = stl(ascii);
    Soup_points points;
    Soup_faces faces;
    ASSERT_EQ(read(bytes, "stl", points, faces), "") << ascii;
    expect_cgal_soup(bytes, [](std::istream& is, Soup_points& p, Soup_faces& f) {
      return CGAL::IO::read_STL(is, p, f, CGAL::parameters::verbose(false));
    }, points, faces, ascii ? "ascii" : "binary");
    EXPECT_EQ(points.size(), corners.size()) << ascii; // equal points merged, -0 with 0
  }
  // Cut short, or a facet of four vertices: refused with the reason.
  Soup_points points;
  Soup_faces faces;
  const std::string binary = stl(false);
  EXPECT_NE(read(binary.substr(0, binary.size() - 10), "stl", points, faces).find("truncated"), std::string::npos);
  const std::string four = "solid q\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\n"
                           "vertex 0 1 0\nendloop\nendfacet\nendsolid q\n";
  EXPECT_NE(read(four, "stl", points, faces).find("has 4 vertices"), std::string::npos);
}
