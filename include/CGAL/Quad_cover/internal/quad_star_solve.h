// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_INTERNAL_QUAD_STAR_SOLVE_H
#define CGAL_QUAD_COVER_INTERNAL_QUAD_STAR_SOLVE_H

// The paper's Algorithm 1 up to the output mesh, on a working copy of the input (the caller's
// mesh is only touched once everything has succeeded):
//   1. the index of every vertex (lines 1-2);
//   2. the stars of the vertices of positive integral index, refined until each is a clean disk
//      (internal/star_refinement.h);
//   3. every star cut open (lines 3-5): its centre p gets one copy p_k per petal T_k;
//   4. the QuadCover solve of the cut-open mesh (line 8), with the input's matchings, and the
//      fold-over removal over the triangles and the corners of the quads-to-be;
//   5. the texture coordinates of the quads (lines 9-12, eq. 3).

#include <CGAL/Quad_cover/errors.h>
#include <CGAL/Quad_cover/parameterize.h>
#include <CGAL/Quad_cover/parameters.h>
#include <CGAL/Quad_cover/quad_star_checks.h>
#include <CGAL/Quad_cover/quad_star_report.h>
#include <CGAL/Quad_cover/singularities.h>
#include <CGAL/Quad_cover/internal/poincare_hopf.h>
#include <CGAL/Quad_cover/internal/star_refinement.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>

#include <boost/property_map/property_map.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Quad_cover {

namespace internal {

inline std::string vertex_label(std::size_t i, double x, double y, double z)
{
  std::ostringstream s;
  s << "vertex " << i << " (" << x << ' ' << y << ' ' << z << ')';
  return s.str();
}

// Affine grid map x -> J^r x + t (an element of the group of eq. (1)).
struct Grid_map
{
  int r = 0;
  Eigen::Vector2d t = Eigen::Vector2d::Zero();
  Eigen::Vector2d operator()(const Eigen::Vector2d& x) const { return rotation(r) * x + t; }
  Grid_map inverse() const { return {-r, -(rotation(-r) * t)}; }
};

// Relative weight of a petal T_k in the energy of the cut-open mesh: the petals only place the
// copies p_k; the ring is free, as it is in the output, where the quads replace them (DESIGN §4:
// v = k·φ with k from the faces outside the stars). Each p_k still minimizes its petal's energy.
constexpr double petal_weight = 1e-6;
constexpr std::size_t no_id = std::size_t(-1);

struct Star_layout
{
  std::size_t center = 0; // input vertex index (working id)
  int quarter_index = 0;
  bool refined = false;
  std::vector<std::size_t> ring;         // b_k, working ids, counter-clockwise
  std::vector<std::size_t> petal_parent; // the input face of T_k = (p, b_k, b_{k+1})
  std::vector<std::size_t> copy;         // p_k: vertex of the cut-open mesh
  std::vector<std::size_t> petal;        // T_k: face of the cut-open mesh
  std::vector<std::array<std::size_t, 3>> corner; // halfedges of T_k at p_k, b_k, b_{k+1}
  std::vector<std::array<Eigen::Vector2d, 4>> quad_uv; // Q_k = (q_k, b_k, b_{k+1}, q_{k+1}) in T_k's chart
  std::size_t n() const { return ring.size(); }
};

template <class TM, class Point>
struct Quad_star_solution
{
  using vertex_descriptor = typename boost::graph_traits<TM>::vertex_descriptor;
  using halfedge_descriptor = typename boost::graph_traits<TM>::halfedge_descriptor;
  using face_descriptor = typename boost::graph_traits<TM>::face_descriptor;
  using Mesh = CGAL::Surface_mesh<Point>;

  std::vector<vertex_descriptor> vertex; // input, by index
  std::vector<face_descriptor> face;     // input, by index
  std::vector<halfedge_descriptor> halfedge; // input, by index
  Mesh W;                                // the working mesh: refined, then cut open; normalized points
  std::array<double, 3> centre{{0, 0, 0}}; // the input's point p is W's (p − centre) · 2^−length_exponent
  int length_exponent = 0;
  std::vector<Refinement_step> steps;    // the refinement, to replay on the caller's mesh
  std::size_t working_ids = 0;           // input vertices and refinement vertices
  std::vector<std::size_t> wid;          // per vertex of W: its working id, or no_id (a copy p_k)
  std::vector<std::size_t> parent;       // per face of W: its input face
  std::vector<int> star_of_face;         // per face of W: the star whose petal it is, or -1
  std::vector<std::size_t> petal_k;      // per petal: k
  std::vector<Star_layout> stars;
  std::vector<Eigen::Vector2d> uv;       // per halfedge of W
  Quad_star_parameterization_report<vertex_descriptor, halfedge_descriptor> report;
};

// The rotation of the field across each interior edge, in quarter turns: (θ_i + κ_ij − θ_j)/(π/2)
// on halfedge h from face(h) = i to face(opposite(h)) = j (0 on border edges). Its difference to
// the period jump is the residual rotation ε, which does not depend on the faces' bases; the
// jump does (it absorbs their whole turns), so jumps are carried through the refinement as ε.
template <class TM, class VPM, class FrameOf, class FIM, class HIM>
std::vector<double> frame_rotations(const TM& tm, const VPM& vpm, const FrameOf& frame_of, const FIM& fim, const HIM& him)
{
  const std::vector<Face_basis> basis = face_bases(tm, vpm, fim);
  std::vector<double> theta(num_faces(tm));
  for(auto f : faces(tm))
  {
    const Face_basis& B = basis[get(fim, f)];
    theta[get(fim, f)] = B.angle_of(B.project(to_vec3(frame_of(f).k0)));
  }
  auto basis_of = [&](auto f) -> const Face_basis& { return basis[get(fim, f)]; };
  std::vector<double> out(num_halfedges(tm), 0.0);
  for(auto h : halfedges(tm))
  {
    if(is_border_edge(h, tm)) continue;
    const double kappa = transport_angle(h, tm, vpm, him, basis_of);
    out[get(him, h)] = (theta[get(fim, face(h, tm))] + kappa - theta[get(fim, face(opposite(h, tm), tm))]) / (CGAL_PI / 2);
  }
  return out;
}

// 1. The working mesh: the input's vertices and faces in index order (W's vertex i is the
// input's vertex of index i), with each face's input face and each halfedge's residual rotation.
template <class S, class TM, class VPM, class VIM, class HIM>
void make_working_mesh(S& sol, const TM& tm, const VPM& vpm, const VIM& vim, const HIM& him, const std::vector<double>& residual)
{
  using Mesh = typename S::Mesh;
  using P = typename Mesh::Point;
  Mesh& W = sol.W;
  W.reserve(typename Mesh::size_type(num_vertices(tm)), typename Mesh::size_type(num_edges(tm)), typename Mesh::size_type(num_faces(tm)));
  std::vector<typename Mesh::Vertex_index> V;
  for(std::size_t i = 0; i < sol.vertex.size(); ++i)
  {
    const auto p = get(vpm, sol.vertex[i]);
    V.push_back(W.add_vertex(P(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()))));
  }
  auto parent = W.template add_property_map<typename Mesh::Face_index, std::size_t>("f:parent", 0).first;
  auto wresidual = W.template add_property_map<typename Mesh::Halfedge_index, double>("h:residual", 0.0).first;
  auto input = W.template add_property_map<typename Mesh::Halfedge_index, std::size_t>("h:input", no_id).first;
  for(std::size_t i = 0; i < sol.face.size(); ++i)
  {
    std::vector<typename Mesh::Vertex_index> c;
    for(auto h : CGAL::halfedges_around_face(halfedge(sol.face[i], tm), tm)) c.push_back(V[get(vim, target(h, tm))]);
    const auto f = W.add_face(c);
    if(f == Mesh::null_face()) throw Numerical_failure("the working copy of the mesh could not be built");
    put(parent, f, i);
    for(auto h : CGAL::halfedges_around_face(halfedge(sol.face[i], tm), tm))
    {
      const auto g = W.halfedge(V[get(vim, source(h, tm))], V[get(vim, target(h, tm))]);
      put(wresidual, g, residual[get(him, h)]);
      put(input, g, std::size_t(get(him, h)));
      put(input, W.opposite(g), std::size_t(get(him, opposite(h, tm))));
    }
  }
}

// 2. The stars in W (after refinement): ring and petals counter-clockwise.
template <class S>
void collect_stars(S& sol)
{
  using Mesh = typename S::Mesh;
  const Mesh& W = sol.W;
  auto parent = W.template property_map<typename Mesh::Face_index, std::size_t>("f:parent").first;
  for(Star_layout& L : sol.stars)
  {
    const typename Mesh::Vertex_index p(static_cast<typename Mesh::size_type>(L.center));
    auto g = W.opposite(W.halfedge(p)); // p -> b_0
    const auto g0 = g;
    do
    {
      L.ring.push_back(std::size_t(W.target(g)));
      L.petal_parent.push_back(get(parent, W.face(g)));
      g = W.opposite(W.prev(g));
    } while(g != g0);
    for(std::size_t b : L.ring) L.refined = L.refined || b >= sol.vertex.size();
  }
}

// 3. Every star cut open in W (DESIGN §4.1): its petals are removed (and with them p and its
// spokes) and added again around one copy p_k each; W ends with no removed element.
template <class S>
void cut_open(S& sol)
{
  using Mesh = typename S::Mesh;
  Mesh& W = sol.W;
  auto parent = W.template property_map<typename Mesh::Face_index, std::size_t>("f:parent").first;
  for(Star_layout& L : sol.stars)
  {
    const typename Mesh::Vertex_index p(static_cast<typename Mesh::size_type>(L.center));
    const auto point = W.point(p);
    std::vector<typename Mesh::Face_index> old;
    for(auto h : CGAL::halfedges_around_target(p, W)) old.push_back(W.face(h));
    for(auto f : old) CGAL::Euler::remove_face(W.halfedge(f), W); // p goes too
    for(std::size_t k = 0; k < L.n(); ++k) L.copy.push_back(std::size_t(W.add_vertex(point)));
    for(std::size_t k = 0; k < L.n(); ++k)
    {
      const std::array<typename Mesh::Vertex_index, 3> T = {
        {typename Mesh::Vertex_index(static_cast<typename Mesh::size_type>(L.copy[k])),
         typename Mesh::Vertex_index(static_cast<typename Mesh::size_type>(L.ring[k])),
         typename Mesh::Vertex_index(static_cast<typename Mesh::size_type>(L.ring[(k + 1) % L.n()]))}};
      const auto f = CGAL::Euler::add_face(T, W);
      if(f == Mesh::null_face()) throw Numerical_failure("a star could not be cut open");
      put(parent, f, L.petal_parent[k]);
      L.petal.push_back(std::size_t(f));
    }
  }
  if(W.number_of_removed_vertices() || W.number_of_removed_halfedges() || W.number_of_removed_faces())
    throw Numerical_failure("the cut-open mesh has unused elements");
  sol.wid.assign(num_vertices(W), 0);
  for(std::size_t v = 0; v < sol.wid.size(); ++v) sol.wid[v] = v;
  sol.star_of_face.assign(num_faces(W), -1);
  sol.petal_k.assign(num_faces(W), 0);
  sol.parent.resize(num_faces(W));
  for(auto f : faces(W)) sol.parent[std::size_t(f)] = get(parent, f);
  for(std::size_t s = 0; s < sol.stars.size(); ++s)
  {
    Star_layout& L = sol.stars[s];
    for(std::size_t c : L.copy) sol.wid[c] = no_id;
    for(std::size_t k = 0; k < L.n(); ++k)
    {
      sol.star_of_face[L.petal[k]] = int(s);
      sol.petal_k[L.petal[k]] = k;
      std::array<std::size_t, 3> c{{0, 0, 0}};
      for(auto h : CGAL::halfedges_around_face(W.halfedge(typename Mesh::Face_index(static_cast<typename Mesh::size_type>(L.petal[k]))), W))
      {
        const std::size_t t = std::size_t(W.target(h));
        c[t == L.copy[k] ? 0 : t == L.ring[k] ? 1 : 2] = std::size_t(h);
      }
      L.corner.push_back(c);
    }
  }
}

// 4. (part) The four corner triangles of every quad-to-be Q_k = (q_k, b_k, b_{k+1}, q_{k+1}), with q_k
// from eq. (3) as a combination of corner values, and a reference quad in polar coordinates
// about p: q ↦ (0, c φ), b_k ↦ (a ρ_k, c φ_k), with ρ_k = |b_k − p|, φ_k the angle of the
// spoke (scaled to a full turn), a = s |K0| the target growth of the map along the spoke and
// c = |period| / 2π that of the vortex around it.
template <class S, class Solver, class FrameMap>
std::vector<Untangle_extension::Element> quad_corner_elements(const S& sol, const Solver& solver, const FrameMap& frames,
                                                              double s, const std::function<Eigen::Vector2d(int)>& value)
{
  using Mesh = typename S::Mesh;
  using H = typename Mesh::Halfedge_index;
  const Mesh& W = sol.W;
  auto rho = [&](std::size_t h) { return solver.corner_rotation(H(static_cast<typename Mesh::size_type>(h))); };
  auto point = [&](std::size_t v) { return to_vec3(W.point(typename Mesh::Vertex_index(static_cast<typename Mesh::size_type>(v)))); };
  std::vector<Untangle_extension::Element> out;
  for(const Star_layout& L : sol.stars)
  {
    const std::size_t n = L.n();
    std::vector<int> r(n); // rotation of the grid map from the chart of T_k to that of T_{k+1}
    Grid_map monodromy;
    for(std::size_t k = 0; k < n; ++k)
    {
      r[k] = ((rho(L.corner[(k + 1) % n][1]) - rho(L.corner[k][2])) % 4 + 4) % 4;
      const Grid_map xi{r[k], value(int(L.corner[(k + 1) % n][1])) - rotation(r[k]) * value(int(L.corner[k][2]))};
      monodromy = {(monodromy.r + xi.r) % 4, rotation(xi.r) * monodromy.t + xi.t};
    }
    const Vec3 p = point(L.copy[0]);
    std::vector<double> phi(n + 1, 0.0), radius(n);
    for(std::size_t k = 0; k < n; ++k)
    {
      const Vec3 a = point(L.ring[k]) - p, b = point(L.ring[(k + 1) % n]) - p;
      phi[k + 1] = phi[k] + std::atan2(a.cross(b).norm(), a.dot(b));
      radius[k] = a.norm();
    }
    for(std::size_t k = 0; k <= n; ++k) phi[k] *= 2 * CGAL_PI / phi[n];
    double mean_growth = 0;
    for(std::size_t k = 0; k < n; ++k) mean_growth += s * to_vec3(get(frames, sol.face[L.petal_parent[k]]).k0).norm() * radius[k] / double(n);
    double c = monodromy.t.norm() / (2 * CGAL_PI);
    if(!(c > 1e-9 * mean_growth)) c = mean_growth;
    for(std::size_t k = 0; k < n; ++k)
    {
      const std::size_t km = (k + n - 1) % n, kp = (k + 1) % n;
      const Eigen::Matrix2d half = 0.5 * Eigen::Matrix2d::Identity(), Rm = 0.5 * rotation(r[km]), Rp = 0.5 * rotation(-r[k]);
      const auto& h = L.corner;
      const Corner_combination q0 = {{int(h[k][0]), half}, {int(h[km][0]), Rm}, {int(h[k][1]), half}, {int(h[km][2]), -Rm}};
      const Corner_combination q1 = {{int(h[k][0]), half}, {int(h[kp][0]), Rp}, {int(h[kp][1]), -Rp}, {int(h[k][2]), half}};
      const Corner_combination b0 = {{int(h[k][1]), Eigen::Matrix2d::Identity()}};
      const Corner_combination b1 = {{int(h[k][2]), Eigen::Matrix2d::Identity()}};
      const double a = s * to_vec3(get(frames, sol.face[L.petal_parent[k]]).k0).norm();
      const Eigen::Vector2d R[4] = {{0, c * phi[k]}, {a * radius[k], c * phi[k]}, {a * radius[kp], c * phi[k + 1]}, {0, c * phi[k + 1]}};
      const Corner_combination* Q[4] = {&q0, &b0, &b1, &q1};
      const std::vector<int> verts = {int(L.copy[km]), int(L.copy[k]), int(L.copy[kp]), int(L.ring[k]), int(L.ring[kp])};
      for(int i = 0; i < 4; ++i) // the corner triangles (x_i, x_{i+1}, x_{i+2}) of the quad (q_k, b_k, b_{k+1}, q_{k+1})
      {
        Untangle_extension::Element E;
        for(int j = 0; j < 3; ++j) E.corner[std::size_t(j)] = *Q[(i + j) % 4];
        const auto ref = reference_triangle(R[i], R[(i + 1) % 4], R[(i + 2) % 4]);
        E.B = ref.first;
        E.weight = ref.second;
        E.vertices = verts;
        out.push_back(std::move(E));
      }
    }
  }
  return out;
}

// 5. Texture coordinates of the quads (eq. 3): q_k is the mean of p_k and p_{k-1}, q_{k+1} that
// of p_k and p_{k+1}, in T_k's chart, through the grid maps ξ between neighbouring petals.
template <class S, class Solver>
void quad_texture(S& sol, const Solver& solver)
{
  using H = typename S::Mesh::Halfedge_index;
  for(std::size_t s = 0; s < sol.stars.size(); ++s)
  {
    Star_layout& L = sol.stars[s];
    const std::size_t n = L.n();
    auto uv = [&](std::size_t h) { return sol.uv[h]; };
    std::vector<Grid_map> xi(n); // from the chart of T_k to that of T_{k+1}, through b_{k+1}
    Grid_map monodromy;
    for(std::size_t k = 0; k < n; ++k)
    {
      const std::size_t from = L.corner[k][2], to = L.corner[(k + 1) % n][1];
      xi[k].r = ((solver.corner_rotation(H(static_cast<typename S::Mesh::size_type>(to))) -
                  solver.corner_rotation(H(static_cast<typename S::Mesh::size_type>(from)))) % 4 + 4) % 4;
      xi[k].t = uv(to) - rotation(xi[k].r) * uv(from);
      monodromy = {(monodromy.r + xi[k].r) % 4, rotation(xi[k].r) * monodromy.t + xi[k].t};
    }
    L.quad_uv.resize(n);
    for(std::size_t k = 0; k < n; ++k)
    {
      const std::size_t km = (k + n - 1) % n, kp = (k + 1) % n;
      const Eigen::Vector2d pk = uv(L.corner[k][0]);
      const Eigen::Vector2d q0 = 0.5 * (pk + xi[km](uv(L.corner[km][0])));
      const Eigen::Vector2d q1 = 0.5 * (pk + xi[k].inverse()(uv(L.corner[kp][0])));
      L.quad_uv[k] = {{q0, uv(L.corner[k][1]), uv(L.corner[k][2]), q1}};
    }
    Quad_star q;
    q.vertex = L.center;
    q.index = L.quarter_index / 4;
    q.valence = n;
    q.monodromy_rotation = monodromy.r;
    q.period = {{monodromy.t.x(), monodromy.t.y()}};
    q.refined = L.refined;
    sol.report.stars.push_back(q);
  }
}

// The report of the cut-open solve, on the input: singularities and cut paths on input
// descriptors (a cut path along refined edges by the input edges it runs along), flips of the
// output's triangles by the input faces they lie in.
template <class S, class Report, class Solver>
void report_on_input(S& sol, const Report& C, const Solver& solver)
{
  using Mesh = typename S::Mesh;
  const Mesh& W = sol.W;
  auto& R = sol.report.parameterization;
  const std::size_t nv = sol.vertex.size();
  R.density = std::ldexp(C.density, -sol.length_exponent); // per unit of the input
  R.rounding = C.rounding;
  R.energy_first_pass = C.energy_first_pass;
  R.energy = C.energy;
  for(const auto& x : C.singularities)
  {
    const std::size_t w = sol.wid[std::size_t(x.vertex)];
    if(w == no_id || w >= nv) throw Numerical_failure("the refinement around a positive-index vertex made a singular vertex");
    R.singularities.push_back({sol.vertex[w], x.quarter_index, x.type});
  }
  for(const auto& v : C.singularities_near_flips)
    if(sol.wid[std::size_t(v)] < nv) R.singularities_near_flips.push_back(sol.vertex[sol.wid[std::size_t(v)]]);
  auto input_halfedge = W.template property_map<typename Mesh::Halfedge_index, std::size_t>("h:input").first;
  for(const auto& P : C.cut_paths)
  {
    Cut_path_transition<typename S::halfedge_descriptor> t;
    for(auto h : P.halfedges)
    {
      const std::size_t i = get(input_halfedge, h);
      if(i != no_id && (t.halfedges.empty() || t.halfedges.back() != sol.halfedge[i])) t.halfedges.push_back(sol.halfedge[i]);
    }
    t.matching = P.matching;
    t.gap_first_pass = P.gap_first_pass;
    t.gap = P.gap;
    R.cut_paths.push_back(std::move(t));
  }
  using EK = CGAL::Exact_predicates_inexact_constructions_kernel;
  for(auto f : faces(W))
  {
    if(sol.star_of_face[std::size_t(f)] >= 0) continue;
    std::array<EK::Point_2, 3> p;
    int c = 0;
    for(auto h : CGAL::halfedges_around_face(W.halfedge(f), W)) p[std::size_t(c++)] = EK::Point_2(sol.uv[std::size_t(h)].x(), sol.uv[std::size_t(h)].y());
    if(CGAL::orientation(p[0], p[1], p[2]) != CGAL::LEFT_TURN) R.flipped_face_indices.push_back(sol.parent[std::size_t(f)]);
  }
  R.flipped_faces = R.flipped_face_indices.size();
  std::sort(R.flipped_face_indices.begin(), R.flipped_face_indices.end());
  R.flipped_face_indices.erase(std::unique(R.flipped_face_indices.begin(), R.flipped_face_indices.end()), R.flipped_face_indices.end());
  R.flipped_faces_before_stiffening = C.flipped_faces_before_stiffening;
  R.stiffening_rounds = C.stiffening_rounds;
  R.stiffening_stopped = C.stiffening_stopped;
  R.seam_max_error = C.seam_max_error;
  R.cone_max_error = C.cone_max_error;
  R.feature_edges = C.feature_edges;
  R.unaligned_feature_edges = C.unaligned_feature_edges;
  R.released_feature_edges = C.released_feature_edges;
  R.feature_release_rounds = C.feature_release_rounds;
  R.feature_max_error = C.feature_max_error;
  R.factorizations = C.factorizations;
  R.untangle = C.untangle;
  for(const auto& t : C.timings) R.timings.push_back(t);
  sol.report.cut_graph = solver.cut_graph_report();
}

// The period jumps of W: its own rotations less the input's residuals (exact integers).
template <class S, class FrameMap>
std::vector<int> working_period_jumps(const S& sol, const FrameMap& frames)
{
  using Mesh = typename S::Mesh;
  const Mesh& W = sol.W;
  auto residual = W.template property_map<typename Mesh::Halfedge_index, double>("h:residual").first;
  const std::vector<double> delta = frame_rotations(W, W.points(), [&](typename Mesh::Face_index f) { return get(frames, sol.face[sol.parent[std::size_t(f)]]); },
                                                    get(CGAL::face_index, W), get(CGAL::halfedge_index, W));
  std::vector<int> jump(num_halfedges(W), 0);
  for(auto h : halfedges(W))
    if(!is_border_edge(h, W)) jump[std::size_t(h)] = int(std::lround(delta[std::size_t(h)] - get(residual, h)));
  return jump;
}

// 4. The QuadCover solve of the cut-open mesh, with the input's field and matchings and the
// fold-over removal over its triangles and the quads' corners. Fills sol.uv and the report.
template <class S, class FrameMap, class NP>
void solve_cut_open(S& sol, const FrameMap& frames, const std::vector<double>& user_weight, const std::vector<char>& feature,
                    const NP& np, double diagonal)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using Mesh = typename S::Mesh;
  const Mesh& W = sol.W;
  const std::size_t nf = num_faces(W);
  auto W_frames = boost::make_function_property_map<typename Mesh::Face_index>(
    [&](typename Mesh::Face_index f) { return get(frames, sol.face[sol.parent[std::size_t(f)]]); });
  std::vector<double> weight(nf);
  for(std::size_t f = 0; f < nf; ++f) weight[f] = user_weight[sol.parent[f]] * (sol.star_of_face[f] >= 0 ? petal_weight : 1.0);
  std::vector<int> jump = working_period_jumps(sol, frames);
  const auto fim = get(CGAL::face_index, W);
  const auto him = get(CGAL::halfedge_index, W);
  // The input's feature edges, and their pieces where a star's refinement split them; not the
  // spokes of a cut-open star (its centre is rebuilt as quads)
  auto input = W.template property_map<typename Mesh::Halfedge_index, std::size_t>("h:input").first;
  std::vector<char> W_feature(num_edges(W), 0);
  for(auto e : edges(W))
  {
    const auto h = halfedge(e, W);
    W_feature[std::size_t(e)] = !feature.empty() && get(input, h) != no_id && feature[get(input, h)] &&
                                sol.wid[std::size_t(source(h, W))] != no_id && sol.wid[std::size_t(target(h, W))] != no_id;
  }
  Seamless_parameterizer<Mesh> solver(
    W, W_frames,
    parameters::combine(parameters::feature_edge_map(boost::make_iterator_property_map(W_feature.begin(), get(CGAL::edge_index, W))),
                        parameters::period_jump_map(boost::make_iterator_property_map(jump.begin(), get(CGAL::halfedge_index, W))),
                        parameters::face_weight_map(boost::make_iterator_property_map(weight.begin(), fim)),
                        parameters::integer_singularities(choose_parameter(get_parameter(np, internal_np::integer_singularities), false)),
                        parameters::linear_solver(choose_parameter(get_parameter(np, internal_np::linear_solver), Linear_solver::automatic))));
  // the density per unit of the input, converted to W's normalized units
  const std::size_t quads = quad_count_of(np); // parameters::quad_count(): the density from the first pass
  const double s = quads > 0 ? solver.density_for_quad_count(quads)
                             : std::ldexp(density_of(np, std::ldexp(diagonal, sol.length_exponent)), sol.length_exponent);
  Untangle_extension extension;
  extension.skip_face.assign(nf, 0);
  for(std::size_t f = 0; f < nf; ++f) extension.skip_face[f] = sol.star_of_face[f] >= 0;
  extension.elements = [&](const std::function<Eigen::Vector2d(int)>& value) {
    return quad_corner_elements(sol, solver, frames, s, value);
  };
  sol.uv.assign(num_halfedges(W), Eigen::Vector2d::Zero());
  const auto C = solver.solve(boost::make_iterator_property_map(sol.uv.begin(), him),
                              parameters::combine(parameters::density(s),
                                                  parameters::rounding(choose_parameter(get_parameter(np, internal_np::rounding),
                                                                                       solver.default_rounding())),
                                                  parameters::stiffening_rounds(choose_parameter(get_parameter(np, internal_np::stiffening_rounds), 0)),
                                                  parameters::untangle(choose_parameter(get_parameter(np, internal_np::untangle), true)),
                                                  CGAL::Named_function_parameters<const Untangle_extension*, internal_np::untangle_extension_t>(
                                                    sol.stars.empty() ? nullptr : &extension)));
  quad_texture(sol, solver);
  report_on_input(sol, C, solver);
}

// Step 1 (Algorithm 1, lines 1-2): the index of every vertex on the input, which also
// validates the mesh, and the working copy of the input in normalized points, carrying the
// residual rotations ε (see frame_rotations()).
template <class TM>
struct Input_analysis
{
  std::vector<int> jump; // the period jumps, by halfedge index
  std::vector<Singularity<typename boost::graph_traits<TM>::vertex_descriptor>> singularities;
  std::vector<double> user_weight; // parameters::face_weight_map(), by face index
  std::vector<char> feature;       // parameters::feature_edge_map(), by halfedge index (empty: none)
  std::size_t cancelled_cone_pairs = 0; // cancel_cone_pairs(), before the singularities
};

template <class S, class TM, class FrameMap, class NP>
Input_analysis<TM> analyze_input(S& sol, const TM& tm, const FrameMap& frames, const NP& np)
{
  const auto vpm = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                                      get_const_property_map(CGAL::vertex_point, tm));
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  const auto him = CGAL::get_initialized_halfedge_index_map(tm, np);
  Input_analysis<TM> A;
  A.jump.assign(num_halfedges(tm), 0);
  const auto jump_map = boost::make_iterator_property_map(A.jump.begin(), him);
  compute_period_jumps(tm, frames, jump_map, np); // checks the mesh, once for all stages
  const auto checked = parameters::combine(np, CGAL::Named_function_parameters<bool, internal_np::mesh_checked_t>(true));
  A.singularities = compute_singularities(tm, jump_map, checked);
  if constexpr(CGAL::parameters::is_default_parameter<NP, internal_np::period_jump_map_t>::value &&
               CGAL::parameters::is_default_parameter<NP, internal_np::matching_map_t>::value)
    A.cancelled_cone_pairs = cancel_cone_pairs(tm, jump_map, cone_cancellation_distance_of(tm, np), A.singularities, checked);
  A.user_weight = face_weights(tm, fim, np);
  A.feature = feature_halfedges(tm, him, np);
  const auto normalized = normalized_point_map(tm, vpm); // see normalized_points.h
  sol.centre = normalized.centre;
  sol.length_exponent = normalized.exponent;
  std::vector<double> residual = frame_rotations(tm, normalized, [&](auto f) { return get(frames, f); }, fim, him);
  for(std::size_t h = 0; h < residual.size(); ++h) residual[h] -= A.jump[h];

  sol.vertex.resize(num_vertices(tm));
  sol.face.resize(num_faces(tm));
  sol.halfedge.resize(num_halfedges(tm));
  for(auto v : vertices(tm)) sol.vertex[get(vim, v)] = v;
  for(auto f : faces(tm)) sol.face[get(fim, f)] = f;
  for(auto h : halfedges(tm)) sol.halfedge[get(him, h)] = h;
  make_working_mesh(sol, tm, normalized, vim, him, residual);
  return A;
}

// Step 2 (lines 3-5): the stars of the vertices of positive integral index, in vertex order,
// refined into clean disks (star_refinement.h), then cut open: p gets one copy p_k per petal.
template <class S, class Singularities, class VIM, class NP>
void find_refine_and_cut_stars(S& sol, const Singularities& singularities, const VIM& vim, const NP& np)
{
  using W_mesh = typename S::Mesh;
  std::vector<char> singular(sol.vertex.size(), 0);
  std::vector<std::size_t> centers;
  const bool stars = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::positive_index_stars), true);
  for(const auto& x : singularities)
  {
    singular[get(vim, x.vertex)] = 1;
    if(stars && x.kind() == Singularity_class::positive_integer)
    {
      centers.push_back(get(vim, x.vertex));
      sol.stars.emplace_back();
      sol.stars.back().center = centers.back();
      sol.stars.back().quarter_index = x.quarter_index;
    }
  }
  std::sort(sol.stars.begin(), sol.stars.end(), [](const Star_layout& a, const Star_layout& b) { return a.center < b.center; });
  std::sort(centers.begin(), centers.end());
  sol.steps = refine_around_stars(sol.W, centers, singular,
                                  sol.W.template property_map<typename W_mesh::Face_index, std::size_t>("f:parent").first,
                                  sol.W.template property_map<typename W_mesh::Halfedge_index, double>("h:residual").first,
                                  sol.W.template property_map<typename W_mesh::Halfedge_index, std::size_t>("h:input").first);
  sol.working_ids = num_vertices(sol.W);
  collect_stars(sol);
  cut_open(sol);
}

// Poincaré–Hopf on the result: the map's singularities and the stars are the input field's,
// vertex by vertex, and each component's indices sum to its Euler characteristic.
template <class S, class TM, class FrameMap, class NP>
void check_indices_on_input(S& sol, const TM& tm, const FrameMap& frames, const Input_analysis<TM>& A, const NP& np)
{
  const auto vpm = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                                      get_const_property_map(CGAL::vertex_point, tm));
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  const auto him = CGAL::get_initialized_halfedge_index_map(tm, np);
  auto& R = sol.report.parameterization;
  std::vector<int> quarter(sol.vertex.size(), 0), expected(sol.vertex.size(), 0);
  for(const auto& x : A.singularities) expected[get(vim, x.vertex)] = x.quarter_index;
  for(const auto& x : R.singularities) quarter[get(vim, x.vertex)] = x.quarter_index;
  for(const Star_layout& L : sol.stars) quarter[L.center] = L.quarter_index;
  for(std::size_t v = 0; v < quarter.size(); ++v)
    if(quarter[v] != expected[v])
      throw Numerical_failure("the index of vertex " + std::to_string(v) + " in the map (" + std::to_string(quarter[v] / 4.0) +
                              ") is not the field's (" + std::to_string(expected[v] / 4.0) + ")");
  R.index_sums = index_sums(tm, vpm, frames, quarter, A.jump, vim, fim, him);
  check_index_sums(R.index_sums);
}

// Algorithm 1 up to the output mesh. Throws before any output is written.
template <class TM, class FrameMap, class NP>
auto solve_with_quad_stars(const TM& tm, const FrameMap& frames, const NP& np)
{
  Stage_clock clock;
  Quad_star_solution<TM, CGAL::Epick::Point_3> sol;
  // 1. the index of every vertex, the working copy
  const Input_analysis<TM> A = analyze_input(sol, tm, frames, np);
  const double analysis_time = clock.lap();
  // 2. the stars, refined and cut open
  find_refine_and_cut_stars(sol, A.singularities, CGAL::get_initialized_vertex_index_map(tm, np), np);
  const double refinement_time = clock.lap();
  // 3. the solve of the cut-open mesh (line 8) and the quads' texture coordinates (lines 9-12)
  solve_cut_open(sol, frames, A.user_weight, A.feature, np, bounding_box_diagonal(sol.W));
  auto& R = sol.report.parameterization;
  R.cancelled_cone_pairs = A.cancelled_cone_pairs; // the cut-open mesh is solved with the input's jumps
  double solve_time = 0; // the solve's own stages, within this lap
  for(const auto& t : R.timings) solve_time += t.second;
  R.timings.insert(R.timings.begin(), {{"input_analysis", analysis_time}, {"refinement_and_cut", refinement_time}});
  R.timings.emplace_back("quad_stars", (std::max)(0.0, clock.lap() - solve_time));
  for(const Star_layout& L : sol.stars) sol.report.refined_stars += L.refined;
  sol.report.refinement_vertices = sol.working_ids - sol.vertex.size();
  // 4. what it claims: every index where the field has it
  check_indices_on_input(sol, tm, frames, A, np);
  return sol;
}

} // namespace internal
} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_INTERNAL_QUAD_STAR_SOLVE_H
