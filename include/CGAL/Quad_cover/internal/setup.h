// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_INTERNAL_SETUP_H
#define CGAL_QUAD_COVER_INTERNAL_SETUP_H

// The one setup of every entry point: the named parameters' point and index maps, the mesh
// check (mesh_checks.h) and the face bases (geometry.h), plus the stage clock of the reports.

#include <CGAL/Quad_cover/internal/geometry.h>
#include <CGAL/Quad_cover/internal/mesh_checks.h>
#include <CGAL/Quad_cover/internal/normalized_points.h>

#include <CGAL/boost/graph/named_params_helper.h>

#include <chrono>
#include <vector>

namespace CGAL {
namespace Quad_cover {
namespace internal {

// Seconds since the last lap (or the construction), for the reports' `timings`.
class Stage_clock
{
public:
  double lap()
  {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    return s;
  }

private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

// The checked mesh with its maps: the normalized points (normalized_points.h), the index maps
// of `np` (CGAL's, initialized when internal) and, unless a stage needs none, the face bases.
// Constructing it throws Invalid_input for a mesh that is not a valid triangle mesh
// (check_triangle_mesh()).
template <class TM, class NP>
struct Mesh_setup
{
  using GT = typename GetGeomTraits<TM, NP>::type;
  using Vector_3 = typename GT::Vector_3;
  Normalized_point_map<typename GetVertexPointMap<TM, NP>::const_type> vpm;
  typename CGAL::GetInitializedVertexIndexMap<TM, NP>::const_type vim;
  typename CGAL::GetInitializedHalfedgeIndexMap<TM, NP>::const_type him;
  typename CGAL::GetInitializedFaceIndexMap<TM, NP>::const_type fim;
  std::vector<Face_basis> basis; // by face index (empty without `with_face_bases`)

  Mesh_setup(const TM& tm, const NP& np, bool with_face_bases = true)
    : vpm(normalized_point_map(tm, CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                                                      get_const_property_map(CGAL::vertex_point, tm)))),
      vim(CGAL::get_initialized_vertex_index_map(tm, np)),
      him(CGAL::get_initialized_halfedge_index_map(tm, np)),
      fim(CGAL::get_initialized_face_index_map(tm, np))
  {
    const GT gt = CGAL::parameters::choose_parameter<GT>(CGAL::parameters::get_parameter(np, CGAL::internal_np::geom_traits));
    check_triangle_mesh(tm, vpm, gt, np);
    if(with_face_bases) basis = face_bases(tm, vpm, fim);
  }

  const Face_basis& basis_of(typename boost::graph_traits<TM>::face_descriptor f) const { return basis[get(fim, f)]; }
};

} // namespace internal
} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_INTERNAL_SETUP_H
