// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_EXTRACT_QUAD_MESH_H
#define CGAL_QUAD_COVER_EXTRACT_QUAD_MESH_H

/// \file extract_quad_mesh.h
/// The quad mesh of an integer-grid map: its vertices are the points where `u` and `v` are both
/// integers, its edges follow the integer iso-lines, through the cut and into the poles of the
/// degenerate quad stars.

#include <CGAL/Quad_cover/errors.h>
#include <CGAL/Quad_cover/features.h>
#include <CGAL/Quad_cover/internal/quad_mesh_assembly.h>
#include <CGAL/Quad_cover/internal/quad_mesh_smoothing.h>
#include <CGAL/Quad_cover/internal/setup.h>
#include <CGAL/Quad_cover/parameters.h>

#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Quad_cover {

/// \ingroup PkgQuadCoverParameterization
/// What the smoothing of the quad mesh did (`parameters::quad_smoothing_iterations()`).
struct Quad_mesh_smoothing_report
{
  /// the iterations run (0: no smoothing): at most `quad_smoothing_iterations()`, fewer when an
  /// iteration moved no vertex
  int iterations = 0;
  std::size_t surface_vertices = 0; ///< vertices free to move on the surface
  std::size_t crease_vertices = 0;  ///< vertices on a feature edge or a border, moved along their curve only
  /// vertices kept in place: the poles, the corners and ends of the feature curves and of the
  /// border, the vertices of the quad mesh's border that are not on the input's border
  /// (next to faces of the map that were not extracted), and split vertices
  std::size_t fixed_vertices = 0;
  std::size_t moves = 0;            ///< vertex moves kept, over all iterations
  double mean_quad_angle_deviation_before = 0; ///< the mean `|angle − 90°|` of the quads' corners before smoothing, in degrees
  double min_quad_angle_before = 0; ///< the smallest corner angle of a quad before smoothing, in degrees
  double max_quad_angle_before = 0; ///< the largest corner angle of a quad before smoothing, in degrees
  double seconds = 0;               ///< the time of the smoothing
};

/// \ingroup PkgQuadCoverParameterization
/// What `extract_quad_mesh()` built.
struct Quad_mesh_extraction_report
{
  std::size_t vertices = 0;       ///< vertices of the quad mesh
  std::size_t faces = 0;          ///< faces of the quad mesh
  std::size_t quads = 0;          ///< faces with four sides
  std::size_t triangles = 0;      ///< faces with three sides: the poles' fans, and clipped cells at a border
  std::size_t pole_triangles = 0; ///< the triangles with a pole as a corner
  std::size_t other_polygons = 0; ///< faces with five or more sides (clipped at a border, or about a vertex that is not an integer point)
  std::size_t pole_vertices = 0;  ///< one per star: every iso-line that runs into the star's inner loop ends there
  /// interior vertices by valence (4 is regular: a cone of index ±1/4 gives 3 or 5, a pole its star's period)
  std::map<std::size_t, std::size_t> interior_valences;
  std::size_t irregular_vertices = 0; ///< interior vertices whose valence is not 4
  std::size_t boundary_loops = 0;     ///< boundary loops of the quad mesh
  long euler_characteristic = 0;      ///< `V − E + F` of the quad mesh
  /// The faces of the parameterized mesh (their positions in its `faces()` range) that no face of
  /// the quad mesh covers: fold-overs of the map, where the iso-lines do not meet consistently,
  /// and the parts of faces dropped (see `dropped_polygons`). Empty for a map without fold-overs.
  std::vector<std::size_t> unextracted_faces;
  std::size_t folded_faces = 0;     ///< faces of the map whose texture polygon is not strictly convex and positive
  std::size_t dropped_polygons = 0; ///< cells not output: met an inconsistent iso-line, or not a simple polygon
  std::size_t split_vertices = 0;   ///< vertices duplicated to keep the output manifold (0 without `unextracted_faces`)
  /// vertices of valence 1 (a cone of index +3/4, a pole of period 1: the grid is too coarse
  /// there), which are left inside the face about them instead of being a vertex
  std::size_t vertices_inside_faces = 0;
  /// border loops that no integer iso-line crosses (holes smaller than a cell): the face about
  /// such a hole is output without it
  std::size_t border_loops_without_iso_lines = 0;
  double parameter_area = 0;        ///< the map's area in `(u, v)`: `Σ` over the faces that are not folded
  double min_quad_angle = 0;        ///< the smallest corner angle of a quad on the surface, in degrees
  double max_quad_angle = 0;        ///< the largest corner angle of a quad on the surface, in degrees
  double mean_quad_angle_deviation = 0; ///< the mean `|angle − 90°|` of the quads' corners on the surface, in degrees
  Quad_mesh_smoothing_report smoothing; ///< the smoothing of the vertices on the surface (after which the angles above are measured)
  double seconds = 0;               ///< the time of the extraction
  /// whether the whole map was extracted: no face left out, none dropped, no vertex split
  bool complete() const { return unextracted_faces.empty() && dropped_polygons == 0 && split_vertices == 0; }
};

namespace internal {

inline std::array<double, 2> inverse_bilinear(const std::array<Uv, 4>& Q, const Uv& x)
{
  double s = 0.5, t = 0.5;
  for(int it = 0; it < 40; ++it)
  {
    Uv F, Ds, Dt;
    for(int c = 0; c < 2; ++c)
    {
      F[c] = (1 - s) * ((1 - t) * Q[0][c] + t * Q[3][c]) + s * ((1 - t) * Q[1][c] + t * Q[2][c]) - x[c];
      Ds[c] = (1 - t) * (Q[1][c] - Q[0][c]) + t * (Q[2][c] - Q[3][c]);
      Dt[c] = (1 - s) * (Q[3][c] - Q[0][c]) + s * (Q[2][c] - Q[1][c]);
    }
    const double det = Ds[0] * Dt[1] - Ds[1] * Dt[0];
    if(det == 0) break;
    const double ds = (F[0] * Dt[1] - F[1] * Dt[0]) / det, dt = (Ds[0] * F[1] - Ds[1] * F[0]) / det;
    s = (std::min)(1.0, (std::max)(0.0, s - ds));
    t = (std::min)(1.0, (std::max)(0.0, t - dt));
    if(std::abs(ds) + std::abs(dt) < 1e-15) break;
  }
  return {{s, t}};
}

inline Surface_location locate_on_surface(const Integer_grid_map& M, int f, const Uv& x)
{
  Surface_location L;
  L.face = f;
  std::array<int, 3> v;
  if(M.quad_inner[f] < 0)
  {
    const int h = M.face_halfedge[f];
    const Uv &c0 = M.uv[M.prev[h]], &c1 = M.uv[h], &c2 = M.uv[M.next[h]];
    v = {{M.source(h), M.target[h], M.target[M.next[h]]}};
    const double e1u = c1[0] - c0[0], e1v = c1[1] - c0[1], e2u = c2[0] - c0[0], e2v = c2[1] - c0[1];
    const double xu = x[0] - c0[0], xv = x[1] - c0[1], det = e1u * e2v - e1v * e2u;
    double b1 = det != 0 ? (xu * e2v - xv * e2u) / det : 0, b2 = det != 0 ? (e1u * xv - e1v * xu) / det : 0;
    b1 = (std::max)(0.0, b1);
    b2 = (std::max)(0.0, b2);
    const double sum = b1 + b2 > 1 ? b1 + b2 : 1;
    L.b = {{1 - (b1 + b2) / sum, b1 / sum, b2 / sum}};
  }
  else
  {
    const int h = M.quad_inner[f];
    const std::array<Uv, 4> Q{{M.uv[h], M.uv[M.next[h]], M.uv[M.next[M.next[h]]], M.uv[M.prev[h]]}};
    v = {{M.target[h], M.target[M.next[h]], M.target[M.next[M.next[h]]]}};
    const auto st = inverse_bilinear(Q, x);
    L.b = {{1 - st[0], st[0] * (1 - st[1]), st[0] * st[1]}};
  }
  for(int i = 0; i < 3; ++i) L.point += L.b[std::size_t(i)] * M.point[std::size_t(v[std::size_t(i)])];
  return L;
}

// One piece of a traced iso-line: the face it runs through, its fixed axis, line and direction
// sign, the lower end of its unit interval along the line, and its halfedge.
struct Piece
{
  int face, axis, sign, halfedge;
  double line, low;
};

// The traces, with what the face covers need: the pieces (in trace order, then by face), the
// faces only touched at a vertex on a line's left, and which faces a line crosses.
struct Traced_iso_lines
{
  std::vector<Piece> pieces;
  std::vector<std::pair<int, int>> touched; // (halfedge, face of the map)
  std::vector<char> crossed;                // per face of the map
  std::vector<int> first;                   // pieces of face f: by_face[first[f] .. first[f + 1])
  std::vector<int> by_face;

  void index_by_face(int nf)
  {
    first.assign(std::size_t(nf) + 1, 0);
    for(const Piece& p : pieces) ++first[std::size_t(p.face) + 1];
    for(int f = 0; f < nf; ++f) first[std::size_t(f) + 1] += first[std::size_t(f)];
    by_face.resize(pieces.size());
    std::vector<int> at(first.begin(), first.end() - 1);
    for(std::size_t i = 0; i < pieces.size(); ++i) by_face[std::size_t(at[std::size_t(pieces[i].face)]++)] = int(i);
  }
};

// For the faces of the map no iso-line crosses: the quad-mesh face about them, through the
// pieces bounding their cell in a crossed neighbour (-1 where none is found).
inline std::vector<int> enclosing_faces(const Integer_grid_map& M, const Traced_iso_lines& T, const Quad_mesh_halfedges& Q,
                                        const std::vector<int>& face_of_halfedge)
{
  std::vector<int> result(std::size_t(M.nf), -1);
  std::vector<char> seen(std::size_t(M.nf), 0);
  auto lookup = [&](int g, const Uv& lo) { // the four sides of the cell, each with the cell on its left
    const double sides[4][4] = {{1, 1, lo[1], lo[0]}, {0, 1, lo[0] + 1, lo[1]}, {1, -1, lo[1] + 1, lo[0]}, {0, -1, lo[0], lo[1]}};
    for(int k = T.first[std::size_t(g)]; k < T.first[std::size_t(g) + 1]; ++k)
    {
      const Piece& p = T.pieces[std::size_t(T.by_face[std::size_t(k)])];
      for(const auto& c : sides)
      {
        if(p.axis != int(c[0]) || p.line != c[2] || p.low != c[3]) continue;
        const int h = p.sign == int(c[1]) ? p.halfedge : Q.twin[std::size_t(p.halfedge)]; // the reverse piece: its twin
        if(h >= 0 && face_of_halfedge[std::size_t(h)] >= 0) return face_of_halfedge[std::size_t(h)];
      }
    }
    return -1;
  };
  for(int f0 = 0; f0 < M.nf; ++f0)
  {
    if(seen[std::size_t(f0)] || T.crossed[std::size_t(f0)] || M.folded[std::size_t(f0)]) continue;
    Uv lo0{{1e300, 1e300}};
    for(int h = M.face_halfedge[f0], k = 0; k < M.degree(f0); h = M.next[h], ++k)
      for(int c = 0; c < 2; ++c) lo0[std::size_t(c)] = (std::min)(lo0[std::size_t(c)], std::floor(M.uv[std::size_t(h)][std::size_t(c)]));
    std::vector<std::pair<int, Uv>> stack{{f0, lo0}}, component;
    seen[std::size_t(f0)] = 1;
    int found = -1;
    while(!stack.empty())
    {
      const auto [f, lo] = stack.back();
      stack.pop_back();
      component.emplace_back(f, lo);
      for(int h = M.face_halfedge[f], k = 0; k < M.degree(f); h = M.next[h], ++k)
      {
        const int o = M.opposite[h];
        if(M.is_border(o)) continue;
        const int g = M.face[o];
        const Grid_transition& X = M.transition[h];
        Uv glo{{1e300, 1e300}};
        for(const Uv& c : {lo, Uv{{lo[0] + 1, lo[1]}}, Uv{{lo[0], lo[1] + 1}}, Uv{{lo[0] + 1, lo[1] + 1}}})
        {
          const Uv y = transform_uv(X, c);
          glo = {{(std::min)(glo[0], y[0]), (std::min)(glo[1], y[1])}};
        }
        if(T.crossed[std::size_t(g)]) { if(found < 0) found = lookup(g, glo); }
        else if(!seen[std::size_t(g)] && !M.folded[std::size_t(g)])
        {
          seen[std::size_t(g)] = 1;
          stack.emplace_back(g, glo);
        }
      }
    }
    for(const auto& c : component) result[std::size_t(c.first)] = found;
  }
  return result;
}

inline double uv_area(const Integer_grid_map& M, int f)
{
  double a = 0;
  const int h0 = M.face_halfedge[f];
  int h = h0;
  do
  {
    const Uv &p = M.source_uv(h), &q = M.uv[h];
    a += p[0] * q[1] - p[1] * q[0];
    h = M.next[h];
  } while(h != h0);
  return a / 2;
}

// The quad mesh has about one vertex and one face per unit cell that the map covers, and each
// costs about 1.6 KB while it is built: a map too large (a density far too high, or a map that
// rounding blew up) is refused before anything is allocated for it.
inline void check_quad_mesh_size(const Integer_grid_map& M, std::size_t most)
{
  double cells = 0;
  for(int f = 0; f < M.nf; ++f) cells += std::abs(uv_area(M, f));
  if(!(cells <= double(most)))
  {
    std::ostringstream m;
    m << "extract_quad_mesh(): the map covers about " << cells << " grid cells, more than the " << most
      << " quads allowed (parameters::maximum_quad_count(); about 1.6 KB each while the quad mesh is built): "
      << "lower the density";
    throw Invalid_input(m.str());
  }
}

// The counts, valences, Euler characteristic, boundary loops and quad angles of the output;
// is_pole[i]: whether the i-th vertex (in vertices() order) is a pole.
template <class QuadMesh>
void summarize_quad_mesh(const QuadMesh& qm, const std::vector<char>& is_pole, Quad_mesh_extraction_report& R)
{
  using q_vertex = typename boost::graph_traits<QuadMesh>::vertex_descriptor;
  using q_halfedge = typename boost::graph_traits<QuadMesh>::halfedge_descriptor;
  const auto vpm = get(CGAL::vertex_point, qm);
  const auto vim = CGAL::get_initialized_vertex_index_map(qm);
  const auto him = CGAL::get_initialized_halfedge_index_map(qm);
  std::vector<char> pole(num_vertices(qm), 0);
  std::size_t i = 0;
  for(q_vertex v : vertices(qm)) pole[get(vim, v)] = i < is_pole.size() && is_pole[i++];
  R.vertices = num_vertices(qm);
  R.faces = num_faces(qm);
  R.euler_characteristic = long(num_vertices(qm)) - long(num_edges(qm)) + long(num_faces(qm));
  R.min_quad_angle = 360;
  R.max_quad_angle = 0;
  double deviation = 0;
  for(auto f : faces(qm))
  {
    std::vector<q_halfedge> hs;
    for(q_halfedge h : CGAL::halfedges_around_face(halfedge(f, qm), qm)) hs.push_back(h);
    if(hs.size() == 3)
    {
      ++R.triangles;
      for(q_halfedge h : hs) if(pole[get(vim, target(h, qm))]) { ++R.pole_triangles; break; }
    }
    else if(hs.size() == 4)
    {
      ++R.quads;
      for(q_halfedge h : hs)
      {
        const double angle = quad_corner_angle(to_vec3(get(vpm, source(h, qm))), to_vec3(get(vpm, target(h, qm))),
                                          to_vec3(get(vpm, target(next(h, qm), qm))));
        R.min_quad_angle = (std::min)(R.min_quad_angle, angle);
        R.max_quad_angle = (std::max)(R.max_quad_angle, angle);
        deviation += std::abs(angle - 90);
      }
    }
    else ++R.other_polygons;
  }
  if(R.quads == 0) R.min_quad_angle = R.max_quad_angle = 0;
  else R.mean_quad_angle_deviation = deviation / double(4 * R.quads);
  for(q_vertex v : vertices(qm))
  {
    if(CGAL::is_border(v, qm)) continue;
    std::size_t valence = 0;
    for(q_halfedge h : CGAL::halfedges_around_target(halfedge(v, qm), qm)) { (void)h; ++valence; }
    ++R.interior_valences[valence];
    if(valence != 4) ++R.irregular_vertices;
  }
  std::vector<char> seen(num_halfedges(qm), 0);
  for(q_halfedge h : halfedges(qm))
  {
    if(!CGAL::is_border(h, qm) || seen[get(him, h)]) continue;
    ++R.boundary_loops;
    for(q_halfedge g : CGAL::halfedges_around_face(h, qm)) seen[get(him, g)] = 1;
  }
}

// Every start of every grid point traced (iso_line_trace.h) and assembled (quad_mesh_assembly.h);
// T receives the faces each halfedge meets and its pieces.
inline Quad_mesh_halfedges trace_quad_mesh(const Integer_grid_map& M, const Grid_points& P, Traced_iso_lines& T)
{
  T.crossed.assign(std::size_t(M.nf), 0);
  auto trace = [&](int i, int k, int h) {
    const Grid_start& s = P.point[std::size_t(i)].starts[std::size_t(k)];
    auto pass = [&](int f, int dir, const Uv& G) {
      const int fa = fixed_axis(dir), ma = moving_axis(dir), sg = direction_sign(dir);
      T.pieces.push_back(Piece{f, fa, sg, h, G[std::size_t(fa)], sg > 0 ? G[std::size_t(ma)] - 1 : G[std::size_t(ma)]});
      T.crossed[std::size_t(f)] = 1;
    };
    auto touch = [&](int f) { T.touched.emplace_back(h, f); };
    return trace_iso_line(M, P, s, pass, touch);
  };
  Quad_mesh_halfedges Q = assemble_quad_mesh(M, P, trace);
  T.index_by_face(M.nf);
  return Q;
}

// (quad face, face of the map) for every face of the map a quad face covers, sorted; the faces
// of the map that none covers go to R.unextracted_faces.
inline std::vector<std::pair<int, int>> face_covers(const Integer_grid_map& M, const Traced_iso_lines& T, const Quad_mesh_halfedges& Q,
                                                    const std::vector<std::vector<int>>& loops, Quad_mesh_extraction_report& R)
{
  std::vector<int> face_of_halfedge(Q.from.size(), -1);
  for(std::size_t f = 0; f < loops.size(); ++f)
    for(int h : loops[f]) face_of_halfedge[std::size_t(h)] = int(f);
  for(std::size_t h = 0; h < Q.from.size(); ++h) // a collapsed face went to a neighbour
  {
    int g = int(h);
    for(std::size_t n = 0; Q.removed[std::size_t(g)] && n < Q.from.size(); ++n) g = Q.merged_into[std::size_t(g)];
    if(g != int(h)) face_of_halfedge[h] = face_of_halfedge[std::size_t(g)];
  }
  std::vector<std::pair<int, int>> cover;
  for(const Piece& p : T.pieces)
    if(face_of_halfedge[std::size_t(p.halfedge)] >= 0) cover.emplace_back(face_of_halfedge[std::size_t(p.halfedge)], p.face);
  for(const auto& m : T.touched)
    if(face_of_halfedge[std::size_t(m.first)] >= 0) cover.emplace_back(face_of_halfedge[std::size_t(m.first)], m.second);
  const std::vector<int> enclosing = enclosing_faces(M, T, Q, face_of_halfedge);
  for(int f = 0; f < M.nf; ++f)
    if(enclosing[std::size_t(f)] >= 0) cover.emplace_back(enclosing[std::size_t(f)], f);
  std::sort(cover.begin(), cover.end());
  cover.erase(std::unique(cover.begin(), cover.end()), cover.end());
  std::vector<char> covered(std::size_t(M.nf), 0);
  for(const auto& c : cover) covered[std::size_t(c.second)] = 1;
  for(int f = 0; f < M.nf; ++f)
  {
    if(!covered[std::size_t(f)]) R.unextracted_faces.push_back(std::size_t(f));
    R.folded_faces += M.folded[std::size_t(f)] ? 1 : 0;
  }
  return cover;
}

// The quad mesh as a polygon soup over its used vertices, with each point's place on the
// surface; made manifold (orient_polygon_soup() splits a vertex where faces are missing).
template <class Point>
struct Quad_mesh_soup
{
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  std::vector<Surface_location> where; // per point
  std::vector<char> is_pole;           // per point
  std::vector<int> grid_point;         // per point: its grid point
};

template <class Point>
Quad_mesh_soup<Point> quad_mesh_soup(const Integer_grid_map& M, const Grid_points& P, const Quad_mesh_halfedges& Q,
                                     std::vector<std::vector<int>>&& faces, Quad_mesh_extraction_report& R)
{
  Quad_mesh_soup<Point> S;
  std::vector<int> used(Q.around.size(), -1);
  for(const auto& face : faces)
  {
    S.polygons.emplace_back();
    for(int v : face)
    {
      if(used[std::size_t(v)] < 0)
      {
        used[std::size_t(v)] = int(S.points.size());
        const Grid_point& g = P.point[std::size_t(Q.vertex_point[std::size_t(v)])];
        Surface_location L = locate_on_surface(M, g.face, g.x);
        if(g.pole >= 0) L.point = M.pole_point[std::size_t(g.pole)];
        else if(g.kind == 2) L.point = M.point[std::size_t(g.element)];
        S.where.push_back(L);
        S.is_pole.push_back(g.pole >= 0);
        S.grid_point.push_back(Q.vertex_point[std::size_t(v)]);
        S.points.emplace_back(L.point[0], L.point[1], L.point[2]);
      }
      S.polygons.back().push_back(std::size_t(used[std::size_t(v)]));
    }
  }
  if(CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(S.polygons)) return S;
  struct Visitor : CGAL::Polygon_mesh_processing::Default_orientation_visitor
  {
    Quad_mesh_soup<Point>* soup = nullptr;
    void duplicated_vertex(std::size_t from, std::size_t)
    {
      soup->where.push_back(soup->where[from]);
      soup->is_pole.push_back(soup->is_pole[from]);
      soup->grid_point.push_back(soup->grid_point[from]);
    }
  } visitor;
  visitor.soup = &S;
  const std::size_t before = S.points.size();
  CGAL::Polygon_mesh_processing::orient_polygon_soup(S.points, S.polygons, CGAL::parameters::visitor(visitor));
  R.split_vertices = S.points.size() - before;
  return S;
}

// The smoothing of the soup's points on the surface of the map (quad_mesh_smoothing.h), with
// the feature edges of parameters::feature_edge_map() and the borders as creases.
template <class PolygonMesh, class NP, class Point>
void smooth_quad_mesh_soup(const PolygonMesh& pm, const NP& np, const Integer_grid_map& M, const Grid_points& P, int iterations,
                           Quad_mesh_soup<Point>& soup, Quad_mesh_smoothing_report& R)
{
  Stage_clock clock;
  const std::vector<char> feature = feature_halfedges(pm, CGAL::get_initialized_halfedge_index_map(pm, np), np);
  const Quad_smoothing_counts C = smooth_quad_mesh(M, P, feature, soup.polygons, soup.grid_point, soup.is_pole, soup.where, iterations);
  for(std::size_t i = 0; i < soup.points.size(); ++i)
  {
    const Vec3& p = soup.where[i].point;
    soup.points[i] = Point(p[0], p[1], p[2]);
  }
  R.iterations = C.iterations;
  R.surface_vertices = C.surface_vertices;
  R.crease_vertices = C.crease_vertices;
  R.fixed_vertices = C.fixed_vertices;
  R.moves = C.moves;
  R.mean_quad_angle_deviation_before = C.before.mean_deviation;
  R.min_quad_angle_before = C.before.min;
  R.max_quad_angle_before = C.before.max;
  R.seconds = clock.lap();
}

// The named parameters' output maps: each vertex's face and barycentric coordinates, each face's covered faces.
template <class PolygonMesh, class NP, class QuadMesh, class Point>
void write_extraction_maps(const PolygonMesh& pm, const NP& np, const QuadMesh& quad_mesh, const Quad_mesh_soup<Point>& soup,
                           const std::vector<std::pair<int, int>>& cover)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using pm_face = typename boost::graph_traits<PolygonMesh>::face_descriptor;
  using q_vertex = typename boost::graph_traits<QuadMesh>::vertex_descriptor;
  using q_face = typename boost::graph_traits<QuadMesh>::face_descriptor;
  std::vector<pm_face> pm_faces(num_faces(pm), boost::graph_traits<PolygonMesh>::null_face());
  const auto fim = CGAL::get_initialized_face_index_map(pm, np);
  for(pm_face f : faces(pm)) pm_faces[get(fim, f)] = f;
  auto vloc = choose_parameter(get_parameter(np, internal_np::vertex_location_map),
                               CGAL::Constant_property_map<q_vertex, std::pair<pm_face, std::array<double, 3>>>());
  auto fcov = choose_parameter(get_parameter(np, internal_np::face_cover_map), CGAL::Constant_property_map<q_face, std::vector<pm_face>>());
  std::size_t i = 0; // the soup's points and polygons are the mesh's vertices and faces, in order
  for(q_vertex v : vertices(quad_mesh))
  {
    const Surface_location& L = soup.where[i++];
    put(vloc, v, std::make_pair(pm_faces[std::size_t(L.face)], L.b));
  }
  std::vector<std::size_t> first(soup.polygons.size() + 1, 0); // cover is sorted by quad face
  for(const auto& c : cover) ++first[std::size_t(c.first) + 1];
  for(std::size_t f = 0; f < soup.polygons.size(); ++f) first[f + 1] += first[f];
  i = 0;
  for(q_face f : faces(quad_mesh))
  {
    std::vector<pm_face> c;
    for(std::size_t k = first[i]; k < first[i + 1]; ++k) c.push_back(pm_faces[std::size_t(cover[k].second)]);
    put(fcov, f, c);
    ++i;
  }
}

} // namespace internal

/// \ingroup PkgQuadCoverParameterization
/// Builds the quad mesh of an integer-grid map: its vertices are the points where `u` and `v`
/// are both integers, its edges follow the integer iso-lines of the map, and its faces are the
/// cells between them.
///
/// - The map is the one `parameterize_with_quad_stars()` writes (triangles linear, degenerate
///   quads bilinear; or `parameterize()`'s, triangles only), after rounding and with
///   `parameters::integer_singularities(true)`: across every edge the two sides differ by a
///   rotation by a multiple of 90° and an integral translation, and every cone lies on an integer
///   point. A map that is not one is refused, naming the edge or the cone.
/// - Iso-lines are traced across the cut with the transitions `J^r (u, v) + d`, so the quad mesh
///   has no seam. A cone of index ±1/4 becomes a vertex of valence 3 or 5.
/// - At a star of index `+k` the iso-lines that run into the star's inner loop all end at one
///   vertex, the pole `p`, which gets one triangle per pair of consecutive lines: a fan whose
///   valence is the star's period (paper fig. 1, right). Every other face of a closed map is a quad.
/// - Where a point lies (in a face, on an edge, on a vertex) and which way an iso-line leaves it
///   are decided with exact predicates (the corner coordinates are first made exactly consistent
///   across the cut, then compared exactly or through CGAL's filtered exact orientation), so that
///   every tie is decided once, as in QEx (Ebke et al. 2013).
/// - At a border that is not on an iso-line the quad mesh ends with polygons clipped by it: their
///   corners on the border are where the iso-lines cross it (the border's own vertices between
///   them are not kept). A border on an iso-line gives quads.
/// - A map with fold-overs left is extracted where it is consistent; the faces of the map that
///   could not be extracted are reported, and the output stays manifold (a vertex is split where
///   needed).
/// - With `parameters::quad_smoothing_iterations()`, the vertices are then moved on the surface of
///   `pm` to bring the quads' corners toward 90° (the integer points' places are the default):
///   the connectivity stays, every vertex stays on `pm` (its place is in `vertex_location_map`),
///   the vertices on feature edges (`feature_edge_map`) and on borders stay on their curves, and
///   no quad is folded.
///
/// \tparam PolygonMesh a model of `FaceListGraph` and `HalfedgeListGraph`
/// \tparam UVMap a `ReadablePropertyMap` from halfedges to a 2D point (the corner of `face(h)` at `target(h)`)
/// \tparam QuadMesh a model of `MutableFaceGraph` with an internal point map (`Surface_mesh` in the examples)
/// \param pm the parameterized mesh, as written by `parameterize_with_quad_stars()` or `parameterize()`
/// \param uv its corner texture coordinates
/// \param quad_mesh receives the quad mesh; it must be empty
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `pm`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<PolygonMesh>::vertex_descriptor` as key type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, pm)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{a property map associating to each vertex of `pm` a unique index between `0` and `num_vertices(pm) - 1`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map}
///   \cgalParamNEnd
///   \cgalParamNBegin{face_index_map}
///     \cgalParamDescription{a property map associating to each face of `pm` a unique index between `0` and `num_faces(pm) - 1`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map}
///     \cgalParamExtra{the indices of `Quad_mesh_extraction_report::unextracted_faces` are these}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::vertex_location_map}
///     \cgalParamDescription{receives, for each vertex of `quad_mesh`, the face of `pm` it lies in and its barycentric coordinates there}
///     \cgalParamType{a model of `WritablePropertyMap` with the vertices of `QuadMesh` as key type and
///                    `std::pair<boost::graph_traits<PolygonMesh>::face_descriptor, std::array<double, 3>>` as value type}
///     \cgalParamDefault{unused}
///     \cgalParamExtra{the coordinates follow `evaluate_uv()`: on a degenerate quad they refer to the triangle `(p, a_k, a_{k+1})`}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::maximum_quad_count}
///     \cgalParamDescription{the most quads to build: a map whose area in `(u, v)` is more unit cells
///                           is refused before the quad mesh is allocated}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{5,000,000 (about 8 GB while it is built)}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::face_cover_map}
///     \cgalParamDescription{receives, for each face of `quad_mesh`, the faces of `pm` whose interior it meets}
///     \cgalParamType{a model of `WritablePropertyMap` with the faces of `QuadMesh` as key type and
///                    `std::vector<boost::graph_traits<PolygonMesh>::face_descriptor>` as value type}
///     \cgalParamDefault{unused}
///     \cgalParamExtra{the faces are those of the cell of the map; the smoothing moves the vertices
///                     by a fraction of a cell, so that a smoothed face may also meet neighbours of these}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::quad_smoothing_iterations}
///     \cgalParamDescription{the iterations of the smoothing of the quad mesh on the surface of `pm`, which
///                           brings the quads' corners toward 90°: each moves every vertex toward the mean
///                           of the corners that the best-fitting squares of its quads give it, on the
///                           surface (straight within a face, unfolded across an edge); a vertex on a
///                           feature edge or a border moves along its curve only; poles, corners of the
///                           curves, and the vertices of the quad mesh's border that are not on the input's
///                           border stay. A move is halved (three times at most, then dropped) if a corner
///                           of the vertex's faces would turn about the surface normal, or if the sum of
///                           `|angle − 90°|` over the corners it changes would grow}
///     \cgalParamType{`int`, `≥ 0`}
///     \cgalParamDefault{0: the vertices stay at the integer points of the map}
///     \cgalParamExtra{the connectivity is not changed; `vertex_location_map` gives the moved vertices'
///                     places; a negative number is refused (`Invalid_input`); see
///                     `Quad_mesh_extraction_report::smoothing`. Each iteration costs time linear in the
///                     size of the quad mesh}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::feature_edge_map}
///     \cgalParamDescription{the feature edges of `pm`, which the smoothing keeps its vertices on: a vertex on
///                           one moves along its curve only, and no other vertex crosses one}
///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<PolygonMesh>::edge_descriptor`
///                    as key type and `bool` as value type}
///     \cgalParamDefault{no feature edge (the borders are always kept)}
///     \cgalParamExtra{the map given to `parameterize_with_quad_stars()`: the edges the stars add are not features}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the report
/// \throws Invalid_input if `pm` is empty or has a face that is neither a triangle nor a
///         degenerate quad of a star, if the map is not an integer-grid map (naming the edge or
///         the cone), if its area is more than `Quad_cover::parameters::maximum_quad_count` cells,
///         if `quad_mesh` is not empty, or for a negative `quad_smoothing_iterations`
template <class PolygonMesh, class UVMap, class QuadMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Quad_mesh_extraction_report extract_quad_mesh(const PolygonMesh& pm, const UVMap& uv, QuadMesh& quad_mesh,
                                              const NamedParameters& np = CGAL::parameters::default_values())
{
  using Point = typename boost::property_traits<typename boost::property_map<QuadMesh, CGAL::vertex_point_t>::type>::value_type;
  internal::Stage_clock clock;
  Quad_mesh_extraction_report R;
  if(num_faces(pm) == 0) throw Invalid_input("extract_quad_mesh(): the mesh has no face");
  if(num_vertices(quad_mesh) != 0 || num_faces(quad_mesh) != 0)
    throw Invalid_input("extract_quad_mesh(): the output quad mesh must be empty");
  const auto vpm = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                                      get_const_property_map(CGAL::vertex_point, pm));
  const int smoothing_iterations = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::quad_smoothing_iterations), 0);
  if(smoothing_iterations < 0)
    throw Invalid_input("extract_quad_mesh(): quad_smoothing_iterations must be 0 or more, not " + std::to_string(smoothing_iterations));
  const internal::Integer_grid_map M = internal::make_integer_grid_map(pm, uv, vpm, np, 1e-6); // exact corners
  internal::check_quad_mesh_size(M, CGAL::parameters::choose_parameter(
                                      CGAL::parameters::get_parameter(np, internal_np::maximum_quad_count), std::size_t(5000000)));
  const internal::Grid_points P = internal::find_grid_points(M);                              // the vertices
  internal::Traced_iso_lines T;
  const internal::Quad_mesh_halfedges Q = internal::trace_quad_mesh(M, P, T);                 // the edges
  std::vector<std::vector<int>> loops;
  std::vector<std::vector<int>> polygons = internal::quad_mesh_faces(Q, R.dropped_polygons, &loops); // the faces
  const std::vector<std::pair<int, int>> cover = internal::face_covers(M, T, Q, loops, R);
  internal::Quad_mesh_soup<Point> soup = internal::quad_mesh_soup<Point>(M, P, Q, std::move(polygons), R);
  if(smoothing_iterations > 0) internal::smooth_quad_mesh_soup(pm, np, M, P, smoothing_iterations, soup, R.smoothing);
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(soup.points, soup.polygons, quad_mesh);
  internal::write_extraction_maps(pm, np, quad_mesh, soup, cover);
  internal::summarize_quad_mesh(quad_mesh, soup.is_pole, R);
  for(int f = 0; f < M.nf; ++f) if(!M.folded[std::size_t(f)]) R.parameter_area += internal::uv_area(M, f);
  R.pole_vertices = M.pole_point.size();
  R.border_loops_without_iso_lines = Q.border_loops_without_points;
  R.vertices_inside_faces = Q.vertices_inside_faces;
  R.seconds = clock.lap();
  return R;
}

} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_EXTRACT_QUAD_MESH_H
