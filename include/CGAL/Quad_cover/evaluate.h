// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_EVALUATE_H
#define CGAL_QUAD_COVER_EVALUATE_H

/// \file evaluate.h
/// Evaluation of the map at a point of a face: linear on triangles, bilinear on the degenerate
/// quads of a star (paper §5.2, DESIGN §4.4).

#include <CGAL/Quad_cover/errors.h>
#include <CGAL/Quad_cover/internal/face_triangle.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <array>
#include <cmath>

namespace CGAL {
namespace Quad_cover {

/// \ingroup PkgQuadCoverChecks
/// The texture coordinates of the point of face `f` with barycentric coordinates `b`.
///
/// - On a triangle, `b` refers to the vertices `source(halfedge(f))`, `target(halfedge(f))`,
///   `target(next(halfedge(f)))` (the convention of `CGAL::Polygon_mesh_processing::Face_location`),
///   and the map is linear.
/// - On a degenerate quad `Q_k = (q_k, a_k, a_{k+1}, q_{k+1})` of a star, `b` refers to the
///   triangle `(p, a_k, a_{k+1})` that the quad covers, and the map is the bilinear interpolant
///   of the four corner values at `(s, t) = (1 − b_p, b_{a_{k+1}} / (b_{a_k} + b_{a_{k+1}}))`:
///   `(1 − s)((1 − t) q_k + t q_{k+1}) + s((1 − t) a_k + t a_{k+1})`. The parameter lines
///   `t = const` all run into `p`; `p` itself (`s = 0`) is given `t = ½`. The quad is
///   recognised by its inner edge `(q_{k+1}, q_k)`, the one whose opposite is a border halfedge.
///
/// \tparam PolygonMesh a model of `FaceGraph`
/// \tparam UVMap a `ReadablePropertyMap` from halfedges to a 2D point (the corner of `face(h)` at `target(h)`)
/// \param pm the mesh of triangles and quad stars, as written by `parameterize_with_quad_stars()`
/// \param uv the corner texture coordinates of its faces
/// \param f the face
/// \param b the barycentric coordinates of the point in `f`, as above
/// \returns `(u, v)`
/// \throws Invalid_input if `b` is not finite, or `f` is neither a triangle nor a quad with
///         exactly one border-adjacent edge
template <class PolygonMesh, class UVMap>
std::array<double, 2> evaluate_uv(const PolygonMesh& pm, const UVMap& uv,
                                  typename boost::graph_traits<PolygonMesh>::face_descriptor f,
                                  const std::array<double, 3>& b)
{
  using halfedge_descriptor = typename boost::graph_traits<PolygonMesh>::halfedge_descriptor;
  if(!std::isfinite(b[0]) || !std::isfinite(b[1]) || !std::isfinite(b[2]))
    throw Invalid_input("evaluate_uv(): the barycentric coordinates must be finite");
  auto at = [&](halfedge_descriptor h, int c) { return CGAL::to_double(c == 0 ? get(uv, h).x() : get(uv, h).y()); };
  const auto tri = internal::recognize_face_triangle(pm, f);
  if(!tri) throw Invalid_input("evaluate_uv(): the face is neither a triangle nor a degenerate quad of a star");
  const halfedge_descriptor h0 = tri->corner[0], h1 = tri->corner[1], h2 = tri->corner[2];
  std::array<double, 2> r{{0, 0}};
  if(!tri->is_quad())
  {
    for(int c = 0; c < 2; ++c) r[c] = b[0] * at(h0, c) + b[1] * at(h1, c) + b[2] * at(h2, c);
    return r;
  }
  // h0 = q_{k+1} -> q_k is the quad's inner edge: the corners q_k, a_k, a_{k+1}, q_{k+1} follow.
  const halfedge_descriptor hq0 = h0, ha0 = h1, ha1 = h2, hq1 = next(ha1, pm);
  const double ba = b[1] + b[2];
  const double s = 1 - b[0], t = ba != 0 ? b[2] / ba : 0.5;
  for(int c = 0; c < 2; ++c)
    r[c] = (1 - s) * ((1 - t) * at(hq0, c) + t * at(hq1, c)) + s * ((1 - t) * at(ha0, c) + t * at(ha1, c));
  return r;
}

} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_EVALUATE_H
