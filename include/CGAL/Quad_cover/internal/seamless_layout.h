// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_INTERNAL_SEAMLESS_LAYOUT_H
#define CGAL_QUAD_COVER_INTERNAL_SEAMLESS_LAYOUT_H

// The unknowns of the QuadCover solve (DESIGN §3.1). The cut graph is split into cut paths
// between nodes; each path P carries one transition (J^r_P, d_P). Every wedge of the cut mesh
// is an affine function of its vertex's reference wedge and of the paths' translations:
//   w = J^rho w_ref + sum_k M_k z_k,
// found by walking counter-clockwise around the vertex and crossing cut paths (paper eq. 1).
// Going once around a node closes a loop: (I - J^t) w_ref = tau, with t the vertex type. At a
// node of type 0 this is a linear relation tau = 0 among translations; at a cone it fixes the
// cone's position (or, with integer singular positions, relates the cone's own position
// unknown to the translations). The relations are few (a handful per node) and are
// eliminated once by Gauss-Jordan on a small dense matrix, preferring unit pivots so that
// integer free values give integer eliminated values.

#include <CGAL/Quad_cover/errors.h>
#include <CGAL/Quad_cover/internal/halfedge_arrays.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Quad_cover {
namespace internal {

using Mat2 = Eigen::Matrix2d;

/// J^k, the rotation by k quarter turns of the (u, v) plane: J(u, v) = (−v, u).
inline Mat2 rotation(int k)
{
  k = ((k % 4) + 4) % 4;
  Mat2 J;
  J << 0, -1, 1, 0;
  Mat2 R = Mat2::Identity();
  for(int i = 0; i < k; ++i) R = J * R;
  return R;
}

/// M z_var, z_var a 2-vector interface unknown (a path translation or a cone position).
struct Term
{
  int var;
  Mat2 M;
};

/// Adds `t` into `terms`, merging by variable.
inline void add_term(std::vector<Term>& terms, int var, const Mat2& M)
{
  for(Term& t : terms)
    if(t.var == var) { t.M += M; return; }
  terms.push_back({var, M});
}

/// A wedge value: J^rho w_ref(vertex) + sum terms, or, when the vertex has no reference
/// unknown (a cone whose position is eliminated), sum terms only.
struct Wedge
{
  int vertex = -1;
  int rho = 0;
  std::vector<Term> terms;
};

struct Cut_path
{
  std::vector<int> halfedges; // along the path; face(h) is its left side
  int matching = 0;           // r_P: w_right = J^r w_left + d_P
};

struct Seamless_layout
{
  std::vector<int> wedge_of;   // per halfedge h (not border): the wedge of corner (face(h), target(h))
  std::vector<Wedge> wedges;
  std::vector<Cut_path> paths; // vector unknown P is d_P
  std::vector<int> cone_var;   // per vertex: its position's vector unknown (integer singular positions), or -1
  std::vector<char> has_ref;   // per vertex: w_ref is an unknown
  int vector_vars = 0;         // paths + cone positions
  Eigen::MatrixXd relations;   // rows over the 2*vector_vars scalar interface unknowns
  std::vector<int> first_corner; // per vertex: the halfedge (pointing to it) where its walk starts
  std::vector<int> path_of;    // per halfedge on the cut: its path; -1 elsewhere
  std::vector<char> forward;   // per halfedge on the cut: along its path's direction
};

/// What the steps of `build_seamless_layout()` read about the mesh and its cut: the inputs, the
/// cut degree and the nodes of every vertex, and the order in which vertices are visited.
struct Layout_walk
{
  const Halfedge_arrays& M;
  const std::vector<char>& cut;
  const std::vector<int>& jump;
  const std::vector<int>& type;
  std::vector<int> degree;     // per vertex: its cut edges
  std::vector<char> on_border; // per vertex
  std::vector<char> node;      // per vertex: where cut paths end
  std::vector<int> order;      // the vertices in point order

  Layout_walk(const Halfedge_arrays& mesh, const std::vector<char>& cut_edges, const std::vector<int>& jumps,
              const std::vector<int>& types, const std::vector<char>& singular)
    : M(mesh), cut(cut_edges), jump(jumps), type(types), degree(mesh.nv, 0), on_border(mesh.nv, 0), node(mesh.nv, 0),
      order(mesh.nv)
  {
    for(int h = 0; h < M.nh; ++h)
    {
      if(cut[h]) ++degree[M.target[h]];
      if(M.is_border(h)) on_border[M.target[h]] = 1;
    }
    for(int v = 0; v < M.nv; ++v)
      node[v] = degree[v] > 0 && (degree[v] != 2 || singular[v] || on_border[v]);
    // Everything is numbered in an order that depends on the geometry only (points in
    // lexicographic order), not on the vertex or halfedge indices, so that the elimination picks
    // the same free unknowns, and the solve gives the same map, whatever the vertex order.
    for(int v = 0; v < M.nv; ++v) order[v] = v;
    std::sort(order.begin(), order.end(), [this](int a, int b) { return less_point(a, b); });
  }

  bool less_point(int a, int b) const
  {
    const Vec3 &p = M.point[a], &q = M.point[b];
    return std::lexicographical_compare(p.data(), p.data() + 3, q.data(), q.data() + 3) ||
           (p == q && a < b);
  }

  // Halfedges pointing to v, counter-clockwise: after the border on boundary vertices, else
  // from the one whose source comes first in point order.
  std::vector<int> incoming(int v) const
  {
    std::vector<int> in;
    int h = M.vertex_halfedge[v];
    if(h < 0) return in; // isolated vertex
    if(M.is_border(h)) h = M.ccw_in(h);
    const int start = h;
    do {
      in.push_back(h);
      if(M.is_border(M.opposite[h])) break;
      h = M.ccw_in(h);
    } while(h != start);
    if(!M.is_border(M.opposite[in.back()]))
    {
      std::size_t first = 0;
      for(std::size_t k = 1; k < in.size(); ++k)
        if(less_point(M.source(in[k]), M.source(in[first]))) first = k;
      std::rotate(in.begin(), in.begin() + first, in.end());
    }
    return in;
  }
};

/// The cut path that starts with halfedge `h`, up to the next node (or around its cycle), added
/// to `L.paths`.
inline void trace_cut_path(const Layout_walk& W, int h, Seamless_layout& L)
{
  const Halfedge_arrays& M = W.M;
  Cut_path P;
  for(;;)
  {
    P.halfedges.push_back(h);
    L.path_of[h] = L.path_of[M.opposite[h]] = int(L.paths.size());
    L.forward[h] = 1;
    const int v = M.target[h];
    if(W.node[v]) break;
    int next = -1;
    for(int g : W.incoming(v))
      if(W.cut[g] && g != h && L.path_of[M.opposite[g]] < 0) { next = M.opposite[g]; break; }
    if(next < 0) break; // closed a cycle back to its start
    h = next;
  }
  P.matching = ((W.jump[P.halfedges.front()] % 4) + 4) % 4;
  for(int g : P.halfedges)
    if(((W.jump[g] % 4) + 4) % 4 != P.matching)
      throw Numerical_failure("the matching is not constant along a cut path (the cut graph is inconsistent)");
  L.paths.push_back(P);
}

/// Step 1: the cut paths between nodes; cycles without a node get one.
inline void find_cut_paths(Layout_walk& W, Seamless_layout& L)
{
  const Halfedge_arrays& M = W.M;
  L.path_of.assign(M.nh, -1);
  L.forward.assign(M.nh, 0);
  for(int v : W.order)
    if(W.node[v])
      for(int g : W.incoming(v))
        if(W.cut[g] && L.path_of[g] < 0) trace_cut_path(W, M.opposite[g], L);
  for(int v : W.order) // cycles without a node: start at their first vertex in point order
    for(int g : W.incoming(v))
      if(W.cut[g] && L.path_of[g] < 0)
      {
        W.node[v] = 1;
        trace_cut_path(W, M.opposite[g], L);
      }
}

/// Step 2: the vector unknowns, one per path, one per cone with an integer position
/// (`integer_position[v]`).
inline void number_vector_unknowns(const Layout_walk& W, const std::vector<char>& integer_position, Seamless_layout& L)
{
  L.vector_vars = int(L.paths.size());
  L.cone_var.assign(W.M.nv, -1);
  L.has_ref.assign(W.M.nv, 1);
  for(int v : W.order)
    if(W.type[v] != 0)
    {
      if(integer_position[v]) L.cone_var[v] = L.vector_vars++;
      L.has_ref[v] = 0;
    }
}

/// The wedge of vertex `v` after crossing edge(h) from face(h) to face(opposite(h)), from the
/// wedge `cur` before it (paper eq. 1).
inline Wedge cross_cut_path(const Seamless_layout& L, const Wedge& cur, int v, int h)
{
  const int P = L.path_of[h];
  const int r = L.paths[P].matching;
  Wedge nw;
  nw.vertex = v;
  if(L.forward[h]) // left to right: w' = J^r w + d_P
  {
    nw.rho = cur.rho + r;
    for(const Term& t : cur.terms) add_term(nw.terms, t.var, rotation(r) * t.M);
    add_term(nw.terms, P, Mat2::Identity());
  }
  else // right to left: w' = J^-r (w - d_P)
  {
    nw.rho = cur.rho - r;
    for(const Term& t : cur.terms) add_term(nw.terms, t.var, rotation(-r) * t.M);
    add_term(nw.terms, P, -rotation(-r));
  }
  nw.rho = ((nw.rho % 4) + 4) % 4;
  return nw;
}

/// Closes the loop around the interior vertex `v`, w_first = J^rho w_first + tau, with `nw` the
/// wedge reached after going once around and `first` the index of the vertex's first wedge: a
/// node of type 0 gives relations tau = 0 (into `rows`, over `ns` scalar interface unknowns); a
/// cone's position either gets relations to its own unknown or follows from the translations.
inline void close_vertex_loop(const Layout_walk& W, int v, int first, const Wedge& nw, int ns, Seamless_layout& L,
                              std::vector<Eigen::RowVectorXd>& rows)
{
  if(nw.rho != ((W.type[v] % 4) + 4) % 4)
    throw Numerical_failure("the matchings around a vertex do not add up to its type");
  const Mat2 A = Mat2::Identity() - rotation(nw.rho);
  if(nw.rho == 0)
  {
    Eigen::RowVectorXd r0 = Eigen::RowVectorXd::Zero(ns), r1 = Eigen::RowVectorXd::Zero(ns);
    for(const Term& t : nw.terms)
    {
      r0.segment<2>(2 * t.var) += t.M.row(0);
      r1.segment<2>(2 * t.var) += t.M.row(1);
    }
    if(r0.cwiseAbs().maxCoeff() > 0.5) rows.push_back(r0);
    if(r1.cwiseAbs().maxCoeff() > 0.5) rows.push_back(r1);
  }
  else if(L.cone_var[v] >= 0)
  {
    // (I - J^t) c_v - tau = 0; then w_ref = c_v
    Eigen::RowVectorXd r0 = Eigen::RowVectorXd::Zero(ns), r1 = Eigen::RowVectorXd::Zero(ns);
    r0.segment<2>(2 * L.cone_var[v]) += A.row(0);
    r1.segment<2>(2 * L.cone_var[v]) += A.row(1);
    for(const Term& t : nw.terms)
    {
      r0.segment<2>(2 * t.var) -= t.M.row(0);
      r1.segment<2>(2 * t.var) -= t.M.row(1);
    }
    rows.push_back(r0);
    rows.push_back(r1);
    for(int i = first; i < int(L.wedges.size()); ++i)
      add_term(L.wedges[i].terms, L.cone_var[v], rotation(L.wedges[i].rho));
  }
  else
  {
    // w_ref = (I - J^t)^-1 tau: the cone's position follows from the translations
    const Mat2 Ainv = A.inverse();
    std::vector<Term> ref;
    for(const Term& t : nw.terms) add_term(ref, t.var, Ainv * t.M);
    for(int i = first; i < int(L.wedges.size()); ++i)
      for(const Term& t : ref) add_term(L.wedges[i].terms, t.var, rotation(L.wedges[i].rho) * t.M);
  }
}

/// Step 3 at vertex `v`: its wedges, by walking counter-clockwise around it and crossing cut
/// paths, and the loop relations when the walk closes at a node (into `rows`).
inline void walk_around_vertex(const Layout_walk& W, int v, int ns, Seamless_layout& L, std::vector<Eigen::RowVectorXd>& rows)
{
  std::vector<int> in = W.incoming(v);
  if(W.degree[v] > 0 && !W.on_border[v])
  {
    // start right after a cut edge
    std::size_t k = 0;
    while(!W.cut[in[k]]) ++k;
    std::rotate(in.begin(), in.begin() + (k + 1) % in.size(), in.end());
  }
  const int first = int(L.wedges.size());
  L.first_corner[v] = in.front();
  L.wedges.push_back(Wedge());
  L.wedges.back().vertex = v;
  for(std::size_t k = 0; k < in.size(); ++k)
  {
    const int h = in[k];
    L.wedge_of[h] = int(L.wedges.size()) - 1;
    if(!W.cut[h]) continue;
    Wedge nw = cross_cut_path(L, L.wedges.back(), v, h);
    if(k + 1 < in.size())
      L.wedges.push_back(std::move(nw));
    else
      close_vertex_loop(W, v, first, nw, ns, L, rows); // closed the loop around an interior vertex
  }
}

/// Builds wedges, paths and loop relations. `cut[h]` is true on both halfedges of cut edges;
/// `jump[h]` the combed period jumps; `type[v]` the vertex types (0 on boundary vertices);
/// `singular[v]` non-zero index; `integer_position[v]`: the cone at v gets an integer position
/// unknown (integer singularities, or a cone on a feature).
inline Seamless_layout build_seamless_layout(const Halfedge_arrays& M, const std::vector<char>& cut,
                                             const std::vector<int>& jump, const std::vector<int>& type,
                                             const std::vector<char>& singular, const std::vector<char>& integer_position)
{
  Seamless_layout L;
  Layout_walk W(M, cut, jump, type, singular);
  find_cut_paths(W, L);                               // 1. cut paths
  number_vector_unknowns(W, integer_position, L);      // 2. vector unknowns
  // 3. Wedges by walking around each vertex; loop relations at nodes.
  L.wedge_of.assign(M.nh, -1);
  L.first_corner.assign(M.nv, -1);
  std::vector<Eigen::RowVectorXd> rows;
  const int ns = 2 * L.vector_vars;
  for(int v : W.order)
    if(M.vertex_halfedge[v] >= 0) walk_around_vertex(W, v, ns, L, rows);
  L.relations.resize(int(rows.size()), ns);
  for(std::size_t i = 0; i < rows.size(); ++i) L.relations.row(int(i)) = rows[i];
  return L;
}

/// Gauss-Jordan elimination of the loop relations R x = 0 over the scalar interface unknowns.
/// Returns, per scalar unknown, -1 if it stays free, or the row of `expr` giving it as a
/// combination of the free ones: x_p = expr.row(k) · x (expr has zero columns on pivots).
struct Eliminated_relations
{
  std::vector<int> pivot_row; // per scalar interface unknown: row in expr, or -1 (free)
  Eigen::MatrixXd expr;       // one row per eliminated unknown
};

inline Eliminated_relations eliminate_relations(Eigen::MatrixXd R)
{
  const int m = int(R.rows()), n = int(R.cols());
  Eliminated_relations E;
  E.pivot_row.assign(n, -1);
  std::vector<int> pivots, pivot_rows;
  std::vector<char> is_pivot(n, 0);
  for(int row = 0; row < m; ++row)
  {
    // row is already reduced by every earlier pivot (full Gauss-Jordan below).
    // Pivot: prefer |a| = 1 (keeps integers integral), else the largest.
    int best = -1;
    double best_score = 0;
    for(int j = 0; j < n; ++j)
    {
      if(is_pivot[j]) continue;
      const double a = std::abs(R(row, j));
      if(a < 1e-9) continue;
      const double score = std::abs(a - 1) < 1e-12 ? 1e9 : a;
      if(score > best_score) { best_score = score; best = j; }
    }
    if(best < 0) continue; // a relation implied by the others
    R.row(row) /= R(row, best);
    for(int k = 0; k < m; ++k)
      if(k != row && R(k, best) != 0) R.row(k) -= R(k, best) * R.row(row);
    is_pivot[best] = 1;
    pivots.push_back(best);
    pivot_rows.push_back(row);
  }
  E.expr = Eigen::MatrixXd::Zero(int(pivots.size()), n);
  for(std::size_t k = 0; k < pivots.size(); ++k)
  {
    E.pivot_row[pivots[k]] = int(k);
    for(int j = 0; j < n; ++j)
      if(!is_pivot[j]) E.expr(int(k), j) = -R(pivot_rows[k], j);
  }
  // clean round-off so that unit-pivot eliminations stay exact small integers
  for(int i = 0; i < E.expr.rows(); ++i)
    for(int j = 0; j < n; ++j)
    {
      const double r = std::round(E.expr(i, j));
      if(std::abs(E.expr(i, j) - r) < 1e-12) E.expr(i, j) = r;
    }
  return E;
}

} // namespace internal
} // namespace Quad_cover
} // namespace CGAL

#endif
