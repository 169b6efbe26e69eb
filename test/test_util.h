// SPDX-License-Identifier: GPL-3.0-or-later
// Helpers shared by the test executables: reading test meshes and running the analysis.
#ifndef QUAD_COVER_TEST_UTIL_H
#define QUAD_COVER_TEST_UTIL_H

#include <CGAL/Quad_cover.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <boost/test/unit_test.hpp>

#include <string>

namespace QC = CGAL::Quad_cover;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using vertex_descriptor = Mesh::Vertex_index;
using face_descriptor = Mesh::Face_index;
using halfedge_descriptor = Mesh::Halfedge_index;
using edge_descriptor = Mesh::Edge_index;
using Frame = QC::Frame<K::Vector_3>;

inline std::string data_path(const std::string& name) { return std::string(QUAD_COVER_TEST_DATA) + "/" + name; }

inline Mesh read_mesh(const std::string& name)
{
  Mesh m;
  BOOST_REQUIRE_MESSAGE(CGAL::IO::read_polygon_mesh(data_path(name), m), "cannot read " << name);
  return m;
}

inline long euler_characteristic(const Mesh& m)
{ return long(num_vertices(m)) - long(num_edges(m)) + long(num_faces(m)); }

/// Everything the analysis produces for one mesh and field.
struct Analysis
{
  Mesh::Property_map<face_descriptor, Frame> frames;
  Mesh::Property_map<halfedge_descriptor, int> jumps;
  Mesh::Property_map<edge_descriptor, bool> seams;
  Mesh::Property_map<face_descriptor, int> rotation;
  std::vector<QC::Singularity<vertex_descriptor>> singularities;
  QC::Cut_graph_report cut;
  long index_sum_quarters = 0;
};

/// Runs jumps → singularities → cut graph on `m`, whose "f:frame" map must be filled.
inline Analysis analyze(Mesh& m, int symmetry)
{
  Analysis a;
  a.frames = m.property_map<face_descriptor, Frame>("f:frame").first;
  a.jumps = m.add_property_map<halfedge_descriptor, int>("h:period_jump", 0).first;
  a.seams = m.add_property_map<edge_descriptor, bool>("e:seam", false).first;
  a.rotation = m.add_property_map<face_descriptor, int>("f:rotation", 0).first;
  QC::compute_period_jumps(m, a.frames, a.jumps, QC::parameters::symmetry_order(symmetry));
  a.singularities = QC::compute_singularities(m, a.jumps);
  for(const auto& s : a.singularities) a.index_sum_quarters += s.quarter_index;
  a.cut = QC::compute_cut_graph(m, a.jumps, a.singularities, a.seams, QC::parameters::face_rotation_map(a.rotation));
  return a;
}

inline Mesh::Property_map<face_descriptor, Frame> frame_map(Mesh& m)
{ return m.add_property_map<face_descriptor, Frame>("f:frame").first; }

#endif
