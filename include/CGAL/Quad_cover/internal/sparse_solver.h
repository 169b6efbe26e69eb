// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_INTERNAL_SPARSE_SOLVER_H
#define CGAL_QUAD_COVER_INTERNAL_SPARSE_SOLVER_H

// The sparse symmetric positive definite solver behind the QuadCover solve: Eigen's
// SimplicialLDLT, or CHOLMOD's supernodal Cholesky when the package is built with
// CGAL_QUAD_COVER_USE_CHOLMOD (CMake does so when SuiteSparse is found).
//
// Translation units of one program may differ in that macro. The solver classes have the same
// layout either way (the CHOLMOD factor is held through the abstract `External_factor`), and
// everything whose code depends on the macro is in an inline namespace named after the choice
// (`with_cholmod` or `without_cholmod`), so that the two variants are different entities.
//
// The integer unknowns of the rounded pass are ordered last ("trailing"): with
// H = [A B; Bᵀ C] in that order, the factor is L = [L_A 0; X L_S] with L_A L_Aᵀ = A, so the
// system with the integer unknowns fixed (matrix A) is solved with the leading block of the same
// factor. One factorization serves both passes.

#include <CGAL/Quad_cover/errors.h>
#include <CGAL/Quad_cover/parameters.h>

#include <Eigen/OrderingMethods>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#ifdef CGAL_QUAD_COVER_USE_CHOLMOD
#include <cholmod.h>
#endif

#include <memory>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Quad_cover {
namespace internal {

using Sparse_matrix = Eigen::SparseMatrix<double>;

// The sparse Cholesky factorization of an external library (CHOLMOD) behind Block_factor; this
// interface is the same whether or not the package is built with the library.
class External_factor
{
public:
  /// What solve() solves with the factor L Lᵀ of H: the whole system, L or Lᵀ.
  enum class System { whole, lower_factor, upper_factor };

  virtual ~External_factor() = default;
  /// A fill-reducing order of the lower triangle `H`.
  virtual std::vector<int> ordering(Sparse_matrix& H) = 0;
  /// Factorizes the lower triangle `H`; with `natural` in its own order, else in the library's.
  virtual bool factorize(Sparse_matrix& H, bool same_pattern, bool natural) = 0;
  /// X <- the solution of `sys` with right-hand sides X.
  virtual void solve(System sys, Eigen::MatrixXd& X) = 0;
};

#ifdef CGAL_QUAD_COVER_USE_CHOLMOD
inline namespace with_cholmod {
#else
inline namespace without_cholmod {
#endif

#ifdef CGAL_QUAD_COVER_USE_CHOLMOD
/// CHOLMOD's view of the lower triangle `H` (compressed, column-major; `xtype` CHOLMOD_REAL, or
/// CHOLMOD_COMPLEX for std::complex<double> values, interleaved as CHOLMOD stores them).
template <class Matrix>
cholmod_sparse cholmod_lower_view(const Matrix& H, int xtype)
{
  cholmod_sparse A;
  A.nrow = A.ncol = std::size_t(H.rows());
  A.nzmax = std::size_t(H.nonZeros());
  A.p = const_cast<int*>(H.outerIndexPtr());
  A.i = const_cast<int*>(H.innerIndexPtr());
  A.nz = nullptr;
  A.x = const_cast<typename Matrix::Scalar*>(H.valuePtr());
  A.z = nullptr;
  A.stype = -1;
  A.itype = CHOLMOD_INT;
  A.xtype = xtype;
  A.dtype = CHOLMOD_DOUBLE;
  A.sorted = 1;
  A.packed = 1;
  return A;
}

// CHOLMOD's supernodal LLᵀ of a matrix already in its final order (natural ordering, no
// postordering), so that "the last k unknowns" stay last in the factor.
class Cholmod_factor final : public External_factor
{
public:
  Cholmod_factor() { cholmod_start(&c_); }
  ~Cholmod_factor()
  {
    if(L_) cholmod_free_factor(&L_, &c_);
    cholmod_finish(&c_);
  }
  Cholmod_factor(const Cholmod_factor&) = delete;
  Cholmod_factor& operator=(const Cholmod_factor&) = delete;

  // A fill-reducing order of the lower triangle `H`: AMD. (CHOLMOD's default analysis also tries
  // METIS on large systems; on the QuadCover system the ordering then costs more time than it
  // saves in the factorization; the manual's performance section has the figures.)
  std::vector<int> ordering(Sparse_matrix& H) override
  {
    cholmod_sparse A = view(H);
    std::vector<int> order(std::size_t(H.rows()));
    if(!cholmod_amd(&A, nullptr, 0, order.data(), &c_))
      throw Numerical_failure("the ordering of the sparse system failed");
    return order;
  }

  // With `natural`, H is factorized in its own order; else in CHOLMOD's fill-reducing one.
  bool factorize(Sparse_matrix& H, bool same_pattern, bool natural) override
  {
    cholmod_sparse A = view(H);
    if((!same_pattern || !L_) && !natural)
    {
      if(L_) cholmod_free_factor(&L_, &c_);
      const int nmethods = c_.nmethods, ordering = c_.method[0].ordering;
      c_.nmethods = 1; // AMD only, as in ordering()
      c_.method[0].ordering = CHOLMOD_AMD;
      L_ = cholmod_analyze(&A, &c_);
      c_.nmethods = nmethods;
      c_.method[0].ordering = ordering;
      if(!L_) return false;
    }
    else if(!same_pattern || !L_)
    {
      if(L_) cholmod_free_factor(&L_, &c_);
      const int nmethods = c_.nmethods, ordering = c_.method[0].ordering, postorder = c_.postorder;
      c_.nmethods = 1;
      c_.method[0].ordering = CHOLMOD_NATURAL;
      c_.postorder = 0;
      c_.supernodal = CHOLMOD_SUPERNODAL;
      L_ = cholmod_analyze(&A, &c_);
      c_.nmethods = nmethods;
      c_.method[0].ordering = ordering;
      c_.postorder = postorder;
      if(!L_) return false;
    }
    return cholmod_factorize(&A, L_, &c_) && c_.status == CHOLMOD_OK && L_->minor == L_->n;
  }

  // The whole system (CHOLMOD_A), or one triangular factor (CHOLMOD_L, CHOLMOD_Lt).
  void solve(System sys, Eigen::MatrixXd& X) override
  {
    cholmod_dense B;
    B.nrow = std::size_t(X.rows());
    B.ncol = std::size_t(X.cols());
    B.nzmax = B.nrow * B.ncol;
    B.d = B.nrow;
    B.x = X.data();
    B.z = nullptr;
    B.xtype = CHOLMOD_REAL;
    B.dtype = CHOLMOD_DOUBLE;
    const int which = sys == System::whole ? CHOLMOD_A : sys == System::lower_factor ? CHOLMOD_L : CHOLMOD_Lt;
    cholmod_dense* Y = cholmod_solve(which, L_, &B, &c_);
    if(!Y) throw Numerical_failure("the sparse triangular solve of the QuadCover system failed");
    X = Eigen::Map<const Eigen::MatrixXd>(static_cast<const double*>(Y->x), X.rows(), X.cols());
    cholmod_free_dense(&Y, &c_);
  }

private:
  static cholmod_sparse view(Sparse_matrix& H) { return cholmod_lower_view(H, CHOLMOD_REAL); }

  cholmod_common c_;
  cholmod_factor* L_ = nullptr;
};
#endif

/// Whether the package is built with CHOLMOD.
constexpr bool cholmod_built_in()
{
#ifdef CGAL_QUAD_COVER_USE_CHOLMOD
  return true;
#else
  return false;
#endif
}

/// CHOLMOD's factor, or null when the package is built without it.
inline std::unique_ptr<External_factor> make_cholmod_factor()
{
#ifdef CGAL_QUAD_COVER_USE_CHOLMOD
  return std::make_unique<Cholmod_factor>();
#else
  return nullptr;
#endif
}

// The factor of one block (the whole matrix, or the u block of a decoupled system), in the
// order `order_` (new position -> unknown), the trailing unknowns last.
class Block_factor
{
public:
  explicit Block_factor(bool cholmod)
  {
    if(cholmod) cholmod_ = make_cholmod_factor();
  }

  /// With `block` = 2, the unknowns come in pairs (2k, 2k + 1) coupled to the same neighbours
  /// (a complex unknown as two real ones): the order is computed on the graph of the pairs and
  /// keeps each pair together, which orders a graph of half the size.
  bool factorize(const Sparse_matrix& H, const std::vector<int>& trailing, bool same_pattern, int block = 1)
  {
    const int n = int(H.rows());
    if(!same_pattern || int(order_.size()) != n)
    {
      trailing_ = int(trailing.size());
      own_order_ = trailing_ > 0 || !uses_cholmod() || block > 1; // CHOLMOD orders by itself when nothing trails
      std::vector<int> fill(static_cast<std::size_t>(n), 0);
      if(block > 1) fill = block_order(H, block);
      else if(own_order_) fill = fill_reducing_order(H);
      else std::iota(fill.begin(), fill.end(), 0);
      std::vector<char> last(std::size_t(n), 0);
      for(int k : trailing) last[std::size_t(k)] = 1;
      order_.clear();
      for(int k : fill)
        if(!last[std::size_t(k)]) order_.push_back(k);
      for(int k : trailing) order_.push_back(k);
      position_.assign(std::size_t(n), 0);
      for(int i = 0; i < n; ++i) position_[std::size_t(order_[std::size_t(i)])] = i;
    }
    permuted(H);
    if(cholmod_) return cholmod_->factorize(P_, same_pattern, own_order_);
    if(!same_pattern) ldlt_.analyzePattern(P_);
    ldlt_.factorize(P_);
    return ldlt_.info() == Eigen::Success;
  }

  Eigen::MatrixXd solve(const Eigen::MatrixXd& B, bool leading)
  {
    Eigen::MatrixXd Z(B.rows(), B.cols());
    for(Eigen::Index i = 0; i < B.rows(); ++i) Z.row(i) = B.row(order_[std::size_t(i)]);
    const Eigen::Index head = B.rows() - trailing_;
    if(cholmod_)
    {
      if(!leading || trailing_ == 0) cholmod_->solve(External_factor::System::whole, Z);
      else
      {
        Z.bottomRows(trailing_).setZero();
        cholmod_->solve(External_factor::System::lower_factor, Z);
        Z.bottomRows(trailing_).setZero();
        cholmod_->solve(External_factor::System::upper_factor, Z);
      }
    }
    else if(!leading) Z = ldlt_.solve(Z);
    else
    {
      Z.bottomRows(trailing_).setZero();
      ldlt_.matrixL().solveInPlace(Z);
      Z.bottomRows(trailing_).setZero();
      Z.topRows(head) = ldlt_.vectorD().head(head).asDiagonal().inverse() * Z.topRows(head);
      ldlt_.matrixU().solveInPlace(Z);
    }
    Eigen::MatrixXd X(B.rows(), B.cols());
    for(Eigen::Index i = 0; i < B.rows(); ++i) X.row(order_[std::size_t(i)]) = Z.row(i);
    if(leading)
      for(Eigen::Index i = head; i < B.rows(); ++i) X.row(order_[std::size_t(i)]).setZero();
    return X;
  }

private:
  bool uses_cholmod() const { return bool(cholmod_); }

  std::vector<int> fill_reducing_order(const Sparse_matrix& H)
  {
    if(cholmod_)
    {
      Sparse_matrix lower = H.triangularView<Eigen::Lower>();
      lower.makeCompressed();
      return cholmod_->ordering(lower);
    }
    Eigen::AMDOrdering<int> amd;
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> pinv;
    amd(H, pinv); // pinv.indices()[new] = old
    return std::vector<int>(pinv.indices().data(), pinv.indices().data() + pinv.size());
  }

  // The fill-reducing order of the graph of the blocks of H, each block expanded in place.
  std::vector<int> block_order(const Sparse_matrix& H, int block)
  {
    std::vector<Eigen::Triplet<double>> T;
    T.reserve(std::size_t(H.nonZeros()) / std::size_t(block * block) + std::size_t(H.rows()));
    for(int c = 0; c < H.outerSize(); ++c)
      for(Sparse_matrix::InnerIterator it(H, c); it; ++it)
        if(it.row() % block == 0 && it.col() % block == 0) T.emplace_back(it.row() / block, it.col() / block, 1.0);
    Sparse_matrix Q(H.rows() / block, H.cols() / block);
    Q.setFromTriplets(T.begin(), T.end());
    std::vector<int> out;
    out.reserve(std::size_t(H.rows()));
    for(int k : fill_reducing_order(Q))
      for(int r = 0; r < block; ++r) out.push_back(block * k + r);
    return out;
  }

  // P_ = the lower triangle of H in the new order.
  void permuted(const Sparse_matrix& H)
  {
    if(!own_order_) // the identity: a copy of the lower triangle
    {
      P_ = H.triangularView<Eigen::Lower>();
      P_.makeCompressed();
      return;
    }
    std::vector<Eigen::Triplet<double>> T;
    T.reserve(std::size_t(H.nonZeros()) / 2 + std::size_t(H.rows()));
    for(int c = 0; c < H.outerSize(); ++c)
      for(Sparse_matrix::InnerIterator it(H, c); it; ++it)
      {
        const int i = position_[std::size_t(it.row())], j = position_[std::size_t(it.col())];
        if(i >= j) T.emplace_back(i, j, it.value());
      }
    P_.resize(H.rows(), H.cols());
    P_.setFromTriplets(T.begin(), T.end());
    P_.makeCompressed();
  }

  std::vector<int> order_, position_;
  int trailing_ = 0;
  bool own_order_ = true;
  Sparse_matrix P_;
  Eigen::SimplicialLDLT<Sparse_matrix, Eigen::Lower, Eigen::NaturalOrdering<int>> ldlt_;
  std::unique_ptr<External_factor> cholmod_; // null: Eigen's LDLT
};

class Spd_solver
{
public:
  /// `cholmod`: use CHOLMOD (Invalid_input if the package was built without it).
  explicit Spd_solver(bool cholmod) : block_(cholmod)
  {
    if(cholmod && !cholmod_available())
      throw Invalid_input("the CHOLMOD solver was asked for, but the package was built without SuiteSparse");
  }

  static bool cholmod_available() { return cholmod_built_in(); }

  /// Factorizes H, with the unknowns `trailing` ordered last (see `solve_leading()`). With
  /// `half` > 0, H = diag(B, B) with B of size `half`, and only B is factorized (the trailing
  /// unknowns of B are those of `trailing` below `half`). With `same_pattern`, H has the
  /// sparsity of the previous call and the same trailing set: the symbolic analysis is reused.
  /// With `block` = 2 (and `half` = 0), the unknowns are pairs (see Block_factor::factorize()).
  bool factorize(const Sparse_matrix& H, int half, bool same_pattern, const std::vector<int>& trailing, int block = 1)
  {
    half_ = half;
    if(half == 0) return block_.factorize(H, trailing, same_pattern, block);
    std::vector<int> t;
    for(int k : trailing)
      if(k < half) t.push_back(k);
    const Sparse_matrix B = H.topLeftCorner(half, half);
    return block_.factorize(B, t, same_pattern);
  }

  /// H⁻¹ b.
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const { return apply(b, false); }
  /// H⁻¹ B, several right-hand sides at once.
  Eigen::MatrixXd solve(const Eigen::MatrixXd& B) const { return apply(B, false); }
  /// The solution of the system with the trailing unknowns removed (their rows and columns of
  /// H): the trailing entries of `b` are ignored and those of the result are 0.
  Eigen::VectorXd solve_leading(const Eigen::VectorXd& b) const { return apply(b, true); }

private:
  Eigen::MatrixXd apply(const Eigen::MatrixXd& B, bool leading) const
  {
    if(half_ == 0) return block_.solve(B, leading);
    Eigen::MatrixXd X(B.rows(), B.cols());
    X.topRows(half_) = block_.solve(B.topRows(half_), leading);
    X.bottomRows(half_) = block_.solve(B.bottomRows(half_), leading);
    return X;
  }

  int half_ = 0;
  mutable Block_factor block_; // CHOLMOD's solves update its workspace
};

/// Whether the choice `s` means CHOLMOD.
inline bool use_cholmod(Linear_solver s)
{
  return s == Linear_solver::cholmod || (s == Linear_solver::automatic && Spd_solver::cholmod_available());
}

/// The solver of the named parameter `parameters::linear_solver()` of `np` (default automatic).
template <class NP>
bool use_cholmod(const NP& np)
{
  return use_cholmod(CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::linear_solver),
                                                        Linear_solver::automatic));
}

} // inline namespace with_cholmod / without_cholmod
} // namespace internal
} // namespace Quad_cover
} // namespace CGAL

#endif
