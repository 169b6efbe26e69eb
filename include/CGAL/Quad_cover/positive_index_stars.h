// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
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
#include <CGAL/Quad_cover/internal/quad_star_solve.h>

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Quad_cover {

namespace internal {

template <class OutMesh, class UVMap>
void put_uv(UVMap& uv, typename boost::graph_traits<OutMesh>::halfedge_descriptor h, const Eigen::Vector2d& x)
{
  using UV = typename boost::property_traits<UVMap>::value_type;
  put(uv, h, UV(x.x(), x.y()));
}

// The faces of W in output order: by input face, then in W's order (a petal stands for its quad).
template <class S>
std::vector<std::size_t> output_face_order(const S& sol)
{
  std::vector<std::size_t> order(sol.parent.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return sol.parent[a] < sol.parent[b]; });
  return order;
}

// The corners of face f of W: (working id, value) in counter-clockwise order.
template <class S>
std::vector<std::pair<std::size_t, Eigen::Vector2d>> working_corners(const S& sol, std::size_t f)
{
  using Mesh = typename S::Mesh;
  std::vector<std::pair<std::size_t, Eigen::Vector2d>> c;
  for(auto h : CGAL::halfedges_around_face(sol.W.halfedge(typename Mesh::Face_index(static_cast<typename Mesh::size_type>(f))), sol.W))
    c.emplace_back(sol.wid[std::size_t(sol.W.target(h))], sol.uv[std::size_t(h)]);
  return c;
}

} // namespace internal

/// \ingroup PkgQuadCoverParameterization
/// Computes the QuadCover parameterization of `tm` extended to singularities of positive
/// integral index (paper §5.2, Algorithm 1), and rebuilds `tm` accordingly.
///
/// Every interior vertex `p` with `ind(p)` ∈ {1, 2, …} is resolved: its star is cut open, the
/// cut-open mesh is parameterized as by `Seamless_parameterizer` (same options, fold-over
/// removal included), and the star's triangles `T_k = (p, a_k, a_{k+1})` are replaced by
/// degenerate quads `Q_k = (q_k, a_k, a_{k+1}, q_{k+1})`, where the `n` new vertices `q_k` all lie
/// exactly at `p` and `Q_{k−1}`, `Q_k` share the edge `(q_k, a_k)`. The texture coordinates of the
/// `q_k` follow eq. (3). On `tm` this means: `p` and its spokes are removed; the `q_k` and the
/// quads are added; the `q_k` bound a border cycle of zero-length edges (the star's inner loop).
/// The map is linear on the triangles and bilinear on the quads (see `evaluate_uv()`).
///
/// A star is first refined locally when its ring holds a border vertex, a singular vertex
/// (whose index would otherwise be lost on the border of the cut-open mesh), a vertex of
/// another star's ring, or another centre (`Quad_star::refined`): its spokes are split at their
/// midpoints, which take the place of the `a_k` in the quads, and each face of the star is
/// triangulated again inside itself (twice when two centres are neighbours). Every new face
/// keeps the frame of the input face it lies in, so every vertex keeps its index and no new
/// singularity appears; every mesh the analysis accepts is resolved. Vertices of positive index
/// on the border carry no index and are left alone. Faces and vertices that the refinement and
/// the stars do not touch keep their descriptors.
///
/// The result is checked: its singularities and stars are exactly the field's, with
/// `Σ ind = χ` on every closed component (`Numerical_failure` otherwise), and every star is
/// checked with exact predicates (`Quad_star_parameterization_report::check`).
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
/// \param frames the frame field on the faces of `tm` (the quads and the refinement's faces do
///        not get one)
/// \param uv receives the corner texture coordinates of every face of the output
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `tm`}
///     \cgalParamType{a model of `ReadWritePropertyMap` with `vertex_descriptor` as key and
///                    `Kernel::Point_3` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///     \cgalParamExtra{the points of the new vertices (the `q_k` and the refinement's midpoints) are
///                     written into it}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{an instance of a geometric traits class}
///     \cgalParamType{a model of `Kernel`}
///     \cgalParamDefault{a kernel deduced from the point type, using `CGAL::Kernel_traits`}
///     \cgalParamExtra{its `Collinear_3` decides which faces are degenerate, exactly with
///                     `CGAL::Exact_predicates_inexact_constructions_kernel`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{a property map associating to each vertex of `tm` a unique index
///                           between `0` and `num_vertices(tm) - 1`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `vertex_descriptor` as key and
///                    `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map}
///     \cgalParamExtra{error messages name vertices by this index}
///   \cgalParamNEnd
///   \cgalParamNBegin{halfedge_index_map}
///     \cgalParamDescription{a property map associating to each halfedge of `tm` a unique index
///                           between `0` and `num_halfedges(tm) - 1`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `halfedge_descriptor` as key and
///                    `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map}
///   \cgalParamNEnd
///   \cgalParamNBegin{face_index_map}
///     \cgalParamDescription{a property map associating to each face of `tm` a unique index
///                           between `0` and `num_faces(tm) - 1`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `face_descriptor` as key and
///                    `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map}
///     \cgalParamExtra{error messages name faces by this index}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::symmetry_order}
///     \cgalParamDescription{the symmetry order `N` the field is read with}
///     \cgalParamType{`int`: 1, 2 or 4}
///     \cgalParamDefault{the order the frames carry (`Frame::symmetry_order`, written by the
///                       builders)}
///     \cgalParamExtra{only a multiple of the frames' order is accepted (a vector field may be read
///                     as a line or cross field, a cross field never as a vector field), else
///                     `Invalid_input`; it is checked but not used when matchings or period jumps are
///                     given}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::matching_map}
///     \cgalParamDescription{matchings chosen by the caller, used in place of the ones derived from
///                           the field: `p_ij` is then the integer nearest to
///                           `(θ_i + κ_ij − θ_j)/(π/2)` among those `≡ r_ij (mod 4)`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `halfedge_descriptor` as key and `int` as
///                    value type, in 0..3}
///     \cgalParamDefault{the matchings derived from the field}
///     \cgalParamExtra{a value out of 0..3, or `r_ji ≠ −r_ij mod 4`, is refused (`Invalid_input`
///                     naming the edge); ignored with `Quad_cover::parameters::period_jump_map`}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::period_jump_map}
///     \cgalParamDescription{period jumps chosen by the caller, in quarter turns, copied as they are}
///     \cgalParamType{a model of `ReadablePropertyMap` with `halfedge_descriptor` as key and `int` as
///                    value type}
///     \cgalParamDefault{the period jumps derived from the field}
///     \cgalParamExtra{takes precedence over `Quad_cover::parameters::matching_map` and the symmetry
///                     order; jumps with `p_ji ≠ −p_ij` are refused (`Invalid_input` naming the edge)}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::cone_cancellation_distance}
///     \cgalParamDescription{cones of index +1/4 and −1/4 closer than this, along edges, are cancelled
///                           in pairs by a change of matching (see `cancel_cone_pairs()`)}
///     \cgalParamType{`double`, in model length units}
///     \cgalParamDefault{one grid cell, `1 / s` (of the density or the target edge length)}
///     \cgalParamExtra{0 keeps every cone of the field; not used with
///                     `Quad_cover::parameters::matching_map` or `Quad_cover::parameters::period_jump_map`;
///                     a negative or non-finite value is refused (`Invalid_input`)}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::density}
///     \cgalParamDescription{the grid density `s`, in parameter units per model length unit: the
///                           energy matches `∇u` to `s·K0` and `∇v` to `s·K1`}
///     \cgalParamType{`double`, positive and finite}
///     \cgalParamDefault{`50 / L`, `L` the bounding-box diagonal}
///     \cgalParamExtra{`Quad_cover::parameters::target_edge_length` takes precedence; a density that
///                     gives more than 10<sup>12</sup> grid cells across the mesh is refused
///                     (`Invalid_input`)}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::target_edge_length}
///     \cgalParamDescription{the target quad edge length `h` in model units, the density `1/h` for
///                           unit frames}
///     \cgalParamType{`double`, positive and finite}
///     \cgalParamDefault{unused: the density is used}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::quad_count}
///     \cgalParamDescription{the number of unit cells the first pass's map is to cover: the density is
///                           chosen so (see `Seamless_parameterizer::density_for_quad_count()`), and
///                           the quad mesh of the integer-grid map has about as many faces}
///     \cgalParamType{`std::size_t`, positive}
///     \cgalParamDefault{unused: the density is used}
///     \cgalParamExtra{takes precedence over the density and the target edge length}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::rounding}
///     \cgalParamDescription{how the gaps (and the cone positions with integer singularities) are
///                           made integral}
///     \cgalParamType{`Rounding`}
///     \cgalParamDefault{`Rounding::greedy` with `Quad_cover::parameters::integer_singularities(true)` on a field with cones
///                      (each cone then follows the gaps and cones rounded before it, so that close
///                      cones keep their offsets), else `Rounding::direct`}
///     \cgalParamExtra{greedy rounding of more than 2,000 integer unknowns is done directly (its work
///                     grows with their cube and its memory with their square);
///                     `Parameterization_report::rounding` tells which was done}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::feature_edge_map}
///     \cgalParamDescription{the feature edges (`detect_feature_edges()`), put on iso-lines of the map:
///                           one coordinate constant along each, an integer after rounding, and the
///                           cones on them on integer points (see the manual's section on features)}
///     \cgalParamType{a model of `ReadablePropertyMap` with `edge_descriptor` as key and `bool` as
///                    value type}
///     \cgalParamDefault{no feature edge}
///     \cgalParamExtra{the less aligned of two feature edges of one face is left off its iso-line
///                     (`Parameterization_report::unaligned_feature_edges`); the curves next to a
///                     fold-over are released (`Quad_cover::parameters::feature_release_rounds`)}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::integer_singularities}
///     \cgalParamDescription{whether each cone (fractional singularity) is also placed on an integer
///                           point, which makes the map an integer-grid map}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`false`}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::linear_solver}
///     \cgalParamDescription{the sparse solver of the QuadCover system and of the fold-over removal}
///     \cgalParamType{`Linear_solver`}
///     \cgalParamDefault{`Linear_solver::automatic`: CHOLMOD when the package was built with it,
///                       else Eigen}
///     \cgalParamExtra{`Linear_solver::cholmod` without SuiteSparse is refused (`Invalid_input`)}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::stiffening_rounds}
///     \cgalParamDescription{the rounds of stiffening against fold-overs: after a solve, the flipped
///                           and the most distorted faces get a larger weight and the map is solved
///                           again, at most this many times}
///     \cgalParamType{`int`, `≥ 0`}
///     \cgalParamDefault{0}
///     \cgalParamExtra{each round re-factorizes numerically; a negative number is refused
///                     (`Invalid_input`)}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::feature_release_rounds}
///     \cgalParamDescription{with features: the rounds of feature release, each taking the feature
///                           curves within one grid cell of a flipped triangle off their iso-lines
///                           and removing fold-overs again from the map of the last round (without
///                           the fold-over removal: solving again, with a new factorization)}
///     \cgalParamType{`int`, `≥ 0`}
///     \cgalParamDefault{3}
///     \cgalParamExtra{0 keeps every feature aligned; a negative number is refused (`Invalid_input`);
///                     the released edges are reported (`Parameterization_report::released_feature_edges`)}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::untangle}
///     \cgalParamDescription{whether the solve ends with the fold-over removal stage, which moves the
///                           vertices near inverted triangles and near quads whose texture is not
///                           strictly convex, keeping every transition, integer gap and cone position}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::face_weight_map}
///     \cgalParamDescription{the weights `w_f` of the energy
///                           `E = Σ w_f A_f (|∇u − s K0|² + |∇v − s K1|²)` on the faces of `tm`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `face_descriptor` as key and `double` as
///                    value type}
///     \cgalParamDefault{1 on every face}
///     \cgalParamExtra{a weight that is not positive and finite is refused (`Invalid_input` naming
///                     the face)}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::positive_index_stars}
///     \cgalParamDescription{whether the vertices of positive integral index are resolved by
///                           degenerate quad stars}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`true`}
///     \cgalParamExtra{`false` gives the classic QuadCover map, written on the unchanged mesh}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::face_origin_map}
///     \cgalParamDescription{receives, for each face of the output, the position of the input face
///                           it covers in the input's `faces()` range}
///     \cgalParamType{a model of `WritablePropertyMap` with `face_descriptor` as key and
///                    `std::size_t` as value type}
///     \cgalParamDefault{unused}
///     \cgalParamExtra{it must accept the new faces (a `Surface_mesh` property map does)}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the report; its `check` is the result of `check_quad_stars()` on the output
/// \throws Invalid_input for invalid input (as `Seamless_parameterizer`)
/// \throws Numerical_failure if the solve fails or its result is not the field's (Poincaré–Hopf)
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

  auto S = internal::solve_with_quad_stars(tm, frames, np);
  auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point), get_property_map(CGAL::vertex_point, tm));
  auto origin = choose_parameter(get_parameter(np, internal_np::face_origin_map), CGAL::Constant_property_map<face_descriptor, std::size_t>(0));

  // Nothing below can fail: the mesh was validated and the refinement done on a copy.
  std::vector<vertex_descriptor> V = S.vertex; // working id -> vertex of tm
  for(const internal::Refinement_step& step : S.steps) internal::apply_refinement_step(tm, vpm, V, step);
  auto put_face = [&](face_descriptor f, const auto& corners, std::size_t from) {
    for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
      for(const auto& c : corners)
        if(target(h, tm) == c.first) internal::put_uv<TriangleMesh>(uv, h, c.second);
    put(origin, f, from);
  };
  for(const internal::Star_layout& L : S.stars) // the petals become quads (lines 9-12)
  {
    const vertex_descriptor p = V[L.center];
    const auto point = get(vpm, p);
    std::vector<face_descriptor> petals;
    for(auto h : CGAL::halfedges_around_target(p, tm)) petals.push_back(face(h, tm));
    for(face_descriptor f : petals) CGAL::Euler::remove_face(halfedge(f, tm), tm); // p goes too
    std::vector<vertex_descriptor> q(L.n());
    for(auto& v : q)
    {
      v = add_vertex(tm);
      put(vpm, v, point);
    }
    for(std::size_t k = 0; k < L.n(); ++k)
    {
      const std::size_t kp = (k + 1) % L.n();
      const std::array<vertex_descriptor, 4> Q = {{q[k], V[L.ring[k]], V[L.ring[kp]], q[kp]}};
      const face_descriptor f = CGAL::Euler::add_face(Q, tm);
      std::vector<std::pair<vertex_descriptor, Eigen::Vector2d>> c;
      for(int i = 0; i < 4; ++i) c.emplace_back(Q[std::size_t(i)], L.quad_uv[k][std::size_t(i)]);
      put_face(f, c, L.petal_parent[k]);
    }
  }
  for(std::size_t f = 0; f < S.parent.size(); ++f) // every other face, found by one of its edges
  {
    if(S.star_of_face[f] >= 0) continue;
    const auto wc = internal::working_corners(S, f);
    std::vector<std::pair<vertex_descriptor, Eigen::Vector2d>> c;
    for(const auto& x : wc) c.emplace_back(V[x.first], x.second);
    put_face(face(halfedge(c[0].first, c[1].first, tm).first, tm), c, S.parent[f]);
  }
  S.report.check = check_quad_stars(tm, uv, CGAL::parameters::vertex_point_map(vpm));
  return S.report;
}

/// \ingroup PkgQuadCoverParameterization
/// The same as `parameterize_with_quad_stars()`, leaving `input` untouched: the output mesh is
/// built in `output`, which must be empty. Its faces come in the order of the input faces they
/// lie in (a face of the input that was not refined is one face of the output; a petal `T_k` is
/// the quad `Q_k`; a refined face is the triangles it was cut into), its vertices in the input's
/// vertex order without the centres, followed by the vertices of the refinement, then the
/// `q_k` of each star.
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
/// \tparam FaceFrameMap a `ReadablePropertyMap` from faces to `Frame<Kernel::Vector_3>`
/// \tparam OutputMesh a model of `MutableFaceGraph` with an internal point map
/// \tparam UVMap a `WritablePropertyMap` from the halfedges of `output` to a 2D point type
/// \param input the mesh, not changed
/// \param frames the frame field on the faces of `input`
/// \param output receives the output mesh; it must be empty
/// \param uv receives the corner texture coordinates of every face of `output`
/// \param np an optional sequence of named parameters: the same as for
///        `parameterize_with_quad_stars()`, on `input`, except that `vertex_point_map` is only
///        read (its default is `boost::get(CGAL::vertex_point, input)`) and
///        `Quad_cover::parameters::face_origin_map` is a map on the faces of `output`
///
/// \returns the report; its `check` is the result of `check_quad_stars()` on `output`
/// \throws Invalid_input for invalid input (as `parameterize_with_quad_stars()`), and if
///         `output` is not empty
/// \throws Numerical_failure as `parameterize_with_quad_stars()`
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

  auto S = internal::solve_with_quad_stars(input, frames, np);
  auto origin = choose_parameter(get_parameter(np, internal_np::face_origin_map), CGAL::Constant_property_map<out_face, std::size_t>(0));

  // The output as a polygon soup, in the documented order: W's vertices but the copies p_k (in
  // working-id order), then the q_k.
  std::vector<Point> points;
  std::vector<std::size_t> out_of(S.working_ids, internal::no_id);
  auto add_point = [&](const auto& p) { // W's points are normalized
    auto back = [&](double x, int c) { return std::ldexp(x, S.length_exponent) + S.centre[c]; };
    points.emplace_back(back(CGAL::to_double(p.x()), 0), back(CGAL::to_double(p.y()), 1), back(CGAL::to_double(p.z()), 2));
  };
  for(auto v : vertices(S.W))
  {
    const std::size_t w = S.wid[std::size_t(v)];
    if(w == internal::no_id) continue;
    out_of[w] = points.size();
    add_point(S.W.point(v));
  }
  std::vector<std::size_t> q_base(S.stars.size());
  for(std::size_t k = 0; k < S.stars.size(); ++k)
  {
    q_base[k] = points.size();
    for(std::size_t j = 0; j < S.stars[k].n(); ++j)
      add_point(S.W.point(typename decltype(S.W)::Vertex_index(static_cast<typename decltype(S.W)::size_type>(S.stars[k].copy[0]))));
  }
  std::vector<std::vector<std::size_t>> polygons;
  std::vector<std::vector<Eigen::Vector2d>> values;
  std::vector<std::size_t> from;
  for(std::size_t f : internal::output_face_order(S))
  {
    from.push_back(S.parent[f]);
    if(S.star_of_face[f] < 0)
    {
      polygons.emplace_back();
      values.emplace_back();
      for(const auto& c : internal::working_corners(S, f))
      {
        polygons.back().push_back(out_of[c.first]);
        values.back().push_back(c.second);
      }
      continue;
    }
    const std::size_t k = std::size_t(S.star_of_face[f]), j = S.petal_k[f];
    const auto& L = S.stars[k];
    const std::size_t jp = (j + 1) % L.n();
    polygons.push_back({q_base[k] + j, out_of[L.ring[j]], out_of[L.ring[jp]], q_base[k] + jp});
    values.emplace_back(L.quad_uv[j].begin(), L.quad_uv[j].end());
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
