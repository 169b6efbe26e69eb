// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_GRADIENT_FRAME_FIELD_H
#define CGAL_QUAD_COVER_GRADIENT_FRAME_FIELD_H

/// \file gradient_frame_field.h
/// Frame fields of symmetry order 1 from one global vector field: the gradient of a function
/// (or of a coordinate) and its 90° rotation, or the rotation field about an axis.

#include <CGAL/Quad_cover/frame_field.h>
#include <CGAL/Quad_cover/internal/cotangent_laplacian.h>
#include <CGAL/Quad_cover/internal/fill_directions.h>
#include <CGAL/Quad_cover/internal/sparse_solver.h>

#include <CGAL/bounding_box.h>

namespace CGAL {
namespace Quad_cover {

/// \ingroup PkgQuadCoverFrameFields
/// A coordinate axis, for `height_frame_field()` and `rotation_frame_field()`.
enum class Axis { x = 0, y = 1, z = 2 };

namespace internal {

// Shared tail of the builders: fill faces without direction, set K1 = n × K0, write the map.
template <class TM, class FIM, class FaceFrameMap, class Vector_3>
Frame_field_report write_unit_frames(const TM& tm, const FIM& fim, const std::vector<Face_basis>& basis,
                                     std::vector<Vec3>& dir, FaceFrameMap frames, const Vector_3*)
{
  Frame_field_report report;
  report.symmetry_order = 1;
  const Filled_directions filled = fill_missing_directions(tm, fim, basis, dir);
  report.filled_faces = filled.faces;
  report.height_filled_regions = filled.regions;
  for(auto f : faces(tm))
  {
    const std::size_t i = get(fim, f);
    put(frames, f, Frame<Vector_3>{to_vector<Vector_3>(dir[i]), to_vector<Vector_3>(basis[i].rotate(dir[i])), 1});
  }
  return report;
}

/// The diffused function `f` of `parameters::smoothing_time()`: `(M + T h² L) f = M z` with the
/// cotangent Laplacian `L`, the lumped mass `M` and the mean edge length `h` (of the normalized
/// points, so that `f` does not depend on the mesh's scale), `z[i]` per vertex index. One
/// sparse factorization of the vertex Laplacian's size. Isolated vertices keep their value.
template <class TM, class VIM, class FIM>
std::vector<double> diffused(const TM& tm, const VIM& vim, const FIM& fim, const std::vector<Face_basis>& basis,
                             const std::vector<double>& z, double T, bool cholmod)
{
  const int nv = int(num_vertices(tm));
  const Cotangent_laplacian C = cotangent_laplacian(tm, vim, fim, basis);
  const double h = C.mean_edge;
  Sparse_matrix A = C.L; // a copy: the positions of C.diagonal hold
  A.coeffs() *= T * h * h;
  Eigen::VectorXd b(nv);
  for(int i = 0; i < nv; ++i)
  {
    const double m = C.mass[i] > 0 ? C.mass[i] : 1.0; // isolated: f = z
    A.valuePtr()[C.diagonal[std::size_t(i)]] += m;
    b[i] = m * z[std::size_t(i)];
  }
  Spd_solver solver(cholmod);
  if(!solver.factorize(A, 0, false, {}))
    throw Numerical_failure("the sparse factorization of the smoothing system (M + T h^2 L) failed");
  const Eigen::VectorXd f = solver.solve(b);
  std::vector<double> out(z.size());
  for(int i = 0; i < nv; ++i)
  {
    if(!std::isfinite(f[i])) throw Numerical_failure("the smoothed height is not finite");
    out[std::size_t(i)] = f[i];
  }
  return out;
}

// frames_from_gradient() on a mesh already checked, with its setup.
template <class TriangleMesh, class NP, class VertexScalarMap, class FaceFrameMap>
Frame_field_report gradient_frames(const TriangleMesh& tm, const Mesh_setup<TriangleMesh, NP>& S,
                                   const VertexScalarMap& f, FaceFrameMap frames, const NP& np)
{
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  for(auto v : vertices(tm))
    if(!is_isolated(v, tm) && !std::isfinite(double(get(f, v))))
      throw Invalid_input(name("vertex", v, vim) + ": the scalar function is not finite there");

  std::vector<Vec3> dir(num_faces(tm), Vec3::Zero());
  for(auto fd : faces(tm))
  {
    const std::size_t i = get(S.fim, fd);
    const auto h = halfedge(fd, tm);
    const std::array<double, 3> val = {double(get(f, source(h, tm))), double(get(f, target(h, tm))),
                                       double(get(f, target(next(h, tm), tm)))};
    const Vec3 g = gradient(S.basis[i], val);
    double longest = 0, scale = 0;
    for(int k = 0; k < 3; ++k)
    {
      longest = (std::max)(longest, (S.basis[i].p[(k + 1) % 3] - S.basis[i].p[k]).norm());
      scale = (std::max)(scale, std::abs(val[k]));
    }
    if(g.norm() * longest > 1e-12 * scale && is_finite(g))
      dir[i] = g.normalized();
  }
  return write_unit_frames(tm, S.fim, S.basis, dir, frames,
                           static_cast<const typename Mesh_setup<TriangleMesh, NP>::Vector_3*>(nullptr));
}

} // namespace internal

/// \ingroup PkgQuadCoverFrameFields
/// Builds the frame field `K0 = ∇f / |∇f|`, `K1 = n × K0` of a per-vertex scalar function `f`
/// (symmetry order 1). A face on which `f` is constant (relative variation below 1e-12) has no
/// direction; it is filled from its neighbours, and a region that gets no direction from them
/// (a component on which `f` is constant) with the gradient of the coordinate most tangent to
/// it (the report says how many faces and regions).
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `VertexListGraph`
/// \tparam VertexScalarMap a `ReadablePropertyMap` from vertices to `double`
/// \tparam FaceFrameMap a `WritablePropertyMap` from faces to `Frame<Kernel::Vector_3>`
/// \param tm the mesh, a triangle mesh (see `Invalid_input` for what is rejected)
/// \param f the value of the scalar function at each vertex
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
/// \cgalNamedParamsEnd
///
/// \returns symmetry order 1 and the faces and regions filled
/// \throws Invalid_input if the mesh is invalid or a value of `f` is not finite
template <class TriangleMesh, class VertexScalarMap, class FaceFrameMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Frame_field_report frames_from_gradient(const TriangleMesh& tm, const VertexScalarMap& f, FaceFrameMap frames,
                                        const NamedParameters& np = CGAL::parameters::default_values())
{
  const internal::Mesh_setup<TriangleMesh, NamedParameters> S(tm, np);
  return internal::gradient_frames(tm, S, f, frames, np);
}

/// \ingroup PkgQuadCoverFrameFields
/// The gradient field of a coordinate, symmetry order 1: its singularities are the critical
/// points of the height function (index +1 at extrema, −1 at saddles). With
/// `parameters::smoothing_time()` `T > 0` the height is diffused first, so that the small bumps
/// of a scanned surface do not each become a singularity; the report's timings then have a
/// `smoothing` stage.
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `VertexListGraph`
/// \tparam FaceFrameMap a `WritablePropertyMap` from faces to `Frame<Kernel::Vector_3>`
/// \param tm the mesh, a triangle mesh (see `Invalid_input` for what is rejected)
/// \param axis the coordinate whose gradient is taken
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
///   \cgalParamNBegin{Quad_cover::parameters::smoothing_time}
///     \cgalParamDescription{the diffusion time `T` of the height, in squared mean edge lengths: the
///                           field is the gradient of `f`, `(M + T h² L) f = M z`, so that bumps
///                           narrower than about `√T` edges give no singularity}
///     \cgalParamType{`double`, finite and `≥ 0`}
///     \cgalParamDefault{0, the height itself}
///     \cgalParamExtra{`T > 0` costs one sparse factorization of the vertex Laplacian's size, with
///                     the solver of `Quad_cover::parameters::linear_solver`}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::linear_solver}
///     \cgalParamDescription{the sparse solver of the smoothing system}
///     \cgalParamType{`Linear_solver`}
///     \cgalParamDefault{`Linear_solver::automatic`: CHOLMOD when the package was built with it,
///                       else Eigen}
///     \cgalParamExtra{used only with a smoothing time `T > 0`; `Linear_solver::cholmod` without
///                     SuiteSparse is refused (`Invalid_input`)}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns symmetry order 1 and the faces and regions filled (see `frames_from_gradient()`)
/// \throws Invalid_input as `frames_from_gradient()`, or for a negative or non-finite time
/// \throws Numerical_failure if the smoothing system cannot be factorized
template <class TriangleMesh, class FaceFrameMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Frame_field_report height_frame_field(const TriangleMesh& tm, Axis axis, FaceFrameMap frames,
                                      const NamedParameters& np = CGAL::parameters::default_values())
{
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  const double T = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::smoothing_time), 0.0);
  if(!(T >= 0) || !std::isfinite(T))
    throw Invalid_input("the smoothing time must be a finite number >= 0 (in squared mean edge lengths)");
  // the coordinate relative to the mesh (normalized_points.h): far from the origin, the
  // absolute coordinate would lose the digits its differences need
  const auto vpm = internal::normalized_point_map(tm, CGAL::parameters::choose_parameter(
    CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point), get_const_property_map(CGAL::vertex_point, tm)));
  const int a = int(axis);
  if(T == 0)
  {
    auto height = boost::make_function_property_map<vertex_descriptor>(
      [vpm, a](vertex_descriptor v) { return internal::to_vec3(get(vpm, v))[a]; });
    return frames_from_gradient(tm, height, frames, np);
  }
  internal::Mesh_setup<TriangleMesh, NamedParameters> S(tm, np); // checks the mesh first
  internal::Stage_clock clock;
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  std::vector<double> z(num_vertices(tm), 0.0);
  for(vertex_descriptor v : vertices(tm))
    if(!internal::is_isolated(v, tm)) z[get(vim, v)] = internal::to_vec3(get(vpm, v))[a];
  const std::vector<double> f = internal::diffused(tm, vim, S.fim, S.basis, z, T, internal::use_cholmod(np));
  const double seconds = clock.lap();
  auto smoothed = boost::make_function_property_map<vertex_descriptor>(
    [&f, vim](vertex_descriptor v) { return f[get(vim, v)]; });
  Frame_field_report report = internal::gradient_frames(tm, S, smoothed, frames, np);
  report.timings.insert(report.timings.begin(), {"smoothing", seconds});
  return report;
}

/// \ingroup PkgQuadCoverFrameFields
/// The rotation field about an axis, symmetry order 1: `K0` = tangent projection of
/// `axis × (c_f − o)`, `c_f` the face centroid and `o` the centre of the mesh's bounding box,
/// normalized; `K1 = n × K0`. Faces whose normal is parallel to the axis, or that lie on it,
/// have no direction and are filled from their neighbours. On a surface of revolution about the
/// axis the field follows the parallels.
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam FaceFrameMap a `WritablePropertyMap` from faces to `Frame<Kernel::Vector_3>`
/// \param tm the mesh, a triangle mesh (see `Invalid_input` for what is rejected)
/// \param axis the axis of the rotation, through the centre of the bounding box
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
/// \cgalNamedParamsEnd
///
/// \returns symmetry order 1 and the faces and regions filled (see `frames_from_gradient()`)
/// \throws Invalid_input if the mesh is invalid
template <class TriangleMesh, class FaceFrameMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Frame_field_report rotation_frame_field(const TriangleMesh& tm, Axis axis, FaceFrameMap frames,
                                        const NamedParameters& np = CGAL::parameters::default_values())
{
  internal::Mesh_setup<TriangleMesh, NamedParameters> S(tm, np);
  internal::Vec3 lo = S.basis[0].p[0], hi = lo;
  for(const auto& B : S.basis)
    for(const auto& p : B.p) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
  const internal::Vec3 o = 0.5 * (lo + hi);
  internal::Vec3 a = internal::Vec3::Zero();
  a[int(axis)] = 1;

  std::vector<internal::Vec3> dir(num_faces(tm), internal::Vec3::Zero());
  for(std::size_t i = 0; i < dir.size(); ++i)
  {
    const auto& B = S.basis[i];
    const internal::Vec3 r = (B.p[0] + B.p[1] + B.p[2]) / 3 - o;
    const internal::Vec3 k = B.project(a.cross(r));
    if(k.norm() > 1e-9 * (hi - lo).norm())
      dir[i] = k.normalized();
  }
  return internal::write_unit_frames(tm, S.fim, S.basis, dir, frames,
                                     static_cast<const typename decltype(S)::Vector_3*>(nullptr));
}

} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_GRADIENT_FRAME_FIELD_H
