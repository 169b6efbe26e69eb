// SPDX-License-Identifier: GPL-3.0-or-later
// Frame fields made from the surface alone (DESIGN §5): principal curvature directions, the
// smoothest cross field with and without alignment, and the geodesic polar field, whose two
// +1 singularities the extension turns into a polar map around the source.
// The manual's code blocks (\snippet) are taken from this file; ctest runs it.
//
// Usage: frame_fields [mesh.off]   (default: an ellipsoid made from the icosphere)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Quad_cover.h>

#include <iostream>
#include <string>

namespace QC = CGAL::Quad_cover;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using Frame = QC::Frame<K::Vector_3>;

std::size_t count_singularities(Mesh& mesh, Mesh::Property_map<Mesh::Face_index, Frame> frames)
{
  auto jumps = mesh.add_property_map<Mesh::Halfedge_index, int>("h:period_jump", 0).first;
  QC::compute_period_jumps(mesh, frames, jumps); // with the symmetry order the frames carry
  return QC::compute_singularities(mesh, jumps).size();
}

int main(int argc, char* argv[])
{
  Mesh mesh;
  if(argc > 1) QC::read_triangle_mesh(argv[1], mesh);
  else
  {
    QC::make_icosphere(mesh, 4);
    for(auto v : mesh.vertices()) // the ellipsoid with axes 1, 1.5, 2.2
    {
      const K::Point_3 p = mesh.point(v);
      mesh.point(v) = K::Point_3(p.x(), 1.5 * p.y(), 2.2 * p.z());
    }
  }
  auto frames = mesh.add_property_map<Mesh::Face_index, Frame>("f:frame").first;

  //! [curvature_field]
  auto confidence = mesh.add_property_map<Mesh::Face_index, double>("f:confidence", 0).first;
  QC::curvature_frame_field(mesh, frames, QC::parameters::confidence_map(confidence)); // N = 4
  const double rough = QC::smoothness_energy(mesh, frames);
  //! [curvature_field]
  std::cout << "curvature field: " << count_singularities(mesh, frames) << " singularities, E_smooth " << rough
            << "\n";

  //! [smooth_field]
  QC::smoothest_frame_field(mesh, frames); // the smallest eigenvector: the globally smoothest cross field
  const double smooth = QC::smoothness_energy(mesh, frames);
  std::cout << "smoothest field: " << count_singularities(mesh, frames) << " singularities, E_smooth " << smooth
            << "\n";
  // Pulled towards the curvature directions where they are reliable, and along the boundary.
  QC::smoothest_frame_field(mesh, frames, QC::parameters::combine(QC::parameters::alignment_weight(100.0),
                                                                 QC::parameters::boundary_alignment(true)));
  //! [smooth_field]
  std::cout << "aligned smooth field: " << count_singularities(mesh, frames) << " singularities, E_smooth "
            << QC::smoothness_energy(mesh, frames) << "\n";

  //! [geodesic_field]
  const Mesh::Vertex_index source = *mesh.vertices().begin();
  QC::geodesic_polar_frame_field(mesh, source, frames); // N = 1: +1 at the source and at the farthest point
  auto uv = mesh.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv").first;
  const auto polar = QC::parameterize_with_quad_stars(mesh, frames, uv); // the frames say N = 1
  //! [geodesic_field]
  std::cout << "geodesic polar map: " << polar.stars.size() << " quad stars, checks "
            << (polar.check.ok() ? "passed" : "FAILED") << ", " << polar.parameterization.flipped_faces
            << " flipped triangles\n";
  return smooth <= rough && polar.check.ok() ? 0 : 1;
}
