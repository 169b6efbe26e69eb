// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_QUAD_COVER_POSITIVE_INDEX_STARS_H
#define CGAL_QUAD_COVER_POSITIVE_INDEX_STARS_H

/// \file positive_index_stars.h
/// QuadCover extended to singularities of positive integral index (paper §5.2, Algorithm 1;
/// DESIGN §4): the star of each such vertex is cut open, the cut-open mesh is parameterized,
/// and the star is rebuilt as degenerate quads whose texture coordinates follow eq. (3).

#include <CGAL/Quad_cover/errors.h>
#include <CGAL/Quad_cover/parameterize.h>
#include <CGAL/Quad_cover/parameters.h>
#include <CGAL/Quad_cover/quad_star_checks.h>
#include <CGAL/Quad_cover/singularities.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>

#include <boost/property_map/property_map.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Quad_cover {

/// \ingroup PkgQuadCoverRef
/// One vertex of positive integral index and the degenerate quad star that replaced it.
struct Quad_star
{
  std::size_t vertex = 0;  ///< the centre `p`: its position in the input's `vertices()` range
  int index = 0;           ///< `ind(p)`, in 1, 2, …
  std::size_t valence = 0; ///< the number of quads `Q_k` (the valence of `p`)
  /// The transition accumulated once around the star, `x ↦ J^r x + period`, is the monodromy of
  /// the map around `p`: `r` is 0 for an integral index, and `period` is the vortex's period
  /// (for the height field of a sphere, `(0, 2πk)`), integral once the gaps are rounded.
  int monodromy_rotation = 0;
  std::array<double, 2> period{{0, 0}}; ///< see `monodromy_rotation`
  /// whether the star was refined first (its ring touched the border or another star's ring):
  /// its spokes were split at their midpoints, which are the outer corners of its quads
  bool refined = false;
};

/// \ingroup PkgQuadCoverRef
/// What `parameterize_with_quad_stars()` produced.
template <class VertexDescriptor, class HalfedgeDescriptor>
struct Quad_star_parameterization_report
{
  /// The solve of the cut-open mesh, with its singularities and cut paths expressed on the
  /// input mesh (the stars' centres and spokes do not occur in them). `flipped_faces` counts
  /// the output's triangles only (the quads are judged by `check`);
  /// `flipped_faces_before_stiffening` counts the triangles of the cut-open mesh.
  Parameterization_report<VertexDescriptor, HalfedgeDescriptor> parameterization;
  std::vector<Quad_star> stars; ///< one per resolved vertex, in vertex order
  /// the cut graph of the cut-open mesh: each star's hole is one more boundary loop
  Cut_graph_report cut_graph;
  Quad_star_check_report check; ///< the exact checks of every star in the output
};

namespace internal {

struct Star_layout
{
  std::size_t center = 0;
  int quarter_index = 0;
  std::vector<std::size_t> ring;  // a_k, input vertex positions, counter-clockwise
  std::vector<std::size_t> petal; // T_k = (p, a_k, a_{k+1}), input face positions
  // Refined star: m_k, the midpoints of the spokes (numbered after the input vertices), split
  // T_k into the new petal (p, m_k, m_{k+1}) and the outer triangles (m_k, a_k, a_{k+1}),
  // (m_k, a_{k+1}, m_{k+1}), whose corner values are outer_uv[k][0], [1] in that order.
  bool refined = false;
  std::vector<std::size_t> mid;
  std::vector<std::array<std::array<Eigen::Vector2d, 3>, 2>> outer_uv;
  std::vector<std::array<Eigen::Vector2d, 4>> quad_uv; // Q_k = (q_k, b_k, b_{k+1}, q_{k+1}) in the chart of T_k
  // b_k: the outer corners of the quads (a_k, or m_k when refined)
  std::size_t b(std::size_t k) const { return refined ? mid[k % mid.size()] : ring[k % ring.size()]; }
};

template <class TM>
struct Quad_star_solution
{
  using vertex_descriptor = typename boost::graph_traits<TM>::vertex_descriptor;
  using halfedge_descriptor = typename boost::graph_traits<TM>::halfedge_descriptor;
  using face_descriptor = typename boost::graph_traits<TM>::face_descriptor;

  std::vector<vertex_descriptor> vertex;              // by input position
  std::vector<face_descriptor> face;                  // by input position
  std::vector<int> star_of_face;                      // -1, or the star whose petal the face is
  std::vector<std::size_t> petal_k;                   // for a petal T_k: k
  std::vector<std::array<Eigen::Vector2d, 3>> corner; // non-petal faces: corners in halfedges_around_face order
  std::vector<Star_layout> stars;
  std::size_t vertices_with_midpoints = 0;            // input vertices, then the midpoints m_k
  Quad_star_parameterization_report<vertex_descriptor, halfedge_descriptor> report;
};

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

// Relative weight of a petal T_k in the energy of the cut-open mesh.
constexpr double petal_weight = 1e-6;

// Everything except touching an output mesh: input analysis, the stars, the cut-open mesh and its
// solve, and the texture coordinates of eq. (3). Throws before any output is written.
template <class TM, class FrameMap, class NP>
Quad_star_solution<TM> solve_with_quad_stars(const TM& tm, const FrameMap& frames, const NP& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using GT = typename GetGeomTraits<TM, NP>::type;
  using Point_3 = typename GT::Point_3;
  using Vector_3 = typename GT::Vector_3;
  using halfedge_descriptor = typename boost::graph_traits<TM>::halfedge_descriptor;
  using Cut_mesh = CGAL::Surface_mesh<Point_3>;
  using cm_halfedge = typename Cut_mesh::Halfedge_index;
  constexpr std::size_t none = std::size_t(-1);

  Stage_clock clock;
  Quad_star_solution<TM> S;
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  const auto him = CGAL::get_initialized_halfedge_index_map(tm, np);

  // 1. Index of every vertex on the input (Algorithm 1, lines 1-2). This also validates the mesh.
  std::vector<int> jump(num_halfedges(tm), 0);
  const auto jump_map = boost::make_iterator_property_map(jump.begin(), him);
  compute_period_jumps(tm, frames, jump_map, np);
  const auto checked = parameters::combine(np, CGAL::Named_function_parameters<bool, internal_np::mesh_checked_t>(true));
  const auto input_singularities = compute_singularities(tm, jump_map, checked);
  const double analysis_time = clock.lap();

  const std::size_t nv = num_vertices(tm), nf = num_faces(tm);
  S.vertex.resize(nv);
  S.face.resize(nf);
  for(auto v : vertices(tm)) S.vertex[get(vim, v)] = v;
  for(auto f : faces(tm)) S.face[get(fim, f)] = f;
  auto label = [&](std::size_t i) {
    const Point_3 p = get(vpm, S.vertex[i]);
    return vertex_label(i, CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  };

  // 2. The stars to cut open (lines 3-5), in vertex order.
  if(choose_parameter(get_parameter(np, internal_np::positive_index_stars), true))
    for(const auto& s : input_singularities)
      if(s.kind() == Singularity_class::positive_integer)
      {
        Star_layout L;
        L.center = get(vim, s.vertex);
        L.quarter_index = s.quarter_index;
        halfedge_descriptor g = opposite(halfedge(s.vertex, tm), tm); // p -> a_0
        const halfedge_descriptor g0 = g;
        do
        {
          L.ring.push_back(get(vim, target(g, tm)));
          L.petal.push_back(get(fim, face(g, tm)));
          g = opposite(prev(g, tm), tm);
        } while(g != g0);
        S.stars.push_back(std::move(L));
      }
  std::sort(S.stars.begin(), S.stars.end(), [](const Star_layout& a, const Star_layout& b) { return a.center < b.center; });

  // Stars must be disjoint interior stars, or the cut-open mesh is not manifold (DESIGN §4.6).
  // A star whose ring touches the border or another star's ring is refined: its spokes are split
  // at their midpoints, which become its new ring. Stars that share a face are refused.
  std::vector<int> center_of(nv, -1), ring_of(nv, -1);
  for(std::size_t k = 0; k < S.stars.size(); ++k) center_of[S.stars[k].center] = int(k);
  for(std::size_t k = 0; k < S.stars.size(); ++k)
    for(std::size_t a : S.stars[k].ring)
    {
      if(center_of[a] >= 0)
        throw Invalid_input("the stars of the positive-index vertices " + label(S.stars[k].center) + " and " + label(a) +
                            " share a face; refine the mesh between them");
      if(is_border(S.vertex[a], tm)) S.stars[k].refined = true;
      if(ring_of[a] >= 0 && ring_of[a] != int(k)) S.stars[k].refined = S.stars[std::size_t(ring_of[a])].refined = true;
      ring_of[a] = int(k);
    }
  std::size_t next_id = nv;
  for(Star_layout& L : S.stars)
    if(L.refined)
      for(std::size_t j = 0; j < L.ring.size(); ++j) L.mid.push_back(next_id++);
  S.vertices_with_midpoints = next_id;
  S.star_of_face.assign(nf, -1);
  S.petal_k.assign(nf, 0);
  for(std::size_t k = 0; k < S.stars.size(); ++k)
    for(std::size_t j = 0; j < S.stars[k].petal.size(); ++j)
    {
      S.star_of_face[S.stars[k].petal[j]] = int(k);
      S.petal_k[S.stars[k].petal[j]] = j;
    }

  // 3. The cut-open mesh (DESIGN §4.1): every centre gets one copy p_k per petal. Vertices: the
  // input's in order (without the centres), the midpoints, the copies. Faces: the input's in
  // order, a refined petal followed by its two outer triangles.
  std::vector<Point_3> points;
  const std::size_t nx = S.vertices_with_midpoints;
  std::vector<std::size_t> cm_vertex(nx, none), input_vertex, copy_base(S.stars.size());
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> mid_of; // spoke (smaller, larger) -> midpoint
  for(std::size_t i = 0; i < nv; ++i)
    if(center_of[i] < 0)
    {
      cm_vertex[i] = points.size();
      input_vertex.push_back(i);
      points.push_back(get(vpm, S.vertex[i]));
    }
  for(const Star_layout& L : S.stars)
    for(std::size_t j = 0; j < L.mid.size(); ++j)
    {
      cm_vertex[L.mid[j]] = points.size();
      input_vertex.push_back(none);
      points.push_back(CGAL::midpoint(get(vpm, S.vertex[L.center]), get(vpm, S.vertex[L.ring[j]])));
      mid_of[std::minmax(L.center, L.ring[j])] = L.mid[j];
    }
  for(std::size_t k = 0; k < S.stars.size(); ++k)
  {
    copy_base[k] = points.size();
    for(std::size_t j = 0; j < S.stars[k].ring.size(); ++j) points.push_back(get(vpm, S.vertex[S.stars[k].center]));
  }
  std::vector<std::array<std::size_t, 3>> triangles;
  std::vector<std::size_t> parent, first_cm_face(nf); // per cm face: its input face; per input face: its first cm face
  for(std::size_t i = 0; i < nf; ++i)
  {
    first_cm_face[i] = triangles.size();
    if(S.star_of_face[i] >= 0)
    {
      const Star_layout& L = S.stars[std::size_t(S.star_of_face[i])];
      const std::size_t j = S.petal_k[i], p = copy_base[std::size_t(S.star_of_face[i])] + j;
      triangles.push_back({{p, cm_vertex[L.b(j)], cm_vertex[L.b(j + 1)]}});
      if(L.refined)
      {
        triangles.push_back({{cm_vertex[L.mid[j]], cm_vertex[L.ring[j]], cm_vertex[L.ring[(j + 1) % L.ring.size()]]}});
        triangles.push_back({{cm_vertex[L.mid[j]], cm_vertex[L.ring[(j + 1) % L.ring.size()]], cm_vertex[L.b(j + 1)]}});
      }
    }
    else
    {
      std::array<std::size_t, 3> t;
      int c = 0;
      for(auto h : CGAL::halfedges_around_face(halfedge(S.face[i], tm), tm)) t[std::size_t(c++)] = cm_vertex[get(vim, target(h, tm))];
      triangles.push_back(t);
    }
    parent.resize(triangles.size(), i);
  }
  Cut_mesh cm;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, triangles, cm);
  if(num_faces(cm) != triangles.size()) throw Numerical_failure("the cut-open mesh could not be built");
  const std::size_t ncf = triangles.size();

  // The field and the input's matchings, carried over: a cut-open edge lies on the input edge
  // of its parent face whose points (ends, and midpoint if the edge was split) contain both of
  // its ends; an edge inside a parent face has matching 0; the spokes are border edges now.
  std::vector<Frame<Vector_3>> cm_frames(ncf);
  for(std::size_t i = 0; i < ncf; ++i) cm_frames[i] = get(frames, S.face[parent[i]]);
  std::vector<std::size_t> cm_to_x(points.size(), none); // cut-open vertex -> input vertex or midpoint
  for(std::size_t x = 0; x < nx; ++x)
    if(cm_vertex[x] != none) cm_to_x[cm_vertex[x]] = x;
  std::vector<int> cm_matching(num_halfedges(cm), 0);
  std::vector<halfedge_descriptor> input_halfedge(num_halfedges(cm), boost::graph_traits<TM>::null_halfedge());
  auto cm_corner = [&](std::size_t i, std::size_t cm_target) {
    for(cm_halfedge h : CGAL::halfedges_around_face(cm.halfedge(typename Cut_mesh::Face_index(i)), cm))
      if(std::size_t(cm.target(h)) == cm_target) return h;
    return cm_halfedge();
  };
  for(std::size_t i = 0; i < ncf; ++i)
    for(cm_halfedge g : CGAL::halfedges_around_face(cm.halfedge(typename Cut_mesh::Face_index(i)), cm))
    {
      const std::size_t x = cm_to_x[std::size_t(cm.source(g))], y = cm_to_x[std::size_t(cm.target(g))];
      if(x == none || y == none) continue; // at a copy p_k: a spoke, now border
      for(auto h : CGAL::halfedges_around_face(halfedge(S.face[parent[i]], tm), tm))
      {
        const std::size_t s0 = get(vim, source(h, tm)), t0 = get(vim, target(h, tm));
        const auto m = mid_of.find(std::minmax(s0, t0));
        auto on = [&](std::size_t z) { return z == s0 || z == t0 || (m != mid_of.end() && z == m->second); };
        if(on(x) && on(y))
        {
          input_halfedge[std::size_t(g)] = h;
          cm_matching[std::size_t(g)] = ((jump[get(him, h)] % 4) + 4) % 4;
          break;
        }
      }
    }

  // 4. The QuadCover solve of the cut-open mesh (line 8).
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for(const Point_3& p : points)
    for(int c = 0; c < 3; ++c)
    {
      lo[c] = (std::min)(lo[c], CGAL::to_double(p[c]));
      hi[c] = (std::max)(hi[c], CGAL::to_double(p[c]));
    }
  const double diagonal = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                                    (hi[2] - lo[2]) * (hi[2] - lo[2]));
  constexpr bool has_density = !CGAL::parameters::is_default_parameter<NP, internal_np::density_t>::value;
  constexpr bool has_length = !CGAL::parameters::is_default_parameter<NP, internal_np::target_edge_length_t>::value;
  const double given_s = choose_parameter(get_parameter(np, internal_np::density), 1.0);
  const double given_h = choose_parameter(get_parameter(np, internal_np::target_edge_length), 1.0);
  const double s = has_length ? 1 / given_h : (has_density ? given_s : 50 / diagonal);

  // The petals only place the copies p_k: their energy is scaled down so that the ring is
  // free, as it is in the output, where the quads replace them (DESIGN §4: v = k·φ with k
  // from the faces outside the stars). Each p_k still minimizes its petal's energy.
  std::vector<double> cm_weight(ncf, 1.0);
  if constexpr(!CGAL::parameters::is_default_parameter<NP, internal_np::face_weight_map_t>::value)
    for(std::size_t i = 0; i < ncf; ++i) cm_weight[i] = double(get(get_parameter(np, internal_np::face_weight_map), S.face[parent[i]]));
  for(std::size_t i = 0; i < nf; ++i)
    if(S.star_of_face[i] >= 0) cm_weight[first_cm_face[i]] *= petal_weight;
  const auto cm_fim = get(CGAL::face_index, cm);
  const auto cm_him = get(CGAL::halfedge_index, cm);
  Seamless_parameterizer<Cut_mesh> solver(
    cm, boost::make_iterator_property_map(cm_frames.begin(), cm_fim),
    parameters::combine(parameters::matching_map(boost::make_iterator_property_map(cm_matching.begin(), cm_him)),
                        parameters::face_weight_map(boost::make_iterator_property_map(cm_weight.begin(), cm_fim)),
                        parameters::integer_singularities(choose_parameter(get_parameter(np, internal_np::integer_singularities), false)),
                        parameters::linear_solver(choose_parameter(get_parameter(np, internal_np::linear_solver), Linear_solver::automatic))));
  std::vector<Eigen::Vector2d> cm_uv(num_halfedges(cm), Eigen::Vector2d::Zero());
  auto cm_report = solver.solve(boost::make_iterator_property_map(cm_uv.begin(), cm_him),
                                parameters::combine(parameters::density(s),
                                                    parameters::rounding(choose_parameter(get_parameter(np, internal_np::rounding), Rounding::direct)),
                                                    parameters::stiffening_rounds(choose_parameter(get_parameter(np, internal_np::stiffening_rounds), 0))));
  clock.lap();

  // The report, on the input mesh.
  auto& R = S.report.parameterization;
  R.density = cm_report.density;
  R.energy_first_pass = cm_report.energy_first_pass;
  R.energy = cm_report.energy;
  for(const auto& x : cm_report.singularities)
    if(input_vertex[std::size_t(x.vertex)] != none) // (a midpoint has index 0)
      R.singularities.push_back({S.vertex[input_vertex[std::size_t(x.vertex)]], x.quarter_index, x.type});
  for(const auto& P : cm_report.cut_paths)
  {
    Cut_path_transition<halfedge_descriptor> t;
    for(cm_halfedge h : P.halfedges) t.halfedges.push_back(input_halfedge[std::size_t(h)]);
    t.matching = P.matching;
    t.gap_first_pass = P.gap_first_pass;
    t.gap = P.gap;
    R.cut_paths.push_back(std::move(t));
  }
  R.flipped_faces_before_stiffening = cm_report.flipped_faces_before_stiffening;
  R.stiffening_rounds = cm_report.stiffening_rounds;
  R.seam_max_error = cm_report.seam_max_error;
  R.factorizations = cm_report.factorizations;
  S.report.cut_graph = solver.cut_graph_report();
  R.timings.emplace_back("input_analysis", analysis_time);
  for(const auto& t : cm_report.timings) R.timings.push_back(t);

  // 5. Texture coordinates of the output (lines 9-12).
  using EK = CGAL::Exact_predicates_inexact_constructions_kernel;
  auto flipped = [](const std::array<Eigen::Vector2d, 3>& w) {
    return CGAL::orientation(EK::Point_2(w[0].x(), w[0].y()), EK::Point_2(w[1].x(), w[1].y()),
                             EK::Point_2(w[2].x(), w[2].y())) != CGAL::LEFT_TURN;
  };
  S.corner.resize(nf);
  R.flipped_faces = 0;
  for(std::size_t i = 0; i < nf; ++i)
  {
    if(S.star_of_face[i] >= 0) continue;
    int c = 0;
    for(auto h : CGAL::halfedges_around_face(halfedge(S.face[i], tm), tm))
      S.corner[i][std::size_t(c++)] = cm_uv[std::size_t(cm_corner(first_cm_face[i], cm_vertex[get(vim, target(h, tm))]))];
    R.flipped_faces += flipped(S.corner[i]);
  }
  for(std::size_t k = 0; k < S.stars.size(); ++k)
  {
    Star_layout& L = S.stars[k];
    const std::size_t n = L.ring.size();
    // Per petal: the corners at p_k, a_k, a_{k+1}, and xi[k], the grid map from the chart of T_k
    // to that of T_{k+1} through their shared vertex a_{k+1} (corner_rotation() gives its rotation).
    std::vector<std::array<cm_halfedge, 3>> h(n);
    for(std::size_t j = 0; j < n; ++j)
    {
      const std::size_t f = first_cm_face[L.petal[j]];
      h[j] = {{cm_corner(f, copy_base[k] + j), cm_corner(f, cm_vertex[L.b(j)]), cm_corner(f, cm_vertex[L.b(j + 1)])}};
    }
    auto uv = [&](cm_halfedge g) { return cm_uv[std::size_t(g)]; };
    if(L.refined) // the outer triangles (m_k, a_k, a_{k+1}), (m_k, a_{k+1}, m_{k+1})
    {
      L.outer_uv.resize(n);
      for(std::size_t j = 0; j < n; ++j)
      {
        const std::size_t f = first_cm_face[L.petal[j]], a0 = cm_vertex[L.ring[j]], a1 = cm_vertex[L.ring[(j + 1) % n]];
        L.outer_uv[j][0] = {{uv(cm_corner(f + 1, cm_vertex[L.mid[j]])), uv(cm_corner(f + 1, a0)), uv(cm_corner(f + 1, a1))}};
        L.outer_uv[j][1] = {{uv(cm_corner(f + 2, cm_vertex[L.mid[j]])), uv(cm_corner(f + 2, a1)), uv(cm_corner(f + 2, cm_vertex[L.b(j + 1)]))}};
        R.flipped_faces += flipped(L.outer_uv[j][0]) + flipped(L.outer_uv[j][1]);
      }
    }
    std::vector<Grid_map> xi(n);
    Grid_map monodromy;
    for(std::size_t j = 0; j < n; ++j)
    {
      const cm_halfedge from = h[j][2], to = h[(j + 1) % n][1]; // both at a_{j+1}
      xi[j].r = ((solver.corner_rotation(to) - solver.corner_rotation(from)) % 4 + 4) % 4;
      xi[j].t = uv(to) - rotation(xi[j].r) * uv(from);
      monodromy = {(monodromy.r + xi[j].r) % 4, rotation(xi[j].r) * monodromy.t + xi[j].t};
    }
    // eq. (3): q_k is the mean of p_k and p_{k-1}, q_{k+1} that of p_k and p_{k+1}, in T_k's chart.
    L.quad_uv.resize(n);
    for(std::size_t j = 0; j < n; ++j)
    {
      const std::size_t jm = (j + n - 1) % n, jp = (j + 1) % n;
      const Eigen::Vector2d pk = uv(h[j][0]);
      const Eigen::Vector2d q0 = 0.5 * (pk + xi[jm](uv(h[jm][0])));
      const Eigen::Vector2d q1 = 0.5 * (pk + xi[j].inverse()(uv(h[jp][0])));
      L.quad_uv[j] = {{q0, uv(h[j][1]), uv(h[j][2]), q1}};
    }
    Quad_star q;
    q.vertex = L.center;
    q.index = L.quarter_index / 4;
    q.valence = n;
    q.monodromy_rotation = monodromy.r;
    q.period = {{monodromy.t.x(), monodromy.t.y()}};
    q.refined = L.refined;
    S.report.stars.push_back(q);
  }
  R.timings.emplace_back("quad_stars", clock.lap());
  return S;
}

template <class OutMesh, class UVMap>
void put_uv(UVMap& uv, typename boost::graph_traits<OutMesh>::halfedge_descriptor h, const Eigen::Vector2d& x)
{
  using UV = typename boost::property_traits<UVMap>::value_type;
  put(uv, h, UV(x.x(), x.y()));
}

} // namespace internal

/// \ingroup PkgQuadCoverRef
/// Computes the QuadCover parameterization of `tm` extended to singularities of positive
/// integral index (paper §5.2, Algorithm 1), and rebuilds `tm` accordingly.
///
/// Every interior vertex `p` with `ind(p)` ∈ {1, 2, …} is resolved: its star is cut open, the
/// cut-open mesh is parameterized as by `Seamless_parameterizer` (same options), and the star's
/// triangles `T_k = (p, a_k, a_{k+1})` are replaced by degenerate quads
/// `Q_k = (q_k, a_k, a_{k+1}, q_{k+1})`, where the `n` new vertices `q_k` all lie exactly at `p`
/// and `Q_{k−1}`, `Q_k` share the edge `(q_k, a_k)`. The texture coordinates of the `q_k` follow
/// eq. (3). On `tm` this means: `p` and its spokes are removed; the `q_k` and the quads are
/// added; the `q_k` bound a border cycle of zero-length edges (the star's inner loop);
/// every other vertex, halfedge and face keeps its descriptor. The map is linear on the
/// triangles and bilinear on the quads (see `evaluate_uv()`).
///
/// Vertices of positive index on the border carry no index and are left alone. A star whose ring
/// touches the border or the ring of another star is refined first (`Quad_star::refined`): each
/// spoke `(p, a_k)` is split at its midpoint `m_k` and `T_k` into `(p, m_k, m_{k+1})`,
/// `(m_k, a_k, a_{k+1})` and `(m_k, a_{k+1}, m_{k+1})`, with `T_k`'s frame; the `m_k` then take
/// the place of the `a_k` in the quads. Stars that share a face (adjacent centres) are refused
/// with an error naming both vertices, and `tm` is left as it was.
///
/// With `parameters::positive_index_stars(false)` nothing is cut: this is the classic
/// QuadCover map, written on the unchanged mesh.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph` and `HalfedgeListGraph` whose point map is writable
/// \tparam FaceFrameMap a `ReadablePropertyMap` from faces to `Frame<Kernel::Vector_3>`
/// \tparam UVMap a `WritablePropertyMap` from halfedges to a 2D point type constructible from two
///         doubles, as in `Seamless_parameterizer::solve()`; it must accept the new halfedges
///         (a `Surface_mesh` property map does)
/// \param tm the mesh, modified in place on success only
/// \param frames the frame field on the faces of `tm` (the quads do not get one)
/// \param uv receives the corner texture coordinates of every face of the output
/// \param np the options of `Seamless_parameterizer` and of its `solve()`, plus
///        `parameters::positive_index_stars()` and `parameters::face_origin_map()`
///        (output face → position of its input face)
/// \returns the report; its `check` is the result of `check_quad_stars()` on the output
/// \throws Invalid_input for invalid input (as `Seamless_parameterizer`) or stars that are not disjoint
/// \throws Numerical_failure if the solve fails
template <class TriangleMesh, class FaceFrameMap, class UVMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Quad_star_parameterization_report<typename boost::graph_traits<TriangleMesh>::vertex_descriptor,
                                  typename boost::graph_traits<TriangleMesh>::halfedge_descriptor>
parameterize_with_quad_stars(TriangleMesh& tm, const FaceFrameMap& frames, UVMap uv,
                             const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;

  internal::Quad_star_solution<TriangleMesh> S = internal::solve_with_quad_stars(tm, frames, np);
  auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point), get_property_map(CGAL::vertex_point, tm));
  auto origin = choose_parameter(get_parameter(np, internal_np::face_origin_map), CGAL::Constant_property_map<face_descriptor, std::size_t>(0));

  // Nothing below can fail: the mesh was validated and the stars are disjoint interior stars.
  for(std::size_t i = 0; i < S.face.size(); ++i)
  {
    if(S.star_of_face[i] >= 0) continue;
    int c = 0;
    for(auto h : CGAL::halfedges_around_face(halfedge(S.face[i], tm), tm))
      internal::put_uv<TriangleMesh>(uv, h, S.corner[i][std::size_t(c++)]);
    put(origin, S.face[i], i);
  }
  auto put_face = [&](face_descriptor f, const auto& corners, const auto& values, std::size_t from) {
    for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
      for(std::size_t c = 0; c < corners.size(); ++c)
        if(target(h, tm) == corners[c]) internal::put_uv<TriangleMesh>(uv, h, values[c]);
    put(origin, f, from);
  };
  for(const internal::Star_layout& L : S.stars)
  {
    const std::size_t n = L.ring.size();
    const vertex_descriptor p = S.vertex[L.center];
    const auto point = get(vpm, p);
    std::vector<vertex_descriptor> a(n), b(n);
    for(std::size_t j = 0; j < n; ++j) a[j] = b[j] = S.vertex[L.ring[j]];
    if(L.refined) // split the spokes at their midpoints m_j, then each T_j into three triangles
    {
      for(std::size_t j = 0; j < n; ++j)
      {
        const auto hn = CGAL::Euler::split_edge(halfedge(a[j], p, tm).first, tm); // a_j -> m_j, then m_j -> p
        b[j] = target(hn, tm);
        put(vpm, b[j], CGAL::midpoint(point, get(vpm, a[j])));
      }
      for(std::size_t j = 0; j < n; ++j)
      {
        const std::size_t jp = (j + 1) % n;
        const auto h3 = CGAL::Euler::split_face(halfedge(p, b[j], tm).first, halfedge(a[jp], b[jp], tm).first, tm); // m_j -> m_{j+1}
        CGAL::Euler::split_face(opposite(h3, tm), halfedge(a[j], a[jp], tm).first, tm); // m_j - a_{j+1}
        put_face(face(halfedge(b[j], a[j], tm).first, tm), std::array<vertex_descriptor, 3>{{b[j], a[j], a[jp]}}, L.outer_uv[j][0], L.petal[j]);
        put_face(face(halfedge(a[jp], b[jp], tm).first, tm), std::array<vertex_descriptor, 3>{{b[j], a[jp], b[jp]}}, L.outer_uv[j][1], L.petal[j]);
      }
    }
    std::vector<face_descriptor> petals(n);
    for(std::size_t j = 0; j < n; ++j) petals[j] = face(halfedge(p, b[j], tm).first, tm);
    for(face_descriptor f : petals) CGAL::Euler::remove_face(halfedge(f, tm), tm); // p goes too
    std::vector<vertex_descriptor> q(n);
    for(auto& v : q)
    {
      v = add_vertex(tm);
      put(vpm, v, point);
    }
    for(std::size_t j = 0; j < n; ++j)
    {
      const std::array<vertex_descriptor, 4> Q = {{q[j], b[j], b[(j + 1) % n], q[(j + 1) % n]}};
      const face_descriptor f = CGAL::Euler::add_face(Q, tm);
      CGAL_assertion(f != boost::graph_traits<TriangleMesh>::null_face());
      put_face(f, Q, L.quad_uv[j], L.petal[j]);
    }
  }
  S.report.check = check_quad_stars(tm, uv, CGAL::parameters::vertex_point_map(vpm));
  return S.report;
}

/// \ingroup PkgQuadCoverRef
/// The same as `parameterize_with_quad_stars()`, leaving `input` untouched: the output mesh is
/// built in `output`, which must be empty. Its faces are in the input's face order (each petal
/// `T_k` replaced by its quad `Q_k`, followed by its two outer triangles if the star was
/// refined), its vertices in the input's vertex order without the centres, followed by the
/// midpoints `m_k` of the refined stars, then the `q_k` of each star.
/// \tparam OutputMesh a model of `MutableFaceGraph` with an internal point map
/// \tparam UVMap a `WritablePropertyMap` from the halfedges of `output` to a 2D point type
/// \param input the mesh, not changed
/// \param frames the frame field on the faces of `input`
/// \param output receives the output mesh; it must be empty
/// \param uv receives the corner texture coordinates of every face of `output`
/// \param np as for `parameterize_with_quad_stars()`; `parameters::face_origin_map()` is a map
///        on the faces of `output`
/// \throws Invalid_input also if `output` is not empty
template <class TriangleMesh, class FaceFrameMap, class OutputMesh, class UVMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Quad_star_parameterization_report<typename boost::graph_traits<TriangleMesh>::vertex_descriptor,
                                  typename boost::graph_traits<TriangleMesh>::halfedge_descriptor>
parameterize_with_quad_stars_into(const TriangleMesh& input, const FaceFrameMap& frames, OutputMesh& output, UVMap uv,
                                  const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using out_face = typename boost::graph_traits<OutputMesh>::face_descriptor;
  using out_vertex = typename boost::graph_traits<OutputMesh>::vertex_descriptor;
  using Point = typename boost::property_traits<typename boost::property_map<OutputMesh, CGAL::vertex_point_t>::type>::value_type;
  if(num_vertices(output) != 0 || num_faces(output) != 0)
    throw Invalid_input("the output mesh of parameterize_with_quad_stars_into() must be empty");

  internal::Quad_star_solution<TriangleMesh> S = internal::solve_with_quad_stars(input, frames, np);
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, input));
  auto origin = choose_parameter(get_parameter(np, internal_np::face_origin_map), CGAL::Constant_property_map<out_face, std::size_t>(0));
  const auto vim = CGAL::get_initialized_vertex_index_map(input, np);

  // The output as a polygon soup, in the documented order.
  constexpr std::size_t none = std::size_t(-1);
  std::vector<Point> points;
  std::vector<std::size_t> out_of(S.vertices_with_midpoints, none);
  std::vector<char> is_center(S.vertex.size(), 0);
  for(const auto& L : S.stars) is_center[L.center] = 1;
  auto add_point = [&](const auto& p) { points.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())); };
  for(std::size_t i = 0; i < S.vertex.size(); ++i)
    if(!is_center[i])
    {
      out_of[i] = points.size();
      add_point(get(vpm, S.vertex[i]));
    }
  for(const auto& L : S.stars)
    for(std::size_t j = 0; j < L.mid.size(); ++j)
    {
      out_of[L.mid[j]] = points.size();
      add_point(CGAL::midpoint(get(vpm, S.vertex[L.center]), get(vpm, S.vertex[L.ring[j]])));
    }
  std::vector<std::size_t> q_base(S.stars.size());
  for(std::size_t k = 0; k < S.stars.size(); ++k)
  {
    q_base[k] = points.size();
    for(std::size_t j = 0; j < S.stars[k].ring.size(); ++j) add_point(get(vpm, S.vertex[S.stars[k].center]));
  }
  std::vector<std::vector<std::size_t>> polygons;
  std::vector<std::vector<Eigen::Vector2d>> values;
  std::vector<std::size_t> from;
  for(std::size_t i = 0; i < S.face.size(); ++i)
  {
    if(S.star_of_face[i] < 0)
    {
      polygons.emplace_back();
      values.emplace_back(S.corner[i].begin(), S.corner[i].end());
      for(auto h : CGAL::halfedges_around_face(halfedge(S.face[i], input), input))
        polygons.back().push_back(out_of[get(vim, target(h, input))]);
      from.push_back(i);
      continue;
    }
    const std::size_t k = std::size_t(S.star_of_face[i]), j = S.petal_k[i];
    const auto& L = S.stars[k];
    const std::size_t n = L.ring.size(), jp = (j + 1) % n;
    polygons.push_back({q_base[k] + j, out_of[L.b(j)], out_of[L.b(jp)], q_base[k] + jp});
    values.emplace_back(L.quad_uv[j].begin(), L.quad_uv[j].end());
    from.push_back(i);
    if(!L.refined) continue;
    polygons.push_back({out_of[L.mid[j]], out_of[L.ring[j]], out_of[L.ring[jp]]});
    values.emplace_back(L.outer_uv[j][0].begin(), L.outer_uv[j][0].end());
    polygons.push_back({out_of[L.mid[j]], out_of[L.ring[jp]], out_of[L.mid[jp]]});
    values.emplace_back(L.outer_uv[j][1].begin(), L.outer_uv[j][1].end());
    from.insert(from.end(), 2, i);
  }
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, output);
  std::vector<out_vertex> ov;
  ov.reserve(points.size());
  for(out_vertex v : vertices(output)) ov.push_back(v);
  std::size_t i = 0;
  for(out_face f : faces(output))
  {
    for(auto h : CGAL::halfedges_around_face(halfedge(f, output), output))
      for(std::size_t c = 0; c < polygons[i].size(); ++c)
        if(target(h, output) == ov[polygons[i][c]]) internal::put_uv<OutputMesh>(uv, h, values[i][c]);
    put(origin, f, from[i]);
    ++i;
  }
  S.report.check = check_quad_stars(output, uv);
  return S.report;
}

} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_POSITIVE_INDEX_STARS_H
