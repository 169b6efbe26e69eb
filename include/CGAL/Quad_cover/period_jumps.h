// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_PERIOD_JUMPS_H
#define CGAL_QUAD_COVER_PERIOD_JUMPS_H

/// \file period_jumps.h
/// Transport angles, period jumps and matchings of a frame field (DESIGN §1, paper §3).

#include <CGAL/Quad_cover/frame_field.h>
#include <CGAL/Quad_cover/internal/parallel_for.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Quad_cover {

/// \ingroup PkgQuadCoverAnalysis
/// The matching `r = p mod 4` (in 0..3) of a period jump `p` given in quarter turns.
inline int matching(int period_jump) { return ((period_jump % 4) + 4) % 4; }

namespace internal {

// θ_f, the angle of K0 in the face's basis, by face index (in parallel: each face writes only
// its own entry; the first error in face order is thrown).
template <class TriangleMesh, class Setup, class FaceFrameMap>
std::vector<double> frame_angles(const TriangleMesh& tm, const Setup& S, const FaceFrameMap& frames)
{
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  std::vector<double> theta(num_faces(tm));
  const std::vector<face_descriptor> all_faces(faces(tm).begin(), faces(tm).end());
  parallel_for(all_faces.size(), 4096, [&](std::size_t first, std::size_t last, std::size_t) {
    for(std::size_t k = first; k < last; ++k)
    {
      const face_descriptor f = all_faces[k];
      const std::size_t i = get(S.fim, f);
      const Vec3 k0 = S.basis[i].project(to_vec3(get(frames, f).k0));
      if(!is_finite(k0) || k0.norm() == 0)
        throw Invalid_input(name("face", f, S.fim) + ": its frame vector K0 is zero, not finite or normal to the face");
      theta[i] = S.basis[i].angle_of(k0);
    }
  });
  return theta;
}

// parameters::period_jump_map(): the caller's jumps, checked antisymmetric, by halfedge index.
template <class TriangleMesh, class Setup, class GivenJumps>
std::vector<int> given_period_jumps(const TriangleMesh& tm, const Setup& S, const GivenJumps& given)
{
  std::vector<int> p(num_halfedges(tm), 0);
  for(auto e : edges(tm))
  {
    const auto h = halfedge(e, tm);
    if(is_border_edge(h, tm)) continue;
    const int a = get(given, h), b = get(given, opposite(h, tm));
    if(a != -b)
      throw Invalid_input(edge_name(h, tm, S.vim) + ": the given period jumps " + std::to_string(a) + ", " +
                          std::to_string(b) + " are not opposite");
    p[get(S.him, h)] = a;
    p[get(S.him, opposite(h, tm))] = b;
  }
  return p;
}

// p_ij from the frame rotation `delta` across the edge, in quarter turns: the nearest multiple
// of 4/N, or with given matchings r_ij, r_ji the nearest integer ≡ r_ij (mod 4).
template <class Halfedge, class TriangleMesh, class Setup, class GivenMatchings>
int period_jump_of(double delta, int N, Halfedge h, const TriangleMesh& tm, const Setup& S,
                   const GivenMatchings* given_r)
{
  if(!given_r)
  {
    const int step = 4 / N; // quarter turns per symmetry step
    return step * int(std::lround(delta / step));
  }
  const int r = get(*given_r, h), r_opp = get(*given_r, opposite(h, tm));
  if(r < 0 || r > 3 || matching(r + r_opp) != 0)
  {
    std::ostringstream s;
    s << edge_name(h, tm, S.vim) << ": the given matchings " << r << ", " << r_opp << " are not in 0..3 or not opposite mod 4";
    throw Invalid_input(s.str());
  }
  return r + 4 * int(std::lround((delta - r) / 4));
}

} // namespace internal

/// \ingroup PkgQuadCoverAnalysis
/// Computes the period jump `p_ij` of every interior edge, in quarter turns, and writes it on
/// both halfedges: on `h` it is the jump from `face(h)` = i to `face(opposite(h))` = j,
/// `p_ij = (4/N) · round((θ_i + κ_ij − θ_j) / (2π/N))`, with `θ` the angle of `K0` in the face's
/// basis and `κ_ij` the transport angle. It is rounded once per edge and `p_ji = −p_ij` exactly.
/// The frame `K_{i,k}` transported to `j` is `K_{j,k+p_ij}` (matching `r_ij = p_ij mod 4`, paper
/// Definition 1). Border halfedges and their opposites get 0.
///
/// With `parameters::matching_map()` the caller fixes the matchings instead: `p_ij` is then the
/// integer nearest to `(θ_i + κ_ij − θ_j)/(π/2)` among those `≡ r_ij (mod 4)`, and the symmetry
/// order is not used. With `parameters::period_jump_map()` the jumps are copied as they are.
///
/// The symmetry order `N` is the one the frames carry (`Frame::symmetry_order`, written by the
/// builders), so that a gradient field is read as one without being told.
/// `parameters::symmetry_order()` overrides it with a multiple of it: a vector field may be
/// read as a line or cross field, a cross field never as a vector field.
///
/// \tparam TriangleMesh a model of `FaceListGraph`, `EdgeListGraph` and `HalfedgeListGraph`
/// \tparam FaceFrameMap a `ReadablePropertyMap` from faces to `Frame<Kernel::Vector_3>`
/// \tparam PeriodJumpMap a `WritablePropertyMap` from halfedges to `int`
/// \param tm the mesh, a triangle mesh (see `Invalid_input` for what is rejected)
/// \param frames the frame of each face
/// \param period_jumps receives the period jump of each halfedge, in quarter turns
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
/// \cgalNamedParamsEnd
///
/// \throws Invalid_input if the mesh is invalid, a frame vector `K0` is zero or not finite, the
///         frames' symmetry orders differ or one is not 1, 2 or 4, the given symmetry order is
///         not a multiple of the frames', or a given matching is not in 0..3 or not
///         antisymmetric (`r_ji ≠ −r_ij mod 4`), or given period jumps are not antisymmetric;
///         the message names the face or edge
template <class TriangleMesh, class FaceFrameMap, class PeriodJumpMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
void compute_period_jumps(const TriangleMesh& tm, const FaceFrameMap& frames, PeriodJumpMap period_jumps,
                          const NamedParameters& np = CGAL::parameters::default_values())
{
  using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;
  using edge_descriptor = typename boost::graph_traits<TriangleMesh>::edge_descriptor;
  const internal::Mesh_setup<TriangleMesh, NamedParameters> S(tm, np);
  const int N = internal::field_symmetry_order(tm, frames, S.fim, np);
  const std::vector<double> theta = internal::frame_angles(tm, S, frames);

  std::vector<int> p;
  if constexpr(!CGAL::parameters::is_default_parameter<NamedParameters, internal_np::period_jump_map_t>::value)
    p = internal::given_period_jumps(tm, S, CGAL::parameters::get_parameter(np, internal_np::period_jump_map));
  else
  {
    constexpr bool given = !CGAL::parameters::is_default_parameter<NamedParameters, internal_np::matching_map_t>::value;
    const auto given_r = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::matching_map),
                                                            CGAL::Constant_property_map<halfedge_descriptor, int>(0));
    auto basis_of = [&](auto f) -> const internal::Face_basis& { return S.basis_of(f); };
    p.assign(num_halfedges(tm), 0);
    // (in parallel: each edge writes only its own two halfedges)
    const std::vector<edge_descriptor> all_edges(edges(tm).begin(), edges(tm).end());
    internal::parallel_for(all_edges.size(), 4096, [&](std::size_t first, std::size_t last, std::size_t) {
      for(std::size_t k = first; k < last; ++k)
      {
        const halfedge_descriptor h = halfedge(all_edges[k], tm);
        if(is_border_edge(h, tm)) continue;
        const std::size_t i = get(S.fim, face(h, tm)), j = get(S.fim, face(opposite(h, tm), tm));
        const double kappa = internal::transport_angle(h, tm, S.vpm, S.him, basis_of);
        const double delta = (theta[i] + kappa - theta[j]) / (CGAL_PI / 2); // in quarter turns
        if(!std::isfinite(delta))
          throw Numerical_failure(internal::edge_name(h, tm, S.vim) + ": the frame rotation across it is not finite");
        const int pij = internal::period_jump_of(delta, N, h, tm, S, given ? &given_r : nullptr);
        p[get(S.him, h)] = pij;
        p[get(S.him, opposite(h, tm))] = -pij; // never rounded twice: p_ji = −p_ij exactly
      }
    });
  }
  for(auto h : halfedges(tm))
    put(period_jumps, h, p[get(S.him, h)]);
}

} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_PERIOD_JUMPS_H
