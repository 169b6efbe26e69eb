// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_INTERNAL_JET_FITTING_H
#define CGAL_QUAD_COVER_INTERNAL_JET_FITTING_H

// The principal curvatures and directions of a degree-2 osculating jet (Cazals and Pouget
// 2005), computed exactly as `CGAL::Monge_via_jet_fitting` does for degrees (2, 2): the fitting
// frame is the PCA frame of the points with its origin at the first point; z = J(x, y) is
// fitted by least squares in preconditioned coordinates; the Weingarten map of the jet at the
// origin, written in an orthonormal basis of the tangent plane, is diagonalized. Written on
// fixed-size Eigen matrices, with no allocation per call, for the per-vertex loop of the
// curvature field (CGAL's generic class costs several times more there).

#include <CGAL/Quad_cover/internal/geometry.h>

#include <Eigen/Dense>

#include <cmath>
#include <utility>
#include <vector>

namespace CGAL {
namespace Quad_cover {
namespace internal {

struct Jet_curvatures
{
  double k_max = 0, k_min = 0; // principal curvatures, k_max >= k_min for the jet's normal
  Vec3 d_max = Vec3::Zero(), d_min = Vec3::Zero(), normal = Vec3::Zero();
};

/// Fits the degree-2 jet to `points` (the first is the point of interest; at least 6) and
/// orients the result by `given_normal` as `Monge_form::comply_wrt_given_normal()` does.
/// `rows` is scratch space. Returns false if the fit is not finite.
inline bool fit_jet2(const std::vector<Vec3>& points, const Vec3& given_normal, Eigen::Matrix<double, Eigen::Dynamic, 6>& rows,
                     Jet_curvatures& out)
{
  const std::size_t n = points.size();
  if(n < 6) return false;
  // PCA frame (CGAL's compute_PCA): axes by decreasing eigenvalue, made direct.
  Vec3 mean = Vec3::Zero();
  for(const Vec3& p : points) mean += p;
  mean /= double(n);
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for(const Vec3& p : points) C += (p - mean) * (p - mean).transpose();
  C /= double(n);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> pca(C);
  Eigen::Matrix3d R; // rows: the fitting axes (world -> fitting)
  R.row(0) = pca.eigenvectors().col(2).transpose();
  R.row(1) = pca.eigenvectors().col(1).transpose();
  R.row(2) = pca.eigenvectors().col(0).transpose();
  if(R.row(0).cross(R.row(1)).dot(R.row(2)) < 0) R.row(0) = -R.row(0); // CGAL's switch_to_direct_orientation

  // Least squares in preconditioned coordinates (CGAL's fill_matrix and solve_linear_system):
  // the monomials x^(k-i) y^i / ((k-i)! i! h^k) with h the mean of |x| and |y|.
  double h = 0;
  for(const Vec3& p : points)
  {
    const Vec3 q = R * (p - points[0]);
    h += std::abs(q.x()) + std::abs(q.y());
  }
  h /= double(2 * n);
  if(!(h > 0)) return false;
  rows.resize(Eigen::Index(n), 6);
  Eigen::VectorXd z(static_cast<Eigen::Index>(n));
  for(std::size_t i = 0; i < n; ++i)
  {
    const Vec3 q = R * (points[i] - points[0]);
    const double x = q.x() / h, y = q.y() / h;
    rows.row(Eigen::Index(i)) << 1, x, y, 0.5 * x * x, x * y, 0.5 * y * y;
    z[Eigen::Index(i)] = q.z();
  }
  Eigen::Matrix<double, 6, 1> A = rows.colPivHouseholderQr().solve(z);
  A[1] /= h;
  A[2] /= h;
  A.tail<3>() /= h * h;
  if(!A.allFinite()) return false;

  // Weingarten map I⁻¹II of (x, y, J(x, y)) at the origin, then in the orthonormal basis (Y, Z)
  // of the tangent plane from Gram–Schmidt on Xu, Xv (CGAL's compute_Monge_basis).
  const Vec3 Xu(1, 0, A[1]), Xv(0, 1, A[2]);
  const double norm2 = 1 + A[1] * A[1] + A[2] * A[2], s = std::sqrt(norm2) * norm2;
  const double e = 1 + A[1] * A[1], f = A[1] * A[2], g = 1 + A[2] * A[2], l = A[3], m = A[4], nn = A[5];
  Eigen::Matrix2d W;
  W << (g * l - f * m) / s, (g * m - f * nn) / s, (e * m - f * l) / s, (e * nn - f * m) / s;
  const double norm_xu = Xu.norm(), xu_xv = Xu.dot(Xv);
  Vec3 Z = Xv - xu_xv * Xu / (norm_xu * norm_xu);
  const double norm_z = Z.norm();
  const Vec3 Y = Xu / norm_xu;
  Z /= norm_z;
  Eigen::Matrix2d B; // (Xu, Xv) coordinates of (Y, Z)
  B << 1 / norm_xu, -xu_xv / (norm_xu * norm_xu * norm_z), 0, 1 / norm_z;
  const Eigen::Matrix2d S = B.inverse() * W * B;
  // symmetric in theory: diagonalized from its lower triangle, as CGAL does
  Eigen::Matrix2d Ssym;
  Ssym << S(0, 0), S(1, 0), S(1, 0), S(1, 1);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(Ssym); // increasing eigenvalues
  Vec3 d_max = eig.eigenvectors()(0, 1) * Y + eig.eigenvectors()(1, 1) * Z;
  Vec3 d_min = eig.eigenvectors()(0, 0) * Y + eig.eigenvectors()(1, 0) * Z;
  const Vec3 normal = Vec3(-A[1], -A[2], 1) / std::sqrt(norm2);
  if(d_max.cross(d_min).dot(normal) < 0) d_max = -d_max; // CGAL's switch_to_direct_orientation
  out.k_max = eig.eigenvalues()[1];
  out.k_min = eig.eigenvalues()[0];
  out.d_max = R.transpose() * d_max;
  out.d_min = R.transpose() * d_min;
  out.normal = R.transpose() * normal;
  if(given_normal.dot(out.normal) < 0) // comply_wrt_given_normal
  {
    out.normal = -out.normal;
    std::swap(out.d_max, out.d_min);
    const double k = out.k_max;
    out.k_max = -out.k_min;
    out.k_min = -k;
  }
  return std::isfinite(out.k_max) && std::isfinite(out.k_min) && out.d_max.allFinite() && out.d_min.allFinite();
}

} // namespace internal
} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_INTERNAL_JET_FITTING_H
