// SPDX-License-Identifier: GPL-3.0-or-later
// Colours for drawing results, as the tool draws them: one per part label, and a heat ramp for
// the signature (for a PLY's face colours, say).

#ifndef CGAL_EXT_POISSON_SEGMENTATION_COLOURS_H
#define CGAL_EXT_POISSON_SEGMENTATION_COLOURS_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace CGAL_ext {

/// A colour per part label that tells neighbouring labels apart (golden-angle hues); label 0,
/// the main part, is pale. Labels 8 apart would get nearly the same hue, so every other run of 8
/// labels is turned half the circle.
inline std::array<unsigned char, 3> label_colour(std::size_t label)
{
  const double turn = (label / 8) % 2 ? 0.5 : 0.0;
  const double h = std::fmod(label * 0.618033988749895 + turn, 1.0) * 6, s = label == 0 ? 0.25 : 0.65, v = 0.95;
  const int i = static_cast<int>(h) % 6;
  const double f = h - std::floor(h), p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  const double rgb[6][3] = {{v, t, p}, {q, v, p}, {p, v, t}, {p, q, v}, {t, p, v}, {v, p, q}};
  return {{static_cast<unsigned char>(255 * rgb[i][0]), static_cast<unsigned char>(255 * rgb[i][1]),
           static_cast<unsigned char>(255 * rgb[i][2])}};
}

/// A blue-to-red heat colour for t in [0, 1] (thin to thick).
inline std::array<unsigned char, 3> heat_colour(double t)
{
  t = (std::min)(1.0, (std::max)(0.0, t));
  const double stops[5][3] = {{49, 54, 149}, {116, 173, 209}, {255, 255, 191}, {244, 109, 67}, {165, 0, 38}};
  const double s = t * 4;
  const int i = (std::min)(3, static_cast<int>(s));
  const double u = s - i;
  std::array<unsigned char, 3> c;
  for(int a = 0; a < 3; ++a) c[a] = static_cast<unsigned char>(stops[i][a] + u * (stops[i + 1][a] - stops[i][a]) + 0.5);
  return c;
}

} // namespace CGAL_ext

#endif // CGAL_EXT_POISSON_SEGMENTATION_COLOURS_H
