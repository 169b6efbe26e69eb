// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_FRAME_FIELD_H
#define CGAL_QUAD_COVER_FRAME_FIELD_H

/// \file frame_field.h
/// The frame type and the frame field built from vectors given by the caller.

#include <CGAL/Quad_cover/errors.h>
#include <CGAL/Quad_cover/parameters.h>
#include <CGAL/Quad_cover/internal/geometry.h>
#include <CGAL/Quad_cover/internal/mesh_checks.h>
#include <CGAL/Quad_cover/internal/normalized_points.h>
#include <CGAL/Quad_cover/internal/setup.h>

#include <CGAL/Kernel_traits.h>
#include <CGAL/property_map.h>
#include <boost/property_map/function_property_map.hpp>
#include <CGAL/Origin.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <cmath>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Quad_cover {

/// \ingroup PkgQuadCoverFrameFields
/// The frame of one face (DESIGN §1): two tangent vectors `K0`, `K1`. The ordered list
/// `(K0, K1, −K0, −K1)` is written `K_{f,m}`, `m` mod 4. Lengths act as sizing.
///
/// The frame carries the symmetry order `N` of its field, so that the analysis reads a
/// gradient field's poles with `N = 1` without being told: the builders write it,
/// `compute_period_jumps()` and everything built on it read it (see there for overriding it).
template <class Vector_3>
struct Frame
{
  Vector_3 k0; ///< the first frame vector `K0`
  Vector_3 k1; ///< the second frame vector `K1` (for a cross field `K1 = n × K0`)
  /// the symmetry order `N` of the field: 1 (a vector field, `K0` is a direction), 2 (a line
  /// field, `±K0` are one), 4 (a cross field, the default: `K_{f,m}` for all `m` are one)
  int symmetry_order = 4;

  /// returns `K_{f,m}` for `m` taken mod 4.
  Vector_3 operator[](int m) const
  {
    switch(((m % 4) + 4) % 4) {
      case 0: return k0;
      case 1: return k1;
      case 2: return -k0;
      default: return -k1;
    }
  }
};

/// \ingroup PkgQuadCoverFrameFields
/// What a frame-field builder made: the field's symmetry order (the one it wrote into every
/// frame, `Frame::symmetry_order`, where the analysis reads it), and how many faces had no
/// direction of their own and were filled from their neighbours.
struct Frame_field_report
{
  int symmetry_order = 4;       ///< `N` ∈ {1, 2, 4}
  std::size_t filled_faces = 0; ///< faces without a direction of their own (filled from their neighbours, or as below)
  /// connected regions of faces without a direction of their own that got none from their
  /// neighbours either: a component of a flat or umbilic surface (curvature field) or of a
  /// constant function, or a flat part across the directions around it (the top of a gear in a
  /// height field along its axis). Each gets the gradient of the coordinate x, y or z most
  /// tangent to it: on a flat region a constant field.
  std::size_t height_filled_regions = 0;
  /// seconds per stage, for the builders that have stages: `curvature_frame_field()`
  /// (jet_fitting, averaging, filling_and_output), `smoothest_frame_field()` (setup, curvature
  /// with alignment, components; vertex_system, vertex_factorization, eigenvector and polish for
  /// the components without constraints or alignment; face_system, face_factorization and
  /// face_solve for the others; output),
  /// `geodesic_polar_frame_field()` (heat, poisson, gradient)
  std::vector<std::pair<std::string, double>> timings;
};

namespace internal {

template <class Vector_3>
Vector_3 to_vector(const Vec3& v)
{ return Vector_3(v.x(), v.y(), v.z()); }

inline bool is_finite(const Vec3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

inline void check_symmetry_order(int n)
{
  if(n != 1 && n != 2 && n != 4)
  {
    std::ostringstream s;
    s << "symmetry order " << n << " is not one of 1, 2, 4";
    throw Invalid_input(s.str());
  }
}

// The symmetry order the analysis reads a field with: the one its frames carry (all faces
// must agree), or `parameters::symmetry_order()` when given, which may only add symmetry (a
// vector field read as a cross field: N a multiple of the frames' order). Invalid_input else.
template <class TriangleMesh, class FaceFrameMap, class FIM, class NP>
int field_symmetry_order(const TriangleMesh& tm, const FaceFrameMap& frames, const FIM& fim, const NP& np)
{
  int field = 0;
  typename boost::graph_traits<TriangleMesh>::face_descriptor first{};
  for(auto f : faces(tm))
  {
    const int n = get(frames, f).symmetry_order;
    if(field == 0)
    {
      check_symmetry_order(n);
      field = n;
      first = f;
    }
    else if(n != field)
    {
      std::ostringstream s;
      s << name("face", f, fim) << ": its frame has symmetry order " << n << ", " << name("face", first, fim)
        << "'s has " << field << " (a field has one symmetry order)";
      throw Invalid_input(s.str());
    }
  }
  if constexpr(CGAL::parameters::is_default_parameter<NP, internal_np::symmetry_order_t>::value)
    return field == 0 ? 4 : field;
  else
  {
    const int given = CGAL::parameters::get_parameter(np, internal_np::symmetry_order);
    check_symmetry_order(given);
    if(field != 0 && given % field != 0)
    {
      std::ostringstream s;
      s << "the field has symmetry order " << field << " (its frames say so); it cannot be read with symmetry order "
        << given << ", only with a multiple of " << field;
      throw Invalid_input(s.str());
    }
    return given;
  }
}

} // namespace internal

/// \ingroup PkgQuadCoverFrameFields
/// Builds a frame field from vectors given per face. Each `K0` is projected to its face's
/// tangent plane; `K1` is `n × K0` unless `parameters::second_vector_map()` gives it (then it is
/// projected too). Every frame carries the symmetry order of `parameters::symmetry_order()`.
/// Nothing is written if any vector is unusable.
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam VectorMap a `ReadablePropertyMap` from faces to `Kernel::Vector_3`
/// \tparam FaceFrameMap a `WritablePropertyMap` from faces to `Frame<Kernel::Vector_3>`
///
/// \param tm the mesh, a triangle mesh (see `Invalid_input` for what is rejected)
/// \param k0 the first frame vector of each face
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
///   \cgalParamNBegin{Quad_cover::parameters::second_vector_map}
///     \cgalParamDescription{the second frame vector `K1` of each face, projected to the face as
///                           `K0` is}
///     \cgalParamType{a model of `ReadablePropertyMap` with `face_descriptor` as key and
///                    `Kernel::Vector_3` as value type}
///     \cgalParamDefault{`K1 = n × K0`, `K0` turned by +90° about the face normal}
///     \cgalParamExtra{a `K1` that is zero, not finite, normal to its face or parallel to `K0` is
///                     refused (`Invalid_input` naming the face)}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::symmetry_order}
///     \cgalParamDescription{the symmetry order `N` of the field, written into every frame
///                           (`Frame::symmetry_order`) and into the report}
///     \cgalParamType{`int`: 1, 2 or 4}
///     \cgalParamDefault{4, a cross field}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the report (symmetry order as given, no filled face)
/// \throws Invalid_input if the mesh is invalid or a vector is zero, NaN, infinite or normal to
///         its face after projection; the message names the face
template <class TriangleMesh, class VectorMap, class FaceFrameMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Frame_field_report frames_from_vectors(const TriangleMesh& tm, const VectorMap& k0, FaceFrameMap frames,
                                       const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using GT = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;
  using Vector_3 = typename GT::Vector_3;
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;

  const auto vpm = internal::normalized_point_map(tm, choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm)));
  const GT gt = choose_parameter<GT>(get_parameter(np, CGAL::internal_np::geom_traits));
  internal::check_triangle_mesh(tm, vpm, gt, np);
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);

  Frame_field_report report;
  report.symmetry_order = choose_parameter(get_parameter(np, internal_np::symmetry_order), 4);
  internal::check_symmetry_order(report.symmetry_order);
  constexpr bool has_k1 = !CGAL::parameters::is_default_parameter<NamedParameters, internal_np::second_vector_map_t>::value;

  const auto k1 = choose_parameter(get_parameter(np, internal_np::second_vector_map),
                                   CGAL::Constant_property_map<face_descriptor, Vector_3>(CGAL::NULL_VECTOR));

  // Projected at a scale of its own (an exact power of two that makes the largest component
  // about 1), so that the test does not depend on the vector's length: subnormal and huge
  // vectors are as usable as unit ones. The projection is scaled back to the given length.
  auto project = [](const internal::Face_basis& B, const internal::Vec3& v, bool& usable) {
    usable = internal::is_finite(v) && v.cwiseAbs().maxCoeff() > 0;
    if(!usable) return v;
    const int e = std::ilogb(v.cwiseAbs().maxCoeff());
    const internal::Vec3 unit = internal::Vec3(std::ldexp(v.x(), -e), std::ldexp(v.y(), -e), std::ldexp(v.z(), -e));
    const internal::Vec3 p = B.project(unit);
    usable = p.norm() > 1e-12 * unit.norm();
    return internal::Vec3(std::ldexp(p.x(), e), std::ldexp(p.y(), e), std::ldexp(p.z(), e));
  };
  // Compute everything first: the caller's map is written only when every face is usable.
  std::vector<std::pair<face_descriptor, Frame<Vector_3>>> out;
  out.reserve(num_faces(tm));
  for(face_descriptor f : faces(tm))
  {
    const internal::Face_basis B = internal::face_basis(f, tm, vpm);
    bool usable = false;
    const internal::Vec3 pa = project(B, internal::to_vec3(get(k0, f)), usable);
    if(!usable)
      throw Invalid_input(internal::name("face", f, fim) +
                          ": its frame vector K0 is zero, not finite or normal to the face");
    internal::Vec3 pb = B.rotate(pa);
    if(has_k1)
    {
      pb = project(B, internal::to_vec3(get(k1, f)), usable);
      if(!usable)
        throw Invalid_input(internal::name("face", f, fim) +
                            ": its frame vector K1 is zero, not finite or normal to the face");
      if(pa.stableNormalized().cross(pb.stableNormalized()).norm() <= 1e-12)
        throw Invalid_input(internal::name("face", f, fim) + ": its frame vectors K0 and K1 are parallel");
    }
    out.emplace_back(f, Frame<Vector_3>{internal::to_vector<Vector_3>(pa), internal::to_vector<Vector_3>(pb), report.symmetry_order});
  }
  for(const auto& fk : out)
    put(frames, fk.first, fk.second);
  return report;
}

/// \ingroup PkgQuadCoverFrameFields
/// The same, with the vectors given as a `std::vector` in face-index order (as read from a
/// file).
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam Vector_3 the vector type of the kernel, `Kernel::Vector_3`
/// \tparam FaceFrameMap a `WritablePropertyMap` from faces to `Frame<Kernel::Vector_3>`
///
/// \param tm the mesh, a triangle mesh (see `Invalid_input` for what is rejected)
/// \param k0 the first frame vector of each face, in the order of `face_index_map`
/// \param frames receives the frame of each face
/// \param np an optional sequence of named parameters: the same as for the overload that takes
///        a property map
///
/// \returns the report (symmetry order as given, no filled face)
/// \throws Invalid_input as the other overload, and if `k0` does not have one entry per face
template <class TriangleMesh, class Vector_3, class FaceFrameMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Frame_field_report frames_from_vectors(const TriangleMesh& tm, const std::vector<Vector_3>& k0, FaceFrameMap frames,
                                       const NamedParameters& np = CGAL::parameters::default_values())
{
  if(k0.size() != num_faces(tm))
  {
    std::ostringstream s;
    s << "the field has " << k0.size() << " vectors for a mesh of " << num_faces(tm) << " faces";
    throw Invalid_input(s.str());
  }
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  auto map = boost::make_function_property_map<face_descriptor>(
    [&k0, fim](face_descriptor f) { return k0[get(fim, f)]; });
  return frames_from_vectors(tm, map, frames, np);
}

} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_FRAME_FIELD_H
