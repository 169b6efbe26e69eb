// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_INTERNAL_QUAD_MESH_SMOOTHING_H
#define CGAL_QUAD_COVER_INTERNAL_QUAD_MESH_SMOOTHING_H

// The smoothing of the extracted quad mesh on the surface of the map (extract_quad_mesh() with
// parameters::quad_smoothing_iterations()), a shape-projection scheme (Bouaziz et al. 2012,
// "Shape-Up") with squares as the shape. Each iteration fits a square to every quad
// (fit_square()), then
// - moves all vertices at once, in their tangent planes, so that the quads match their squares
//   up to translation (global_square_step(), a sparse system): a shear spread over the whole
//   mesh goes in one step;
// - visits every vertex once (Gauss-Seidel) and moves it toward the mean of the corners its
//   quads' squares give it (smooth_vertex()).
// A vertex moves on the surface, straight within a face and unfolded across an edge into the
// next one (walk_on_surface()), so that it stays on the triangles of the map with its face and
// barycentric coordinates known. A vertex on a crease (a feature edge or a border) moves along
// its curve only; poles, corners of the curves and the vertices of the quad mesh's own border
// off the input's border stay. A move is kept only if no corner of the polygons it changes turns
// over or leaves [5°, 180° − 5°] (corner_kept(), about the surface normals at the polygon's
// corners) and the deviation of the corners from 90° does not grow (Angle_deviation); otherwise
// it is made shorter, and dropped in the end. All of it is floating point; an iteration costs
// time linear in the size of the quad mesh.

#include <CGAL/Quad_cover/internal/geometry.h>
#include <CGAL/Quad_cover/internal/integer_grid_map.h>
#include <CGAL/Quad_cover/internal/iso_line_trace.h>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Quad_cover {
namespace internal {

// The point of face f at (u, v) x: the face, its barycentric coordinates in the convention of
// evaluate_uv() (on a quad, of the triangle (p, a_k, a_{k+1}), from the bilinear map's (s, t)),
// and the point on the surface.
struct Surface_location
{
  int face = 0;
  std::array<double, 3> b{{1, 0, 0}};
  Vec3 point = Vec3::Zero();
};

// The surface the vertices move on: every face of the map as the triangle of Surface_location
// (a degenerate quad as (p, a_k, a_{k+1}): its inner edge has no length), with its sides (side i
// runs from corner i to corner i + 1), and the creases (feature edges and borders, but not the
// stars' inner loops) with, per vertex, its crease edges.
struct Surface_triangles
{
  std::vector<std::array<int, 3>> corner; // per face: the vertices of the map
  std::vector<std::array<int, 3>> side;   // per face: the halfedges of its sides
  std::vector<int> side_index;            // per halfedge: its side in its face, -1 for a border or a quad's inner edge
  std::vector<Vec3> normal;               // per face, unit (zero on a degenerate triangle)
  std::vector<char> crease;               // per halfedge
  std::vector<int> first_crease;          // crease edges of v (their edge_key()): creases[first_crease[v] ..]
  std::vector<int> creases;

  int crease_count(int v) const { return first_crease[std::size_t(v) + 1] - first_crease[std::size_t(v)]; }
  // Whether a vertex moving along a crease curve may pass through v: v has two crease edges,
  // and the curve turns there by less than 30° (a sharper turn is a corner of the shape).
  bool passes_through(const Integer_grid_map& M, int v) const
  {
    if(crease_count(v) != 2) return false;
    const int* e = &creases[std::size_t(first_crease[std::size_t(v)])];
    auto away = [&](int h) { // the direction of edge h from v
      const Vec3 d = M.point[std::size_t(M.target[std::size_t(h)])] - M.point[std::size_t(M.source(h))];
      return M.source(h) == v ? d : Vec3(-d);
    };
    const Vec3 a = away(e[0]), b = away(e[1]);
    return a.norm() > 0 && b.norm() > 0 && -a.dot(b) > std::cos(30 * CGAL_PI / 180) * a.norm() * b.norm();
  }
  Vec3 corner_point(const Integer_grid_map& M, int f, int i) const { return M.point[std::size_t(corner[std::size_t(f)][std::size_t(i)])]; }
  Vec3 point(const Integer_grid_map& M, const Surface_location& L) const
  {
    Vec3 p = Vec3::Zero();
    for(int i = 0; i < 3; ++i) p += L.b[std::size_t(i)] * corner_point(M, L.face, i);
    return p;
  }
};

// feature: per halfedge of the map, whether its edge is a feature (empty: none).
inline Surface_triangles surface_triangles(const Integer_grid_map& M, const std::vector<char>& feature)
{
  Surface_triangles S;
  S.corner.resize(std::size_t(M.nf));
  S.side.resize(std::size_t(M.nf));
  S.normal.resize(std::size_t(M.nf));
  S.side_index.assign(std::size_t(M.nh), -1);
  for(int f = 0; f < M.nf; ++f)
  {
    const std::size_t i = std::size_t(f);
    if(M.quad_inner[i] < 0)
    {
      const int h = M.face_halfedge[i];
      S.corner[i] = {{M.source(h), M.target[h], M.target[M.next[h]]}};
      S.side[i] = {{h, M.next[h], M.prev[h]}};
    }
    else
    {
      const int h = M.quad_inner[i];
      S.corner[i] = {{M.target[h], M.target[M.next[h]], M.target[M.next[M.next[h]]]}};
      S.side[i] = {{M.next[h], M.next[M.next[h]], M.prev[h]}};
    }
    for(int k = 0; k < 3; ++k) S.side_index[std::size_t(S.side[i][std::size_t(k)])] = k;
    const Vec3 n = (S.corner_point(M, f, 1) - S.corner_point(M, f, 0)).cross(S.corner_point(M, f, 2) - S.corner_point(M, f, 0));
    S.normal[i] = n.norm() > 0 ? Vec3(n.normalized()) : Vec3(Vec3::Zero());
  }
  S.crease.assign(std::size_t(M.nh), 0);
  for(int h = 0; h < M.nh; ++h)
  {
    const int b = M.is_border(h) ? h : M.opposite[h];
    const bool border = M.is_border(b) && M.pole[std::size_t(b)] < 0;
    S.crease[std::size_t(h)] = border || (!feature.empty() && feature[std::size_t(h)] && !M.is_border_edge(h));
  }
  S.first_crease.assign(std::size_t(M.nv) + 1, 0);
  for(int pass = 0; pass < 2; ++pass)
  {
    std::vector<int> at(S.first_crease.begin(), S.first_crease.end() - 1);
    for(int h = 0; h < M.nh; ++h)
    {
      if(!S.crease[std::size_t(h)] || M.edge_key(h) != h) continue;
      for(int v : {M.source(h), M.target[h]})
      {
        if(pass == 0) ++S.first_crease[std::size_t(v) + 1];
        else S.creases[std::size_t(at[std::size_t(v)]++)] = h;
      }
    }
    if(pass == 0)
    {
      for(int v = 0; v < M.nv; ++v) S.first_crease[std::size_t(v) + 1] += S.first_crease[std::size_t(v)];
      S.creases.resize(std::size_t(S.first_crease.back()));
    }
  }
  return S;
}

// Moves L by the tangent vector d on the surface: a straight line within a face, continued
// across an edge into the next face with d unfolded about the edge (its components along the
// edge and across it kept). It stops at a crease and at a border, and after 64 faces.
inline void walk_on_surface(const Integer_grid_map& M, const Surface_triangles& S, Surface_location& L, Vec3 d)
{
  for(int step = 0; step < 64; ++step)
  {
    const std::size_t f = std::size_t(L.face);
    const Vec3& n = S.normal[f];
    const Vec3 p0 = S.corner_point(M, L.face, 0), e1 = S.corner_point(M, L.face, 1) - p0, e2 = S.corner_point(M, L.face, 2) - p0;
    d -= d.dot(n) * n;
    const double a = e1.dot(e1), b = e1.dot(e2), c = e2.dot(e2), det = a * c - b * b;
    if(!(det > 0) || d.squaredNorm() == 0) break;
    const double r1 = d.dot(e1), r2 = d.dot(e2), x1 = (c * r1 - b * r2) / det, x2 = (a * r2 - b * r1) / det;
    const std::array<double, 3> db{{-x1 - x2, x1, x2}}; // d in barycentric coordinates
    double t = 1;
    int k = -1; // the coordinate that reaches 0 first
    for(int i = 0; i < 3; ++i)
      if(db[std::size_t(i)] < 0 && L.b[std::size_t(i)] + t * db[std::size_t(i)] < 0) { t = L.b[std::size_t(i)] / -db[std::size_t(i)]; k = i; }
    for(int i = 0; i < 3; ++i) L.b[std::size_t(i)] = (std::max)(0.0, L.b[std::size_t(i)] + t * db[std::size_t(i)]);
    if(k < 0) break;
    L.b[std::size_t(k)] = 0;
    const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
    const double sum = L.b[std::size_t(k1)] + L.b[std::size_t(k2)];
    if(!(sum > 0)) break;
    L.b[std::size_t(k1)] /= sum;
    L.b[std::size_t(k2)] /= sum;
    const int s = S.side[f][std::size_t(k1)], o = M.opposite[s]; // the side opposite corner k
    if(S.crease[std::size_t(s)] || M.is_border(o) || S.side_index[std::size_t(o)] < 0) break;
    const Vec3 edge = (S.corner_point(M, L.face, k2) - S.corner_point(M, L.face, k1)).normalized();
    d *= 1 - t;
    const double along = d.dot(edge), across = d.dot(n.cross(edge));
    const int g = M.face[std::size_t(o)], j = S.side_index[std::size_t(o)];
    const double w1 = L.b[std::size_t(k1)], w2 = L.b[std::size_t(k2)];
    L.face = g; // side j of g runs from corner k2 of f to its corner k1
    L.b = {{0, 0, 0}};
    L.b[std::size_t(j)] = w2;
    L.b[std::size_t((j + 1) % 3)] = w1;
    d = along * edge + across * S.normal[std::size_t(g)].cross(edge);
  }
  L.point = S.point(M, L);
}

// A place on a crease curve: the edge (its edge_key()) and the parameter t from its source (0)
// to its target (1).
struct Crease_location
{
  int edge = -1;
  double t = 0;
};

inline Surface_location surface_location(const Integer_grid_map& M, const Surface_triangles& S, const Crease_location& C)
{
  Surface_location L;
  L.face = M.face[std::size_t(C.edge)];
  const int i = S.side_index[std::size_t(C.edge)];
  L.b = {{0, 0, 0}};
  L.b[std::size_t(i)] = 1 - C.t;
  L.b[std::size_t((i + 1) % 3)] = C.t;
  L.point = S.point(M, L);
  return L;
}

// Moves C by the projection of d onto its edge, along the curve: through the curve's vertices
// that Surface_triangles::passes_through(), stopping at any other (a corner of the curve, an end).
inline void slide_on_crease(const Integer_grid_map& M, const Surface_triangles& S, Crease_location& C, const Vec3& d)
{
  Vec3 u = M.point[std::size_t(M.target[C.edge])] - M.point[std::size_t(M.source(C.edge))];
  double length = u.norm();
  if(!(length > 0)) return;
  double delta = d.dot(u) / length; // signed, toward the target
  for(int step = 0; step < 64; ++step)
  {
    const double t = C.t + delta / length;
    if(t >= 0 && t <= 1) { C.t = t; return; }
    const bool ahead = t > 1;
    const int w = ahead ? M.target[C.edge] : M.source(C.edge);
    double rest = ahead ? (t - 1) * length : -t * length; // beyond w
    C.t = ahead ? 1 : 0;
    if(!S.passes_through(M, w)) return;
    const int* e = &S.creases[std::size_t(S.first_crease[std::size_t(w)])];
    const int next = e[0] == C.edge ? e[1] : e[0];
    if(next == C.edge) return;
    C.edge = next;
    const bool from_source = M.source(next) == w;
    C.t = from_source ? 0 : 1;
    u = M.point[std::size_t(M.target[next])] - M.point[std::size_t(M.source(next))];
    length = u.norm();
    if(!(length > 0)) return;
    delta = from_source ? rest : -rest;
  }
}

// The corner angle at b of the polyline a, b, c, in degrees.
inline double quad_corner_angle(const Vec3& a, const Vec3& b, const Vec3& c)
{
  const Vec3 x = a - b, y = c - b;
  return std::atan2(x.cross(y).norm(), x.dot(y)) * 180 / CGAL_PI;
}

// How a vertex of the quad mesh may move.
enum class Vertex_freedom { fixed, crease, surface };

// The quad mesh being smoothed: its points with their places on the surface, its polygons, and
// per point the polygons about it.
struct Smoothed_quad_mesh
{
  std::vector<Vec3> point;
  std::vector<Surface_location> where;
  std::vector<Crease_location> on_crease; // of the crease vertices
  std::vector<Vertex_freedom> freedom;
  const std::vector<std::vector<std::size_t>>* polygons = nullptr;
  std::vector<std::size_t> first; // the corners about point p: around[first[p] .. first[p + 1])
  std::vector<std::pair<std::size_t, std::size_t>> around; // (polygon, corner)

  const std::vector<std::size_t>& polygon(std::size_t k) const { return (*polygons)[k]; }
};

// The signed angles of the corners of polygon k in degrees, in (−180, 180], appended to
// `angles` in the polygon's order: positive where a corner turns the right way about the surface
// normals at the polygon's corners (their faces').
inline void signed_corner_angles(const Smoothed_quad_mesh& Q, const Surface_triangles& S, std::size_t k, std::vector<double>& angles)
{
  const std::vector<std::size_t>& P = Q.polygon(k);
  const std::size_t m = P.size();
  Vec3 n = Vec3::Zero();
  for(std::size_t i : P) n += S.normal[std::size_t(Q.where[i].face)];
  if(n.norm() > 0) n.normalize();
  for(std::size_t c = 0; c < m; ++c)
  {
    const Vec3 &p = Q.point[P[c]], x = Q.point[P[(c + 1) % m]] - p, y = Q.point[P[(c + m - 1) % m]] - p;
    angles.push_back(std::atan2(x.cross(y).dot(n), x.dot(y)) * 180 / CGAL_PI);
  }
}

// How far the interior angle of a corner (from its signed_corner_angles(); negative for a reflex
// or a turned corner) is from [m, 180° − m], m = 5°, along the circle of angles.
inline double corner_distress(double signed_angle)
{
  const double m = 5, interior = signed_angle >= 0 ? signed_angle : signed_angle + 360;
  if(interior < m) return m - interior;
  if(interior > 180 - m) return (std::min)(interior - (180 - m), 360 + m - interior);
  return 0;
}

// Whether a corner of signed angle `before` may become `after`: a corner within [m, 180° − m]
// stays there, one outside does not go further out. So no corner turns over, and none
// becomes flat or a spike.
inline bool corner_kept(double before, double after)
{
  const double b = corner_distress(before);
  return b == 0 ? corner_distress(after) == 0 : corner_distress(after) <= b;
}

// The angles of signed_corner_angles() of every corner of the polygons about point v, in the
// order of Q.around and of the polygons' corners.
inline void corner_angles(const Smoothed_quad_mesh& Q, const Surface_triangles& S, std::size_t v, std::vector<double>& angles)
{
  angles.clear();
  for(std::size_t a = Q.first[v]; a < Q.first[v + 1]; ++a)
  {
    const std::size_t k = Q.around[a].first;
    signed_corner_angles(Q, S, k, angles);
  }
}

// Σ |angle − 90°| and Σ (angle − 90°)² over some quad corners.
struct Angle_deviation
{
  double sum = 0, squares = 0;
  void add(double angle)
  {
    sum += std::abs(angle - 90);
    squares += (angle - 90) * (angle - 90);
  }
  // neither sum grows: the mean deviation does not, and spread deviations are preferred to one large
  bool not_above(const Angle_deviation& o) const { return sum <= o.sum && squares <= o.squares; }
};

// The deviation of the quad corners that moving v changes: its own and its neighbours' in each
// of its quads.
inline Angle_deviation local_angle_deviation(const Smoothed_quad_mesh& Q, std::size_t v)
{
  Angle_deviation sum;
  for(std::size_t a = Q.first[v]; a < Q.first[v + 1]; ++a)
  {
    const std::vector<std::size_t>& P = Q.polygon(Q.around[a].first);
    if(P.size() != 4) continue;
    const std::size_t c = Q.around[a].second;
    for(std::size_t i : {c + 3, c, c + 1})
      sum.add(quad_corner_angle(Q.point[P[(i + 3) % 4]], Q.point[P[i % 4]], Q.point[P[(i + 1) % 4]]));
  }
  return sum;
}

// The square that fits quad P best: same centroid g, in the plane of its normal n, corners
// s_j = g + R^j w with R the quarter turn about n, and w = (1/4) Σ_j R^{-j} (p_j − g) the
// least-squares minimizer of Σ_j |p_j − s_j|² (its size is free).
inline std::array<Vec3, 4> fit_square(const Smoothed_quad_mesh& Q, const Surface_triangles& S, const std::vector<std::size_t>& P)
{
  std::array<Vec3, 4> p;
  Vec3 g = Vec3::Zero(), surface = Vec3::Zero();
  for(std::size_t j = 0; j < 4; ++j)
  {
    p[j] = Q.point[P[j]];
    g += p[j] / 4;
    surface += S.normal[std::size_t(Q.where[P[j]].face)];
  }
  Vec3 n = (p[2] - p[0]).cross(p[3] - p[1]);
  if(!(n.dot(surface) > 0)) n = surface; // a folded quad: the surface's side
  if(!(n.norm() > 0)) return p;
  n.normalize();
  std::array<Vec3, 4> q;
  for(std::size_t j = 0; j < 4; ++j)
  {
    q[j] = p[j] - g;
    q[j] -= q[j].dot(n) * n;
  }
  const Vec3 w = (q[0] + q[1].cross(n) - q[2] + n.cross(q[3])) / 4;
  return {{g + w, g + n.cross(w), g - w, g - n.cross(w)}};
}

// The mean of the corners the best-fitting squares of v's quads give it; false without quads.
inline bool square_target(const Smoothed_quad_mesh& Q, const Surface_triangles& S, std::size_t v, Vec3& target)
{
  target = Vec3::Zero();
  int quads = 0;
  for(std::size_t a = Q.first[v]; a < Q.first[v + 1]; ++a)
  {
    const std::vector<std::size_t>& P = Q.polygon(Q.around[a].first);
    if(P.size() != 4) continue;
    target += fit_square(Q, S, P)[Q.around[a].second];
    ++quads;
  }
  if(quads == 0) return false;
  target /= quads;
  return true;
}

// Moves vertex v from the place (L, C) by d, on the surface or along its crease.
inline void move_vertex(Smoothed_quad_mesh& Q, const Integer_grid_map& M, const Surface_triangles& S, std::size_t v,
                        const Surface_location& L, const Crease_location& C, const Vec3& d)
{
  if(Q.freedom[v] == Vertex_freedom::crease)
  {
    Q.on_crease[v] = C;
    slide_on_crease(M, S, Q.on_crease[v], d);
    Q.where[v] = surface_location(M, S, Q.on_crease[v]);
  }
  else
  {
    Q.where[v] = L;
    walk_on_surface(M, S, Q.where[v], d);
  }
  Q.point[v] = Q.where[v].point;
}

// One move of v toward the mean of the corners the squares of its quads give it: the full step,
// halved up to three times until corner_kept() keeps every corner of its polygons and the
// deviation of the corners it changes does not grow. Returns whether it moved.
inline bool smooth_vertex(Smoothed_quad_mesh& Q, const Integer_grid_map& M, const Surface_triangles& S, std::size_t v,
                          std::vector<double>& before, std::vector<double>& after)
{
  Vec3 target;
  if(Q.freedom[v] == Vertex_freedom::fixed || !square_target(Q, S, v, target)) return false;
  const Vec3 p0 = Q.point[v];
  double length = 0; // the mean length of v's edges in its polygons
  std::size_t edges = 0;
  for(std::size_t a = Q.first[v]; a < Q.first[v + 1]; ++a)
  {
    const std::vector<std::size_t>& P = Q.polygon(Q.around[a].first);
    length += (Q.point[P[(Q.around[a].second + 1) % P.size()]] - p0).norm();
    ++edges;
  }
  if((target - p0).norm() <= 1e-4 * length / double(edges)) return false; // there already
  const Surface_location L0 = Q.where[v];
  const Crease_location C0 = Q.on_crease[v];
  const Angle_deviation deviation = local_angle_deviation(Q, v);
  corner_angles(Q, S, v, before);
  double step = 1;
  for(int trial = 0; trial < 4; ++trial, step /= 2)
  {
    move_vertex(Q, M, S, v, L0, C0, step * (target - p0));
    corner_angles(Q, S, v, after);
    bool turned = false;
    for(std::size_t i = 0; i < before.size() && !turned; ++i) turned = !corner_kept(before[i], after[i]);
    if(!turned && local_angle_deviation(Q, v).not_above(deviation)) return Q.point[v] != p0;
  }
  Q.point[v] = p0;
  Q.where[v] = L0;
  Q.on_crease[v] = C0;
  return false;
}

// The displacements of the global step: tangent to the surface (along the crease for a crease
// vertex, none for a fixed one), they minimize Σ_q Σ_k |(p_k − c_q) − (s_k − c_q)|² over the
// quads q, with s the squares of fit_square() and c_q their common centroid: the global step of
// the shape-projection scheme, which keeps the squares' sizes and turns and lets their places
// follow, so that a shear spread over the whole mesh goes in one step. The system, linearized
// in the tangent planes and regularized (1e-4 on the diagonal, against 3/4 per quad: a surface
// of revolution turns about its axis for free), is solved by conjugate gradients with at most
// 50 iterations (relative residual 1e-4), so that its cost is linear in the size of the quad mesh.
inline std::vector<Vec3> global_square_step(const Smoothed_quad_mesh& Q, const Integer_grid_map& M, const Surface_triangles& S)
{
  const std::size_t n = Q.point.size();
  std::vector<int> first(n + 1, 0);
  std::vector<std::array<Vec3, 2>> basis(n);
  for(std::size_t v = 0; v < n; ++v)
  {
    int dofs = 0;
    if(Q.freedom[v] == Vertex_freedom::crease)
    {
      const int e = Q.on_crease[v].edge;
      const Vec3 u = M.point[std::size_t(M.target[std::size_t(e)])] - M.point[std::size_t(M.source(e))];
      if(u.norm() > 0) { basis[v][0] = u.normalized(); dofs = 1; }
    }
    else if(Q.freedom[v] == Vertex_freedom::surface)
    {
      const Vec3& normal = S.normal[std::size_t(Q.where[v].face)];
      if(normal.norm() > 0)
      {
        const Vec3 t = normal.unitOrthogonal();
        basis[v] = {{t, normal.cross(t)}};
        dofs = 2;
      }
    }
    first[v + 1] = first[v] + dofs;
  }
  const int m = first[n];
  std::vector<Vec3> displacement(n, Vec3::Zero());
  if(m == 0) return displacement;
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(m);
  for(const std::vector<std::size_t>& P : *Q.polygons)
  {
    if(P.size() != 4) continue;
    const std::array<Vec3, 4> square = fit_square(Q, S, P);
    for(std::size_t i = 0; i < 4; ++i)
      for(int a = first[P[i]]; a < first[P[i] + 1]; ++a)
      {
        const Vec3& ba = basis[P[i]][std::size_t(a - first[P[i]])];
        rhs[a] += ba.dot(square[i] - Q.point[P[i]]);
        for(std::size_t j = 0; j < 4; ++j)
          for(int b = first[P[j]]; b < first[P[j] + 1]; ++b)
            triplets.emplace_back(a, b, (i == j ? 0.75 : -0.25) * ba.dot(basis[P[j]][std::size_t(b - first[P[j]])]));
      }
  }
  for(int a = 0; a < m; ++a) triplets.emplace_back(a, a, 1e-4);
  Eigen::SparseMatrix<double> A(m, m);
  A.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> cg;
  cg.setMaxIterations(50);
  cg.setTolerance(1e-4);
  cg.compute(A);
  const Eigen::VectorXd x = cg.solve(rhs);
  for(std::size_t v = 0; v < n; ++v)
    for(int a = first[v]; a < first[v + 1]; ++a) displacement[v] += x[a] * basis[v][std::size_t(a - first[v])];
  return displacement;
}

// The deviation of every quad corner.
inline Angle_deviation total_angle_deviation(const Smoothed_quad_mesh& Q)
{
  Angle_deviation sum;
  for(const std::vector<std::size_t>& P : *Q.polygons)
    if(P.size() == 4)
      for(std::size_t c = 0; c < 4; ++c) sum.add(quad_corner_angle(Q.point[P[(c + 3) % 4]], Q.point[P[c]], Q.point[P[(c + 1) % 4]]));
  return sum;
}

// The global step applied: every movable vertex moved by twice its displacement (then by it, by
// half of it, by a quarter, while the quads' corners deviate more from 90° in total, see
// Angle_deviation); the vertices of a polygon with a corner that corner_kept() refuses go back
// to their places, until there is none. Returns the vertices moved.
inline std::size_t apply_global_step(Smoothed_quad_mesh& Q, const Integer_grid_map& M, const Surface_triangles& S,
                                     const std::vector<Vec3>& displacement)
{
  const std::vector<Vec3> point = Q.point; // the places to go back to
  const std::vector<Surface_location> where = Q.where;
  const std::vector<Crease_location> on_crease = Q.on_crease;
  const std::vector<std::vector<std::size_t>>& polygons = *Q.polygons;
  std::vector<std::size_t> first(polygons.size() + 1, 0);
  for(std::size_t k = 0; k < polygons.size(); ++k) first[k + 1] = first[k] + polygons[k].size();
  std::vector<double> angle, now;
  for(std::size_t k = 0; k < polygons.size(); ++k) signed_corner_angles(Q, S, k, angle);
  const Angle_deviation deviation = total_angle_deviation(Q);
  auto restore = [&](std::size_t v) {
    Q.point[v] = point[v];
    Q.where[v] = where[v];
    Q.on_crease[v] = on_crease[v];
  };
  const double scales[4] = {2, 1, 0.5, 0.25}; // over-relaxed first: the squares' sizes only follow over the iterations
  for(const double scale : scales)
  {
    for(std::size_t v = 0; v < Q.point.size(); ++v)
      if(Q.freedom[v] != Vertex_freedom::fixed && displacement[v].squaredNorm() > 0) move_vertex(Q, M, S, v, where[v], on_crease[v], scale * displacement[v]);
    std::vector<char> check(polygons.size(), 1); // the polygons to check: all, then those about the vertices put back
    for(bool turned = true; turned;)
    {
      turned = false;
      std::vector<char> next(polygons.size(), 0);
      for(std::size_t k = 0; k < polygons.size(); ++k)
      {
        if(!check[k]) continue;
        now.clear();
        signed_corner_angles(Q, S, k, now);
        bool bad = false;
        for(std::size_t c = 0; c < now.size() && !bad; ++c) bad = !corner_kept(angle[first[k] + c], now[c]);
        if(!bad) continue;
        for(std::size_t v : polygons[k])
          if(Q.point[v] != point[v])
          {
            restore(v);
            turned = true;
            for(std::size_t a = Q.first[v]; a < Q.first[v + 1]; ++a) next[Q.around[a].first] = 1;
          }
      }
      check.swap(next);
    }
    if(total_angle_deviation(Q).not_above(deviation)) break;
    for(std::size_t v = 0; v < Q.point.size(); ++v) restore(v);
  }
  std::size_t moved = 0;
  for(std::size_t v = 0; v < Q.point.size(); ++v) moved += Q.point[v] != point[v];
  return moved;
}

// The quad corners' angles: their mean deviation from 90°, the smallest and the largest.
struct Quad_angle_statistics
{
  double mean_deviation = 0, min = 0, max = 0;
  std::size_t corners = 0;
};

inline Quad_angle_statistics quad_angle_statistics(const std::vector<Vec3>& point, const std::vector<std::vector<std::size_t>>& polygons)
{
  Quad_angle_statistics A;
  A.min = 360;
  double sum = 0;
  for(const std::vector<std::size_t>& P : polygons)
  {
    if(P.size() != 4) continue;
    for(std::size_t c = 0; c < 4; ++c)
    {
      const double angle = quad_corner_angle(point[P[(c + 3) % 4]], point[P[c]], point[P[(c + 1) % 4]]);
      sum += std::abs(angle - 90);
      A.min = (std::min)(A.min, angle);
      A.max = (std::max)(A.max, angle);
      ++A.corners;
    }
  }
  if(A.corners == 0) A.min = 0;
  else A.mean_deviation = sum / double(A.corners);
  return A;
}

// What the smoothing did.
struct Quad_smoothing_counts
{
  int iterations = 0;
  std::size_t surface_vertices = 0, crease_vertices = 0, fixed_vertices = 0, moves = 0;
  Quad_angle_statistics before;
};

// How each point may move. grid_point: per point, its grid point (for its kind and element);
// is_pole: per point. A point fixed: a pole; a corner or an end of a crease curve; on the
// quad mesh's border but not on the input's border; on the input's border but not on the quad
// mesh's; a copy of a split vertex.
inline void classify_vertices(Smoothed_quad_mesh& Q, const Integer_grid_map& M, const Grid_points& G, const Surface_triangles& S,
                              const std::vector<int>& grid_point, const std::vector<char>& is_pole)
{
  const std::size_t n = Q.point.size();
  std::vector<char> border(n, 0); // on the quad mesh's border: an edge used by one polygon
  {
    std::vector<std::pair<std::size_t, std::size_t>> edges;
    for(const std::vector<std::size_t>& P : *Q.polygons)
      for(std::size_t c = 0; c < P.size(); ++c) edges.emplace_back((std::min)(P[c], P[(c + 1) % P.size()]), (std::max)(P[c], P[(c + 1) % P.size()]));
    std::sort(edges.begin(), edges.end());
    for(std::size_t i = 0; i < edges.size();)
    {
      std::size_t j = i;
      while(j < edges.size() && edges[j] == edges[i]) ++j;
      if(j - i == 1) border[edges[i].first] = border[edges[i].second] = 1;
      i = j;
    }
  }
  std::vector<int> copies(G.point.size(), 0);
  for(int g : grid_point) ++copies[std::size_t(g)];
  Q.freedom.assign(n, Vertex_freedom::fixed);
  Q.on_crease.assign(n, Crease_location());
  for(std::size_t i = 0; i < n; ++i)
  {
    const Grid_point& g = G.point[std::size_t(grid_point[i])];
    if(is_pole[i] || copies[std::size_t(grid_point[i])] > 1 || bool(border[i]) != g.border) continue;
    if(g.kind == 2)
    {
      const int w = g.element, creases = S.crease_count(w);
      if(creases == 0) Q.freedom[i] = Vertex_freedom::surface;
      else if(S.passes_through(M, w))
      {
        const int e = S.creases[std::size_t(S.first_crease[std::size_t(w)])];
        Q.on_crease[i] = Crease_location{e, M.source(e) == w ? 0.0 : 1.0};
        Q.freedom[i] = Vertex_freedom::crease;
      }
    }
    else if((g.kind == 1 || g.kind == 3) && S.crease[std::size_t(g.element)])
    {
      const int e = g.element, s = S.side_index[std::size_t(e)];
      const Surface_location& L = Q.where[i];
      if(s < 0 || L.face != M.face[std::size_t(e)]) continue;
      const double b0 = L.b[std::size_t(s)], b1 = L.b[std::size_t((s + 1) % 3)];
      Q.on_crease[i] = Crease_location{e, b0 + b1 > 0 ? b1 / (b0 + b1) : 0.0};
      Q.freedom[i] = Vertex_freedom::crease;
    }
    else if(g.kind == 0 || g.kind == 1) Q.freedom[i] = Vertex_freedom::surface;
  }
}

// Smooths the points of the quad mesh (polygons over them) on the surface, `iterations` times;
// where and point are updated together.
inline Quad_smoothing_counts smooth_quad_mesh(const Integer_grid_map& M, const Grid_points& G, const std::vector<char>& feature,
                                              const std::vector<std::vector<std::size_t>>& polygons, const std::vector<int>& grid_point,
                                              const std::vector<char>& is_pole, std::vector<Surface_location>& where, int iterations)
{
  Quad_smoothing_counts R;
  const Surface_triangles S = surface_triangles(M, feature);
  Smoothed_quad_mesh Q;
  Q.polygons = &polygons;
  Q.where = std::move(where);
  for(const Surface_location& L : Q.where) Q.point.push_back(L.point);
  R.before = quad_angle_statistics(Q.point, polygons);
  const std::size_t n = Q.point.size();
  Q.first.assign(n + 1, 0);
  for(const std::vector<std::size_t>& P : polygons)
    for(std::size_t v : P) ++Q.first[v + 1];
  for(std::size_t v = 0; v < n; ++v) Q.first[v + 1] += Q.first[v];
  Q.around.resize(Q.first[n]);
  {
    std::vector<std::size_t> at(Q.first.begin(), Q.first.end() - 1);
    for(std::size_t k = 0; k < polygons.size(); ++k)
      for(std::size_t c = 0; c < polygons[k].size(); ++c) Q.around[at[polygons[k][c]]++] = {k, c};
  }
  classify_vertices(Q, M, G, S, grid_point, is_pole);
  for(Vertex_freedom f : Q.freedom)
  {
    R.surface_vertices += f == Vertex_freedom::surface;
    R.crease_vertices += f == Vertex_freedom::crease;
    R.fixed_vertices += f == Vertex_freedom::fixed;
  }
  std::vector<double> before, after;
  bool global = true; // until a global step moves nothing; the iterations end when neither step moves a vertex
  for(int it = 0; it < iterations; ++it)
  {
    const std::size_t moves = R.moves;
    if(global)
    {
      const std::size_t moved = apply_global_step(Q, M, S, global_square_step(Q, M, S));
      R.moves += moved;
      global = moved > 0;
    }
    for(std::size_t v = 0; v < n; ++v) R.moves += smooth_vertex(Q, M, S, v, before, after);
    ++R.iterations;
    if(R.moves == moves) break;
  }
  where = std::move(Q.where);
  return R;
}

} // namespace internal
} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_INTERNAL_QUAD_MESH_SMOOTHING_H
