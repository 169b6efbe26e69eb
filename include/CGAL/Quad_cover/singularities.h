// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_SINGULARITIES_H
#define CGAL_QUAD_COVER_SINGULARITIES_H

/// \file singularities.h
/// Exact singularity indices, types and classes of the vertices (DESIGN §1, paper §5.1).

#include <CGAL/Quad_cover/period_jumps.h>
#include <CGAL/Quad_cover/internal/geometry.h>
#include <CGAL/Quad_cover/internal/parallel_for.h>

#include <cmath>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Quad_cover {

/// \ingroup PkgQuadCoverAnalysis
/// The class of a vertex by its index (DESIGN §1).
enum class Singularity_class
{
  regular,          ///< index 0
  fractional,       ///< index not an integer: a branch point (cone) of the covering
  negative_integer, ///< index −1, −2, …: a saddle, representable by piecewise-linear maps
  positive_integer  ///< index +1, +2, …: a vortex, resolved by degenerate quads (paper §5.2)
};

/// \ingroup PkgQuadCoverAnalysis
/// The class of a vertex of index `quarter_index / 4`.
inline Singularity_class singularity_class(int quarter_index)
{
  if(quarter_index == 0) return Singularity_class::regular;
  if(quarter_index % 4 != 0) return Singularity_class::fractional;
  return quarter_index < 0 ? Singularity_class::negative_integer : Singularity_class::positive_integer;
}

/// \ingroup PkgQuadCoverAnalysis
/// A singular interior vertex of the frame field.
template <class VertexDescriptor>
struct Singularity
{
  VertexDescriptor vertex; ///< the vertex
  int quarter_index = 0;   ///< `4·ind(v)`, an exact integer: the index is `quarter_index / 4`
  int type = 0;            ///< `(Σ_k r_k) mod 4`: non-zero exactly when the index is fractional

  /// the index as a number (0.25, −1, ...).
  double index() const { return quarter_index / 4.0; }
  /// the class of the vertex.
  Singularity_class kind() const { return singularity_class(quarter_index); }
};

/// \ingroup PkgQuadCoverAnalysis
/// Poincaré–Hopf on one connected component of a solve's input: its singularities' indices sum
/// to its Euler characteristic, `Σ ind = χ` exactly when it is closed, and
/// `Σ ind + boundary_turning = χ` (to 1e-6) when it has a border (DESIGN §1).
struct Component_index_sum
{
  std::size_t faces = 0;           ///< faces of the component
  long euler_characteristic = 0;   ///< `χ = V − E + F`
  std::size_t boundary_loops = 0;  ///< border cycles
  long quarter_index_sum = 0;      ///< `4 Σ ind(v)` over its singularities
  /// `Σ τ_v` over its border vertices: how much the field turns along the border, relative to
  /// the border, in whole turns (0 when it is closed)
  double boundary_turning = 0;
  /// whether the identity holds
  bool holds() const
  {
    return boundary_loops == 0 ? quarter_index_sum == 4 * euler_characteristic
                               : std::abs(quarter_index_sum / 4.0 + boundary_turning - double(euler_characteristic)) < 1e-6;
  }
};

namespace internal {

// 4·ind(v) and Σ r_ij mod 4 of one interior vertex (DESIGN §1): the angle defect with the
// transport angles gives the integer W, ind(v) = W + Σ p_ij / 4 exactly. Numerical_failure
// when the connection's winding is not close to an integer.
template <class TriangleMesh, class Setup, class PeriodJumpMap>
std::pair<int, int> vertex_index(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v,
                                 const TriangleMesh& tm, const Setup& S, const PeriodJumpMap& period_jumps)
{
  auto basis_of = [&](auto f) -> const Face_basis& { return S.basis_of(f); };
  double angle_sum = 0, kappa_sum = 0;
  int p_sum = 0, r_sum = 0;
  // h points to v; crossing edge(h) from face(h) to face(opposite(h)) turns counter-clockwise
  // about v.
  for(auto h : CGAL::halfedges_around_target(v, tm))
  {
    angle_sum += corner_angle(h, tm, S.vpm);
    kappa_sum += transport_angle(h, tm, S.vpm, S.him, basis_of);
    p_sum += get(period_jumps, h);
    r_sum += matching(get(period_jumps, h));
  }
  const double w = (2 * CGAL_PI - angle_sum - kappa_sum) / (2 * CGAL_PI);
  const long W = std::lround(w);
  if(!(std::abs(w - double(W)) < 0.25))
    throw Numerical_failure(name("vertex", v, S.vim) +
                            ": angle defect and transport angles disagree (the connection is not well defined there)");
  return {int(4 * W + p_sum), matching(r_sum)};
}

} // namespace internal

/// \ingroup PkgQuadCoverAnalysis
/// Computes the index of every interior vertex `v` from the period jumps, exactly:
/// `4·ind(v) = 4·W_v + Σ_k p_k`, with `W_v = round((K_v − Σ_k κ_k) / 2π)`, `K_v` the angle defect
/// and the sums over the edges around `v`, crossed counter-clockwise (DESIGN §1). Boundary
/// vertices carry no index (natural boundary). On a closed mesh the indices sum to `χ` exactly
/// (Poincaré–Hopf).
///
/// \tparam TriangleMesh a model of `FaceListGraph`, `EdgeListGraph` and `VertexListGraph`
/// \tparam PeriodJumpMap a `ReadablePropertyMap` from halfedges to `int`, as written by
///         `compute_period_jumps()` (combing by `compute_cut_graph()` does not change indices)
/// \param tm the mesh, a triangle mesh (see `Invalid_input` for what is rejected)
/// \param period_jumps the period jump of each halfedge, in quarter turns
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
///   \cgalParamNBegin{Quad_cover::parameters::singularity_index_map}
///     \cgalParamDescription{receives `4·ind(v)` of every vertex (0 on boundary and isolated
///                           vertices)}
///     \cgalParamType{a model of `WritablePropertyMap` with `vertex_descriptor` as key and `int` as
///                    value type}
///     \cgalParamDefault{unused}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the singular vertices (index ≠ 0) in vertex order
/// \throws Invalid_input if the mesh is invalid or the jumps are not antisymmetric
/// \throws Numerical_failure if `(K_v − Σ κ) / 2π` is not close to an integer at some vertex
template <class TriangleMesh, class PeriodJumpMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
std::vector<Singularity<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>>
compute_singularities(const TriangleMesh& tm, const PeriodJumpMap& period_jumps,
                      const NamedParameters& np = CGAL::parameters::default_values())
{
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  const internal::Mesh_setup<TriangleMesh, NamedParameters> S(tm, np);
  for(auto e : edges(tm))
  {
    const auto h = halfedge(e, tm);
    if(get(period_jumps, h) != -get(period_jumps, opposite(h, tm)))
      throw Invalid_input(internal::edge_name(h, tm, S.vim) + ": its period jumps are not opposite (p_ji ≠ −p_ij)");
  }
  // the vertex indices in parallel (each vertex writes only its own entries)
  const std::vector<vertex_descriptor> all(vertices(tm).begin(), vertices(tm).end());
  std::vector<int> quarter(all.size(), 0), turn(all.size(), 0); // 4·ind(v), Σ r_ij mod 4
  internal::parallel_for(all.size(), 4096, [&](std::size_t first, std::size_t last, std::size_t) {
    for(std::size_t i = first; i < last; ++i)
      if(!internal::is_isolated(all[i], tm) && !is_border(all[i], tm))
        std::tie(quarter[i], turn[i]) = internal::vertex_index(all[i], tm, S, period_jumps);
  });
  std::vector<Singularity<vertex_descriptor>> result;
  for(std::size_t i = 0; i < all.size(); ++i)
    if(quarter[i] != 0) result.push_back({all[i], quarter[i], turn[i]});
  if constexpr(!CGAL::parameters::is_default_parameter<NamedParameters, internal_np::singularity_index_map_t>::value)
  {
    auto out = CGAL::parameters::get_parameter(np, internal_np::singularity_index_map);
    for(std::size_t i = 0; i < all.size(); ++i) put(out, all[i], quarter[i]);
  }
  return result;
}

} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_SINGULARITIES_H
