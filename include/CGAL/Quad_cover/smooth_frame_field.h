// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_SMOOTH_FRAME_FIELD_H
#define CGAL_QUAD_COVER_SMOOTH_FRAME_FIELD_H

/// \file smooth_frame_field.h
/// The smoothest frame field of symmetry order 1, 2 or 4 (Knöppel, Crane, Pinkall, Schröder
/// 2013, "Globally optimal direction fields"), optionally aligned with the principal
/// curvature directions, the boundary, or directions given on chosen faces; and the
/// smoothness energy of any frame field.

#include <CGAL/Quad_cover/curvature_frame_field.h>
#include <CGAL/Quad_cover/features.h>
#include <CGAL/Quad_cover/frame_field.h>
#include <CGAL/Quad_cover/gradient_frame_field.h>
#include <CGAL/Quad_cover/internal/face_connection.h>
#include <CGAL/Quad_cover/internal/face_field_system.h>
#include <CGAL/Quad_cover/internal/sparse_solver.h>
#include <CGAL/Quad_cover/internal/vertex_connection.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace CGAL {
namespace Quad_cover {
namespace internal {

/// The options of `smoothest_frame_field()`.
struct Smooth_field_options
{
  int N = 4;                      ///< the symmetry order
  double weight = 0;              ///< the alignment weight `w` with the principal curvature directions
  bool automatic_coupling = true; ///< `s` not given: 1 on closed components of genus 1, 0 elsewhere
  double coupling = 0;            ///< the curvature coupling `s`, when given
  bool boundary = false;          ///< align with the border
};

/// The options of `np`, checked (see `smoothest_frame_field()` for what is rejected).
template <class NamedParameters>
Smooth_field_options smooth_field_options(const NamedParameters& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  Smooth_field_options o;
  o.N = choose_parameter(get_parameter(np, internal_np::symmetry_order), 4);
  check_symmetry_order(o.N);
  o.weight = choose_parameter(get_parameter(np, internal_np::alignment_weight), 0.0);
  if(!std::isfinite(o.weight) || o.weight < 0)
  {
    std::ostringstream s;
    s << "the alignment weight must be finite and non-negative, not " << o.weight;
    throw Invalid_input(s.str());
  }
  if(o.weight > 0 && o.N == 1)
    throw Invalid_input("alignment to the principal curvature directions needs symmetry order 2 or 4 "
                        "(principal directions have no orientation)");
  o.automatic_coupling =
    CGAL::parameters::is_default_parameter<NamedParameters, internal_np::curvature_coupling_t>::value;
  o.coupling = choose_parameter(get_parameter(np, internal_np::curvature_coupling), 0.0);
  if(!(o.coupling >= -1 && o.coupling <= 1))
  {
    std::ostringstream s;
    s << "the curvature coupling s must lie in [-1, 1], not " << o.coupling;
    throw Invalid_input(s.str());
  }
  o.boundary = choose_parameter(get_parameter(np, internal_np::boundary_alignment), false);
  return o;
}

/// Hard constraints: z fixed on boundary faces and on the caller's faces.
struct Face_constraints
{
  std::vector<Complex> z;        ///< per face, the field; set where `fixed`
  std::vector<char> fixed;       ///< along the border or given
  std::vector<char> constrained; ///< given by `parameters::face_constraint_map()`
};

/// Each face with an edge for which `along(h)` holds (`h` its halfedge in the face) fixed along
/// the longest such edge; `given`: the faces are marked constrained (solved on the faces).
template <class TM, class NP, class Along>
void fix_faces_along(const TM& tm, const Mesh_setup<TM, NP>& S, int N, const Along& along, bool given, Face_constraints& C)
{
  for(auto f : faces(tm))
  {
    const std::size_t i = get(S.fim, f);
    double longest = 0;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
    {
      if(!along(h)) continue;
      const Vec3 d = to_vec3(get(S.vpm, target(h, tm))) - to_vec3(get(S.vpm, source(h, tm)));
      if(d.norm() <= longest) continue;
      longest = d.norm();
      C.z[i] = power_of(S.basis[i], d, N);
      C.fixed[i] = 1;
      C.constrained[i] = given ? 1 : C.constrained[i];
    }
  }
}

/// Each face with a non-zero vector in `constraint` (`parameters::face_constraint_map()`) fixed
/// along its projection to the face.
template <class TM, class NP, class FaceConstraintMap>
void fix_given_faces(const TM& tm, const Mesh_setup<TM, NP>& S, const FaceConstraintMap& constraint, int N,
                     Face_constraints& C)
{
  for(auto f : faces(tm))
  {
    const std::size_t i = get(S.fim, f);
    const Vec3 v = to_vec3(get(constraint, f));
    if(!is_finite(v))
      throw Invalid_input(name("face", f, S.fim) + ": its constraint vector is not finite");
    if(v.norm() == 0) continue;
    const Vec3 p = S.basis[i].project(v);
    if(p.norm() <= 1e-12 * v.norm())
      throw Invalid_input(name("face", f, S.fim) + ": its constraint vector is normal to the face");
    C.z[i] = power_of(S.basis[i], p, N);
    C.fixed[i] = 1;
    C.constrained[i] = 1;
  }
}

/// The hard constraints of `np`: the border faces with `boundary`, the faces along
/// `parameters::feature_edge_map()`, then the faces of `parameters::face_constraint_map()`.
template <class TM, class NP>
Face_constraints hard_constraints(const TM& tm, const Mesh_setup<TM, NP>& S, const NP& np, int N, bool boundary)
{
  const std::size_t nf = num_faces(tm);
  Face_constraints C{std::vector<Complex>(nf, 0.0), std::vector<char>(nf, 0), std::vector<char>(nf, 0)};
  if(boundary) fix_faces_along(tm, S, N, [&](auto h) { return is_border(opposite(h, tm), tm); }, false, C);
  const std::vector<char> feature = feature_halfedges(tm, S.him, np);
  if(!feature.empty()) fix_faces_along(tm, S, N, [&](auto h) { return feature[get(S.him, h)] != 0; }, true, C);
  if constexpr(!CGAL::parameters::is_default_parameter<NP, internal_np::face_constraint_map_t>::value)
    fix_given_faces(tm, S, CGAL::parameters::get_parameter(np, internal_np::face_constraint_map), N, C);
  return C;
}

/// Soft alignment: per-face weight α_f = (w / A) c_f A_f towards the unit curvature power u_f.
struct Soft_alignment
{
  std::vector<double> alpha; ///< per face, α_f (0: none)
  std::vector<Complex> aim;  ///< per face, u_f

  explicit Soft_alignment(std::size_t nf) : alpha(nf, 0.0), aim(nf, 0.0) {}
};

/// The alignment of weight `w` with the curvature powers `q = c_f e^{iNθ_f}`
/// (`curvature_powers()`), on the faces where `|q| > 1e-9`.
inline Soft_alignment soft_alignment(const std::vector<Complex>& q, const std::vector<Face_basis>& basis, double weight,
                                     double total_area)
{
  Soft_alignment A(q.size());
  for(std::size_t i = 0; i < q.size(); ++i)
    if(std::abs(q[i]) > 1e-9)
    {
      A.alpha[i] = weight / total_area * std::abs(q[i]) * basis[i].area;
      A.aim[i] = q[i] / std::abs(q[i]);
    }
  return A;
}

/// What the vertex form solves: the components of `K` not solved on the faces, the faces along
/// the border keeping their exact direction.
inline Vertex_field_problem vertex_field_problem(const Dual_components& K, const Face_constraints& C,
                                                 const Soft_alignment& alignment, const Smooth_field_options& o)
{
  Vertex_field_problem P;
  P.selected.resize(K.root.size());
  for(std::size_t i = 0; i < K.root.size(); ++i) P.selected[i] = !K.on_faces[K.root[i]];
  P.component = K.root;
  P.coupling = K.coupling;
  P.boundary = o.boundary;
  if(o.weight > 0) { P.alpha = alignment.alpha; P.aim = alignment.aim; }
  P.keep = C.fixed;
  return P;
}

} // namespace internal

/// \ingroup PkgQuadCoverFrameFields
/// The smoothest frame field, after Knöppel et al. 2013. Each face carries `z_f = e^{iNθ_f}`, `θ_f` the angle of `K0` in the face
/// basis, and the field minimizes the discrete Dirichlet energy
/// `E_smooth(z) = Σ_e w_e |z_j − e^{iNκ_ij} z_i|²` (see `smoothness_energy()`):
/// - per connected component without constraints, the globally smoothest field (paper §4) in its
///   vertex-based form (Knöppel et al. §6): one complex unknown `u_v` per vertex in the vertex's
///   tangent space, `u` the eigenvector of the smallest eigenvalue of the connection Laplacian
///   `Σ_ij w_ij |u_j − r_ij u_i|²` (cotangent weights, at least 1e-4) relative to the vertex
///   areas, by shift-invert subspace iteration on 2 vectors with Rayleigh-Ritz (until the
///   smallest Ritz value changes by less than 1e-8 relative, at most 50 steps) on one complex
///   sparse Cholesky factorization; `z_f` is the mean of its corners' `u_v` transported to the
///   face, and 3 Gauss-Seidel sweeps of `E_smooth` over the unit field follow (each sets one face
///   to its best unit value, so `E_smooth` never increases);
/// - with `parameters::alignment_weight()` `w > 0`, `u` solves the linear system of the same
///   energy plus `(w / A) Σ_f c_f A_f |z_f − q_f|²`, `q_f` the unit `N`-th power principal
///   curvature direction and `c_f` its confidence (paper §5, soft alignment; `N` = 2 or 4), each
///   face's term shared by its corners;
/// - with `parameters::boundary_alignment()`, the border vertices are fixed along the border
///   and the faces with a border edge keep the direction of that edge exactly; the others solve
///   the same linear system around them;
/// - on a component with a face of `parameters::face_constraint_map()`, those faces (and the
///   border ones) keep their direction exactly and the other faces solve the face-based system of
///   `E_smooth` (plus the alignment) around them;
/// - `parameters::curvature_coupling()` `s` adds Knöppel et al.'s curvature term: `s = 1` (the
///   holomorphic energy) gives fields with singularities of positive index only where the
///   topology allows, none on a torus, where the smoothest field (`s = 0`) of a fat enough
///   torus pairs +1/4 and −1/4 cones; by default `s = 1` on closed components of genus 1 and
///   `s = 0` elsewhere. The curvature term is the angle defect of each vertex (of each face's
///   share of its corners' defects in the face form), times `N`; where it makes the system
///   indefinite, the system is shifted by `c M` with `c` the smallest of 0, `c_max / 100` and
///   `c_max` that factorizes (`c_max` the largest `s D / A`), at the price of a slower iteration.
///
/// `K0 = (cos θ_f, sin θ_f)` with `θ_f = arg(z_f) / N`, unit length, `K1 = n × K0`. Its
/// singularities come out of `compute_singularities()` like those of any field; on a round
/// sphere the smoothest cross field has eight cones of index +1/4.
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam FaceFrameMap a `WritablePropertyMap` from faces to `Frame<Kernel::Vector_3>`
///
/// \param tm the mesh, a triangle mesh (see `Invalid_input` for what is rejected)
/// \param frames receives the frame of each face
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
///     \cgalParamExtra{error messages name faces by this index}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::symmetry_order}
///     \cgalParamDescription{the symmetry order `N` of the field, written into every frame
///                           (`Frame::symmetry_order`) and into the report}
///     \cgalParamType{`int`: 1, 2 or 4}
///     \cgalParamDefault{4, a cross field}
///     \cgalParamExtra{the alignment with the principal curvature directions needs 2 or 4}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::linear_solver}
///     \cgalParamDescription{the sparse solver of the vertex and face systems}
///     \cgalParamType{`Linear_solver`}
///     \cgalParamDefault{`Linear_solver::automatic`: CHOLMOD when the package was built with it,
///                       else Eigen}
///     \cgalParamExtra{`Linear_solver::cholmod` without SuiteSparse is refused (`Invalid_input`)}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::alignment_weight}
///     \cgalParamDescription{the weight `w` of the soft alignment with the principal curvature
///                           directions (see `Quad_cover::parameters::alignment_weight()`)}
///     \cgalParamType{`double`, finite and `≥ 0`}
///     \cgalParamDefault{0, no alignment}
///     \cgalParamExtra{a negative or non-finite `w`, and `w > 0` with symmetry order 1 (principal
///                     directions have no orientation), are refused (`Invalid_input`)}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::boundary_alignment}
///     \cgalParamDescription{whether the faces with a border edge keep the direction of their
///                           longest border edge exactly}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`false`}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::face_constraint_map}
///     \cgalParamDescription{the hard constraints: a face whose vector is not zero keeps `K0` along
///                           its projection to the face; a zero vector leaves the face free}
///     \cgalParamType{a model of `ReadablePropertyMap` with `face_descriptor` as key and
///                    `Kernel::Vector_3` as value type}
///     \cgalParamDefault{no constrained face}
///     \cgalParamExtra{it overrides `Quad_cover::parameters::boundary_alignment` on the faces it
///                     constrains; a vector that is not finite or normal to its face is refused
///                     (`Invalid_input` naming the face)}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::feature_edge_map}
///     \cgalParamDescription{the feature edges (`detect_feature_edges()`): every face with a feature
///                           edge keeps `K0` along it exactly (along the longest, on a face with two),
///                           and its component is solved on the faces}
///     \cgalParamType{a model of `ReadablePropertyMap` with `edge_descriptor` as key and `bool` as
///                    value type}
///     \cgalParamDefault{no feature edge}
///     \cgalParamExtra{`Quad_cover::parameters::face_constraint_map` overrides it on the faces it
///                     constrains}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::curvature_coupling}
///     \cgalParamDescription{the parameter `s` of Knöppel et al.'s energy family (see
///                           `Quad_cover::parameters::curvature_coupling()`)}
///     \cgalParamType{`double` in [−1, 1]}
///     \cgalParamDefault{1 on the closed components of genus 1, 0 (the smoothest field) on the
///                       others}
///     \cgalParamExtra{a value outside [−1, 1] is refused (`Invalid_input`)}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the report (the symmetry order, no filled face)
/// \throws Invalid_input if the mesh is invalid, the weight is negative or not finite, `s` is not
///         in [−1, 1], alignment is asked with symmetry order 1, or a constraint vector is not
///         finite or normal to its face
/// \throws Numerical_failure if the sparse factorization fails
template <class TriangleMesh, class FaceFrameMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Frame_field_report smoothest_frame_field(const TriangleMesh& tm, FaceFrameMap frames,
                                         const NamedParameters& np = CGAL::parameters::default_values())
{
  using Setup = internal::Mesh_setup<TriangleMesh, NamedParameters>;
  using Vector_3 = typename Setup::Vector_3;
  internal::Stage_clock clock;
  Frame_field_report report;

  // Setup: the mesh, the options, the dual edges and the hard constraints.
  const Setup S(tm, np);
  const internal::Smooth_field_options options = internal::smooth_field_options(np);
  const int N = options.N;
  const std::vector<internal::Dual_edge> E = internal::dual_edges(tm, S.vpm, S.fim, S.him, S.basis);
  internal::Face_constraints C = internal::hard_constraints(tm, S, np, N, options.boundary);
  double total_area = 0;
  for(const auto& B : S.basis) total_area += B.area;
  report.timings.emplace_back("setup", clock.lap());

  // Curvature, for the soft alignment.
  internal::Soft_alignment alignment(num_faces(tm));
  if(options.weight > 0)
  {
    const std::vector<internal::Complex> q = internal::curvature_powers(tm, S.vpm, S.vim, S.fim, S.basis, N);
    report.timings.emplace_back("curvature", clock.lap());
    alignment = internal::soft_alignment(q, S.basis, options.weight, total_area);
  }

  // Components of the dual graph, each solved on the faces or on the vertices.
  const internal::Dual_components K =
    internal::dual_components(tm, S.fim, E, C.constrained, options.automatic_coupling, options.coupling);
  internal::Face_curvature curvature;
  curvature.term.assign(num_faces(tm), 0.0);
  if(K.any_on_faces() && (options.automatic_coupling || options.coupling != 0)) // the face form's term; the vertices have their own
    curvature = internal::face_curvature_term(tm, S.vpm, S.vim, S.fim, S.basis, N, K);
  const internal::Vertex_field_problem P = internal::vertex_field_problem(K, C, alignment, options);
  report.timings.emplace_back("components", clock.lap());

  // On the vertices: the smallest eigenvector, or with alignment or the border fixed a linear
  // solve; the faces along the border keep their exact direction. The eigenvector's faces are
  // then polished.
  const std::vector<char> eigen_faces = internal::smoothest_vertex_field(
    tm, S.vpm, S.vim, S.fim, S.him, S.basis, N, P, internal::use_cholmod(np), C.z, report.timings);
  clock.lap(); // the vertex stages have their own timings
  internal::polish(E, C.z, N, eigen_faces, 3);
  report.timings.emplace_back("polish", clock.lap());

  // The components with constraints: one linear solve on the faces.
  internal::Face_system F = internal::face_unknowns(C.fixed, K, E.size());
  internal::add_edge_terms(F, E, N, K, C.z);
  internal::add_face_terms(F, alignment.alpha, alignment.aim, curvature, S.basis, total_area);
  internal::solve_face_system(F, internal::use_cholmod(np), C.z, clock, report.timings);

  // Output: K0 at angle arg(z) / N, K1 = n × K0.
  for(auto f : faces(tm))
  {
    const std::size_t i = get(S.fim, f);
    const internal::Vec3 d = internal::direction_of(S.basis[i], C.z[i], N);
    put(frames, f, Frame<Vector_3>{internal::to_vector<Vector_3>(d), internal::to_vector<Vector_3>(S.basis[i].rotate(d)), N});
  }
  report.symmetry_order = N;
  report.timings.emplace_back("output", clock.lap());
  return report;
}

/// \ingroup PkgQuadCoverFrameFields
/// The smoothness energy `E_smooth = Σ_e w_e |z_j − e^{iNκ_ij} z_i|²` of a frame field, with
/// `z_f = e^{iNθ_f}` the unit `N`-th power of `K0` in the face basis, `κ_ij` the transport
/// angle across the edge (DESIGN §1) and `w_e = ℓ_e / (|c_i − m_e| + |m_e − c_j|)` (`ℓ_e` the
/// edge length, `m_e` its midpoint, `c` the face centroids). It is 0 for a parallel field and
/// does not change with the mesh's scale; fields of the same `N` on one mesh compare by it.
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam FaceFrameMap a `ReadablePropertyMap` from faces to `Frame<Kernel::Vector_3>`
///
/// \param tm the mesh, a triangle mesh (see `Invalid_input` for what is rejected)
/// \param frames the field (only `K0` and `Frame::symmetry_order` are read)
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
///     \cgalParamExtra{error messages name faces by this index}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::symmetry_order}
///     \cgalParamDescription{the symmetry order `N` the field is read with}
///     \cgalParamType{`int`: 1, 2 or 4}
///     \cgalParamDefault{the order the frames carry (`Frame::symmetry_order`, written by the
///                       builders)}
///     \cgalParamExtra{only a multiple of the frames' order is accepted (a vector field may be read
///                     as a line or cross field, a cross field never as a vector field), else
///                     `Invalid_input`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the energy `E_smooth`
/// \throws Invalid_input if the mesh is invalid, the frames do not all carry the same symmetry
///         order, the symmetry order is not a multiple of theirs, or a vector `K0` is zero, not
///         finite or normal to its face
template <class TriangleMesh, class FaceFrameMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
double smoothness_energy(const TriangleMesh& tm, const FaceFrameMap& frames,
                         const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  internal::Mesh_setup<TriangleMesh, NamedParameters> S(tm, np);
  const int N = internal::field_symmetry_order(tm, frames, S.fim, np);
  std::vector<internal::Complex> z(num_faces(tm));
  for(auto f : faces(tm))
  {
    const std::size_t i = get(S.fim, f);
    const internal::Vec3 k = S.basis[i].project(internal::to_vec3(get(frames, f).k0));
    if(!internal::is_finite(k) || k.norm() == 0)
      throw Invalid_input(internal::name("face", f, S.fim) + ": its frame vector K0 is zero, not finite or normal to the face");
    z[i] = internal::power_of(S.basis[i], k, N);
  }
  return internal::smoothness(internal::dual_edges(tm, S.vpm, S.fim, S.him, S.basis), z, N);
}

} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_SMOOTH_FRAME_FIELD_H
