// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_INTERNAL_HERMITIAN_SOLVER_H
#define CGAL_QUAD_COVER_INTERNAL_HERMITIAN_SOLVER_H

// The sparse Hermitian positive definite solver of the smoothest field (its vertex-based and
// face-based systems): CHOLMOD's complex supernodal Cholesky (AMD order) when the package is
// built with CGAL_QUAD_COVER_USE_CHOLMOD, else Eigen's SimplicialLLT with AMD. A complex
// factorization has the sparsity of the real Laplacian's and about 4 times its flops; the same
// system as real 2 x 2 blocks would have 4 times the fill and 8 times the flops.

#include <CGAL/Quad_cover/errors.h>
#include <CGAL/Quad_cover/internal/sparse_solver.h>

#include <Eigen/OrderingMethods>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#ifdef CGAL_QUAD_COVER_USE_CHOLMOD
#include <cholmod.h>
#endif

#include <complex>
#include <memory>

namespace CGAL {
namespace Quad_cover {
namespace internal {

using Complex_matrix = Eigen::SparseMatrix<std::complex<double>>;

// The complex Cholesky factorization of an external library (CHOLMOD) behind
// Hermitian_solver; as External_factor (sparse_solver.h), the same interface whether or not the
// package is built with the library, so that the solver's layout does not depend on the macro.
class External_hermitian_factor
{
public:
  virtual ~External_hermitian_factor() = default;
  /// Factorizes the Hermitian matrix whose lower triangle is `lower`; false if it is not
  /// numerically positive definite.
  virtual bool factorize(const Complex_matrix& lower) = 0;
  /// A⁻¹ X.
  virtual Eigen::MatrixXcd solve(const Eigen::MatrixXcd& X) = 0;
};

#ifdef CGAL_QUAD_COVER_USE_CHOLMOD
inline namespace with_cholmod {
#else
inline namespace without_cholmod {
#endif

#ifdef CGAL_QUAD_COVER_USE_CHOLMOD
class Cholmod_hermitian_factor final : public External_hermitian_factor
{
public:
  Cholmod_hermitian_factor()
  {
    cholmod_start(&c_);
    c_.print = 0; // a matrix that is not positive definite is an answer (the caller shifts it), not a warning
  }
  ~Cholmod_hermitian_factor() override
  {
    if(L_) cholmod_free_factor(&L_, &c_);
    cholmod_finish(&c_);
  }
  Cholmod_hermitian_factor(const Cholmod_hermitian_factor&) = delete;
  Cholmod_hermitian_factor& operator=(const Cholmod_hermitian_factor&) = delete;

  bool factorize(const Complex_matrix& lower) override
  {
    cholmod_sparse A = cholmod_lower_view(lower, CHOLMOD_COMPLEX);
    if(L_) cholmod_free_factor(&L_, &c_);
    c_.nmethods = 1; // AMD only (see Cholmod_factor::ordering())
    c_.method[0].ordering = CHOLMOD_AMD;
    c_.supernodal = CHOLMOD_SUPERNODAL;
    L_ = cholmod_analyze(&A, &c_);
    if(!L_) return false;
    return cholmod_factorize(&A, L_, &c_) && c_.status == CHOLMOD_OK && L_->minor == L_->n;
  }

  Eigen::MatrixXcd solve(const Eigen::MatrixXcd& X) override
  {
    cholmod_dense B;
    B.nrow = std::size_t(X.rows());
    B.ncol = std::size_t(X.cols());
    B.nzmax = B.nrow * B.ncol;
    B.d = B.nrow;
    B.x = const_cast<std::complex<double>*>(X.data());
    B.z = nullptr;
    B.xtype = CHOLMOD_COMPLEX;
    B.dtype = CHOLMOD_DOUBLE;
    cholmod_dense* Y = cholmod_solve(CHOLMOD_A, L_, &B, &c_);
    if(!Y) throw Numerical_failure("the sparse solve of the smoothest-field system failed");
    Eigen::MatrixXcd out = Eigen::Map<const Eigen::MatrixXcd>(static_cast<const std::complex<double>*>(Y->x),
                                                              X.rows(), X.cols());
    cholmod_free_dense(&Y, &c_);
    return out;
  }

private:
  cholmod_common c_;
  cholmod_factor* L_ = nullptr;
};
#endif

class Hermitian_solver
{
public:
  explicit Hermitian_solver(bool cholmod)
  {
#ifdef CGAL_QUAD_COVER_USE_CHOLMOD
    if(cholmod) external_ = std::make_unique<Cholmod_hermitian_factor>();
#else
    if(cholmod)
      throw Invalid_input("the CHOLMOD solver was asked for, but the package was built without SuiteSparse");
#endif
  }

  /// Factorizes the Hermitian matrix whose lower triangle is `lower` (compressed, column-major).
  /// False if it is not numerically positive definite.
  bool factorize(const Complex_matrix& lower)
  {
    if(external_) return external_->factorize(lower);
    llt_.compute(lower);
    return llt_.info() == Eigen::Success;
  }

  /// A⁻¹ B.
  Eigen::MatrixXcd solve(const Eigen::MatrixXcd& B)
  {
    if(external_) return external_->solve(B);
    return llt_.solve(B);
  }

private:
  std::unique_ptr<External_hermitian_factor> external_;
  Eigen::SimplicialLLT<Complex_matrix, Eigen::Lower, Eigen::AMDOrdering<int>> llt_;
};

} // inline namespace with_cholmod / without_cholmod

} // namespace internal
} // namespace Quad_cover
} // namespace CGAL

#endif
