// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_INTERNAL_FIXED_CORNERS_H
#define CGAL_QUAD_COVER_INTERNAL_FIXED_CORNERS_H

// Rounding that leaves the fold-over removal something to work with. After rounding, a corner
// whose value depends on the integer unknowns only (a cone's) is fixed:
// no later stage moves it. Some roundings put fixed corners where no fold-free map can reach:
//  - two fixed corners around one vertex on the same point (as seen from that vertex, through
//    its charts), e.g. two neighbouring cones rounded onto one grid point;
//  - a face whose three corners are fixed and turn clockwise;
//  - a face whose three corners have one coordinate fixed at the same value, e.g. a cone next to
//    a feature edge rounded onto the feature's iso-line;
//  - a cone, or a vertex of another curve, rounded to the other side of a feature curve's
//    iso-line than the first pass put it: the difference in one fixed coordinate of two corners
//    of a face (not two cones), or of a cone and a curve vertex in its second ring, changes sign;
//  - a fixed vertex whose fixed neighbours lie at angles its fan cannot sweep: the triangles
//    between two of them open less than π each, and the whole fan of a cone of index k/4 opens
//    (4 − k)·π/2 (e.g. a +1/4 cone whose two fixed neighbours are 270° apart the wrong way round);
//  - (given the density, with integer singularities) two cones within two grid cells of each
//    other (along the surface) on one integer point, or
//    on opposite sides of an iso-line through one of them where the first pass has them on one
//    side: the rounded offset between them, taken along the shortest edge path, must be non-zero
//    and keep the signs of its first-pass coordinates (or make one 0). Rounding each cone and
//    gap on its own breaks this where cones crowd: two cones on one point leave the triangles
//    between them no room (a fold, or a valence-2 vertex of the quad mesh), and offsets whose
//    signs change make the map fold between the two.
// `Fixed_corner_checks` finds these conflicts and undoes the rounding choices behind them, one to
// four integer unknowns at a time, each moved to its other neighbouring integer.

#include <CGAL/Quad_cover/internal/halfedge_arrays.h>
#include <CGAL/Quad_cover/internal/seamless_layout.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <set>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Quad_cover {
namespace internal {

class Fixed_corner_checks
{
public:
  using Form = std::vector<std::pair<int, double>>;
  using Point = std::vector<std::pair<int, Eigen::Vector2d>>; // Σ c[k] a_k over the integer unknowns k

  /// `forms`: the u and v forms of every wedge over the unknowns; `vertex_of_unknown`: -1 for
  /// the unknowns that are not a vertex's; `integer`: the integer unknowns, in the order of `c`
  /// in `separate()`; `quarter_index`: 4·ind(v) per vertex; `yF`: the integer unknowns' values
  /// in the first pass (which side of an iso-line each corner is on).
  Fixed_corner_checks(const Halfedge_arrays& M, const Seamless_layout& L, const std::vector<Form>& forms,
                      const std::vector<int>& vertex_of_unknown, const std::vector<int>& integer,
                      const std::vector<int>& quarter_index, const Eigen::VectorXd& yF, double density = 0)
    : M_(M), L_(L), forms_(forms), vertex_of_unknown_(vertex_of_unknown), quarter_(quarter_index), yF_(yF)
  {
    position_.assign(vertex_of_unknown.size(), -1);
    for(std::size_t k = 0; k < integer.size(); ++k) position_[std::size_t(integer[k])] = int(k);
    // in the order of the points, so that the repair does not depend on the vertex order
    std::vector<int> order(std::size_t(M_.nv));
    for(int v = 0; v < M_.nv; ++v) order[std::size_t(v)] = v;
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      const Vec3 &p = M_.point[std::size_t(a)], &q = M_.point[std::size_t(b)];
      return std::lexicographical_compare(p.data(), p.data() + 3, q.data(), q.data() + 3) || (p == q && a < b);
    });
    std::vector<int> rank(std::size_t(M_.nv));
    for(std::size_t i = 0; i < order.size(); ++i) rank[std::size_t(order[i])] = int(i);
    for(int v : order)
    {
      add_vertex_checks(v);
      add_face_checks(v, rank);
    }
    if(density > 0)
      for(int v : order) add_cone_pair_checks(v, rank, 2 / density);
    known_.clear();
    checks_of_.resize(integer.size());
    for(std::size_t i = 0; i < checks_.size(); ++i)
      for(int k : unknowns_of(i)) checks_of_[std::size_t(k)].push_back(i);
  }

  std::size_t size() const { return checks_.size(); }

  std::size_t conflicts(const Eigen::VectorXd& c) const
  {
    std::size_t n = 0;
    for(const Check& C : checks_) n += bad(C, c);
    return n;
  }

  /// Changes the rounded integers `c` (first-pass values `yF`) to remove conflicts: around a
  /// conflict, its integer unknowns and those of the conflicts next to it (at most 12); moves
  /// of 1 to 4 of them by ±1, the fewest first, then the closest to `yF`; a move is taken when
  /// it lowers the number of conflicts. The work (checks evaluated) is bounded by a multiple of
  /// the checks' size: an unknown shared by many checks (a long feature curve's, where many
  /// curves meet) makes every trial move cost as many, and a conflict no move removes is tried
  /// again after every move near it. Returns the conflicts left.
  std::size_t separate(Eigen::VectorXd& c) const
  {
    const Eigen::VectorXd& yF = yF_;
    std::size_t work = 0, budget = 1000000;
    for(const auto& of : checks_of_) budget += 64 * of.size();
    std::vector<char> is_bad(checks_.size());
    std::size_t conflicts = 0;
    std::set<std::size_t> pending; // conflicts to try, the first one first
    for(std::size_t i = 0; i < checks_.size(); ++i)
      if((is_bad[i] = bad(checks_[i], c))) pending.insert(i), ++conflicts;
    // Every move removes a conflict at least; a conflict without a move waits until a move
    // near it (within the reach of its candidates) changes something.
    while(!pending.empty() && conflicts > 0 && work < budget)
    {
      const std::size_t i = *pending.begin();
      pending.erase(pending.begin());
      std::vector<std::pair<int, int>> move;
      if(!is_bad[i] || !best_move(candidates(i, is_bad), c, yF, is_bad, move, work, budget)) continue;
      for(const auto& kd : move)
      {
        c[kd.first] += kd.second;
        for(std::size_t j : checks_of_[std::size_t(kd.first)])
        {
          const bool b = bad(checks_[j], c);
          conflicts += std::size_t(b) - std::size_t(is_bad[j]);
          is_bad[j] = b;
        }
      }
      for(const auto& kd : move)
        for(std::size_t j : checks_of_[std::size_t(kd.first)])
          for(int u : unknowns_of(j))
            for(std::size_t k : checks_of_[std::size_t(u)])
              if(is_bad[k]) pending.insert(k);
    }
    return conflicts;
  }

private:
  // pair and pair_side are distinct and side checks between two cones within two cells (kept
  // apart from the others, which relate corners around one vertex or of one face)
  enum class Kind { distinct, left_turn, spread, side, closed_fan, open_fan, pair, pair_side };
  struct Check
  {
    Kind kind;
    std::vector<Point> p;    // distinct: 2 points; left_turn: 3; spread: 3 (their fixed coordinate, as
                             // the first); side: a difference of coordinates (as the first) and 0;
                             // fans: the fixed neighbours in order
    std::vector<int> faces;  // fans: triangles from neighbour i to the next
    double angle = 0;        // closed fan: the angle the whole fan opens; side: the sign to keep
  };

  bool is_fixed(int wedge, int k) const
  {
    for(const auto& t : forms_[2 * std::size_t(wedge) + std::size_t(k)])
      if(vertex_of_unknown_[std::size_t(t.first)] >= 0) return false;
    return true;
  }

  bool is_fixed(int wedge) const { return is_fixed(wedge, 0) && is_fixed(wedge, 1); }

  // Coordinate k of a wedge in the first pass, without its vertex unknowns.
  double value(int wedge, int k) const
  {
    double x = 0;
    for(const auto& t : forms_[2 * std::size_t(wedge) + std::size_t(k)])
    {
      const int j = position_[std::size_t(t.first)];
      if(j >= 0) x += t.second * yF_[j];
    }
    return x;
  }

  Eigen::Vector2d value(int wedge) const { return Eigen::Vector2d(value(wedge, 0), value(wedge, 1)); }

  // M times the value of a wedge without its vertex unknowns.
  Point point(int wedge, const Eigen::Matrix2d& M) const
  {
    Point p;
    for(int k = 0; k < 2; ++k)
      for(const auto& t : forms_[2 * std::size_t(wedge) + std::size_t(k)])
      {
        const int j = position_[std::size_t(t.first)];
        if(j >= 0) add(p, j, t.second * M.col(k));
      }
    return p;
  }

  static void add(Point& p, int j, const Eigen::Vector2d& a)
  {
    auto it = std::find_if(p.begin(), p.end(), [&](const auto& x) { return x.first == j; });
    if(it == p.end()) p.emplace_back(j, a);
    else it->second += a;
  }

  static Eigen::Vector2d at(const Point& p, const Eigen::VectorXd& x)
  {
    Eigen::Vector2d z = Eigen::Vector2d::Zero();
    for(const auto& t : p) z += x[t.first] * t.second;
    return z;
  }

  // The halfedges pointing to v counter-clockwise from where the layout's walk around v starts
  // (after the border, or after a cut edge): the neighbours' positions relative to v, taken back
  // to v's first chart, then turn continuously. face(h) lies between the previous neighbour and
  // source(h).
  std::vector<int> fan(int v) const
  {
    std::vector<int> in;
    const int start = L_.first_corner[std::size_t(v)];
    int h = start;
    do {
      in.push_back(h);
      if(M_.is_border(M_.opposite[h])) break;
      h = M_.ccw_in(h);
    } while(h != start);
    return in;
  }

  // The position of the corner `hu` relative to the corner `hv` of v in the same face, in v's
  // first chart.
  Point relative(int hv, int hu) const
  {
    const int wv = L_.wedge_of[std::size_t(hv)];
    const Eigen::Matrix2d back = rotation(-L_.wedges[std::size_t(wv)].rho);
    Point p = point(L_.wedge_of[std::size_t(hu)], back);
    for(const auto& t : point(wv, back)) add(p, t.first, -t.second);
    return p;
  }

  void add_vertex_checks(int v)
  {
    if(M_.vertex_halfedge[v] < 0) return;
    const std::vector<int> in = fan(v);
    const bool closed = !M_.is_border(M_.opposite[in.back()]);
    bool v_fixed = false;
    std::vector<std::pair<int, Point>> fixed; // (side, relative position) in fan order
    if(!closed && is_fixed(L_.wedge_of[std::size_t(M_.next[in.front()])])) // the first border neighbour
      fixed.emplace_back(-1, relative(in.front(), M_.next[in.front()]));
    for(std::size_t k = 0; k < in.size(); ++k)
    {
      const int h = in[k];
      v_fixed = v_fixed || is_fixed(L_.wedge_of[std::size_t(h)]);
      if(!is_fixed(L_.wedge_of[std::size_t(M_.prev(h))])) continue;
      fixed.emplace_back(int(k), relative(h, M_.prev(h)));
    }
    // no two fixed neighbours (nor v itself, if fixed) on one point
    for(std::size_t a = 0; a < fixed.size(); ++a)
    {
      if(v_fixed) add_once({Kind::distinct, {fixed[a].second, Point()}, {}, 0});
      for(std::size_t b = a + 1; b < fixed.size(); ++b) add_once({Kind::distinct, {fixed[a].second, fixed[b].second}, {}, 0});
    }
    if(v_fixed) add_side_checks(in);
    // the fan of a fixed vertex sweeps its fixed neighbours in order
    if(!v_fixed || fixed.size() < 2) return;
    Check C{closed ? Kind::closed_fan : Kind::open_fan, {}, {}, 0};
    for(std::size_t a = 0; a < fixed.size(); ++a)
    {
      C.p.push_back(fixed[a].second);
      if(a + 1 < fixed.size()) C.faces.push_back(fixed[a + 1].first - fixed[a].first);
      else if(closed) C.faces.push_back(int(in.size()) - fixed[a].first + fixed[0].first);
    }
    C.angle = CGAL_PI / 2 * (4 - quarter_[std::size_t(v)]);
    checks_.push_back(std::move(C));
  }

  // A fixed vertex v (a cone) stays on the side where the first pass put it of the curves
  // through its second ring: for a corner a, not fixed but with one coordinate fixed (a feature
  // curve's vertex), in a face around a neighbour x of v, that coordinate of a − v keeps its sign.
  // a − v is (x − v) in v's first chart (relative()) plus (a − x), rotated from the face of a and
  // x to the chart of x in v's face and then to v's first chart: the charts of one vertex differ
  // by rotations and translations, so the unknowns of x cancel.
  void add_side_checks(const std::vector<int>& in)
  {
    const int v = M_.target[in.front()];
    for(int h : in)
    {
      if(M_.is_border(h)) continue;
      const int hx = M_.next[h], x = M_.target[hx];
      const Eigen::Matrix2d back = rotation(-L_.wedges[std::size_t(L_.wedge_of[std::size_t(h)])].rho);
      const Eigen::Vector2d xv0 = back * (value(L_.wedge_of[std::size_t(hx)]) - value(L_.wedge_of[std::size_t(h)]));
      Point xv; // relative(h, hx), when needed
      const Eigen::Matrix2d to_v = back * rotation(L_.wedges[std::size_t(L_.wedge_of[std::size_t(hx)])].rho);
      const int start = M_.vertex_halfedge[x];
      int g = start;
      do { // the halfedges into x
        if(!M_.is_border(g))
        {
          const int wx = L_.wedge_of[std::size_t(g)];
          const Eigen::Matrix2d T = to_v * rotation(-L_.wedges[std::size_t(wx)].rho);
          for(int a : {M_.next[g], M_.prev(g)})
          {
            const int wa = L_.wedge_of[std::size_t(a)];
            if(M_.target[a] == v || is_fixed(wa)) continue;
            for(int k = 0; k < 2; ++k)
            {
              const Eigen::Vector2d axis = T.col(k); // a's fixed coordinate, in v's first chart
              // the first-pass value first: a corner's own curves run through its second ring
              // on its own iso-lines (d = 0, no check), and points are slow to build
              if(!is_fixed(wa, k) || std::abs(axis.dot(xv0 + T * (value(wa) - value(wx)))) <= 0.01) continue;
              if(xv.empty()) xv = relative(h, hx);
              Point d = xv;
              for(const auto& t : point(wa, T)) add(d, t.first, t.second);
              for(const auto& t : point(wx, T)) add(d, t.first, -t.second);
              Point s;
              for(const auto& t : d) s.emplace_back(t.first, Eigen::Vector2d(t.second.dot(axis), 0));
              add_side(s);
            }
          }
        }
        g = M_.opposite[M_.next[g]];
      } while(g != start);
    }
  }

  bool is_cone(int v) const
  {
    return M_.vertex_halfedge[std::size_t(v)] >= 0 && quarter_[std::size_t(v)] % 4 != 0 &&
           is_fixed(L_.wedge_of[std::size_t(L_.first_corner[std::size_t(v)])]);
  }

  // The cones b within `radius` of the cone a (edge paths that pass no other cone), each of
  // higher rank than a: the offset of b from a in a's first chart, summed along the shortest path
  // (each edge's step in the chart of its first vertex, rotated back to a's: the vertex unknowns
  // of the path's inner vertices cancel, cone corners have none), must not be 0 and keeps the
  // signs of its first-pass coordinates. Dijkstra from a, bounded by the radius: the work is the
  // number of cones times the vertices within two cells of one.
  void add_cone_pair_checks(int a, const std::vector<int>& rank, double radius)
  {
    if(!is_cone(a)) return;
    std::unordered_map<int, std::pair<double, int>> reached; // vertex: (distance, halfedge from the previous vertex)
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    reached[a] = {0, -1};
    queue.push({0, a});
    while(!queue.empty())
    {
      const auto [d, v] = queue.top();
      queue.pop();
      if(d > reached[v].first) continue; // reached again on a shorter path
      if(v != a && is_cone(v))
      {
        if(rank[std::size_t(v)] > rank[std::size_t(a)]) add_pair(a, v, reached);
        continue; // no path through another cone
      }
      const int start = M_.vertex_halfedge[std::size_t(v)];
      int h = start;
      do { // the halfedges into v; their opposites leave it
        const int g = M_.opposite[h], w = M_.target[g];
        const double dw = d + (M_.point[std::size_t(w)] - M_.point[std::size_t(v)]).norm();
        const auto it = reached.find(w);
        if(dw <= radius && (it == reached.end() || dw < it->second.first))
        {
          reached[w] = {dw, g};
          queue.push({dw, w});
        }
        h = M_.opposite[M_.next[h]];
      } while(h != start);
    }
  }

  void add_pair(int a, int b, const std::unordered_map<int, std::pair<double, int>>& reached)
  {
    std::vector<int> path; // halfedges from a to b
    for(int v = b; v != a; v = M_.source(path.back())) path.push_back(reached.at(v).second);
    std::reverse(path.begin(), path.end());
    Point offset;
    Eigen::Matrix2d A = Eigen::Matrix2d::Identity(); // the first chart of the step's first vertex, to a's
    for(int g : path)
    {
      // the corners of the edge's two ends in a face beside it
      const bool border = M_.is_border(g);
      const int hv = border ? M_.opposite[g] : M_.prev(g), hu = border ? M_.prev(M_.opposite[g]) : g;
      for(const auto& t : relative(hv, hu)) add(offset, t.first, A * t.second);
      A = A * rotation(-L_.wedges[std::size_t(L_.wedge_of[std::size_t(hv)])].rho) *
          rotation(L_.wedges[std::size_t(L_.wedge_of[std::size_t(hu)])].rho);
    }
    add_once({Kind::pair, {offset, Point()}, {}, 0});
    for(int k = 0; k < 2; ++k)
    {
      const Point d = coordinate(offset, k);
      const double d0 = at(d, yF_)[0];
      if(std::abs(d0) > 0.01) add_once({Kind::pair_side, {d, Point()}, {}, d0 > 0 ? 1.0 : -1.0});
    }
  }

  // A side check on the difference `d` (its first coordinate), with the sign it has in the first
  // pass; none where the first pass has it within 0.01 of 0 (a side the rounding may choose).
  void add_side(const Point& d)
  {
    const double d0 = at(d, yF_)[0];
    if(std::abs(d0) > 0.01) add_once({Kind::side, {d, Point()}, {}, d0 > 0 ? 1.0 : -1.0});
  }

  // The faces whose three corners are fixed, or have one coordinate fixed, each once (from its
  // first corner in point order), and the face's edges whose two ends have one coordinate fixed
  // (a curve vertex and a fixed corner, or vertices of two curves).

  void add_face_checks(int v, const std::vector<int>& rank)
  {
    if(M_.vertex_halfedge[v] < 0) return;
    int h = M_.vertex_halfedge[v];
    const int start = h;
    do {
      if(!M_.is_border(h))
      {
        const int h1 = M_.next[h], h2 = M_.next[h1];
        const int w[3] = {L_.wedge_of[std::size_t(h)], L_.wedge_of[std::size_t(h1)], L_.wedge_of[std::size_t(h2)]};
        const bool first = rank[std::size_t(v)] < rank[std::size_t(M_.target[h1])] && rank[std::size_t(v)] < rank[std::size_t(M_.target[h2])];
        const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
        if(first && is_fixed(w[0]) && is_fixed(w[1]) && is_fixed(w[2]))
          checks_.push_back({Kind::left_turn, {point(w[0], I), point(w[1], I), point(w[2], I)}, {}, 0});
        else if(first)
          for(int k = 0; k < 2; ++k)
            if(is_fixed(w[0], k) && is_fixed(w[1], k) && is_fixed(w[2], k))
              add_once({Kind::spread, {coordinate(point(w[0], I), k), coordinate(point(w[1], I), k), coordinate(point(w[2], I), k)}, {}, 0});
        for(int a = 0; first && a < 3; ++a)
        {
          const int b = (a + 1) % 3;
          if(is_fixed(w[a]) && is_fixed(w[b])) continue; // two cones: either side may do
          for(int k = 0; k < 2; ++k)
            if(is_fixed(w[a], k) && is_fixed(w[b], k) && std::abs(value(w[a], k) - value(w[b], k)) > 0.01)
            { // (the test first: along a curve, every face has two corners on one iso-line)
              Point d = coordinate(point(w[a], I), k);
              for(const auto& t : coordinate(point(w[b], I), k)) add(d, t.first, -t.second);
              add_side(d);
            }
        }
      }
      h = M_.opposite[M_.next[h]];
    } while(h != start);
  }

  // Coordinate k of a point, as a point on the first axis.
  static Point coordinate(const Point& p, int k)
  {
    Point q;
    for(const auto& t : p) q.emplace_back(t.first, Eigen::Vector2d(t.second[k], 0));
    return q;
  }

  // A distinct or spread check, unless the same one is there already: its points, as forms in
  // the unknowns, are compared as a set. The faces between two long feature curves all ask the
  // same (that the two curves' iso-lines differ); as one check, a curve's unknown sits in a
  // few checks, not in one per face, and a move is weighed by the conditions it changes.
  void add_once(Check C)
  {
    std::vector<std::vector<double>> forms;
    for(const Point& p : C.p)
    {
      std::vector<std::pair<int, Eigen::Vector2d>> t;
      for(const auto& x : p)
        if(!x.second.isZero(0)) t.push_back(x);
      std::sort(t.begin(), t.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      std::vector<double> f;
      for(const auto& x : t) f.insert(f.end(), {double(x.first), x.second.x(), x.second.y()});
      forms.push_back(std::move(f));
    }
    std::sort(forms.begin(), forms.end());
    if(C.kind == Kind::spread) forms.erase(std::unique(forms.begin(), forms.end()), forms.end()); // all equal is the condition
    forms.insert(forms.begin(), {double(C.kind)});
    if(known_.insert(std::move(forms)).second) checks_.push_back(std::move(C));
  }

  bool bad(const Check& C, const Eigen::VectorXd& x) const
  {
    using EK = CGAL::Exact_predicates_inexact_constructions_kernel;
    if(C.kind == Kind::distinct || C.kind == Kind::pair) return at(C.p[0], x) == at(C.p[1], x);
    if(C.kind == Kind::side || C.kind == Kind::pair_side) return at(C.p[0], x)[0] * C.angle < 0;
    if(C.kind == Kind::spread) return at(C.p[0], x)[0] == at(C.p[1], x)[0] && at(C.p[1], x)[0] == at(C.p[2], x)[0];
    if(C.kind == Kind::left_turn)
    {
      const Eigen::Vector2d a = at(C.p[0], x), b = at(C.p[1], x), d = at(C.p[2], x);
      return CGAL::orientation(EK::Point_2(a.x(), a.y()), EK::Point_2(b.x(), b.y()), EK::Point_2(d.x(), d.y())) != CGAL::LEFT_TURN;
    }
    return !fan_feasible(C, x);
  }

  // Between consecutive fixed neighbours i, i+1 the fan turns by δ_i + 2π n_i (δ_i in [0, 2π)
  // from their directions, n_i ≥ 0 whole turns), at least a little and less than π per face;
  // a closed fan turns by its cone angle in all.
  static bool fan_feasible(const Check& C, const Eigen::VectorXd& x)
  {
    const double two_pi = 2 * CGAL_PI;
    std::vector<double> dir;
    for(const Point& p : C.p)
    {
      const Eigen::Vector2d d = at(p, x);
      if(d.x() == 0 && d.y() == 0) return false;
      dir.push_back(std::atan2(d.y(), d.x()));
    }
    // a closed fan ends where its cone angle says: the last step is what is left of it
    long low = 0, high = 0;
    double sum = 0;
    for(std::size_t i = 0; i < C.faces.size(); ++i)
    {
      double delta;
      if(C.kind == Kind::closed_fan && i + 1 == C.faces.size()) delta = C.angle - sum;
      else delta = dir[i + 1] - dir[i];
      delta = std::fmod(delta, two_pi);
      if(delta < 0) delta += two_pi;
      const long lo = delta < 1e-12 ? 1 : 0;
      const long hi = long(std::ceil((C.faces[i] * CGAL_PI - delta) / two_pi)) - 1; // δ + 2πn < m π
      if(hi < lo) return false;
      low += lo;
      high += hi;
      sum += delta;
    }
    if(C.kind == Kind::open_fan) return true;
    const long n = std::lround((C.angle - sum) / two_pi); // whole turns to share out
    return n >= low && n <= high;
  }

  std::vector<int> unknowns_of(std::size_t i) const
  {
    std::vector<int> u;
    for(const Point& p : checks_[i].p)
      for(const auto& t : p)
        if(std::find(u.begin(), u.end(), t.first) == u.end()) u.push_back(t.first);
    return u;
  }

  // The integer unknowns of conflict i and of the conflicts that share one with it.
  std::vector<int> candidates(std::size_t i, const std::vector<char>& is_bad) const
  {
    std::vector<int> cand = unknowns_of(i);
    for(std::size_t j = 0; j < cand.size() && cand.size() < 12; ++j)
      for(std::size_t k : checks_of_[std::size_t(cand[j])])
        if(is_bad[k])
          for(int u : unknowns_of(k))
            if(cand.size() < 12 && std::find(cand.begin(), cand.end(), u) == cand.end()) cand.push_back(u);
    return cand;
  }

  // Conflicts after − before, if `move` were applied to c; `work` counts the checks evaluated.
  long change(const std::vector<std::pair<int, int>>& move, Eigen::VectorXd& c, const std::vector<char>& is_bad,
              std::size_t& work) const
  {
    std::vector<std::size_t> touched;
    for(const auto& kd : move)
    {
      c[kd.first] += kd.second;
      touched.insert(touched.end(), checks_of_[std::size_t(kd.first)].begin(), checks_of_[std::size_t(kd.first)].end());
    }
    std::sort(touched.begin(), touched.end());
    touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
    long delta = 0;
    work += touched.size();
    for(std::size_t i : touched) delta += long(bad(checks_[i], c)) - long(is_bad[i]);
    for(const auto& kd : move) c[kd.first] -= kd.second;
    return delta;
  }

  bool best_move(std::vector<int> cand, Eigen::VectorXd& c, const Eigen::VectorXd& yF, const std::vector<char>& is_bad,
                 std::vector<std::pair<int, int>>& best, std::size_t& work, std::size_t budget) const
  {
    // Moves of two or more changes take their unknowns among the 12 whose single change costs
    // least (|c ± 1 − y| − |c − y|), so that a check with many unknowns (a long feature curve's
    // fan) costs at most C(12, 4) · 16 trials, not C(m, 4) · 16.
    constexpr std::size_t most = 12;
    for(int changes = 1; changes <= (std::min)(4, int(cand.size())); ++changes)
    {
      if(changes == 2 && cand.size() > most)
      {
        auto cost = [&](int k) { return (std::min)(std::abs(c[k] + 1 - yF[k]), std::abs(c[k] - 1 - yF[k])) - std::abs(c[k] - yF[k]); };
        std::stable_sort(cand.begin(), cand.end(), [&](int a, int b) { return cost(a) < cost(b); });
        cand.resize(most);
      }
      const int m = int(cand.size());
      long best_delta = 0;
      double best_cost = 0;
      std::vector<int> pick(static_cast<std::size_t>(changes));
      for(int a = 0; a < changes; ++a) pick[std::size_t(a)] = a;
      for(;;)
      {
        for(int signs = 0; signs < (1 << changes); ++signs)
        {
          std::vector<std::pair<int, int>> move;
          double cost = 0;
          for(int a = 0; a < changes; ++a)
          {
            const int k = cand[std::size_t(pick[std::size_t(a)])], d = (signs >> a) & 1 ? 1 : -1;
            move.emplace_back(k, d);
            cost += std::abs(c[k] + d - yF[k]) - std::abs(c[k] - yF[k]);
          }
          const long delta = change(move, c, is_bad, work);
          // (costs within 1e-9 are equal: the first move found wins, so that round-off in the
          // continuous values does not decide)
          if(delta < best_delta || (delta == best_delta && delta < 0 && cost < best_cost - 1e-9))
          {
            best_delta = delta;
            best_cost = cost;
            best = move;
          }
        }
        int a = changes - 1; // the next subset
        while(a >= 0 && pick[std::size_t(a)] == m - changes + a) --a;
        if(a < 0 || work >= budget) break;
        ++pick[std::size_t(a)];
        for(int b = a + 1; b < changes; ++b) pick[std::size_t(b)] = pick[std::size_t(b - 1)] + 1;
      }
      if(best_delta < 0) return true;
      if(work >= budget) return false;
    }
    return false;
  }

  const Halfedge_arrays& M_;
  const Seamless_layout& L_;
  const std::vector<Form>& forms_;
  const std::vector<int>& vertex_of_unknown_;
  const std::vector<int>& quarter_;
  const Eigen::VectorXd& yF_;
  std::vector<int> position_;
  std::vector<Check> checks_;
  std::set<std::vector<std::vector<double>>> known_; // the distinct and spread checks' forms
  std::vector<std::vector<std::size_t>> checks_of_;
};

} // namespace internal
} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_INTERNAL_FIXED_CORNERS_H
