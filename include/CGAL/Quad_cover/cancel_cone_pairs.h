// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_CANCEL_CONE_PAIRS_H
#define CGAL_QUAD_COVER_CANCEL_CONE_PAIRS_H

/// \file cancel_cone_pairs.h
/// Cancelling close cones of opposite index by a change of matching (DESIGN §1).

#include <CGAL/Quad_cover/errors.h>
#include <CGAL/Quad_cover/features.h>
#include <CGAL/Quad_cover/parameters.h>
#include <CGAL/Quad_cover/singularities.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Quad_cover {

namespace internal {

inline void check_cancellation_distance(double d)
{
  if(!(d >= 0) || !std::isfinite(d)) throw Invalid_input("the cone cancellation distance must be non-negative and finite");
}

// cancel_cone_pairs() on the singularities of the jumps, already computed: the cancelled ones
// are taken out of the list.
template <class TriangleMesh, class PeriodJumpMap, class NamedParameters>
std::size_t cancel_cone_pairs(const TriangleMesh& tm, PeriodJumpMap period_jumps, double max_distance,
                              std::vector<Singularity<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>>& singularities,
                              const NamedParameters& np)
{
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;
  check_cancellation_distance(max_distance);
  if(max_distance == 0) return 0;
  const auto vpm = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                                      get_const_property_map(CGAL::vertex_point, tm));
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  const auto him = CGAL::get_initialized_halfedge_index_map(tm, np);
  const std::size_t nv = num_vertices(tm);
  std::vector<int> quarter(nv, 0);
  for(const auto& x : singularities) quarter[get(vim, x.vertex)] = x.quarter_index;

  const std::vector<char> feature = internal::feature_halfedges(tm, him, np);
  std::vector<vertex_descriptor> vertex_of(nv);
  std::vector<char> open(nv, 0); // may be on a path: interior and on no feature edge
  for(vertex_descriptor v : vertices(tm))
  {
    vertex_of[get(vim, v)] = v;
    if(is_border(v, tm) || internal::is_isolated(v, tm)) continue;
    bool on_feature = false;
    if(!feature.empty())
      for(halfedge_descriptor h : CGAL::halfedges_around_target(v, tm)) on_feature = on_feature || feature[get(him, h)];
    open[get(vim, v)] = !on_feature;
  }

  // Dijkstra from vertex a over open vertices, within max_distance: visit(b, d) for every vertex
  // settled; via[b] is the halfedge b was reached by.
  constexpr double unreached = std::numeric_limits<double>::infinity();
  std::vector<double> dist(nv, unreached);
  std::vector<halfedge_descriptor> via(nv);
  std::vector<std::size_t> touched;
  auto search = [&](std::size_t a, const std::function<void(std::size_t, double)>& visit) {
    for(std::size_t x : touched) dist[x] = unreached;
    touched.assign(1, a);
    using Item = std::pair<double, std::size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    dist[a] = 0;
    queue.push({0.0, a});
    while(!queue.empty())
    {
      const auto [d, x] = queue.top();
      queue.pop();
      if(d > dist[x]) continue;
      visit(x, d);
      for(halfedge_descriptor h : CGAL::halfedges_around_source(vertex_of[x], tm))
      {
        const std::size_t y = get(vim, target(h, tm));
        if(!open[y]) continue;
        const double dy = d + (internal::to_vec3(get(vpm, target(h, tm))) - internal::to_vec3(get(vpm, source(h, tm)))).norm();
        if(dy <= max_distance && dy < dist[y])
        {
          if(dist[y] == unreached) touched.push_back(y);
          dist[y] = dy;
          via[y] = h;
          queue.push({dy, y});
        }
      }
    }
  };

  std::vector<std::tuple<double, std::size_t, std::size_t>> candidates; // (distance, +1/4 cone, −1/4 cone)
  for(std::size_t a = 0; a < nv; ++a)
    if(quarter[a] == 1 && open[a])
      search(a, [&](std::size_t b, double d) {
        if(quarter[b] == -1) candidates.emplace_back(d, a, b);
      });
  std::sort(candidates.begin(), candidates.end());
  std::vector<char> used(nv, 0);
  std::size_t pairs = 0;
  for(const auto& [d, a, b] : candidates)
  {
    if(used[a] || used[b]) continue;
    used[a] = used[b] = 1;
    ++pairs;
    search(a, [](std::size_t, double) {});
    for(std::size_t x = b; x != a;) // h = (y → x): a quarter of index moves from y to x
    {
      const halfedge_descriptor h = via[x];
      put(period_jumps, h, get(period_jumps, h) + 1);
      put(period_jumps, opposite(h, tm), get(period_jumps, opposite(h, tm)) - 1);
      x = get(vim, source(h, tm));
    }
  }
  // Only the cancelled cones change: on a path's inner vertex Σ p_h and Σ (p_h mod 4) mod 4 stay.
  if constexpr(!CGAL::parameters::is_default_parameter<NamedParameters, internal_np::singularity_index_map_t>::value)
  {
    auto out = CGAL::parameters::get_parameter(np, internal_np::singularity_index_map);
    for(vertex_descriptor v : vertices(tm))
      if(used[get(vim, v)]) put(out, v, 0);
  }
  singularities.erase(std::remove_if(singularities.begin(), singularities.end(),
                                     [&](const auto& x) { return bool(used[get(vim, x.vertex)]); }),
                      singularities.end());
  return pairs;
}

} // namespace internal

/// \ingroup PkgQuadCoverAnalysis
/// Cancels the pairs of cones of index +1/4 and −1/4 that are closer than `max_distance` along
/// edges, by changing the period jumps along a shortest edge path between them, and returns the
/// number of pairs cancelled.
///
/// The index of `v` is `4·ind(v) = 4·W_v + Σ p_h` over the halfedges `h` pointing to `v`
/// (`compute_singularities()`), so adding 1 to `p_h` and −1 to `p_opposite(h)` for `h = (a → b)`
/// moves a quarter of index from `a` to `b`. Along a path from a +1/4 cone to a −1/4 cone both
/// cones vanish and every inner vertex of the path keeps its index: Σ ind = χ still holds, the
/// matchings change only on the path's edges, and the field itself is not changed (the map no
/// longer follows it on the faces next to the path). A pair of cones closer than a grid cell
/// cannot both sit on grid points or be resolved by the grid; cancelled, its neighbourhood becomes
/// a regular grid. This is what removes most fold-overs on noisy fields (curvature directions of
/// scanned meshes have hundreds of such pairs).
///
/// Pairs are matched greedily, the closest first, each cone at most once. Paths run through
/// interior vertices on no feature edge (`parameters::feature_edge_map()`); cones on the border
/// or on a feature (feature corners) are never cancelled. Each search is a Dijkstra walk bounded
/// by `max_distance`: the cost is the number of +1/4 cones times the vertices within
/// `max_distance` of one.
///
/// \tparam TriangleMesh a model of `FaceListGraph`, `EdgeListGraph` and `HalfedgeListGraph`
/// \tparam PeriodJumpMap a `ReadWritePropertyMap` from halfedges to `int`, as written by
///         `compute_period_jumps()`
/// \param tm the mesh, a triangle mesh (see `Invalid_input` for what is rejected)
/// \param period_jumps the period jumps, in quarter turns, changed in place
/// \param max_distance the largest path length of a cancelled pair, in model length units
///        (0: nothing is cancelled); one grid cell, `1/s`, is the natural choice
/// \param np an optional sequence of named parameters: `vertex_point_map`, `geom_traits`,
///        `vertex_index_map`, `halfedge_index_map`, `face_index_map` (as for
///        `compute_singularities()`), `Quad_cover::parameters::feature_edge_map` and
///        `Quad_cover::parameters::singularity_index_map` (receives `4·ind(v)` of every vertex
///        after the cancellation)
///
/// \throws Invalid_input if `max_distance` is negative or not finite, the mesh is invalid or the
///         period jumps are not antisymmetric
template <class TriangleMesh, class PeriodJumpMap, class NamedParameters = CGAL::parameters::Default_named_parameters>
std::size_t cancel_cone_pairs(const TriangleMesh& tm, PeriodJumpMap period_jumps, double max_distance,
                              const NamedParameters& np = CGAL::parameters::default_values())
{
  internal::check_cancellation_distance(max_distance);
  if(max_distance == 0) return 0;
  auto singularities = compute_singularities(tm, period_jumps, np);
  return internal::cancel_cone_pairs(tm, period_jumps, max_distance, singularities, np);
}

} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_CANCEL_CONE_PAIRS_H
