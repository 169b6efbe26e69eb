// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_FEATURES_H
#define CGAL_QUAD_COVER_FEATURES_H

/// \file features.h
/// Sharp features and borders: the edges that the field and the integer-grid map follow
/// (`smoothest_frame_field()` and `parameterize()` with `parameters::feature_edge_map()`).

#include <CGAL/Quad_cover/errors.h>
#include <CGAL/Quad_cover/parameters.h>
#include <CGAL/Quad_cover/internal/setup.h>

#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/boost/graph/iterator.h>

#include <cmath>
#include <numeric>
#include <sstream>
#include <vector>

namespace CGAL {
namespace Quad_cover {

/// \ingroup PkgQuadCoverFrameFields
/// What `detect_feature_edges()` found.
struct Feature_report
{
  std::size_t feature_edges = 0; ///< the edges marked in the end
  std::size_t given_edges = 0;   ///< the edges the caller had marked already
  std::size_t sharp_edges = 0;   ///< interior edges whose dihedral angle exceeds the threshold (marked or not before)
  std::size_t border_edges = 0;  ///< border edges (always features)
  std::size_t curves = 0;        ///< the feature curves: chains of feature edges between corners, or closed
  std::size_t corners = 0;       ///< the feature corners: vertices where 1 or 3 or more feature edges meet, or where a curve turns by more than the threshold
  std::size_t short_curve_edges = 0; ///< sharp edges not marked: their curve (of sharp edges only) is shorter than `parameters::feature_min_length()`
};

namespace internal {

/// The threshold of `parameters::feature_angle()`, checked.
template <class NP>
double feature_angle(const NP& np)
{
  const double a = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::feature_angle), 35.0);
  if(!(a > 0 && a <= 180))
  {
    std::ostringstream s;
    s << "the feature angle must lie in (0, 180] degrees, not " << a;
    throw Invalid_input(s.str());
  }
  return a;
}

/// The length of `parameters::feature_min_length()`, checked.
template <class NP>
double feature_min_length(const NP& np)
{
  const double a = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::feature_min_length), 0.05);
  if(!(a >= 0 && a <= 1))
  {
    std::ostringstream s;
    s << "the feature curves' minimum length must lie in [0, 1] (a fraction of the bounding box diagonal), not " << a;
    throw Invalid_input(s.str());
  }
  return a;
}

/// The diagonal of the bounding box of a mesh's points.
template <class TM, class VPM>
double bounding_box_diagonal(const TM& tm, const VPM& vpm)
{
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for(auto v : vertices(tm))
  {
    if(is_isolated(v, tm)) continue;
    const Vec3 p = to_vec3(get(vpm, v));
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return lo.x() > hi.x() ? 0 : (hi - lo).norm();
}

/// Per halfedge index, whether its edge is a feature of `parameters::feature_edge_map()` (empty
/// when the parameter is not given).
template <class TM, class HIM, class NP>
std::vector<char> feature_halfedges(const TM& tm, const HIM& him, const NP& np)
{
  std::vector<char> feature;
  if constexpr(!CGAL::parameters::is_default_parameter<NP, internal_np::feature_edge_map_t>::value)
  {
    const auto map = CGAL::parameters::get_parameter(np, internal_np::feature_edge_map);
    feature.assign(num_halfedges(tm), 0);
    for(auto e : edges(tm))
      if(get(map, e))
      {
        const auto h = halfedge(e, tm);
        feature[get(him, h)] = feature[get(him, opposite(h, tm))] = 1;
      }
  }
  return feature;
}

/// A writable edge property map into a flag per halfedge index (of the edge's halfedge).
template <class TM, class HIM>
struct Edge_flags
{
  using key_type = typename boost::graph_traits<TM>::edge_descriptor;
  using value_type = bool;
  using reference = bool;
  using category = boost::read_write_property_map_tag;
  const TM* tm;
  HIM him;
  std::vector<char>* flag;
  friend bool get(const Edge_flags& m, key_type e) { return (*m.flag)[get(m.him, halfedge(e, *m.tm))] != 0; }
  friend void put(const Edge_flags& m, key_type e, bool b) { (*m.flag)[get(m.him, halfedge(e, *m.tm))] = b; }
};

/// The feature curves (`feature[h]` per halfedge index): per halfedge index of a feature edge,
/// its curve's representative (an edge's smaller halfedge index), and the number of corners. A
/// vertex is a corner where 1 or at least 3 feature edges meet, or 2 that turn by more than
/// `angle` degrees.
template <class TM, class VPM, class HIM>
std::size_t feature_curves(const TM& tm, const VPM& vpm, const HIM& him, const std::vector<char>& feature, double angle,
                           std::vector<std::size_t>& curve)
{
  using halfedge_descriptor = typename boost::graph_traits<TM>::halfedge_descriptor;
  curve.resize(num_halfedges(tm));
  std::iota(curve.begin(), curve.end(), std::size_t(0));
  auto find = [&](std::size_t x) {
    while(curve[x] != x) x = curve[x] = curve[curve[x]];
    return x;
  };
  auto key = [&](halfedge_descriptor h) { return (std::min)(get(him, h), get(him, opposite(h, tm))); };
  const double cos_turn = std::cos(angle * CGAL_PI / 180);
  std::size_t corners = 0;
  for(auto v : vertices(tm))
  {
    if(halfedge(v, tm) == boost::graph_traits<TM>::null_halfedge()) continue;
    std::vector<halfedge_descriptor> in; // feature halfedges pointing to v
    for(auto h : CGAL::halfedges_around_target(v, tm))
      if(feature[get(him, h)]) in.push_back(h);
    if(in.empty()) continue;
    bool corner = in.size() != 2;
    if(!corner)
    {
      const auto p = get(vpm, v);
      const auto a = get(vpm, source(in[0], tm)) - p, b = p - get(vpm, source(in[1], tm));
      const double la = std::sqrt(CGAL::to_double(a * a)), lb = std::sqrt(CGAL::to_double(b * b));
      corner = CGAL::to_double(a * b) < cos_turn * la * lb; // the turn from one edge into the other
    }
    if(corner) ++corners;
    else curve[find(key(in[0]))] = find(key(in[1]));
  }
  for(auto h : halfedges(tm)) curve[get(him, h)] = find(key(h));
  return corners;
}

/// Unmarks the curves of sharp edges only (not given, not border: `kept[h]` false) shorter than
/// `min_length`; returns the edges unmarked.
template <class TM, class VPM, class HIM>
std::size_t drop_short_curves(const TM& tm, const VPM& vpm, const HIM& him, const std::vector<std::size_t>& curve,
                              const std::vector<char>& kept, double min_length, std::vector<char>& feature)
{
  std::vector<double> length(num_halfedges(tm), 0);
  std::vector<char> keep(num_halfedges(tm), 0);
  for(auto e : edges(tm))
  {
    const auto h = halfedge(e, tm);
    const std::size_t i = get(him, h);
    if(!feature[i]) continue;
    const auto d = get(vpm, target(h, tm)) - get(vpm, source(h, tm));
    length[curve[i]] += std::sqrt(CGAL::to_double(d * d));
    keep[curve[i]] = keep[curve[i]] || kept[i];
  }
  std::size_t dropped = 0;
  for(auto e : edges(tm))
  {
    const auto h = halfedge(e, tm);
    const std::size_t i = get(him, h), r = curve[i];
    if(!feature[i] || keep[r] || length[r] >= min_length) continue;
    feature[i] = feature[get(him, opposite(h, tm))] = 0;
    ++dropped;
  }
  return dropped;
}

} // namespace internal

/// \ingroup PkgQuadCoverFrameFields
/// Marks the sharp edges and the border edges of `tm` in `feature_edge_map`, on top of the edges
/// the caller has marked already (the map is read first: initialize it to `false` for
/// detection only), and counts the feature curves and corners. An interior edge is sharp when
/// the angle between the normals of its two faces exceeds the threshold
/// (`CGAL::Polygon_mesh_processing::detect_sharp_edges()`). The map is then what
/// `smoothest_frame_field()` aligns the field with and `parameterize()` puts on iso-lines,
/// through `Quad_cover::parameters::feature_edge_map()`.
///
/// \tparam TriangleMesh a model of `FaceListGraph`, `EdgeListGraph` and `VertexListGraph`
/// \tparam FeatureEdgeMap a model of `ReadWritePropertyMap` with `edge_descriptor` as key and
///         `bool` as value type
///
/// \param tm the mesh, a triangle mesh (see `Invalid_input` for what is rejected)
/// \param feature_edge_map the caller's feature edges in, all feature edges out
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
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{a property map associating to each vertex of `tm` a unique index
///                           between `0` and `num_vertices(tm) - 1`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `vertex_descriptor` as key and
///                    `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map}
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
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::feature_angle}
///     \cgalParamDescription{the dihedral angle, in degrees, above which an edge is sharp; a curve
///                           turning by more than it at a vertex has a corner there}
///     \cgalParamType{`double` in (0, 180]}
///     \cgalParamDefault{35}
///     \cgalParamExtra{180 marks the border only; a value outside (0, 180] is refused (`Invalid_input`)}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the counts of edges, curves and corners
/// \throws Invalid_input if the mesh is invalid or the angle is outside (0, 180]
template <class TriangleMesh, class FeatureEdgeMap, class NamedParameters = CGAL::parameters::Default_named_parameters>
Feature_report detect_feature_edges(const TriangleMesh& tm, FeatureEdgeMap feature_edge_map,
                                    const NamedParameters& np = CGAL::parameters::default_values())
{
  const internal::Mesh_setup<TriangleMesh, NamedParameters> S(tm, np, false);
  const double angle = internal::feature_angle(np);
  const auto vpm = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                                      get_const_property_map(CGAL::vertex_point, tm));
  Feature_report R;
  std::vector<char> feature(num_halfedges(tm), 0), sharp(num_halfedges(tm), 0), kept(num_halfedges(tm), 0);
  for(auto e : edges(tm))
    if(get(feature_edge_map, e))
    {
      ++R.given_edges;
      const auto h = halfedge(e, tm);
      feature[get(S.him, h)] = feature[get(S.him, opposite(h, tm))] = kept[get(S.him, h)] = 1;
    }
  // detect_sharp_edges() marks the border and the sharp edges, and never unmarks
  internal::Edge_flags<TriangleMesh, decltype(S.him)> sharp_map{&tm, S.him, &sharp};
  CGAL::Polygon_mesh_processing::detect_sharp_edges(tm, angle, sharp_map, CGAL::parameters::vertex_point_map(vpm));
  for(auto e : edges(tm))
  {
    const auto h = halfedge(e, tm);
    const std::size_t i = get(S.him, h);
    const bool border = is_border_edge(h, tm);
    R.border_edges += border ? 1 : 0;
    R.sharp_edges += sharp[i] && !border ? 1 : 0;
    kept[i] = kept[i] || border;
    if(sharp[i] || border) feature[i] = feature[get(S.him, opposite(h, tm))] = 1;
  }
  // the short curves of sharp edges: noise on scanned surfaces
  std::vector<std::size_t> curve;
  internal::feature_curves(tm, vpm, S.him, feature, angle, curve);
  const double min_length = internal::feature_min_length(np) * internal::bounding_box_diagonal(tm, vpm);
  R.short_curve_edges = internal::drop_short_curves(tm, vpm, S.him, curve, kept, min_length, feature);
  R.corners = internal::feature_curves(tm, vpm, S.him, feature, angle, curve);
  for(auto e : edges(tm))
  {
    const std::size_t i = get(S.him, halfedge(e, tm));
    if(!feature[i]) continue;
    put(feature_edge_map, e, true);
    ++R.feature_edges;
    R.curves += curve[i] == i ? 1 : 0;
  }
  return R;
}

} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_FEATURES_H
