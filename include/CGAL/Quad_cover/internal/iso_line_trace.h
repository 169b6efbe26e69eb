// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_INTERNAL_ISO_LINE_TRACE_H
#define CGAL_QUAD_COVER_INTERNAL_ISO_LINE_TRACE_H

// The vertices of the extracted quad mesh and the iso-lines between them, on the exact map of
// integer_grid_map.h. A vertex ("grid point") is a point of the map where u and v are both
// integers, or a point of a border or of a star's inner loop that an integer iso-line runs into.
// Each grid point is found once, by the element that owns it (the face it is inside, the edge
// or the vertex it lies on). Its "starts" are the axis directions (+u, +v, -u, -v) in which an
// iso-line leaves it, each in the one face that contains its first piece (along an edge: the
// face on its left; never along a border), in counter-clockwise order. A trace follows one
// start face by face, through the transitions, to the next grid point. Every decision is a
// comparison of exact coordinates or CGAL's exact orientation, so it is the same from both sides
// of an edge and from every chart.

#include <CGAL/Quad_cover/internal/integer_grid_map.h>

#include <cstddef>
#include <functional>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Quad_cover {
namespace internal {

// Directions: 0 = +u, 1 = +v, 2 = -u, 3 = -v (angles 0, 90, 180, 270 degrees); J^r turns d into d + r.
inline int moving_axis(int dir) { return dir & 1; }
inline int fixed_axis(int dir) { return 1 - (dir & 1); }
inline int direction_sign(int dir) { return dir < 2 ? 1 : -1; }
inline int compare_exact(double a, double b) { return (a > b) - (a < b); }

// The signs of cross(B - A, d) and dot(B - A, d), exactly.
inline int cross_sign(const Uv& A, const Uv& B, int dir)
{
  const int du = compare_exact(B[0], A[0]), dv = compare_exact(B[1], A[1]);
  const int s[4] = {-dv, du, dv, -du};
  return s[dir];
}
inline int dot_sign(const Uv& A, const Uv& B, int dir)
{
  const int du = compare_exact(B[0], A[0]), dv = compare_exact(B[1], A[1]);
  const int s[4] = {du, dv, -du, -dv};
  return s[dir];
}

// The side of corner c of the line through the trace (coordinate fixed_axis(dir) = L): -1 on
// the right of the direction, 0 on it, +1 on the left.
inline int side_of(const Uv& c, int dir, double L)
{
  const int s[4] = {compare_exact(c[1], L), -compare_exact(c[0], L), -compare_exact(c[1], L), compare_exact(c[0], L)};
  return s[dir];
}

inline bool on_segment(const Uv& A, const Uv& B, const Uv& x)
{
  for(int c = 0; c < 2; ++c)
    if(x[c] < (std::min)(A[c], B[c]) || x[c] > (std::max)(A[c], B[c])) return false;
  return uv_orientation(A, B, x) == 0;
}

// Whether the iso-line leaving x (a point of face f's closed polygon) in direction dir starts
// in f: into its interior, or along one of its edges with f on the left, never along a border.
inline bool starts_in(const Integer_grid_map& M, int f, const Uv& x, int dir)
{
  const int h0 = M.face_halfedge[f];
  int h = h0;
  do
  {
    const Uv &A = M.source_uv(h), &B = M.uv[h];
    if(on_segment(A, B, x))
    {
      const int c = cross_sign(A, B, dir);
      if(c < 0 || (c == 0 && (dot_sign(A, B, dir) <= 0 || M.is_border(M.opposite[h])))) return false;
    }
    h = M.next[h];
  } while(h != h0);
  return true;
}

struct Grid_point_key
{
  int kind = 0;    // 0: in a face, 1: on an edge, 2: a vertex, 3: a border edge's crossing with an integer line
  int element = 0; // the face, the edge's edge_key() halfedge, the vertex
  double a = 0, b = 0; // (u, v) in the element's chart; for kind 3, (fixed axis, its value)
  bool operator==(const Grid_point_key& o) const { return kind == o.kind && element == o.element && a == o.a && b == o.b; }
};
struct Grid_point_key_hash
{
  std::size_t operator()(const Grid_point_key& k) const
  {
    std::size_t h = std::hash<int>()(k.kind * 1000003 + k.element);
    h ^= std::hash<double>()(k.a) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    h ^= std::hash<double>()(k.b) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    return h;
  }
};

// An iso-line leaving a grid point: in face `face`, where the point is at `x`, in direction `dir`;
// `ahead` is the first point of the line beyond x whose moving coordinate is an integer.
struct Grid_start
{
  int face = 0, dir = 0;
  Uv x{{0, 0}}, ahead{{0, 0}};
};

inline Uv first_integer_ahead(const Uv& x, int dir)
{
  Uv G = x;
  const int ma = moving_axis(dir);
  G[ma] = direction_sign(dir) > 0 ? std::floor(x[ma]) + 1 : std::ceil(x[ma]) - 1;
  return G;
}

struct Grid_point
{
  int kind = 0, element = 0;
  int face = 0;        // a face whose closed polygon holds it
  Uv x{{0, 0}};        // its coordinates in that face's chart (for kind 3, only x[fixed] is integral)
  int pole = -1;       // the pole whose inner loop holds it, or -1
  bool border = false; // on a plain border
  int fixed = -1;      // for kind 3, the axis whose coordinate is integral
  std::vector<Grid_start> starts; // counter-clockwise
};

struct Grid_points
{
  std::vector<Grid_point> point;
  std::unordered_map<Grid_point_key, int, Grid_point_key_hash> index;
  int find(const Grid_point_key& k) const
  {
    const auto it = index.find(k);
    return it == index.end() ? -1 : it->second;
  }
};

// The starts of x in face f whose line is an integer line, in counter-clockwise order from
// the sector's first edge (a sector of a corner or an edge spans less than 180 degrees, where
// d + 1 follows d).
inline void add_starts(const Integer_grid_map& M, int f, const Uv& x, Grid_point& p)
{
  int found[4], n = 0;
  for(int d = 0; d < 4; ++d)
    if(is_integral(x[fixed_axis(d)]) && starts_in(M, f, x, d)) found[n++] = d;
  if(n == 2 && found[0] == 0 && found[1] == 3) std::swap(found[0], found[1]); // -v then +u
  for(int i = 0; i < n; ++i) p.starts.push_back({f, found[i], x, first_integer_ahead(x, found[i])});
}

inline void register_point(Grid_points& P, const Grid_point_key& k, Grid_point&& p)
{
  if(p.starts.empty() || P.index.count(k)) return;
  p.kind = k.kind;
  p.element = k.element;
  P.index.emplace(k, int(P.point.size()));
  P.point.push_back(std::move(p));
}

// The vertices that are grid points: both coordinates integral, or on a border or inner loop
// with one coordinate integral. Their starts go around the fan counter-clockwise.
inline void add_vertex_points(const Integer_grid_map& M, Grid_points& P)
{
  std::vector<char> done(M.nv, 0);
  for(int h0 = 0; h0 < M.nh; ++h0)
  {
    const int v = M.target[h0];
    if(M.is_border(h0) || done[v]) continue;
    done[v] = 1;
    const int start = fan_start(M, h0);
    const Uv& x = M.uv[start];
    const bool grid = is_integral(x[0]) && is_integral(x[1]);
    if(!grid && !(M.on_border[v] && (is_integral(x[0]) || is_integral(x[1])))) continue;
    Grid_point p;
    p.face = M.face[start];
    p.x = x;
    p.pole = M.vertex_pole[v];
    p.border = M.on_border[v] && p.pole < 0;
    int h = start;
    do
    {
      add_starts(M, M.face[h], M.uv[h], p);
      h = ccw_corner(M, h);
    } while(h >= 0 && h != start);
    register_point(P, {2, v, 0, 0}, std::move(p));
  }
}

// The grid points inside edges: integer points, and on border edges every crossing of an integer line.
inline void add_edge_points(const Integer_grid_map& M, Grid_points& P)
{
  for(int h = 0; h < M.nh; ++h)
  {
    if(M.is_border(h) || M.edge_key(h) != h) continue;
    const int o = M.opposite[h];
    const bool border = M.is_border(o);
    const Uv &A = M.source_uv(h), &B = M.uv[h];
    auto add = [&](const Uv& x, const Grid_point_key& k) {
      if(P.index.count(k)) return;
      Grid_point p;
      p.face = M.face[h];
      p.x = x;
      p.pole = border ? M.pole[o] : -1;
      p.border = border && p.pole < 0;
      if(k.kind == 3) // x[ma] is rounded: the side of the edge decides, and `ahead` by the exact orientation
      {
        p.fixed = int(k.a);
        for(int d = 0; d < 4; ++d)
        {
          if(fixed_axis(d) != p.fixed || cross_sign(A, B, d) <= 0) continue;
          Uv G = first_integer_ahead(x, d);
          const int ma = moving_axis(d), s = direction_sign(d);
          while(uv_orientation(A, B, G) <= 0) G[ma] += s;
          for(Uv back = G; back[ma] -= s, uv_orientation(A, B, back) > 0;) G = back;
          p.starts.push_back({M.face[h], d, x, G});
        }
        register_point(P, k, std::move(p));
        return;
      }
      add_starts(M, M.face[h], x, p);
      if(!border) add_starts(M, M.face[o], transform_uv(M.transition[h], x), p);
      register_point(P, k, std::move(p));
    };
    for(int fa = 0; fa < 2; ++fa)
    {
      const int ma = 1 - fa;
      if(A[fa] == B[fa])
      {
        if(!is_integral(A[fa])) continue;
        const double lo = (std::min)(A[ma], B[ma]), hi = (std::max)(A[ma], B[ma]);
        for(double j = std::floor(lo) + 1; j < hi; ++j)
        {
          Uv x;
          x[fa] = A[fa];
          x[ma] = j;
          add(x, {1, h, x[0], x[1]});
        }
        continue;
      }
      const double lo = (std::min)(A[fa], B[fa]), hi = (std::max)(A[fa], B[fa]);
      for(double L = std::floor(lo) + 1; L < hi; ++L)
      {
        const double w = A[ma] + (L - A[fa]) / (B[fa] - A[fa]) * (B[ma] - A[ma]);
        Uv x;
        x[fa] = L;
        x[ma] = std::nearbyint(w);
        if(uv_orientation(A, B, x) == 0) add(x, {1, h, x[0], x[1]});
        else if(border)
        {
          x[ma] = w;
          add(x, {3, h, double(fa), L});
        }
      }
    }
  }
}

// The integer points strictly inside faces (fold-overs excepted: their points are not extracted).
inline void add_face_points(const Integer_grid_map& M, Grid_points& P)
{
  for(int f = 0; f < M.nf; ++f)
  {
    if(M.folded[f]) continue;
    const int h0 = M.face_halfedge[f];
    Uv lo{{M.uv[h0][0], M.uv[h0][1]}}, hi = lo;
    for(int h = M.next[h0]; h != h0; h = M.next[h])
      for(int c = 0; c < 2; ++c)
      {
        lo[c] = (std::min)(lo[c], M.uv[h][c]);
        hi[c] = (std::max)(hi[c], M.uv[h][c]);
      }
    for(double i = std::ceil(lo[0]); i <= hi[0]; ++i)
      for(double j = std::ceil(lo[1]); j <= hi[1]; ++j)
      {
        const Uv x{{i, j}};
        bool inside = true;
        int h = h0;
        do
        {
          inside = inside && uv_orientation(M.source_uv(h), M.uv[h], x) > 0;
          h = M.next[h];
        } while(inside && h != h0);
        if(!inside) continue;
        Grid_point p;
        p.face = f;
        p.x = x;
        for(int d = 0; d < 4; ++d) p.starts.push_back({f, d, x, first_integer_ahead(x, d)});
        register_point(P, {0, f, i, j}, std::move(p));
      }
  }
}

inline Grid_points find_grid_points(const Integer_grid_map& M)
{
  Grid_points P;
  P.index.reserve(std::size_t(M.nf));
  add_vertex_points(M, P);
  add_edge_points(M, P);
  add_face_points(M, P);
  return P;
}

// Where a trace ended: the grid point, and the face and direction of its last piece.
struct Trace_end
{
  int point = -1; // -1: the trace failed (a fold-over, or an inconsistent map)
  int face = -1;
  int dir = -1;
  Uv at{{0, 0}}; // the grid point reached, in that face's chart (at a border crossing: the next integer point, unused)
};

// The grid point at x of face f (a point of its closed polygon), by its owner's key.
inline int grid_point_at(const Integer_grid_map& M, const Grid_points& P, int f, const Uv& x)
{
  const int h0 = M.face_halfedge[f];
  int h = h0;
  do
  {
    if(M.uv[h] == x) return P.find({2, M.target[h], 0, 0});
    h = M.next[h];
  } while(h != h0);
  do
  {
    if(on_segment(M.source_uv(h), M.uv[h], x))
    {
      const int k = M.edge_key(h);
      const Uv y = k == h ? x : transform_uv(M.transition[h], x);
      return P.find({1, k, y[0], y[1]});
    }
    h = M.next[h];
  } while(h != h0);
  return P.find({0, f, x[0], x[1]});
}

// How the line leaves face f: through the inside of the edge of halfedge `edge`, or through the
// corner at target(`corner`). -1 in both if the line does not run through f.
struct Face_exit
{
  int edge = -1, corner = -1;
};

inline Face_exit face_exit(const Integer_grid_map& M, int f, int dir, double L)
{
  int h[4], side[4];
  const int n = M.degree(f);
  h[0] = M.face_halfedge[f];
  for(int k = 1; k < n; ++k) h[k] = M.next[h[k - 1]];
  for(int k = 0; k < n; ++k) side[k] = side_of(M.uv[h[k]], dir, L);
  for(int k = 0; k < n; ++k)
  {
    const int k1 = (k + 1) % n;
    if(side[k] < 0 && side[k1] >= 0) return side[k1] > 0 ? Face_exit{h[k1], -1} : Face_exit{-1, h[k1]};
  }
  for(int k = 0; k < n; ++k) // the line runs along an edge of f, f on its left: leave at its far end
  {
    const int k1 = (k + 1) % n;
    if(side[k] == 0 && side[k1] == 0)
    {
      const int ma = moving_axis(dir), s = direction_sign(dir);
      const bool farther = s * compare_exact(M.uv[h[k1]][ma], M.uv[h[k]][ma]) > 0;
      return Face_exit{-1, farther ? h[k1] : h[k]};
    }
  }
  return Face_exit{};
}

// Follows the iso-line of `start` to the next grid
// point. `pass(face, dir, G)` is called for every face the line runs through (G: the next
// integer point of the line ahead, in that face's chart) and `touch(face)` for the faces the
// line only meets at a vertex, on its left.
template <class Pass, class Touch>
Trace_end trace_iso_line(const Integer_grid_map& M, const Grid_points& P, const Grid_start& start, const Pass& pass, const Touch& touch)
{
  int f = start.face, dir = start.dir;
  Uv G = start.ahead; // the next point of the line with an integral moving coordinate
  for(long step = 0; step < 4L * M.nf + 16; ++step)
  {
    if(M.folded[f]) return Trace_end{};
    pass(f, dir, G);
    const int fa = fixed_axis(dir), ma = moving_axis(dir), s = direction_sign(dir);
    const Face_exit e = face_exit(M, f, dir, G[fa]);
    bool reached;
    if(e.edge >= 0) reached = uv_orientation(M.source_uv(e.edge), M.uv[e.edge], G) >= 0;
    else if(e.corner >= 0) reached = s * compare_exact(G[ma], M.uv[e.corner][ma]) <= 0;
    else return Trace_end{};
    if(reached) return Trace_end{grid_point_at(M, P, f, G), f, dir, G};
    if(e.edge >= 0)
    {
      const int o = M.opposite[e.edge];
      if(M.is_border(o)) // the line leaves the mesh (or runs into a pole): the border's grid point
        return Trace_end{P.find({3, e.edge, double(fa), G[fa]}), f, dir, G};
      const Grid_transition& T = M.transition[e.edge];
      G = transform_uv(T, G);
      dir = (dir + T.r) & 3;
      f = M.face[o];
      continue;
    }
    const int w = M.target[e.corner]; // through a vertex: on into the face about it that takes the line
    if(M.on_border[w]) return Trace_end{P.find({2, w, 0, 0}), f, dir, M.uv[e.corner]};
    int h = e.corner, d = dir;
    Uv g = G;
    for(;;)
    {
      const int n = M.next[h];
      const Grid_transition& T = M.transition[n];
      g = transform_uv(T, g);
      d = (d + T.r) & 3;
      h = M.opposite[n];
      if(h == e.corner) return Trace_end{};
      if(starts_in(M, M.face[h], M.uv[h], d)) break;
      touch(M.face[h]);
    }
    f = M.face[h];
    dir = d;
    G = g;
  }
  return Trace_end{};
}

// The start of grid point `p` that runs back along the trace that ended there (the reverse of
// the trace's last direction, in its last face, or across the edge it runs along); -1 if none.
inline int reverse_start(const Integer_grid_map& M, const Grid_points& P, const Trace_end& t)
{
  const Grid_point& p = P.point[std::size_t(t.point)];
  const int back = (t.dir + 2) & 3;
  for(std::size_t i = 0; i < p.starts.size(); ++i)
    if(p.starts[i].face == t.face && p.starts[i].dir == back) return int(i);
  const int h0 = M.face_halfedge[t.face];
  int h = h0;
  do
  {
    const Uv &A = M.source_uv(h), &B = M.uv[h];
    if(!M.is_border(M.opposite[h]) && on_segment(A, B, t.at) && cross_sign(A, B, back) == 0)
    {
      const int g = M.face[M.opposite[h]], d = (back + M.transition[h].r) & 3;
      for(std::size_t i = 0; i < p.starts.size(); ++i)
        if(p.starts[i].face == g && p.starts[i].dir == d) return int(i);
    }
    h = M.next[h];
  } while(h != h0);
  return -1;
}

} // namespace internal
} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_INTERNAL_ISO_LINE_TRACE_H
