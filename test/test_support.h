// SPDX-License-Identifier: GPL-3.0-or-later
// Helpers shared by the test files: meshes from files and generators, statistics.

#ifndef CGAL_EXT_TEST_SUPPORT_H
#define CGAL_EXT_TEST_SUPPORT_H

#include <tools/generated_shapes.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/transform.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace test_support {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

// CGAL's sample meshes (unpacked from libcgal-demo at configure time), or $MESH_DIR.
inline std::string sample_mesh_dir()
{
  if(const char* env = std::getenv("MESH_DIR")) return env;
#ifdef CGAL_EXT_SAMPLE_MESH_DIR
  return CGAL_EXT_SAMPLE_MESH_DIR;
#else
  return "";
#endif
}

// Reads a sample mesh; an empty optional-like result (false) when the file is absent.
inline bool read_sample_mesh(const std::string& name, Mesh& mesh)
{
  const std::string dir = sample_mesh_dir();
  if(dir.empty()) return false;
  const std::string path = dir + "/" + name;
  if(!std::filesystem::exists(path)) return false;
  return CGAL::IO::read_polygon_mesh(path, mesh) && !mesh.is_empty();
}

#define REQUIRE_SAMPLE_MESH(name, mesh)                                                             \
  if(!test_support::read_sample_mesh(name, mesh))                                                 \
    GTEST_SKIP() << "sample mesh " << name << " not found (install libcgal-demo, or set MESH_DIR)";

inline Mesh transformed(const Mesh& m, const Kernel::Aff_transformation_3& t)
{
  Mesh r = m;
  CGAL::Polygon_mesh_processing::transform(t, r);
  return r;
}

// The rotation by `angle` about the axis (x, y, z) (Rodrigues' formula).
inline Kernel::Aff_transformation_3 rotation_about(double x, double y, double z, double angle)
{
  const double n = std::sqrt(x * x + y * y + z * z);
  x /= n;
  y /= n;
  z /= n;
  const double c = std::cos(angle), s = std::sin(angle), t = 1 - c;
  return Kernel::Aff_transformation_3(t * x * x + c, t * x * y - s * z, t * x * z + s * y, t * x * y + s * z,
                                      t * y * y + c, t * y * z - s * x, t * x * z - s * y, t * y * z + s * x,
                                      t * z * z + c);
}

inline Mesh to_mesh(const tools::Triangle_soup& soup)
{
  Mesh m;
  soup.to_mesh(m);
  return m;
}

inline double correlation(const std::vector<double>& a, const std::vector<double>& b)
{
  const std::size_t n = a.size();
  double ma = 0, mb = 0;
  for(std::size_t i = 0; i < n; ++i) {
    ma += a[i] / n;
    mb += b[i] / n;
  }
  double sab = 0, saa = 0, sbb = 0;
  for(std::size_t i = 0; i < n; ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return sab / std::sqrt(saa * sbb);
}

} // namespace test_support

#endif // CGAL_EXT_TEST_SUPPORT_H
