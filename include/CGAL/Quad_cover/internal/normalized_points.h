// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_INTERNAL_NORMALIZED_POINTS_H
#define CGAL_QUAD_COVER_INTERNAL_NORMALIZED_POINTS_H

// The stages compute on normalized coordinates p' = (p − c) · 2^−e, with 2^e ≤ the bounding-box
// diagonal < 2^(e+1) and c = 0 unless the mesh lies far from the origin (then c is the box
// centre rounded to a multiple of 2^(e+1)). Both operations are exact in floating point
// (scaling by a power of two; Sterbenz's lemma for the subtraction, as |p| > 7 · diagonal when
// c ≠ 0), so exact predicates decide the same, and a mesh scaled by a power of two or moved by a
// multiple of 2^(e+1) gives bit-identical frames, indices and maps; no product of coordinates
// overflows or underflows at any scale a double can hold.

#include <CGAL/Quad_cover/internal/geometry.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace CGAL {
namespace Quad_cover {
namespace internal {

template <class VPM>
struct Normalized_point_map
{
  using key_type = typename boost::property_traits<VPM>::key_type;
  using value_type = typename boost::property_traits<VPM>::value_type;
  using reference = value_type;
  using category = boost::readable_property_map_tag;

  VPM vpm;
  std::array<double, 3> centre{{0, 0, 0}};
  int exponent = 0; // p' = (p − centre) · 2^−exponent

  friend value_type get(const Normalized_point_map& m, const key_type& k)
  {
    const Vec3 p = to_vec3(get(m.vpm, k));
    return value_type(std::ldexp(p.x() - m.centre[0], -m.exponent), std::ldexp(p.y() - m.centre[1], -m.exponent),
                      std::ldexp(p.z() - m.centre[2], -m.exponent));
  }
  /// a length of the normalized mesh in the mesh's own units
  double length(double normalized) const { return std::ldexp(normalized, exponent); }
};

/// The normalized point map of `tm` (points of faces only; non-finite points are left for the
/// mesh checks to name and stay non-finite).
template <class TM, class VPM>
Normalized_point_map<VPM> normalized_point_map(const TM& tm, const VPM& vpm)
{
  Normalized_point_map<VPM> m;
  m.vpm = vpm;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for(auto v : vertices(tm))
  {
    if(halfedge(v, tm) == boost::graph_traits<TM>::null_halfedge()) continue;
    const Vec3 p = to_vec3(get(vpm, v));
    if(!(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()))) continue;
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  if(!(lo.x() <= hi.x())) return m; // no finite point
  const Vec3 extent = hi - lo;
  const double diagonal = (std::max)({extent.x(), extent.y(), extent.z()}) * 1.7320508075688772; // ≥ the diagonal, no overflow
  if(!(diagonal > 0) || !std::isfinite(diagonal)) return m;
  m.exponent = std::ilogb(diagonal);
  for(int c = 0; c < 3; ++c)
  {
    const double mid = lo[c] + 0.5 * (hi[c] - lo[c]);
    if(std::abs(mid) > 8 * diagonal) m.centre[c] = std::ldexp(std::nearbyint(std::ldexp(mid, -(m.exponent + 1))), m.exponent + 1);
  }
  return m;
}

} // namespace internal
} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_INTERNAL_NORMALIZED_POINTS_H
