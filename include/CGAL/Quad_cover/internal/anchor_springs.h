// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_INTERNAL_ANCHOR_SPRINGS_H
#define CGAL_QUAD_COVER_INTERNAL_ANCHOR_SPRINGS_H

// The translation of the map (DESIGN §3.1). The energy does not change when a connected
// component's map is translated by t (its paths' translations d -> d + (I − J^r) t), so the
// first pass needs one fixed point per component: its anchor (anchor_vertices() in unknowns.h).
// A spring w |a|² holds the anchor's u and v at 0, with w their diagonal entry in H. In the
// first pass that is an exact choice of the translation (the energy's minimizers differ by
// translations, and the spring picks the one with the anchor at 0, whatever its weight), and the
// system is as well conditioned as with a pinned vertex.
//
// Once the integer unknowns F are rounded (the gaps, the feature iso-lines, the cone positions),
// they fix the translation themselves, and a vertex held at its first-pass place would hold the
// map against a shift of the grid of up to half a cell and fold the triangles around it. The
// rounded pass therefore takes the springs out again (release()): with A the system without F,
// U the anchors' unknowns and W their weights, Woodbury's identity gives
//   (A − U W Uᵀ)⁻¹ b = y + Z (W⁻¹ − UᵀZ)⁻¹ Uᵀ y,   y = A⁻¹ b,  Z = A⁻¹ U,
// with one small block per connected piece of A (a component, or its u and v halves when they
// do not mix). Where the rounded system still leaves the translation free (translations only,
// with symmetry order 1, and no feature), W⁻¹ − UᵀZ is singular in that direction (exactly so in
// exact arithmetic: it maps W Uᵀ N to 0 for the translation N), and the spring stays there.

#include <CGAL/Quad_cover/internal/unknowns.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <algorithm>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Quad_cover {
namespace internal {

class Anchor_springs
{
public:
  Anchor_springs() = default;

  /// `forms`: the u and v forms of every anchor (a plain unknown, or, for a scalar eliminated by
  /// a feature, a form over integer unknowns only).
  explicit Anchor_springs(std::vector<Form> forms) : forms_(std::move(forms)) {}

  /// Appends the springs to the triplets `T`, each with the weight of its largest entry in
  /// `diagonal` (H's diagonal without them).
  void add(std::vector<Eigen::Triplet<double>>& T, const Eigen::VectorXd& diagonal)
  {
    weight_.clear();
    for(const Form& a : forms_)
    {
      double d = 0;
      for(const auto& t : a) d = (std::max)(d, diagonal[t.first]);
      const double w = d > 0 ? d : 1.0;
      weight_.push_back(w);
      for(const auto& p : a)
        for(const auto& q : a) T.emplace_back(p.first, q.first, w * p.second * q.second);
    }
  }

  /// After a factorization of H (with `add()`'s springs): the pieces of the system without the
  /// integer unknowns `fixed`, Z by two solves with its leading block (`solve_leading`), and per
  /// piece the pseudo-inverse of W⁻¹ − UᵀZ.
  template <class LeadingSolve>
  void prepare(const Eigen::SparseMatrix<double>& H, const std::vector<int>& fixed, LeadingSolve&& solve_leading)
  {
    const int n = int(H.rows());
    spring_.clear();
    piece_.clear();
    piece_of_root_.clear();
    pieces_.clear();
    std::vector<char> in_f(std::size_t(n), 0);
    for(int k : fixed) in_f[std::size_t(k)] = 1;
    for(std::size_t i = 0; i < forms_.size(); ++i)
      if(forms_[i].size() == 1 && !in_f[std::size_t(forms_[i][0].first)])
        spring_.push_back({forms_[i][0].first, int(i % 2), weight_[i] * forms_[i][0].second * forms_[i][0].second});
    if(spring_.empty() || fixed.empty()) return;
    // the pieces: union-find over the pattern of H without F
    std::vector<int> parent(static_cast<std::size_t>(n));
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](int x) {
      while(parent[std::size_t(x)] != x) x = parent[std::size_t(x)] = parent[std::size_t(parent[std::size_t(x)])];
      return x;
    };
    for(int j = 0; j < H.outerSize(); ++j)
      for(Eigen::SparseMatrix<double>::InnerIterator it(H, j); it; ++it)
        if(!in_f[std::size_t(it.row())] && !in_f[std::size_t(j)]) parent[std::size_t(find(int(it.row())))] = find(j);
    piece_.resize(std::size_t(n));
    for(int x = 0; x < n; ++x) piece_[std::size_t(x)] = in_f[std::size_t(x)] ? -1 : find(x);
    for(int c = 0; c < 2; ++c)
    {
      Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
      for(const Spring& sp : spring_)
        if(sp.coordinate == c) e[sp.unknown] = 1;
      z_[c] = solve_leading(e);
    }
    // per piece, its springs (one component's u and v at most, one of each coordinate)
    piece_of_root_.assign(std::size_t(n), -1);
    for(std::size_t i = 0; i < spring_.size(); ++i)
    {
      const int p = piece_[std::size_t(spring_[i].unknown)];
      int& k = piece_of_root_[std::size_t(p)];
      if(k < 0) { k = int(pieces_.size()); pieces_.push_back(Piece{{}, Eigen::MatrixXd(), false}); }
      pieces_[std::size_t(k)].springs.push_back(i);
    }
    for(Piece& P : pieces_)
    {
      const int m = int(P.springs.size());
      if(m > 2 || (m == 2 && spring_[P.springs[0]].coordinate == spring_[P.springs[1]].coordinate)) continue; // not one anchor's
      Eigen::MatrixXd M(m, m);
      double scale = 0;
      for(int i = 0; i < m; ++i)
      {
        const Spring& si = spring_[P.springs[std::size_t(i)]];
        scale = (std::max)(scale, 1 / si.weight);
        for(int j = 0; j < m; ++j) // (UᵀZ)_ij = (A⁻¹ e_j)_i: z_ of j's coordinate, on this piece
          M(i, j) = (i == j ? 1 / si.weight : 0.0) - z_[spring_[P.springs[std::size_t(j)]].coordinate][si.unknown];
      }
      // the pseudo-inverse, without the directions where M vanishes (the translation is free there)
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (M + M.transpose()));
      P.inverse = Eigen::MatrixXd::Zero(m, m);
      P.full = true;
      for(int i = 0; i < m; ++i)
        if(es.eigenvalues()[i] > 1e-6 * scale)
          P.inverse += es.eigenvectors().col(i) * es.eigenvectors().col(i).transpose() / es.eigenvalues()[i];
        else
          P.full = false;
    }
  }

  /// The rounded pass's solution `y` of the system with the springs, made the solution without
  /// them where the rounded system fixes the translation (see above).
  void release(Eigen::VectorXd& y) const
  {
    if(pieces_.empty()) return;
    std::vector<Eigen::Vector2d> amount(pieces_.size(), Eigen::Vector2d::Zero()); // of z_[0] and z_[1]
    for(std::size_t k = 0; k < pieces_.size(); ++k)
    {
      const Piece& P = pieces_[k];
      if(P.inverse.size() == 0) continue;
      Eigen::VectorXd r(P.springs.size());
      for(std::size_t i = 0; i < P.springs.size(); ++i) r[Eigen::Index(i)] = y[spring_[P.springs[i]].unknown];
      const Eigen::VectorXd d = P.inverse * r;
      for(std::size_t i = 0; i < P.springs.size(); ++i) amount[k][spring_[P.springs[i]].coordinate] = d[Eigen::Index(i)];
    }
    for(Eigen::Index x = 0; x < y.size(); ++x)
    {
      const int p = piece_[std::size_t(x)];
      if(p < 0 || piece_of_root_[std::size_t(p)] < 0) continue;
      const Eigen::Vector2d& t = amount[std::size_t(piece_of_root_[std::size_t(p)])];
      y[x] += t[0] * z_[0][x] + t[1] * z_[1][x];
    }
  }

  /// The anchors' unknowns that stay where the springs hold them: those of a piece where the
  /// rounded integers leave the translation free (and all of them when nothing is rounded). The
  /// fold-over removal does not move them: there its energy does not fix the translation either.
  std::vector<int> held_unknowns() const
  {
    std::vector<int> held;
    for(const Spring& sp : spring_)
    {
      const int k = piece_.empty() ? -1 : piece_of_root_[std::size_t(piece_[std::size_t(sp.unknown)])];
      if(k < 0 || !pieces_[std::size_t(k)].full) held.push_back(sp.unknown);
    }
    return held;
  }

private:
  struct Spring
  {
    int unknown;    // a plain unknown (not an integer one)
    int coordinate; // 0: u, 1: v
    double weight;
  };

  std::vector<Form> forms_;     // per anchor: its u form, then its v form
  std::vector<double> weight_;  // per form
  std::vector<Spring> spring_;  // the springs on unknowns free in the rounded pass
  struct Piece
  {
    std::vector<std::size_t> springs; // its springs
    Eigen::MatrixXd inverse;          // (W⁻¹ − UᵀZ)⁺ on its springs (empty: left with its springs)
    bool full;                        // no direction left free
  };

  std::vector<int> piece_;      // per unknown: its piece (a representative), -1 in F; empty: nothing to release
  std::vector<int> piece_of_root_; // per piece representative: its index in pieces_, or -1
  std::vector<Piece> pieces_;   // the pieces with springs
  Eigen::VectorXd z_[2];        // A⁻¹ Σ e over the springs of u (0) and of v (1)
};

} // namespace internal
} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_INTERNAL_ANCHOR_SPRINGS_H
