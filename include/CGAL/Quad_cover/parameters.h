// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_PARAMETERS_H
#define CGAL_QUAD_COVER_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <array>
#include <cstddef>

namespace CGAL {
namespace Quad_cover {

namespace internal_np {
enum symmetry_order_t { symmetry_order };
enum matching_map_t { matching_map };
enum period_jump_map_t { period_jump_map };
enum second_vector_map_t { second_vector_map };
enum singularity_index_map_t { singularity_index_map };
enum face_rotation_map_t { face_rotation_map };
enum edge_weight_map_t { edge_weight_map };
enum density_t { density };
enum target_edge_length_t { target_edge_length };
enum quad_count_t { quad_count };
enum maximum_quad_count_t { maximum_quad_count };
enum rounding_t { rounding };
enum integer_singularities_t { integer_singularities };
enum linear_solver_t { linear_solver };
enum stiffening_rounds_t { stiffening_rounds };
enum face_weight_map_t { face_weight_map };
enum positive_index_stars_t { positive_index_stars };
enum face_origin_map_t { face_origin_map };
enum vertex_location_map_t { vertex_location_map };
enum face_cover_map_t { face_cover_map };
enum quad_smoothing_iterations_t { quad_smoothing_iterations };
enum confidence_map_t { confidence_map };
enum alignment_weight_t { alignment_weight };
enum smoothing_time_t { smoothing_time };
enum boundary_alignment_t { boundary_alignment };
enum face_constraint_map_t { face_constraint_map };
enum feature_edge_map_t { feature_edge_map };
enum feature_angle_t { feature_angle };
enum feature_min_length_t { feature_min_length };
enum feature_release_rounds_t { feature_release_rounds };
enum cone_cancellation_distance_t { cone_cancellation_distance };
enum curvature_coupling_t { curvature_coupling };
enum tessellation_level_t { tessellation_level };
enum image_size_t { image_size };
enum view_direction_t { view_direction };
enum texture_pattern_t { texture_pattern };
enum mark_singularities_t { mark_singularities };
enum supersampling_t { supersampling };
enum draw_edges_t { draw_edges };
enum untangle_t { untangle };
enum mesh_checked_t { mesh_checked }; // package-internal: the mesh was validated by the caller stage
enum untangle_extension_t { untangle_extension }; // package-internal: the quad stars' elements
} // namespace internal_np

/// \ingroup PkgQuadCoverNamedParameters
/// The sparse solver of the QuadCover system and of the field builders that solve one (named
/// parameter `parameters::linear_solver()`).
enum class Linear_solver
{
  automatic,  ///< CHOLMOD if the package was built with SuiteSparse, else Eigen
  eigen_ldlt, ///< `Eigen::SimplicialLDLT`
  cholmod     ///< CHOLMOD's supernodal Cholesky (`Eigen::CholmodSupernodalLLT`); needs SuiteSparse
};

/// \ingroup PkgQuadCoverNamedParameters
/// Named parameters of the package. They are combined with each other and with CGAL's own
/// named parameters (`CGAL::parameters::vertex_point_map()`, `geom_traits()`, ...) by
/// `CGAL::Quad_cover::parameters::combine()`, for example
/// `combine(symmetry_order(1), CGAL::parameters::vertex_point_map(vpm))`. Each function lists
/// the ones it reads in its "Optional Named Parameters" table, as `Quad_cover::parameters::name`;
/// the others are ignored.
namespace parameters {

/// \cond SKIP_IN_MANUAL
template <class T, class Tag>
using Option = CGAL::Named_function_parameters<T, Tag>;
/// \endcond

/// \ingroup PkgQuadCoverNamedParameters
/// The symmetry order `N` of the frame field: 1, 2 or 4. With `N = 1` no matching permutes the
/// frame; with `N = 4` rotations of a quarter turn are resolved. The builders that take it
/// (`frames_from_vectors()`, `curvature_frame_field()`, `smoothest_frame_field()`) write it into
/// every frame (`Frame::symmetry_order`; default 4). The analysis (`compute_period_jumps()` and
/// what is built on it) reads the frames' order and takes this one only as an override by a
/// multiple of it (a vector field read as a line or cross field); `Invalid_input` otherwise.
inline Option<int, internal_np::symmetry_order_t> symmetry_order(int n)
{ return Option<int, internal_np::symmetry_order_t>(n); }

/// \ingroup PkgQuadCoverNamedParameters
/// A halfedge property map (value `int` in 0..3) of matchings chosen by the caller, used in
/// place of the ones derived from the field. See `compute_period_jumps()`.
template <class PMap>
Option<PMap, internal_np::matching_map_t> matching_map(const PMap& m)
{ return Option<PMap, internal_np::matching_map_t>(m); }

/// \ingroup PkgQuadCoverNamedParameters
/// A halfedge property map (value `int`) of period jumps chosen by the caller, in quarter
/// turns, used as they are (`p_ji = −p_ij` required); it takes precedence over
/// `matching_map()` and the symmetry order. Passing the jumps, not only the matchings, keeps
/// every index exactly where the field turns by half a turn across an edge (a tie that the
/// matchings alone leave to rounding). See `compute_period_jumps()`.
template <class PMap>
Option<PMap, internal_np::period_jump_map_t> period_jump_map(const PMap& m)
{ return Option<PMap, internal_np::period_jump_map_t>(m); }

/// \ingroup PkgQuadCoverNamedParameters
/// A face property map giving the second frame vector `K1` of each face (default: `K1 = n × K0`).
template <class PMap>
Option<PMap, internal_np::second_vector_map_t> second_vector_map(const PMap& m)
{ return Option<PMap, internal_np::second_vector_map_t>(m); }

/// \ingroup PkgQuadCoverNamedParameters
/// A writable vertex property map (value `int`) that receives `4·ind(v)` for every vertex
/// (0 on boundary vertices).
template <class PMap>
Option<PMap, internal_np::singularity_index_map_t> singularity_index_map(const PMap& m)
{ return Option<PMap, internal_np::singularity_index_map_t>(m); }

/// \ingroup PkgQuadCoverNamedParameters
/// A writable face property map (value `int` in 0..3) that receives the combing rotation
/// `s_f` of each face: the combed frame of `f` is `(K_{f,s_f}, K_{f,s_f+1})`.
template <class PMap>
Option<PMap, internal_np::face_rotation_map_t> face_rotation_map(const PMap& m)
{ return Option<PMap, internal_np::face_rotation_map_t>(m); }

/// \ingroup PkgQuadCoverNamedParameters
/// A readable edge property map (value `double`, non-negative and finite, else
/// `Invalid_input` names the edge) of lengths for the cut graph, which follows shortest paths
/// for these lengths. Default: the Euclidean edge length.
template <class PMap>
Option<PMap, internal_np::edge_weight_map_t> edge_weight_map(const PMap& m)
{ return Option<PMap, internal_np::edge_weight_map_t>(m); }

/// \ingroup PkgQuadCoverNamedParameters
/// Grid density `s` of the parameterization: parameter units per model length unit (the
/// energy matches `∇u` to `s·K0`). Default: `50 / (bounding-box diagonal)`.
inline Option<double, internal_np::density_t> density(double s)
{ return Option<double, internal_np::density_t>(s); }

/// \ingroup PkgQuadCoverNamedParameters
/// Target quad edge length `h` in model units, the same as `density(1 / h)` for unit frames.
inline Option<double, internal_np::target_edge_length_t> target_edge_length(double h)
{ return Option<double, internal_np::target_edge_length_t>(h); }

/// \ingroup PkgQuadCoverNamedParameters
/// The number of cells asked for: the density is chosen so that the first pass's map covers `n`
/// unit cells of the `(u, v)` plane, which `extract_quad_mesh()` turns into about `n` faces (the
/// way QuadriFlow and Instant Meshes are asked). It takes precedence over `density()` and
/// `target_edge_length()`; `n` must be positive.
inline Option<std::size_t, internal_np::quad_count_t> quad_count(std::size_t n)
{ return Option<std::size_t, internal_np::quad_count_t>(n); }

/// \ingroup PkgQuadCoverNamedParameters
/// The most quads `extract_quad_mesh()` builds (default 5,000,000): a map that covers more unit
/// cells of the `(u, v)` plane is refused before the quad mesh is allocated.
inline Option<std::size_t, internal_np::maximum_quad_count_t> maximum_quad_count(std::size_t n)
{ return Option<std::size_t, internal_np::maximum_quad_count_t>(n); }

/// \ingroup PkgQuadCoverNamedParameters
/// How gaps are made integral, a `Rounding` value (default `Rounding::direct`).
template <class R>
Option<R, internal_np::rounding_t> rounding(R r)
{ return Option<R, internal_np::rounding_t>(r); }

/// \ingroup PkgQuadCoverNamedParameters
/// Whether each cone (fractional singularity) is also placed on an integer point of the
/// parameter plane, which makes the map an integer-grid map (default `false`).
inline Option<bool, internal_np::integer_singularities_t> integer_singularities(bool b)
{ return Option<bool, internal_np::integer_singularities_t>(b); }

/// \ingroup PkgQuadCoverNamedParameters
/// The sparse solver of the QuadCover system and of `smoothest_frame_field()` and
/// `geodesic_polar_frame_field()`, a `Linear_solver` value (default
/// `Linear_solver::automatic`: CHOLMOD when the package was built with it, else Eigen's LDLT).
template <class S>
Option<S, internal_np::linear_solver_t> linear_solver(S s)
{ return Option<S, internal_np::linear_solver_t>(s); }

/// \ingroup PkgQuadCoverNamedParameters
/// Rounds of stiffening against fold-overs (default 0): after a solve, the flipped and the most
/// distorted faces get a larger weight in the energy and the map is solved again with the same
/// sparsity pattern (the symbolic factorization is reused), at most this many times.
inline Option<int, internal_np::stiffening_rounds_t> stiffening_rounds(int n)
{ return Option<int, internal_np::stiffening_rounds_t>(n); }

/// \ingroup PkgQuadCoverNamedParameters
/// Whether the solve ends with the fold-over removal stage (default `true`): after rounding,
/// the vertices near inverted triangles (and, with `parameterize_with_quad_stars()`, near quads
/// whose texture is not strictly convex) are moved to minimise the untangling energy of
/// Garanzha et al. 2021, with every transition, integer gap and cone position kept fixed. See
/// `Untangle_report`.
inline Option<bool, internal_np::untangle_t> untangle(bool b)
{ return Option<bool, internal_np::untangle_t>(b); }

/// \ingroup PkgQuadCoverNamedParameters
/// A face property map (value `double`, positive and finite) of weights `w_f` of the energy:
/// `E = Σ_f w_f A_f (|∇u − s K0|² + |∇v − s K1|²)` (default 1 on every face). Use it to trust
/// the field more where it is reliable (an alignment confidence).
template <class PMap>
Option<PMap, internal_np::face_weight_map_t> face_weight_map(const PMap& m)
{ return Option<PMap, internal_np::face_weight_map_t>(m); }

/// \ingroup PkgQuadCoverNamedParameters
/// Whether `parameterize_with_quad_stars()` resolves the vertices of positive integral index
/// by degenerate quad stars (default `true`); `false` gives the classic QuadCover map.
inline Option<bool, internal_np::positive_index_stars_t> positive_index_stars(bool b)
{ return Option<bool, internal_np::positive_index_stars_t>(b); }

/// \ingroup PkgQuadCoverNamedParameters
/// A writable face property map (value `std::size_t`) of the output mesh of
/// `parameterize_with_quad_stars()`: for each output face, the index of the input face it
/// covers (its position in the input's `faces()` range).
template <class PMap>
Option<PMap, internal_np::face_origin_map_t> face_origin_map(const PMap& m)
{ return Option<PMap, internal_np::face_origin_map_t>(m); }

/// \ingroup PkgQuadCoverNamedParameters
/// A writable vertex property map of the quad mesh built by `extract_quad_mesh()`: for each of
/// its vertices, the face of the parameterized mesh it lies in and its barycentric coordinates
/// there, as a `std::pair<face_descriptor, std::array<double, 3>>` (the form of
/// `CGAL::Polygon_mesh_processing::Face_location`; on a degenerate quad, the coordinates refer
/// to the triangle `(p, a_k, a_{k+1})` it covers, as in `evaluate_uv()`).
template <class PMap>
Option<PMap, internal_np::vertex_location_map_t> vertex_location_map(const PMap& m)
{ return Option<PMap, internal_np::vertex_location_map_t>(m); }

/// \ingroup PkgQuadCoverNamedParameters
/// A writable face property map of the quad mesh built by `extract_quad_mesh()`: for each of
/// its faces, the faces of the parameterized mesh that it covers (whose interior it meets), as a
/// `std::vector<face_descriptor>` in increasing index order.
template <class PMap>
Option<PMap, internal_np::face_cover_map_t> face_cover_map(const PMap& m)
{ return Option<PMap, internal_np::face_cover_map_t>(m); }

/// \ingroup PkgQuadCoverNamedParameters
/// The iterations of the smoothing of the quad mesh built by `extract_quad_mesh()` (default 0:
/// none): its vertices move on the surface toward the corners of the squares that fit their
/// quads best, the ones on feature edges and borders along their curves only, and no quad folds.
/// See `Quad_mesh_smoothing_report`.
inline Option<int, internal_np::quad_smoothing_iterations_t> quad_smoothing_iterations(int n)
{ return Option<int, internal_np::quad_smoothing_iterations_t>(n); }

/// \ingroup PkgQuadCoverNamedParameters
/// A writable face property map (value `double`) that receives, from
/// `curvature_frame_field()`, the confidence `c_f` in [0, 1) of each face's direction: the
/// length of the mean of its corners' `N`-th power principal directions, each weighted by the
/// corner's anisotropy `|κ1 − κ2| / (|κ1| + |κ2| + 1/L)` (`L` the bounding-box diagonal). It is
/// 0 at umbilics and on flat parts, near 1 where the curvature is clearly anisotropic and
/// consistent. Use it as an alignment weight.
template <class PMap>
Option<PMap, internal_np::confidence_map_t> confidence_map(const PMap& m)
{ return Option<PMap, internal_np::confidence_map_t>(m); }

/// \ingroup PkgQuadCoverNamedParameters
/// The weight `w ≥ 0` of the soft alignment of `smoothest_frame_field()` to the principal
/// curvature directions (default 0: no alignment). The field minimizes
/// `E_smooth(z) + (w / A) Σ_f c_f A_f |z_f − q_f|²`, `q_f` the unit `N`-th power curvature
/// direction of `f`, `c_f` its confidence (see `confidence_map()`), `A` the total area: `w` is
/// scale free; 1 aligns weakly, 100 to 1000 strongly.
inline Option<double, internal_np::alignment_weight_t> alignment_weight(double w)
{ return Option<double, internal_np::alignment_weight_t>(w); }

/// \ingroup PkgQuadCoverNamedParameters
/// The diffusion time `T` of `height_frame_field()` and `geodesic_polar_frame_field()` (default 0:
/// the coordinate or the distance itself), in units
/// of the squared mean edge length: the height `z` is first smoothed, `(M + T h² L) f = M z` with
/// the cotangent Laplacian `L`, the lumped mass `M` and the mean edge length `h`, and the field
/// is the gradient of `f`. Bumps narrower than about `√T` edges lose their extrema (and so their
/// singularities); the shape's extrema stay. `T` must be finite and `≥ 0`.
inline Option<double, internal_np::smoothing_time_t> smoothing_time(double T)
{ return Option<double, internal_np::smoothing_time_t>(T); }

/// \ingroup PkgQuadCoverNamedParameters
/// Whether `smoothest_frame_field()` fixes `K0` along the boundary on every face with a
/// boundary edge (default `false`): along the edge, in the direction of its halfedge in the
/// face (counter-clockwise around the face); on a face with two boundary edges, along the longer.
inline Option<bool, internal_np::boundary_alignment_t> boundary_alignment(bool b)
{ return Option<bool, internal_np::boundary_alignment_t>(b); }

/// \ingroup PkgQuadCoverNamedParameters
/// A readable face property map (value `Kernel::Vector_3`) of hard constraints for
/// `smoothest_frame_field()`: a face whose vector is not zero gets `K0` along it (projected to
/// the face); a zero vector leaves the face free. It overrides `boundary_alignment()`.
template <class PMap>
Option<PMap, internal_np::face_constraint_map_t> face_constraint_map(const PMap& m)
{ return Option<PMap, internal_np::face_constraint_map_t>(m); }

/// \ingroup PkgQuadCoverNamedParameters
/// A readable edge property map (value `bool`) of feature edges, as `detect_feature_edges()`
/// writes it: `smoothest_frame_field()` fixes `K0` along a feature edge on every face next to
/// one (along the longest, on a face with two), and `parameterize()` puts every feature edge on
/// an iso-line of the map, an integer one after rounding (`Parameterization_report::feature_max_error`);
/// `extract_quad_mesh()` keeps the vertices it smooths on them.
template <class PMap>
Option<PMap, internal_np::feature_edge_map_t> feature_edge_map(const PMap& m)
{ return Option<PMap, internal_np::feature_edge_map_t>(m); }

/// \ingroup PkgQuadCoverNamedParameters
/// The threshold of `detect_feature_edges()`, in degrees (default 35): an interior edge is sharp
/// when the normals of its faces make a larger angle, and a feature curve has a corner where it
/// turns by more.
inline Option<double, internal_np::feature_angle_t> feature_angle(double degrees)
{ return Option<double, internal_np::feature_angle_t>(degrees); }

/// \ingroup PkgQuadCoverNamedParameters
/// The shortest curve of sharp edges that `detect_feature_edges()` keeps, as a fraction of the
/// mesh's bounding box diagonal (default 0.05, in [0, 1]): on scanned and organic surfaces the
/// dihedral threshold also finds short chains of noisy edges, which no grid could follow. Curves
/// with an edge the caller marked, and borders, are always kept.
inline Option<double, internal_np::feature_min_length_t> feature_min_length(double fraction)
{ return Option<double, internal_np::feature_min_length_t>(fraction); }

/// \ingroup PkgQuadCoverNamedParameters
/// Rounds of feature release (default 3): when a solve with `feature_edge_map()` leaves flipped
/// triangles, the feature curves within one grid cell of them are taken off their iso-lines and
/// the map is solved again (a new factorization), at most this many times; 0 keeps every feature
/// aligned whatever the fold-overs. The released edges are reported
/// (`Parameterization_report::released_feature_edges`).
inline Option<int, internal_np::feature_release_rounds_t> feature_release_rounds(int n)
{ return Option<int, internal_np::feature_release_rounds_t>(n); }

/// \ingroup PkgQuadCoverNamedParameters
/// Cones of index +1/4 and −1/4 closer than `d` (model length units, along edges) are cancelled
/// in pairs by a change of matching along a shortest edge path between them (see
/// `cancel_cone_pairs()`); 0 keeps every cone of the field. Default: one grid cell `1/s` for
/// `parameterize_with_quad_stars()`, 0 for `Seamless_parameterizer` (which learns the density
/// only in `solve()`). Not used when the caller gives `matching_map()` or `period_jump_map()`.
inline Option<double, internal_np::cone_cancellation_distance_t> cone_cancellation_distance(double d)
{ return Option<double, internal_np::cone_cancellation_distance_t>(d); }

/// \ingroup PkgQuadCoverNamedParameters
/// The parameter `s` ∈ [−1, 1] of Knöppel et al.'s energy family for `smoothest_frame_field()`
/// (default: 1 on every closed component of genus 1, 0 (the smoothest field) on the others):
/// `E_s(z) = E_smooth(z) − s Σ_f D_f |z_f|²`, with
/// `D_f = N Σ_{v ∈ f} Ω_v A_f / A_v` the face's share of the angle defects `Ω_v` of its
/// interior vertices (`A_v` the area of the faces around `v`), the discrete `∫ N K |z|²`.
/// `s = 1` is the holomorphic energy, whose minimizers have singularities of positive index
/// only where the topology allows it: none on a torus, only +1/N cones on a sphere; `s = −1`
/// the anti-holomorphic one (negative indices). On a torus the holomorphic field is the
/// singularity-free one; on a fat enough torus of revolution the smoothest field instead pairs
/// +1/N and −1/N cones, which is why it is not the default there.
inline Option<double, internal_np::curvature_coupling_t> curvature_coupling(double s)
{ return Option<double, internal_np::curvature_coupling_t>(s); }

/// \ingroup PkgQuadCoverNamedParameters
/// The number `k` of rows and columns into which `write_tessellated_obj()` divides each
/// degenerate quad (default 8, at least 1): `2k²` triangles whose corners carry the exact
/// bilinear values of `evaluate_uv()`.
inline Option<int, internal_np::tessellation_level_t> tessellation_level(int k)
{ return Option<int, internal_np::tessellation_level_t>(k); }

/// \ingroup PkgQuadCoverNamedParameters
/// The size of the image, width and height (each 1 to 16384).
/// - `render_png()`: the width and height of the image in pixels (default 800 × 600). With the
///   supersampling it makes at most 2^27 samples: the default supersampling drops to 1 to fit,
///   and a size (with the supersampling given) that still does not fit is refused.
/// - `write_texture_svg()`: the largest width and height of the drawing, in SVG user units
///   (default 1000 × 1000). The texture domain, with a margin of 2 %, is scaled to fit this box
///   keeping its aspect ratio, so that it reaches one of the two; `Texture_svg_report::width`
///   and `Texture_svg_report::height` give the drawing's size.
inline Option<std::array<int, 2>, internal_np::image_size_t> image_size(int width, int height)
{ return Option<std::array<int, 2>, internal_np::image_size_t>(std::array<int, 2>{{width, height}}); }

/// \ingroup PkgQuadCoverNamedParameters
/// The direction from the surface towards the viewer of `render_png()` (any non-zero, finite
/// vector; the projection is orthographic). Default: chosen from the bounding box, see
/// `render_png()`.
inline Option<std::array<double, 3>, internal_np::view_direction_t> view_direction(double x, double y, double z)
{ return Option<std::array<double, 3>, internal_np::view_direction_t>(std::array<double, 3>{{x, y, z}}); }

/// \ingroup PkgQuadCoverNamedParameters
/// The texture of `render_png()`, a `Texture_pattern` value (default `Texture_pattern::checker_grid`).
template <class T>
Option<T, internal_np::texture_pattern_t> texture_pattern(T t)
{ return Option<T, internal_np::texture_pattern_t>(t); }

/// \ingroup PkgQuadCoverNamedParameters
/// Whether the singularities of the map are marked: by `render_png()` as coloured dots (default
/// `false`), by `write_texture_svg()` as dots labelled with their index (default `true`).
inline Option<bool, internal_np::mark_singularities_t> mark_singularities(bool b)
{ return Option<bool, internal_np::mark_singularities_t>(b); }

/// \ingroup PkgQuadCoverNamedParameters
/// The samples per pixel and direction of `render_png()` (1 to 4, default 2: 2 × 2 samples
/// averaged per pixel, which smooths the grid lines).
inline Option<int, internal_np::supersampling_t> supersampling(int n)
{ return Option<int, internal_np::supersampling_t>(n); }

/// \ingroup PkgQuadCoverNamedParameters
/// Whether `render_png()` draws the mesh edges over the texture (default `false`), as in paper
/// fig. 7, which shows a coarse mesh.
inline Option<bool, internal_np::draw_edges_t> draw_edges(bool b)
{ return Option<bool, internal_np::draw_edges_t>(b); }

/// \ingroup PkgQuadCoverNamedParameters
/// Returns its only argument.
template <class T, class Tag, class Base>
const CGAL::Named_function_parameters<T, Tag, Base>&
combine(const CGAL::Named_function_parameters<T, Tag, Base>& a)
{ return a; }

/// \ingroup PkgQuadCoverNamedParameters
/// Stacks single-option packs `b, r...` onto the pack `a`. The last duplicate wins.
template <class T, class Tag, class Base, class T2, class Tag2, class... R>
auto combine(const CGAL::Named_function_parameters<T, Tag, Base>& a,
             const CGAL::Named_function_parameters<T2, Tag2>& b, const R&... r)
{
  return combine(CGAL::Named_function_parameters<T2, Tag2, CGAL::Named_function_parameters<T, Tag, Base>>(b.v, a),
                 r...);
}

} // namespace parameters
} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_PARAMETERS_H
