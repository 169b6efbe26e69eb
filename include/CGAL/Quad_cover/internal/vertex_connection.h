// SPDX-License-Identifier: GPL-3.0-or-later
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
  using Cx = std::complex<double>;
  Stage_clock clock;
  const std::size_t nv = num_vertices(tm), nf = num_faces(tm);
  std::vector<char> eigen_faces(nf, 0);
  std::vector<double> angle_sum;
  const std::vector<double> theta = vertex_tangent_angles(tm, vpm, vim, him, angle_sum);
  const std::vector<double> half_cot = half_cotangents(tm, vpm, him);
  auto to_face = [&](typename boost::graph_traits<TM>::halfedge_descriptor h, std::size_t f) { // u at source(h) → face f
    const Vec3 d = to_vec3(get(vpm, target(h, tm))) - to_vec3(get(vpm, source(h, tm)));
    return std::polar(1.0, N * (basis[f].angle_of(d) - theta[get(him, h)]));
  };

  // Fixed vertices (on the border, with P.boundary) and the free ones, numbered component by
  // component (each a range of rows), in face order within.
  std::vector<int> unknown(nv, -1);
  std::vector<char> fixed(nv, 0);
  std::vector<std::size_t> seen;           // free vertices, in order of first appearance
  std::vector<std::size_t> rank(nf, std::size_t(-1)), count;
  for(auto f : faces(tm))
  {
    const std::size_t i = get(fim, f);
    if(!P.selected[i]) continue;
    const std::size_t c = P.component[i];
    if(rank[c] == std::size_t(-1)) { rank[c] = count.size(); count.push_back(0); }
    for(auto v : CGAL::vertices_around_face(halfedge(f, tm), tm))
    {
      const std::size_t iv = get(vim, v);
      if(unknown[iv] >= 0 || fixed[iv]) continue;
      if(P.boundary && is_border(v, tm)) { fixed[iv] = 1; continue; }
      unknown[iv] = int(rank[c]); // its component's rank, for now
      ++count[rank[c]];
      seen.push_back(iv);
    }
  }
  std::vector<int> range(count.size() + 1, 0); // rows of the c-th component: [range[c], range[c + 1])
  for(std::size_t c = 0; c < count.size(); ++c) range[c + 1] = range[c] + int(count[c]);
  const int n = range.back();
  {
    std::vector<int> next(range.begin(), range.end() - 1);
    for(std::size_t v : seen) unknown[v] = next[std::size_t(unknown[v])]++;
  }
  std::vector<double> mass(std::size_t(n), 0.0), defect(std::size_t(n), 2 * CGAL_PI), coupling(std::size_t(n), 0.0);
  std::vector<double> alpha(std::size_t(n), 0.0);
  Eigen::VectorXcd b = Eigen::VectorXcd::Zero(n); // the right-hand side: alignment and fixed neighbours
  std::vector<char> driven(count.size(), 0);
  for(auto f : faces(tm))
  {
    const std::size_t i = get(fim, f);
    if(!P.selected[i]) continue;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
    {
      const auto v = source(h, tm);
      if(fixed[get(vim, v)]) { driven[rank[P.component[i]]] = 1; continue; }
      const std::size_t row = std::size_t(unknown[get(vim, v)]);
      mass[row] += basis[i].area / 3;
      coupling[row] = P.coupling[P.component[i]];
      if(is_border(v, tm)) defect[row] = 0; // border vertices carry no Gaussian curvature
      if(!P.alpha.empty() && P.alpha[i] > 0)
      {
        alpha[row] += P.alpha[i] / 3;
        b[Eigen::Index(row)] += P.alpha[i] / 3 * std::conj(to_face(h, i)) * P.aim[i]; // q_f in v's tangent space
        driven[rank[P.component[i]]] = 1;
      }
    }
  }
  for(int k = 0; k < n; ++k)
    if(alpha[std::size_t(k)] > 0 && std::abs(b[k]) > 0) b[k] = alpha[std::size_t(k)] * b[k] / std::abs(b[k]); // α_v q_v, |q_v| = 1

  // E as a Hermitian matrix (lower triangle), with the curvature term and the shift c M that
  // keeps it positive definite: c A_v > s N K_v.
  std::vector<Eigen::Triplet<Cx>> T;
  T.reserve(num_edges(tm) + std::size_t(n));
  std::vector<double> diagonal(alpha);
  for(auto f : faces(tm))
  {
    if(!P.selected[get(fim, f)]) continue;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
    {
      const auto o = opposite(h, tm);
      if(!(is_border(o, tm) || get(him, h) < get(him, o))) continue; // each edge once
      double w = half_cot[get(him, h)] + half_cot[get(him, o)]; // (cot α + cot β) / 2
      if(!(w >= 1e-4)) w = 1e-4;
      const std::size_t si = get(vim, source(h, tm)), sj = get(vim, target(h, tm));
      const Cx r = std::polar(1.0, N * (theta[get(him, o)] + CGAL_PI - theta[get(him, h)])); // u_i → u_j
      if(fixed[si] && fixed[sj]) continue;
      const int i = unknown[si], j = unknown[sj];
      if(fixed[si]) { diagonal[std::size_t(j)] += w; b[j] += w * r; continue; }           // u_i = 1
      if(fixed[sj]) { diagonal[std::size_t(i)] += w; b[i] += w * std::conj(r); continue; } // u_j = 1
      diagonal[std::size_t(i)] += w;
      diagonal[std::size_t(j)] += w;
      if(j > i) T.emplace_back(j, i, -w * r);
      else T.emplace_back(i, j, -w * std::conj(r));
    }
  }
  for(auto v : vertices(tm))
    if(unknown[get(vim, v)] >= 0 && !is_border(v, tm)) defect[std::size_t(unknown[get(vim, v)])] -= angle_sum[get(vim, v)];
  double total_area = 0, shift = 0;
  for(double a : mass) total_area += a;
  std::vector<double> curvature(std::size_t(n), 0.0);
  for(std::size_t k = 0; k < std::size_t(n); ++k)
  {
    curvature[k] = coupling[k] * N * defect[k];
    shift = (std::max)(shift, curvature[k] / mass[k]);
  }
  Eigen::VectorXcd x = Eigen::VectorXcd::Zero(n);
  if(n > 0)
  {
    const double sigma = 1e-6 / total_area; // far below the first non-zero eigenvalue (~ 1/A)
    for(int k = 0; k < n; ++k)
      T.emplace_back(k, k, diagonal[std::size_t(k)] - curvature[std::size_t(k)] + sigma * mass[std::size_t(k)]);
    Complex_matrix A(n, n);
    A.setFromTriplets(T.begin(), T.end());
    A.makeCompressed();
    T = {};
    timings.emplace_back("vertex_system", clock.lap());
    // The curvature term can make E indefinite, and a shift slows the iteration down like
    // (λ1 + c) / (λ2 + c): the smallest shift of 0, c/100 and c that factorizes.
    Hermitian_solver solver(cholmod);
    double applied = 0;
    for(const double c : {0.0, shift / 100, shift})
    {
      if(c < applied || (c == applied && c > 0)) continue;
      for(int k = 0; k < n; ++k) A.coeffRef(k, k) += (c - applied) * mass[std::size_t(k)];
      applied = c;
      if(solver.factorize(A)) break;
      if(c == shift) throw Numerical_failure("the sparse factorization of the smoothest-field system failed");
    }
    timings.emplace_back("vertex_factorization", clock.lap());
    if(std::any_of(driven.begin(), driven.end(), [](char c) { return c != 0; }))
    {
      x = solver.solve(b); // 0 on the undriven components, whose right-hand side is 0
      if(!x.allFinite()) throw Numerical_failure("the smoothest-field solve is not finite");
      timings.emplace_back("vertex_solve", clock.lap());
    }
    smallest_eigenvectors(tm, vpm, vim, unknown, range, driven, A, solver, mass, x);
    timings.emplace_back("eigenvector", clock.lap());
  }

  // per face: the mean of its corners' values in the face basis
  for(auto f : faces(tm))
  {
    const std::size_t i = get(fim, f);
    if(!P.selected[i]) continue;
    eigen_faces[i] = !driven[rank[P.component[i]]];
    if(!P.keep.empty() && P.keep[i]) continue;
    Cx s = 0;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
    {
      const std::size_t iv = get(vim, source(h, tm));
      s += to_face(h, i) * (fixed[iv] ? Cx(1) : x[unknown[iv]]);
    }
    if(!std::isfinite(s.real()) || !std::isfinite(s.imag()))
      throw Numerical_failure("the smoothest-field solve is not finite");
    z[i] = s;
  }
  return eigen_faces;
}

} // namespace internal
} // namespace Quad_cover
} // namespace CGAL

#endif
