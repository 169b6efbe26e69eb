// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_CUT_GRAPH_H
#define CGAL_QUAD_COVER_CUT_GRAPH_H

/// \file cut_graph.h
/// Combing the frame field along a dual spanning tree and the cut graph that opens every
/// connected component into a disk (DESIGN §2).

#include <CGAL/Quad_cover/singularities.h>

#include <boost/pending/disjoint_sets.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>
#include <limits>
#include <queue>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Quad_cover {

/// \ingroup PkgQuadCoverAnalysis
/// What `compute_cut_graph()` found.
struct Cut_graph_report
{
  std::size_t cut_edges = 0;      ///< edges in the pruned cut graph
  std::size_t components = 0;     ///< connected components of the mesh
  std::size_t boundary_loops = 0; ///< boundary loops of the mesh
  std::size_t dual_tree_edges = 0; ///< edges of the dual spanning forest (number of faces minus number of components)
  /// Euler characteristic of the cut mesh, per component (1 for a disk), components numbered
  /// in the order of their first face
  std::vector<long> cut_mesh_euler_characteristic;
};

namespace internal {

// The edges' lengths for the tree-cotree: parameters::edge_weight_map() when given (checked:
// a negative or NaN length would break the shortest paths), else the edge lengths.
template <class TriangleMesh, class Setup, class WeightMap>
void check_edge_weights(const TriangleMesh& tm, const Setup& S, const WeightMap& weight)
{
  for(auto e : edges(tm))
  {
    const double w = double(get(weight, e));
    if(!(w >= 0) || !std::isfinite(w))
      throw Invalid_input(edge_name(halfedge(e, tm), tm, S.vim) + ": its edge_weight_map value " + std::to_string(w) +
                          " is not a non-negative finite length");
  }
}

// Step 1a, the tree T: a shortest-path forest grown from the singular and boundary vertices
// (from the first vertex in point order in a component without them; ties broken by point
// order, so nothing depends on the vertex order).
struct Shortest_path_forest
{
  std::vector<double> dist; // by vertex index: distance to the nearest source
  std::vector<char> in_tree; // by edge key: the edge is a parent edge of T
};

template <class TriangleMesh, class Setup, class WeightMap, class SingularityRange>
Shortest_path_forest shortest_path_forest(const TriangleMesh& tm, const Setup& S, const WeightMap& weight,
                                          const SingularityRange& singularities)
{
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  const std::size_t nv = num_vertices(tm);
  std::vector<vertex_descriptor> by_point(vertices(tm).begin(), vertices(tm).end());
  std::vector<Vec3> point(nv);
  for(auto v : vertices(tm)) point[get(S.vim, v)] = to_vec3(get(S.vpm, v));
  std::sort(by_point.begin(), by_point.end(), [&](vertex_descriptor a, vertex_descriptor b) {
    const Vec3 &p = point[get(S.vim, a)], &q = point[get(S.vim, b)];
    return std::lexicographical_compare(p.data(), p.data() + 3, q.data(), q.data() + 3) ||
           (p == q && get(S.vim, a) < get(S.vim, b));
  });
  std::vector<std::size_t> rank(nv);
  for(std::size_t i = 0; i < nv; ++i) rank[get(S.vim, by_point[i])] = i;
  Shortest_path_forest T;
  T.dist.assign(nv, std::numeric_limits<double>::infinity());
  std::vector<double>& dist = T.dist;
  std::vector<std::size_t> parent_edge(nv, std::size_t(-1)), parent_rank(nv, std::size_t(-1));
  using Entry = std::pair<double, std::size_t>; // (distance, rank)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  auto add_source = [&](vertex_descriptor v) {
    if(dist[get(S.vim, v)] != 0) { dist[get(S.vim, v)] = 0; heap.push({0.0, rank[get(S.vim, v)]}); }
  };
  // sources: the singular and boundary vertices (the features the cut must reach)
  for(const auto& sing : singularities) add_source(sing.vertex);
  for(auto v : vertices(tm))
    if(!is_isolated(v, tm) && is_border(v, tm)) add_source(v);
  for(vertex_descriptor root : by_point)
  {
    if(heap.empty())
    {
      if(dist[get(S.vim, root)] < std::numeric_limits<double>::infinity()) continue;
      add_source(root); // a component without features: its first vertex
    }
    while(!heap.empty())
    {
      const Entry top = heap.top();
      heap.pop();
      const vertex_descriptor u = by_point[top.second];
      const std::size_t iu = get(S.vim, u);
      if(top.first > dist[iu]) continue;
      for(auto h : CGAL::halfedges_around_target(u, tm))
      {
        const std::size_t iw = get(S.vim, source(h, tm));
        const double d = dist[iu] + double(get(weight, edge(h, tm)));
        if(d < dist[iw] || (d == dist[iw] && rank[iu] < parent_rank[iw]))
        {
          const bool shorter = d < dist[iw];
          dist[iw] = d;
          parent_edge[iw] = edge_key(h, tm, S.him);
          parent_rank[iw] = rank[iu];
          if(shorter) heap.push({d, rank[iw]});
        }
      }
    }
  }
  T.in_tree.assign(num_halfedges(tm), 0);
  for(std::size_t v = 0; v < nv; ++v)
    if(parent_edge[v] != std::size_t(-1)) T.in_tree[parent_edge[v]] = 1;
  return T;
}

// Step 1b, the cotree: a spanning forest of the dual graph (faces, joined across interior
// edges) by Kruskal's algorithm, which minimizes: edges off T first, longest loops
// σ(e) = d(u) + |e| + d(v) first; edges of T only where needed (on meshes with boundary a path
// of T can separate faces). The edges sorted once by (key, edge index), Boost's disjoint sets
// on the faces: ties go to the lower edge index, so the tree does not depend on a heap's order.
// Returns the tree's edges by edge key.
template <class TriangleMesh, class Setup, class WeightMap>
std::vector<char> dual_spanning_tree(const TriangleMesh& tm, const Setup& S, const WeightMap& weight,
                                     const Shortest_path_forest& T, std::size_t& tree_edges)
{
  using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;
  struct Dual_edge
  {
    double key;
    std::size_t index;
    halfedge_descriptor h;
  };
  std::vector<Dual_edge> order;
  order.reserve(num_halfedges(tm) / 2);
  for(auto e : edges(tm))
    if(!is_border(e, tm))
    {
      const halfedge_descriptor h = halfedge(e, tm);
      const std::size_t k = edge_key(h, tm, S.him);
      const double sigma = T.dist[get(S.vim, source(h, tm))] + double(get(weight, e)) + T.dist[get(S.vim, target(h, tm))];
      order.push_back({T.in_tree[k] ? sigma : -sigma, k, h});
    }
  std::sort(order.begin(), order.end(), [](const Dual_edge& a, const Dual_edge& b) {
    return a.key < b.key || (a.key == b.key && a.index < b.index);
  });
  const std::size_t nf = num_faces(tm);
  std::vector<std::size_t> set_rank(nf, 0), set_parent(nf, 0);
  boost::disjoint_sets<std::size_t*, std::size_t*> sets(set_rank.data(), set_parent.data());
  for(std::size_t f = 0; f < nf; ++f) sets.make_set(f);
  std::vector<char> in_tree(num_halfedges(tm), 0);
  tree_edges = 0;
  for(const Dual_edge& d : order)
  {
    const std::size_t a = sets.find_set(std::size_t(get(S.fim, face(d.h, tm))));
    const std::size_t b = sets.find_set(std::size_t(get(S.fim, face(opposite(d.h, tm), tm))));
    if(a == b) continue;
    sets.link(a, b);
    in_tree[d.index] = 1;
    ++tree_edges;
  }
  return in_tree;
}

// Step 2, combing: breadth-first over the dual tree, s_j = s_i + p_ij (mod 4), and the
// connected components on the way (numbered in the order of their first face).
struct Combing
{
  std::vector<int> rotation;  // s_f by face index
  std::vector<int> component; // by face index
  std::size_t components = 0;
};

template <class TriangleMesh, class Setup, class PeriodJumpMap>
Combing comb(const TriangleMesh& tm, const Setup& S, const std::vector<char>& in_tree, const PeriodJumpMap& period_jumps)
{
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  Combing C;
  std::vector<int>& s = C.rotation;
  s.assign(num_faces(tm), -1);
  C.component.assign(num_faces(tm), -1);
  std::vector<face_descriptor> queue;
  for(face_descriptor root : faces(tm))
  {
    if(s[get(S.fim, root)] >= 0) continue;
    const int c = int(C.components++);
    s[get(S.fim, root)] = 0;
    C.component[get(S.fim, root)] = c;
    queue.assign(1, root);
    for(std::size_t q = 0; q < queue.size(); ++q)
      for(auto h : CGAL::halfedges_around_face(halfedge(queue[q], tm), tm))
      {
        if(!in_tree[edge_key(h, tm, S.him)]) continue;
        const face_descriptor g = face(opposite(h, tm), tm);
        if(s[get(S.fim, g)] >= 0) continue;
        s[get(S.fim, g)] = matching(s[get(S.fim, queue[q])] + get(period_jumps, h));
        C.component[get(S.fim, g)] = c;
        queue.push_back(g);
      }
  }
  return C;
}

// Step 3, the cut graph: the interior edges off the dual tree, pruned from their dangling ends
// as long as the free end is neither singular nor on the boundary. Returns the cut by edge key;
// `degree` receives each vertex's number of cut edges.
template <class TriangleMesh, class Setup, class SingularityRange>
std::vector<char> pruned_cut(const TriangleMesh& tm, const Setup& S, const std::vector<char>& in_tree,
                             const SingularityRange& singularities, std::vector<int>& degree)
{
  const std::size_t nv = num_vertices(tm);
  std::vector<char> keep(nv, 0), cut(num_halfedges(tm), 0);
  degree.assign(nv, 0);
  for(const auto& sing : singularities) keep[get(S.vim, sing.vertex)] = 1;
  for(auto v : vertices(tm)) if(is_border(v, tm)) keep[get(S.vim, v)] = 1;
  for(auto e : edges(tm))
    if(!is_border(e, tm) && !in_tree[edge_key(halfedge(e, tm), tm, S.him)])
    {
      cut[edge_key(halfedge(e, tm), tm, S.him)] = 1;
      ++degree[get(S.vim, source(halfedge(e, tm), tm))];
      ++degree[get(S.vim, target(halfedge(e, tm), tm))];
    }
  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> leaves;
  for(auto v : vertices(tm))
    if(degree[get(S.vim, v)] == 1 && !keep[get(S.vim, v)]) leaves.push_back(v);
  while(!leaves.empty())
  {
    const auto v = leaves.back();
    leaves.pop_back();
    if(degree[get(S.vim, v)] != 1) continue;
    for(auto h : CGAL::halfedges_around_target(v, tm))
    {
      if(!cut[edge_key(h, tm, S.him)]) continue;
      cut[edge_key(h, tm, S.him)] = 0;
      --degree[get(S.vim, v)];
      const auto w = source(h, tm);
      if(--degree[get(S.vim, w)] == 1 && !keep[get(S.vim, w)]) leaves.push_back(w);
      break;
    }
  }
  return cut;
}

// The report's counts: boundary loops, cut edges, the Euler characteristic of the cut mesh per
// component (faces − edges, a cut edge counted twice, + the wedges of every vertex).
template <class TriangleMesh, class Setup>
void count_cut_mesh(const TriangleMesh& tm, const Setup& S, const Combing& C, const std::vector<char>& cut,
                    const std::vector<int>& degree, Cut_graph_report& report)
{
  std::vector<char> seen(num_halfedges(tm), 0);
  for(auto h : halfedges(tm))
    if(is_border(h, tm) && !seen[get(S.him, h)])
    {
      ++report.boundary_loops;
      for(auto g : CGAL::halfedges_around_face(h, tm)) seen[get(S.him, g)] = 1;
    }
  report.components = C.components;
  report.cut_mesh_euler_characteristic.assign(C.components, 0);
  auto& chi = report.cut_mesh_euler_characteristic;
  auto component_of = [&](auto h) { return C.component[get(S.fim, face(is_border(h, tm) ? opposite(h, tm) : h, tm))]; };
  for(auto f : faces(tm)) ++chi[C.component[get(S.fim, f)]];
  for(auto e : edges(tm))
  {
    const bool on_cut = cut[edge_key(halfedge(e, tm), tm, S.him)];
    chi[component_of(halfedge(e, tm))] -= on_cut ? 2 : 1;
    report.cut_edges += on_cut;
  }
  for(auto v : vertices(tm))
  {
    if(is_isolated(v, tm)) continue;
    const int d = degree[get(S.vim, v)];
    chi[component_of(halfedge(v, tm))] += is_border(v, tm) ? d + 1 : (std::max)(d, 1); // wedges of v in the cut mesh
  }
}

} // namespace internal

/// \ingroup PkgQuadCoverAnalysis
/// Combs the frame field and computes the cut graph.
///
/// 1. Tree-cotree: a shortest-path forest grown from the singular and boundary vertices, then a
///    spanning tree of the dual graph (Kruskal's algorithm with Boost's disjoint sets, border
///    edges left out) that avoids that forest and prefers edges that close long loops (as
///    Erickson and Whittlesey's greedy system of loops): the cut joins the singularities and
///    boundary loops by short paths of short edges. One tree per connected component; the
///    forest does not depend on the vertex order, and ties in the dual tree go to the lower
///    edge index.
/// 2. Combing: each face's frame is re-indexed by a rotation `s_f` (its combed frame is
///    `(K_{f,s_f}, K_{f,s_f+1})`) so that every dual-tree edge has matching 0. The period jumps
///    are rewritten in place: `p′_ij = p_ij + s_i − s_j` (exact; indices do not change).
/// 3. Cut graph: the interior edges the tree does not cross, with dangling edges pruned as
///    long as their free end is neither singular nor on the boundary. It joins every
///    singularity, every boundary loop and the `2g` handle loops; cutting along it leaves one
///    topological disk per component. Non-zero matchings occur only on cut edges.
///
/// \tparam TriangleMesh a model of `FaceListGraph`, `EdgeListGraph`, `HalfedgeListGraph` and
///         `VertexListGraph`
/// \tparam PeriodJumpMap a `ReadWritePropertyMap` from halfedges to `int`
/// \tparam SingularityRange a range of `Singularity<vertex_descriptor>` (as returned by
///         `compute_singularities()`)
/// \tparam SeamMap a `WritablePropertyMap` from edges to `bool`, true on cut edges (false on
///         border edges); it is the edge map `CGAL::Seam_mesh` takes
/// \param tm the mesh, a triangle mesh (see `Invalid_input` for what is rejected)
/// \param period_jumps the period jumps written by `compute_period_jumps()`; rewritten in place
///        with the combed period jumps
/// \param singularities the singular vertices, as returned by `compute_singularities()`: the
///        cut graph reaches each of them
/// \param seams receives, for every edge, whether it is on the cut graph
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `tm`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `vertex_descriptor` as key and
///                    `Kernel::Point_3` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{an instance of a geometric traits class}
///     \cgalParamType{a model of `Kernel`}
///     \cgalParamDefault{a kernel deduced from the point type, using `CGAL::Kernel_traits`}
///     \cgalParamExtra{its `Collinear_3` decides which faces are degenerate, exactly with
///                     `CGAL::Exact_predicates_inexact_constructions_kernel`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{a property map associating to each vertex of `tm` a unique index
///                           between `0` and `num_vertices(tm) - 1`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `vertex_descriptor` as key and
///                    `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map}
///     \cgalParamExtra{error messages name vertices by this index}
///   \cgalParamNEnd
///   \cgalParamNBegin{halfedge_index_map}
///     \cgalParamDescription{a property map associating to each halfedge of `tm` a unique index
///                           between `0` and `num_halfedges(tm) - 1`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `halfedge_descriptor` as key and
///                    `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map}
///   \cgalParamNEnd
///   \cgalParamNBegin{face_index_map}
///     \cgalParamDescription{a property map associating to each face of `tm` a unique index
///                           between `0` and `num_faces(tm) - 1`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `face_descriptor` as key and
///                    `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map}
///     \cgalParamExtra{error messages name faces by this index}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::edge_weight_map}
///     \cgalParamDescription{the lengths of the edges for the cut graph, which follows shortest paths
///                           for them}
///     \cgalParamType{a model of `ReadablePropertyMap` with `edge_descriptor` as key and `double` as
///                    value type}
///     \cgalParamDefault{the Euclidean edge length}
///     \cgalParamExtra{a negative or non-finite value is refused (`Invalid_input` naming the edge)}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::face_rotation_map}
///     \cgalParamDescription{receives the rotation `s_f` by which step 2 re-indexed the frame of
///                           each face}
///     \cgalParamType{a model of `WritablePropertyMap` with `face_descriptor` as key and `int` as
///                    value type, in 0..3}
///     \cgalParamDefault{unused}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \throws Invalid_input if the mesh is invalid, or a value of `parameters::edge_weight_map()`
///         is negative or not finite
template <class TriangleMesh, class PeriodJumpMap, class SingularityRange, class SeamMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Cut_graph_report compute_cut_graph(const TriangleMesh& tm, PeriodJumpMap period_jumps,
                                   const SingularityRange& singularities, SeamMap seams,
                                   const NamedParameters& np = CGAL::parameters::default_values())
{
  using edge_descriptor = typename boost::graph_traits<TriangleMesh>::edge_descriptor;
  const internal::Mesh_setup<TriangleMesh, NamedParameters> S(tm, np, false); // lengths only: no face bases
  auto length = boost::make_function_property_map<edge_descriptor>([&](edge_descriptor e) {
    const auto h = halfedge(e, tm);
    return (internal::to_vec3(get(S.vpm, target(h, tm))) - internal::to_vec3(get(S.vpm, source(h, tm)))).norm();
  });
  const auto weight = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::edge_weight_map), length);
  internal::check_edge_weights(tm, S, weight);

  Cut_graph_report report;
  // 1. tree-cotree, 2. combing, 3. the pruned cut graph
  const internal::Shortest_path_forest T = internal::shortest_path_forest(tm, S, weight, singularities);
  const std::vector<char> in_tree = internal::dual_spanning_tree(tm, S, weight, T, report.dual_tree_edges);
  const internal::Combing C = internal::comb(tm, S, in_tree, period_jumps);
  std::vector<int> degree;
  const std::vector<char> cut = internal::pruned_cut(tm, S, in_tree, singularities, degree);
  internal::count_cut_mesh(tm, S, C, cut, degree, report);

  // p'_ij = p_ij + s_i − s_j on interior edges (exact; indices do not change), 0 on the border
  std::vector<int> combed(num_halfedges(tm), 0);
  for(auto h : halfedges(tm))
    if(!is_border_edge(h, tm))
      combed[get(S.him, h)] = get(period_jumps, h) + C.rotation[get(S.fim, face(h, tm))] - C.rotation[get(S.fim, face(opposite(h, tm), tm))];
  for(auto h : halfedges(tm)) put(period_jumps, h, combed[get(S.him, h)]);
  for(edge_descriptor e : edges(tm)) put(seams, e, bool(cut[internal::edge_key(halfedge(e, tm), tm, S.him)]));
  if constexpr(!CGAL::parameters::is_default_parameter<NamedParameters, internal_np::face_rotation_map_t>::value)
  {
    auto rot = CGAL::parameters::get_parameter(np, internal_np::face_rotation_map);
    for(auto f : faces(tm)) put(rot, f, C.rotation[get(S.fim, f)]);
  }
  return report;
}

} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_CUT_GRAPH_H
