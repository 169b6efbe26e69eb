// SPDX-License-Identifier: GPL-3.0-or-later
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

/// \ingroup PkgQuadCoverRef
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

/// \ingroup PkgQuadCoverRef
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
///    are rewritten in place: `p'_ij = p_ij + s_i − s_j` (exact; indices do not change).
/// 3. Cut graph: the interior edges the tree does not cross, with dangling edges pruned as
///    long as their free end is neither singular nor on the boundary. It joins every
///    singularity, every boundary loop and the `2g` handle loops; cutting along it leaves one
///    topological disk per component. Non-zero matchings occur only on cut edges.
///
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
/// \param np `vertex_point_map`, `geom_traits`, `face_index_map`, `edge_index_map`,
///        `halfedge_index_map`, `vertex_index_map`, `parameters::edge_weight_map()`,
///        `parameters::face_rotation_map()`
/// \throws Invalid_input if the mesh is invalid, or a value of `parameters::edge_weight_map()`
///         is negative or not finite
template <class TriangleMesh, class PeriodJumpMap, class SingularityRange, class SeamMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Cut_graph_report compute_cut_graph(const TriangleMesh& tm, PeriodJumpMap period_jumps,
                                   const SingularityRange& singularities, SeamMap seams,
                                   const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using GT = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;
  using edge_descriptor = typename boost::graph_traits<TriangleMesh>::edge_descriptor;
  using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;

  const auto vpm = internal::normalized_point_map(tm, choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm)));
  const GT gt = choose_parameter<GT>(get_parameter(np, CGAL::internal_np::geom_traits));
  internal::check_triangle_mesh(tm, vpm, gt, np);
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  const auto him = CGAL::get_initialized_halfedge_index_map(tm, np);
  const std::size_t nv = num_vertices(tm), nf = num_faces(tm), ne = num_halfedges(tm); // edges keyed by edge_key()

  // 1. Tree-cotree: a shortest-path forest T grown from the singular and boundary vertices (from
  //    the first vertex in point order in a component without them; ties broken by point order,
  //    so nothing depends on the vertex order), then a dual spanning forest that avoids T and
  //    prefers edges of long loops σ(e) = d(u) + |e| + d(v). The edges left over join
  //    neighbouring trees of T by their shortest bridges, so after pruning the cut joins the
  //    singularities and boundary loops by short paths (and, with no feature, is Erickson and
  //    Whittlesey's greedy system of loops).
  auto length = boost::make_function_property_map<edge_descriptor>([&](edge_descriptor e) {
    const halfedge_descriptor h = halfedge(e, tm);
    return (internal::to_vec3(get(vpm, target(h, tm))) - internal::to_vec3(get(vpm, source(h, tm)))).norm();
  });
  const auto weight = choose_parameter(get_parameter(np, internal_np::edge_weight_map), length);
  for(edge_descriptor e : edges(tm)) // a negative or NaN length would break the shortest paths
  {
    const double w = double(get(weight, e));
    if(!(w >= 0) || !std::isfinite(w))
      throw Invalid_input(internal::edge_name(halfedge(e, tm), tm, vim) + ": its edge_weight_map value " + std::to_string(w) +
                          " is not a non-negative finite length");
  }
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  std::vector<vertex_descriptor> by_point(vertices(tm).begin(), vertices(tm).end());
  std::vector<internal::Vec3> point(nv);
  for(auto v : vertices(tm)) point[get(vim, v)] = internal::to_vec3(get(vpm, v));
  std::sort(by_point.begin(), by_point.end(), [&](vertex_descriptor a, vertex_descriptor b) {
    const internal::Vec3 &p = point[get(vim, a)], &q = point[get(vim, b)];
    return std::lexicographical_compare(p.data(), p.data() + 3, q.data(), q.data() + 3) ||
           (p == q && get(vim, a) < get(vim, b));
  });
  std::vector<std::size_t> rank(nv);
  for(std::size_t i = 0; i < nv; ++i) rank[get(vim, by_point[i])] = i;
  std::vector<double> dist(nv, std::numeric_limits<double>::infinity());
  std::vector<std::size_t> parent_edge(nv, std::size_t(-1)), parent_rank(nv, std::size_t(-1));
  using Entry = std::pair<double, std::size_t>; // (distance, rank)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  // sources: the singular and boundary vertices (the features the cut must reach)
  for(const auto& sing : singularities)
    if(dist[get(vim, sing.vertex)] != 0) { dist[get(vim, sing.vertex)] = 0; heap.push({0.0, rank[get(vim, sing.vertex)]}); }
  for(auto v : vertices(tm))
    if(!internal::is_isolated(v, tm) && is_border(v, tm) && dist[get(vim, v)] != 0) { dist[get(vim, v)] = 0; heap.push({0.0, rank[get(vim, v)]}); }
  for(vertex_descriptor root : by_point)
  {
    if(heap.empty())
    {
      if(dist[get(vim, root)] < std::numeric_limits<double>::infinity()) continue;
      dist[get(vim, root)] = 0; // a component without features: its first vertex
      heap.push({0.0, rank[get(vim, root)]});
    }
    while(!heap.empty())
    {
      const Entry top = heap.top();
      heap.pop();
      const vertex_descriptor u = by_point[top.second];
      const std::size_t iu = get(vim, u);
      if(top.first > dist[iu]) continue;
      for(halfedge_descriptor h : CGAL::halfedges_around_target(u, tm))
      {
        const std::size_t iw = get(vim, source(h, tm));
        const double d = dist[iu] + double(get(weight, edge(h, tm)));
        if(d < dist[iw] || (d == dist[iw] && rank[iu] < parent_rank[iw]))
        {
          const bool shorter = d < dist[iw];
          dist[iw] = d;
          parent_edge[iw] = internal::edge_key(h, tm, him);
          parent_rank[iw] = rank[iu];
          if(shorter) heap.push({d, rank[iw]});
        }
      }
    }
  }
  std::vector<char> in_spt(ne, 0);
  for(std::size_t v = 0; v < nv; ++v)
    if(parent_edge[v] != std::size_t(-1)) in_spt[parent_edge[v]] = 1;
  // Kruskal minimizes: edges off T first, longest loops first; edges of T only where needed
  // (on meshes with boundary a path of T can separate faces).
  // (computed once per edge: the sort inside Kruskal reads each key about 2 log E times)
  std::vector<double> key(ne, 0.0);
  for(edge_descriptor e : edges(tm))
  {
    const halfedge_descriptor h = halfedge(e, tm);
    const double sigma = dist[get(vim, source(h, tm))] + double(get(weight, e)) + dist[get(vim, target(h, tm))];
    const std::size_t k = internal::edge_key(h, tm, him);
    key[k] = in_spt[k] ? sigma : -sigma;
  }
  // Kruskal's algorithm on the dual graph (faces, joined across interior edges): the edges sorted
  // once by (key, edge index), Boost's disjoint sets on the faces. Ties go to the lower edge
  // index, so the tree does not depend on a heap's order.
  struct Dual_edge
  {
    double key;
    std::size_t index;
    halfedge_descriptor h;
  };
  std::vector<Dual_edge> order;
  order.reserve(ne / 2);
  for(edge_descriptor e : edges(tm))
    if(!is_border(e, tm))
    {
      const halfedge_descriptor h = halfedge(e, tm);
      const std::size_t k = internal::edge_key(h, tm, him);
      order.push_back({key[k], k, h});
    }
  std::sort(order.begin(), order.end(), [](const Dual_edge& a, const Dual_edge& b) {
    return a.key < b.key || (a.key == b.key && a.index < b.index);
  });
  std::vector<std::size_t> set_rank(nf, 0), set_parent(nf, 0);
  boost::disjoint_sets<std::size_t*, std::size_t*> sets(set_rank.data(), set_parent.data());
  for(std::size_t f = 0; f < nf; ++f) sets.make_set(f);
  std::vector<char> in_tree(ne, 0);
  std::size_t tree_edges = 0;
  for(const Dual_edge& d : order)
  {
    const std::size_t a = sets.find_set(std::size_t(get(fim, face(d.h, tm)))), b = sets.find_set(std::size_t(get(fim, face(opposite(d.h, tm), tm))));
    if(a == b) continue;
    sets.link(a, b);
    in_tree[d.index] = 1;
    ++tree_edges;
  }

  // 2. Combing: breadth-first over the tree, s_j = s_i + p_ij (mod 4); components on the way.
  Cut_graph_report report;
  report.dual_tree_edges = tree_edges;
  std::vector<int> s(nf, -1), component(nf, -1);
  std::vector<face_descriptor> queue;
  for(face_descriptor root : faces(tm))
  {
    if(s[get(fim, root)] >= 0) continue;
    const int c = int(report.components++);
    s[get(fim, root)] = 0;
    component[get(fim, root)] = c;
    queue.assign(1, root);
    for(std::size_t q = 0; q < queue.size(); ++q)
      for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(queue[q], tm), tm))
      {
        if(!in_tree[internal::edge_key(h, tm, him)]) continue;
        const face_descriptor g = face(opposite(h, tm), tm);
        if(s[get(fim, g)] >= 0) continue;
        s[get(fim, g)] = matching(s[get(fim, queue[q])] + get(period_jumps, h));
        component[get(fim, g)] = c;
        queue.push_back(g);
      }
  }
  std::vector<int> combed(num_halfedges(tm), 0);
  for(halfedge_descriptor h : halfedges(tm))
    if(!is_border_edge(h, tm))
      combed[get(him, h)] = get(period_jumps, h) + s[get(fim, face(h, tm))] - s[get(fim, face(opposite(h, tm), tm))];

  // 3. Cut graph: interior edges off the tree, pruned from their dangling ends.
  std::vector<char> keep(nv, 0), cut(ne, 0);
  std::vector<int> degree(nv, 0);
  for(const auto& sing : singularities) keep[get(vim, sing.vertex)] = 1;
  for(auto v : vertices(tm)) if(is_border(v, tm)) keep[get(vim, v)] = 1;
  for(edge_descriptor e : edges(tm))
    if(!is_border(e, tm) && !in_tree[internal::edge_key(halfedge(e, tm), tm, him)])
    {
      cut[internal::edge_key(halfedge(e, tm), tm, him)] = 1;
      ++degree[get(vim, source(halfedge(e, tm), tm))];
      ++degree[get(vim, target(halfedge(e, tm), tm))];
    }
  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> leaves;
  for(auto v : vertices(tm))
    if(degree[get(vim, v)] == 1 && !keep[get(vim, v)]) leaves.push_back(v);
  while(!leaves.empty())
  {
    const auto v = leaves.back();
    leaves.pop_back();
    if(degree[get(vim, v)] != 1) continue;
    for(halfedge_descriptor h : CGAL::halfedges_around_target(v, tm))
    {
      if(!cut[internal::edge_key(h, tm, him)]) continue;
      cut[internal::edge_key(h, tm, him)] = 0;
      --degree[get(vim, v)];
      const auto w = source(h, tm);
      if(--degree[get(vim, w)] == 1 && !keep[get(vim, w)]) leaves.push_back(w);
      break;
    }
  }

  // Report: boundary loops, cut edges, Euler characteristic of the cut mesh per component.
  std::vector<char> seen(num_halfedges(tm), 0);
  for(halfedge_descriptor h : halfedges(tm))
    if(is_border(h, tm) && !seen[get(him, h)])
    {
      ++report.boundary_loops;
      for(halfedge_descriptor g : CGAL::halfedges_around_face(h, tm)) seen[get(him, g)] = 1;
    }
  report.cut_mesh_euler_characteristic.assign(report.components, 0);
  auto& chi = report.cut_mesh_euler_characteristic;
  for(face_descriptor f : faces(tm)) ++chi[component[get(fim, f)]];
  for(edge_descriptor e : edges(tm))
  {
    const halfedge_descriptor h = halfedge(e, tm);
    const int c = component[get(fim, face(is_border(h, tm) ? opposite(h, tm) : h, tm))];
    chi[c] -= cut[internal::edge_key(halfedge(e, tm), tm, him)] ? 2 : 1;
    report.cut_edges += cut[internal::edge_key(halfedge(e, tm), tm, him)];
  }
  for(auto v : vertices(tm))
  {
    if(internal::is_isolated(v, tm)) continue;
    const halfedge_descriptor h = halfedge(v, tm);
    const int c = component[get(fim, face(is_border(h, tm) ? opposite(h, tm) : h, tm))];
    const int d = degree[get(vim, v)];
    chi[c] += is_border(v, tm) ? d + 1 : (std::max)(d, 1); // wedges of v in the cut mesh
  }

  for(halfedge_descriptor h : halfedges(tm)) put(period_jumps, h, combed[get(him, h)]);
  for(edge_descriptor e : edges(tm)) put(seams, e, bool(cut[internal::edge_key(halfedge(e, tm), tm, him)]));
  constexpr bool wants_rotation = !CGAL::parameters::is_default_parameter<NamedParameters, internal_np::face_rotation_map_t>::value;
  if constexpr(wants_rotation)
  {
    auto rot = get_parameter(np, internal_np::face_rotation_map);
    for(face_descriptor f : faces(tm)) put(rot, f, s[get(fim, f)]);
  }
  return report;
}

} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_CUT_GRAPH_H
