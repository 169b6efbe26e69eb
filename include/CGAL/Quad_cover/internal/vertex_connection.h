// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_INTERNAL_VERTEX_CONNECTION_H
#define CGAL_QUAD_COVER_INTERNAL_VERTEX_CONNECTION_H

// The vertex-based smoothest field (Knöppel, Crane, Pinkall, Schröder 2013, §6): one complex
// unknown u_v per vertex, in the vertex's tangent space, and the smallest eigenvector of the
// connection Laplacian relative to the vertex areas. Half the unknowns of the face-based system,
// and complex Hermitian: one factorization of the Laplacian's sparsity.
//
// Tangent space of a vertex: the angle of each outgoing edge, measured counter-clockwise from a
// reference edge and scaled so that the angles around an interior vertex sum to 2π (π at a border
// vertex, from the border edge), so that transport around a vertex is exact and the holonomy is
// the angle defect.

#include <CGAL/Quad_cover/frame_field.h>
#include <CGAL/Quad_cover/internal/face_connection.h>
#include <CGAL/Quad_cover/internal/geometry.h>
#include <CGAL/Quad_cover/internal/hermitian_solver.h>
#include <CGAL/Quad_cover/internal/mesh_checks.h>
#include <CGAL/Quad_cover/internal/parallel_for.h>

#include <Eigen/Eigenvalues>

#include <algorithm>

#include <cmath>
#include <complex>
#include <limits>
#include <vector>

namespace CGAL {
namespace Quad_cover {
namespace internal {

/// The scaled angle of every halfedge `h` in the tangent space of `source(h)` (indexed by `him`);
/// halfedges on the border get the angle of their edge seen from their source as well. `total`
/// receives, per vertex index, the sum of the corner angles at the vertex. In parallel over the
/// vertices (each writes only its own outgoing halfedges).
template <class TM, class VPM, class VIM, class HIM>
std::vector<double> vertex_tangent_angles(const TM& tm, const VPM& vpm, const VIM& vim, const HIM& him,
                                          std::vector<double>& total)
{
  using vertex_descriptor = typename boost::graph_traits<TM>::vertex_descriptor;
  using halfedge_descriptor = typename boost::graph_traits<TM>::halfedge_descriptor;
  std::vector<double> angle(num_halfedges(tm), 0.0);
  total.assign(num_vertices(tm), 0.0);
  const std::vector<vertex_descriptor> all(vertices(tm).begin(), vertices(tm).end());
  parallel_for(all.size(), 4096, [&](std::size_t first, std::size_t last, std::size_t) {
    std::vector<halfedge_descriptor> fan;
    std::vector<double> sum;
    for(std::size_t iv = first; iv < last; ++iv)
    {
      const vertex_descriptor v = all[iv];
      if(is_isolated(v, tm)) continue;
      // start at the outgoing edge whose clockwise neighbour is the border (any one if interior)
      halfedge_descriptor start = opposite(halfedge(v, tm), tm);
      bool border = false;
      for(auto h : CGAL::halfedges_around_source(v, tm))
        if(is_border(opposite(h, tm), tm) && !is_border(h, tm)) { start = h; border = true; break; }
      fan.clear();
      sum.assign(1, 0.0);
      halfedge_descriptor h = start;
      do
      {
        fan.push_back(h);
        if(is_border(h, tm)) break;                       // the last edge of a border vertex
        sum.push_back(sum.back() + corner_angle(prev(h, tm), tm, vpm)); // the corner of face(h) at v
        h = opposite(prev(h, tm), tm);                     // next outgoing edge, counter-clockwise
      } while(h != start);
      const double angles = border ? sum[fan.size() - 1] : sum.back();
      total[get(vim, v)] = angles;
      const double scale = (border ? CGAL_PI : 2 * CGAL_PI) / angles;
      for(std::size_t k = 0; k < fan.size(); ++k) angle[get(him, fan[k])] = scale * sum[k];
    }
  });
  return angle;
}

/// Half the cotangent of the corner opposite each non-border halfedge `g` in `face(g)` (at
/// `target(next(g))`), indexed by `him`; 0 on border halfedges. In parallel over the faces.
template <class TM, class VPM, class HIM>
std::vector<double> half_cotangents(const TM& tm, const VPM& vpm, const HIM& him)
{
  using face_descriptor = typename boost::graph_traits<TM>::face_descriptor;
  std::vector<double> w(num_halfedges(tm), 0.0);
  const std::vector<face_descriptor> all(faces(tm).begin(), faces(tm).end());
  parallel_for(all.size(), 4096, [&](std::size_t first, std::size_t last, std::size_t) {
    for(std::size_t i = first; i < last; ++i)
      for(auto g : CGAL::halfedges_around_face(halfedge(all[i], tm), tm))
      {
        const Vec3 c = to_vec3(get(vpm, target(next(g, tm), tm)));
        const Vec3 u = to_vec3(get(vpm, source(g, tm))) - c, t = to_vec3(get(vpm, target(g, tm))) - c;
        w[get(him, g)] = 0.5 * u.dot(t) / u.cross(t).norm();
      }
  });
  return w;
}

/// The smallest eigenvector of `A` relative to `diag(mass)` on each component (rows
/// `[range[c], range[c + 1])`) that is not `driven`, written into `x`; `solver` holds the factor
/// of `A`. Tiny components are solved densely; the others by shift-invert subspace iteration on
/// 2 vectors with Rayleigh-Ritz (`Y = A⁻¹ M X` gives `Yᴴ A Y = Yᴴ M X`, no product by `A`), until
/// the smallest Ritz value changes by less than 1e-8 relative, at most 50 steps. The start, and
/// so the eigenvector's phase (a rotation of the whole field), comes from the positions relative
/// to the bounding box, `(p − centre) / diagonal`: the same for the mesh scaled or moved (up to
/// rounding), and for any vertex order.
template <class TM, class VPM, class VIM>
void smallest_eigenvectors(const TM& tm, const VPM& vpm, const VIM& vim, const std::vector<int>& unknown,
                           const std::vector<int>& range, const std::vector<char>& driven, const Complex_matrix& A,
                           Hermitian_solver& solver, const std::vector<double>& mass, Eigen::VectorXcd& x)
{
  using Cx = std::complex<double>;
  constexpr int k = 2;
  const Eigen::Index n = Eigen::Index(mass.size());
  const Eigen::VectorXd M = Eigen::Map<const Eigen::VectorXd>(mass.data(), n);
  std::vector<std::size_t> large;
  for(std::size_t c = 0; c + 1 < range.size(); ++c)
  {
    const int r = range[c + 1] - range[c];
    if(driven[c] || r == 0) continue;
    if(r > 2 * k) { large.push_back(c); continue; }
    Eigen::MatrixXcd Kc(r, r);
    for(int a = 0; a < r; ++a)
      for(int b = 0; b <= a; ++b)
        Kc(b, a) = std::conj(Kc(a, b) = A.coeff(range[c] + a, range[c] + b)); // A holds the lower triangle
    const Eigen::MatrixXcd Mc = M.segment(range[c], r).cast<Cx>().asDiagonal();
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXcd> es(Kc, Mc);
    x.segment(range[c], r) = es.eigenvectors().col(0);
  }
  if(large.empty()) return;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for(auto v : vertices(tm))
    if(unknown[get(vim, v)] >= 0)
    {
      lo = lo.cwiseMin(to_vec3(get(vpm, v)));
      hi = hi.cwiseMax(to_vec3(get(vpm, v)));
    }
  const Vec3 centre = 0.5 * (lo + hi);
  const double diagonal = (hi - lo).norm();
  Eigen::MatrixXcd X = Eigen::MatrixXcd::Zero(n, k); // 0 on the driven and tiny components: it stays 0
  std::vector<char> iterated(range.size(), 0);
  for(std::size_t c : large) iterated[c] = 1;
  std::vector<std::size_t> component_of(std::size_t(n), 0);
  for(std::size_t c = 0; c + 1 < range.size(); ++c)
    for(int row = range[c]; row < range[c + 1]; ++row) component_of[std::size_t(row)] = c;
  for(auto v : vertices(tm))
  {
    const int row = unknown[get(vim, v)];
    if(row < 0 || !iterated[component_of[std::size_t(row)]]) continue;
    const Vec3 p = (to_vec3(get(vpm, v)) - centre) / diagonal;
    for(int j = 0; j < k; ++j)
      X(row, j) = std::polar(1.0, (7.0 + j) * p.x() + (11.0 - j) * p.y() + (13.0 + 2 * j) * p.z());
  }
  std::vector<double> ritz(range.size(), 0.0);
  for(int it = 0; it < 50; ++it)
  {
    const Eigen::MatrixXcd MX = M.asDiagonal() * X;
    const Eigen::MatrixXcd Y = solver.solve(MX);
    if(!Y.allFinite()) throw Numerical_failure("the smoothest-field eigenvector iteration diverged");
    bool converged = true;
    for(std::size_t c : large)
    {
      const int b = range[c], r = range[c + 1] - range[c];
      const auto Yc = Y.middleRows(b, r);
      Eigen::MatrixXcd H = Yc.adjoint() * MX.middleRows(b, r);
      Eigen::MatrixXcd G = Yc.adjoint() * (M.segment(b, r).asDiagonal() * Yc);
      H = 0.5 * (H + H.adjoint()).eval();
      G = 0.5 * (G + G.adjoint()).eval();
      Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXcd> es(H, G);
      if(es.info() != Eigen::Success) throw Numerical_failure("the smoothest-field Rayleigh-Ritz step failed");
      X.middleRows(b, r) = Yc * es.eigenvectors();
      const double lambda = es.eigenvalues()[0];
      if(!(std::abs(lambda - ritz[c]) <= 1e-8 * std::abs(lambda))) converged = false;
      ritz[c] = lambda;
    }
    if(converged) break;
  }
  for(std::size_t c : large) x.segment(range[c], range[c + 1] - range[c]) = X.col(0).segment(range[c], range[c + 1] - range[c]);
}

/// What the vertex-based smoothest field solves, per face index.
struct Vertex_field_problem
{
  std::vector<char> selected;              ///< faces solved on the vertices
  std::vector<std::size_t> component;      ///< per face, the root face of its connected component
  std::vector<double> coupling;            ///< per root face, the curvature coupling s of its component
  bool boundary = false;                   ///< fix the border vertices along the border
  std::vector<double> alpha;               ///< per face, its soft alignment weight (0: none)
  std::vector<Complex> aim;                ///< per face, the unit N-th power it is pulled towards
  std::vector<char> keep;                  ///< faces whose z is already set (aligned with the border)
};

/// The mesh with its vertex tangent spaces (`vertex_tangent_angles()`) and cotangent weights
/// (`half_cotangents()`), and the transports between them.
template <class TM, class VPM, class VIM, class FIM, class HIM>
struct Vertex_connection
{
  using halfedge_descriptor = typename boost::graph_traits<TM>::halfedge_descriptor;
  const TM& tm;
  const VPM& vpm;
  const VIM& vim;
  const FIM& fim;
  const HIM& him;
  const std::vector<Face_basis>& basis;
  int N;
  std::vector<double> angle_sum; ///< per vertex index, the sum of its corner angles
  std::vector<double> theta;     ///< per halfedge index, its scaled angle at its source
  std::vector<double> half_cot;  ///< per halfedge index, `half_cotangents()`

  Vertex_connection(const TM& tm, const VPM& vpm, const VIM& vim, const FIM& fim, const HIM& him,
                    const std::vector<Face_basis>& basis, int N)
    : tm(tm), vpm(vpm), vim(vim), fim(fim), him(him), basis(basis), N(N)
  {
    theta = vertex_tangent_angles(tm, vpm, vim, him, angle_sum);
    half_cot = half_cotangents(tm, vpm, him);
  }

  /// The transport of u at source(h) into the basis of the face of index `f`.
  Complex to_face(halfedge_descriptor h, std::size_t f) const
  {
    const Vec3 d = to_vec3(get(vpm, target(h, tm))) - to_vec3(get(vpm, source(h, tm)));
    return std::polar(1.0, N * (basis[f].angle_of(d) - theta[get(him, h)]));
  }
};

/// The numbering of the vertices of the selected faces: fixed (on the border, with
/// `P.boundary`) or free, the free ones numbered component by component (each a range of
/// rows), in face order within.
struct Vertex_numbering
{
  std::vector<int> unknown;      ///< per vertex index, its row, or -1
  std::vector<char> fixed;       ///< per vertex index, fixed along the border (`u_v = 1`)
  std::vector<std::size_t> rank; ///< per root face, the rank of its component
  std::vector<int> range;        ///< rows of the c-th component: [range[c], range[c + 1])

  int rows() const { return range.back(); }
};

/// The `Vertex_numbering` of the vertices of the faces `P.selected`.
template <class Connection>
Vertex_numbering number_vertices(const Connection& C, const Vertex_field_problem& P)
{
  const auto& tm = C.tm;
  Vertex_numbering V;
  V.unknown.assign(num_vertices(tm), -1);
  V.fixed.assign(num_vertices(tm), 0);
  V.rank.assign(num_faces(tm), std::size_t(-1));
  std::vector<std::size_t> seen; // free vertices, in order of first appearance
  std::vector<std::size_t> count;
  for(auto f : faces(tm))
  {
    const std::size_t i = get(C.fim, f);
    if(!P.selected[i]) continue;
    const std::size_t c = P.component[i];
    if(V.rank[c] == std::size_t(-1)) { V.rank[c] = count.size(); count.push_back(0); }
    for(auto v : CGAL::vertices_around_face(halfedge(f, tm), tm))
    {
      const std::size_t iv = get(C.vim, v);
      if(V.unknown[iv] >= 0 || V.fixed[iv]) continue;
      if(P.boundary && is_border(v, tm)) { V.fixed[iv] = 1; continue; }
      V.unknown[iv] = int(V.rank[c]); // its component's rank, for now
      ++count[V.rank[c]];
      seen.push_back(iv);
    }
  }
  V.range.assign(count.size() + 1, 0);
  for(std::size_t c = 0; c < count.size(); ++c) V.range[c + 1] = V.range[c] + int(count[c]);
  std::vector<int> next(V.range.begin(), V.range.end() - 1);
  for(std::size_t v : seen) V.unknown[v] = next[std::size_t(V.unknown[v])]++;
  return V;
}

/// The energy `E(u)` of `smoothest_vertex_field()` on the free vertices, per row.
struct Vertex_system
{
  std::vector<double> mass;              ///< the vertex area A_v (a third of each face's)
  std::vector<double> defect;            ///< the angle defect K_v (0 on the border)
  std::vector<double> coupling;          ///< s_v
  std::vector<double> alpha;             ///< α_v
  Eigen::VectorXcd b;                    ///< the right-hand side: alignment and fixed neighbours
  std::vector<char> driven;              ///< per component rank, whether it has a right-hand side
  std::vector<Eigen::Triplet<Complex>> T; ///< the lower triangle, off the diagonal
  std::vector<double> diagonal;          ///< the diagonal of the connection Laplacian and the alignment
  std::vector<double> curvature;         ///< s_v N K_v
  double shift = 0;                      ///< c, such that c A_v > s_v N K_v
};

/// Each selected face's share of the vertex terms of its corners: area, coupling, border, and
/// alignment `α_v |u_v − q_v|²` (`q_v` the unit mean of the faces' aims in v's tangent space).
template <class Connection>
Vertex_system gather_vertex_terms(const Connection& C, const Vertex_field_problem& P, const Vertex_numbering& V)
{
  const auto& tm = C.tm;
  const std::size_t n = std::size_t(V.rows());
  Vertex_system S;
  S.mass.assign(n, 0.0);
  S.defect.assign(n, 2 * CGAL_PI);
  S.coupling.assign(n, 0.0);
  S.alpha.assign(n, 0.0);
  S.b = Eigen::VectorXcd::Zero(Eigen::Index(n));
  S.driven.assign(V.range.size() - 1, 0);
  for(auto f : faces(tm))
  {
    const std::size_t i = get(C.fim, f);
    if(!P.selected[i]) continue;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
    {
      const auto v = source(h, tm);
      if(V.fixed[get(C.vim, v)]) { S.driven[V.rank[P.component[i]]] = 1; continue; }
      const std::size_t row = std::size_t(V.unknown[get(C.vim, v)]);
      S.mass[row] += C.basis[i].area / 3;
      S.coupling[row] = P.coupling[P.component[i]];
      if(is_border(v, tm)) S.defect[row] = 0; // border vertices carry no Gaussian curvature
      if(!P.alpha.empty() && P.alpha[i] > 0)
      {
        S.alpha[row] += P.alpha[i] / 3;
        S.b[Eigen::Index(row)] += P.alpha[i] / 3 * std::conj(C.to_face(h, i)) * P.aim[i]; // q_f in v's tangent space
        S.driven[V.rank[P.component[i]]] = 1;
      }
    }
  }
  for(Eigen::Index k = 0; k < Eigen::Index(n); ++k)
    if(S.alpha[std::size_t(k)] > 0 && std::abs(S.b[k]) > 0) S.b[k] = S.alpha[std::size_t(k)] * S.b[k] / std::abs(S.b[k]); // α_v q_v, |q_v| = 1
  return S;
}

/// Adds the connection Laplacian `Σ_ij w_ij |u_j − r_ij u_i|²` of the edges of the selected
/// faces to `S` (lower triangle, Hermitian); a fixed neighbour moves to the right-hand side.
template <class Connection>
void add_connection_laplacian(const Connection& C, const Vertex_field_problem& P, const Vertex_numbering& V,
                              Vertex_system& S)
{
  const auto& tm = C.tm;
  const auto& him = C.him;
  S.T.reserve(num_edges(tm) + std::size_t(V.rows()));
  S.diagonal = S.alpha;
  for(auto f : faces(tm))
  {
    if(!P.selected[get(C.fim, f)]) continue;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
    {
      const auto o = opposite(h, tm);
      if(!(is_border(o, tm) || get(him, h) < get(him, o))) continue; // each edge once
      double w = C.half_cot[get(him, h)] + C.half_cot[get(him, o)]; // (cot α + cot β) / 2
      if(!(w >= 1e-4)) w = 1e-4;
      const std::size_t si = get(C.vim, source(h, tm)), sj = get(C.vim, target(h, tm));
      const Complex r = std::polar(1.0, C.N * (C.theta[get(him, o)] + CGAL_PI - C.theta[get(him, h)])); // u_i → u_j
      if(V.fixed[si] && V.fixed[sj]) continue;
      const int i = V.unknown[si], j = V.unknown[sj];
      if(V.fixed[si]) { S.diagonal[std::size_t(j)] += w; S.b[j] += w * r; continue; }           // u_i = 1
      if(V.fixed[sj]) { S.diagonal[std::size_t(i)] += w; S.b[i] += w * std::conj(r); continue; } // u_j = 1
      S.diagonal[std::size_t(i)] += w;
      S.diagonal[std::size_t(j)] += w;
      if(j > i) S.T.emplace_back(j, i, -w * r);
      else S.T.emplace_back(i, j, -w * std::conj(r));
    }
  }
}

/// The curvature term `s_v N K_v` of each free vertex, and the shift c M that keeps `E`
/// positive definite: c A_v > s N K_v.
template <class Connection>
void add_curvature_term(const Connection& C, const Vertex_numbering& V, Vertex_system& S)
{
  const auto& tm = C.tm;
  for(auto v : vertices(tm))
    if(V.unknown[get(C.vim, v)] >= 0 && !is_border(v, tm)) S.defect[std::size_t(V.unknown[get(C.vim, v)])] -= C.angle_sum[get(C.vim, v)];
  S.curvature.assign(S.mass.size(), 0.0);
  for(std::size_t k = 0; k < S.mass.size(); ++k)
  {
    S.curvature[k] = S.coupling[k] * C.N * S.defect[k];
    S.shift = (std::max)(S.shift, S.curvature[k] / S.mass[k]);
  }
}

/// `E` as a Hermitian matrix (lower triangle) with the curvature term, regularized by σ M;
/// `S.T` is consumed.
inline Complex_matrix vertex_system_matrix(Vertex_system& S)
{
  const int n = int(S.mass.size());
  double total_area = 0;
  for(double a : S.mass) total_area += a;
  const double sigma = 1e-6 / total_area; // far below the first non-zero eigenvalue (~ 1/A)
  for(int k = 0; k < n; ++k)
    S.T.emplace_back(k, k, S.diagonal[std::size_t(k)] - S.curvature[std::size_t(k)] + sigma * S.mass[std::size_t(k)]);
  Complex_matrix A(n, n);
  A.setFromTriplets(S.T.begin(), S.T.end());
  A.makeCompressed();
  S.T = {};
  return A;
}

/// Factorizes `A + c M` into `solver`. The curvature term can make E indefinite, and a shift
/// slows the iteration down like (λ1 + c) / (λ2 + c): the smallest shift c of 0, shift/100 and
/// shift that factorizes, added to `A`.
inline void factorize_shifted(Complex_matrix& A, const std::vector<double>& mass, double shift, Hermitian_solver& solver)
{
  const int n = int(mass.size());
  double applied = 0;
  for(const double c : {0.0, shift / 100, shift})
  {
    if(c < applied || (c == applied && c > 0)) continue;
    for(int k = 0; k < n; ++k) A.coeffRef(k, k) += (c - applied) * mass[std::size_t(k)];
    applied = c;
    if(solver.factorize(A)) break;
    if(c == shift) throw Numerical_failure("the sparse factorization of the smoothest-field system failed");
  }
}

/// Per selected face not in `P.keep`, `z_f` = the mean of its corners' values `x` (1 at the fixed
/// ones) in the face basis. Returns, per face, whether its component took the eigenvector.
template <class Connection>
std::vector<char> vertex_values_to_faces(const Connection& C, const Vertex_field_problem& P, const Vertex_numbering& V,
                                         const std::vector<char>& driven, const Eigen::VectorXcd& x,
                                         std::vector<Complex>& z)
{
  const auto& tm = C.tm;
  std::vector<char> eigen_faces(num_faces(tm), 0);
  for(auto f : faces(tm))
  {
    const std::size_t i = get(C.fim, f);
    if(!P.selected[i]) continue;
    eigen_faces[i] = !driven[V.rank[P.component[i]]];
    if(!P.keep.empty() && P.keep[i]) continue;
    Complex s = 0;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
    {
      const std::size_t iv = get(C.vim, source(h, tm));
      s += C.to_face(h, i) * (V.fixed[iv] ? Complex(1) : x[V.unknown[iv]]);
    }
    if(!std::isfinite(s.real()) || !std::isfinite(s.imag()))
      throw Numerical_failure("the smoothest-field solve is not finite");
    z[i] = s;
  }
  return eigen_faces;
}

/// The field on the vertices of the faces `P.selected`, per connected component, minimizing
/// `E(u) = Σ_ij w_ij |u_j − r_ij u_i|² − Σ_v s_v N K_v |u_v|² + Σ_v α_v |u_v − q_v|²`
/// (`w_ij` the cotangent weights, at least 1e-4 so that E is positive semi-definite on any mesh;
/// `r_ij = e^{iN(θ_ji + π − θ_ij)}` the transport; `K_v` the angle defect, `s_v` the curvature
/// coupling; `α_v`, `q_v` the faces' alignment gathered at their corners):
/// - on a component with alignment or fixed border vertices (`u_v = 1`: along the border in the
///   scaled tangent space), the solution of the linear system;
/// - on the others, the smallest eigenvector relative to the vertex areas, by shift-invert
///   subspace iteration on 2 vectors with Rayleigh-Ritz, until the smallest Ritz value changes
///   by less than 1e-8 relative (at most 50 steps).
/// One factorization for all. Then per selected face not in `P.keep`, `z_f` = the mean of its
/// corners' `u_v` transported into the face basis. Returns, per face, whether its component took
/// the eigenvector.
template <class TM, class VPM, class VIM, class FIM, class HIM>
std::vector<char> smoothest_vertex_field(const TM& tm, const VPM& vpm, const VIM& vim, const FIM& fim, const HIM& him,
                                         const std::vector<Face_basis>& basis, int N, const Vertex_field_problem& P,
                                         bool cholmod, std::vector<Complex>& z,
                                         std::vector<std::pair<std::string, double>>& timings)
{
  Stage_clock clock;
  const Vertex_connection<TM, VPM, VIM, FIM, HIM> C(tm, vpm, vim, fim, him, basis, N);
  const Vertex_numbering V = number_vertices(C, P);
  Vertex_system S = gather_vertex_terms(C, P, V);
  add_connection_laplacian(C, P, V, S);
  add_curvature_term(C, V, S);
  const int n = V.rows();
  Eigen::VectorXcd x = Eigen::VectorXcd::Zero(n);
  if(n > 0)
  {
    Complex_matrix A = vertex_system_matrix(S);
    timings.emplace_back("vertex_system", clock.lap());
    Hermitian_solver solver(cholmod);
    factorize_shifted(A, S.mass, S.shift, solver);
    timings.emplace_back("vertex_factorization", clock.lap());
    if(std::any_of(S.driven.begin(), S.driven.end(), [](char c) { return c != 0; }))
    {
      x = solver.solve(S.b); // 0 on the undriven components, whose right-hand side is 0
      if(!x.allFinite()) throw Numerical_failure("the smoothest-field solve is not finite");
      timings.emplace_back("vertex_solve", clock.lap());
    }
    smallest_eigenvectors(tm, vpm, vim, V.unknown, V.range, S.driven, A, solver, S.mass, x);
    timings.emplace_back("eigenvector", clock.lap());
  }
  return vertex_values_to_faces(C, P, V, S.driven, x, z);
}

} // namespace internal
} // namespace Quad_cover
} // namespace CGAL

#endif
