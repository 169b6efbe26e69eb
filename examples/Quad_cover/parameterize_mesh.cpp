// SPDX-License-Identifier: GPL-3.0-or-later
// The QuadCover solve on a Surface_mesh: a seamless parameterization of the icosphere guided by
// the cube-projection cross field, with its cones on integer points, solved for two densities
// with one factorization, and written as a textured OBJ. The manual's code blocks (\snippet) are
// taken from this file; ctest runs it.
//
// Usage: parameterize_mesh [output.obj]   (default: sphere_cube.obj)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Quad_cover.h>

#include <cstdlib>
#include <iostream>
#include <string>

//! [types]
namespace QC = CGAL::Quad_cover;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using Frame = QC::Frame<K::Vector_3>;
//! [types]

int main(int argc, char* argv[])
{
  const std::string output = argc > 1 ? argv[1] : "sphere_cube.obj";

  //! [field]
  Mesh mesh;
  QC::make_icosphere(mesh, 4); // 5120 faces
  auto frames = mesh.add_property_map<Mesh::Face_index, Frame>("f:frame").first;
  QC::cube_projection_frame_field(mesh, frames); // a cross field with 8 cones of index +1/4
  //! [field]

  //! [parameterizer]
  // The analysis, the layout of the unknowns, the matrix and its factorization, once.
  QC::Seamless_parameterizer<Mesh> parameterizer(mesh, frames, QC::parameters::integer_singularities(true));
  // The texture coordinates: one point per corner, the value of the corner of face(h) at target(h).
  auto uv = mesh.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv").first;
  // Default density (50 / bounding-box diagonal) and rounding (Rounding::direct).
  const std::size_t factorized = parameterizer.factorizations(); // by the constructor
  const QC::Seamless_parameterizer<Mesh>::Report report = parameterizer.solve(uv);
  //! [parameterizer]

  //! [report]
  std::cout << parameterizer.singularities().size() << " singularities, density " << report.density
            << ", " << parameterizer.number_of_unknowns() << " unknowns"
            << (parameterizer.decoupled() ? " (u and v decoupled)" : "") << "\n"
            << "energy: first pass " << report.energy_first_pass << ", rounded " << report.energy << "\n"
            << "flipped faces: " << report.flipped_faces << ", seam error: " << report.seam_max_error << "\n";
  for(const auto& path : report.cut_paths)
    std::cout << "cut path of " << path.halfedges.size() << " edges: matching " << path.matching << ", gap ("
              << path.gap_first_pass[0] << ", " << path.gap_first_pass[1] << ") -> (" << path.gap[0] << ", "
              << path.gap[1] << ")\n";
  //! [report]

  //! [second_density]
  // Another target edge length: the same factorizations, a few triangular solves.
  auto uv_fine = mesh.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv_fine").first;
  const auto fine = parameterizer.solve(uv_fine, QC::parameters::target_edge_length(0.05));
  std::cout << "target edge length 0.05: density " << fine.density << ", energy " << fine.energy
            << ", seam error " << fine.seam_max_error << ", new factorizations "
            << parameterizer.factorizations() - factorized << "\n";
  //! [second_density]

  //! [free_function]
  // The one-shot form: analysis, factorization and one solve.
  auto uv_once = mesh.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv_once").first;
  const auto once = QC::parameterize(mesh, frames, uv_once,
                                     QC::parameters::combine(QC::parameters::integer_singularities(true),
                                                             QC::parameters::rounding(QC::Rounding::greedy)));
  //! [free_function]
  std::cout << "greedy rounding: energy " << once.energy << ", seam error " << once.seam_max_error << "\n";

  //! [write_obj]
  QC::write_obj(output, mesh, uv); // v, vt and f v/vt lines
  //! [write_obj]
  std::cout << "wrote " << output << "\n";

  const bool ok = report.seam_max_error <= 1e-9 && fine.seam_max_error <= 1e-9 && once.seam_max_error <= 1e-9 &&
                  parameterizer.factorizations() == factorized;
  if(ok) std::cout << "seamless parameterization: OK\n";
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
