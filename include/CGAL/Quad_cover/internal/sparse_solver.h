// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_QUAD_COVER_INTERNAL_SPARSE_SOLVER_H
#define CGAL_QUAD_COVER_INTERNAL_SPARSE_SOLVER_H

// The sparse symmetric positive definite solver behind the QuadCover solve: Eigen's
// SimplicialLDLT, or CHOLMOD's supernodal Cholesky when the package is built with
// CGAL_QUAD_COVER_USE_CHOLMOD (CMake does so when SuiteSparse is found).

#include <CGAL/Quad_cover/errors.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#ifdef CGAL_QUAD_COVER_USE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

#include <memory>

namespace CGAL {
namespace Quad_cover {
namespace internal {

class Spd_solver
{
public:
  /// `cholmod`: use CHOLMOD (Invalid_input if the package was built without it).
  explicit Spd_solver(bool cholmod)
  {
#ifdef CGAL_QUAD_COVER_USE_CHOLMOD
    if(cholmod) cholmod_ = std::make_unique<Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>>>();
#else
    if(cholmod)
      throw Invalid_input("the CHOLMOD solver was asked for, but the package was built without SuiteSparse");
#endif
  }

  static bool cholmod_available()
  {
#ifdef CGAL_QUAD_COVER_USE_CHOLMOD
    return true;
#else
    return false;
#endif
  }

  /// Factorizes H; with `half` > 0, H = diag(B, B) with B of size `half`, and only B is
  /// factorized. With `same_pattern`, H has the sparsity of the previous call: the symbolic
  /// analysis (ordering, elimination tree) is reused.
  bool factorize(const Eigen::SparseMatrix<double>& H, int half = 0, bool same_pattern = false)
  {
    half_ = half;
    if(half > 0)
    {
      const Eigen::SparseMatrix<double> B = H.topLeftCorner(half, half);
      return factorize_block(B, same_pattern);
    }
    return factorize_block(H, same_pattern);
  }

  Eigen::VectorXd solve(const Eigen::VectorXd& b) const
  {
    if(half_ == 0) return solve_block<Eigen::VectorXd>(b);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(b.size());
    for(int c = 0; c < 2; ++c)
    {
      const Eigen::VectorXd bc = b.segment(c * half_, half_);
      if(!bc.isZero(0)) x.segment(c * half_, half_) = solve_block<Eigen::VectorXd>(bc);
    }
    return x;
  }

  /// Solves for several right-hand sides at once (BLAS-3 in CHOLMOD's supernodal solve).
  Eigen::MatrixXd solve(const Eigen::MatrixXd& B) const
  {
    if(half_ == 0) return solve_block<Eigen::MatrixXd>(B);
    Eigen::MatrixXd X(B.rows(), B.cols());
    X.topRows(half_) = solve_block<Eigen::MatrixXd>(B.topRows(half_));
    X.bottomRows(half_) = solve_block<Eigen::MatrixXd>(B.bottomRows(half_));
    return X;
  }

private:
  bool factorize_block(const Eigen::SparseMatrix<double>& H, bool same_pattern)
  {
#ifdef CGAL_QUAD_COVER_USE_CHOLMOD
    if(cholmod_)
    {
      if(!same_pattern) cholmod_->analyzePattern(H);
      cholmod_->factorize(H);
      return cholmod_->info() == Eigen::Success;
    }
#endif
    if(!same_pattern) ldlt_.analyzePattern(H);
    ldlt_.factorize(H);
    return ldlt_.info() == Eigen::Success;
  }

  template <class Dense>
  Dense solve_block(const Dense& b) const
  {
#ifdef CGAL_QUAD_COVER_USE_CHOLMOD
    if(cholmod_) return cholmod_->solve(b);
#endif
    return ldlt_.solve(b);
  }

  int half_ = 0;

  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt_;
#ifdef CGAL_QUAD_COVER_USE_CHOLMOD
  std::unique_ptr<Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>>> cholmod_;
#endif
};

} // namespace internal
} // namespace Quad_cover
} // namespace CGAL

#endif
