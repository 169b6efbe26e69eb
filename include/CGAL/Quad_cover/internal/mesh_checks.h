// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_INTERNAL_MESH_CHECKS_H
#define CGAL_QUAD_COVER_INTERNAL_MESH_CHECKS_H

// Input validation shared by every entry point. Each failure throws Invalid_input with a
// message that names the element by its index; nothing is modified.

#include <CGAL/Quad_cover/errors.h>
#include <CGAL/Quad_cover/parameters.h>
#include <CGAL/Quad_cover/internal/soup_faults.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Quad_cover {
namespace internal {

template <class Descriptor, class IndexMap>
std::string name(const char* kind, Descriptor d, const IndexMap& imap)
{
  std::ostringstream s;
  s << kind << ' ' << get(imap, d);
  return s.str();
}

/// Names an edge by its two vertex indices ("edge 3-17"): edge index maps are not available on
/// every mesh (Polyhedron_3 without ids has none).
template <class TM, class VIM>
std::string edge_name(typename boost::graph_traits<TM>::halfedge_descriptor h, const TM& tm, const VIM& vim)
{
  std::ostringstream s;
  s << "edge " << get(vim, source(h, tm)) << '-' << get(vim, target(h, tm));
  return s.str();
}

/// Dense edge key: the smaller index of its two halfedges (in 0..num_halfedges).
template <class TM, class HIM>
std::size_t edge_key(typename boost::graph_traits<TM>::halfedge_descriptor h, const TM& tm, const HIM& him)
{
  return (std::min)(std::size_t(get(him, h)), std::size_t(get(him, opposite(h, tm))));
}

/// Whether `v` belongs to no face. Isolated vertices are ignored by every stage: they have no
/// index, no unknown and no texture coordinate, and do not count in the Euler characteristic.
template <class TM>
bool is_isolated(typename boost::graph_traits<TM>::vertex_descriptor v, const TM& tm)
{
  return halfedge(v, tm) == boost::graph_traits<TM>::null_halfedge();
}

/// Checks that `tm` is a non-empty, 2-manifold triangle mesh with finite coordinates (isolated
/// vertices aside, which are ignored) and no degenerate (zero-area) face. Collinearity is decided by the traits'
/// `Collinear_3` (exact with `Exact_predicates_inexact_constructions_kernel`).
template <class TM, class VPM, class GT, class NP>
void check_triangle_mesh(const TM& tm, const VPM& vpm, const GT& gt, const NP& np)
{
  // a stage called by another one that has already checked the same mesh skips this
  if constexpr(!CGAL::parameters::is_default_parameter<NP, internal_np::mesh_checked_t>::value) return;
  using halfedge_descriptor = typename boost::graph_traits<TM>::halfedge_descriptor;
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);

  if(faces(tm).empty())
    throw Invalid_input("the mesh is empty (it has no face)");

  // Index maps must be 0..n-1 (a Surface_mesh with removed elements needs collect_garbage()).
  const auto him = CGAL::get_initialized_halfedge_index_map(tm, np);
  for(auto v : vertices(tm))
    if(std::size_t(get(vim, v)) >= num_vertices(tm))
      throw Invalid_input("the vertex indices are not contiguous (collect garbage first)");
  for(auto f : faces(tm))
    if(std::size_t(get(fim, f)) >= num_faces(tm))
      throw Invalid_input("the face indices are not contiguous (collect garbage first)");
  for(auto h : halfedges(tm))
    if(std::size_t(get(him, h)) >= num_halfedges(tm))
      throw Invalid_input("the halfedge indices are not contiguous (collect garbage first)");

  for(auto v : vertices(tm))
  {
    if(is_isolated(v, tm)) continue;
    const auto p = get(vpm, v);
    if(!(std::isfinite(CGAL::to_double(p.x())) && std::isfinite(CGAL::to_double(p.y())) &&
         std::isfinite(CGAL::to_double(p.z()))))
      throw Invalid_input(name("vertex", v, vim) + " has a non-finite coordinate");
  }

  // Face faults, by kind: the first face of the first kind found, and the count of the others.
  // All of them are removed by the repair (repair_polygon_soup_into_triangle_mesh()).
  enum { not_triangle, repeats, degenerate, kinds };
  const char* what[kinds] = {" is not a triangle", " repeats a vertex",
                             " is degenerate (its corners are collinear, zero area)"};
  const char* others[kinds] = {"faces are not triangles", "faces repeat a vertex", "degenerate faces"};
  std::size_t count[kinds] = {0, 0, 0};
  std::string first[kinds];
  auto fault = [&](int kind, auto f) { if(count[kind]++ == 0) first[kind] = name("face", f, fim); };
  for(auto f : faces(tm))
  {
    const halfedge_descriptor h = halfedge(f, tm);
    if(next(next(next(h, tm), tm), tm) != h) { fault(not_triangle, f); continue; }
    const auto a = source(h, tm), b = target(h, tm), c = target(next(h, tm), tm);
    if(a == b || b == c || a == c) { fault(repeats, f); continue; }
    if(gt.collinear_3_object()(get(vpm, a), get(vpm, b), get(vpm, c))) fault(degenerate, f);
  }
  for(int k = 0; k < kinds; ++k)
    if(count[k] != 0) throw Invalid_input(first[k] + what[k] + and_more(count[k] - 1, others[k]), true);

  // A 2-manifold vertex has one fan: the halfedges around it from halfedge(v) are all the
  // halfedges that point to it, and at most one of them is a border halfedge (on Surface_mesh
  // the circulation of a bow tie passes from one fan to the other through the border).
  std::vector<std::size_t> in_degree(num_vertices(tm), 0);
  for(auto h : halfedges(tm))
    ++in_degree[get(vim, target(h, tm))];
  std::size_t non_manifold = 0;
  std::string first_vertex;
  for(auto v : vertices(tm))
  {
    std::size_t n = 0, border = 0;
    for(auto h : CGAL::halfedges_around_target(v, tm)) { ++n; border += is_border(h, tm) ? 1 : 0; }
    if((n != in_degree[get(vim, v)] || border > 1) && non_manifold++ == 0) first_vertex = name("vertex", v, vim);
  }
  if(non_manifold != 0)
    throw Invalid_input(first_vertex + " is non-manifold (its faces form more than one fan)" +
                        and_more(non_manifold - 1, "non-manifold vertices"), true);
}

} // namespace internal
} // namespace Quad_cover
} // namespace CGAL

#endif
