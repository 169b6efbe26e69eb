// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_QUAD_STAR_CHECKS_H
#define CGAL_QUAD_COVER_QUAD_STAR_CHECKS_H

/// \file quad_star_checks.h
/// Exact-predicate checks of degenerate quad stars (DESIGN §4.5).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Quad_cover {

/// \ingroup PkgQuadCoverChecks
/// Why a quad of a degenerate quad star failed `check_quad_stars()`.
enum class Quad_star_defect
{
  q_not_at_center,      ///< an inner vertex `q_k` is not exactly at the star's centre `p` (= `q_0`)
  collinear_corners,    ///< `p`, `a_k`, `a_{k+1}` are collinear: the quad covers no area
  texture_not_convex,   ///< the (u, v) quad is not strictly convex and positively oriented: the bilinear map is not injective
  shared_edge_mismatch  ///< the (u, v) values of the edge `(q_k, a_k)` shared with `Q_{k−1}` are not related by a grid automorphism
};

/// \ingroup PkgQuadCoverChecks
/// One failed check.
struct Quad_star_failure
{
  std::size_t star = 0;     ///< the star, numbered in the order they were found
  std::size_t quad = 0;     ///< `k`: the quad `Q_k` of that star, counted from the border halfedge found first
  Quad_star_defect defect = Quad_star_defect::q_not_at_center; ///< what failed
  std::string message;      ///< the same in words
};

/// \ingroup PkgQuadCoverChecks
/// The result of `check_quad_stars()`.
struct Quad_star_check_report
{
  std::size_t stars = 0;                 ///< degenerate quad stars found
  std::size_t quads = 0;                 ///< quads checked
  std::vector<Quad_star_failure> failures; ///< every failed check, in star and quad order
  /// whether every quad of every star passed.
  bool ok() const { return failures.empty(); }
};

namespace internal {

// The points and (u, v) values at the corners of a star's quads, as doubles.
template <class PolygonMesh, class VertexPointMap, class UVMap>
struct Quad_star_corners
{
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using halfedge_descriptor = typename boost::graph_traits<PolygonMesh>::halfedge_descriptor;
  const PolygonMesh& pm;
  VertexPointMap vpm;
  const UVMap& uv;

  K::Point_3 point(halfedge_descriptor h) const
  {
    const auto p = get(vpm, target(h, pm));
    return K::Point_3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  Eigen::Vector2d value(halfedge_descriptor h) const
  {
    const auto t = get(uv, h);
    return Eigen::Vector2d(CGAL::to_double(t.x()), CGAL::to_double(t.y()));
  }
};

// The border cycle through `b0` (its halfedges marked in `visited`): into `inner`, its inner
// edges h_k = opposite(b_k) = q_{k+1} -> q_k; whether every one is an edge of a quad, that is
// whether the cycle is the inner loop of a star.
template <class PolygonMesh, class HalfedgeIndexMap>
bool star_inner_loop(const PolygonMesh& pm, typename boost::graph_traits<PolygonMesh>::halfedge_descriptor b0,
                     const HalfedgeIndexMap& him, std::vector<char>& visited,
                     std::vector<typename boost::graph_traits<PolygonMesh>::halfedge_descriptor>& inner)
{
  bool quads = true;
  for(auto b : CGAL::halfedges_around_face(b0, pm))
  {
    visited[get(him, b)] = 1;
    const auto h = opposite(b, pm);
    quads = quads && CGAL::halfedges_around_face(h, pm).size() == 4;
    inner.push_back(h);
  }
  return quads;
}

// Check 4 on the edge (q_k, a_k) with values (yq, ya) in the chart of Q_k and (xq, xa) in that
// of Q_{k−1}: `r` of x ↦ J^r x + d from the edge directions, then the translations found at q_k
// and at a_k agree to `tolerance`.
inline bool related_by_grid_automorphism(const Eigen::Vector2d& yq, const Eigen::Vector2d& ya, const Eigen::Vector2d& xq,
                                         const Eigen::Vector2d& xa, double tolerance)
{
  double best_err = 1e300;
  Eigen::Matrix2d J;
  J << 0, -1, 1, 0;
  Eigen::Matrix2d R = Eigen::Matrix2d::Identity(), Rbest = R;
  for(int r = 0; r < 4; ++r, R = J * R)
  {
    const double e = ((ya - yq) - R * (xa - xq)).norm();
    if(e < best_err) { best_err = e; Rbest = R; }
  }
  const Eigen::Vector2d dq = yq - Rbest * xq, da = ya - Rbest * xa;
  return (dq - da).cwiseAbs().maxCoeff() <= tolerance;
}

// Checks 1 to 4 on the quad Q_k of the star with inner edges `inner` and centre `p`; every
// failure goes to `fail(k, defect, message)`.
template <class PolygonMesh, class Corners, class Fail>
void check_star_quad(const PolygonMesh& pm, const Corners& C,
                     const std::vector<typename boost::graph_traits<PolygonMesh>::halfedge_descriptor>& inner,
                     std::size_t k, const typename Corners::K::Point_3& p, double scale, const Fail& fail)
{
  using K = typename Corners::K;
  using halfedge_descriptor = typename boost::graph_traits<PolygonMesh>::halfedge_descriptor;
  auto p2 = [](const Eigen::Vector2d& x) { return typename K::Point_2(x.x(), x.y()); };
  const std::size_t n = inner.size();
  const halfedge_descriptor h = inner[k], h1 = next(h, pm), h2 = next(h1, pm), h3 = next(h2, pm);
  if(C.point(h) != p || C.point(h3) != p) fail(k, Quad_star_defect::q_not_at_center, "an inner vertex is not at the centre");
  if(CGAL::collinear(C.point(h), C.point(h1), C.point(h2)))
    fail(k, Quad_star_defect::collinear_corners, "the centre and the two outer corners are collinear");
  const Eigen::Vector2d x[4] = {C.value(h), C.value(h1), C.value(h2), C.value(h3)}; // q_k, a_k, a_{k+1}, q_{k+1}
  bool convex = true;
  for(int c = 0; c < 4; ++c)
    convex = convex && CGAL::orientation(p2(x[c]), p2(x[(c + 1) % 4]), p2(x[(c + 2) % 4])) == CGAL::LEFT_TURN;
  if(!convex) fail(k, Quad_star_defect::texture_not_convex, "the (u, v) quad is not strictly convex and counter-clockwise");

  // The edge (q_k, a_k) shared with Q_{k-1}.
  const halfedge_descriptor g = inner[(k + n - 1) % n], g2 = next(next(g, pm), pm), g3 = next(g2, pm);
  if(opposite(h1, pm) != g3)
  {
    fail(k, Quad_star_defect::shared_edge_mismatch, "the quad does not share the edge (q_k, a_k) with the previous quad");
    return;
  }
  // chart of Q_k: y; of Q_{k-1}: x
  if(!related_by_grid_automorphism(x[0], x[1], C.value(g3), C.value(g2), 1e-9 * scale))
    fail(k, Quad_star_defect::shared_edge_mismatch,
         "the values on the edge (q_k, a_k) shared with the previous quad differ by more than a grid automorphism");
}

// Checks every quad of the star numbered `star` with inner edges `inner`, into `report`.
template <class PolygonMesh, class Corners>
void check_star(const PolygonMesh& pm, const Corners& C,
                const std::vector<typename boost::graph_traits<PolygonMesh>::halfedge_descriptor>& inner, std::size_t star,
                Quad_star_check_report& report)
{
  // border b = q_k -> q_{k+1}; h = opposite(b) = q_{k+1} -> q_k; next(h) = q_k -> a_k, ...
  double scale = 1;
  for(auto h : inner)
    for(auto g : CGAL::halfedges_around_face(h, pm)) scale = (std::max)(scale, C.value(g).cwiseAbs().maxCoeff());
  const auto p = C.point(inner[0]);
  auto fail = [&](std::size_t k, Quad_star_defect d, const std::string& what) {
    std::ostringstream s;
    s << "quad star " << star << ", quad " << k << ": " << what;
    report.failures.push_back({star, k, d, s.str()});
  };
  for(std::size_t k = 0; k < inner.size(); ++k)
  {
    ++report.quads;
    check_star_quad(pm, C, inner, k, p, scale, fail);
  }
}

} // namespace internal

/// \ingroup PkgQuadCoverChecks
/// Checks every degenerate quad star of `pm` (the output of `parameterize_with_quad_stars()`).
///
/// A star is found as a border cycle `q_0 q_1 … q_{n−1}` whose every edge is an edge of a
/// quadrilateral face `Q_k = (q_k, a_k, a_{k+1}, q_{k+1})` (its inner loop). For each quad it
/// checks, with the exact predicates of `Exact_predicates_inexact_constructions_kernel` on the
/// stored double values:
/// 1. `q_k` is exactly the same point as `q_0` (the centre `p`);
/// 2. `p`, `a_k`, `a_{k+1}` are not collinear;
/// 3. the (u, v) polygon of `Q_k` makes four strict left turns: it is strictly convex and
///    positively oriented, so the bilinear map on `Q_k` is injective;
/// 4. the edge `(q_k, a_k)` it shares with `Q_{k−1}` is the same edge, and the two charts'
///    values on it are related by one grid automorphism `x ↦ J^r x + d`: `r` is taken from the
///    edge directions, and the translations found at `q_k` and at `a_k` agree to
///    1e-9 · max(1, largest |u|, |v| of the star). This is the one floating-point tolerance: the
///    values come from a floating-point solve. Where no seam crosses the star the two charts'
///    values are bitwise equal.
///
/// Every failure is reported; nothing is changed. A mesh whose real border runs along quads is
/// read as a star too and fails check 1.
///
/// \tparam PolygonMesh a model of `FaceListGraph` and `HalfedgeListGraph`
/// \tparam UVMap a `ReadablePropertyMap` from halfedges to a 2D point (the corner of `face(h)` at `target(h)`)
/// \param pm the mesh with its quad stars
/// \param uv the corner texture coordinates of its faces
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `pm`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `vertex_descriptor` as key and
///                    `Kernel::Point_3` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, pm)`}
///     \cgalParamExtra{the coordinates are converted to `double`, on which the predicates are
///                     evaluated exactly}
///   \cgalParamNEnd
///   \cgalParamNBegin{halfedge_index_map}
///     \cgalParamDescription{a property map associating to each halfedge of `pm` a unique index}
///     \cgalParamType{a model of `ReadablePropertyMap` with `halfedge_descriptor` as key and
///                    `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map}
///     \cgalParamExtra{the indices need not be consecutive (those of a `Surface_mesh` with removed
///                     elements are accepted)}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the stars and quads found and every failed check
template <class PolygonMesh, class UVMap, class NamedParameters = CGAL::parameters::Default_named_parameters>
Quad_star_check_report check_quad_stars(const PolygonMesh& pm, const UVMap& uv,
                                        const NamedParameters& np = CGAL::parameters::default_values())
{
  using halfedge_descriptor = typename boost::graph_traits<PolygonMesh>::halfedge_descriptor;
  const auto vpm = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                                      get_const_property_map(CGAL::vertex_point, pm));
  const internal::Quad_star_corners<PolygonMesh, std::remove_const_t<decltype(vpm)>, UVMap> corners{pm, vpm, uv};

  Quad_star_check_report report;
  const auto him = CGAL::get_initialized_halfedge_index_map(pm, np);
  std::size_t nh = 0; // indices may exceed num_halfedges() on a Surface_mesh with garbage
  for(halfedge_descriptor h : halfedges(pm)) nh = (std::max)(nh, std::size_t(get(him, h)) + 1);
  std::vector<char> visited(nh, 0);
  for(halfedge_descriptor b0 : halfedges(pm))
  {
    if(!is_border(b0, pm) || visited[get(him, b0)]) continue;
    // The border cycle through b0; a star if every edge belongs to a quad.
    std::vector<halfedge_descriptor> inner; // h_k = q_{k+1} -> q_k, the inner edge of Q_k
    if(!internal::star_inner_loop(pm, b0, him, visited, inner)) continue;
    internal::check_star(pm, corners, inner, report.stars++, report);
  }
  return report;
}

} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_QUAD_STAR_CHECKS_H
