// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_INTERNAL_FACE_FIELD_SYSTEM_H
#define CGAL_QUAD_COVER_INTERNAL_FACE_FIELD_SYSTEM_H

// The face-based form of the smoothest field (smoothest_frame_field()): the components of the
// dual graph, which of them are solved on the faces (those with a constrained face), the face
// form's curvature term, and the one linear system of E_smooth (plus the alignment) on the free
// faces of those components, around the fixed ones.

#include <CGAL/Quad_cover/errors.h>
#include <CGAL/Quad_cover/internal/face_connection.h>
#include <CGAL/Quad_cover/internal/geometry.h>
#include <CGAL/Quad_cover/internal/mesh_checks.h>
#include <CGAL/Quad_cover/internal/setup.h>
#include <CGAL/Quad_cover/internal/hermitian_solver.h>

#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Quad_cover {
namespace internal {

inline std::size_t find_root(std::vector<std::size_t>& parent, std::size_t i)
{
  while(parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

/// The connected components of the dual graph, each named by its root face.
struct Dual_components
{
  std::vector<std::size_t> root; ///< per face, the root face of its component
  std::vector<char> on_faces;    ///< per root face, whether its component is solved on the faces
  std::vector<double> coupling;  ///< per root face, the curvature coupling s of its component

  bool any_on_faces() const { return std::any_of(on_faces.begin(), on_faces.end(), [](char c) { return c != 0; }); }
};

/// Per root face of `root`, the automatic curvature coupling: 1 on closed components of genus 1
/// (Euler characteristic 0), 0 elsewhere.
template <class TM, class FIM>
std::vector<double> genus_one_couplings(const TM& tm, const FIM& fim, const std::vector<std::size_t>& root)
{
  const std::size_t nf = root.size();
  std::vector<long> chi(nf, 0);
  std::vector<char> closed(nf, 1);
  for(auto f : faces(tm)) ++chi[root[get(fim, f)]];
  for(auto e : edges(tm))
  {
    const auto h = halfedge(e, tm);
    const auto f = is_border(h, tm) ? face(opposite(h, tm), tm) : face(h, tm);
    --chi[root[get(fim, f)]];
    if(is_border_edge(h, tm)) closed[root[get(fim, f)]] = 0;
  }
  for(auto v : vertices(tm))
  {
    if(is_isolated(v, tm)) continue;
    auto h = halfedge(v, tm);
    if(is_border(h, tm)) h = opposite(next(h, tm), tm);
    ++chi[root[get(fim, face(h, tm))]];
  }
  std::vector<double> coupling(nf, 0.0);
  for(std::size_t i = 0; i < nf; ++i) coupling[i] = (root[i] == i && closed[i] && chi[i] == 0) ? 1.0 : 0.0;
  return coupling;
}

/// The components of the dual graph of the `E`. A component with a `constrained` face is solved
/// on the faces (one linear solve); the others on the vertices (vertex_connection.h). Each gets
/// the curvature coupling `coupling`, or with `automatic_coupling` that of
/// `genus_one_couplings()`.
template <class TM, class FIM>
Dual_components dual_components(const TM& tm, const FIM& fim, const std::vector<Dual_edge>& E,
                                const std::vector<char>& constrained, bool automatic_coupling, double coupling)
{
  const std::size_t nf = constrained.size();
  std::vector<std::size_t> parent(nf);
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  for(const auto& e : E) parent[find_root(parent, e.i)] = find_root(parent, e.j);
  Dual_components K;
  K.root.resize(nf);
  for(std::size_t i = 0; i < nf; ++i) K.root[i] = find_root(parent, i);
  K.on_faces.assign(nf, 0);
  for(std::size_t i = 0; i < nf; ++i)
    if(constrained[i]) K.on_faces[K.root[i]] = 1;
  K.coupling = automatic_coupling ? genus_one_couplings(tm, fim, K.root) : std::vector<double>(nf, coupling);
  return K;
}

/// The face form's curvature term `s D_f` (see parameters::curvature_coupling()) and the shift
/// `c` that keeps `K = S − s D + c M` positive definite (S is positive semi-definite):
/// `c A_f > s D_f`.
struct Face_curvature
{
  std::vector<double> term; ///< per face, `s D_f` (0 on the faces solved on the vertices)
  double shift = 0;         ///< `c`
};

/// `Face_curvature` of the components of `K` solved on the faces: each face's share of its
/// corners' angle defects (by area), times `N` and its component's coupling.
template <class TM, class VPM, class VIM, class FIM>
Face_curvature face_curvature_term(const TM& tm, const VPM& vpm, const VIM& vim, const FIM& fim,
                                   const std::vector<Face_basis>& basis, int N, const Dual_components& K)
{
  Face_curvature C;
  C.term.assign(num_faces(tm), 0.0);
  std::vector<double> defect(num_vertices(tm), 2 * CGAL_PI), star(num_vertices(tm), 0.0);
  for(auto f : faces(tm))
    for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
    {
      defect[get(vim, target(h, tm))] -= corner_angle(h, tm, vpm);
      star[get(vim, target(h, tm))] += basis[get(fim, f)].area;
    }
  for(auto h : halfedges(tm))
    if(is_border(h, tm)) defect[get(vim, target(h, tm))] = 0; // boundary vertices carry no Gaussian curvature
  for(auto f : faces(tm))
  {
    const std::size_t i = get(fim, f);
    if(!K.on_faces[K.root[i]]) continue; // the others are solved on the vertices
    for(auto v : CGAL::vertices_around_face(halfedge(f, tm), tm))
      C.term[i] += K.coupling[K.root[i]] * N * defect[get(vim, v)] * basis[i].area / star[get(vim, v)];
    C.shift = (std::max)(C.shift, C.term[i] / basis[i].area);
  }
  return C;
}

/// The linear system of the components solved on the faces. Unknowns: z of every free face;
/// K = S_ff + diag(α) − s D + (c + σ) M with the curvature term, Hermitian (the entry of an edge
/// is −w e^{iNκ}), kept by its lower triangle: a complex factorization has the fill of the face
/// graph's, where (Re z, Im z) pairs would have 4 times it (see hermitian_solver.h).
struct Face_system
{
  std::vector<int> unknown;                ///< per face, its unknown, or -1 if it is not one
  int n = 0;                               ///< unknowns
  std::vector<Eigen::Triplet<Complex>> T;  ///< the entries of K's lower triangle
  Eigen::VectorXcd drive;                  ///< the right-hand side

  void add_diagonal(std::size_t i, double d) { T.emplace_back(unknown[i], unknown[i], d); }
};

/// The unknowns of `Face_system`: the faces of the components of `K` solved on the faces that
/// are not `fixed`.
inline Face_system face_unknowns(const std::vector<char>& fixed, const Dual_components& K, std::size_t num_dual_edges)
{
  const std::size_t nf = fixed.size();
  Face_system F;
  F.unknown.assign(nf, -1);
  for(std::size_t i = 0; i < nf; ++i)
    if(!fixed[i] && K.on_faces[K.root[i]]) F.unknown[i] = F.n++;
  F.T.reserve(3 * num_dual_edges + nf);
  F.drive = Eigen::VectorXcd::Zero(F.n);
  return F;
}

/// Adds the terms `w |z_j − e^{iNκ} z_i|²` of the dual edges of the components of `K` solved on
/// the faces; the fixed faces' `z` go to the right-hand side.
inline void add_edge_terms(Face_system& F, const std::vector<Dual_edge>& E, int N, const Dual_components& K,
                           const std::vector<Complex>& z)
{
  for(const auto& e : E)
  {
    if(!K.on_faces[K.root[e.i]]) continue;
    const Complex r = std::polar(1.0, N * e.kappa);
    const int a = F.unknown[e.i], b = F.unknown[e.j];
    // w |z_j − r z_i|² = w (|z_i|² + |z_j|² − 2 Re(conj(z_j) r z_i)): K_ji = −w r, K_ij = −w conj(r)
    if(a >= 0) F.add_diagonal(e.i, e.w);
    if(b >= 0) F.add_diagonal(e.j, e.w);
    if(a >= 0 && b >= 0)
    {
      if(b > a) F.T.emplace_back(b, a, -e.w * r);
      else F.T.emplace_back(a, b, -e.w * std::conj(r));
    }
    else if(a >= 0) // z_j fixed: −2 w Re(conj(z_j) r z_i) moves to the right-hand side as w conj(r) z_j
      F.drive[a] += e.w * std::conj(r) * z[e.j];
    else if(b >= 0)
      F.drive[b] += e.w * r * z[e.i];
  }
}

/// Adds each unknown face's alignment `α_f |z_f − q_f|²` (`alpha`, `aim`) and its curvature term
/// with the shift, `((c + σ) A_f − s D_f) |z_f|²`, σ a regularization relative to the total area.
inline void add_face_terms(Face_system& F, const std::vector<double>& alpha, const std::vector<Complex>& aim,
                           const Face_curvature& curvature, const std::vector<Face_basis>& basis, double total_area)
{
  const double sigma = 1e-6 / total_area; // far below the first non-zero eigenvalue (~ 1/A)
  for(std::size_t i = 0; i < F.unknown.size(); ++i)
  {
    if(F.unknown[i] < 0) continue;
    if(alpha[i] > 0)
    {
      F.add_diagonal(i, alpha[i]);
      F.drive[F.unknown[i]] += alpha[i] * aim[i];
    }
    if(curvature.shift > 0 || curvature.term[i] != 0)
      F.add_diagonal(i, (curvature.shift + sigma) * basis[i].area - curvature.term[i]);
  }
}

/// Solves `F` (if it has unknowns) into `z`, with the stages `face_system`,
/// `face_factorization` and `face_solve` in `timings`.
inline void solve_face_system(const Face_system& F, bool cholmod, std::vector<Complex>& z, Stage_clock& clock,
                              std::vector<std::pair<std::string, double>>& timings)
{
  if(F.n == 0) return;
  Complex_matrix K(F.n, F.n);
  K.setFromTriplets(F.T.begin(), F.T.end());
  timings.emplace_back("face_system", clock.lap());
  Hermitian_solver solver(cholmod);
  if(!solver.factorize(K))
    throw Numerical_failure("the sparse factorization of the smoothest-field system failed");
  timings.emplace_back("face_factorization", clock.lap());
  const Eigen::VectorXcd x = solver.solve(F.drive);
  for(std::size_t i = 0; i < z.size(); ++i)
    if(F.unknown[i] >= 0)
    {
      z[i] = x[F.unknown[i]];
      if(!std::isfinite(z[i].real()) || !std::isfinite(z[i].imag()))
        throw Numerical_failure("the smoothest-field solve is not finite");
    }
  timings.emplace_back("face_solve", clock.lap());
}

} // namespace internal
} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_INTERNAL_FACE_FIELD_SYSTEM_H
