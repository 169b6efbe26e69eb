// SPDX-License-Identifier: GPL-3.0-or-later
// Frame-field analysis on a Surface_mesh, step by step: a height field, period jumps, exact
// singularity indices, combing and the cut graph, seen through CGAL::Seam_mesh. The manual's
// code blocks (\snippet) are taken from this file; ctest runs it.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Seam_mesh.h>

#include <CGAL/Quad_cover.h>

#include <cstdlib>
#include <iostream>
#include <vector>

//! [types]
namespace QC = CGAL::Quad_cover;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using Frame = QC::Frame<K::Vector_3>;
//! [types]

using Frame_map = Mesh::Property_map<Mesh::Face_index, Frame>;
using Period_jump_map = Mesh::Property_map<Mesh::Halfedge_index, int>;
using Seam_map = Mesh::Property_map<Mesh::Edge_index, bool>;

// Frames from vectors given by the caller, into a property map of their own.
void frames_from_user_vectors(Mesh& mesh)
{
  //! [user_vectors]
  std::vector<K::Vector_3> k0(num_faces(mesh), K::Vector_3(1, 0, 0)); // in face-index order
  auto user_frames = mesh.add_property_map<Mesh::Face_index, Frame>("f:user_frame").first;
  QC::frames_from_vectors(mesh, k0, user_frames, QC::parameters::symmetry_order(4));
  //! [user_vectors]
  mesh.remove_property_map(user_frames);
}

// The mesh cut open along the seams; returns its number of vertices (of wedges).
std::size_t seam_mesh_vertices(Mesh& mesh, Seam_map seams)
{
  //! [seam_mesh]
  auto sm_edges = mesh.add_property_map<Mesh::Edge_index, bool>("e:sm_seam", false).first;
  auto sm_vertices = mesh.add_property_map<Mesh::Vertex_index, bool>("v:sm_seam", false).first;
  CGAL::Seam_mesh<Mesh, decltype(sm_edges), decltype(sm_vertices)> cut_mesh(mesh, sm_edges, sm_vertices);
  for(Mesh::Edge_index e : edges(mesh))
    if(seams[e])
      cut_mesh.add_seam(source(e, mesh), target(e, mesh));
  // cut_mesh is the mesh cut open along the cut graph: one vertex per wedge.
  //! [seam_mesh]
  return num_vertices(cut_mesh);
}

// The period jumps again, with CGAL's and the package's named parameters in one pack.
void period_jumps_with_named_parameters(const Mesh& mesh, Frame_map frames, Period_jump_map jumps)
{
  //! [named_parameters]
  const auto np = QC::parameters::combine(QC::parameters::symmetry_order(1),
                                          CGAL::parameters::vertex_point_map(mesh.points()));
  QC::compute_period_jumps(mesh, frames, jumps, np);
  //! [named_parameters]
}

// Invalid input is an exception with a message for the user: here, a field on an empty mesh.
void report_invalid_input()
{
  //! [errors]
  try
  {
    Mesh empty;
    auto f = empty.add_property_map<Mesh::Face_index, Frame>("f:frame").first;
    QC::height_frame_field(empty, QC::Axis::z, f);
  }
  catch(const QC::Invalid_input& e)
  {
    std::cerr << "cannot build the field: " << e.what() << "\n"; // "the mesh is empty (it has no face)"
  }
  //! [errors]
}

int main()
{
  //! [mesh]
  Mesh mesh;
  QC::make_icosphere(mesh, 3); // 1280 faces, a vertex at each pole
  //! [mesh]

  //! [height_field]
  auto frames = mesh.add_property_map<Mesh::Face_index, Frame>("f:frame").first;
  const QC::Frame_field_report field = QC::height_frame_field(mesh, QC::Axis::z, frames);
  // field.symmetry_order == 1, also carried by every frame: a gradient field is never permuted
  // by a matching.
  //! [height_field]

  frames_from_user_vectors(mesh);

  //! [period_jumps]
  auto jumps = mesh.add_property_map<Mesh::Halfedge_index, int>("h:period_jump", 0).first;
  QC::compute_period_jumps(mesh, frames, jumps); // with N = 1, which the frames carry
  // jumps[h]: the period jump from face(h) to face(opposite(h)), in quarter turns;
  // jumps[opposite(h)] == -jumps[h]; the matching is QC::matching(jumps[h]), in 0..3.
  //! [period_jumps]

  //! [singularities]
  auto quarter_index = mesh.add_property_map<Mesh::Vertex_index, int>("v:quarter_index", 0).first;
  const std::vector<QC::Singularity<Mesh::Vertex_index>> singularities =
    QC::compute_singularities(mesh, jumps, QC::parameters::singularity_index_map(quarter_index));
  int sum = 0; // 4 * (sum of the indices), an exact integer
  for(const auto& s : singularities)
  {
    std::cout << "vertex " << s.vertex << ": index " << s.index() << ", type " << s.type
              << (s.kind() == QC::Singularity_class::positive_integer ? " (positive integer)" : "") << "\n";
    sum += s.quarter_index;
  }
  // Poincare-Hopf, exactly: sum == 4 * (V - E + F) on a closed mesh.
  //! [singularities]

  //! [cut_graph]
  auto seams = mesh.add_property_map<Mesh::Edge_index, bool>("e:seam", false).first;
  auto rotation = mesh.add_property_map<Mesh::Face_index, int>("f:rotation", 0).first;
  const QC::Cut_graph_report cut = QC::compute_cut_graph(
    mesh, jumps, singularities, seams, QC::parameters::face_rotation_map(rotation));
  // jumps now holds the combed period jumps: non-zero matchings only on seams.
  // The combed frame of f is (frames[f][rotation[f]], frames[f][rotation[f] + 1]).
  // cut.cut_mesh_euler_characteristic: 1 per component (a disk).
  //! [cut_graph]

  const std::size_t cut_mesh_vertices = seam_mesh_vertices(mesh, seams);
  period_jumps_with_named_parameters(mesh, frames, jumps);
  report_invalid_input();

  const long chi = long(num_vertices(mesh)) - long(num_edges(mesh)) + long(num_faces(mesh));
  std::cout << singularities.size() << " singularities, 4*sum = " << sum << " (4*chi = " << 4 * chi << "), "
            << cut.cut_edges << " cut edges, " << cut.components << " component(s), cut mesh chi = "
            << cut.cut_mesh_euler_characteristic.at(0) << ", seam mesh: " << cut_mesh_vertices
            << " vertices\n";
  return (sum == 4 * chi && cut.cut_mesh_euler_characteristic.at(0) == 1) ? EXIT_SUCCESS : EXIT_FAILURE;
}
