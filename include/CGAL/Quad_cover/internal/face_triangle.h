// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_INTERNAL_FACE_TRIANGLE_H
#define CGAL_QUAD_COVER_INTERNAL_FACE_TRIANGLE_H

// The recognition of the faces of a mesh with quad stars (DESIGN §4.4), shared by
// evaluate_uv() and the writers of IO/: a face is a triangle, or a degenerate quad
// Q_k = (q_k, a_k, a_{k+1}, q_{k+1}) of a star, recognised by its inner edge (q_{k+1}, q_k), the
// one whose opposite is a border halfedge.

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <array>
#include <optional>

namespace CGAL {
namespace Quad_cover {
namespace internal {

// One face seen as the triangle whose barycentric coordinates evaluate_uv() takes:
// corner[i] is the halfedge whose target is the i-th vertex of that triangle, with corner[0] =
// p for a quad (the corners q_k, a_k, a_{k+1}); quad_inner is the quad's inner halfedge
// (q_{k+1} -> q_k), null on a triangle.
template <class PolygonMesh>
struct Face_triangle
{
  using halfedge_descriptor = typename boost::graph_traits<PolygonMesh>::halfedge_descriptor;
  std::array<halfedge_descriptor, 3> corner;
  halfedge_descriptor quad_inner = boost::graph_traits<PolygonMesh>::null_halfedge();
  bool is_quad() const { return quad_inner != boost::graph_traits<PolygonMesh>::null_halfedge(); }
};

// The triangle behind face f: on a triangle, its corners source(halfedge(f)), target(halfedge(f)),
// target(next(halfedge(f))); on a quad with exactly one border-adjacent edge, the corners q_k,
// a_k, a_{k+1} from its inner edge. Nothing for any other face.
template <class PolygonMesh>
std::optional<Face_triangle<PolygonMesh>> recognize_face_triangle(const PolygonMesh& pm,
                                                                  typename boost::graph_traits<PolygonMesh>::face_descriptor f)
{
  using halfedge_descriptor = typename boost::graph_traits<PolygonMesh>::halfedge_descriptor;
  Face_triangle<PolygonMesh> t;
  const halfedge_descriptor h0 = halfedge(f, pm);
  std::size_t degree = 0, inner_edges = 0;
  halfedge_descriptor inner = boost::graph_traits<PolygonMesh>::null_halfedge();
  for(halfedge_descriptor h : CGAL::halfedges_around_face(h0, pm))
  {
    ++degree;
    if(is_border(opposite(h, pm), pm)) { inner = h; ++inner_edges; }
  }
  if(degree == 3)
  {
    t.corner = {{prev(h0, pm), h0, next(h0, pm)}};
    return t;
  }
  if(degree != 4 || inner_edges != 1) return std::nullopt;
  t.quad_inner = inner;
  t.corner = {{inner, next(inner, pm), next(next(inner, pm), pm)}}; // q_k, a_k, a_{k+1}
  return t;
}

} // namespace internal
} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_INTERNAL_FACE_TRIANGLE_H
