// SPDX-License-Identifier: GPL-3.0-or-later
// The figures of Nieser & Polthier, "Parameterizing singularities of positive integral index",
// made with the package's outputs (the manual shows them; `cmake --build build --target figures`
// regenerates doc/Quad_cover/fig/):
//   fig. 1   a sphere: left, a cross field with eight cones (the cube-projection field);
//            middle, classic QuadCover with the height field (v nearly constant, smeared at the
//            poles); right, the poles resolved as degenerate quad stars (v the longitude)
//   fig. 7/9 a coarse mesh with one star of index +1: the bilinear texture on the surface, and
//            the texture domain with the star's quads shaded
//   fig. 10  left, the graph of sin x cos y (+1 at the extrema, -1 at the saddles); right, a
//            genus-3 surface with its height function (in place of the paper's Lawson surface)
// The manual's code blocks (\snippet) are taken from this file; ctest runs it.
//
// Usage: paper_figures [OUTPUT_FOLDER [GENUS3_MESH.off]]   (default: the current folder and
//        the package's test/data/3holes.off)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Quad_cover.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

namespace QC = CGAL::Quad_cover;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using Frame = QC::Frame<K::Vector_3>;
using UV = Mesh::Property_map<Mesh::Halfedge_index, K::Point_2>;

#ifndef QUAD_COVER_EXAMPLE_DATA
#define QUAD_COVER_EXAMPLE_DATA "data"
#endif

namespace {

std::string folder;
const int width = 400, height = 300;

// Solves `mesh` (in place) for its frame field, with or without the quad stars, and reports.
// (The frames carry their field's symmetry order: N = 1 for a height field, 4 for a cross field.)
UV solve(Mesh& mesh, bool stars, const char* name, double edge_length = 0)
{
  auto frames = mesh.property_map<Mesh::Face_index, Frame>("f:frame").first;
  UV uv = mesh.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv").first;
  const auto options = QC::parameters::positive_index_stars(stars);
  const auto r = edge_length > 0
                   ? QC::parameterize_with_quad_stars(mesh, frames, uv, QC::parameters::combine(options, QC::parameters::target_edge_length(edge_length)))
                   : QC::parameterize_with_quad_stars(mesh, frames, uv, options);
  std::cout << name << ": " << num_faces(mesh) << " faces, " << r.stars.size() << " quad stars, "
            << r.parameterization.singularities.size() << " singularities left in the map, "
            << r.parameterization.flipped_faces << " flipped triangles, checks " << (r.check.ok() ? "passed" : "FAILED") << "\n";
  return uv;
}

//! [render]
// A PNG of the textured surface: checker and integer grid in (u, v), bilinear on the quads.
void render(const Mesh& mesh, const UV& uv, const std::string& name, bool marks = true, bool edges = false)
{
  const QC::Render_report r = QC::render_png(folder + name, mesh, uv, QC::parameters::combine(
    QC::parameters::image_size(width, height), QC::parameters::mark_singularities(marks), QC::parameters::draw_edges(edges)));
  std::cout << "  wrote " << name << " (" << r.width << " x " << r.height << ", " << r.marks << " singularities marked)\n";
}
//! [render]

Mesh with_frames(Mesh m)
{
  m.add_property_map<Mesh::Face_index, Frame>("f:frame");
  return m;
}

// A coarse square patch with a bump: the height field has one +1 vertex, at the top.
Mesh make_bump(int n)
{
  Mesh m;
  std::vector<Mesh::Vertex_index> v;
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i)
    {
      const double x = -1 + 2.0 * i / n, y = -1 + 2.0 * j / n;
      v.push_back(m.add_vertex(K::Point_3(x, y, 0.7 * std::exp(-2 * (x * x + y * y)))));
    }
  auto at = [&](int i, int j) { return v[std::size_t(j * (n + 1) + i)]; };
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i)
    {
      m.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      m.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return m;
}

} // namespace

int main(int argc, char* argv[])
{
  folder = argc > 1 ? std::string(argv[1]) + "/" : std::string();
  const std::string genus3 = argc > 2 ? argv[2] : std::string(QUAD_COVER_EXAMPLE_DATA) + "/3holes.off";
  try
  {
    // Fig. 1: the sphere three times.
    Mesh sphere;
    QC::make_icosphere(sphere, 4);
    {
      Mesh m = with_frames(sphere);
      QC::cube_projection_frame_field(m, m.property_map<Mesh::Face_index, Frame>("f:frame").first); // 8 cones, N = 4
      const UV uv = solve(m, true, "fig. 1 left (cube-projection cross field)");
      render(m, uv, "fig1_left.png");
    }
    for(bool stars : {false, true})
    {
      Mesh m = with_frames(sphere);
      QC::height_frame_field(m, QC::Axis::z, m.property_map<Mesh::Face_index, Frame>("f:frame").first); // N = 1
      const UV uv = solve(m, stars, stars ? "fig. 1 right (quad stars)" : "fig. 1 middle (classic)");
      // (the classic map has folds near the poles, where its texture angles mean nothing: no marks)
      render(m, uv, stars ? "fig1_right.png" : "fig1_middle.png", stars);
    }

    // Figs. 7 and 9: a coarse mesh with one star of index +1.
    {
      Mesh m = with_frames(make_bump(8));
      QC::height_frame_field(m, QC::Axis::z, m.property_map<Mesh::Face_index, Frame>("f:frame").first);
      const UV uv = solve(m, true, "figs. 7 and 9 (coarse bump)", 0.2);
      render(m, uv, "fig7_surface.png", true, true); // with the mesh edges
      //! [svg]
      // The texture domain (paper fig. 9): faces at (u, v), quads grey, cut edges red, indices.
      const QC::Texture_svg_report svg = QC::write_texture_svg(folder + "fig9_texture.svg", m, uv,
                                                               QC::parameters::image_size(600, 450));
      std::cout << "  wrote fig9_texture.svg (" << svg.polygons << " polygons, " << svg.quads << " quads, "
                << svg.cut_edges << " cut halfedges, " << svg.singularities << " singularities)\n";
      //! [svg]
      //! [tessellated]
      // For MeshLab or Blender: triangles only, each quad as 8 x 8 bilinear cells, with a texture.
      const QC::Tessellated_obj_report obj = QC::write_tessellated_obj(folder + "fig7_tessellated.obj", m, uv,
                                                                       QC::parameters::tessellation_level(8));
      std::cout << "  wrote fig7_tessellated.obj (" << obj.triangles << " triangles, " << obj.quads
                << " quads tessellated) with " << obj.mtl << " and " << obj.texture << "\n";
      //! [tessellated]
    }

    // Fig. 10 left: the graph of sin x cos y.
    {
      Mesh m;
      QC::make_sin_cos_graph(m, 16);
      m = with_frames(m);
      QC::height_frame_field(m, QC::Axis::z, m.property_map<Mesh::Face_index, Frame>("f:frame").first);
      render(m, solve(m, true, "fig. 10 left (sin x cos y)"), "fig10_left.png");
    }
    // Fig. 10 right: a genus-3 surface with its height function.
    {
      Mesh m;
      QC::read_triangle_mesh(genus3, m);
      m = with_frames(m);
      QC::height_frame_field(m, QC::Axis::y, m.property_map<Mesh::Face_index, Frame>("f:frame").first);
      render(m, solve(m, true, "fig. 10 right (genus 3)"), "fig10_right.png");
    }
  }
  catch(const std::exception& e)
  {
    std::cerr << "paper_figures: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
  std::cout << "all figures written\n";
  return EXIT_SUCCESS;
}
