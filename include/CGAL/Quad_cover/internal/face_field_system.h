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
#include <CGAL/Quad_cover/internal/sparse_solver.h>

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

/// The linear system of the components solved on the faces. Unknowns: (Re z, Im z) of every free
/// face, interleaved; K = S_ff + diag(α), − s D + (c + σ) M with the curvature term; S is real
/// symmetric in this form (the block of an edge is −w R(Nκ)).
struct Face_system
{
  std::vector<int> unknown;               ///< per face, the row of Re z_f, or -1 if not an unknown
  int n = 0;                              ///< rows
  std::vector<Eigen::Triplet<double>> T;  ///< the entries of K
  Eigen::VectorXd drive;                  ///< the right-hand side

  void add_diagonal(std::size_t i, double d)
  {
    T.emplace_back(unknown[i], unknown[i], d);
    T.emplace_back(unknown[i] + 1, unknown[i] + 1, d);
  }
};

/// The unknowns of `Face_system`: the faces of the components of `K` solved on the faces that
/// are not `fixed`.
inline Face_system face_unknowns(const std::vector<char>& fixed, const Dual_components& K, std::size_t num_dual_edges)
{
  const std::size_t nf = fixed.size();
  Face_system F;
  F.unknown.assign(nf, -1);
  for(std::size_t i = 0; i < nf; ++i)
    if(!fixed[i] && K.on_faces[K.root[i]]) { F.unknown[i] = F.n; F.n += 2; }
  F.T.reserve(8 * num_dual_edges + 2 * nf);
  F.drive = Eigen::VectorXd::Zero(F.n);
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
    const double c = std::cos(N * e.kappa), s = std::sin(N * e.kappa);
    const int a = F.unknown[e.i], b = F.unknown[e.j];
    // w |z_j − R z_i|² = w (|z_i|² + |z_j|² − 2 z_jᵀ R z_i), R = [c −s; s c]
    if(a >= 0) F.add_diagonal(e.i, e.w);
    if(b >= 0) F.add_diagonal(e.j, e.w);
    if(a >= 0 && b >= 0)
    {
      const double R[2][2] = {{c, -s}, {s, c}};
      for(int r = 0; r < 2; ++r)
        for(int q = 0; q < 2; ++q)
        {
          F.T.emplace_back(b + r, a + q, -e.w * R[r][q]);
          F.T.emplace_back(a + q, b + r, -e.w * R[r][q]);
        }
    }
    else if(a >= 0) // z_j fixed: −2 w z_jᵀ R z_i moves to the right-hand side as w Rᵀ z_j
    {
      const Complex t = std::conj(std::polar(1.0, N * e.kappa)) * z[e.j];
      F.drive[a] += e.w * t.real();
      F.drive[a + 1] += e.w * t.imag();
    }
    else if(b >= 0)
    {
      const Complex t = std::polar(1.0, N * e.kappa) * z[e.i];
      F.drive[b] += e.w * t.real();
      F.drive[b + 1] += e.w * t.imag();
    }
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
      F.drive[F.unknown[i]] += alpha[i] * aim[i].real();
      F.drive[F.unknown[i] + 1] += alpha[i] * aim[i].imag();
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
  Sparse_matrix K(F.n, F.n);
  K.setFromTriplets(F.T.begin(), F.T.end());
  timings.emplace_back("face_system", clock.lap());
  Spd_solver solver(cholmod);
  if(!solver.factorize(K, 0, false, {}, 2)) // (Re z, Im z) pairs
    throw Numerical_failure("the sparse factorization of the smoothest-field system failed");
  timings.emplace_back("face_factorization", clock.lap());
  const Eigen::VectorXd x = solver.solve(F.drive);
  for(std::size_t i = 0; i < z.size(); ++i)
    if(F.unknown[i] >= 0)
    {
      z[i] = Complex(x[F.unknown[i]], x[F.unknown[i] + 1]);
      if(!std::isfinite(z[i].real()) || !std::isfinite(z[i].imag()))
        throw Numerical_failure("the smoothest-field solve is not finite");
    }
  timings.emplace_back("face_solve", clock.lap());
}

} // namespace internal
} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_INTERNAL_FACE_FIELD_SYSTEM_H
