// SPDX-License-Identifier: GPL-3.0-or-later
// A mesh from the wild: read a polygon soup, repair it with CGAL's Polygon Mesh Processing
// functions into a triangle mesh the package accepts, parameterize it, and map the output's
// vertices back to the file's. The same calls as `quad_cover --repair`; ctest runs it on the
// test data's capsule (unwelded seam, zero-area triangles at the poles).
//
// Usage: repair_mesh [mesh.off|.obj|.ply|.stl] [output.obj]   (default: capsule.off, capsule.obj)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Quad_cover.h>

#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace QC = CGAL::Quad_cover;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using Frame = QC::Frame<K::Vector_3>;

int main(int argc, char* argv[])
{
  const std::string input = argc > 1 ? argv[1] : std::string(QUAD_COVER_EXAMPLE_DATA) + "/capsule.off";
  const std::string output = argc > 2 ? argv[2] : "capsule.obj";
  try
  {
    //! [strict]
    Mesh strict; // the file as it is: its faults are named, by the reader or by the mesh checks
    try
    {
      QC::read_triangle_mesh(input, strict);
      QC::height_frame_field(strict, QC::Axis::z, strict.add_property_map<Mesh::Face_index, Frame>("f:frame").first);
      std::cout << "as it is: a valid mesh\n";
    }
    catch(const QC::Invalid_input& e) { std::cout << "as it is: " << e.what() << (e.repairable() ? " (repairable)" : "") << "\n"; }
    //! [strict]

    //! [repair]
    Mesh mesh;
    const QC::Mesh_repair_report repair = QC::read_and_repair_triangle_mesh(input, mesh);
    std::cout << "repaired: " << repair.duplicate_points_merged << " duplicate points merged, "
              << repair.degenerate_polygons_removed << " degenerate polygons removed, " << repair.polygons_triangulated
              << " polygons triangulated, " << repair.non_manifold_edges << " non-manifold edges and "
              << repair.vertices_duplicated << " vertices cut apart, " << repair.polygons_reoriented << " reoriented; "
              << num_vertices(mesh) << " vertices, " << num_faces(mesh) << " faces\n";
    //! [repair]

    //! [solve]
    auto frames = mesh.add_property_map<Mesh::Face_index, Frame>("f:frame").first;
    QC::height_frame_field(mesh, QC::Axis::z, frames); // N = 1, carried by the frames
    auto uv = mesh.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv").first;
    const std::size_t repaired_vertices = num_vertices(mesh);
    std::vector<K::Point_3> repaired_points(mesh.points().begin(), mesh.points().end());
    const auto result = QC::parameterize_with_quad_stars(mesh, frames, uv);
    QC::write_obj(output, mesh, uv);
    //! [solve]

    //! [origin]
    // The first vertices of the output are the repaired mesh's (the stars' new vertices come
    // after them): each one names the vertex of the file it comes from.
    std::size_t from_file = 0;
    bool kept = num_vertices(mesh) >= repaired_vertices;
    for(std::size_t v = 0; kept && v < repaired_vertices; ++v)
    {
      kept = mesh.point(Mesh::Vertex_index(Mesh::size_type(v))) == repaired_points[v];
      from_file += repair.input_point[v] != QC::Mesh_repair_report::none ? 1 : 0;
    }
    std::cout << from_file << " of " << repaired_vertices << " vertices are at a vertex of the file\n";
    //! [origin]

    std::cout << result.stars.size() << " quad stars, " << result.parameterization.flipped_faces << " flipped faces, seam error "
              << result.parameterization.seam_max_error << "; wrote " << output << "\n";
    return kept && result.parameterization.flipped_faces == 0 && result.check.ok() ? EXIT_SUCCESS : EXIT_FAILURE;
  }
  catch(const std::exception& e)
  {
    std::cerr << "repair_mesh: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
