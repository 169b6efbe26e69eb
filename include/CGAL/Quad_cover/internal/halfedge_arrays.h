// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_INTERNAL_HALFEDGE_ARRAYS_H
#define CGAL_QUAD_COVER_INTERNAL_HALFEDGE_ARRAYS_H

// A dense copy of a triangle mesh's connectivity (halfedge indices 0..nh-1), built once per
// solve so that the linear-algebra stages work on plain arrays whatever the mesh type.

#include <CGAL/Quad_cover/internal/geometry.h>

#include <CGAL/boost/graph/named_params_helper.h>

#include <vector>

namespace CGAL {
namespace Quad_cover {
namespace internal {

struct Halfedge_arrays;
template <class TM, class VPM, class NP>
void fill_halfedge_arrays(Halfedge_arrays& A, const TM& tm, const VPM& vpm, const NP& np);

struct Halfedge_arrays
{
  int nv = 0, nf = 0, nh = 0;
  std::vector<int> next, opposite, target, face; // per halfedge; face = -1 on border halfedges
  std::vector<int> face_halfedge;                // halfedge(f): the face's reference halfedge
  std::vector<int> vertex_halfedge;              // a halfedge pointing to v (a border one if any)
  std::vector<Vec3> point;

  int source(int h) const { return target[opposite[h]]; }
  int prev(int h) const { return next[next[h]]; } // triangles only
  bool is_border(int h) const { return face[h] < 0; }
  /// the next halfedge pointing to target(h), counter-clockwise about it (h not border).
  int ccw_in(int h) const { return prev(opposite[h]); }

  template <class TM, class VPM, class NP>
  Halfedge_arrays(const TM& tm, const VPM& vpm, const NP& np) { fill_halfedge_arrays(*this, tm, vpm, np); }

  /// The face basis of face f (same convention as face_basis(): e along halfedge(f)).
  Face_basis basis(int f) const
  {
    const int h = face_halfedge[f];
    return triangle_basis(point[source(h)], point[target[h]], point[target[next[h]]]);
  }
};

template <class TM, class VPM, class NP>
void fill_halfedge_arrays(Halfedge_arrays& A, const TM& tm, const VPM& vpm, const NP& np)
{
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  const auto him = CGAL::get_initialized_halfedge_index_map(tm, np);
  A.nv = int(num_vertices(tm));
  A.nf = int(num_faces(tm));
  A.nh = int(num_halfedges(tm));
  A.next.resize(A.nh);
  A.opposite.resize(A.nh);
  A.target.resize(A.nh);
  A.face.resize(A.nh);
  A.face_halfedge.resize(A.nf);
  A.vertex_halfedge.assign(A.nv, -1);
  A.point.resize(A.nv);
  for(auto h : halfedges(tm))
  {
    const int i = int(get(him, h));
    A.next[i] = int(get(him, next(h, tm)));
    A.opposite[i] = int(get(him, opposite(h, tm)));
    A.target[i] = int(get(vim, target(h, tm)));
    A.face[i] = is_border(h, tm) ? -1 : int(get(fim, face(h, tm)));
    if(A.vertex_halfedge[A.target[i]] < 0 || A.face[i] < 0) A.vertex_halfedge[A.target[i]] = i;
  }
  for(auto f : faces(tm)) A.face_halfedge[get(fim, f)] = int(get(him, halfedge(f, tm)));
  for(auto v : vertices(tm)) A.point[get(vim, v)] = to_vec3(get(vpm, v));
}

} // namespace internal
} // namespace Quad_cover
} // namespace CGAL

#endif
