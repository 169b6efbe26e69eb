// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_CURVATURE_FRAME_FIELD_H
#define CGAL_QUAD_COVER_CURVATURE_FRAME_FIELD_H

/// \file curvature_frame_field.h
/// The principal curvature cross field (DESIGN §5): per-vertex principal directions by jet
/// fitting, averaged per face with `N`-fold symmetry.

#include <CGAL/Quad_cover/frame_field.h>
#include <CGAL/Quad_cover/gradient_frame_field.h>
#include <CGAL/Quad_cover/internal/face_connection.h>
#include <CGAL/Quad_cover/internal/fill_directions.h>
#include <CGAL/Quad_cover/internal/parallel_for.h>

#include <CGAL/Quad_cover/internal/jet_fitting.h>

#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace Quad_cover {
namespace internal {

/// Per face, `c_f e^{iNθ_f}`: the mean over its corners of the corner vertex's principal
/// direction of larger |κ| (N-th power, in the face basis) weighted by the vertex's anisotropy
/// `|κ1 − κ2| / (|κ1| + |κ2| + 1/L)`. The principal directions come from the degree-2 jet
/// (`fit_jet2()`, the computation of `CGAL::Monge_via_jet_fitting`) on the vertex's rings,
/// grown until they hold at least 16 points (at most 4 rings), oriented by the area-weighted
/// vertex normal.
template <class TM, class VPM, class VIM, class FIM>
std::vector<Complex> curvature_powers(const TM& tm, const VPM& vpm, const VIM& vim, const FIM& fim,
                                      const std::vector<Face_basis>& basis, int N,
                                      std::vector<std::pair<std::string, double>>* timings = nullptr)
{
  Stage_clock clock;
  using vertex_descriptor = typename boost::graph_traits<TM>::vertex_descriptor;
  constexpr std::size_t min_points = 16, min_fit = 6; // a degree-2 jet has 6 coefficients
  constexpr int max_rings = 4;
  const std::size_t nv = num_vertices(tm);

  std::vector<Vec3> normal(nv, Vec3::Zero());
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max()), hi = -lo;
  for(auto f : faces(tm))
    for(auto v : CGAL::vertices_around_face(halfedge(f, tm), tm))
    {
      const Face_basis& B = basis[get(fim, f)];
      normal[get(vim, v)] += B.area * B.n;
      const Vec3 p = to_vec3(get(vpm, v));
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  const double inv_scale = 1 / (hi - lo).norm();

  std::vector<Vec3> d1(nv, Vec3::Zero());
  std::vector<double> anisotropy(nv, 0.0);
  const std::vector<vertex_descriptor> all(vertices(tm).begin(), vertices(tm).end());
  auto point = [&](vertex_descriptor v) { return to_vec3(get(vpm, v)); };
  // One fit per vertex, independent of the others: in parallel, each chunk with its own scratch.
  parallel_for(all.size(), 2048, [&](std::size_t begin, std::size_t end, std::size_t) {
    std::vector<std::size_t> stamp(nv, std::size_t(-1));
    std::vector<vertex_descriptor> ring, next;
    std::vector<Vec3> pts;
    Eigen::Matrix<double, Eigen::Dynamic, 6> rows;
    Jet_curvatures jet;
    for(std::size_t k = begin; k < end; ++k)
    {
      const vertex_descriptor v = all[k];
      const std::size_t iv = get(vim, v);
      if(normal[iv].norm() == 0) continue; // isolated: ignored
      pts.assign(1, point(v));
      ring.assign(1, v);
      stamp[iv] = iv;
      for(int r = 0; r < max_rings && pts.size() < min_points && !ring.empty(); ++r)
      {
        next.clear();
        for(vertex_descriptor u : ring)
          for(auto h : CGAL::halfedges_around_target(u, tm))
          {
            const vertex_descriptor w = source(h, tm);
            if(stamp[get(vim, w)] == iv) continue;
            stamp[get(vim, w)] = iv;
            next.push_back(w);
            pts.push_back(point(w));
          }
        ring.swap(next);
      }
      if(pts.size() < min_fit) continue;
      if(!fit_jet2(pts, normal[iv].normalized(), rows, jet)) continue;
      const double k1 = jet.k_max, k2 = jet.k_min;
      // The direction of the larger |κ| (the most curved one), whatever the normal's orientation.
      const Vec3 dir = std::abs(k1) >= std::abs(k2) ? jet.d_max : jet.d_min;
      d1[iv] = dir;
      anisotropy[iv] = std::abs(k1 - k2) / (std::abs(k1) + std::abs(k2) + inv_scale);
    }
  });

  if(timings) timings->emplace_back("jet_fitting", clock.lap());
  std::vector<Complex> out(num_faces(tm), 0.0);
  for(auto f : faces(tm))
  {
    const Face_basis& B = basis[get(fim, f)];
    Complex sum = 0;
    for(auto v : CGAL::vertices_around_face(halfedge(f, tm), tm))
    {
      const std::size_t iv = get(vim, v);
      const Vec3 d = B.project(d1[iv]);
      if(anisotropy[iv] > 0 && d.norm() > 1e-6) sum += anisotropy[iv] * power_of(B, d, N);
    }
    out[get(fim, f)] = sum / 3.0;
  }
  if(timings) timings->emplace_back("averaging", clock.lap());
  return out;
}

} // namespace internal

/// \ingroup PkgQuadCoverFrameFields
/// The principal curvature field, symmetry order 4 (or 2): `K0` along the principal direction
/// of larger absolute curvature (around a cylinder, not along it), `K1 = n × K0`.
/// The principal directions are estimated per vertex by a degree 2 jet fit (Cazals and
/// Pouget's osculating jet, computed as `CGAL::Monge_via_jet_fitting` does, on fixed-size
/// matrices) on the vertex's rings, grown until they hold at least 16 points (at most 4
/// rings), and averaged per face through their `N`-th powers in the face plane, each vertex
/// weighted by its anisotropy (see `parameters::confidence_map()`). Faces without a reliable
/// direction (every corner umbilic or flat) are filled from their neighbours with the same
/// symmetry. On a surface that is umbilic almost everywhere (a sphere) the field is noise: use
/// `smoothest_frame_field()` there, with this field as soft alignment where it is reliable.
/// The cost is linear in the number of vertices; the fits run in parallel on the machine's
/// cores, and the result does not depend on their number.
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `VertexListGraph`
/// \tparam FaceFrameMap a `WritablePropertyMap` from faces to `Frame<Kernel::Vector_3>`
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
///     \cgalParamType{`int`: 4 or 2}
///     \cgalParamDefault{4, a cross field}
///     \cgalParamExtra{principal directions have no orientation: 1 is refused (`Invalid_input`)}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::confidence_map}
///     \cgalParamDescription{receives the confidence `c_f` ∈ [0, 1) of each face's direction: the
///                           length of the mean of its corners' `N`-th power principal directions,
///                           weighted by their anisotropy; 0 at umbilics and on flat parts}
///     \cgalParamType{a model of `WritablePropertyMap` with `face_descriptor` as key and `double` as
///                    value type}
///     \cgalParamDefault{unused}
///     \cgalParamExtra{a weight for `Quad_cover::parameters::face_weight_map` of the solve}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the symmetry order and the number of faces filled from their neighbours
/// \throws Invalid_input if the mesh is invalid, the symmetry order is not 2 or 4, or no face
///         of a connected component has a reliable direction (a plane)
template <class TriangleMesh, class FaceFrameMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Frame_field_report curvature_frame_field(const TriangleMesh& tm, FaceFrameMap frames,
                                         const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  internal::Mesh_setup<TriangleMesh, NamedParameters> S(tm, np);
  using Vector_3 = typename decltype(S)::Vector_3;
  const int N = choose_parameter(get_parameter(np, internal_np::symmetry_order), 4);
  if(N != 2 && N != 4)
    throw Invalid_input("principal curvature directions have no orientation: the curvature field needs "
                        "symmetry order 2 or 4, not " + std::to_string(N));
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  Frame_field_report report;
  const std::vector<internal::Complex> q = internal::curvature_powers(tm, S.vpm, vim, S.fim, S.basis, N, &report.timings);
  internal::Stage_clock clock;

  std::vector<internal::Vec3> dir(q.size(), internal::Vec3::Zero());
  for(std::size_t i = 0; i < q.size(); ++i)
    if(std::abs(q[i]) > 1e-9) dir[i] = internal::direction_of(S.basis[i], q[i], N);
  report.symmetry_order = N;
  const internal::Filled_directions filled = internal::fill_missing_directions(tm, S.fim, S.basis, dir, N);
  report.filled_faces = filled.faces;
  report.height_filled_regions = filled.regions;
  for(face_descriptor f : faces(tm))
  {
    const std::size_t i = get(S.fim, f);
    put(frames, f, Frame<Vector_3>{internal::to_vector<Vector_3>(dir[i]),
                                   internal::to_vector<Vector_3>(S.basis[i].rotate(dir[i])), N});
  }
  if constexpr(!CGAL::parameters::is_default_parameter<NamedParameters, internal_np::confidence_map_t>::value)
  {
    auto confidence = get_parameter(np, internal_np::confidence_map);
    for(face_descriptor f : faces(tm)) put(confidence, f, std::abs(q[get(S.fim, f)]));
  }
  report.timings.emplace_back("filling_and_output", clock.lap());
  return report;
}

} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_CURVATURE_FRAME_FIELD_H
