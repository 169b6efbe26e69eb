// SPDX-License-Identifier: GPL-3.0-or-later
// A consumer of the installed package: the extended QuadCover on the built-in sphere, whose
// height field has an index +1 vertex at each pole. Prints the sparse solver it was compiled
// with, for check_consumer.cmake.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Quad_cover/gradient_frame_field.h>
#include <CGAL/Quad_cover/positive_index_stars.h>
#include <CGAL/Quad_cover/reference_surfaces.h>

#include <cstdlib>
#include <iostream>

namespace QC = CGAL::Quad_cover;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

int main()
{
#ifdef CGAL_QUAD_COVER_USE_CHOLMOD
  std::cout << "solver: CHOLMOD\n";
#else
  std::cout << "solver: Eigen\n";
#endif
  Mesh mesh;
  QC::make_icosphere(mesh, 2); // 320 faces
  auto frames = mesh.add_property_map<Mesh::Face_index, QC::Frame<K::Vector_3>>("f:frame").first;
  const QC::Frame_field_report field = QC::height_frame_field(mesh, QC::Axis::z, frames);
  auto uv = mesh.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv").first;
  const auto r = QC::parameterize_with_quad_stars(mesh, frames, uv, QC::parameters::symmetry_order(field.symmetry_order));
  const bool ok = r.stars.size() == 2 && r.check.ok() && r.parameterization.flipped_faces == 0;
  std::cout << r.stars.size() << " quad stars, " << r.parameterization.flipped_faces << " flipped faces: "
            << (ok ? "OK" : "FAILED") << "\n";
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
