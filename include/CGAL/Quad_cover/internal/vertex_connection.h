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

#include <Eigen/Eigenvalues>

#include <cmath>
#include <complex>
#include <limits>
#include <vector>

namespace CGAL {
namespace Quad_cover {
namespace internal {

/// The scaled angle of every halfedge `h` in the tangent space of `source(h)` (indexed by `him`);
/// halfedges on the border get the angle of their edge seen from their source as well.
template <class TM, class VPM, class HIM>
std::vector<double> vertex_tangent_angles(const TM& tm, const VPM& vpm, const HIM& him)
{
  using halfedge_descriptor = typename boost::graph_traits<TM>::halfedge_descriptor;
  std::vector<double> angle(num_halfedges(tm), 0.0);
  std::vector<halfedge_descriptor> fan;
  std::vector<double> sum;
  for(auto v : vertices(tm))
  {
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
    const double total = border ? sum[fan.size() - 1] : sum.back();
    const double scale = (border ? CGAL_PI : 2 * CGAL_PI) / total;
    for(std::size_t k = 0; k < fan.size(); ++k) angle[get(him, fan[k])] = scale * sum[k];
  }
  return angle;
}

/// The smallest eigenvector of the connection Laplacian of the N-th powers,
/// `E(u) = Σ_ij w_ij |u_j − r_ij u_i|² − Σ_v s_v N K_v |u_v|²` relative to the vertex areas
/// (`w_ij` the cotangent weights, at least 1e-4 so that E is positive semi-definite on any mesh;
/// `r_ij = e^{iN(θ_ji + π − θ_ij)}` the transport; `K_v` the angle defect, `s_v` the curvature
/// coupling), on the vertices of the faces with `selected[f]`, per connected component; and
/// from it, per selected face, `z_f` = the mean of its corners' `u_v` transported into the face
/// basis. Shift-invert subspace iteration on 4 vectors with Rayleigh-Ritz, until the smallest
/// Ritz value changes by less than 1e-8 relative (at most 50 steps), on one factorization.
template <class TM, class VPM, class VIM, class FIM, class HIM>
void smoothest_vertex_field(const TM& tm, const VPM& vpm, const VIM& vim, const FIM& fim, const HIM& him,
                            const std::vector<Face_basis>& basis, int N, const std::vector<char>& selected,
                            const std::vector<std::size_t>& face_component, const std::vector<double>& component_coupling,
                            bool cholmod, std::vector<Complex>& z, std::vector<std::pair<std::string, double>>& timings)
{
  using Cx = std::complex<double>;
  Stage_clock clock;
  const std::size_t nv = num_vertices(tm);
  // Unknowns numbered component by component (each a range of rows), in face order within.
  std::vector<int> unknown(nv, -1);
  std::vector<std::size_t> seen;           // vertices, in order of first appearance
  std::vector<std::size_t> rank(num_faces(tm), std::size_t(-1)), count;
  for(auto f : faces(tm))
  {
    const std::size_t i = get(fim, f);
    if(!selected[i]) continue;
    if(rank[face_component[i]] == std::size_t(-1)) { rank[face_component[i]] = count.size(); count.push_back(0); }
    for(auto v : CGAL::vertices_around_face(halfedge(f, tm), tm))
      if(unknown[get(vim, v)] < 0)
      {
        unknown[get(vim, v)] = int(rank[face_component[i]]); // its component's rank, for now
        ++count[rank[face_component[i]]];
        seen.push_back(get(vim, v));
      }
  }
  std::vector<int> range(count.size() + 1, 0); // rows of the c-th component: [range[c], range[c + 1])
  for(std::size_t c = 0; c < count.size(); ++c) range[c + 1] = range[c] + int(count[c]);
  const int n = range.back();
  {
    std::vector<int> next(range.begin(), range.end() - 1);
    for(std::size_t v : seen) unknown[v] = next[std::size_t(unknown[v])]++;
  }
  std::vector<double> mass(std::size_t(n), 0.0), defect(std::size_t(n), 2 * CGAL_PI);
  std::vector<double> coupling(std::size_t(n), 0.0);
  for(auto f : faces(tm))
  {
    const std::size_t i = get(fim, f);
    if(!selected[i]) continue;
    for(auto v : CGAL::vertices_around_face(halfedge(f, tm), tm))
    {
      const std::size_t row = std::size_t(unknown[get(vim, v)]);
      mass[row] += basis[i].area / 3;
      coupling[row] = component_coupling[face_component[i]];
      if(is_border(v, tm)) defect[row] = 0; // border vertices carry no Gaussian curvature
    }
  }
  if(n == 0) return;
  const std::vector<double> theta = vertex_tangent_angles(tm, vpm, him);

  // E as a Hermitian matrix (lower triangle), with the curvature term and the shift c M that
  // keeps it positive definite: c A_v > s N K_v.
  std::vector<Eigen::Triplet<Cx>> T;
  T.reserve(num_edges(tm) + std::size_t(n));
  std::vector<double> diagonal(std::size_t(n), 0.0);
  for(auto f : faces(tm))
  {
    if(!selected[get(fim, f)]) continue;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
      if(is_border(opposite(h, tm), tm) || get(him, h) < get(him, opposite(h, tm))) // each edge once
      {
        const auto o = opposite(h, tm);
        double w = 0; // (cot α + cot β) / 2
        for(auto g : {h, o})
        {
          if(is_border(g, tm)) continue;
          const Vec3 a = to_vec3(get(vpm, source(g, tm))), b = to_vec3(get(vpm, target(g, tm)));
          const Vec3 c = to_vec3(get(vpm, target(next(g, tm), tm)));
          const Vec3 u = a - c, t = b - c;
          w += 0.5 * u.dot(t) / u.cross(t).norm();
        }
        if(!(w >= 1e-4)) w = 1e-4;
        const int i = unknown[get(vim, source(h, tm))], j = unknown[get(vim, target(h, tm))];
        const Cx r = std::polar(1.0, N * (theta[get(him, o)] + CGAL_PI - theta[get(him, h)])); // u_i → u_j
        diagonal[std::size_t(i)] += w;
        diagonal[std::size_t(j)] += w;
        if(j > i) T.emplace_back(j, i, -w * r);
        else T.emplace_back(i, j, -w * std::conj(r));
      }
    for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
      if(!is_border(target(h, tm), tm)) defect[std::size_t(unknown[get(vim, target(h, tm))])] -= corner_angle(h, tm, vpm);
  }
  double total_area = 0, shift = 0;
  for(double a : mass) total_area += a;
  std::vector<double> curvature(std::size_t(n), 0.0);
  for(std::size_t k = 0; k < std::size_t(n); ++k)
  {
    curvature[k] = coupling[k] * N * defect[k];
    shift = (std::max)(shift, curvature[k] / mass[k]);
  }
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

  // The smallest eigenvector per component; the tiny ones densely.
  Eigen::VectorXcd x = Eigen::VectorXcd::Zero(n);
  constexpr int k = 4;
  const Eigen::VectorXd M = Eigen::Map<const Eigen::VectorXd>(mass.data(), n);
  std::vector<std::size_t> large;
  for(std::size_t c = 0; c + 1 < range.size(); ++c)
  {
    const int r = range[c + 1] - range[c];
    if(r > 2 * k) { large.push_back(c); continue; }
    Eigen::MatrixXcd Kc(r, r);
    for(int a = 0; a < r; ++a)
      for(int b = 0; b <= a; ++b)
        Kc(b, a) = std::conj(Kc(a, b) = A.coeff(range[c] + a, range[c] + b)); // A holds the lower triangle
    const Eigen::MatrixXcd Mc = M.segment(range[c], r).cast<Cx>().asDiagonal();
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXcd> es(Kc, Mc);
    x.segment(range[c], r) = es.eigenvectors().col(0);
  }
  if(!large.empty())
  {
    // Shift-invert subspace iteration with Rayleigh-Ritz; Y = A⁻¹ M X gives Yᴴ A Y = Yᴴ M X
    // without a product by A. The start, and so the eigenvector's phase (a rotation of the whole
    // field), comes from the positions relative to the bounding box, (p − centre) / diagonal:
    // the same for the mesh scaled or moved (up to rounding), and for any vertex order.
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for(auto v : vertices(tm))
      if(unknown[get(vim, v)] >= 0)
      {
        lo = lo.cwiseMin(to_vec3(get(vpm, v)));
        hi = hi.cwiseMax(to_vec3(get(vpm, v)));
      }
    const Vec3 centre = 0.5 * (lo + hi);
    const double diagonal = (hi - lo).norm();
    Eigen::MatrixXcd X = Eigen::MatrixXcd::Zero(n, k);
    for(auto v : vertices(tm))
    {
      const int row = unknown[get(vim, v)];
      if(row < 0) continue;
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

  // per face: the mean of its corners' values in the face basis
  for(auto f : faces(tm))
  {
    const std::size_t i = get(fim, f);
    if(!selected[i]) continue;
    Cx s = 0;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
    {
      const Vec3 d = to_vec3(get(vpm, target(h, tm))) - to_vec3(get(vpm, source(h, tm)));
      const Cx u = x[unknown[get(vim, source(h, tm))]];
      s += std::polar(1.0, N * (basis[i].angle_of(d) - theta[get(him, h)])) * u;
    }
    if(!std::isfinite(s.real()) || !std::isfinite(s.imag()))
      throw Numerical_failure("the smoothest-field solve is not finite");
    z[i] = s;
  }
  timings.emplace_back("eigenvector", clock.lap());
}

} // namespace internal
} // namespace Quad_cover
} // namespace CGAL

#endif
