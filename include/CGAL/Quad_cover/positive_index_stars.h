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
  std::vector<std::array<Eigen::Vector2d, 4>> quad_uv; // Q_k = (q_k, a_k, a_{k+1}, q_{k+1}) in the chart of T_k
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
  std::vector<std::array<Eigen::Vector2d, 3>> corner; // non-petal faces: corners in halfedges_around_face order
  std::vector<Star_layout> stars;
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

  // Stars must be disjoint: a ring vertex that is a centre, on the border or on two rings would
  // make the cut-open mesh non-manifold (DESIGN §4.6).
  std::vector<int> center_of(nv, -1), ring_of(nv, -1);
  for(std::size_t k = 0; k < S.stars.size(); ++k) center_of[S.stars[k].center] = int(k);
  for(std::size_t k = 0; k < S.stars.size(); ++k)
    for(std::size_t a : S.stars[k].ring)
    {
      const std::string p = label(S.stars[k].center);
      if(center_of[a] >= 0)
        throw Invalid_input("the stars of the positive-index vertices " + p + " and " + label(a) +
                            " share a face; refine the mesh between them");
      if(is_border(S.vertex[a], tm))
        throw Invalid_input("the star of the positive-index " + p + " touches the border at " + label(a) +
                            "; refine the mesh there");
      if(ring_of[a] >= 0 && ring_of[a] != int(k))
        throw Invalid_input("the stars of the positive-index vertices " + label(S.stars[std::size_t(ring_of[a])].center) +
                            " and " + p + " share " + label(a) + "; refine the mesh there");
      ring_of[a] = int(k);
    }
  S.star_of_face.assign(nf, -1);
  std::vector<std::size_t> petal_k(nf, 0);
  for(std::size_t k = 0; k < S.stars.size(); ++k)
    for(std::size_t j = 0; j < S.stars[k].petal.size(); ++j)
    {
      S.star_of_face[S.stars[k].petal[j]] = int(k);
      petal_k[S.stars[k].petal[j]] = j;
    }

  // 3. The cut-open mesh (DESIGN §4.1): every centre gets one copy p_k per petal. Faces keep the
  // input order; vertices keep it too, the copies come last.
  std::vector<Point_3> points;
  std::vector<std::size_t> cm_vertex(nv, none), input_vertex, copy_base(S.stars.size());
  for(std::size_t i = 0; i < nv; ++i)
    if(center_of[i] < 0)
    {
      cm_vertex[i] = points.size();
      input_vertex.push_back(i);
      points.push_back(get(vpm, S.vertex[i]));
    }
  for(std::size_t k = 0; k < S.stars.size(); ++k)
  {
    copy_base[k] = points.size();
    for(std::size_t j = 0; j < S.stars[k].ring.size(); ++j) points.push_back(get(vpm, S.vertex[S.stars[k].center]));
  }
  std::vector<std::array<std::size_t, 3>> triangles(nf);
  for(std::size_t i = 0; i < nf; ++i)
  {
    if(S.star_of_face[i] >= 0)
    {
      const Star_layout& L = S.stars[std::size_t(S.star_of_face[i])];
      const std::size_t j = petal_k[i], n = L.ring.size();
      triangles[i] = {{copy_base[std::size_t(S.star_of_face[i])] + j, cm_vertex[L.ring[j]], cm_vertex[L.ring[(j + 1) % n]]}};
      continue;
    }
    int c = 0;
    for(auto h : CGAL::halfedges_around_face(halfedge(S.face[i], tm), tm))
      triangles[i][std::size_t(c++)] = cm_vertex[get(vim, target(h, tm))];
  }
  Cut_mesh cm;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, triangles, cm);
  if(num_faces(cm) != nf) throw Numerical_failure("the cut-open mesh could not be built");

  // The field and the input's matchings, carried over (the spokes are border edges now).
  std::vector<Frame<Vector_3>> cm_frames(nf);
  for(std::size_t i = 0; i < nf; ++i) cm_frames[i] = get(frames, S.face[i]);
  std::vector<int> cm_matching(num_halfedges(cm), 0);
  std::vector<halfedge_descriptor> input_halfedge(num_halfedges(cm), boost::graph_traits<TM>::null_halfedge());
  auto cm_corner = [&](std::size_t i, std::size_t cm_target) {
    for(cm_halfedge h : CGAL::halfedges_around_face(cm.halfedge(typename Cut_mesh::Face_index(i)), cm))
      if(std::size_t(cm.target(h)) == cm_target) return h;
    return cm_halfedge();
  };
  for(std::size_t i = 0; i < nf; ++i)
    for(auto h : CGAL::halfedges_around_face(halfedge(S.face[i], tm), tm))
    {
      const std::size_t t = cm_vertex[get(vim, target(h, tm))], s = cm_vertex[get(vim, source(h, tm))];
      if(t == none || s == none) continue; // a spoke
      const cm_halfedge g = cm_corner(i, t);
      input_halfedge[std::size_t(g)] = h;
      cm_matching[std::size_t(g)] = ((jump[get(him, h)] % 4) + 4) % 4;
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
  std::vector<double> cm_weight(nf, 1.0);
  if constexpr(!CGAL::parameters::is_default_parameter<NP, internal_np::face_weight_map_t>::value)
    for(std::size_t i = 0; i < nf; ++i) cm_weight[i] = double(get(get_parameter(np, internal_np::face_weight_map), S.face[i]));
  for(std::size_t i = 0; i < nf; ++i)
    if(S.star_of_face[i] >= 0) cm_weight[i] *= petal_weight;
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
  S.corner.resize(nf);
  R.flipped_faces = 0;
  for(std::size_t i = 0; i < nf; ++i)
  {
    if(S.star_of_face[i] >= 0) continue;
    int c = 0;
    for(auto h : CGAL::halfedges_around_face(halfedge(S.face[i], tm), tm))
      S.corner[i][std::size_t(c++)] = cm_uv[std::size_t(cm_corner(i, cm_vertex[get(vim, target(h, tm))]))];
    const auto& w = S.corner[i];
    if(CGAL::orientation(EK::Point_2(w[0].x(), w[0].y()), EK::Point_2(w[1].x(), w[1].y()),
                         EK::Point_2(w[2].x(), w[2].y())) != CGAL::LEFT_TURN)
      ++R.flipped_faces;
  }
  for(std::size_t k = 0; k < S.stars.size(); ++k)
  {
    Star_layout& L = S.stars[k];
    const std::size_t n = L.ring.size();
    // Per petal: the corners at p_k, a_k, a_{k+1}, and xi[k], the grid map from the chart of T_k
    // to that of T_{k+1} through their shared vertex a_{k+1} (corner_rotation() gives its rotation).
    std::vector<std::array<cm_halfedge, 3>> h(n);
    for(std::size_t j = 0; j < n; ++j)
      h[j] = {{cm_corner(L.petal[j], copy_base[k] + j), cm_corner(L.petal[j], cm_vertex[L.ring[j]]),
               cm_corner(L.petal[j], cm_vertex[L.ring[(j + 1) % n]])}};
    auto uv = [&](cm_halfedge g) { return cm_uv[std::size_t(g)]; };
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
/// Vertices of positive index on the border carry no index and are left alone. Two stars must
/// be disjoint: stars that share a face or a vertex, or a star that touches the border, are
/// refused with an error naming the vertices, and `tm` is left as it was.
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
  for(const internal::Star_layout& L : S.stars)
  {
    const std::size_t n = L.ring.size();
    const auto p = get(vpm, S.vertex[L.center]);
    for(std::size_t j : L.petal) CGAL::Euler::remove_face(halfedge(S.face[j], tm), tm); // p goes too
    std::vector<vertex_descriptor> q(n);
    for(auto& v : q)
    {
      v = add_vertex(tm);
      put(vpm, v, p);
    }
    for(std::size_t j = 0; j < n; ++j)
    {
      const std::array<vertex_descriptor, 4> Q = {{q[j], S.vertex[L.ring[j]], S.vertex[L.ring[(j + 1) % n]], q[(j + 1) % n]}};
      const face_descriptor f = CGAL::Euler::add_face(Q, tm);
      CGAL_assertion(f != boost::graph_traits<TriangleMesh>::null_face());
      for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
        for(int c = 0; c < 4; ++c)
          if(target(h, tm) == Q[std::size_t(c)]) internal::put_uv<TriangleMesh>(uv, h, L.quad_uv[j][std::size_t(c)]);
      put(origin, f, L.petal[j]);
    }
  }
  S.report.check = check_quad_stars(tm, uv, CGAL::parameters::vertex_point_map(vpm));
  return S.report;
}

/// \ingroup PkgQuadCoverRef
/// The same as `parameterize_with_quad_stars()`, leaving `input` untouched: the output mesh is
/// built in `output`, which must be empty. Its faces are in the input's face order (each petal
/// `T_k` replaced by its quad `Q_k`), its vertices in the input's vertex order without the
/// centres, followed by the `q_k` of each star.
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
  std::vector<std::size_t> out_of(S.vertex.size(), none);
  std::vector<char> is_center(S.vertex.size(), 0);
  for(const auto& L : S.stars) is_center[L.center] = 1;
  for(std::size_t i = 0; i < S.vertex.size(); ++i)
    if(!is_center[i])
    {
      out_of[i] = points.size();
      const auto p = get(vpm, S.vertex[i]);
      points.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
    }
  std::vector<std::vector<std::size_t>> polygons(S.face.size());
  std::vector<std::vector<Eigen::Vector2d>> values(S.face.size());
  for(std::size_t i = 0; i < S.face.size(); ++i)
  {
    if(S.star_of_face[i] >= 0) continue;
    int c = 0;
    for(auto h : CGAL::halfedges_around_face(halfedge(S.face[i], input), input))
    {
      polygons[i].push_back(out_of[get(vim, target(h, input))]);
      values[i].push_back(S.corner[i][std::size_t(c++)]);
    }
  }
  for(const auto& L : S.stars)
  {
    const std::size_t n = L.ring.size(), base = points.size();
    const auto p = get(vpm, S.vertex[L.center]);
    for(std::size_t j = 0; j < n; ++j) points.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
    for(std::size_t j = 0; j < n; ++j)
    {
      polygons[L.petal[j]] = {base + j, out_of[L.ring[j]], out_of[L.ring[(j + 1) % n]], base + (j + 1) % n};
      values[L.petal[j]].assign(L.quad_uv[j].begin(), L.quad_uv[j].end());
    }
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
    put(origin, f, i);
    ++i;
  }
  S.report.check = check_quad_stars(output, uv);
  return S.report;
}

} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_POSITIVE_INDEX_STARS_H
