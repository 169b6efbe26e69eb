// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_GEODESIC_FRAME_FIELD_H
#define CGAL_QUAD_COVER_GEODESIC_FRAME_FIELD_H

/// \file geodesic_frame_field.h
/// The geodesic polar field around a vertex (DESIGN §5): the gradient of the geodesic distance
/// from it, by the heat method.

#include <CGAL/Quad_cover/errors.h>
#include <CGAL/Quad_cover/frame_field.h>
#include <CGAL/Quad_cover/gradient_frame_field.h>
#include <CGAL/Quad_cover/internal/cotangent_laplacian.h>
#include <CGAL/Quad_cover/internal/sparse_solver.h>

#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <vector>

namespace CGAL {
namespace Quad_cover {
namespace internal {

/// The heat method (Crane, Weischedel, Wardetzky 2013) with the cotangent Laplacian `L`
/// (positive semi-definite) and the lumped mass `M`, for a connected mesh:
/// 1. heat flow for the time `t = h²`, `h` the mean edge length but at least 1/100 of the
///    bounding-box diagonal (so that the heat does not underflow far from the source on fine
///    meshes): `(M + t L) u = δ_s`;
/// 2. the unit field `X = −∇u / |∇u|` per face (0 where the heat underflowed);
/// 3. the distance `φ` with `∇φ` closest to `X` in L²: `L φ = b`, `b_i = Σ_f A_f X_f · ∇ψ_i`,
///    with `φ(s) = 0`.
/// Returns `φ` per vertex index; two numerical factorizations of the vertex Laplacian's size,
/// one symbolic analysis.
template <class TM, class VPM, class VIM, class FIM>
std::vector<double> heat_method_distance(const TM& tm, const VPM& vpm, const VIM& vim, const FIM& fim,
                                         const std::vector<Face_basis>& basis, std::size_t s, bool cholmod,
                                         std::vector<std::pair<std::string, double>>& timings)
{
  Stage_clock clock;
  const int nv = int(num_vertices(tm));
  const Cotangent_laplacian C = cotangent_laplacian(tm, vim, fim, basis);
  // The heat of one backward step decays like e^{−d/√t} with the distance d: with √t at least
  // 1/100 of the bounding-box diagonal it stays above double's underflow up to d ≈ 7 diagonals.
  Vec3 lo = basis[0].p[0], hi = lo;
  for(const auto& B : basis)
    for(const auto& p : B.p) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
  const double h = (std::max)(C.mean_edge, (hi - lo).norm() / 100);
  const double t = h * h;

  // A = M + t L; P = L with the source's row and column replaced by those of the identity (the
  // same pattern, so both share the symbolic factorization); isolated vertices: φ = 0
  Sparse_matrix A = C.L, P = C.L; // copies: the positions of C.diagonal hold in both
  A.coeffs() *= t;
  for(int i = 0; i < nv; ++i)
  {
    const std::size_t d = std::size_t(C.diagonal[std::size_t(i)]);
    A.valuePtr()[d] += C.mass[i];
    if(C.mass[i] == 0) A.valuePtr()[d] = P.valuePtr()[d] = 1.0;
  }
  const int src = int(s);
  for(int k = P.outerIndexPtr()[src]; k < P.outerIndexPtr()[src + 1]; ++k)
  {
    const int j = P.innerIndexPtr()[k];
    P.valuePtr()[k] = j == src ? 1.0 : 0.0;
    if(j != src) P.valuePtr()[C.position(src, j)] = 0.0;
  }

  Spd_solver solver(cholmod);
  if(!solver.factorize(A, 0, false, {}))
    throw Numerical_failure("the sparse factorization of the heat-flow system failed");
  Eigen::VectorXd delta = Eigen::VectorXd::Zero(nv);
  delta[src] = 1;
  const Eigen::VectorXd u = solver.solve(delta);
  timings.emplace_back("heat", clock.lap());

  Eigen::VectorXd b = Eigen::VectorXd::Zero(nv);
  for(auto f : faces(tm))
  {
    const std::size_t fi = get(fim, f);
    const auto hf = halfedge(f, tm);
    const int corner[3] = {int(get(vim, source(hf, tm))), int(get(vim, target(hf, tm))), int(get(vim, target(next(hf, tm), tm)))};
    const Face_basis& B = basis[fi];
    const Vec3 g = gradient(B, {u[corner[0]], u[corner[1]], u[corner[2]]});
    if(!is_finite(g) || g.norm() == 0) continue;
    const Vec3 X = -g.normalized();
    for(int k = 0; k < 3; ++k) // A_f ∇ψ_k = ½ n × (p_{k+2} − p_{k+1})
      b[corner[k]] += 0.5 * X.dot(B.n.cross(B.p[(k + 2) % 3] - B.p[(k + 1) % 3]));
  }
  b[src] = 0;
  if(!solver.factorize(P, 0, true, {}))
    throw Numerical_failure("the sparse factorization of the distance (Poisson) system failed");
  const Eigen::VectorXd phi = solver.solve(b);
  timings.emplace_back("poisson", clock.lap());
  std::vector<double> out(static_cast<std::size_t>(nv));
  for(int i = 0; i < nv; ++i)
  {
    if(!std::isfinite(phi[i])) throw Numerical_failure("the geodesic distance from the source is not finite");
    out[std::size_t(i)] = phi[i];
  }
  return out;
}

} // namespace internal

/// \ingroup PkgQuadCoverFrameFields
/// The geodesic polar field around the vertex `origin`, symmetry order 1: `K0` = the normalized
/// gradient of the geodesic distance from `origin`, `K1 = n × K0`. The distance is estimated by
/// the heat method (Crane, Weischedel, Wardetzky 2013; one heat step of time `h²`, `h` the mean
/// edge length or 1/100 of the bounding-box diagonal if larger, so that the heat does not
/// underflow far from the source on fine meshes, and one Poisson solve, both with the cotangent
/// Laplacian and the package's sparse solver).
/// `origin` is the minimum of the distance, so the field has index +1 there, and +1 again at
/// the maxima of the distance (on a sphere, the antipode): with
/// `parameterize_with_quad_stars()` this gives a polar parameterization around `origin`, `u`
/// the distance and `v` the angle (decals, domes). With `parameters::smoothing_time()` `T > 0`
/// the distance is diffused first as the height of `height_frame_field()` is,
/// `(M + T h² L) φ′ = M φ`, so that the small bumps of a scanned surface add no extrema of their
/// own (one more factorization).
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `VertexListGraph`
/// \tparam FaceFrameMap a `WritablePropertyMap` from faces to `Frame<Kernel::Vector_3>`
/// \param tm the mesh, connected (the distance is not defined on the other components)
/// \param origin the source vertex, from which the distance is measured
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
///   \cgalParamNBegin{Quad_cover::parameters::linear_solver}
///     \cgalParamDescription{the sparse solver of the heat method (and of the smoothing)}
///     \cgalParamType{`Linear_solver`}
///     \cgalParamDefault{`Linear_solver::automatic`: CHOLMOD when the package was built with it,
///                       else Eigen}
///     \cgalParamExtra{`Linear_solver::cholmod` without SuiteSparse is refused (`Invalid_input`)}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::smoothing_time}
///     \cgalParamDescription{the diffusion time `T` of the distance, in squared mean edge lengths:
///                           the field is the gradient of `φ′`, `(M + T h² L) φ′ = M φ`, so that the
///                           small bumps of a scanned surface add no extrema of their own}
///     \cgalParamType{`double`, finite and `≥ 0`}
///     \cgalParamDefault{0, the distance itself}
///     \cgalParamExtra{`T > 0` costs one more sparse factorization; the report's timings then have a
///                     `smoothing` stage}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns symmetry order 1 and the faces filled from their neighbours (see `frames_from_gradient()`)
/// \throws Invalid_input if the mesh is invalid or has several connected components,
///         `Linear_solver::cholmod` is asked for without SuiteSparse, or the smoothing time is
///         negative or not finite
/// \throws Numerical_failure if a factorization fails or the distance is not finite
template <class TriangleMesh, class FaceFrameMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Frame_field_report geodesic_polar_frame_field(const TriangleMesh& tm,
                                              typename boost::graph_traits<TriangleMesh>::vertex_descriptor origin,
                                              FaceFrameMap frames,
                                              const NamedParameters& np = CGAL::parameters::default_values())
{
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  internal::Mesh_setup<TriangleMesh, NamedParameters> S(tm, np); // checks the mesh
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  { // one connected component: every vertex reachable from the source
    if(internal::is_isolated(origin, tm))
      throw Invalid_input(internal::name("vertex", origin, vim) + " is isolated (it belongs to no face): it cannot be the source");
    std::vector<char> seen(num_vertices(tm), 0);
    std::vector<vertex_descriptor> stack{origin};
    seen[get(vim, origin)] = 1;
    std::size_t reached = 1, isolated = 0;
    for(auto v : vertices(tm)) isolated += internal::is_isolated(v, tm) ? 1 : 0;
    while(!stack.empty())
    {
      const vertex_descriptor v = stack.back();
      stack.pop_back();
      for(auto h : CGAL::halfedges_around_target(v, tm))
        if(!seen[get(vim, source(h, tm))])
        {
          seen[get(vim, source(h, tm))] = 1;
          ++reached;
          stack.push_back(source(h, tm));
        }
    }
    if(reached + isolated != num_vertices(tm))
      throw Invalid_input("the geodesic polar field needs a connected mesh; this one has several components");
  }
  std::vector<std::pair<std::string, double>> timings;
  const std::vector<double> distance =
    internal::heat_method_distance(tm, S.vpm, vim, S.fim, S.basis, std::size_t(get(vim, origin)),
                                   internal::use_cholmod(np), timings);
  internal::Stage_clock clock;
  const double T = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::smoothing_time), 0.0);
  if(!(T >= 0) || !std::isfinite(T))
    throw Invalid_input("the smoothing time must be a finite number >= 0 (in squared mean edge lengths)");
  const std::vector<double> smoothed =
    T > 0 ? internal::diffused(tm, vim, S.fim, S.basis, distance, T, internal::use_cholmod(np)) : std::vector<double>();
  if(T > 0) timings.emplace_back("smoothing", clock.lap());
  auto dm = boost::make_iterator_property_map(T > 0 ? smoothed.begin() : distance.begin(), vim);
  Frame_field_report report = internal::gradient_frames(tm, S, dm, frames, np);
  timings.emplace_back("gradient", clock.lap());
  report.timings = timings;
  return report;
}

} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_GEODESIC_FRAME_FIELD_H
