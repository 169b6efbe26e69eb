// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_INTERNAL_INTEGER_GRID_MAP_H
#define CGAL_QUAD_COVER_INTERNAL_INTEGER_GRID_MAP_H

// The integer-grid map that extract_quad_mesh() reads, made exact: a dense copy of the mesh of
// triangles and degenerate quads (DESIGN §4.3), the grid automorphism x -> J^r x + d across every
// interior edge (paper eq. 1; d integral), and corner coordinates that these transitions map onto
// each other exactly in double arithmetic. For that, every vertex's first corner is rounded to
// a dyadic grid (multiples of 2^-k, with k chosen so that no sum below can round), and its other
// corners are derived from it through the transitions around the vertex. All later decisions
// (which side of an iso-line a corner lies on, where an integer point lies) are then the same
// whichever chart they are made in, as in QEx (Ebke et al. 2013).

#include <CGAL/Quad_cover/errors.h>
#include <CGAL/Quad_cover/internal/face_triangle.h>
#include <CGAL/Quad_cover/internal/geometry.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Quad_cover {
namespace internal {

using Uv = std::array<double, 2>;

// x -> J^r x + d, J the rotation by +90 degrees of the (u, v) plane.
struct Grid_transition
{
  int r = 0;
  Uv d{{0, 0}};
};

inline Uv rotate_uv(int r, Uv x)
{
  for(int i = 0; i < (r & 3); ++i) x = {{-x[1], x[0]}};
  return x;
}

inline Uv transform_uv(const Grid_transition& T, const Uv& x)
{
  const Uv y = rotate_uv(T.r, x);
  return {{y[0] + T.d[0], y[1] + T.d[1]}};
}

inline Grid_transition inverse(const Grid_transition& T)
{
  const Uv d = rotate_uv(-T.r & 3, T.d);
  return {(-T.r) & 3, {{-d[0], -d[1]}}};
}

// The exact orientation of three points of the (u, v) plane (filtered, as QEx's).
inline int uv_orientation(const Uv& a, const Uv& b, const Uv& c)
{
  using P = CGAL::Exact_predicates_inexact_constructions_kernel::Point_2;
  return int(CGAL::orientation(P(a[0], a[1]), P(b[0], b[1]), P(c[0], c[1])));
}

inline bool is_integral(double x) { return x == std::floor(x); }

struct Integer_grid_map
{
  int nv = 0, nf = 0, nh = 0;
  std::vector<int> next, prev, opposite, target, face; // per halfedge; face -1 on the border
  std::vector<int> face_halfedge;                      // per face
  std::vector<int> quad_inner;  // per face: the inner halfedge (q_{k+1} -> q_k) of a quad, -1 on a triangle
  std::vector<char> folded;     // per face: its (u, v) polygon is not strictly convex and positive
  std::vector<Vec3> point;      // per vertex
  std::vector<Uv> uv;           // per halfedge: the corner of face(h) at target(h), exact
  std::vector<Grid_transition> transition; // per halfedge with faces on both sides: face(h) -> face(opposite(h))
  std::vector<int> pole;        // per border halfedge: the pole whose zero-length inner loop it is on, else -1
  std::vector<int> vertex_pole; // per vertex: the pole of its inner loop, else -1
  std::vector<char> on_border;  // per vertex: on a border or inner loop
  std::vector<Vec3> pole_point; // per pole
  int dyadic_exponent = 0;      // k: every corner coordinate is a multiple of 2^-k

  int source(int h) const { return target[opposite[h]]; }
  bool is_border(int h) const { return face[h] < 0; }
  bool is_border_edge(int h) const { return face[h] < 0 || face[opposite[h]] < 0; }
  // The halfedge that names an edge: its non-border halfedge of smaller index.
  int edge_key(int h) const
  {
    const int o = opposite[h];
    if(face[h] < 0) return o;
    if(face[o] < 0) return h;
    return h < o ? h : o;
  }
  int degree(int f) const { return quad_inner[f] < 0 ? 3 : 4; }
  // The corner before h's target along its face (uv[prev(h)] is the edge's source in face(h)).
  const Uv& source_uv(int h) const { return uv[prev[h]]; }
};

// The description of a vertex or an edge of the input, for the messages.
inline std::string grid_vertex_name(const Integer_grid_map& M, int v)
{
  const Vec3& p = M.point[v];
  return "vertex " + std::to_string(v) + " (at " + std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " +
         std::to_string(p[2]) + ")";
}

inline std::string grid_edge_name(const Integer_grid_map& M, int h)
{
  return "the edge of vertices " + std::to_string(M.source(h)) + " and " + std::to_string(M.target[h]);
}

// The transition across the interior edge of h, from the corners on both sides (r from the
// edge's direction, d rounded); throws Invalid_input if the two sides are not related by a grid
// automorphism with an integral translation.
inline Grid_transition edge_transition(const Integer_grid_map& M, const std::vector<Uv>& raw, int h, double tolerance)
{
  const int o = M.opposite[h];
  const Uv af = raw[M.prev[h]], bf = raw[h], bg = raw[M.prev[o]], ag = raw[o];
  Grid_transition T; // the rotation whose integral translation fits both ends best
  double error = std::numeric_limits<double>::infinity();
  for(int r = 0; r < 4; ++r)
  {
    const Uv ra = rotate_uv(r, af), rb = rotate_uv(r, bf);
    Grid_transition X;
    X.r = r;
    double e = 0;
    for(int c = 0; c < 2; ++c)
    {
      const double d = ag[c] - ra[c];
      X.d[c] = std::nearbyint(d);
      e = (std::max)({e, std::abs(d - X.d[c]), std::abs(bg[c] - rb[c] - X.d[c])});
    }
    if(e < error) { error = e; T = X; }
  }
  if(!(error <= tolerance))
    throw Invalid_input("extract_quad_mesh(): the map is not an integer-grid map across " + grid_edge_name(M, h) +
                        ": its two sides differ by no rotation by a multiple of 90 degrees and integral translation (off by " +
                        std::to_string(error) + "); extraction needs rounded gaps and, at cones, integer_singularities(true)");
  return T;
}

// The dense connectivity, the raw corners, the faces' kinds and the inner loops of the stars.
template <class PolygonMesh, class UVMap, class VPM, class NP>
std::vector<Uv> fill_grid_connectivity(Integer_grid_map& M, const PolygonMesh& pm, const UVMap& uvm, const VPM& vpm, const NP& np)
{
  const auto vim = CGAL::get_initialized_vertex_index_map(pm, np);
  const auto fim = CGAL::get_initialized_face_index_map(pm, np);
  const auto him = CGAL::get_initialized_halfedge_index_map(pm, np);
  M.nv = int(num_vertices(pm));
  M.nf = int(num_faces(pm));
  M.nh = int(num_halfedges(pm));
  for(auto* a : {&M.next, &M.prev, &M.opposite, &M.target, &M.face}) a->assign(M.nh, -1);
  M.face_halfedge.assign(M.nf, -1);
  M.quad_inner.assign(M.nf, -1);
  M.point.resize(M.nv);
  std::vector<Uv> raw(M.nh, Uv{{0, 0}});
  for(auto h : halfedges(pm))
  {
    const int i = int(get(him, h));
    M.next[i] = int(get(him, next(h, pm)));
    M.prev[M.next[i]] = i;
    M.opposite[i] = int(get(him, opposite(h, pm)));
    M.target[i] = int(get(vim, target(h, pm)));
    if(is_border(h, pm)) continue;
    M.face[i] = int(get(fim, face(h, pm)));
    const auto p = get(uvm, h);
    raw[i] = {{CGAL::to_double(p.x()), CGAL::to_double(p.y())}};
    if(!std::isfinite(raw[i][0]) || !std::isfinite(raw[i][1]))
      throw Invalid_input("extract_quad_mesh(): the texture coordinates of face " + std::to_string(M.face[i]) + " are not finite");
  }
  for(auto v : vertices(pm)) M.point[get(vim, v)] = to_vec3(get(vpm, v));
  for(auto f : faces(pm))
  {
    const int i = int(get(fim, f));
    M.face_halfedge[i] = int(get(him, halfedge(f, pm)));
    const auto tri = recognize_face_triangle(pm, f);
    if(!tri)
      throw Invalid_input("extract_quad_mesh(): face " + std::to_string(i) +
                          " is neither a triangle nor a degenerate quad of a star (DESIGN §4.3)");
    if(tri->is_quad()) M.quad_inner[i] = int(get(him, tri->quad_inner));
  }
  return raw;
}

// Marks every border loop made of quads' inner edges as the zero-length loop of one pole.
inline void find_poles(Integer_grid_map& M)
{
  M.pole.assign(M.nh, -1);
  M.vertex_pole.assign(M.nv, -1);
  M.on_border.assign(M.nv, 0);
  std::vector<char> seen(M.nh, 0);
  for(int b = 0; b < M.nh; ++b)
  {
    if(!M.is_border(b) || seen[b]) continue;
    std::vector<int> loop;
    bool inner = true;
    for(int h = b; !seen[h]; h = M.next[h])
    {
      seen[h] = 1;
      loop.push_back(h);
      const int o = M.opposite[h];
      inner = inner && M.quad_inner[M.face[o]] == o;
      M.on_border[M.target[h]] = 1;
    }
    if(!inner) continue;
    const int id = int(M.pole_point.size());
    M.pole_point.push_back(M.point[M.target[b]]);
    for(int h : loop)
    {
      M.pole[h] = id;
      M.vertex_pole[M.target[h]] = id;
    }
  }
  for(int f = 0; f < M.nf; ++f) // a quad's inner edge must be on such a loop
    if(M.quad_inner[f] >= 0 && M.pole[M.opposite[M.quad_inner[f]]] < 0)
      throw Invalid_input("extract_quad_mesh(): the inner edge of quad " + std::to_string(f) +
                          " is not on a loop of quad inner edges (a star's zero-length loop)");
}

// The corner at target(h) of the next face counter-clockwise about target(h), -1 at the border.
inline int ccw_corner(const Integer_grid_map& M, int h)
{
  const int o = M.opposite[h];
  return M.face[o] < 0 ? -1 : M.prev[o];
}

// The first corner of the fan of target(h0) counter-clockwise: the one after a border edge, or
// h0 about an interior vertex (walking clockwise from h0).
inline int fan_start(const Integer_grid_map& M, int h0)
{
  for(int h = h0;;)
  {
    const int g = M.opposite[M.next[h]];
    if(M.is_border(g)) return h;
    if(g == h0) return h0;
    h = g;
  }
}

// The exact corners: per vertex, the first corner of its fan rounded to the dyadic grid, the
// others through the transitions; the fan must close: a cone (the transitions about it turn) on
// an integer point, any other vertex seeing the identity.
inline void make_corners_exact(Integer_grid_map& M, const std::vector<Uv>& raw, double tolerance)
{
  double largest = 1;
  for(const Uv& x : raw) largest = (std::max)({largest, std::abs(x[0]), std::abs(x[1])});
  M.dyadic_exponent = (std::min)(30, 48 - std::ilogb(largest));
  if(M.dyadic_exponent < 8)
    throw Invalid_input("extract_quad_mesh(): the map's coordinates reach " + std::to_string(largest) +
                        ", too large to be extracted exactly");
  const double scale = std::ldexp(1.0, M.dyadic_exponent);
  auto quantize = [&](const Uv& x) { return Uv{{std::nearbyint(x[0] * scale) / scale, std::nearbyint(x[1] * scale) / scale}}; };
  M.uv.assign(M.nh, Uv{{0, 0}});
  std::vector<char> done(M.nh, 0);
  for(int h0 = 0; h0 < M.nh; ++h0)
  {
    if(M.is_border(h0) || done[h0]) continue;
    const int start = fan_start(M, h0);
    M.uv[start] = quantize(raw[start]);
    done[start] = 1;
    int r_total = 0;
    int h = start;
    for(int g = ccw_corner(M, h); g >= 0; h = g, g = ccw_corner(M, h))
    {
      const Grid_transition& T = M.transition[h];
      r_total += T.r;
      const Uv x = transform_uv(T, M.uv[h]);
      if(g == start)
      {
        const int v = M.target[h];
        const bool cone = (r_total & 3) != 0;
        if(x == M.uv[start] && (!cone || (is_integral(x[0]) && is_integral(x[1])))) break;
        if(cone)
          throw Invalid_input("extract_quad_mesh(): the cone at " + grid_vertex_name(M, v) + " is not on an integer point (its (u, v) is (" +
                              std::to_string(M.uv[start][0]) + ", " + std::to_string(M.uv[start][1]) +
                              ")); solve with integer_singularities(true)");
        throw Invalid_input("extract_quad_mesh(): the map is not seamless around " + grid_vertex_name(M, v) +
                            ": its transitions do not close");
      }
      if(done[g]) throw Invalid_input("extract_quad_mesh(): " + grid_vertex_name(M, M.target[g]) + " is not manifold");
      if(!(std::abs(x[0] - raw[g][0]) <= tolerance && std::abs(x[1] - raw[g][1]) <= tolerance))
        throw Invalid_input("extract_quad_mesh(): the map is not seamless at " + grid_vertex_name(M, M.target[g]));
      M.uv[g] = x;
      done[g] = 1;
    }
  }
}

// Marks the faces whose (u, v) polygon is not strictly convex and positively oriented (fold-overs).
inline void find_folded_faces(Integer_grid_map& M)
{
  M.folded.assign(M.nf, 0);
  for(int f = 0; f < M.nf; ++f)
  {
    const int h0 = M.face_halfedge[f];
    int h = h0;
    do
    {
      if(uv_orientation(M.uv[M.prev[h]], M.uv[h], M.uv[M.next[h]]) <= 0) M.folded[f] = 1;
      h = M.next[h];
    } while(h != h0);
  }
}

// The exact integer-grid map of a mesh of triangles and degenerate quads with its corner map.
template <class PolygonMesh, class UVMap, class VPM, class NP>
Integer_grid_map make_integer_grid_map(const PolygonMesh& pm, const UVMap& uvm, const VPM& vpm, const NP& np, double tolerance)
{
  Integer_grid_map M;
  const std::vector<Uv> raw = fill_grid_connectivity(M, pm, uvm, vpm, np);
  find_poles(M);
  M.transition.assign(M.nh, Grid_transition());
  for(int h = 0; h < M.nh; ++h)
  {
    const int o = M.opposite[h];
    if(M.is_border(h) || M.is_border(o) || o < h) continue;
    M.transition[h] = edge_transition(M, raw, h, tolerance);
    M.transition[o] = inverse(M.transition[h]);
  }
  make_corners_exact(M, raw, tolerance);
  find_folded_faces(M);
  return M;
}

} // namespace internal
} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_INTERNAL_INTEGER_GRID_MAP_H
