// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_INTERNAL_OUTPUT_FACES_H
#define CGAL_QUAD_COVER_INTERNAL_OUTPUT_FACES_H

// What the writers of IO/ share: the geometric triangle behind each face (a triangle, or the
// triangle (p, a_k, a_{k+1}) that a degenerate quad covers, in the barycentric convention of
// evaluate_uv()), seam detection from the corner values, and the singularities of the map
// read off its texture coordinates.

#include <CGAL/Quad_cover/errors.h>
#include <CGAL/Quad_cover/internal/face_triangle.h>
#include <CGAL/Quad_cover/internal/output_file.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

namespace CGAL {
namespace Quad_cover {
namespace internal {

using Point2d = std::array<double, 2>;
using Point3d = std::array<double, 3>;

// The triangle behind face f (recognize_face_triangle()); throws Invalid_input naming the face
// when f is neither a triangle nor a degenerate quad of a star.
template <class PolygonMesh>
Face_triangle<PolygonMesh> face_triangle(const PolygonMesh& pm, typename boost::graph_traits<PolygonMesh>::face_descriptor f,
                                         std::size_t face_number, const char* who)
{
  const std::optional<Face_triangle<PolygonMesh>> t = recognize_face_triangle(pm, f);
  if(!t)
    throw Invalid_input(std::string(who) + ": face " + std::to_string(face_number) +
                        " is neither a triangle nor a degenerate quad of a star");
  return *t;
}

template <class UVMap, class H>
Point2d uv_at(const UVMap& uv, H h)
{
  const auto p = get(uv, h);
  return {{CGAL::to_double(p.x()), CGAL::to_double(p.y())}};
}

template <class VPM, class V>
Point3d point_at(const VPM& vpm, V v)
{
  const auto p = get(vpm, v);
  return {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
}

inline bool finite(const Point2d& p) { return std::isfinite(p[0]) && std::isfinite(p[1]); }

// Checks every face's shape and corner values before anything is written.
template <class PolygonMesh, class UVMap>
void check_faces_and_uv(const PolygonMesh& pm, const UVMap& uv, const char* who)
{
  std::size_t i = 0;
  for(auto f : faces(pm))
  {
    face_triangle(pm, f, i, who);
    for(auto h : CGAL::halfedges_around_face(halfedge(f, pm), pm))
      if(!finite(uv_at(uv, h)))
        throw Invalid_input(std::string(who) + ": face " + std::to_string(i) + " has a texture coordinate that is not finite");
    ++i;
  }
}

// Whether the non-border halfedge h lies on a seam of the map: the faces on its two sides do
// not share the corner values at its endpoints (the transition of eq. (1) is not the identity).
template <class PolygonMesh, class UVMap>
bool is_seam(const PolygonMesh& pm, const UVMap& uv, typename boost::graph_traits<PolygonMesh>::halfedge_descriptor h)
{
  const auto o = opposite(h, pm);
  if(is_border(o, pm) || is_border(h, pm)) return false;
  return uv_at(uv, h) != uv_at(uv, prev(o, pm)) || uv_at(uv, prev(h, pm)) != uv_at(uv, o);
}

// The signed angle at corner b of the texture polygon (a, b, c), in (−π, π].
inline double texture_corner_angle(const Point2d& a, const Point2d& b, const Point2d& c)
{
  const double x0 = c[0] - b[0], y0 = c[1] - b[1], x1 = a[0] - b[0], y1 = a[1] - b[1];
  return std::atan2(x0 * y1 - y0 * x1, x0 * x1 + y0 * y1);
}

// A singularity of the map: a vertex whose texture angles do not sum to 2π, or a quad star.
struct Map_singularity
{
  Point3d point{{0, 0, 0}};
  int quarter_index = 0;          // 4·ind
  bool star = false;              // a degenerate quad star (its centre p)
  std::vector<Point2d> uv;        // its images in the texture domain (one per chart corner)
};

// Index of an interior vertex from the map: ind = 1 − Σ θ / 2π over the texture angles θ of its
// corners (1/4 for a cone of type 1, −1 for a saddle); index of a quad star from its inner
// loop: ind = 1 + Σ_k (π − θ(q_k) − θ(q_{k+1})) / 2π over its quads, the turning of the loop of
// the q's (paper fig. 6), which is 0 for the vortex of index 1. Rounded to quarters; O(faces).
template <class PolygonMesh, class UVMap, class NamedParameters>
std::vector<Map_singularity> map_singularities(const PolygonMesh& pm, const UVMap& uv, const NamedParameters& np)
{
  using halfedge_descriptor = typename boost::graph_traits<PolygonMesh>::halfedge_descriptor;
  const auto vpm = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                                      get_const_property_map(CGAL::vertex_point, pm));
  const auto vim = CGAL::get_initialized_vertex_index_map(pm, np);
  const auto fim = CGAL::get_initialized_face_index_map(pm, np);
  const double two_pi = 2 * std::acos(-1.0);
  std::vector<double> angle_sum(num_vertices(pm), 0.0);
  std::vector<char> star_seen(num_faces(pm), 0);
  std::vector<Map_singularity> result;
  std::size_t i = 0;
  auto quarters = [&](double ind) { return int(std::lround(4 * ind)); };
  for(auto f : faces(pm))
  {
    const auto t = face_triangle(pm, f, i++, "map_singularities()");
    for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, pm), pm))
      angle_sum[get(vim, target(h, pm))] += texture_corner_angle(uv_at(uv, prev(h, pm)), uv_at(uv, h), uv_at(uv, next(h, pm)));
    if(!t.is_quad() || star_seen[get(fim, f)]) continue;
    // The star of this quad: walk its inner loop (a border cycle of the q's).
    Map_singularity s;
    s.star = true;
    s.point = point_at(vpm, target(t.quad_inner, pm));
    double turning = 0;
    for(halfedge_descriptor g : CGAL::halfedges_around_face(opposite(t.quad_inner, pm), pm))
    {
      const halfedge_descriptor inner = opposite(g, pm); // q_{k+1} -> q_k in its quad Q_k
      star_seen[get(fim, face(inner, pm))] = 1;
      const halfedge_descriptor before = prev(inner, pm); // ends at q_{k+1}
      const double theta_k = texture_corner_angle(uv_at(uv, prev(inner, pm)), uv_at(uv, inner), uv_at(uv, next(inner, pm)));
      const double theta_k1 = texture_corner_angle(uv_at(uv, prev(before, pm)), uv_at(uv, before), uv_at(uv, inner));
      turning += std::acos(-1.0) - theta_k - theta_k1;
      s.uv.push_back(uv_at(uv, inner));
    }
    s.quarter_index = quarters(1 + turning / two_pi);
    if(s.quarter_index != 0) result.push_back(std::move(s));
  }
  for(auto v : vertices(pm))
  {
    if(is_border(v, pm) || halfedge(v, pm) == boost::graph_traits<PolygonMesh>::null_halfedge()) continue;
    const int q = quarters(1 - angle_sum[get(vim, v)] / two_pi);
    if(q == 0) continue;
    Map_singularity s;
    s.point = point_at(vpm, v);
    s.quarter_index = q;
    for(halfedge_descriptor h : CGAL::halfedges_around_target(halfedge(v, pm), pm))
    {
      const Point2d x = uv_at(uv, h);
      bool known = false;
      for(const Point2d& y : s.uv) known = known || y == x;
      if(!known) s.uv.push_back(x);
    }
    result.push_back(std::move(s));
  }
  return result;
}

// "+1", "-1/4", "+3/2": an index given in quarters.
inline std::string index_label(int quarters)
{
  int num = quarters, den = 4;
  while(den > 1 && num % 2 == 0) { num /= 2; den /= 2; }
  std::string s = (num > 0 ? "+" : "") + std::to_string(num);
  if(den > 1) s += "/" + std::to_string(den);
  return s;
}

} // namespace internal
} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_INTERNAL_OUTPUT_FACES_H
