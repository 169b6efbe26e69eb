// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_INTERNAL_FACE_CONNECTION_H
#define CGAL_QUAD_COVER_INTERNAL_FACE_CONNECTION_H

// Face-based N-direction fields as complex numbers (Knöppel, Crane, Pinkall, Schröder 2013,
// "Globally optimal direction fields"): a direction at angle θ in the face basis (DESIGN §1) is
// z = e^{iNθ}, and across the edge from face i to face j it is transported to e^{iNκ_ij} z
// (κ_ij of `transport_angle()`). The smoothness energy is the discrete Dirichlet energy
//   E_smooth(z) = Σ_e w_e |z_j − e^{iNκ_ij} z_i|²,   w_e = ℓ_e / (|c_i − m_e| + |m_e − c_j|),
// ℓ_e the edge length, m_e its midpoint, c the face centroids (a two-point flux approximation
// of ∫|∇z|², positive on every mesh), and the mass of a face is its area.

#include <CGAL/Quad_cover/internal/geometry.h>

#include <complex>
#include <vector>

namespace CGAL {
namespace Quad_cover {
namespace internal {

using Complex = std::complex<double>;

struct Dual_edge
{
  std::size_t i, j; // face indices; the edge is crossed from i to j
  double kappa;     // transport angle κ_ij
  double w;         // weight w_e
};

/// The dual edges of `tm` (one per interior edge).
template <class TM, class VPM, class FIM, class HIM>
std::vector<Dual_edge> dual_edges(const TM& tm, const VPM& vpm, const FIM& fim, const HIM& him,
                                  const std::vector<Face_basis>& basis)
{
  auto basis_of = [&](typename boost::graph_traits<TM>::face_descriptor f) -> const Face_basis& {
    return basis[get(fim, f)];
  };
  std::vector<Dual_edge> out;
  out.reserve(num_edges(tm));
  for(auto e : edges(tm))
  {
    const auto h = halfedge(e, tm);
    if(is_border_edge(h, tm)) continue;
    const std::size_t i = get(fim, face(h, tm)), j = get(fim, face(opposite(h, tm), tm));
    const Vec3 a = to_vec3(get(vpm, source(h, tm))), b = to_vec3(get(vpm, target(h, tm)));
    const Vec3 m = 0.5 * (a + b);
    auto centroid = [&](std::size_t k) { return (basis[k].p[0] + basis[k].p[1] + basis[k].p[2]) / 3; };
    const double d = (centroid(i) - m).norm() + (m - centroid(j)).norm();
    out.push_back({i, j, transport_angle(h, tm, vpm, him, basis_of), (b - a).norm() / d});
  }
  return out;
}

/// e^{iNθ}, θ the angle of the tangent vector `d` in the basis `B`.
inline Complex power_of(const Face_basis& B, const Vec3& d, int N)
{ return std::polar(1.0, N * B.angle_of(d)); }

/// The unit tangent vector at angle arg(z)/N in the basis `B` (the reference direction if z = 0).
inline Vec3 direction_of(const Face_basis& B, const Complex& z, int N)
{
  if(std::abs(z) == 0) return B.e;
  const double t = std::arg(z) / N;
  return std::cos(t) * B.e + std::sin(t) * B.b;
}

/// E_smooth of the field z (one value per face).
inline double smoothness(const std::vector<Dual_edge>& E, const std::vector<Complex>& z, int N)
{
  double s = 0;
  for(const auto& e : E) s += e.w * std::norm(z[e.j] - std::polar(1.0, N * e.kappa) * z[e.i]);
  return s;
}

/// Gauss-Seidel sweeps of E_smooth over the unit field z on the faces with `selected[f]`, in
/// face order: each step sets z_f to the unit value that minimizes E_smooth with the other faces
/// fixed, the normalized Σ_e w_e e^{iNκ} z_neighbour, so E_smooth never increases.
inline void polish(const std::vector<Dual_edge>& E, std::vector<Complex>& z, int N, const std::vector<char>& selected,
                   int sweeps)
{
  const std::size_t nf = z.size();
  std::vector<std::size_t> start(nf + 1, 0);
  for(const auto& e : E) { ++start[e.i + 1]; ++start[e.j + 1]; }
  for(std::size_t i = 0; i < nf; ++i) start[i + 1] += start[i];
  std::vector<std::pair<std::size_t, Complex>> adjacent(start[nf]); // (neighbour, w e^{iNκ} from it)
  std::vector<std::size_t> fill(start.begin(), start.end() - 1);
  for(const auto& e : E)
  {
    const Complex r = std::polar(e.w, N * e.kappa); // z_i → z_j
    adjacent[fill[e.j]++] = {e.i, r};
    adjacent[fill[e.i]++] = {e.j, std::conj(r)};
  }
  for(Complex& v : z)
    if(std::abs(v) > 0) v /= std::abs(v);
  for(int s = 0; s < sweeps; ++s)
    for(std::size_t i = 0; i < nf; ++i)
    {
      if(!selected[i]) continue;
      Complex t = 0;
      for(std::size_t k = start[i]; k < start[i + 1]; ++k) t += adjacent[k].second * z[adjacent[k].first];
      if(std::abs(t) > 0) z[i] = t / std::abs(t);
    }
}

} // namespace internal
} // namespace Quad_cover
} // namespace CGAL

#endif
