// SPDX-License-Identifier: GPL-3.0-or-later
// What the functions report: the `verbose` named parameter's line per stage, the stage timer,
// and the outputs that named parameters ask for (statistics, logs, maps).

#ifndef CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_REPORTING_H
#define CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_REPORTING_H

#include <CGAL/Named_function_parameters.h>

#include <chrono>
#include <cstddef>
#include <iostream>
#include <sstream>
#include <vector>

namespace CGAL_ext {
namespace internal {

inline double seconds_since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// One line per stage on std::cerr, written whole so that lines of parallel runs stay apart.
class Stage_reporter
{
public:
  explicit Stage_reporter(bool on) : m_on(on) {}
  bool on() const { return m_on; }
  template <typename... Parts>
  void operator()(const Parts&... parts) const
  {
    if(!m_on) return;
    std::ostringstream line;
    line.precision(4);
    line << "[CGAL_ext] ";
    (line << ... << parts);
    line << '\n';
    std::cerr << line.str() << std::flush;
  }

private:
  bool m_on;
};

// A named parameter given as a pointer asks for an output: `store_if_requested` writes it
// there, `requested_output` gives the pointer or null.
template <typename T>
void store_if_requested(CGAL::internal_np::Param_not_found, const T&)
{}
template <typename T>
void store_if_requested(T* target, const T& value)
{
  if(target != nullptr) *target = value;
}
// A property map asked for per-face values (`values` by face index).
template <typename TriangleMesh, typename FaceIndexMap, typename T>
void store_face_values(CGAL::internal_np::Param_not_found, const TriangleMesh&, const FaceIndexMap&, const std::vector<T>&)
{}
template <typename FaceMap, typename TriangleMesh, typename FaceIndexMap, typename T>
void store_face_values(FaceMap map, const TriangleMesh& tm, const FaceIndexMap& fim, const std::vector<T>& values)
{
  for(auto f : faces(tm)) put(map, f, values[static_cast<std::size_t>(get(fim, f))]);
}
template <typename T>
T* requested_output(CGAL::internal_np::Param_not_found)
{
  return nullptr;
}
template <typename T>
T* requested_output(T* target)
{
  return target;
}

} // namespace internal
} // namespace CGAL_ext

#endif // CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_REPORTING_H
