// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_INTERNAL_QUAD_MESH_ASSEMBLY_H
#define CGAL_QUAD_COVER_INTERNAL_QUAD_MESH_ASSEMBLY_H

// The quad mesh as a halfedge structure built from the traced iso-lines (iso_line_trace.h):
// one halfedge per start of every grid point, paired with the start at the other end that runs
// back along the same line; along borders, one halfedge each way between consecutive border
// points; all grid points of a star's inner loop are one vertex, the pole, whose halfedges come
// in the loop's order (the lines that run into the inner edge all end at p: the fan of paper
// fig. 1, right). The faces are the orbits of next(h) = the halfedge before twin(h) in the
// counter-clockwise order about h's target.

#include <CGAL/Quad_cover/internal/iso_line_trace.h>

#include <algorithm>
#include <cstddef>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Quad_cover {
namespace internal {

struct Quad_mesh_halfedges
{
  std::vector<int> from, twin;     // per halfedge: origin vertex (of the quad mesh), its pair (-1: none)
  std::vector<char> border, bad;   // a border halfedge (no face); a halfedge that could not be traced consistently
  std::vector<char> removed;       // one side of a collapsed two-sided face
  std::vector<int> merged_into;    // for a removed halfedge: the halfedge whose face took its side
  std::vector<std::vector<int>> around; // per vertex: its outgoing halfedges counter-clockwise
  std::vector<int> position;       // per halfedge: its position in around[from]
  std::vector<int> vertex_of_point; // grid point -> vertex
  std::vector<int> first_halfedge;  // grid point -> the halfedge of its first start
  std::vector<int> pole_vertex;     // pole -> vertex
  std::vector<int> vertex_point;    // vertex -> a grid point (for a pole: one of its loop's)
  std::size_t border_loops_without_points = 0;
  std::size_t vertices_inside_faces = 0; // of valence 1, their one edge removed

  int add(int v, bool is_border)
  {
    from.push_back(v);
    twin.push_back(-1);
    border.push_back(is_border);
    bad.push_back(0);
    removed.push_back(0);
    merged_into.push_back(-1);
    return int(from.size()) - 1;
  }
  // The next halfedge of h's face: the one before twin(h) about h's target.
  int next(int h) const
  {
    const int t = twin[std::size_t(h)];
    const std::vector<int>& A = around[std::size_t(from[std::size_t(t)])];
    const int k = position[std::size_t(t)];
    return A[std::size_t((k + int(A.size()) - 1) % int(A.size()))];
  }
  void set_positions(int v)
  {
    const std::vector<int>& A = around[std::size_t(v)];
    for(std::size_t k = 0; k < A.size(); ++k) position[std::size_t(A[k])] = int(k);
  }
  // Takes halfedge x out of its vertex's order; the face on its left went to keep's face.
  void remove(int x, int keep)
  {
    removed[std::size_t(x)] = 1;
    merged_into[std::size_t(x)] = keep;
    std::vector<int>& A = around[std::size_t(from[std::size_t(x)])];
    A.erase(std::find(A.begin(), A.end(), x));
    set_positions(from[std::size_t(x)]);
    position[std::size_t(x)] = -1;
  }
};

// The position of a border grid point along the edge of halfedge h (from source to target),
// as (axis, value) of the integer line it is on.
inline std::pair<int, double> line_along_edge(const Integer_grid_map& M, const Grid_point& p, int h)
{
  if(p.kind == 3) return {p.fixed, p.x[std::size_t(p.fixed)]};
  const Uv &A = M.source_uv(h), &B = M.uv[h];
  return A[0] != B[0] ? std::pair<int, double>{0, p.x[0]} : std::pair<int, double>{1, p.x[1]};
}

// Whether border grid point p comes before q along halfedge h (exact, see the comment below).
inline bool before_along_edge(const Integer_grid_map& M, int h, const std::pair<int, double>& p, const std::pair<int, double>& q)
{
  const Uv &A = M.source_uv(h), &B = M.uv[h];
  if(p.first == q.first) return compare_exact(B[p.first], A[p.first]) * compare_exact(p.second, q.second) < 0;
  // the crossing with u = i comes before the crossing with v = j iff orient(A, B, (i, j)) su sv > 0
  const bool p_is_u = p.first == 0;
  const Uv Q = p_is_u ? Uv{{p.second, q.second}} : Uv{{q.second, p.second}};
  const int s = uv_orientation(A, B, Q) * compare_exact(B[0], A[0]) * compare_exact(B[1], A[1]);
  return p_is_u ? s > 0 : s < 0;
}

// The grid points of every border and inner loop in order: a plain border forward (along its
// faces' halfedges, so that the faces are on the left), an inner loop along its border halfedges
// (q_k -> q_{k+1}: counter-clockwise about the pole). Per loop: its pole (-1 on a plain border)
// and its grid points.
inline std::vector<std::pair<int, std::vector<int>>> loop_points(const Integer_grid_map& M, const Grid_points& P)
{
  std::unordered_map<int, std::vector<int>> on_edge; // edge_key halfedge -> its border grid points
  for(std::size_t i = 0; i < P.point.size(); ++i)
  {
    const Grid_point& p = P.point[i];
    if((p.kind == 1 || p.kind == 3) && (p.border || p.pole >= 0)) on_edge[p.element].push_back(int(i));
  }
  auto sorted_on = [&](int o) { // the points inside the edge of o, from source(o) to target(o)
    std::vector<int> pts;
    auto it = on_edge.find(o);
    if(it == on_edge.end()) return pts;
    pts = it->second;
    std::sort(pts.begin(), pts.end(), [&](int a, int c) {
      return before_along_edge(M, o, line_along_edge(M, P.point[std::size_t(a)], o), line_along_edge(M, P.point[std::size_t(c)], o));
    });
    return pts;
  };
  std::vector<std::pair<int, std::vector<int>>> loops;
  std::vector<char> seen(M.nh, 0);
  for(int b0 = 0; b0 < M.nh; ++b0)
  {
    if(!M.is_border(b0) || seen[b0]) continue;
    const bool inner = M.pole[b0] >= 0;
    loops.emplace_back(M.pole[b0], std::vector<int>());
    std::vector<int>& L = loops.back().second;
    for(int b = b0; !seen[b]; b = inner ? M.next[b] : M.prev[b])
    {
      seen[b] = 1;
      const int o = M.opposite[b], v = P.find({2, M.target[b], 0, 0});
      std::vector<int> pts = sorted_on(o);
      if(inner)
      {
        L.insert(L.end(), pts.rbegin(), pts.rend());
        if(v >= 0) L.push_back(v);
        continue;
      }
      if(v >= 0) L.push_back(v);
      L.insert(L.end(), pts.begin(), pts.end());
    }
  }
  return loops;
}

// Where a star's inner loop crosses an iso-line twice, two lines that leave the pole end at the
// same grid point and bound a face of two sides: the two are one edge of the quad mesh (the
// face's halfedges are removed and their twins paired); or the line runs from the pole back to
// it with no grid point between and bounds a face of one side (its edge is removed). A vertex
// with one edge (a cone of index +3/4, a pole of period 1) is a slit into the face about it: the
// edge is removed and the vertex lies inside that face. Until none of these is left.
inline void collapse_two_sided_faces(Quad_mesh_halfedges& Q)
{
  auto usable = [&](int x) { return !Q.removed[std::size_t(x)] && !Q.bad[std::size_t(x)] && !Q.border[std::size_t(x)]; };
  bool changed = true;
  while(changed)
  {
    changed = false;
    for(std::size_t h = 0; h < Q.from.size(); ++h)
    {
      if(!usable(int(h))) continue;
      const int t = Q.twin[h], g = Q.next(int(h));
      if((Q.around[std::size_t(Q.from[h])].size() == 1 || g == int(h)) && usable(t))
      { // a vertex with one edge (a cone of index +3/4, a pole of period 1), or a line from a pole back to it
        Q.vertices_inside_faces += Q.around[std::size_t(Q.from[h])].size() == 1 ? 1 : 0;
        const int keep = g == int(h) ? Q.next(t) : g;
        Q.remove(int(h), keep);
        Q.remove(t, keep);
      }
      else if(g != int(h) && usable(g) && Q.next(g) == int(h) && t != g) // two sides: the twins are paired
      {
        const int b = Q.twin[std::size_t(g)];
        Q.twin[std::size_t(t)] = b;
        Q.twin[std::size_t(b)] = t;
        Q.remove(int(h), b);
        Q.remove(g, t);
      }
      else continue;
      changed = true;
    }
  }
}

// The vertices, the traced halfedges (trace: start -> Trace_end) and the loops' halfedges.
template <class Trace>
Quad_mesh_halfedges assemble_quad_mesh(const Integer_grid_map& M, const Grid_points& P, const Trace& trace)
{
  Quad_mesh_halfedges Q;
  const std::size_t n = P.point.size();
  Q.vertex_of_point.assign(n, -1);
  Q.first_halfedge.assign(n, -1);
  Q.pole_vertex.assign(M.pole_point.size(), -1);
  auto new_vertex = [&](int point) {
    Q.around.emplace_back();
    Q.vertex_point.push_back(point);
    return int(Q.around.size()) - 1;
  };
  for(std::size_t i = 0; i < n; ++i)
  {
    const Grid_point& p = P.point[i];
    int v;
    if(p.pole >= 0)
    {
      if(Q.pole_vertex[std::size_t(p.pole)] < 0) Q.pole_vertex[std::size_t(p.pole)] = new_vertex(int(i));
      v = Q.pole_vertex[std::size_t(p.pole)];
    }
    else v = new_vertex(int(i));
    Q.vertex_of_point[i] = v;
    Q.first_halfedge[i] = int(Q.from.size());
    for(std::size_t k = 0; k < p.starts.size(); ++k) Q.add(v, false);
  }
  // The traces and their pairs.
  std::vector<int> end(Q.from.size(), -1);
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t k = 0; k < P.point[i].starts.size(); ++k)
    {
      const int h = Q.first_halfedge[i] + int(k);
      const Trace_end t = trace(int(i), int(k), h);
      const int back = t.point < 0 ? -1 : reverse_start(M, P, t);
      if(back >= 0) end[std::size_t(h)] = Q.first_halfedge[std::size_t(t.point)] + back;
    }
  for(std::size_t h = 0; h < end.size(); ++h)
  {
    const int e = end[h];
    if(e >= 0 && end[std::size_t(e)] == int(h) && e != int(h)) Q.twin[h] = e;
    else Q.bad[h] = 1;
  }
  // Counter-clockwise order: plain border points get a forward and a backward border
  // halfedge about their own starts; a pole takes its points' starts in the loop's order.
  std::vector<int> forward(n, -1), backward(n, -1);
  for(const auto& loop : loop_points(M, P))
  {
    const std::vector<int>& pts = loop.second;
    if(loop.first >= 0)
    {
      for(int i : pts)
        for(std::size_t k = 0; k < P.point[std::size_t(i)].starts.size(); ++k)
          Q.around[std::size_t(Q.vertex_of_point[std::size_t(i)])].push_back(Q.first_halfedge[std::size_t(i)] + int(k));
      continue;
    }
    if(pts.empty()) { ++Q.border_loops_without_points; continue; }
    for(std::size_t a = 0; a < pts.size(); ++a)
    {
      const int p = pts[a], q = pts[(a + 1) % pts.size()];
      const int f = Q.add(Q.vertex_of_point[std::size_t(p)], false), b = Q.add(Q.vertex_of_point[std::size_t(q)], true);
      Q.twin[std::size_t(f)] = b;
      Q.twin[std::size_t(b)] = f;
      if(p == q) Q.bad[std::size_t(f)] = Q.bad[std::size_t(b)] = 1;
      forward[std::size_t(p)] = f;
      backward[std::size_t(q)] = b;
    }
  }
  for(std::size_t i = 0; i < n; ++i)
  {
    const Grid_point& p = P.point[i];
    if(p.pole >= 0) continue;
    std::vector<int>& A = Q.around[std::size_t(Q.vertex_of_point[i])];
    if(forward[i] >= 0) A.push_back(forward[i]);
    for(std::size_t k = 0; k < p.starts.size(); ++k) A.push_back(Q.first_halfedge[i] + int(k));
    if(backward[i] >= 0) A.push_back(backward[i]);
  }
  Q.position.assign(Q.from.size(), -1);
  for(std::size_t v = 0; v < Q.around.size(); ++v) Q.set_positions(int(v));
  collapse_two_sided_faces(Q);
  return Q;
}

// The faces: orbits of next() through good, non-border halfedges; an orbit that meets a bad or
// a border halfedge, revisits a vertex or has fewer than three sides is dropped (counted).
inline std::vector<std::vector<int>> quad_mesh_faces(const Quad_mesh_halfedges& Q, std::size_t& dropped,
                                                     std::vector<std::vector<int>>* face_halfedges)
{
  const std::size_t nh = Q.from.size();
  std::vector<char> done(nh, 0);
  std::vector<std::vector<int>> faces;
  dropped = 0;
  for(std::size_t h0 = 0; h0 < nh; ++h0)
  {
    if(done[h0] || Q.border[h0] || Q.bad[h0] || Q.removed[h0]) continue;
    std::vector<int> loop, vertices;
    bool ok = true;
    int h = int(h0);
    do
    {
      if(done[std::size_t(h)] || Q.bad[std::size_t(h)] || Q.border[std::size_t(h)] || Q.position[std::size_t(h)] < 0) { ok = false; break; }
      done[std::size_t(h)] = 1;
      loop.push_back(h);
      vertices.push_back(Q.from[std::size_t(h)]);
      h = Q.next(h);
    } while(h != int(h0));
    std::vector<int> sorted = vertices;
    std::sort(sorted.begin(), sorted.end());
    ok = ok && vertices.size() >= 3 && std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end();
    if(!ok) { ++dropped; continue; }
    faces.push_back(vertices);
    if(face_halfedges) face_halfedges->push_back(loop);
  }
  return faces;
}

} // namespace internal
} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_INTERNAL_QUAD_MESH_ASSEMBLY_H
