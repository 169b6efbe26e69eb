// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_PARAMETERIZE_H
#define CGAL_QUAD_COVER_PARAMETERIZE_H

/// \file parameterize.h
/// The QuadCover solve (DESIGN §3, paper §4): a seamless parameterization whose gradients match
/// the frame field best, with grid-automorphism transitions across the cut and integer gaps.

#include <CGAL/Quad_cover/cancel_cone_pairs.h>
#include <CGAL/Quad_cover/cut_graph.h>
#include <CGAL/Quad_cover/features.h>
#include <CGAL/Quad_cover/frame_field.h>
#include <CGAL/Quad_cover/internal/anchor_springs.h>
#include <CGAL/Quad_cover/internal/fixed_corners.h>
#include <CGAL/Quad_cover/internal/poincare_hopf.h>
#include <CGAL/Quad_cover/internal/seamless_layout.h>
#include <CGAL/Quad_cover/internal/sparse_solver.h>
#include <CGAL/Quad_cover/internal/unknowns.h>
#include <CGAL/Quad_cover/internal/untangle.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <boost/property_map/property_map.hpp>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <array>
#include <chrono>
#include <functional>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Quad_cover {

/// \ingroup PkgQuadCoverParameterization
/// How the gaps (the translations `d` of the transitions) are made integral (DESIGN §3). What is
/// rounded are the free integer unknowns: the gaps left after eliminating the loop relations
/// and, with `parameters::integer_singularities()`, the cone positions. The eliminated gaps
/// follow; they are integral whenever every elimination pivot is ±1, which the elimination
/// prefers, and `Parameterization_report::seam_max_error` checks it on the result.
enum class Rounding
{
  none,   ///< first pass only: gaps stay real, the map is not seamless on the integer grid
  direct, ///< all gaps rounded at once, then one constrained re-solve (the paper's harmonic correction)
  greedy  ///< one gap component at a time, the one closest to an integer first, re-solving each time
};

/// \ingroup PkgQuadCoverParameterization
/// One cut path of the parameterization and its transition `(J^r, d)`: across it, from its
/// left faces to its right faces, `(u, v)_right = J^r (u, v)_left + d` (paper eq. 1).
template <class HalfedgeDescriptor>
struct Cut_path_transition
{
  std::vector<HalfedgeDescriptor> halfedges; ///< the path, in order; `face(h)` is its left side
  int matching = 0;                          ///< `r` in 0..3
  std::array<double, 2> gap_first_pass{{0, 0}}; ///< `d` after the first pass
  std::array<double, 2> gap{{0, 0}};            ///< `d` of the returned map (integral once rounded)
};

/// \ingroup PkgQuadCoverParameterization
/// What the fold-over removal stage did (`parameters::untangle()`). Its elements are the
/// triangles of the map and, with `parameterize_with_quad_stars()`, the four corners of every
/// quad of a star (a quad is strictly convex exactly when its four corner triangles are
/// counter-clockwise). An element is inverted when its (u, v) triangle is not counter-clockwise
/// (exact predicate). `det J` is measured in the metric of the frame field: `J = I` where the
/// map's gradients equal `s·K0`, `s·K1`. With feature release rounds the stage runs once per
/// round, each time from the map of the last: "before" is before the first run, "after" after
/// the last (or, when it folds less, after the run on the last layout solved anew), and the
/// work (rounds, iterations, Newton steps, seconds) is summed.
struct Untangle_report
{
  bool enabled = false;             ///< whether the stage was asked for
  /// the vertices of positive integral index left in the map: no piecewise-linear map is
  /// fold-free around them (paper §5.1), so the stage does not run when there are any (resolve
  /// them with `parameterize_with_quad_stars()`)
  std::size_t positive_index_vertices = 0;
  std::size_t inverted_before = 0;  ///< inverted elements after rounding (and stiffening)
  std::size_t inverted_after = 0;   ///< inverted elements of the returned map
  double min_det_before = 0;        ///< smallest `det J` before the stage
  double min_det_after = 0;         ///< smallest `det J` of the returned map
  int rounds = 0;                   ///< free regions tried (each wider than the last)
  int iterations = 0;               ///< steps of the regularisation `ε`
  int newton_steps = 0;             ///< Newton steps (one sparse factorization each)
  std::size_t free_vertices = 0;    ///< vertices of the widest free region
  /// whether the stage stopped at its work limit (40 Newton steps over all movable unknowns, and
  /// at least 2·10⁶ unknowns over all steps): where no fold-free map exists with the rounded
  /// transitions it gives up there
  bool budget_spent = false;
  double seconds = 0;               ///< time of the stage
};

/// \ingroup PkgQuadCoverParameterization
/// What a solve produced.
template <class VertexDescriptor, class HalfedgeDescriptor>
struct Parameterization_report
{
  double density = 0;           ///< grid density `s` used
  /// the rounding done: the one asked for, but `Rounding::direct` for `Rounding::greedy` with more
  /// than `greedy_rounding_limit` integer unknowns
  Rounding rounding = Rounding::none;
  /// `E` of the continuous minimizer (gaps free), with every feature edge on its iso-line (the
  /// feature release rounds go on from the untangled map, they do not solve again)
  double energy_first_pass = 0;
  /// `E` of the returned map, with the weights of `parameters::face_weight_map()`, not the
  /// stiffened ones (≥ `energy_first_pass` when no feature curve is released)
  double energy = 0;
  /// the field's singular vertices, less the cone pairs cancelled
  std::vector<Singularity<VertexDescriptor>> singularities;
  /// pairs of cones of index ±1/4 cancelled by a change of matching
  /// (`parameters::cone_cancellation_distance()`, `cancel_cone_pairs()`)
  std::size_t cancelled_cone_pairs = 0;
  std::vector<Cut_path_transition<HalfedgeDescriptor>> cut_paths; ///< transitions per cut path
  std::size_t flipped_faces = 0; ///< faces whose (u, v) triangle is not positively oriented (exact test)
  std::size_t flipped_faces_before_stiffening = 0; ///< the same before the stiffening rounds
  int stiffening_rounds = 0;     ///< stiffening rounds done (stops early when nothing is flipped)
  /// a stiffening round could not be factorized (its weights grew too large); the rounds stopped
  /// there and the map with the fewest flips so far is returned
  bool stiffening_stopped = false;
  double seam_max_error = 0;     ///< largest seam violation (and, when rounded, distance of a gap to an integer), divided by max(1, parameter range)
  /// with rounding, and `parameters::integer_singularities()` or cones on feature edges: the
  /// largest distance of such a cone's texture coordinates (at every corner of the cone) to the
  /// nearest integer point, divided by max(1, parameter range); 0 otherwise. Checked on the
  /// result, as the seams are.
  double cone_max_error = 0;
  /// with `parameters::feature_edge_map()`: the feature edges put on iso-lines (one coordinate
  /// equal at both ends, in one face's chart)
  std::size_t feature_edges = 0;
  /// feature edges left off their iso-line: where a closed chain of feature edges would have its
  /// coordinate change sign around it (it cannot then lie on one integer line), and the less
  /// aligned of two feature edges of one face
  std::size_t unaligned_feature_edges = 0;
  /// feature edges taken off their iso-lines because the map folded within one grid cell of their
  /// curve (`parameters::feature_release_rounds()`)
  std::size_t released_feature_edges = 0;
  /// rounds of fold-over removal after a release (each goes on from the map of the last; without
  /// the fold-over removal, or when the map still folds after the last, the layout is solved
  /// again, with a new factorization)
  int feature_release_rounds = 0;
  /// the largest difference of the constant coordinate between the ends of an aligned feature edge
  /// (and, when rounded, its distance to an integer), divided by max(1, parameter range); checked
  /// on the result, as the seams are
  double feature_max_error = 0;
  std::size_t factorizations = 0; ///< sparse factorizations done by the parameterizer so far
  Untangle_report untangle;       ///< the fold-over removal stage
  /// Poincaré–Hopf per connected component of the input (checked: a solve whose singularities
  /// do not sum to χ throws `Numerical_failure`)
  std::vector<Component_index_sum> index_sums;
  /// the faces still flipped in the returned map, by index (`face_index_map`); empty when
  /// `flipped_faces` is 0
  std::vector<std::size_t> flipped_face_indices;
  /// the singular vertices within two rings of a face still flipped: where no flip-free map
  /// exists with the rounded gaps, they are usually the cause (cones rounded too close)
  std::vector<VertexDescriptor> singularities_near_flips;
  /// seconds per stage: matching, singularities, cone_cancellation, cut_graph, layout, assembly, factorization,
  /// solve (of the constructor), rounding, untangle, feature_release, output (of this solve);
  /// untangle and feature_release appear once per feature release round, untangle once more
  /// when its wider regions or its distortion relief (left to the last round) run after the
  /// last, and rounding and untangle once more when the last layout is solved anew (a map that
  /// still folds)
  std::vector<std::pair<std::string, double>> timings;
};

namespace internal {

/// A (u, v) point as a combination Σ M_k uv(h_k) of corner values (halfedge indices of the
/// solved mesh): how a positive-index star's quad corners q_k (eq. 3) enter the untangling.
using Corner_combination = std::vector<std::pair<int, Eigen::Matrix2d>>;

/// Elements that `parameterize_with_quad_stars()` adds to the untangling of its cut-open mesh:
/// the corners of the quads that will replace the petals, whose own triangles are skipped.
struct Untangle_extension
{
  struct Element
  {
    std::array<Corner_combination, 3> corner;
    Eigen::Matrix<double, 3, 2> B;
    double weight = 0;
    std::vector<int> vertices;
  };
  std::vector<char> skip_face; // by face index
  /// the elements, given the rounded map (corner value of a halfedge index)
  std::function<std::vector<Element>(const std::function<Eigen::Vector2d(int)>&)> elements;
  mutable std::vector<std::size_t> inverted; // out: the extension elements still inverted
};

} // namespace internal

namespace internal {

template <class TM>
double bounding_box_diagonal(const TM& tm) { return bounding_box_diagonal(tm, get(CGAL::vertex_point, tm)); }

/// The grid density of `parameters::density()` or `parameters::target_edge_length()` (which
/// wins when both are given), else 50 / `diagonal`.
template <class NP>
double density_of(const NP& np, double diagonal)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  constexpr bool has_density = !CGAL::parameters::is_default_parameter<NP, internal_np::density_t>::value;
  constexpr bool has_length = !CGAL::parameters::is_default_parameter<NP, internal_np::target_edge_length_t>::value;
  const double given_s = choose_parameter(get_parameter(np, internal_np::density), 1.0);
  const double given_h = choose_parameter(get_parameter(np, internal_np::target_edge_length), 1.0);
  if(!(given_s > 0) || !std::isfinite(given_s) || !(given_h > 0) || !std::isfinite(given_h))
    throw Invalid_input("the density and the target edge length must be positive and finite");
  const double s = has_length ? 1 / given_h : (has_density ? given_s : 50 / diagonal);
  if(!(s > 0) || !std::isfinite(s)) throw Invalid_input("the density (or target edge length) must be positive and finite");
  // Integer grid points are exact in double precision up to 2^53; 1e12 cells across the mesh
  // leave the map's values several digits of resolution below one cell.
  if(s * diagonal > 1e12)
  {
    std::ostringstream m;
    m << "the density " << s << " gives " << s * diagonal
      << " grid cells across the mesh; at most 1e12 keep the integer grid exact in double precision";
    throw Invalid_input(m.str());
  }
  return s;
}

/// `parameters::quad_count()`, checked (0 without it).
template <class NP>
std::size_t quad_count_of(const NP& np)
{
  const std::size_t n = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::quad_count), std::size_t(0));
  if(!CGAL::parameters::is_default_parameter<NP, internal_np::quad_count_t>::value && n == 0)
    throw Invalid_input("the quad count must be positive");
  return n;
}

/// `parameters::cone_cancellation_distance()` for the functions that know the density: the
/// caller's, else one grid cell `1/s`. 0 on a mesh without extent, which the mesh checks name.
template <class TM, class NP>
double cone_cancellation_distance_of(const TM& tm, const NP& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  if constexpr(!CGAL::parameters::is_default_parameter<NP, internal_np::cone_cancellation_distance_t>::value)
    return choose_parameter(get_parameter(np, internal_np::cone_cancellation_distance), 0.0);
  else if constexpr(!CGAL::parameters::is_default_parameter<NP, internal_np::quad_count_t>::value)
  { // the cell of unit frames: n cells cover the surface's area
    const double n = double(quad_count_of(np));
    const double area = CGAL::to_double(CGAL::Polygon_mesh_processing::area(tm, np));
    return area > 0 && std::isfinite(area) ? std::sqrt(area / n) : 0.0;
  }
  else
  {
    const double diagonal = bounding_box_diagonal(
      tm, choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point), get_const_property_map(CGAL::vertex_point, tm)));
    return diagonal > 0 && std::isfinite(diagonal) ? 1 / density_of(np, diagonal) : 0.0;
  }
}

/// The face weights of `parameters::face_weight_map()` by face index (1 without it), checked.
template <class TM, class FIM, class NP>
std::vector<double> face_weights(const TM& tm, const FIM& fim, const NP& np)
{
  std::vector<double> w(num_faces(tm), 1.0);
  if constexpr(!CGAL::parameters::is_default_parameter<NP, internal_np::face_weight_map_t>::value)
  {
    const auto wm = CGAL::parameters::get_parameter(np, internal_np::face_weight_map);
    for(auto f : faces(tm))
    {
      const double x = double(get(wm, f));
      if(!(x > 0) || !std::isfinite(x)) throw Invalid_input("the weight of " + name("face", f, fim) + " must be positive and finite");
      w[get(fim, f)] = x;
    }
  }
  return w;
}

// Writes a Seam_mesh-style edge map into a per-halfedge array (both halfedges of an edge).
template <class TM, class HIM>
struct Seam_writer
{
  using key_type = typename boost::graph_traits<TM>::edge_descriptor;
  using value_type = bool;
  using reference = bool;
  using category = boost::writable_property_map_tag;
  const TM* tm;
  std::vector<char>* seam;
  HIM him;
  friend void put(const Seam_writer& w, const key_type& e, bool b)
  {
    const auto g = halfedge(e, *w.tm);
    (*w.seam)[get(w.him, g)] = (*w.seam)[get(w.him, opposite(g, *w.tm))] = b;
  }
};

} // namespace internal

/// \ingroup PkgQuadCoverParameterization
/// Keeps what a QuadCover solve can reuse on one mesh and one frame field: the period jumps,
/// singularities and cut graph, the layout of the unknowns, the sparse matrix and its
/// factorization. `solve()` can then be called for several densities and rounding modes at
/// the cost of a few triangular solves each (the matrix does not depend on the density);
/// stiffening rounds re-factorize (numerically only) and leave the stiffened weights in place
/// until the next solve, which starts again from the base weights.
/// `parameterize()` is the one-shot wrapper.
///
/// \tparam TriangleMesh a model of `FaceListGraph`, `HalfedgeListGraph` and `VertexListGraph`, a
///         triangle mesh
template <class TriangleMesh>
class Seamless_parameterizer
{
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;

public:
  /// The report type of `solve()`.
  using Report = Parameterization_report<vertex_descriptor, halfedge_descriptor>;

  /// Analyses the field (period jumps, singularities, combing, cut graph), sets up the unknowns
  /// and factorizes the matrix.
  ///
  /// \tparam FaceFrameMap a `ReadablePropertyMap` from faces to `Frame<Kernel::Vector_3>`
  /// \param tm the mesh, a triangle mesh (see `Invalid_input` for what is rejected); it must
  ///        outlive the parameterizer and stay unchanged
  /// \param frames the frame field
  /// \param np an optional sequence of named parameters among the ones listed below
  ///
  /// \cgalNamedParamsBegin
  ///   \cgalParamNBegin{vertex_point_map}
  ///     \cgalParamDescription{a property map associating points to the vertices of `tm`}
  ///     \cgalParamType{a model of `ReadablePropertyMap` with `vertex_descriptor` as key and
  ///                    `Kernel::Point_3` as value type}
  ///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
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
  ///     \cgalParamExtra{error messages name faces by this index, and so does
  ///                     `Parameterization_report::flipped_face_indices`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{Quad_cover::parameters::symmetry_order}
  ///     \cgalParamDescription{the symmetry order `N` the field is read with}
  ///     \cgalParamType{`int`: 1, 2 or 4}
  ///     \cgalParamDefault{the order the frames carry (`Frame::symmetry_order`, written by the
  ///                       builders)}
  ///     \cgalParamExtra{only a multiple of the frames' order is accepted (a vector field may be read
  ///                     as a line or cross field, a cross field never as a vector field), else
  ///                     `Invalid_input`; it is checked but not used when matchings or period jumps are
  ///                     given (see `compute_period_jumps()`)}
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
  ///     \cgalParamDefault{0: every cone of the field is kept (the density, and so the grid cell `1 / s`, is given only to `solve()`)}
  ///     \cgalParamExtra{0 keeps every cone of the field; not used with
  ///                     `Quad_cover::parameters::matching_map` or `Quad_cover::parameters::period_jump_map`;
  ///                     a negative or non-finite value is refused (`Invalid_input`)}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{Quad_cover::parameters::singularity_index_map}
  ///     \cgalParamDescription{receives `4·ind(v)` of every vertex (0 on boundary and isolated
  ///                           vertices)}
  ///     \cgalParamType{a model of `WritablePropertyMap` with `vertex_descriptor` as key and `int` as
  ///                    value type}
  ///     \cgalParamDefault{unused}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{Quad_cover::parameters::edge_weight_map}
  ///     \cgalParamDescription{the lengths of the edges for the cut graph, which follows shortest paths
  ///                           for them (see `compute_cut_graph()`)}
  ///     \cgalParamType{a model of `ReadablePropertyMap` with `edge_descriptor` as key and `double` as
  ///                    value type}
  ///     \cgalParamDefault{the Euclidean edge length}
  ///     \cgalParamExtra{a negative or non-finite value is refused (`Invalid_input` naming the edge)}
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
  ///                           point by the rounding of `solve()`, which makes the map an integer-grid
  ///                           map}
  ///     \cgalParamType{`bool`}
  ///     \cgalParamDefault{`false`}
  ///     \cgalParamExtra{it decides the integer unknowns of the system, so it is given here and not
  ///                     to `solve()`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{Quad_cover::parameters::linear_solver}
  ///     \cgalParamDescription{the sparse solver of the QuadCover system and of the fold-over removal}
  ///     \cgalParamType{`Linear_solver`}
  ///     \cgalParamDefault{`Linear_solver::automatic`: CHOLMOD when the package was built with it,
  ///                       else Eigen}
  ///     \cgalParamExtra{`Linear_solver::cholmod` without SuiteSparse is refused (`Invalid_input`)}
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
  /// \cgalNamedParamsEnd
  ///
  /// \throws Invalid_input for an invalid mesh or field (see `compute_period_jumps()`), or a
  ///         face weight that is not positive and finite
  /// \throws Invalid_input also if `Linear_solver::cholmod` is asked for and the package was
  ///         built without SuiteSparse
  /// \throws Numerical_failure if the factorization fails, or the singularities of a connected
  ///         component do not sum to its Euler characteristic (Poincaré–Hopf, see
  ///         `Parameterization_report::index_sums`)
  template <class FaceFrameMap, class NamedParameters = CGAL::parameters::Default_named_parameters>
  Seamless_parameterizer(const TriangleMesh& tm, const FaceFrameMap& frames,
                         const NamedParameters& np = CGAL::parameters::default_values())
    : tm_(tm),
      solver_(internal::use_cholmod(CGAL::parameters::choose_parameter(
        CGAL::parameters::get_parameter(np, internal_np::linear_solver), Linear_solver::automatic)))
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    internal::Stage_clock clock;
    // normalized coordinates (internal/normalized_points.h): lengths in units of 2^length_exponent_
    const auto vpm = internal::normalized_point_map(tm, choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                                                        get_const_property_map(CGAL::vertex_point, tm)));
    length_exponent_ = vpm.exponent;
    const auto him = CGAL::get_initialized_halfedge_index_map(tm, np);
    const auto fim = CGAL::get_initialized_face_index_map(tm, np);
    const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
    integer_singularities_ = choose_parameter(get_parameter(np, internal_np::integer_singularities), false);

    // Field analysis into package-owned arrays (the caller's maps are not touched).
    std::vector<int> jump(num_halfedges(tm), 0), rotation(num_faces(tm), 0);
    std::vector<char> seam(num_halfedges(tm), 0);
    auto jump_map = boost::make_iterator_property_map(jump.begin(), him);
    compute_period_jumps(tm, frames, jump_map, np); // validates the mesh, once for all stages
    timings_.emplace_back("matching", clock.lap());
    const auto checked = parameters::combine(np, CGAL::Named_function_parameters<bool, internal_np::mesh_checked_t>(true));
    singularities_ = compute_singularities(tm, jump_map, checked);
    timings_.emplace_back("singularities", clock.lap());
    if constexpr(CGAL::parameters::is_default_parameter<NamedParameters, internal_np::period_jump_map_t>::value &&
                 CGAL::parameters::is_default_parameter<NamedParameters, internal_np::matching_map_t>::value)
      cancelled_cone_pairs_ = internal::cancel_cone_pairs(
        tm, jump_map, choose_parameter(get_parameter(np, internal_np::cone_cancellation_distance), 0.0), singularities_, checked);
    timings_.emplace_back("cone_cancellation", clock.lap());
    cut_ = compute_cut_graph(tm, jump_map, singularities_, internal::Seam_writer<TriangleMesh, decltype(him)>{&tm, &seam, him},
                      parameters::combine(checked, parameters::face_rotation_map(boost::make_iterator_property_map(rotation.begin(), fim))));
    timings_.emplace_back("cut_graph", clock.lap());

    // Dense connectivity, vertex types, layout of the unknowns.
    M_ = std::make_unique<internal::Halfedge_arrays>(tm, vpm, np);
    halfedge_of_.resize(num_halfedges(tm));
    for(halfedge_descriptor h : halfedges(tm)) halfedge_of_[get(him, h)] = h;
    halfedge_index_ = [him](halfedge_descriptor h) { return int(get(him, h)); };
    std::vector<int> type(M_->nv, 0);
    std::vector<char> singular(M_->nv, 0);
    for(const auto& s : singularities_)
    {
      type[get(vim, s.vertex)] = s.type;
      singular[get(vim, s.vertex)] = 1;
      singular_index_.push_back(int(get(vim, s.vertex)));
    }
    solver_cholmod_ = internal::use_cholmod(choose_parameter(get_parameter(np, internal_np::linear_solver), Linear_solver::automatic));
    feature_ = internal::feature_halfedges(tm, him, np);
    std::vector<char> integer_position(std::size_t(M_->nv), integer_singularities_ ? 1 : 0);
    for(std::size_t h = 0; h < feature_.size(); ++h) // a cone on a feature: on an integer point
      if(feature_[h]) integer_position[std::size_t(M_->target[h])] = 1;
    L_ = internal::build_seamless_layout(*M_, seam, jump, type, singular, integer_position);
    loop_relations_ = L_.relations;
    prepare_faces(frames, rotation, fim);
    number_unknowns();
    timings_.emplace_back("layout", clock.lap());

    base_weight_ = internal::face_weights(tm, fim, np);
    {
      std::vector<int> quarter(num_vertices(tm), 0);
      for(const auto& x : singularities_) quarter[get(vim, x.vertex)] = x.quarter_index;
      index_sums_ = internal::index_sums(tm, vpm, frames, quarter, jump, vim, fim, him);
      internal::check_index_sums(index_sums_);
    }
    weight_ = base_weight_;
    assemble();
    confirm_decoupled();
    timings_.emplace_back("assembly", clock.lap());
    factorize(false);
    timings_.emplace_back("factorization", clock.lap());
    precompute();
    timings_.emplace_back("solve", clock.lap());
  }

  /// Solves for one density and rounding mode and writes the corner texture coordinates.
  /// Every solve starts from the energy with the base weights (those of
  /// `Quad_cover::parameters::face_weight_map`); stiffening re-factorizes with the same
  /// pattern, once per round.
  ///
  /// \tparam UVMap a `WritablePropertyMap` from halfedges to a 2D point type constructible from
  ///         two doubles (`Kernel::Point_2`); the value of `h` is the corner of `face(h)` at
  ///         `target(h)`; border halfedges are not written
  /// \param uv receives the map; written only on success
  /// \param np an optional sequence of named parameters among the ones listed below
  ///
  /// \cgalNamedParamsBegin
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
  ///                           vertices near inverted triangles, keeping every transition, integer gap
  ///                           and cone position}
  ///     \cgalParamType{`bool`}
  ///     \cgalParamDefault{`true`}
  ///     \cgalParamExtra{it does not run when the map has vertices of positive integral index (see
  ///                     `Untangle_report::positive_index_vertices`)}
  ///   \cgalParamNEnd
  /// \cgalNamedParamsEnd
  ///
  /// \throws Invalid_input for a non-positive or non-finite density or target edge length, or a
  ///         negative number of stiffening rounds
  /// \throws Numerical_failure if the result is not finite
  template <class UVMap, class NamedParameters = CGAL::parameters::Default_named_parameters>
  Report solve(UVMap uv, const NamedParameters& np = CGAL::parameters::default_values())
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    internal::Stage_clock clock;
    // the density per unit of the mesh, and per normalized unit (E is the same with both)
    const std::size_t quads = internal::quad_count_of(np);
    const double density = quads > 0 ? density_for_quad_count(quads) : internal::density_of(np, std::ldexp(bbox_diagonal(), length_exponent_));
    const double s = std::ldexp(density, length_exponent_);
    Rounding rounding = choose_parameter(get_parameter(np, internal_np::rounding), default_rounding());
    if(rounding == Rounding::greedy && fixed_.size() > greedy_rounding_limit) rounding = Rounding::direct;
    const int rounds = choose_parameter(get_parameter(np, internal_np::stiffening_rounds), 0);
    if(rounds < 0) throw Invalid_input("the number of stiffening rounds must not be negative");
    const int release_rounds = choose_parameter(get_parameter(np, internal_np::feature_release_rounds), 3);
    if(release_rounds < 0) throw Invalid_input("the number of feature release rounds must not be negative");
    const bool untangle = choose_parameter(get_parameter(np, internal_np::untangle), true);
    const internal::Untangle_extension* extension = choose_parameter(
      get_parameter(np, internal_np::untangle_extension), static_cast<const internal::Untangle_extension*>(nullptr));

    Report r;
    r.density = density;
    r.rounding = fixed_.empty() ? Rounding::none : rounding;
    r.singularities = singularities_;
    r.cancelled_cone_pairs = cancelled_cone_pairs_;
    r.index_sums = index_sums_;
    r.timings = timings_;
    if(system_stale_ || std::find(released_.begin(), released_.end(), 1) != released_.end()) // every solve starts with all features
    {
      released_.assign(released_.size(), 0);
      weight_ = base_weight_;
      renumber();
    }
    else if(stiffened_) // every solve starts from the energy with the base weights
    {
      weight_ = base_weight_;
      refactorize();
    }
    Eigen::VectorXd y0 = s * y1_;
    r.energy_first_pass = energy(y0, s);
    std::vector<Eigen::Vector2d> first_pass_gaps = gaps(y0);
    Eigen::VectorXd y = rounded_pass(y0, s, rounding);
    r.flipped_faces_before_stiffening = flipped_faces(wedge_values(y));
    stiffening_rounds(y, r.flipped_faces_before_stiffening, rounds, s, rounding, r);
    if(!y.allFinite()) throw Numerical_failure("the QuadCover solve gave non-finite values");
    r.timings.emplace_back("rounding", clock.lap());
    r.untangle.enabled = untangle;
    int untangles = 0, warm_rounds = 0;
    std::vector<int> relief_centres; // of the untangle runs before a release (their relief is left to the last run)
    for(;;)
    {
      // Feature release (while rounds are left): the curves that the untangled map still folds
      // next to are taken off their iso-lines, and the map is untangled again. Until the last
      // round the untangle tries only its first two regions (the wider ones seldom undo a fold
      // next to a curve that the release then takes), and its distortion relief waits for the
      // map of the last round.
      const bool releasable = r.feature_release_rounds < release_rounds && !features_.empty();
      if(untangle)
      {
        untangle_unknowns(y, s, extension, r.untangle, untangles++ == 0, &relief_centres, releasable);
        r.timings.emplace_back("untangle", clock.lap());
      }
      if(!releasable) break;
      const std::vector<Eigen::Vector2d> w = wedge_values(y);
      const std::size_t released = release_features_near(flipped_face_list(w), s);
      if(released == 0)
      {
        // nothing to release: the wider regions, and the relief
        if(untangles > 0 && r.untangle.positive_index_vertices == 0 && (r.untangle.inverted_after > 0 || !relief_centres.empty()))
        {
          untangle_unknowns(y, s, extension, r.untangle, false, &relief_centres);
          r.timings.emplace_back("untangle", clock.lap());
        }
        break;
      }
      r.released_feature_edges += released;
      ++r.feature_release_rounds;
      weight_ = base_weight_;
      number_unknowns();
      system_stale_ = true; // H, its factor and the first pass are those of the layout before the release
      // The new layout has fewer constraints (the released curves'): the untangled map is one of
      // its maps, and the next untangle goes on from it, with the released curves free; its
      // gaps, cones and untangled parts stay, and so does the first pass (with every feature
      // on its iso-line). Without the untangle (not asked for, or not run for vertices of
      // positive integral index), the new layout is solved and rounded again.
      const bool warm = untangles > 0 && r.untangle.positive_index_vertices == 0 && unknowns_of(w, rounding != Rounding::none, y);
      if(!warm)
      {
        refactorize_layout();
        y0 = s * y1_;
        r.energy_first_pass = energy(y0, s);
        first_pass_gaps = gaps(y0);
        y = rounded_pass(y0, s, rounding);
        if(!y.allFinite()) throw Numerical_failure("the QuadCover solve gave non-finite values");
      }
      r.timings.emplace_back("feature_release", clock.lap());
      warm_rounds += warm;
    }
    // A map that still folds after rounds that went on from the untangled map: the last layout
    // solved and rounded anew may fold less (where most curves were released, it is closer to
    // the solve without them); the map with fewer inverted elements is kept.
    if(warm_rounds > 0 && r.untangle.inverted_after > 0)
    {
      const std::vector<std::size_t> inverted = extension ? extension->inverted : std::vector<std::size_t>();
      refactorize_layout();
      const Eigen::VectorXd y0_anew = s * y1_;
      Eigen::VectorXd y_anew = rounded_pass(y0_anew, s, rounding);
      if(!y_anew.allFinite()) throw Numerical_failure("the QuadCover solve gave non-finite values");
      r.timings.emplace_back("rounding", clock.lap());
      Untangle_report anew;
      untangle_unknowns(y_anew, s, extension, anew);
      r.timings.emplace_back("untangle", clock.lap());
      const bool better = anew.inverted_after < r.untangle.inverted_after;
      gather(r.untangle, anew, better);
      if(better)
      {
        y = y_anew;
        r.energy_first_pass = energy(y0_anew, s);
        first_pass_gaps = gaps(y0_anew);
      }
      else if(extension) extension->inverted = inverted;
    }
    r.energy = energy(y, s);
    y_ = y;
    s_ = s;
    rounded_ = rounding != Rounding::none;
    write_map(uv, r, rounding != Rounding::none, first_pass_gaps);
    r.factorizations = factorizations_;
    r.timings.emplace_back("output", clock.lap());
    return r;
  }

  /// Runs the fold-over removal stage (`parameters::untangle()`) on a map of the last `solve()`
  /// edited by the caller, and writes the result back. The map is read at one corner per vertex
  /// (the others follow by the transitions); the transitions, gaps and cone positions of the last
  /// solve are kept, so that the result is seamless with the same gaps.
  ///
  /// \tparam UVMap a `ReadWritePropertyMap` from halfedges to a 2D point type, as in `solve()`
  /// \param uv the map to untangle, as written by `solve()`; read and written
  /// \returns the report of `solve()` for the untangled map (energy, flips, transitions, untangle)
  /// \throws Invalid_input if `solve()` was not called before, or `uv` is not finite
  template <class UVMap>
  Report untangle(UVMap uv)
  {
    if(y_.size() != n_) throw Invalid_input("Seamless_parameterizer::untangle() needs a solve() first");
    internal::Stage_clock clock;
    Report r;
    r.density = std::ldexp(s_, -length_exponent_);
    r.singularities = singularities_;
    r.cancelled_cone_pairs = cancelled_cone_pairs_;
    r.index_sums = index_sums_;
    Eigen::VectorXd y = y_;
    for(int v = 0; v < M_->nv; ++v)
      if(ref_[v] >= 0)
      {
        const auto t = get(uv, halfedge_of_[ref_corner_[v]]);
        const double x[2] = {CGAL::to_double(t.x()), CGAL::to_double(t.y())};
        for(int c = 0; c < 2; ++c)
        {
          if(!std::isfinite(x[c])) throw Invalid_input("the map to untangle has a value that is not finite");
          const int j = scalar_[2 * std::size_t(v) + std::size_t(c)]; // a scalar on a feature follows its iso-line
          if(j >= 0 && vertex_of_unknown_[std::size_t(j)] == v) y[j] = x[c];
        }
      }
    r.untangle.enabled = true;
    untangle_unknowns(y, s_, nullptr, r.untangle);
    r.energy = r.energy_first_pass = energy(y, s_);
    y_ = y;
    write_map(uv, r, rounded_, gaps(y));
    r.factorizations = factorizations_;
    r.timings.emplace_back("untangle", clock.lap());
    return r;
  }

  /// The chart rotation `ρ` of a corner, in quarter turns (DESIGN §3.1): the value of the corner
  /// of `face(h)` at `target(h)` is `J^ρ w_ref + τ`, with `w_ref` the value of the vertex's
  /// reference corner and `τ` a combination of the cut paths' translations. Two corners `h1`,
  /// `h2` at one vertex are therefore related by the grid automorphism
  /// `x ↦ J^(ρ2 − ρ1) (x − uv(h1)) + uv(h2)`. `h` must not be a border halfedge.
  int corner_rotation(halfedge_descriptor h) const
  {
    CGAL_precondition(!is_border(h, tm_));
    return L_.wedges[L_.wedge_of[halfedge_index_(h)]].rho;
  }

  /// The rounding `solve()` does when `parameters::rounding()` is not given: `Rounding::greedy`
  /// with integer singularities on a field that has cones (fractional singularities), so that
  /// each cone follows the gaps and cones rounded before it; `Rounding::direct` otherwise.
  Rounding default_rounding() const
  {
    const bool cones = std::any_of(singularities_.begin(), singularities_.end(),
                                   [](const auto& x) { return x.quarter_index % 4 != 0; });
    return integer_singularities_ && cones ? Rounding::greedy : Rounding::direct;
  }

  /// Greedy rounding keeps `(H^-1)` restricted to the integer unknowns, dense, and its steps cost
  /// the square of their number: above this many it rounds directly.
  static constexpr std::size_t greedy_rounding_limit = 2000;

  /// The density (parameter units per length unit of the mesh) at which the first pass's map
  /// covers `n` unit cells of the `(u, v)` plane (`parameters::quad_count()`): its area grows
  /// with the square of the density, and rounding changes it little.
  /// \throws Invalid_input if `n` is 0 or the first pass has no positive area
  double density_for_quad_count(std::size_t n) const
  {
    if(n == 0) throw Invalid_input("the quad count must be positive");
    if(!(first_pass_area_ > 0) || !std::isfinite(first_pass_area_))
      throw Invalid_input("the quad count cannot be met: the first pass's map has no positive area");
    return std::ldexp(std::sqrt(double(n) / first_pass_area_), -length_exponent_);
  }

  /// The singular vertices of the field.
  const std::vector<Singularity<vertex_descriptor>>& singularities() const { return singularities_; }
  /// What the cut graph computation found (components, boundary loops, cut edges).
  const Cut_graph_report& cut_graph_report() const { return cut_; }
  /// The number of sparse factorizations done so far: one by the constructor (the integer
  /// unknowns are ordered last, so that the same factor also solves the rounded pass), one per
  /// stiffening round and one for the first solve after a stiffened one (numerical only: the
  /// same sparsity pattern). Solves for other densities or rounding modes do not factorize.
  std::size_t factorizations() const { return factorizations_; }
  /// Whether the system splits into equal u and v blocks (only even matchings), so that only
  /// one block is factorized.
  bool decoupled() const { return block_ > 0; }
  /// The number of scalar unknowns of the sparse system.
  std::size_t number_of_unknowns() const { return std::size_t(n_); }

private:
  // The gap d of every cut path (DESIGN §3.1) in the map y.
  std::vector<Eigen::Vector2d> gaps(const Eigen::VectorXd& y) const
  {
    std::vector<Eigen::Vector2d> d(L_.paths.size());
    for(std::size_t P = 0; P < d.size(); ++P)
      d[P] = Eigen::Vector2d(internal::evaluate(interface_forms_[2 * P], y), internal::evaluate(interface_forms_[2 * P + 1], y));
    return d;
  }

  // The transitions, checks and corner values of the map y_ (with the gaps of the first pass,
  // before rounding), into the report and `uv`.
  template <class UVMap>
  void write_map(UVMap& uv, Report& r, bool integral, const std::vector<Eigen::Vector2d>& first_pass_gaps) const
  {
    const std::vector<Eigen::Vector2d> w = wedge_values(y_);
    const std::vector<Eigen::Vector2d> d = gaps(y_);
    for(std::size_t P = 0; P < L_.paths.size(); ++P)
    {
      Cut_path_transition<halfedge_descriptor> t;
      for(int g : L_.paths[P].halfedges) t.halfedges.push_back(halfedge_of_[g]);
      t.matching = L_.paths[P].matching;
      for(int c = 0; c < 2; ++c)
      {
        t.gap_first_pass[c] = first_pass_gaps[P][c];
        t.gap[c] = d[P][c];
      }
      r.cut_paths.push_back(t);
    }
    r.seam_max_error = seam_error(w, integral);
    r.cone_max_error = integral ? cone_error(w) : 0.0; // the cones with an integer position
    r.feature_edges = features_.size();
    r.unaligned_feature_edges = unaligned_features_;
    r.feature_max_error = feature_error(w, integral);
    r.flipped_face_indices = flipped_face_list(w);
    r.flipped_faces = r.flipped_face_indices.size();
    r.singularities_near_flips = singularities_near(r.flipped_face_indices);
    using UV = typename boost::property_traits<UVMap>::value_type;
    for(int g = 0; g < M_->nh; ++g)
      if(!M_->is_border(g)) put(uv, halfedge_of_[g], UV(w[L_.wedge_of[g]].x(), w[L_.wedge_of[g]].y()));
  }

  // The singular vertices within two rings of the given faces.
  std::vector<vertex_descriptor> singularities_near(const std::vector<std::size_t>& faces) const
  {
    std::vector<vertex_descriptor> out;
    if(faces.empty()) return out;
    std::vector<int> level(M_->nv, -1), queue;
    for(std::size_t f : faces)
    {
      int h = M_->face_halfedge[f];
      for(int c = 0; c < 3; ++c, h = M_->next[h])
        if(level[M_->target[h]] < 0) { level[M_->target[h]] = 0; queue.push_back(M_->target[h]); }
    }
    for(std::size_t i = 0; i < queue.size(); ++i)
    {
      const int v = queue[i];
      if(level[v] >= 2) continue;
      int h = M_->vertex_halfedge[v];
      const int start = h;
      do {
        const int u = M_->source(h);
        if(level[u] < 0) { level[u] = level[v] + 1; queue.push_back(u); }
        h = M_->opposite[M_->next[h]];
      } while(h != start);
    }
    for(const auto& x : singularities_)
      if(level[singular_index_[std::size_t(&x - singularities_.data())]] >= 0) out.push_back(x.vertex);
    return out;
  }

  // The untangling elements of the faces (not those skipped by the extension) and of the
  // extension: J in the frame metric, J = ∇(u, v) (s K)⁻¹ with K = (K0; K1) the combed frame.
  std::vector<internal::Untangle_element> untangle_elements(double s, const std::vector<Eigen::Vector2d>& w,
                                                            const internal::Untangle_extension* extension) const
  {
    std::vector<internal::Untangle_element> out;
    out.reserve(std::size_t(M_->nf));
    auto point_of_wedge = [&](int wedge, const Eigen::Matrix2d& M, internal::Linear_point& p) {
      for(int c = 0; c < 2; ++c)
        for(const auto& t : forms_[2 * std::size_t(wedge) + std::size_t(c)])
        {
          const Eigen::Vector2d a = t.second * M.col(c);
          auto it = std::find_if(p.begin(), p.end(), [&](const auto& x) { return x.first == t.first; });
          if(it == p.end()) p.emplace_back(t.first, a);
          else it->second += a;
        }
    };
    for(int f = 0; f < M_->nf; ++f)
    {
      if(extension && extension->skip_face[std::size_t(f)]) continue;
      const Face_data& F = face_[std::size_t(f)];
      const Eigen::Matrix2d K = frame_metric(F, s);
      internal::Untangle_element E;
      for(int i = 0; i < 3; ++i) point_of_wedge(F.wedge[i], Eigen::Matrix2d::Identity(), E.corner[std::size_t(i)]);
      E.B = F.D.transpose() * K.inverse();
      E.weight = F.area * K.determinant();
      int h = M_->face_halfedge[f];
      for(int c = 0; c < 3; ++c, h = M_->next[h]) E.vertices.push_back(M_->target[h]);
      out.push_back(std::move(E));
    }
    if(extension)
    {
      auto value = [&](int h) { return w[std::size_t(L_.wedge_of[std::size_t(h)])]; };
      for(const auto& X : extension->elements(value))
      {
        internal::Untangle_element E;
        for(int i = 0; i < 3; ++i)
          for(const auto& t : X.corner[std::size_t(i)])
            point_of_wedge(L_.wedge_of[std::size_t(t.first)], t.second, E.corner[std::size_t(i)]);
        E.B = X.B;
        E.weight = X.weight;
        E.vertices = X.vertices;
        out.push_back(std::move(E));
      }
    }
    return out;
  }

  // The fold-over removal stage on the unknowns y: only the vertex unknowns move. It may run
  // several times in one solve (feature release rounds): R then gathers them, with the inverted
  // elements and det J before the first and after the last, and the work summed. A run
  // `before_release` (of features) tries only the first two free regions, gives a region up
  // after half as many steps without fewer inverted elements (those left are next to curves that
  // the release then frees), and when elements stay inverted it leaves the distortion relief to
  // a later run, in `relief_centres` (the vertices to relieve around; a run given them relieves
  // around them too, and empties them).
  void untangle_unknowns(Eigen::VectorXd& y, double s, const internal::Untangle_extension* extension, Untangle_report& R,
                         bool first = true, std::vector<int>* relief_centres = nullptr, bool before_release = false) const
  {
    internal::Stage_clock clock;
    Untangle_report P; // this run
    P.enabled = true;
    for(const auto& x : singularities_) P.positive_index_vertices += x.kind() == Singularity_class::positive_integer;
    const std::vector<Eigen::Vector2d> w = wedge_values(y);
    if(P.positive_index_vertices > 0) P.inverted_before = P.inverted_after = flipped_faces(w);
    else if(!extension && flipped_face_list(w).empty() && (!relief_centres || relief_centres->empty()))
      // nothing to do: no elements (most maps, and the largest meshes)
      P.min_det_before = P.min_det_after = min_frame_det(w, s);
    else
    {
      const std::size_t faces_in = extension ? std::size_t(std::count(extension->skip_face.begin(), extension->skip_face.end(), 0))
                                             : std::size_t(M_->nf);
      std::vector<int> movable = vertex_of_unknown_; // the vertex of every unknown that may move
      for(int j : springs_.held_unknowns()) movable[std::size_t(j)] = -1; // an anchor that fixes the translation
      internal::Untangler U(untangle_elements(s, w, extension), std::move(movable), M_->nv);
      internal::Untangle_options o;
      o.cholmod = solver_cholmod_;
      if(before_release)
      {
        o.rounds = 2;
        o.defer_relief = true;
        o.patience /= 2;
      }
      if(relief_centres) o.relief_vertices = std::move(*relief_centres);
      internal::Untangle_result res = U.run(y, o);
      if(relief_centres) *relief_centres = std::move(res.deferred_relief);
      P.inverted_before = res.inverted_before;
      P.inverted_after = res.inverted_after;
      P.min_det_before = res.min_det_before;
      P.min_det_after = res.min_det_after;
      P.rounds = res.rounds;
      P.iterations = res.iterations;
      P.newton_steps = res.newton_steps;
      P.free_vertices = res.free_vertices;
      P.budget_spent = res.budget_spent;
      if(extension)
      {
        extension->inverted.clear();
        for(std::size_t e : res.inverted)
          if(e >= faces_in) extension->inverted.push_back(e - faces_in);
      }
    }
    P.seconds = clock.lap();
    if(first) R = P;
    else gather(R, P, true);
  }

  // R and a later run P of the stage in one report: the work summed, and the result ("after")
  // of P when `take`, else R's.
  static void gather(Untangle_report& R, const Untangle_report& P, bool take)
  {
    if(take)
    {
      R.positive_index_vertices = P.positive_index_vertices;
      R.inverted_after = P.inverted_after;
      R.min_det_after = P.min_det_after;
    }
    R.rounds += P.rounds;
    R.iterations += P.iterations;
    R.newton_steps += P.newton_steps;
    R.free_vertices = (std::max)(R.free_vertices, P.free_vertices);
    R.budget_spent = R.budget_spent || P.budget_spent;
    R.seconds += P.seconds;
  }

  int length_exponent_ = 0; // the mesh is solved in normalized coordinates: length = 2^length_exponent_ · normalized length
  double first_pass_area_ = 0; // the (u, v) area of the first pass at density 1 per normalized unit

  double bbox_diagonal() const
  {
    internal::Vec3 lo = internal::Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for(int v = 0; v < M_->nv; ++v)
      if(M_->vertex_halfedge[v] >= 0) { lo = lo.cwiseMin(M_->point[v]); hi = hi.cwiseMax(M_->point[v]); }
    return lo.x() > hi.x() ? 0 : (hi - lo).norm();
  }

  // The first pass y0 with the integer unknowns rounded (y0 itself without rounding).
  Eigen::VectorXd rounded_pass(const Eigen::VectorXd& y0, double s, Rounding rounding)
  {
    return (rounding != Rounding::none && !fixed_.empty()) ? rounded(y0, s, rounding == Rounding::greedy) : y0;
  }

  // Stiffening: raise the weight of flipped faces, re-solve with the same pattern; keep in `y`
  // the map with the fewest flips (`flips`: those of `y`).
  void stiffening_rounds(Eigen::VectorXd& y, std::size_t flips, int rounds, double s, Rounding rounding, Report& r)
  {
    Eigen::VectorXd z = y;
    for(int round = 0; round < rounds && flips > 0; ++round)
    {
      try
      {
        stiffen(z, s); // the faces flipped in the latest map
        refactorize();
      }
      catch(const Numerical_failure&) // the weights grew beyond what the factorization takes
      {
        weight_ = base_weight_;
        refactorize();
        r.stiffening_stopped = true;
        break; // the best map so far is kept
      }
      z = rounded_pass(s * y1_, s, rounding);
      ++r.stiffening_rounds;
      const std::size_t f = flipped_faces(wedge_values(z));
      if(f < flips) { flips = f; y = z; }
    }
  }

  // Only one block of a decoupled system is factorized: make sure that H really is diag(B, B),
  // else the whole matrix is. (The numbering stays the decoupled one either way: ref_index().)
  void confirm_decoupled()
  {
    block_ = 0;
    if(!decoupled_) return;
    const Eigen::SparseMatrix<double> B = H_.topLeftCorner(half_, half_), C = H_.bottomRightCorner(half_, half_),
                                      X = H_.topRightCorner(half_, half_);
    if(X.norm() == 0 && (B - C).norm() <= 1e-12 * B.norm()) block_ = half_;
  }

  // The feature edges on iso-lines (internal/feature_alignment.h), those released excepted, the
  // elimination of the loop relations, the numbering of the unknowns and the linear forms of
  // every wedge (internal/unknowns.h).
  void number_unknowns()
  {
    std::vector<char> feature = feature_;
    for(std::size_t h = 0; h < released_.size(); ++h)
      if(released_[h]) feature[h] = 0;
    L_.relations = loop_relations_; // align_features() appends the relations of closed curves
    const std::vector<char> has_pair = internal::vertices_with_scalars(*M_, L_);
    internal::Feature_alignment A =
      internal::align_features(*M_, L_, has_pair, feature, [this](int h) { return constant_coordinate(h); }, [this](int h) { return alignment_of(h); });
    E_ = internal::eliminate_relations(L_.relations);
    internal::Unknowns U = internal::number_unknowns(*M_, L_, E_, has_pair, A);
    features_ = A.constraints;
    unaligned_features_ = A.unaligned;
    scalar_ = std::move(U.scalar);
    ref_ = std::move(U.ref);
    fixed_ = std::move(U.fixed);
    ref_corner_ = std::move(U.ref_corner);
    vertex_of_unknown_ = std::move(U.vertex_of_unknown);
    decoupled_ = U.decoupled;
    half_ = U.half;
    n_ = U.n;
    interface_forms_ = std::move(U.interface_forms);
    forms_ = std::move(U.forms);
    std::vector<internal::Form> anchor_forms;
    for(int v : internal::anchor_vertices(*M_, L_, singular_index_, feature))
      for(int c = 0; c < 2; ++c) anchor_forms.push_back(U.scalar_forms[2 * std::size_t(v) + std::size_t(c)]);
    springs_ = internal::Anchor_springs(std::move(anchor_forms));
  }

  // A new system after the set of released features changed: numbering, matrix, factorization
  // (a new pattern), first pass.
  void renumber()
  {
    number_unknowns();
    refactorize_layout();
  }

  // The system of the layout of number_unknowns(): matrix, factorization (a new pattern), first
  // pass.
  void refactorize_layout()
  {
    assemble();
    confirm_decoupled();
    factorize(false);
    precompute();
    stiffened_ = false;
    system_stale_ = false;
  }

  // The unknowns y of the current layout whose wedge values are w (the map of a layout with more
  // constraints: those of the released curves), by least squares on the wedge forms, with the
  // integer unknowns rounded when `integral`. False when no such y reproduces w (to 1e-9 of the
  // parameter range).
  bool unknowns_of(const std::vector<Eigen::Vector2d>& w, bool integral, Eigen::VectorXd& y) const
  {
    std::vector<Eigen::Triplet<double>> T;
    Eigen::VectorXd b(2 * Eigen::Index(w.size()));
    for(std::size_t i = 0; i < w.size(); ++i)
      for(int c = 0; c < 2; ++c)
      {
        b[2 * Eigen::Index(i) + c] = w[i][c];
        for(const auto& t : forms_[2 * i + std::size_t(c)]) T.emplace_back(int(2 * i) + c, t.first, t.second);
      }
    Eigen::SparseMatrix<double> A(b.size(), n_);
    A.setFromTriplets(T.begin(), T.end());
    const Eigen::SparseMatrix<double> At = A.transpose();
    Eigen::SparseMatrix<double> N = At * A;
    const double delta = 1e-13 * (std::max)(N.diagonal().maxCoeff(), 1e-300); // unknowns in no wedge stay 0
    for(int j = 0; j < n_; ++j) N.coeffRef(j, j) += delta;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(N);
    if(ldlt.info() != Eigen::Success) return false;
    Eigen::VectorXd z = ldlt.solve(At * b);
    z += ldlt.solve(At * (b - A * z)); // one step of refinement
    if(integral)
      for(int j : fixed_) z[j] = std::round(z[j]);
    double lo = std::numeric_limits<double>::max(), hi = -lo;
    for(Eigen::Index i = 0; i < b.size(); ++i) { lo = (std::min)(lo, b[i]); hi = (std::max)(hi, b[i]); }
    const double range = (std::max)(1.0, hi - lo);
    if(!z.allFinite() || (A * z - b).cwiseAbs().maxCoeff() > 1e-9 * range) return false;
    y = std::move(z);
    return true;
  }

  // Releases the feature curves (chains of aligned feature edges between vertices where other
  // than two of them meet) that come within one grid cell (1/s, s per normalized unit) of a
  // face of `flipped`; returns the number of edges released.
  std::size_t release_features_near(const std::vector<std::size_t>& flipped, double s)
  {
    if(flipped.empty()) return 0;
    if(released_.empty()) released_.assign(feature_.size(), 0);
    auto active = [&](int h) { return feature_[std::size_t(h)] && !released_[std::size_t(h)]; };
    auto around = [&](int v, auto&& f) { // the halfedges into v
      const int start = M_->vertex_halfedge[v];
      int h = start;
      do { f(h); h = M_->opposite[M_->next[h]]; } while(h != start);
    };
    // the vertices within 1/s of a flipped face (a walk from its corners, by distance to its centroid)
    std::vector<int> seen(std::size_t(M_->nv), -1), stack;
    std::vector<char> near(std::size_t(M_->nv), 0);
    for(std::size_t f : flipped)
    {
      int h = M_->face_halfedge[f];
      internal::Vec3 c = internal::Vec3::Zero();
      for(int k = 0; k < 3; ++k, h = M_->next[h]) { c += M_->point[M_->target[h]] / 3; stack.push_back(M_->target[h]); }
      double reach = 0;
      for(int v : stack) { reach = (std::max)(reach, (M_->point[v] - c).norm()); seen[std::size_t(v)] = int(f); }
      reach += 1 / s;
      while(!stack.empty())
      {
        const int v = stack.back();
        stack.pop_back();
        near[std::size_t(v)] = 1;
        around(v, [&](int g) {
          const int u = M_->source(g);
          if(seen[std::size_t(u)] != int(f) && (M_->point[u] - c).norm() <= reach) { seen[std::size_t(u)] = int(f); stack.push_back(u); }
        });
      }
    }
    std::vector<int> degree(std::size_t(M_->nv), 0);
    for(int h = 0; h < M_->nh; ++h)
      if(active(h)) ++degree[std::size_t(M_->target[h])];
    std::size_t released = 0;
    std::vector<int> chain;
    for(int h = 0; h < M_->nh; ++h)
    {
      if(!active(h) || !(near[std::size_t(M_->target[h])] || near[std::size_t(M_->source(h))])) continue;
      chain.assign(1, h); // release the whole curve of h
      while(!chain.empty())
      {
        const int g = chain.back();
        chain.pop_back();
        if(!active(g)) continue;
        released_[std::size_t(g)] = released_[std::size_t(M_->opposite[g])] = 1;
        ++released;
        for(int v : {M_->target[g], M_->source(g)})
          if(degree[std::size_t(v)] == 2)
            around(v, [&](int x) { if(active(x)) chain.push_back(x); });
      }
    }
    return released;
  }

  // The coordinate (0: u, 1: v) constant along halfedge h in its face's chart: ∇u ≈ s K_0, so u
  // is constant along the edge that is more across K_0 than across K_1.
  int constant_coordinate(int h) const
  {
    const Face_data& F = face_[std::size_t(M_->face[h])];
    const internal::Face_basis B = M_->basis(M_->face[h]);
    const internal::Vec3 d3 = M_->point[M_->target[h]] - M_->point[M_->source(h)];
    const Eigen::Vector2d d(d3.dot(B.e), d3.dot(B.b));
    return std::abs(d.dot(F.k[0])) * F.k[1].norm() <= std::abs(d.dot(F.k[1])) * F.k[0].norm() ? 0 : 1;
  }

  // How well halfedge h follows its face's frame: 1 along an axis, 0 at 45°.
  double alignment_of(int h) const
  {
    const Face_data& F = face_[std::size_t(M_->face[h])];
    const internal::Face_basis B = M_->basis(M_->face[h]);
    const internal::Vec3 d3 = M_->point[M_->target[h]] - M_->point[M_->source(h)];
    const Eigen::Vector2d d = Eigen::Vector2d(d3.dot(B.e), d3.dot(B.b)).normalized();
    const double a = std::abs(d.dot(F.k[0].normalized())), b = std::abs(d.dot(F.k[1].normalized()));
    return std::abs(a - b) / (std::max)(a + b, 1e-300);
  }

  // The largest difference of the constant coordinate along an aligned feature edge (and, when
  // integral, its distance to an integer), relative as seam_error().
  double feature_error(const std::vector<Eigen::Vector2d>& w, bool integral) const
  {
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::max()), hi = -lo;
    for(const auto& x : w) { lo = lo.cwiseMin(x); hi = hi.cwiseMax(x); }
    const double range = w.empty() ? 1 : (std::max)(1.0, (hi - lo).maxCoeff());
    double err = 0;
    for(const internal::Feature_constraint& e : features_)
    {
      const double a = w[std::size_t(e.wedge_a)][e.c], b = w[std::size_t(e.wedge_b)][e.c];
      err = (std::max)(err, std::abs(a - b));
      if(integral) err = (std::max)(err, (std::max)(std::abs(a - std::round(a)), std::abs(b - std::round(b))));
    }
    return err / range;
  }

  // Per face: area, the gradient operator D (2×3, in the face basis, corners in the order of
  // Face_basis::p), the combed frame (K_{f,s_f}, K_{f,s_f+1}) projected to the face, the corner
  // wedges.
  struct Face_data
  {
    double area;
    Eigen::Matrix<double, 2, 3> D;
    Eigen::Vector2d k[2];
    int wedge[3];
  };

  // The frame of face F at density s, K = s (K0; K1), made positive: J = ∇(u, v) K⁻¹ is the
  // Jacobian in the frame metric (J = I is the ideal).
  static Eigen::Matrix2d frame_metric(const Face_data& F, double s)
  {
    Eigen::Matrix2d K;
    K.row(0) = s * F.k[0].transpose();
    K.row(1) = s * F.k[1].transpose();
    const double scale = s * s * F.k[0].norm() * F.k[1].norm();
    if(!(K.determinant() > 1e-3 * scale)) // no positive frame: the cross field of K0
    {
      K.row(1) = Eigen::Vector2d(-K(0, 1), K(0, 0)).transpose() * (F.k[1].norm() / F.k[0].norm());
      if(!(K.determinant() > 0)) K = s * F.k[0].norm() * Eigen::Matrix2d::Identity();
    }
    return K;
  }

  // The smallest det J over the faces, J = ∇(u, v) K⁻¹ (the untangler's measure, without its
  // elements).
  double min_frame_det(const std::vector<Eigen::Vector2d>& w, double s) const
  {
    double d = std::numeric_limits<double>::infinity();
    for(int f = 0; f < M_->nf; ++f)
    {
      const Face_data& F = face_[std::size_t(f)];
      const Eigen::Matrix<double, 3, 2> B = F.D.transpose() * frame_metric(F, s).inverse();
      Eigen::Matrix2d J = Eigen::Matrix2d::Zero();
      for(int i = 0; i < 3; ++i) J += w[std::size_t(F.wedge[i])] * B.row(i);
      d = (std::min)(d, J.determinant());
    }
    return M_->nf > 0 ? d : 1;
  }

  template <class FaceFrameMap, class FIM>
  void prepare_faces(const FaceFrameMap& frames, const std::vector<int>& rotation, const FIM& fim)
  {
    face_.resize(M_->nf);
    for(face_descriptor fd : faces(tm_))
    {
      const int f = int(get(fim, fd));
      const internal::Face_basis B = M_->basis(f);
      Face_data& F = face_[f];
      const int h0 = M_->face_halfedge[f], h1 = M_->next[h0], h2 = M_->next[h1];
      const int corner[3] = {h2, h0, h1}; // halfedges pointing to B.p[0], B.p[1], B.p[2]
      F.area = B.area;
      for(int i = 0; i < 3; ++i)
      {
        const internal::Vec3 g = B.n.cross(B.p[(i + 2) % 3] - B.p[(i + 1) % 3]) / (2 * B.area);
        F.D(0, i) = g.dot(B.e);
        F.D(1, i) = g.dot(B.b);
        F.wedge[i] = L_.wedge_of[corner[i]];
      }
      const auto frame = get(frames, fd);
      for(int c = 0; c < 2; ++c)
      {
        const internal::Vec3 kp = B.project(internal::to_vec3(frame[rotation[f] + c]));
        F.k[c] = Eigen::Vector2d(kp.dot(B.e), kp.dot(B.b));
      }
    }
  }

  // H = Σ_f w_f A_f DᵀD on the u and the v forms, g1 = Σ_f w_f A_f Dᵀ K (density 1): the
  // normal equations of DESIGN §3's energy E = Σ_f A_f (|∇u − s K0|² + |∇v − s K1|²), with
  // face weights w_f (the base weights, raised by stiffening). The sparsity pattern does not depend on the weights.
  // A face adds w_f A_f DᵀD (3×3) per coordinate, spread over the unknowns of its corner forms.
  // Most faces have a few such unknowns: their entries go in as triplets. A face next to a
  // feature curve can have dozens (the curve's scalar carries the translations of the cut paths
  // it crosses), and the t² triplets of such faces, repeated along the curve, would cost more
  // than the rest of the system: those faces go into G instead, a row per coordinate and
  // gradient component, √(w_f A_f) D (the corner form), and add GᵀG.
  void assemble()
  {
    constexpr std::size_t few = 8; // unknowns of a face's coordinate taken as triplets
    std::vector<Eigen::Triplet<double>> T;
    T.reserve(std::size_t(M_->nf) * 20);
    std::vector<int> outer(1, 0), inner; // G, by compressed rows
    std::vector<double> value;
    g1_ = Eigen::VectorXd::Zero(n_);
    std::vector<std::pair<int, Eigen::Vector3d>> terms; // per unknown, its coefficients at the 3 corners
    for(int f = 0; f < M_->nf; ++f)
    {
      const Face_data& F = face_[f];
      const double a = weight_[f] * F.area, root_a = std::sqrt(a);
      const Eigen::Matrix3d Q = a * F.D.transpose() * F.D;
      for(int c = 0; c < 2; ++c) // c = 0: u, c = 1: v
      {
        const Eigen::Vector3d b = a * F.D.transpose() * F.k[c];
        face_terms(F, c, terms); // sorted by unknown
        for(const auto& p : terms) g1_[p.first] += b.dot(p.second);
        if(terms.size() <= few)
          for(const auto& p : terms)
          {
            const Eigen::Vector3d Qp = Q * p.second;
            for(const auto& q : terms) T.emplace_back(p.first, q.first, Qp.dot(q.second));
          }
        else
          for(int j = 0; j < 2; ++j)
          {
            for(const auto& p : terms)
            {
              inner.push_back(p.first);
              value.push_back(root_a * F.D.row(j).dot(p.second));
            }
            outer.push_back(int(inner.size()));
          }
      }
    }
    std::vector<Eigen::Triplet<double>> springs;
    H_.resize(n_, n_);
    H_.setFromTriplets(T.begin(), T.end());
    if(!inner.empty())
    {
      const Eigen::Map<const Eigen::SparseMatrix<double, Eigen::RowMajor>> G(int(outer.size()) - 1, n_, int(inner.size()),
                                                                           outer.data(), inner.data(), value.data());
      const Eigen::SparseMatrix<double> Gt = G.transpose(), Gc = G;
      H_ += Gt * Gc;
    }
    springs_.add(springs, H_.diagonal());
    if(!springs.empty())
    {
      Eigen::SparseMatrix<double> S(n_, n_);
      S.setFromTriplets(springs.begin(), springs.end());
      H_ += S;
    }
  }

  // The unknowns of coordinate c at the three corners of F, each with its three coefficients,
  // without those that have the same coefficient at every corner: a constant on the face has no
  // gradient (D·1 = 0), so it adds nothing to the energy (eq. 9). A feature curve's scalar,
  // taken across the cut paths the curve crosses, carries their translations into every wedge
  // along it; in a face, most of them are the same at the three corners.
  void face_terms(const Face_data& F, int c, std::vector<std::pair<int, Eigen::Vector3d>>& terms) const
  {
    terms.clear();
    for(int i = 0; i < 3; ++i)
      for(const auto& t : forms_[2 * F.wedge[i] + c])
      {
        Eigen::Vector3d e = Eigen::Vector3d::Zero();
        e[i] = t.second;
        terms.emplace_back(t.first, e);
      }
    std::sort(terms.begin(), terms.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    std::size_t n = 0;
    for(std::size_t i = 0; i < terms.size(); ++i)
      if(n > 0 && terms[n - 1].first == terms[i].first) terms[n - 1].second += terms[i].second;
      else terms[n++] = terms[i];
    terms.resize(n);
    terms.erase(std::remove_if(terms.begin(), terms.end(), [](const auto& t) {
                  return t.second[0] == t.second[1] && t.second[1] == t.second[2];
                }), terms.end());
  }

  void factorize(bool same_pattern)
  {
    const bool ok = solver_.factorize(H_, block_, same_pattern, fixed_);
    ++factorizations_;
    if(!ok) throw Numerical_failure("the sparse factorization of the QuadCover system failed");
  }

  // The first pass. The rounded pass needs nothing more: the integer unknowns F are ordered last
  // in the factorization, so the system with F fixed is solved by its leading block.
  void precompute()
  {
    y1_ = solver_.solve(g1_);
    if(!y1_.allFinite()) throw Numerical_failure("the QuadCover solve gave non-finite values");
    const std::vector<Eigen::Vector2d> w = wedge_values(y1_);
    first_pass_area_ = 0; // of the map at density 1 (per normalized unit)
    for(int f = 0; f < M_->nf; ++f)
    {
      const Face_data& F = face_[f];
      const Eigen::Vector2d a = w[F.wedge[1]] - w[F.wedge[0]], b = w[F.wedge[2]] - w[F.wedge[0]];
      first_pass_area_ += (a.x() * b.y() - a.y() * b.x()) / 2;
    }
    S_.resize(0, 0); // (H^-1)_FF, computed when greedy rounding needs it
    springs_.prepare(H_, fixed_, [this](const Eigen::VectorXd& e) { return solver_.solve_leading(e); });
  }

  // S = (H^-1)_FF, by solves for the unit vectors of F, 16 right-hand sides at a time.
  void compute_schur_block()
  {
    const int nF = int(fixed_.size());
    S_.resize(nF, nF);
    for(int k0 = 0; k0 < nF; k0 += 16)
    {
      const int m = (std::min)(16, nF - k0);
      Eigen::MatrixXd E = Eigen::MatrixXd::Zero(n_, m);
      for(int k = 0; k < m; ++k) E(fixed_[k0 + k], k) = 1;
      const Eigen::MatrixXd Z = solver_.solve(E);
      for(int k = 0; k < m; ++k)
        for(int j = 0; j < nF; ++j) S_(j, k0 + k) = Z(fixed_[j], k);
    }
    if(!S_.allFinite()) throw Numerical_failure("the QuadCover solve gave non-finite values");
  }

  void refactorize()
  {
    assemble();
    factorize(true);
    precompute();
    stiffened_ = false;
    for(int f = 0; f < M_->nf; ++f) stiffened_ = stiffened_ || weight_[f] != base_weight_[f];
  }

  std::vector<Eigen::Vector2d> wedge_values(const Eigen::VectorXd& y) const
  {
    std::vector<Eigen::Vector2d> w(L_.wedges.size());
    for(std::size_t i = 0; i < w.size(); ++i)
      w[i] = Eigen::Vector2d(internal::evaluate(forms_[2 * i], y), internal::evaluate(forms_[2 * i + 1], y));
    return w;
  }

  // Per-face Jacobian error |∇(u, v) − s K| relative to |s K|, and whether the face is flipped
  // (det ≤ 0: the same as a non-positive (u, v) triangle).
  std::pair<double, bool> distortion(const std::vector<Eigen::Vector2d>& w, int f, double s) const
  {
    const Face_data& F = face_[f];
    Eigen::Matrix<double, 2, 3> uv;
    for(int i = 0; i < 3; ++i) uv.col(i) = w[F.wedge[i]];
    const Eigen::Matrix2d J = uv * F.D.transpose(); // rows: ∇u, ∇v in the face basis
    Eigen::Matrix2d K;
    K.row(0) = s * F.k[0].transpose();
    K.row(1) = s * F.k[1].transpose();
    return {(J - K).norm() / (std::max)(K.norm(), 1e-300), J.determinant() <= 0};
  }

  // Stiffening: the weight of every flipped face is tripled, so that the next solve pulls its
  // Jacobian toward the frame (the factor was chosen on the shared meshes among additive and
  // multiplicative rules: it removed the most fold-overs per round).
  void stiffen(const Eigen::VectorXd& y, double s)
  {
    const std::vector<Eigen::Vector2d> w = wedge_values(y);
    for(int f = 0; f < M_->nf; ++f)
      if(distortion(w, f, s).second) weight_[f] *= 3;
  }

  // E = Σ_f w_f A_f (|∇u − s K0|² + |∇v − s K1|²), with the base weights (not the stiffened ones).
  double energy(const Eigen::VectorXd& y, double s) const
  {
    const std::vector<Eigen::Vector2d> w = wedge_values(y);
    double e = 0;
    for(int f = 0; f < M_->nf; ++f)
    {
      const Face_data& F = face_[f];
      for(int c = 0; c < 2; ++c)
      {
        const Eigen::Vector3d x(w[F.wedge[0]][c], w[F.wedge[1]][c], w[F.wedge[2]][c]);
        e += base_weight_[f] * F.area * (F.D * x - s * F.k[c]).squaredNorm();
      }
    }
    return e;
  }

  // The minimizer with y_F = c: A y_rest = s g1_rest − H_{rest,F} c, with A = H without the rows
  // and columns of F, one solve with the leading block of the factor, the anchors' springs then
  // taken out.
  Eigen::VectorXd solve_fixed(const Eigen::VectorXd& c, double s) const
  {
    const int nF = int(fixed_.size());
    Eigen::VectorXd cf = Eigen::VectorXd::Zero(n_);
    for(int k = 0; k < nF; ++k) cf[fixed_[k]] = c[k];
    Eigen::VectorXd y = solver_.solve_leading(s * g1_ - H_ * cf);
    springs_.release(y); // the anchors follow the rounded map (internal/anchor_springs.h)
    for(int k = 0; k < nF; ++k) y[fixed_[k]] = c[k]; // exact integers
    return y;
  }

  // Rounding of the integer unknowns F. Direct: all to their nearest integer at once. Greedy
  // (as MIQ): one at a time, the one nearest to an integer first, the others following the
  // constrained minimizer; that needs S = (H^-1)_FF (solves for |F| right-hand sides, kept for
  // later solves) and an incrementally grown Cholesky factor of S restricted to the fixed set.
  Eigen::VectorXd rounded(const Eigen::VectorXd& y0, double s, bool greedy)
  {
    const int nF = int(fixed_.size());
    Eigen::VectorXd yF(nF);
    for(int k = 0; k < nF; ++k) yF[k] = y0[fixed_[k]];
    Eigen::VectorXd c = yF.array().round().matrix();
    if(greedy)
    {
      if(S_.rows() != nF) compute_schur_block(); // kept for later solves
      std::vector<int> set;
      std::vector<char> done(nF, 0);
      Eigen::MatrixXd L = Eigen::MatrixXd::Zero(nF, nF); // Cholesky factor of S[set, set]
      Eigen::VectorXd cur = yF;
      for(int step = 0; step < nF; ++step)
      {
        int best = -1;
        double dist = 2;
        for(int k = 0; k < nF; ++k)
          if(!done[k] && std::abs(cur[k] - std::round(cur[k])) < dist) { dist = std::abs(cur[k] - std::round(cur[k])); best = k; }
        if(best < 0) throw Numerical_failure("the greedy rounding met a value that is not finite");
        done[best] = 1;
        c[best] = std::round(cur[best]);
        const int m = int(set.size());
        Eigen::VectorXd b(m);
        for(int a = 0; a < m; ++a) b[a] = S_(set[a], best);
        const Eigen::VectorXd l = L.topLeftCorner(m, m).triangularView<Eigen::Lower>().solve(b);
        L.row(m).head(m) = l.transpose();
        L(m, m) = std::sqrt((std::max)(S_(best, best) - l.squaredNorm(), 1e-300));
        set.push_back(best);
        // λ = S[set,set]^-1 (c − y0)[set]; cur = y0_F + S[:, set] λ
        Eigen::VectorXd rhs(m + 1);
        for(int a = 0; a <= m; ++a) rhs[a] = c[set[a]] - yF[set[a]];
        const auto Lm = L.topLeftCorner(m + 1, m + 1).triangularView<Eigen::Lower>();
        const Eigen::VectorXd lambda = Lm.transpose().solve(Lm.solve(rhs));
        cur = yF;
        for(int a = 0; a <= m; ++a) cur += S_.col(set[a]) * lambda[a];
      }
    }
    separate_fixed_corners(c, yF, s);
    return solve_fixed(c, s);
  }

  // Rounding choices that put fixed corners (cones) where no fold-free map can
  // reach them are undone (see internal/fixed_corners.h).
  void separate_fixed_corners(Eigen::VectorXd& c, const Eigen::VectorXd& yF, double s) const
  {
    std::vector<int> quarter(std::size_t(M_->nv), 0);
    for(std::size_t i = 0; i < singularities_.size(); ++i) quarter[std::size_t(singular_index_[i])] = singularities_[i].quarter_index;
    // the cone pair checks with integer singularities only: without them the cones sit where the
    // gaps put them, and a repair that moves gaps for them costs more folds than it saves
    const internal::Fixed_corner_checks checks(*M_, L_, forms_, vertex_of_unknown_, fixed_, quarter, yF, integer_singularities_ ? s : 0.0);
    checks.separate(c);
  }

  // Largest violation of uv_R = J^r uv_L + d with one d per path (integral when rounded), over
  // both ends of every cut edge, relative to the parameter range.
  double seam_error(const std::vector<Eigen::Vector2d>& w, bool integral) const
  {
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::max()), hi = -lo;
    for(const auto& x : w) { lo = lo.cwiseMin(x); hi = hi.cwiseMax(x); }
    const double range = w.empty() ? 1 : (std::max)(1.0, (hi - lo).maxCoeff());
    double err = 0;
    for(const internal::Cut_path& P : L_.paths)
    {
      const internal::Mat2 R = internal::rotation(P.matching);
      Eigen::Vector2d d0;
      bool first = true;
      for(int h : P.halfedges)
      {
        const int o = M_->opposite[h];
        const Eigen::Vector2d da = w[L_.wedge_of[o]] - R * w[L_.wedge_of[M_->prev(h)]];
        const Eigen::Vector2d db = w[L_.wedge_of[M_->prev(o)]] - R * w[L_.wedge_of[h]];
        if(first) { d0 = da; first = false; }
        err = (std::max)(err, (std::max)((da - d0).cwiseAbs().maxCoeff(), (db - d0).cwiseAbs().maxCoeff()));
      }
      if(integral && !first) err = (std::max)(err, (d0 - d0.array().round().matrix()).cwiseAbs().maxCoeff());
    }
    return err / range;
  }

  // The largest distance of a cone corner to the integer grid, relative as seam_error().
  double cone_error(const std::vector<Eigen::Vector2d>& w) const
  {
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::max()), hi = -lo;
    for(const auto& x : w) { lo = lo.cwiseMin(x); hi = hi.cwiseMax(x); }
    const double range = w.empty() ? 1 : (std::max)(1.0, (hi - lo).maxCoeff());
    double err = 0;
    for(int h = 0; h < M_->nh; ++h)
      if(!M_->is_border(h) && L_.cone_var[M_->target[h]] >= 0)
      {
        const Eigen::Vector2d& x = w[L_.wedge_of[h]];
        err = (std::max)(err, (x - x.array().round().matrix()).cwiseAbs().maxCoeff());
      }
    return err / range;
  }

  std::vector<std::size_t> flipped_face_list(const std::vector<Eigen::Vector2d>& w) const
  {
    using EK = CGAL::Exact_predicates_inexact_constructions_kernel;
    std::vector<std::size_t> out;
    for(int f = 0; f < M_->nf; ++f)
    {
      const int h0 = M_->face_halfedge[f], h1 = M_->next[h0], h2 = M_->next[h1];
      const auto& a = w[L_.wedge_of[h2]];
      const auto& b = w[L_.wedge_of[h0]];
      const auto& c = w[L_.wedge_of[h1]];
      if(CGAL::orientation(EK::Point_2(a.x(), a.y()), EK::Point_2(b.x(), b.y()), EK::Point_2(c.x(), c.y())) !=
         CGAL::POSITIVE)
        out.push_back(std::size_t(f));
    }
    return out;
  }

  std::size_t flipped_faces(const std::vector<Eigen::Vector2d>& w) const { return flipped_face_list(w).size(); }


  const TriangleMesh& tm_;
  bool integer_singularities_ = false;
  std::size_t cancelled_cone_pairs_ = 0;
  std::vector<Singularity<vertex_descriptor>> singularities_;
  std::vector<Component_index_sum> index_sums_;
  Cut_graph_report cut_;
  std::unique_ptr<internal::Halfedge_arrays> M_;
  std::vector<halfedge_descriptor> halfedge_of_;
  internal::Seamless_layout L_;
  internal::Eliminated_relations E_;
  std::vector<int> ref_, fixed_;
  std::vector<int> scalar_;             // per vertex scalar 2v + c: its unknown, or -1 (none, or eliminated by a feature)
  std::vector<internal::Feature_constraint> features_; // the aligned feature edges
  std::vector<char> feature_;           // per halfedge: a feature edge (parameters::feature_edge_map())
  std::vector<char> released_;          // per halfedge: a feature edge released by the current solve()
  Eigen::MatrixXd loop_relations_;      // the layout's relations, before those of the closed feature curves
  std::size_t unaligned_features_ = 0;
  std::vector<int> ref_corner_;         // per vertex: a halfedge whose corner is its reference wedge
  std::vector<int> vertex_of_unknown_;  // per unknown: its vertex, or -1 (interface unknowns)
  internal::Anchor_springs springs_;   // hold each component's anchor at (0, 0) in the first pass
  std::vector<int> singular_index_;     // per singularity: its vertex index
  bool solver_cholmod_ = false;
  Eigen::VectorXd y_;                   // the unknowns of the last solve
  double s_ = 0;
  bool rounded_ = false;
  std::function<int(halfedge_descriptor)> halfedge_index_;
  bool decoupled_ = false;
  int half_ = 0; // > 0 when decoupled: the u unknowns come first, then the v unknowns in the same order
  int block_ = 0; // > 0: H is diag(B, B) with B of this size, and only B is factorized
  std::vector<internal::Form> forms_, interface_forms_;
  int n_ = 0;
  Eigen::SparseMatrix<double> H_;
  std::vector<Face_data> face_;
  std::vector<double> base_weight_, weight_;
  bool stiffened_ = false;
  Eigen::VectorXd g1_, y1_;
  Eigen::MatrixXd S_;
  internal::Spd_solver solver_;
  std::size_t factorizations_ = 0;
  bool system_stale_ = false; // after a feature release: H_, solver_ and y1_ belong to the layout before it
  std::vector<std::pair<std::string, double>> timings_;
};

/// \ingroup PkgQuadCoverParameterization
/// Computes a seamless QuadCover parameterization of `tm` guided by `frames` and writes the
/// corner texture coordinates into `uv`: the one-shot form of `Seamless_parameterizer`, its
/// constructor followed by one `Seamless_parameterizer::solve()`.
///
/// \tparam TriangleMesh a model of `FaceListGraph`, `HalfedgeListGraph` and `VertexListGraph`, a
///         triangle mesh
/// \tparam FaceFrameMap a `ReadablePropertyMap` from faces to `Frame<Kernel::Vector_3>`
/// \tparam UVMap a `WritablePropertyMap` from halfedges to a 2D point type constructible from
///         two doubles, as in `Seamless_parameterizer::solve()`
/// \param tm the mesh, a triangle mesh (see `Invalid_input` for what is rejected)
/// \param frames the frame field
/// \param uv receives the map, as in `Seamless_parameterizer::solve()`
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `tm`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `vertex_descriptor` as key and
///                    `Kernel::Point_3` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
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
///     \cgalParamExtra{error messages name faces by this index, and so does
///                     `Parameterization_report::flipped_face_indices`}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::symmetry_order}
///     \cgalParamDescription{the symmetry order `N` the field is read with}
///     \cgalParamType{`int`: 1, 2 or 4}
///     \cgalParamDefault{the order the frames carry (`Frame::symmetry_order`, written by the
///                       builders)}
///     \cgalParamExtra{only a multiple of the frames' order is accepted (a vector field may be read
///                     as a line or cross field, a cross field never as a vector field), else
///                     `Invalid_input`; it is checked but not used when matchings or period jumps are
///                     given (see `compute_period_jumps()`)}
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
///   \cgalParamNBegin{Quad_cover::parameters::singularity_index_map}
///     \cgalParamDescription{receives `4·ind(v)` of every vertex (0 on boundary and isolated
///                           vertices)}
///     \cgalParamType{a model of `WritablePropertyMap` with `vertex_descriptor` as key and `int` as
///                    value type}
///     \cgalParamDefault{unused}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::edge_weight_map}
///     \cgalParamDescription{the lengths of the edges for the cut graph, which follows shortest paths
///                           for them (see `compute_cut_graph()`)}
///     \cgalParamType{a model of `ReadablePropertyMap` with `edge_descriptor` as key and `double` as
///                    value type}
///     \cgalParamDefault{the Euclidean edge length}
///     \cgalParamExtra{a negative or non-finite value is refused (`Invalid_input` naming the edge)}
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
///   \cgalParamNBegin{Quad_cover::parameters::face_weight_map}
///     \cgalParamDescription{the weights `w_f` of the energy
///                           `E = Σ w_f A_f (|∇u − s K0|² + |∇v − s K1|²)` on the faces of `tm`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `face_descriptor` as key and `double` as
///                    value type}
///     \cgalParamDefault{1 on every face}
///     \cgalParamExtra{a weight that is not positive and finite is refused (`Invalid_input` naming
///                     the face)}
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
///                           vertices near inverted triangles, keeping every transition, integer gap
///                           and cone position}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`true`}
///     \cgalParamExtra{it does not run when the map has vertices of positive integral index (see
///                     `Untangle_report::positive_index_vertices`)}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the report of the solve
/// \throws Invalid_input for invalid input, as the constructor and `solve()` of
///         `Seamless_parameterizer`
/// \throws Numerical_failure if the factorization or the solve fails (as there)
template <class TriangleMesh, class FaceFrameMap, class UVMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
typename Seamless_parameterizer<TriangleMesh>::Report
parameterize(const TriangleMesh& tm, const FaceFrameMap& frames, UVMap uv,
             const NamedParameters& np = CGAL::parameters::default_values())
{
  const double cancellation = internal::cone_cancellation_distance_of(tm, np);
  Seamless_parameterizer<TriangleMesh> p(tm, frames, parameters::combine(np, parameters::cone_cancellation_distance(cancellation)));
  return p.solve(uv, np);
}

} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_PARAMETERIZE_H
