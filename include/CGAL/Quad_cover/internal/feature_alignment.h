// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_INTERNAL_FEATURE_ALIGNMENT_H
#define CGAL_QUAD_COVER_INTERNAL_FEATURE_ALIGNMENT_H

// Feature edges on iso-lines. A feature edge (a, b) seen from its face f is along one of the
// frame's directions there, so one coordinate c of the map must be the same at both corners in
// f's chart: w_c(f, a) = w_c(f, b). A wedge's coordinate is ±(one scalar of its vertex's
// reference wedge) plus integral terms in the interface unknowns (seamless_layout.h), so each
// such equation relates two vertex scalars:
//   σ_a y_a + F_a = σ_b y_b + F_b     (σ = ±1, F integral forms over the interface scalars).
// The equations are solved by a union-find over the vertex scalars whose labels are these
// affine relations, y_x = σ_x y_root + Φ_x: every scalar of a curve is eliminated in favour of
// its class's root, which becomes an integer unknown (the curve's iso-line), or of the constant
// 0 (a cone with an integer position: the class is then on an integer line already). An
// equation between two scalars of one class closes a loop: it is a relation among the interface
// scalars, eliminated with the loop relations (the cut paths' translations across
// a closed curve), or, where the loop flips the coordinate's sign, it cannot hold on integers and
// the edge is left unaligned (counted). So is the less aligned of two feature edges of one face
// (gives_way()).

#include <CGAL/Quad_cover/internal/halfedge_arrays.h>
#include <CGAL/Quad_cover/internal/seamless_layout.h>

#include <Eigen/Core>

#include <algorithm>
#include <utility>
#include <vector>

namespace CGAL {
namespace Quad_cover {
namespace internal {

using Raw_form = std::vector<std::pair<int, double>>; // over the raw scalar interface unknowns 2 var + k

/// a + s b, like terms merged, zeros dropped.
inline Raw_form combine_forms(const Raw_form& a, double s, const Raw_form& b)
{
  Raw_form out = a;
  for(const auto& t : b) out.emplace_back(t.first, s * t.second);
  std::sort(out.begin(), out.end());
  Raw_form merged;
  for(const auto& t : out)
    if(!merged.empty() && merged.back().first == t.first) merged.back().second += t.second;
    else merged.push_back(t);
  merged.erase(std::remove_if(merged.begin(), merged.end(), [](const auto& t) { return t.second == 0; }), merged.end());
  return merged;
}

/// One aligned feature edge: its corner wedges in one face and the coordinate that is constant.
struct Feature_constraint
{
  int wedge_a, wedge_b, c;
};

/// The affine union-find over the vertex scalars (node 2v + c) and the constant 0 (node 2 nv).
class Feature_alignment
{
public:
  struct Label { int root; int sign; Raw_form offset; }; // y = sign · y_root + offset

  Feature_alignment() = default;
  Feature_alignment(int nv, const std::vector<char>& has_scalars)
    : zero_(2 * nv), parent_(2 * nv + 1), sign_(2 * nv + 1, 1), offset_(2 * nv + 1), size_(2 * nv + 1, 1),
      touched_(2 * nv + 1, 0), has_scalars_(has_scalars)
  {
    for(int x = 0; x <= zero_; ++x) parent_[x] = x;
  }

  bool any() const { return !constraints.empty(); }
  int zero() const { return zero_; }

  /// The root of x and y_x = sign · y_root + offset.
  Label find(int x)
  {
    if(parent_[x] == x) return {x, 1, Raw_form()};
    const Label p = find(parent_[x]);
    offset_[x] = combine_forms(offset_[x], sign_[x], p.offset); // y_x = σ_x (σ_p y_r + Φ_p) + Φ_x
    sign_[x] *= p.sign;
    parent_[x] = p.root;
    return {p.root, sign_[x], offset_[x]};
  }

  /// Whether node x (a vertex scalar) is eliminated, i.e. its class has another root.
  bool eliminated(int x) { return touched_[x] && find(x).root != x; }
  /// Whether node x is the root of a class of aligned scalars (an integer unknown).
  bool is_root(int x) { return touched_[x] && x != zero_ && find(x).root == x; }

  /// The node and sign of coordinate c of wedge `w` and its integral offset F.
  std::pair<int, int> scalar_of(const Wedge& w, int c, Raw_form& F) const
  {
    F.clear();
    for(const Term& t : w.terms)
      for(int k = 0; k < 2; ++k)
        if(t.M(c, k) != 0) F.emplace_back(2 * t.var + k, t.M(c, k));
    F = combine_forms(F, 0, Raw_form());
    if(!has_scalars_[w.vertex]) return {zero_, 1};
    const Mat2 R = rotation(w.rho);
    for(int k = 0; k < 2; ++k)
      if(R(c, k) != 0) return {2 * w.vertex + k, int(R(c, k))};
    return {zero_, 1};
  }

  /// Adds the equation of `e`; returns a relation among the interface scalars to eliminate (empty
  /// if none), or false if the edge cannot be aligned.
  bool add(const Seamless_layout& L, const Feature_constraint& e, Raw_form& relation)
  {
    relation.clear();
    Raw_form Fa, Fb;
    const auto [a, sa] = scalar_of(L.wedges[std::size_t(e.wedge_a)], e.c, Fa);
    const auto [b, sb] = scalar_of(L.wedges[std::size_t(e.wedge_b)], e.c, Fb);
    const Label A = find(a), B = find(b);
    // A_ y_ra = B_ y_rb + G
    const int ka = sa * A.sign, kb = sb * B.sign;
    const Raw_form G = combine_forms(combine_forms(combine_forms(Fb, sb, B.offset), -1, Fa), -sa, A.offset);
    if(A.root == B.root)
    {
      if(ka != kb && A.root != zero_) return false; // 2 y_r = ±G: not on integers
      relation = G;                                  // (the root's terms cancel, or y_0 = 0)
    }
    else if(B.root == zero_ || (A.root != zero_ && size_[A.root] <= size_[B.root]))
      link(A.root, B.root, ka * kb, combine_forms(Raw_form(), ka, G)); // y_ra = ka kb y_rb + ka G
    else
      link(B.root, A.root, ka * kb, combine_forms(Raw_form(), -kb, G)); // y_rb = ka kb y_ra − kb G
    touched_[a] = touched_[b] = touched_[A.root] = touched_[B.root] = 1;
    constraints.push_back(e);
    return true;
  }

  std::vector<Feature_constraint> constraints; ///< the aligned edges
  std::size_t unaligned = 0;                   ///< edges whose equation contradicts the others

private:
  void link(int child, int root, int sign, Raw_form offset)
  {
    parent_[child] = root;
    sign_[child] = sign;
    offset_[child] = std::move(offset);
    size_[root] += size_[child];
  }

  int zero_ = 0;
  std::vector<int> parent_, sign_;
  std::vector<Raw_form> offset_;
  std::vector<int> size_;
  std::vector<char> touched_;
  std::vector<char> has_scalars_; // per vertex: its reference wedge is an unknown
};

/// Whether feature halfedge h gives way in one of its faces to another, better aligned feature
/// edge there (`alignment(g)`: 1 along an axis of face(g)'s frame, 0 at 45°; ties to the first
/// halfedge): always if both have the same constant coordinate (`coordinate(g)`: they would be on
/// one iso-line, and the face flat), else if h is more than about 16° off its frame (alignment
/// below 1/2: the face would be sheared into a right-angled corner). The two edges at a right
/// angle of a box's corner face are both kept.
template <class Coordinate, class Alignment>
bool gives_way(const Halfedge_arrays& M, const std::vector<char>& feature, int h, const Coordinate& coordinate,
               const Alignment& alignment)
{
  for(int side : {h, M.opposite[h]})
  {
    if(M.is_border(side)) continue;
    const double a = alignment(side);
    for(int g : {M.next[side], M.prev(side)})
      if(feature[std::size_t(g)] && (alignment(g) > a || (alignment(g) == a && g < side)) &&
         (coordinate(g) == coordinate(side) || a < 0.5))
        return true;
  }
  return false;
}

/// The alignment of the feature edges `feature` (per halfedge) in the layout `L`, each seen from
/// a face; `coordinate(h)`: the coordinate (0: u, 1: v) constant along halfedge h in its face's
/// chart; `alignment(h)`: see gives_way(). The loop relations it finds are appended to
/// `L.relations`.
template <class Coordinate, class Alignment>
Feature_alignment align_features(const Halfedge_arrays& M, Seamless_layout& L, const std::vector<char>& has_scalars,
                                 const std::vector<char>& feature, const Coordinate& coordinate, const Alignment& alignment)
{
  Feature_alignment A(M.nv, has_scalars);
  if(feature.empty()) return A;
  std::vector<Eigen::RowVectorXd> rows;
  const int ns = int(L.relations.cols());
  Raw_form relation;
  for(int h = 0; h < M.nh; ++h)
  {
    if(!feature[std::size_t(h)] || M.is_border(h)) continue;
    const int o = M.opposite[h];
    if(!M.is_border(o) && o < h) continue; // once per edge
    const Feature_constraint e{L.wedge_of[M.prev(h)], L.wedge_of[h], coordinate(h)};
    if(gives_way(M, feature, h, coordinate, alignment) || !A.add(L, e, relation)) { ++A.unaligned; continue; }
    if(relation.empty()) continue;
    Eigen::RowVectorXd r = Eigen::RowVectorXd::Zero(ns);
    for(const auto& t : relation) r[t.first] += t.second;
    rows.push_back(r);
  }
  const int m = int(L.relations.rows());
  L.relations.conservativeResize(m + int(rows.size()), ns);
  for(std::size_t i = 0; i < rows.size(); ++i) L.relations.row(m + int(i)) = rows[i];
  return A;
}

} // namespace internal
} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_INTERNAL_FEATURE_ALIGNMENT_H
