// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_QUAD_COVER_GEODESIC_FRAME_FIELD_H
#define CGAL_QUAD_COVER_GEODESIC_FRAME_FIELD_H

/// \file geodesic_frame_field.h
/// The geodesic polar field around a vertex (DESIGN §5): the gradient of the geodesic distance
/// from it, computed by `CGAL::Heat_method_3`.

#include <CGAL/Quad_cover/errors.h>
#include <CGAL/Quad_cover/frame_field.h>
#include <CGAL/Quad_cover/gradient_frame_field.h>
#include <CGAL/Quad_cover/internal/mesh_checks.h>

#include <CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h>
#ifdef CGAL_QUAD_COVER_USE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Quad_cover {

/// \ingroup PkgQuadCoverRef
/// The geodesic polar field around the vertex `origin`, symmetry order 1 (`--field geodesic:VERTEX` of the
/// command-line tool): `K0` = the normalized gradient of the geodesic distance from `origin`,
/// estimated by `CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3` in its intrinsic
/// Delaunay mode (robust to badly shaped triangles), and `K1 = n × K0`. `origin` is a minimum
/// of the distance, so the field has index +1 there, and +1 again at the maxima of the distance
/// (on a sphere, the antipode): with `parameterize_with_quad_stars()` this gives a polar
/// parameterization around `origin`, `u` the distance and `v` the angle (decals, domes).
/// \tparam TriangleMesh a model of `FaceListGraph` and `VertexListGraph`; a connected mesh
///         (the distance is not defined on the other components)
/// \tparam FaceFrameMap a `WritablePropertyMap` from faces to `Frame<Kernel::Vector_3>`
/// \param tm the mesh
/// \param origin the source vertex, from which the distance is measured
/// \param frames receives the frame of each face
/// \param np `vertex_point_map`, `geom_traits`, `vertex_index_map`, `face_index_map`
/// \returns symmetry order 1 and the faces filled from their neighbours (see `frames_from_gradient()`)
/// \throws Invalid_input if the mesh is invalid or has several components
/// \throws Numerical_failure if the distance is not finite
template <class TriangleMesh, class FaceFrameMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Frame_field_report geodesic_polar_frame_field(const TriangleMesh& tm,
                                              typename boost::graph_traits<TriangleMesh>::vertex_descriptor origin,
                                              FaceFrameMap frames,
                                              const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using GT = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  const GT gt = choose_parameter<GT>(get_parameter(np, CGAL::internal_np::geom_traits));
  internal::check_triangle_mesh(tm, vpm, gt, np); // before the heat method sees the mesh
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  { // one connected component: every vertex reachable from the source
    std::vector<char> seen(num_vertices(tm), 0);
    std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> stack{origin};
    seen[get(vim, origin)] = 1;
    std::size_t reached = 1;
    while(!stack.empty())
    {
      const auto v = stack.back();
      stack.pop_back();
      for(auto h : CGAL::halfedges_around_target(v, tm))
        if(!seen[get(vim, source(h, tm))])
        {
          seen[get(vim, source(h, tm))] = 1;
          ++reached;
          stack.push_back(source(h, tm));
        }
    }
    if(reached != num_vertices(tm))
      throw Invalid_input("the geodesic polar field needs a connected mesh; this one has several components");
  }

  std::vector<double> distance(num_vertices(tm), 0.0);
  auto dm = boost::make_iterator_property_map(distance.begin(), vim);
#ifdef CGAL_QUAD_COVER_USE_CHOLMOD // the package's faster sparse solver, as for the QuadCover solve
  using LA = CGAL::Eigen_solver_traits<Eigen::CholmodSupernodalLLT<typename CGAL::Eigen_sparse_matrix<double>::EigenType>>;
#else
  using LA = CGAL::Default;
#endif
  CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3<TriangleMesh, CGAL::Heat_method_3::Intrinsic_Delaunay,
                                                         std::remove_const_t<decltype(vpm)>, LA> heat(tm, vpm);
  heat.add_source(origin);
  heat.estimate_geodesic_distances(dm);
  for(double d : distance)
    if(!std::isfinite(d)) throw Numerical_failure("the geodesic distance from the source is not finite");
  return frames_from_gradient(tm, dm, frames, np);
}

} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_GEODESIC_FRAME_FIELD_H
