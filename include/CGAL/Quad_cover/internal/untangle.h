// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_INTERNAL_UNTANGLE_H
#define CGAL_QUAD_COVER_INTERNAL_UNTANGLE_H

// Fold-over removal (untangling) of a map that is linear in a vector of unknowns y, after
// Garanzha, Kaporin, Kudryavtseva, Protais, Ray, Sokolov, "Foldover-free maps in 50 lines of
// code" (ACM TOG 40(4), 2021). Every element is a triangle whose three (u, v) corners are linear
// in y; its Jacobian J (relative to a reference triangle: J = I is the ideal) enters
//   f_ε(J) = ((1 − θ) tr(JᵀJ) + θ (det²J + 1)) / χ(det J, ε),  χ(D, ε) = (D + √(ε² + D²)) / 2,
// which is finite for every J when ε > 0 and grows without bound on inverted elements as ε → 0.
// F_ε = Σ_e w_e f_ε(J_e) is minimised by projected Newton steps (each element Hessian made
// positive semi-definite in J-space) with ε decreasing by the paper's rule (its eq. 7 and
// Algorithm 1: σ = max(1 − E/E_prev, 0.1), μ = (1 − σ) χ(D_min, ε), ε = 2 √(μ (μ − D_min))).
//
// Only unknowns near inverted elements move: the free set is the vertices within a few rings of
// them (grown when that is not enough), so that the cost follows the size of the folded regions,
// not of the mesh. Unknowns that are not attached to a vertex (translations of the transitions,
// cone positions) never move, which keeps the map seamless with its integer gaps.

#include <CGAL/Quad_cover/errors.h>
#include <CGAL/Quad_cover/internal/sparse_solver.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace Quad_cover {
namespace internal {

/// A 2-vector linear in the unknowns: Σ_j y_j a_j.
using Linear_point = std::vector<std::pair<int, Eigen::Vector2d>>;

/// One element of the untangling energy: the triangle (c_0, c_1, c_2) of (u, v) corners, with
/// J = [c_0 c_1 c_2] B (2×2) and weight w (the area of its reference triangle). It is inverted
/// when (c_0, c_1, c_2) is not a counter-clockwise triangle (exact predicate).
struct Untangle_element
{
  std::array<Linear_point, 3> corner;
  Eigen::Matrix<double, 3, 2> B;
  double weight = 0;
  std::vector<int> vertices; // the mesh vertices it touches (for growing the free region)
};

/// B of an element whose reference triangle is (r_0, r_1, r_2) (counter-clockwise), and its area.
inline std::pair<Eigen::Matrix<double, 3, 2>, double> reference_triangle(const Eigen::Vector2d& r0, const Eigen::Vector2d& r1,
                                                                          const Eigen::Vector2d& r2)
{
  Eigen::Matrix2d R;
  R.col(0) = r1 - r0;
  R.col(1) = r2 - r0;
  Eigen::Matrix<double, 3, 2> E;
  E << -1, -1, 1, 0, 0, 1;
  return {E * R.inverse(), 0.5 * R.determinant()};
}

/// f_ε at vec(J) = x (row-major J), and optionally its gradient and its Hessian projected on the
/// positive semi-definite matrices (the projected Newton step), all in vec(J).
///
/// f_ε depends on J through I = |J|² and D = det J only: f = A q with A = (1 − θ) I + θ (D² + 1)
/// and q = 1 / χ(D, ε) = 2 (r − D) / ε², r = √(ε² + D²), so that q' = −q / r and q'' = 2 / r³. With
/// g = ∂D/∂x (the cofactor of J) and H_D = ∂²D/∂x²,
///   ∇f = 2 f_I x + f_D g,
///   ∇²f = 2 f_I Id + f_D H_D + 2 f_ID (x gᵀ + g xᵀ) + f_DD g gᵀ   (f_II = 0).
/// H_D is +1 on the conformal Jacobians S⁺ = {(a, b, −b, a)} and −1 on S⁻ = {(a, b, b, −a)}; with
/// x = p + m (p ∈ S⁺, m ∈ S⁻), g = p − m. So the directions of S⁺ orthogonal to p and of S⁻
/// orthogonal to m are eigenvectors (eigenvalues 2 f_I ± f_D), and on span(p, m) the Hessian is a
/// 2×2 matrix: the projection is exact, in closed form (the invariant form of Smith, de Goes and
/// Kim, "Analytic eigensystems for isotropic distortion energies", ACM TOG 38(1), 2019).
template <typename Vec4, typename Mat4 = Eigen::Matrix<double, 4, 4>>
double untangle_energy(const Vec4& x, double eps, double theta, Vec4* grad = nullptr, Mat4* hess = nullptr)
{
  const double d = x[0] * x[3] - x[1] * x[2];
  const double r = std::sqrt(eps * eps + d * d);
  const double q = d > 0 ? 2 / (d + r) : 2 * (r - d) / (eps * eps); // 1 / χ, no cancellation
  const double A = (1 - theta) * x.squaredNorm() + theta * (1 + d * d);
  const double f = A * q;
  if(!grad) return f;
  const double q1 = -q / r, q2 = 2 / (r * r * r);
  const double f_I = (1 - theta) * q, f_D = 2 * theta * d * q + A * q1;
  const Vec4 g(x[3], -x[2], -x[1], x[0]);
  *grad = 2 * f_I * x + f_D * g;
  if(!hess) return f;
  const double f_ID = (1 - theta) * q1, f_DD = 2 * theta * q + 4 * theta * d * q1 + A * q2;
  // orthonormal bases (s1, s2) of S⁺ and (t1, t2) of S⁻, turned so that p ∥ s1 and m ∥ t1
  const double h = std::sqrt(0.5);
  double pa = h * (x[0] + x[3]), pb = h * (x[1] - x[2]), ma = h * (x[0] - x[3]), mb = h * (x[1] + x[2]);
  const double np = std::hypot(pa, pb), nm = std::hypot(ma, mb);
  if(np > 0) { pa /= np; pb /= np; } else { pa = 1; pb = 0; }
  if(nm > 0) { ma /= nm; mb /= nm; } else { ma = 1; mb = 0; }
  const Vec4 s1 = h * Vec4(pa, pb, -pb, pa), s2 = h * Vec4(-pb, pa, -pa, -pb);
  const Vec4 t1 = h * Vec4(ma, mb, mb, -ma), t2 = h * Vec4(-mb, ma, ma, mb);
  // x = np s1 + nm t1, g = np s1 − nm t1: the Hessian on span(s1, t1)
  const double h11 = 2 * f_I + f_D + np * np * (4 * f_ID + f_DD);
  const double h22 = 2 * f_I - f_D + nm * nm * (f_DD - 4 * f_ID);
  const double h12 = -np * nm * f_DD;
  const double mean = 0.5 * (h11 + h22), half = 0.5 * (h11 - h22), rad = std::hypot(half, h12);
  const double phi = 0.5 * std::atan2(h12, half), c = std::cos(phi), s = std::sin(phi);
  const Vec4 v1 = c * s1 + s * t1, v2 = c * t1 - s * s1;
  const double l1 = (std::max)(mean + rad, 0.0), l2 = (std::max)(mean - rad, 0.0);
  const double l3 = (std::max)(2 * f_I + f_D, 0.0), l4 = (std::max)(2 * f_I - f_D, 0.0);
  *hess = l1 * v1 * v1.transpose() + l2 * v2 * v2.transpose() + l3 * s2 * s2.transpose() + l4 * t2 * t2.transpose();
  return f;
}

struct Untangle_options
{
  double theta = 1.0 / 128; // weight of the area term (the reference code's value)
  int rounds = 5;           // free regions tried, each twice as wide as the last
  double first_radius = 1;  // extent of the first free region around the inverted elements, in grid cells
  int max_iterations = 60;  // ε steps per round
  int newton_steps = 2;     // Newton steps per ε
  double first_eps = 0.1;   // J is normalised (J = I is the ideal), and most of the map is untangled already
  double sigma_floor = 0.3; // the least relative decrease of ε per step
  int distortion_steps = 4; // ε steps once nothing is inverted, for distortion
  double relief_radius = 8; // extent of the distortion relief around the first inverted elements (0: none)
  int relief_steps = 2;     // its barrier steps (6 gave 1 % lower distortion at three times the cost)
  std::vector<int> relief_vertices; // more centres of the relief (those left by earlier runs)
  bool defer_relief = false;        // no relief when elements stay inverted: Untangle_result::deferred_relief
  int patience = 12;        // steps without fewer inverted elements before a region is given up
  double work_budget = 40;  // Newton steps over all movable unknowns, at most (the relief pass apart),
  double least_work = 2e6;  // but never less than this many unknowns over all Newton steps (small meshes)
  double relief_budget = 1; // the relief pass's Newton steps over all movable unknowns, at most (or least_work)
  bool cholmod = false;     // CHOLMOD for the regions of at least cholmod_min_unknowns, else Eigen's LDLT:
  // on the local regions (a few thousand unknowns) Eigen's simplicial LDLT was 25-35 % faster per
  // Newton step (plane_holes, nefertiti_lowres); at about 70,000 unknowns CHOLMOD was 8 % faster
  std::size_t cholmod_min_unknowns = 50000;
};

struct Untangle_result
{
  std::size_t inverted_before = 0, inverted_after = 0;
  double min_det_before = 0, min_det_after = 0; // smallest det J (J = I is the ideal)
  int rounds = 0, iterations = 0, newton_steps = 0;
  std::size_t free_vertices = 0; // in the widest region
  bool budget_spent = false;     // stopped by Untangle_options::work_budget
  std::vector<std::size_t> inverted; // the elements still inverted
  std::vector<int> deferred_relief; // the relief's centres, when it was left to a later run
};

class Untangler
{
public:
  /// `vertex_of_unknown[j]`: the vertex whose position unknown y_j is, or -1 for an unknown that
  /// must not move. `nv`: number of vertices.
  Untangler(std::vector<Untangle_element> elements, std::vector<int> vertex_of_unknown, int nv)
    : elements_(std::move(elements)), vertex_of_unknown_(std::move(vertex_of_unknown)), nv_(nv)
  {}

  std::size_t size() const { return elements_.size(); }

  /// Whether element e is inverted at y (exact orientation of its corners).
  bool inverted(std::size_t e, const Eigen::VectorXd& y) const
  {
    using EK = CGAL::Exact_predicates_inexact_constructions_kernel;
    Eigen::Vector2d c[3];
    for(int i = 0; i < 3; ++i) c[i] = value(elements_[e].corner[std::size_t(i)], y);
    return CGAL::orientation(EK::Point_2(c[0].x(), c[0].y()), EK::Point_2(c[1].x(), c[1].y()),
                             EK::Point_2(c[2].x(), c[2].y())) != CGAL::LEFT_TURN;
  }

  std::vector<std::size_t> inverted_elements(const Eigen::VectorXd& y) const
  {
    std::vector<std::size_t> out;
    for(std::size_t e = 0; e < elements_.size(); ++e)
      if(inverted(e, y)) out.push_back(e);
    return out;
  }

  /// The smallest det J over the elements (from the corners, no set-up needed).
  double min_det(const Eigen::VectorXd& y) const
  {
    double d = std::numeric_limits<double>::infinity();
    for(const Untangle_element& E : elements_)
    {
      Eigen::Matrix2d J = Eigen::Matrix2d::Zero();
      for(int i = 0; i < 3; ++i) J += value(E.corner[std::size_t(i)], y) * E.B.row(i);
      d = (std::min)(d, J.determinant());
    }
    return d;
  }

  /// Moves the free unknowns of y until no element is inverted, or the rounds are spent, then
  /// relieves the distortion around the first inverted vertices and `options.relief_vertices`.
  Untangle_result run(Eigen::VectorXd& y, const Untangle_options& options)
  {
    Untangle_result R;
    std::vector<std::size_t> bad = inverted_elements(y);
    R.inverted_before = bad.size();
    R.min_det_before = elements_.empty() ? 1 : min_det(y);
    if(bad.empty() && options.relief_vertices.empty()) // nothing to do: no set-up (most maps, and the largest meshes)
    {
      R.min_det_after = R.min_det_before;
      return R;
    }
    prepare();
    std::vector<int> centres = vertices_of(bad); // of the relief: the first inverted vertices, and those given
    centres.insert(centres.end(), options.relief_vertices.begin(), options.relief_vertices.end());
    // Rounds of wider regions while they lower the number of inverted elements; the best map
    // of all is kept (a round may pass through a worse one on its way).
    double radius = options.first_radius;
    Eigen::VectorXd best = y;
    std::size_t fewest = bad.size();
    movable_ = double(std::count_if(vertex_of_unknown_.begin(), vertex_of_unknown_.end(), [](int v) { return v >= 0; }));
    work_left_ = (std::max)(options.least_work, options.work_budget * movable_);
    for(int round = 0; round < options.rounds && !bad.empty(); ++round, radius *= 2)
    {
      const std::vector<int> region = grow(vertices_of(bad), radius);
      R.free_vertices = (std::max)(R.free_vertices, region.size());
      ++R.rounds;
      for(const std::vector<int>& part : components(region)) minimize(y, part, options, R);
      bad = inverted_elements(y);
      const bool progress = bad.size() < fewest;
      if(progress)
      {
        best = y;
        fewest = bad.size();
      }
      if(!progress || int(region.size()) >= nv_ || R.budget_spent) break; // wider regions do not help, or everything was free
    }
    y = best;
    work_left_ = std::numeric_limits<double>::infinity(); // the relief pass is bounded by its steps and region (relieve())
    if(options.relief_radius > 0 && !centres.empty())
    {
      if(options.defer_relief && fewest > 0) R.deferred_relief = std::move(centres);
      else relieve(y, centres, options, R);
    }
    R.inverted = inverted_elements(y);
    R.inverted_after = R.inverted.size();
    R.min_det_after = elements_.empty() ? 1 : min_det(y);
    return R;
  }

private:
  // The Jacobian terms of every element and the elements of every vertex, built when there is
  // something to untangle.
  void prepare()
  {
    terms_.resize(elements_.size());
    for(std::size_t e = 0; e < elements_.size(); ++e) terms_[e] = jacobian_terms(elements_[e]);
    // vertex -> elements
    first_.assign(std::size_t(nv_) + 1, 0);
    for(const auto& E : elements_)
      for(int v : E.vertices) ++first_[std::size_t(v) + 1];
    for(int v = 0; v < nv_; ++v) first_[std::size_t(v) + 1] += first_[std::size_t(v)];
    incident_.resize(first_.back());
    std::vector<std::size_t> fill(first_.begin(), first_.end() - 1);
    for(std::size_t e = 0; e < elements_.size(); ++e)
      for(int v : elements_[e].vertices) incident_[fill[std::size_t(v)]++] = e;
  }

  using Vec4 = Eigen::Matrix<double, 4, 1>;
  using Mat4 = Eigen::Matrix<double, 4, 4>;
  using Term = std::pair<int, Vec4>; // (unknown, ∂ vec(J) / ∂ y_j), vec row-major

  static Eigen::Vector2d value(const Linear_point& c, const Eigen::VectorXd& y)
  {
    Eigen::Vector2d x = Eigen::Vector2d::Zero();
    for(const auto& t : c) x += y[t.first] * t.second;
    return x;
  }

  // J = Σ_i c_i B_iᵀ, so ∂J/∂y_j = Σ_i a_ij B_iᵀ (an outer product per corner term).
  static std::vector<Term> jacobian_terms(const Untangle_element& E)
  {
    std::vector<Term> T;
    for(int i = 0; i < 3; ++i)
      for(const auto& t : E.corner[std::size_t(i)])
      {
        const Eigen::Matrix2d d = t.second * E.B.row(i);
        const Vec4 v(d(0, 0), d(0, 1), d(1, 0), d(1, 1));
        auto it = std::find_if(T.begin(), T.end(), [&](const Term& x) { return x.first == t.first; });
        if(it == T.end()) T.emplace_back(t.first, v);
        else it->second += v;
      }
    return T;
  }

  static double chi(double d, double eps)
  {
    const double r = std::sqrt(eps * eps + d * d);
    return d > 0 ? 0.5 * (d + r) : 0.5 * eps * eps / (r - d); // no cancellation for d < 0
  }

  Vec4 vec_jacobian(std::size_t e, const Eigen::VectorXd& y) const
  {
    Vec4 j = Vec4::Zero();
    for(const Term& t : terms_[e]) j += y[t.first] * t.second;
    return j;
  }

  // Distortion relief: the untangled regions are small (the fold is undone where it is), so the
  // map is squeezed there. A few barrier steps (ε tiny, nothing inverted in the energy, so that
  // nothing inverts) over a wider region around the first inverted elements spread that out.
  // The vertices of elements still inverted stay where they are.
  void relieve(Eigen::VectorXd& y, const std::vector<int>& seeds, const Untangle_options& o, Untangle_result& R) const
  {
    std::vector<char> stuck(std::size_t(nv_), 0);
    for(std::size_t e : inverted_elements(y))
      for(int v : elements_[e].vertices) stuck[std::size_t(v)] = 1;
    // On a mesh much finer than the grid, the disk of relief_radius cells holds a large part of
    // the mesh, and its steps would cost many factorizations of the mesh: the relief then keeps
    // to the nearest vertices its budget allows (grow() lists them by distance).
    std::vector<int> near = grow(seeds, o.relief_radius);
    const double steps = double((std::max)(1, o.relief_steps * o.newton_steps));
    const double per_vertex = (std::max)(1.0, movable_ / double((std::max)(1, nv_)));
    const double most = (std::max)(o.least_work, o.relief_budget * movable_) / (steps * per_vertex);
    if(double(near.size()) > most) near.resize(std::size_t(most));
    std::vector<int> region;
    for(int v : near)
      if(!stuck[std::size_t(v)]) region.push_back(v);
    Untangle_options relief = o;
    relief.first_eps = 1e-9;
    relief.max_iterations = o.relief_steps;
    relief.distortion_steps = o.relief_steps;
    for(const std::vector<int>& part : components(region)) minimize(y, part, relief, R);
  }

  // The vertices of the elements `E`, each once.
  std::vector<int> vertices_of(const std::vector<std::size_t>& E) const
  {
    std::vector<int> out;
    for(std::size_t e : E) out.insert(out.end(), elements_[e].vertices.begin(), elements_[e].vertices.end());
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  // The vertices within `radius` (in the frame metric: about `radius` grid cells) of the
  // vertices `seeds`, and at least two element-rings; each element is crossed in
  // √(2 · its reference area).
  std::vector<int> grow(const std::vector<int>& seeds, double radius) const
  {
    std::vector<double> dist(std::size_t(nv_), std::numeric_limits<double>::infinity());
    std::vector<int> ring(std::size_t(nv_), 0), out;
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    for(int v : seeds)
      if(dist[std::size_t(v)] > 0) { dist[std::size_t(v)] = 0; queue.emplace(0.0, v); }
    while(!queue.empty())
    {
      const auto [d, v] = queue.top();
      queue.pop();
      if(d > dist[std::size_t(v)]) continue;
      out.push_back(v);
      for(std::size_t k = first_[std::size_t(v)]; k < first_[std::size_t(v) + 1]; ++k)
      {
        const Untangle_element& E = elements_[incident_[k]];
        const double step = std::sqrt(2 * std::abs(E.weight)), nd = d + step;
        for(int w : E.vertices)
          if(nd < dist[std::size_t(w)] && (nd <= radius || ring[std::size_t(v)] < 2))
          {
            dist[std::size_t(w)] = nd;
            ring[std::size_t(w)] = ring[std::size_t(v)] + 1;
            queue.emplace(nd, w);
          }
      }
    }
    return out;
  }

  // The parts of `region` that share no element: each is untangled on its own.
  std::vector<std::vector<int>> components(const std::vector<int>& region) const
  {
    std::vector<int> part(std::size_t(nv_), -2);
    for(int v : region) part[std::size_t(v)] = -1;
    std::vector<std::vector<int>> out;
    for(int v0 : region)
    {
      if(part[std::size_t(v0)] != -1) continue;
      out.emplace_back(1, v0);
      part[std::size_t(v0)] = int(out.size()) - 1;
      for(std::size_t i = 0; i < out.back().size(); ++i)
      {
        const int v = out.back()[i];
        for(std::size_t k = first_[std::size_t(v)]; k < first_[std::size_t(v) + 1]; ++k)
          for(int w : elements_[incident_[k]].vertices)
            if(part[std::size_t(w)] == -1)
            {
              part[std::size_t(w)] = part[std::size_t(v0)];
              out.back().push_back(w);
            }
      }
    }
    return out;
  }


  // The free unknowns of `region`, the elements they touch, and the sparsity of their Hessian.
  struct Problem
  {
    std::vector<int> unknown;             // local -> global unknown
    std::vector<int> local;               // global -> local, or -1
    std::vector<std::size_t> active;      // elements with a free unknown
    std::vector<std::size_t> slot_begin;  // per active element: where its slots start (and the end)
    std::vector<int> slots;               // the value positions of its (a, b) term pairs in H, or -1
    Sparse_matrix H;
  };

  Problem setup(const std::vector<int>& region, const Eigen::VectorXd& y) const
  {
    Problem P;
    std::vector<char> in(std::size_t(nv_), 0);
    for(int v : region) in[std::size_t(v)] = 1;
    P.local.assign(std::size_t(y.size()), -1);
    for(Eigen::Index j = 0; j < y.size(); ++j)
    {
      const int v = vertex_of_unknown_[std::size_t(j)];
      if(v >= 0 && in[std::size_t(v)])
      {
        P.local[std::size_t(j)] = int(P.unknown.size());
        P.unknown.push_back(int(j));
      }
    }
    std::vector<char> seen(elements_.size(), 0);
    for(int v : region)
      for(std::size_t k = first_[std::size_t(v)]; k < first_[std::size_t(v) + 1]; ++k)
      {
        const std::size_t e = incident_[k];
        if(seen[e]) continue;
        seen[e] = 1;
        for(const Term& t : terms_[e])
          if(P.local[std::size_t(t.first)] >= 0) { P.active.push_back(e); break; }
      }
    std::sort(P.active.begin(), P.active.end());
    pattern(P);
    P.slot_begin.resize(P.active.size() + 1, 0);
    for(std::size_t k = 0; k < P.active.size(); ++k)
      P.slot_begin[k + 1] = P.slot_begin[k] + terms_[P.active[k]].size() * terms_[P.active[k]].size();
    P.slots.resize(P.slot_begin.back());
    for(std::size_t k = 0; k < P.active.size(); ++k)
    {
      int* out = P.slots.data() + P.slot_begin[k];
      const auto& terms = terms_[P.active[k]];
      for(const Term& a : terms)
        for(const Term& b : terms)
        {
          const int i = P.local[std::size_t(a.first)], j = P.local[std::size_t(b.first)];
          *out++ = i >= 0 && j >= 0 ? slot(P.H, i, j) : -1;
        }
    }
    return P;
  }

  // The sparsity of P.H (zeros): column j holds j and the free unknowns that share an active
  // element with it. Built column by column, in two passes (count, fill), without a list of all
  // element pairs (several times the size of H, whose allocation dominated on small regions).
  void pattern(Problem& P) const
  {
    const int m = int(P.unknown.size());
    std::vector<int> start(std::size_t(m) + 1, 0), of; // free unknown -> its active elements
    for(std::size_t k = 0; k < P.active.size(); ++k)
      for(const Term& t : terms_[P.active[k]])
        if(P.local[std::size_t(t.first)] >= 0) ++start[std::size_t(P.local[std::size_t(t.first)]) + 1];
    for(int i = 0; i < m; ++i) start[std::size_t(i) + 1] += start[std::size_t(i)];
    of.resize(std::size_t(start.back()));
    std::vector<int> fill(start.begin(), start.end() - 1), mark(std::size_t(m), -1);
    for(std::size_t k = 0; k < P.active.size(); ++k)
      for(const Term& t : terms_[P.active[k]])
        if(P.local[std::size_t(t.first)] >= 0) of[std::size_t(fill[std::size_t(P.local[std::size_t(t.first)])]++)] = int(k);
    // visits the rows of column j, each once
    auto rows = [&](int j, auto&& out) {
      mark[std::size_t(j)] = j;
      out(j);
      for(int q = start[std::size_t(j)]; q < start[std::size_t(j) + 1]; ++q)
        for(const Term& t : terms_[P.active[std::size_t(of[std::size_t(q)])]])
        {
          const int i = P.local[std::size_t(t.first)];
          if(i >= 0 && mark[std::size_t(i)] != j)
          {
            mark[std::size_t(i)] = j;
            out(i);
          }
        }
    };
    P.H.resize(m, m);
    int* outer = P.H.outerIndexPtr();
    outer[0] = 0;
    for(int j = 0; j < m; ++j)
    {
      int count = 0;
      rows(j, [&](int) { ++count; });
      outer[j + 1] = outer[j] + count;
    }
    std::fill(mark.begin(), mark.end(), -1);
    P.H.resizeNonZeros(outer[m]);
    int* inner = P.H.innerIndexPtr();
    for(int j = 0; j < m; ++j)
    {
      int* pos = inner + outer[j];
      rows(j, [&](int i) { *pos++ = i; });
      std::sort(inner + outer[j], pos);
    }
    std::fill(P.H.valuePtr(), P.H.valuePtr() + outer[m], 0.0);
  }

  static int slot(const Sparse_matrix& H, int row, int col)
  {
    const int* begin = H.innerIndexPtr() + H.outerIndexPtr()[col];
    const int* end = H.innerIndexPtr() + H.outerIndexPtr()[col + 1];
    return int(std::lower_bound(begin, end, row) - H.innerIndexPtr());
  }

  struct Sums
  {
    double F = 0, det_min = std::numeric_limits<double>::infinity();
  };

  Sums evaluate(const Problem& P, const Eigen::VectorXd& y, double eps, double theta) const
  {
    Sums S;
    for(std::size_t k = 0; k < P.active.size(); ++k)
    {
      const std::size_t e = P.active[k];
      const Vec4 x = vec_jacobian(e, y);
      S.F += elements_[e].weight * untangle_energy(x, eps, theta);
      S.det_min = (std::min)(S.det_min, x[0] * x[3] - x[1] * x[2]);
    }
    return S;
  }


  // Gradient and projected Hessian of F_ε in the free unknowns, into g and P.H.
  void assemble(Problem& P, const Eigen::VectorXd& y, double eps, double theta, Eigen::VectorXd& g) const
  {
    g.setZero(Eigen::Index(P.unknown.size()));
    double* values = P.H.valuePtr();
    std::fill(values, values + P.H.nonZeros(), 0.0);
    Vec4 grad;
    Mat4 hess;
    for(std::size_t k = 0; k < P.active.size(); ++k)
    {
      const std::size_t e = P.active[k];
      const double w = elements_[e].weight;
      untangle_energy(vec_jacobian(e, y), eps, theta, &grad, &hess);
      const auto& terms = terms_[e];
      const std::size_t n = terms.size();
      for(std::size_t a = 0; a < n; ++a)
      {
        const int i = P.local[std::size_t(terms[a].first)];
        if(i < 0) continue;
        g[i] += w * terms[a].second.dot(grad);
        const Vec4 Ha = hess * terms[a].second;
        for(std::size_t b = 0; b < n; ++b)
        {
          const int s = P.slots[P.slot_begin[k] + a * n + b];
          if(s >= 0) values[s] += w * terms[b].second.dot(Ha);
        }
      }
    }
  }

  // Untangles one free region.
  void minimize(Eigen::VectorXd& y, const std::vector<int>& region, const Untangle_options& o, Untangle_result& R) const
  {
    Problem P = setup(region, y);
    if(!P.unknown.empty()) newton(y, P, o, R);
  }

  // What the Newton steps of one region carry from one to the next.
  struct Newton_state
  {
    Spd_solver solver;
    bool analysed = false;  // the symbolic factorization of P.H is done
    double mean_diag = 1;   // of the first Hessian: the scale of the definite shift
    double scale;           // 1 + the largest |y| of the whole map: the steps' tolerance
    Eigen::VectorXd g, step, start;

    Newton_state(bool cholmod, std::size_t unknowns, double map_scale)
      : solver(cholmod), scale(map_scale), start(Eigen::Index(unknowns))
    {}
  };

  // The free unknowns of P in y, into x (of their size), and back.
  static void save_free(const Problem& P, const Eigen::VectorXd& y, Eigen::VectorXd& x)
  {
    for(std::size_t i = 0; i < P.unknown.size(); ++i) x[Eigen::Index(i)] = y[P.unknown[i]];
  }
  static void restore_free(const Problem& P, const Eigen::VectorXd& x, Eigen::VectorXd& y)
  {
    for(std::size_t i = 0; i < P.unknown.size(); ++i) y[P.unknown[i]] = x[Eigen::Index(i)];
  }

  // The projected Newton iteration of one region, with ε decreasing by the paper's rule.
  void newton(Eigen::VectorXd& y, Problem& P, const Untangle_options& o, Untangle_result& R) const
  {
    Newton_state N(o.cholmod && P.unknown.size() >= o.cholmod_min_unknowns, P.unknown.size(), 1 + y.cwiseAbs().maxCoeff());
    double eps = o.first_eps;
    int clean_iterations = 0, stalled = 0;
    std::size_t fewest = std::numeric_limits<std::size_t>::max();
    Eigen::VectorXd best(Eigen::Index(P.unknown.size()));
    for(int it = 0; it < o.max_iterations; ++it)
    {
      if(R.budget_spent)
      {
        if(fewest != std::numeric_limits<std::size_t>::max()) restore_free(P, best, y);
        break;
      }
      ++R.iterations;
      const double E_prev = evaluate(P, y, eps, o.theta).F;
      for(int s = 0; s < o.newton_steps; ++s)
        if(!newton_step(y, P, N, eps, o, R)) break;
      const Sums S = evaluate(P, y, eps, o.theta);
      // Done when nothing near the region is inverted (exactly) with some margin, after a few
      // steps for distortion.
      std::size_t now = 0;
      for(std::size_t e : P.active) now += inverted(e, y);
      const bool clean = now == 0 && S.det_min > 1e-6;
      if(clean && (++clean_iterations >= o.distortion_steps || std::abs(E_prev - S.F) <= 1e-4 * S.F)) break;
      // Where no flip-free map exists with these transitions (cones too close for the grid), the
      // inverted elements stay and det J creeps to 0 with ε: the region is given up after a while.
      if(now < fewest)
      {
        fewest = now;
        stalled = 0;
        save_free(P, y, best);
      }
      else if(++stalled >= o.patience && eps < 1e-3)
      {
        // back to the first iterate with the fewest inverted elements: the later ones only
        // squeeze their neighbours harder
        restore_free(P, best, y);
        break;
      }
      eps = next_eps(S, E_prev, eps, o.sigma_floor);
    }
  }

  // ε update (the paper's Algorithm 1)
  static double next_eps(const Sums& S, double E_prev, double eps, double sigma_floor)
  {
    const double sigma = (std::max)(1 - S.F / E_prev, sigma_floor);
    const double mu = (1 - sigma) * chi(S.det_min, eps);
    return S.det_min < mu ? (std::max)(1e-9, 2 * std::sqrt(mu * (mu - S.det_min))) : 1e-9;
  }

  // One projected Newton step on F_ε; false when the steps at this ε stop: the work budget is
  // spent, the factorization fails, the step is no descent direction, or it does not move y.
  bool newton_step(Eigen::VectorXd& y, Problem& P, Newton_state& N, double eps, const Untangle_options& o,
                   Untangle_result& R) const
  {
    assemble(P, y, eps, o.theta, N.g);
    if(!N.analysed) // a small shift keeps the projected Hessian definite
    {
      N.mean_diag = 0;
      for(int i = 0; i < P.H.rows(); ++i) N.mean_diag += P.H.coeff(i, i);
      N.mean_diag = N.mean_diag > 0 ? N.mean_diag / double(P.H.rows()) : 1;
    }
    for(int i = 0; i < P.H.rows(); ++i) P.H.coeffRef(i, i) += 1e-9 * N.mean_diag;
    if(work_left_ < double(P.unknown.size()))
    {
      R.budget_spent = true;
      return false;
    }
    work_left_ -= double(P.unknown.size());
    if(!N.solver.factorize(P.H, 0, N.analysed, {})) return false;
    N.analysed = true;
    ++R.newton_steps;
    N.step = -N.solver.solve(N.g);
    const double slope = N.g.dot(N.step);
    if(!(slope < 0) || !N.step.allFinite()) return false;
    double alpha = 1;
    if(!line_search(y, P, N, eps, o.theta, slope, alpha)) return false;
    return !(alpha * N.step.cwiseAbs().maxCoeff() < 1e-12 * N.scale);
  }

  // Backtracking along N.step from y (Armijo rule), halving `alpha`; y is left at the accepted
  // point, or where it started when none is. Only the free unknowns change, so only they are
  // saved and restored (y has the size of the whole map).
  bool line_search(Eigen::VectorXd& y, const Problem& P, Newton_state& N, double eps, double theta, double slope,
                   double& alpha) const
  {
    const double F0 = evaluate(P, y, eps, theta).F;
    save_free(P, y, N.start);
    for(int k = 0; k < 40; ++k, alpha *= 0.5)
    {
      for(std::size_t i = 0; i < P.unknown.size(); ++i)
        y[P.unknown[i]] = N.start[Eigen::Index(i)] + alpha * N.step[Eigen::Index(i)];
      const double F1 = evaluate(P, y, eps, theta).F;
      if(std::isfinite(F1) && F1 <= F0 + 1e-4 * alpha * slope) return true;
    }
    restore_free(P, N.start, y);
    return false;
  }

  std::vector<Untangle_element> elements_;
  std::vector<std::vector<Term>> terms_;
  std::vector<int> vertex_of_unknown_;
  int nv_ = 0;
  double movable_ = 0; // unknowns that may move
  std::vector<std::size_t> first_, incident_;
  mutable double work_left_ = std::numeric_limits<double>::infinity(); // Untangle_options::work_budget
};

} // namespace internal
} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_INTERNAL_UNTANGLE_H
