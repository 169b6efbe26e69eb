// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_INTERNAL_UNKNOWNS_H
#define CGAL_QUAD_COVER_INTERNAL_UNKNOWNS_H

// The scalar unknowns of the QuadCover system (DESIGN §3.1) and the linear forms over them:
// two unknowns per vertex reference wedge (a scalar on a feature curve is eliminated in favour
// of its curve's integer unknown, feature_alignment.h), then the free scalar interface unknowns
// left by the elimination of the loop relations (the integer unknowns). Every wedge's u and v
// are forms over these unknowns.

#include <CGAL/Quad_cover/errors.h>
#include <CGAL/Quad_cover/internal/feature_alignment.h>
#include <CGAL/Quad_cover/internal/halfedge_arrays.h>
#include <CGAL/Quad_cover/internal/seamless_layout.h>

#include <Eigen/Core>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Quad_cover {
namespace internal {

using Form = std::vector<std::pair<int, double>>; // sum coef * unknown

inline double evaluate(const Form& f, const Eigen::VectorXd& y)
{
  double s = 0;
  for(const auto& t : f) s += t.second * y[t.first];
  return s;
}

inline void add_scaled(Form& out, const Form& f, double c)
{
  if(c == 0) return;
  for(const auto& t : f) out.emplace_back(t.first, c * t.second);
}

/// The numbering of the unknowns and the forms of the interface unknowns and of the wedges.
struct Unknowns
{
  std::vector<int> ref;               // per vertex: its unknown pair k, or -1 (no reference wedge, isolated)
  std::vector<int> scalar;            // per vertex scalar 2v + c: its unknown, or -1 (none, or eliminated by a feature)
  std::vector<Form> scalar_forms;     // per vertex scalar: its form over the unknowns (empty: 0)
  std::vector<int> fixed;             // the integer unknowns: the free scalar interface unknowns and the feature iso-lines
  std::vector<int> ref_corner;        // per vertex: a halfedge whose corner is its reference wedge
  std::vector<int> vertex_of_unknown; // per unknown: its vertex, or -1 (interface unknowns)
  bool decoupled = false;             // u and v do not mix: u unknowns first, then v in the same order
  int half = 0;                       // > 0 when decoupled: the unknowns of u (and of v)
  int n = 0;                          // the scalar unknowns
  std::vector<Form> interface_forms;  // per scalar interface unknown: its form over the unknowns
  std::vector<Form> forms;            // per wedge i: its u form (2i) and its v form (2i + 1)

  /// The index of the (c = 0: first, 1: second) scalar of the k-th unknown pair.
  int index(int k, int c) const { return decoupled ? k + c * half : 2 * k + c; }
};

/// The singular vertices and their one-ring neighbours.
inline std::vector<char> near_singular_vertices(const Halfedge_arrays& M, const std::vector<int>& singular_index)
{
  std::vector<char> near_singular(M.nv, 0);
  for(int v : singular_index)
  {
    near_singular[v] = 1;
    int h = M.vertex_halfedge[v];
    const int start = h;
    do {
      near_singular[M.source(h)] = 1;
      h = M.opposite[M.next[h]];
    } while(h != start);
  }
  return near_singular;
}

/// Labels the connected component (through faces) of vertex `v0` with `c` in `comp` and returns
/// its anchor vertex: the one with the smallest coordinates, so that the choice does not depend
/// on the vertex order, among those with no singular vertex in their ring where there are such.
inline int anchor_vertex_of_component(const Halfedge_arrays& M, const Seamless_layout& L,
                                      const std::vector<char>& near_singular, int v0, int c, std::vector<int>& comp)
{
  std::vector<int> q{v0};
  comp[v0] = c;
  int best = -1;
  bool best_clear = false;
  for(std::size_t i = 0; i < q.size(); ++i)
  {
    const int v = q[i];
    if(L.has_ref[v])
    {
      const bool clear = !near_singular[v];
      if(best < 0 || (clear && !best_clear) ||
         (clear == best_clear && std::lexicographical_compare(M.point[v].data(), M.point[v].data() + 3,
                                                              M.point[best].data(), M.point[best].data() + 3)))
      {
        best = v;
        best_clear = clear;
      }
    }
    int h = M.vertex_halfedge[v];
    const int start = h;
    do {
      const int u = M.source(h);
      if(comp[u] < 0) { comp[u] = c; q.push_back(u); }
      h = M.opposite[M.next[h]];
    } while(h != start);
  }
  if(best < 0) // every vertex is singular: there is no regular vertex to fix the translation at
    throw Invalid_input("every vertex of the connected component of vertex " + std::to_string(v0) + " (" + std::to_string(q.size()) +
                        " vertices) is a singularity of the field, so the translation of its map cannot be fixed at a vertex: "
                        "refine the mesh (for example with CGAL::Polygon_mesh_processing::isotropic_remeshing() or "
                        "subdivision) or use a field with fewer singularities");
  return best;
}

/// The anchor vertex of every connected component, away from the singularities and from the
/// feature edges (`feature` per halfedge, or empty) where it can be: a spring holds it at (0, 0)
/// in the first pass, which fixes the map's translation (internal/anchor_springs.h).
inline std::vector<int> anchor_vertices(const Halfedge_arrays& M, const Seamless_layout& L,
                                        const std::vector<int>& singular_index, const std::vector<char>& feature = {})
{
  std::vector<char> near_singular = near_singular_vertices(M, singular_index);
  for(int h = 0; h < int(feature.size()); ++h) // the faces along a feature edge
    if(feature[std::size_t(h)] && !M.is_border(h))
      for(int g = h, k = 0; k < 3; ++k, g = M.next[g]) near_singular[std::size_t(M.target[g])] = 1;
  std::vector<int> comp(M.nv, -1);
  std::vector<int> anchors;
  for(int v0 = 0; v0 < M.nv; ++v0)
  {
    if(comp[v0] >= 0 || M.vertex_halfedge[v0] < 0) continue;
    anchors.push_back(anchor_vertex_of_component(M, L, near_singular, v0, int(anchors.size()), comp));
  }
  return anchors;
}

/// With only even matchings and types (always for symmetry orders 1 and 2), u and v do not
/// mix: the system is two copies of one matrix, u unknowns first, then v unknowns in the same
/// order, and only one copy is factorized.
inline bool is_decoupled(const Seamless_layout& L, const Eliminated_relations& E, const Feature_alignment& A)
{
  const int ns = 2 * L.vector_vars;
  bool decoupled = !A.any(); // a feature fixes u at some vertices, v at others
  for(const auto& P : L.paths) decoupled = decoupled && P.matching % 2 == 0;
  for(const auto& w : L.wedges) decoupled = decoupled && w.rho % 2 == 0;
  for(int j = 0; j < ns; j += 2) decoupled = decoupled && (E.pivot_row[j] < 0) == (E.pivot_row[j + 1] < 0);
  return decoupled;
}

/// Per vertex: whether its reference wedge is a pair of unknowns (not a cone, not isolated).
inline std::vector<char> vertices_with_scalars(const Halfedge_arrays& M, const Seamless_layout& L)
{
  std::vector<char> has(M.nv, 0);
  for(int v = 0; v < M.nv; ++v) has[v] = L.has_ref[v] && M.vertex_halfedge[v] >= 0;
  return has;
}

/// Numbers the unknowns, the vertices' scalars first, into `U.ref`, `U.scalar`, `U.half`,
/// `U.n` and `U.fixed` (`U.decoupled` is set); returns, per scalar interface unknown, its index
/// if it stays free, else -1. A vertex scalar eliminated by a feature gets no unknown; the root
/// of a feature class is an integer unknown.
inline std::vector<int> number_unknown_pairs(const Seamless_layout& L, const Eliminated_relations& E,
                                             const std::vector<char>& has_pair, Feature_alignment& A, Unknowns& U)
{
  const int nv = int(has_pair.size()), ns = 2 * L.vector_vars;
  int count = 0;
  for(int v = 0; v < nv; ++v)
    if(has_pair[v]) ++count;
  for(int j = 0; j < ns; j += 2) count += E.pivot_row[j] < 0 ? 1 : 0;
  U.half = U.decoupled ? count : 0;
  U.ref.assign(nv, -1);
  U.scalar.assign(2 * std::size_t(nv), -1);
  int k = 0;
  for(int v = 0; v < nv; ++v)
    if(has_pair[v]) U.ref[v] = k++;
  std::vector<int> free_index(ns, -1);
  if(U.decoupled) // both scalars of every interface pair are free, or both eliminated
  {
    for(int v = 0; v < nv; ++v)
      if(U.ref[v] >= 0)
        for(int c = 0; c < 2; ++c) U.scalar[2 * v + c] = U.index(U.ref[v], c);
    for(int j = 0; j < ns; j += 2)
      if(E.pivot_row[j] < 0)
      {
        free_index[j] = U.index(k, 0);
        free_index[j + 1] = U.index(k, 1);
        ++k;
      }
    U.n = 2 * count;
  }
  else // u and v mix: the scalars are numbered one by one (a pair may keep one scalar only)
  {
    int next = 0;
    for(int v = 0; v < nv; ++v)
      if(U.ref[v] >= 0)
        for(int c = 0; c < 2; ++c)
          if(!A.eliminated(2 * v + c))
          {
            U.scalar[2 * v + c] = next++;
            if(A.is_root(2 * v + c)) U.fixed.push_back(U.scalar[2 * v + c]);
          }
    for(int j = 0; j < ns; ++j)
      if(E.pivot_row[j] < 0) free_index[j] = next++;
    U.n = next;
  }
  for(int j = 0; j < ns; ++j)
    if(free_index[j] >= 0) U.fixed.push_back(free_index[j]);
  return free_index;
}

/// Per vertex: a halfedge whose corner is its reference wedge (rotation 0, no terms), or -1.
inline std::vector<int> reference_corners(const Halfedge_arrays& M, const Seamless_layout& L)
{
  std::vector<int> ref_corner(M.nv, -1);
  for(int g = 0; g < M.nh; ++g)
    if(!M.is_border(g))
    {
      const int v = M.target[g];
      const Wedge& w = L.wedges[std::size_t(L.wedge_of[g])];
      if(ref_corner[v] < 0 && w.rho == 0 && w.terms.empty()) ref_corner[v] = g;
    }
  return ref_corner;
}

/// Every scalar interface unknown as a form over the unknowns: itself if it is free, else the
/// combination of the free ones that the elimination gives.
inline std::vector<Form> interface_forms(const Eliminated_relations& E, const std::vector<int>& free_index)
{
  const int ns = int(free_index.size());
  std::vector<Form> forms(ns, Form());
  for(int j = 0; j < ns; ++j)
  {
    if(free_index[j] >= 0) forms[j].emplace_back(free_index[j], 1.0);
    else
      for(int k = 0; k < ns; ++k)
        if(free_index[k] >= 0 && E.expr(E.pivot_row[j], k) != 0)
          forms[j].emplace_back(free_index[k], E.expr(E.pivot_row[j], k));
  }
  return forms;
}

/// Per vertex scalar: itself if it is an unknown, or σ y_root + Φ (feature_alignment.h) with
/// the interface scalars of Φ replaced by their forms; empty for none (0).
inline std::vector<Form> vertex_scalar_forms(const Unknowns& U, Feature_alignment& A)
{
  std::vector<Form> forms(U.scalar.size());
  for(std::size_t x = 0; x < U.scalar.size(); ++x)
  {
    if(U.scalar[x] >= 0) { forms[x].emplace_back(U.scalar[x], 1.0); continue; }
    if(U.ref[x / 2] < 0 || !A.eliminated(int(x))) continue;
    const Feature_alignment::Label l = A.find(int(x));
    if(l.root != A.zero()) forms[x].emplace_back(U.scalar[std::size_t(l.root)], double(l.sign));
    for(const auto& t : l.offset) add_scaled(forms[x], U.interface_forms[std::size_t(t.first)], t.second);
  }
  return forms;
}

/// The u and v forms of every wedge, w = J^rho w_ref + Σ M_k z_k, over the unknowns of `U`.
inline std::vector<Form> wedge_forms(const Seamless_layout& L, const Unknowns& U)
{
  std::vector<Form> forms(2 * L.wedges.size(), Form());
  for(std::size_t i = 0; i < L.wedges.size(); ++i)
  {
    const Wedge& w = L.wedges[i];
    Form& fu = forms[2 * i];
    Form& fv = forms[2 * i + 1];
    if(U.ref[w.vertex] >= 0)
    {
      const Mat2 R = rotation(w.rho);
      for(int c = 0; c < 2; ++c)
      {
        const Form& y = U.scalar_forms[2 * std::size_t(w.vertex) + std::size_t(c)];
        add_scaled(fu, y, R(0, c));
        add_scaled(fv, y, R(1, c));
      }
    }
    for(const Term& t : w.terms)
      for(int c = 0; c < 2; ++c)
      {
        add_scaled(fu, U.interface_forms[2 * t.var + c], t.M(0, c));
        add_scaled(fv, U.interface_forms[2 * t.var + c], t.M(1, c));
      }
  }
  return forms;
}

/// Numbers the unknowns of the layout `L` with its relations eliminated (`E`) and the feature
/// classes `A`, and builds the linear forms of every wedge. `has_pair`: vertices_with_scalars().
inline Unknowns number_unknowns(const Halfedge_arrays& M, const Seamless_layout& L, const Eliminated_relations& E,
                                const std::vector<char>& has_pair, Feature_alignment& A)
{
  Unknowns U;
  U.ref_corner = reference_corners(M, L);
  U.decoupled = is_decoupled(L, E, A);
  const std::vector<int> free_index = number_unknown_pairs(L, E, has_pair, A, U);
  U.vertex_of_unknown.assign(std::size_t(U.n), -1);
  for(std::size_t x = 0; x < U.scalar.size(); ++x)
    if(U.scalar[x] >= 0 && !A.is_root(int(x))) U.vertex_of_unknown[std::size_t(U.scalar[x])] = int(x / 2);
  U.interface_forms = interface_forms(E, free_index);
  U.scalar_forms = vertex_scalar_forms(U, A);
  U.forms = wedge_forms(L, U);
  return U;
}

} // namespace internal
} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_INTERNAL_UNKNOWNS_H
