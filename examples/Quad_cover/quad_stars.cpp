// SPDX-License-Identifier: GPL-3.0-or-later
// Singularities of positive integral index (paper §5.2): the icosphere with the gradient field
// of its height has an index +1 vertex at each pole. Classic QuadCover cannot follow it (v is
// almost constant); with the poles rebuilt as degenerate quad stars, v becomes the longitude,
// and the quad mesh of the map has a fan of triangles at each pole.
// The manual's code blocks (\snippet) are taken from this file; ctest runs it.
//
// Usage: quad_stars [output.obj]   (default: sphere_stars.obj)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Quad_cover.h>

#include <cstdlib>
#include <iostream>
#include <string>

namespace QC = CGAL::Quad_cover;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using Frame = QC::Frame<K::Vector_3>;

int main(int argc, char* argv[])
{
  const std::string output = argc > 1 ? argv[1] : "sphere_stars.obj";

  //! [field]
  Mesh mesh;
  QC::make_icosphere(mesh, 4); // 5120 faces, a vertex of valence 5 at each pole
  auto frames = mesh.add_property_map<Mesh::Face_index, Frame>("f:frame").first;
  QC::height_frame_field(mesh, QC::Axis::z, frames); // N = 1, carried by the frames
  //! [field]

  //! [classic]
  // Classic QuadCover, into a second mesh (the input is left untouched).
  Mesh classic;
  auto uv_classic = classic.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv").first;
  const auto c = QC::parameterize_with_quad_stars_into(
    mesh, frames, classic, uv_classic,
    QC::parameters::positive_index_stars(false));
  std::cout << "classic: energy " << c.parameterization.energy << ", flipped triangles " << c.parameterization.flipped_faces << "\n";
  //! [classic]

  //! [extended]
  // The extension, in place: the stars of the two poles become degenerate quads.
  auto uv = mesh.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv").first;
  auto origin = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:origin").first; // output face -> input face
  const auto r = QC::parameterize_with_quad_stars(
    mesh, frames, uv,
    QC::parameters::face_origin_map(origin));
  for(const QC::Quad_star& s : r.stars)
    std::cout << "quad star at vertex " << s.vertex << ": index " << s.index << ", " << s.valence
              << " quads, period (" << s.period[0] << ", " << s.period[1] << ")\n";
  std::cout << "extended: energy " << r.parameterization.energy << ", flipped triangles "
            << r.parameterization.flipped_faces << ", seam error " << r.parameterization.seam_max_error << "\n";
  //! [extended]

  //! [check]
  // The exact checks of every star (run by the solve too; r.check holds its result).
  const QC::Quad_star_check_report check = QC::check_quad_stars(mesh, uv);
  std::cout << check.stars << " stars, " << check.quads << " quads: " << (check.ok() ? "all checks passed" : "FAILED") << "\n";
  for(const QC::Quad_star_failure& f : check.failures) std::cout << "  " << f.message << "\n";
  //! [check]

  //! [evaluate]
  // (u, v) inside a quad, bilinear; the barycentric coordinates refer to (p, a_k, a_{k+1}).
  for(Mesh::Face_index f : faces(mesh))
    if(mesh.degree(f) == 4)
    {
      const std::array<double, 2> x = QC::evaluate_uv(mesh, uv, f, {{0.25, 0.5, 0.25}});
      std::cout << "face " << f << " (from input face " << origin[f] << "): uv(0.25, 0.5, 0.25) = (" << x[0] << ", "
                << x[1] << ")\n";
      break;
    }
  //! [evaluate]

  //! [quads]
  // The quad mesh of the map: a regular grid with a fan of triangles at each pole (the map has no
  // cone, so it is an integer-grid map as it is; with cones, solve with integer_singularities(true)).
  Mesh quads;
  const QC::Quad_mesh_extraction_report q = QC::extract_quad_mesh(mesh, uv, quads);
  std::cout << "quad mesh: " << q.quads << " quads, " << q.pole_triangles << " triangles about " << q.pole_vertices
            << " poles, Euler characteristic " << q.euler_characteristic << (q.complete() ? "" : " (incomplete)") << "\n";
  //! [quads]

  QC::write_obj(output, mesh, uv); // triangles and quads, with their texture coordinates
  std::cout << "wrote " << output << "\n";
  const bool ok = check.ok() && r.stars.size() == 2 && r.parameterization.flipped_faces == 0 &&
                  r.parameterization.seam_max_error <= 1e-9 && r.parameterization.energy < c.parameterization.energy &&
                  q.complete() && q.pole_vertices == 2 && q.euler_characteristic == 2 && q.other_polygons == 0;
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
