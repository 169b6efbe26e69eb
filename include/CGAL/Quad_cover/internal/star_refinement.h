// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_INTERNAL_STAR_REFINEMENT_H
#define CGAL_QUAD_COVER_INTERNAL_STAR_REFINEMENT_H

// Local refinement around the vertices of positive integral index (DESIGN §4.6), so that each
// star is cut open as a clean disk: its ring holds no border vertex, no singular vertex (whose
// index would be lost on the border of the cut-open mesh) and no vertex of another star, and no
// two centres are neighbours. A star that is not clean has its spokes split at their midpoints;
// every face that lost a corner to a split is triangulated again inside itself (the corner
// triangles at the centres first, then the face's middle), so every new face lies inside one
// face of the input and keeps its frame. Midpoints are regular vertices (their faces come from
// two input faces, whose frames meet across a straight edge), so no index changes anywhere. Two
// rounds always suffice: after the first, every dirty star's ring is made of new midpoints, and
// only two neighbouring centres share one (the midpoint of the edge between them).
//
// The refinement is recorded as steps on "working ids" (the input's vertex indices, then the new
// vertices in creation order), so that it can be replayed on the caller's mesh.

#include <CGAL/Quad_cover/errors.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace CGAL {
namespace Quad_cover {
namespace internal {

/// One refinement step: the edge (a, b) split at its midpoint, which becomes vertex c; or the
/// face holding a and b split along the diagonal (a, b).
struct Refinement_step
{
  bool split_edge = true;
  std::size_t a = 0, b = 0, c = 0;
};

/// Applies `step` to `g`; `V` maps working ids to the vertices of `g` (a split edge appends).
template <class Graph, class VPM>
void apply_refinement_step(Graph& g, VPM vpm, std::vector<typename boost::graph_traits<Graph>::vertex_descriptor>& V,
                           const Refinement_step& step)
{
  using halfedge_descriptor = typename boost::graph_traits<Graph>::halfedge_descriptor;
  if(step.split_edge)
  {
    const auto h = halfedge(V[step.a], V[step.b], g);
    if(!h.second) throw Numerical_failure("the local refinement lost an edge");
    const halfedge_descriptor hn = CGAL::Euler::split_edge(h.first, g); // source(h) -> new vertex
    if(V.size() <= step.c) V.resize(step.c + 1);
    V[step.c] = target(hn, g);
    put(vpm, V[step.c], CGAL::midpoint(get(vpm, V[step.a]), get(vpm, V[step.b])));
    return;
  }
  for(halfedge_descriptor h1 : CGAL::halfedges_around_target(V[step.a], g))
  {
    if(is_border(h1, g)) continue;
    for(halfedge_descriptor h2 : CGAL::halfedges_around_face(h1, g))
      if(target(h2, g) == V[step.b] && h2 != next(h1, g) && h1 != next(h2, g))
      {
        CGAL::Euler::split_face(h1, h2, g);
        return;
      }
  }
  throw Numerical_failure("the local refinement lost a face");
}

/// The centres whose star is not a clean disk (see the file comment).
template <class SM>
std::vector<std::size_t> dirty_stars(const SM& W, const std::vector<std::size_t>& centers, const std::vector<char>& singular)
{
  using vertex_descriptor = typename SM::Vertex_index;
  std::vector<int> owner(num_vertices(W), -1);
  std::vector<char> dirty(centers.size(), 0);
  for(std::size_t k = 0; k < centers.size(); ++k)
  {
    std::vector<std::size_t> ring;
    for(auto h : CGAL::halfedges_around_target(vertex_descriptor(static_cast<typename SM::size_type>(centers[k])), W))
      ring.push_back(std::size_t(source(h, W)));
    std::vector<std::size_t> sorted = ring;
    std::sort(sorted.begin(), sorted.end());
    if(std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) dirty[k] = 1; // not a simple ring
    for(std::size_t r : ring)
    {
      if(singular[r] || is_border(vertex_descriptor(static_cast<typename SM::size_type>(r)), W)) dirty[k] = 1;
      if(owner[r] >= 0 && owner[r] != int(k)) dirty[k] = dirty[std::size_t(owner[r])] = 1;
      owner[r] = int(k);
    }
  }
  std::vector<std::size_t> out;
  for(std::size_t k = 0; k < centers.size(); ++k)
    if(dirty[k]) out.push_back(centers[k]);
  return out;
}

/// The diagonals that triangulate face f again after its edges were split: the corner triangle
/// at every dirty centre first, then (when three edges were split) the face's middle triangle,
/// else the quadrilateral left along the better-shaped diagonal.
template <class SM, class V>
std::vector<std::pair<std::size_t, std::size_t>> diagonals(const SM& W, const V& vertices_of, typename SM::Face_index f,
                                                           const std::vector<std::size_t>& original,
                                                           const std::vector<char>& is_dirty)
{
  std::vector<std::size_t> poly;
  for(auto h : CGAL::halfedges_around_face(halfedge(f, W), W)) poly.push_back(std::size_t(target(h, W)));
  auto is_original = [&](std::size_t x) { return std::find(original.begin(), original.end(), x) != original.end(); };
  auto point = [&](std::size_t x) {
    const auto p = W.point(vertices_of[x]);
    return Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  };
  std::vector<std::pair<std::size_t, std::size_t>> out;
  auto cut = [&](std::size_t i) { // the corner at poly[i]
    const std::size_t n = poly.size();
    out.emplace_back(poly[(i + n - 1) % n], poly[(i + 1) % n]);
    poly.erase(poly.begin() + std::ptrdiff_t(i));
  };
  for(bool again = true; again && poly.size() > 3;)
  {
    again = false;
    for(std::size_t i = 0; i < poly.size() && poly.size() > 3; ++i)
      if(is_original(poly[i]) && poly[i] < is_dirty.size() && is_dirty[poly[i]]) { cut(i); again = true; break; }
  }
  while(poly.size() > 4) // a corner between two midpoints: the middle triangle stays
  {
    std::size_t i = 0;
    while(i < poly.size() && !(is_original(poly[i]) && !is_original(poly[(i + 1) % poly.size()]) &&
                               !is_original(poly[(i + poly.size() - 1) % poly.size()])))
      ++i;
    if(i == poly.size()) break;
    cut(i);
  }
  if(poly.size() == 4)
  {
    if(std::count_if(poly.begin(), poly.end(), is_original) == 1) // three midpoints: cut the corner
    {
      std::size_t i = 0;
      while(!is_original(poly[i])) ++i;
      cut(i);
    }
    else // the better of the two diagonals: the one whose smallest angle is larger
    {
      auto min_angle = [&](std::size_t a, std::size_t b, std::size_t c) {
        const Eigen::Vector3d A = point(a), B = point(b), C = point(c);
        auto ang = [](const Eigen::Vector3d& u, const Eigen::Vector3d& v) { return std::atan2(u.cross(v).norm(), u.dot(v)); };
        return (std::min)({ang(B - A, C - A), ang(A - B, C - B), ang(A - C, B - C)});
      };
      const double d02 = (std::min)(min_angle(poly[0], poly[1], poly[2]), min_angle(poly[0], poly[2], poly[3]));
      const double d13 = (std::min)(min_angle(poly[1], poly[2], poly[3]), min_angle(poly[1], poly[3], poly[0]));
      out.push_back(d02 >= d13 ? std::make_pair(poly[0], poly[2]) : std::make_pair(poly[1], poly[3]));
    }
  }
  return out;
}

/// The refinement of the working mesh `W` (a `Surface_mesh` whose vertex i is working id i)
/// around the star centres `centers`. `singular[i]`: whether working vertex i has a non-zero
/// index. New faces get the parent of the face they were cut from (`parent`), new halfedges on
/// a split edge the residual rotation and input halfedge of that edge (`residual`, `input`);
/// diagonals get 0 and none. Returns the steps done.
template <class SM, class ParentMap, class ResidualMap, class InputMap>
std::vector<Refinement_step> refine_around_stars(SM& W, const std::vector<std::size_t>& centers, std::vector<char> singular,
                                                 ParentMap parent, ResidualMap residual, InputMap input)
{
  using vertex_descriptor = typename SM::Vertex_index;
  using halfedge_descriptor = typename SM::Halfedge_index;
  using face_descriptor = typename SM::Face_index;
  std::vector<Refinement_step> steps;
  std::vector<vertex_descriptor> V;
  for(vertex_descriptor v : vertices(W)) V.push_back(v);
  for(int round = 0; round < 4; ++round)
  {
    std::vector<std::size_t> dirty = dirty_stars(W, centers, singular);
    if(dirty.empty()) return steps;
    std::vector<char> is_dirty(num_vertices(W), 0);
    for(std::size_t c : dirty) is_dirty[c] = 1;
    // 1. the spokes of the dirty stars, each once
    std::vector<std::pair<std::size_t, std::size_t>> spokes;
    std::vector<face_descriptor> touched;
    for(std::size_t c : dirty) // (in increasing order: an edge between two dirty centres is taken once)
      for(halfedge_descriptor h : CGAL::halfedges_around_target(V[c], W))
      {
        const std::size_t r = std::size_t(source(h, W));
        if(!(is_dirty[r] && r < c)) spokes.emplace_back(c, r);
        if(!is_border(h, W)) touched.push_back(face(h, W));
      }
    std::sort(touched.begin(), touched.end());
    touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
    std::vector<std::vector<std::size_t>> corners; // of each touched face, before the splits
    for(face_descriptor f : touched)
    {
      corners.emplace_back();
      for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, W), W)) corners.back().push_back(std::size_t(target(h, W)));
    }
    for(const auto& s : spokes)
    {
      const halfedge_descriptor h = halfedge(V[s.first], V[s.second], W).first;
      const auto jh = get(residual, h), jo = get(residual, opposite(h, W));
      const auto ih = get(input, h), io = get(input, opposite(h, W));
      Refinement_step step{true, s.first, s.second, V.size()};
      apply_refinement_step(W, get(CGAL::vertex_point, W), V, step);
      steps.push_back(step);
      singular.push_back(0);
      const halfedge_descriptor hn = prev(h, W); // source -> midpoint, made by the split
      put(residual, hn, jh);
      put(residual, opposite(hn, W), jo);
      put(input, hn, ih);
      put(input, opposite(hn, W), io);
    }
    // 2. each touched face, triangulated again inside itself
    for(std::size_t i = 0; i < touched.size(); ++i)
      for(const auto& d : diagonals(W, V, touched[i], corners[i], is_dirty))
      {
        const std::size_t before = num_faces(W);
        Refinement_step step{false, d.first, d.second, 0};
        apply_refinement_step(W, get(CGAL::vertex_point, W), V, step);
        steps.push_back(step);
        if(num_faces(W) != before + 1) throw Numerical_failure("the local refinement did not split a face");
        const face_descriptor added(static_cast<typename SM::size_type>(num_faces(W) - 1));
        put(parent, added, get(parent, touched[i]));
      }
  }
  if(!dirty_stars(W, centers, singular).empty())
    throw Numerical_failure("the local refinement around the positive-index vertices did not converge");
  return steps;
}

} // namespace internal
} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_INTERNAL_STAR_REFINEMENT_H
