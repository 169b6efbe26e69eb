// SPDX-License-Identifier: GPL-3.0-or-later
// Frame-field analysis: exact indices, period jumps, combing and the cut graph (DESIGN §1, §2, §7).
#define BOOST_TEST_MODULE quad_cover_analysis
#include "test_util.h"

#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/boost/graph/Seam_mesh.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <map>
#include <set>

namespace {

// Checks every property the analysis promises on one mesh.
void check_analysis(Mesh& m, const Analysis& a, const std::string& what)
{
  BOOST_TEST_CONTEXT(what)
  {
    // p_ji = −p_ij exactly, before and after combing (checked after).
    for(auto e : edges(m))
    {
      const auto h = halfedge(e, m);
      BOOST_CHECK_EQUAL(a.jumps[h], -a.jumps[opposite(h, m)]);
    }
    // type ≠ 0 ⇔ fractional index.
    for(const auto& s : a.singularities)
    {
      BOOST_CHECK_EQUAL(s.type != 0, s.quarter_index % 4 != 0);
      BOOST_CHECK(!is_border(s.vertex, m));
    }
    // Combing leaves non-zero matchings only on cut edges.
    for(auto e : edges(m))
      if(!a.seams[e] && !is_border(e, m)) BOOST_CHECK_EQUAL(QC::matching(a.jumps[halfedge(e, m)]), 0);
    // Indices are unchanged by combing.
    auto again = QC::compute_singularities(m, a.jumps);
    BOOST_CHECK_EQUAL(again.size(), a.singularities.size());
    for(std::size_t i = 0; i < (std::min)(again.size(), a.singularities.size()); ++i)
      BOOST_CHECK_EQUAL(again[i].quarter_index, a.singularities[i].quarter_index);

    // Every singular vertex and every boundary vertex with a cut... lies on the cut.
    std::vector<int> cut_degree(num_vertices(m), 0);
    for(auto e : edges(m))
      if(a.seams[e])
      {
        BOOST_CHECK(!is_border(e, m));
        ++cut_degree[source(halfedge(e, m), m)];
        ++cut_degree[target(halfedge(e, m), m)];
      }
    for(const auto& s : a.singularities) BOOST_CHECK_GT(cut_degree[s.vertex], 0);

    // The cut mesh is one disk per component: check it on CGAL::Seam_mesh, independently of
    // the report. Connectivity through non-seam edges, Euler characteristic 1 each.
    BOOST_CHECK_EQUAL(a.cut.cut_mesh_euler_characteristic.size(), a.cut.components);
    for(long chi : a.cut.cut_mesh_euler_characteristic) BOOST_CHECK_EQUAL(chi, 1);
    using Vseam = Mesh::Property_map<vertex_descriptor, bool>;
    auto vseam = m.add_property_map<vertex_descriptor, bool>("v:seam_check", false).first;
    auto eseam = m.add_property_map<edge_descriptor, bool>("e:seam_check", false).first;
    using Seam_mesh = CGAL::Seam_mesh<Mesh, decltype(eseam), Vseam>;
    Seam_mesh sm(m, eseam, vseam);
    std::size_t added = 0;
    for(auto e : edges(m))
      if(a.seams[e]) added += sm.add_seam(source(halfedge(e, m), m), target(halfedge(e, m), m)) ? 1 : 0;
    BOOST_CHECK_EQUAL(added, a.cut.cut_edges);
    std::vector<int> comp(num_faces(m), -1);
    std::vector<long> chi;
    for(auto f0 : faces(sm))
    {
      if(comp[f0] >= 0) continue;
      const int c = int(chi.size());
      chi.push_back(0);
      std::vector<face_descriptor> q{f0};
      comp[f0] = c;
      for(std::size_t i = 0; i < q.size(); ++i)
        for(auto h : CGAL::halfedges_around_face(halfedge(q[i], sm), sm))
        {
          auto o = opposite(h, sm);
          if(is_border(o, sm)) continue;
          auto g = face(o, sm);
          if(comp[g] < 0) { comp[g] = c; q.push_back(g); }
        }
    }
    BOOST_CHECK_EQUAL(chi.size(), a.cut.components);
    for(auto f : faces(sm)) ++chi[comp[f]];
    for(auto e : edges(sm))
    {
      auto h = halfedge(e, sm);
      chi[comp[face(is_border(h, sm) ? opposite(h, sm) : h, sm)]] -= 1;
    }
    for(auto v : vertices(sm))
    {
      auto h = halfedge(v, sm);
      chi[comp[face(is_border(h, sm) ? opposite(h, sm) : h, sm)]] += 1;
    }
    for(long x : chi) BOOST_CHECK_EQUAL(x, 1);
    m.remove_property_map(vseam);
    m.remove_property_map(eseam);
  }
}

int count_class(const Analysis& a, int quarter)
{
  int n = 0;
  for(const auto& s : a.singularities) n += s.quarter_index == quarter;
  return n;
}

} // namespace

BOOST_AUTO_TEST_CASE(sphere_height_field_has_two_poles_of_index_one)
{
  for(int level : {1, 2, 3})
  {
    Mesh m;
    QC::make_icosphere(m, level);
    auto frames = frame_map(m);
    const auto rep = QC::height_frame_field(m, QC::Axis::z, frames);
    BOOST_CHECK_EQUAL(rep.symmetry_order, 1);
    Analysis a = analyze(m, rep.symmetry_order);
    BOOST_REQUIRE_EQUAL(a.singularities.size(), 2u);
    for(const auto& s : a.singularities)
    {
      BOOST_CHECK_EQUAL(s.quarter_index, 4);
      BOOST_CHECK(s.kind() == QC::Singularity_class::positive_integer);
      BOOST_CHECK_CLOSE(std::abs(m.point(s.vertex).z()), 1.0, 1e-9);
    }
    BOOST_CHECK_EQUAL(a.index_sum_quarters, 4 * euler_characteristic(m));
    check_analysis(m, a, "icosphere level " + std::to_string(level));
  }
}

BOOST_AUTO_TEST_CASE(height_field_read_with_symmetry_four_is_misread_at_valence_five_poles)
{
  // DESIGN §1: a radial field turns by 72° per face at a valence-5 pole; with N = 4 each step is
  // rounded to a quarter turn the wrong way (−18°) and the +1 is not seen. Σ = χ still holds.
  Mesh m;
  QC::make_icosphere(m, 0); // the icosahedron: both poles of valence 5, all faces touch a pole ring
  auto frames = frame_map(m);
  QC::height_frame_field(m, QC::Axis::z, frames);
  Analysis a = analyze(m, 4);
  BOOST_CHECK_EQUAL(a.index_sum_quarters, 4 * euler_characteristic(m));
  std::map<vertex_descriptor, int> q;
  for(const auto& s : a.singularities) q[s.vertex] = s.quarter_index;
  for(auto v : vertices(m))
    if(std::abs(m.point(v).z()) > 0.999) BOOST_CHECK_NE(q[v], 4);
  check_analysis(m, a, "icosahedron, N = 4");
}

BOOST_AUTO_TEST_CASE(the_symmetry_order_travels_with_the_field)
{
  // The mistake this guards against: a gradient field's frames analysed without
  // parameters::symmetry_order(1) used to be read as a cross field (N = 4), which misses the
  // +1 poles of the icosahedron (test above). The frames now carry N = 1 themselves.
  Mesh m;
  QC::make_icosphere(m, 0);
  auto frames = frame_map(m);
  QC::height_frame_field(m, QC::Axis::z, frames);
  for(auto f : faces(m)) BOOST_CHECK_EQUAL(frames[f].symmetry_order, 1);
  auto jumps = m.add_property_map<halfedge_descriptor, int>("h:jumps_no_order", 0).first;
  QC::compute_period_jumps(m, frames, jumps); // no symmetry order given
  const auto sing = QC::compute_singularities(m, jumps);
  BOOST_REQUIRE_EQUAL(sing.size(), 2u);
  for(const auto& s : sing)
  {
    BOOST_CHECK_EQUAL(s.quarter_index, 4);
    BOOST_CHECK_CLOSE(std::abs(m.point(s.vertex).z()), 1.0, 1e-9);
  }
  BOOST_CHECK_EQUAL(QC::smoothness_energy(m, frames), QC::smoothness_energy(m, frames, QC::parameters::symmetry_order(1)));

  // An explicit order may add symmetry (a vector field read as a cross field), never remove it.
  auto message = [&](auto&& f) -> std::string {
    try { f(); } catch(const QC::Invalid_input& e) { return e.what(); }
    return "";
  };
  BOOST_CHECK_EQUAL(message([&] { QC::compute_period_jumps(m, frames, jumps, QC::parameters::symmetry_order(2)); }), "");
  // The whole solve reads it too (it rebuilds `m`, so last): both poles become quad stars.
  auto uv = m.add_property_map<halfedge_descriptor, K::Point_2>("h:uv_no_order").first;
  const auto r = QC::parameterize_with_quad_stars(m, frames, uv);
  BOOST_CHECK_EQUAL(r.stars.size(), 2u);
  Mesh c;
  QC::make_icosphere(c, 1);
  auto cross = frame_map(c);
  QC::smoothest_frame_field(c, cross);
  auto cj = c.add_property_map<halfedge_descriptor, int>("h:jumps", 0).first;
  BOOST_CHECK_NE(message([&] { QC::compute_period_jumps(c, cross, cj, QC::parameters::symmetry_order(1)); })
                   .find("cannot be read with symmetry order 1"), std::string::npos);
  BOOST_CHECK_NE(message([&] { QC::smoothness_energy(c, cross, QC::parameters::symmetry_order(2)); })
                   .find("cannot be read with symmetry order 2"), std::string::npos);
  // One field, one order: a frame that says otherwise is named.
  Frame odd = cross[face_descriptor(7)];
  odd.symmetry_order = 1;
  put(cross, face_descriptor(7), odd);
  BOOST_CHECK_NE(message([&] { QC::compute_period_jumps(c, cross, cj); }).find("face 7: its frame has symmetry order 1"),
                 std::string::npos);
  odd.symmetry_order = 3;
  put(cross, face_descriptor(0), odd);
  BOOST_CHECK_NE(message([&] { QC::compute_period_jumps(c, cross, cj); }).find("symmetry order 3 is not one of 1, 2, 4"),
                 std::string::npos);
}

BOOST_AUTO_TEST_CASE(torus_rotation_field_has_no_singularity_and_cut_of_cycle_rank_two)
{
  Mesh m;
  QC::make_torus(m, 2.0, 0.7, 40, 16);
  auto frames = frame_map(m);
  const auto rep = QC::rotation_frame_field(m, QC::Axis::z, frames);
  BOOST_CHECK_EQUAL(rep.filled_faces, 0u);
  Analysis a = analyze(m, rep.symmetry_order);
  BOOST_CHECK(a.singularities.empty());
  // cycle rank of the pruned cut graph = E − V + 1 on its vertices
  std::set<vertex_descriptor> cut_vertices;
  for(auto e : edges(m))
    if(a.seams[e]) { cut_vertices.insert(source(halfedge(e, m), m)); cut_vertices.insert(target(halfedge(e, m), m)); }
  BOOST_CHECK_EQUAL(long(a.cut.cut_edges) - long(cut_vertices.size()) + 1, 2);
  check_analysis(m, a, "torus around:z");

  // edge weights that would break the shortest paths are refused, naming the edge, and the
  // period jumps are left as they were
  auto weight = m.add_property_map<edge_descriptor, double>("e:weight", 1.0).first;
  auto seams = m.add_property_map<edge_descriptor, bool>("e:other_seam", false).first;
  const edge_descriptor bad = *std::next(edges(m).begin(), 17);
  for(double w : {-1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()})
  {
    weight[bad] = w;
    std::vector<int> before;
    for(auto h : halfedges(m)) before.push_back(a.jumps[h]);
    bool refused = false;
    try
    {
      QC::compute_cut_graph(m, a.jumps, a.singularities, seams, QC::parameters::edge_weight_map(weight));
    }
    catch(const QC::Invalid_input& e)
    {
      refused = std::string(e.what()).find("edge_weight_map") != std::string::npos &&
                std::string(e.what()).find("edge") == 0;
    }
    BOOST_CHECK(refused);
    std::size_t k = 0;
    bool same = true;
    for(auto h : halfedges(m)) same = same && before[k++] == a.jumps[h];
    BOOST_CHECK(same);
  }
  weight[bad] = 0; // zero lengths are allowed
  BOOST_CHECK_NO_THROW(QC::compute_cut_graph(m, a.jumps, a.singularities, seams, QC::parameters::edge_weight_map(weight)));
}

BOOST_AUTO_TEST_CASE(sin_cos_graph_has_plus_one_at_extrema_and_minus_one_at_saddles)
{
  Mesh m;
  QC::make_sin_cos_graph(m, 8);
  auto frames = frame_map(m);
  const auto rep = QC::height_frame_field(m, QC::Axis::z, frames);
  Analysis a = analyze(m, rep.symmetry_order);
  BOOST_CHECK_EQUAL(a.cut.boundary_loops, 1u);
  BOOST_REQUIRE_EQUAL(a.singularities.size(), 4u);
  for(const auto& s : a.singularities)
  {
    const auto p = m.point(s.vertex);
    const bool extremum = std::abs(std::abs(p.z()) - 1) < 1e-12;
    const bool saddle = std::abs(p.x() - CGAL_PI) < 1e-9 && std::abs(std::abs(p.y()) - CGAL_PI / 2) < 1e-9;
    BOOST_CHECK(extremum || saddle);
    BOOST_CHECK_EQUAL(s.quarter_index, extremum ? 4 : -4);
  }
  BOOST_CHECK_EQUAL(count_class(a, 4), 2);
  BOOST_CHECK_EQUAL(count_class(a, -4), 2);
  check_analysis(m, a, "sin cos graph");
}

BOOST_AUTO_TEST_CASE(genus_three_height_field_sums_to_minus_four)
{
  Mesh m = read_mesh("3holes.off");
  auto frames = frame_map(m);
  const auto rep = QC::height_frame_field(m, QC::Axis::z, frames);
  Analysis a = analyze(m, rep.symmetry_order);
  BOOST_CHECK_EQUAL(a.index_sum_quarters, -16);
  for(const auto& s : a.singularities) BOOST_CHECK_EQUAL(s.quarter_index % 4, 0); // N = 1: integers only
  check_analysis(m, a, "3holes height:z");
}

BOOST_AUTO_TEST_CASE(index_sum_is_euler_characteristic_for_every_builder_on_closed_meshes)
{
  for(const char* name : {"torus.off", "3holes.off", "skull_lowres.off", "bamboo_pen.off", "fandisk.off"})
    for(int builder = 0; builder < 5; ++builder)
    {
      Mesh m = read_mesh(name);
      auto frames = frame_map(m);
      int symmetry = 1;
      if(builder < 3)
        symmetry = QC::height_frame_field(m, QC::Axis(builder), frames).symmetry_order;
      else if(builder == 3)
        symmetry = QC::rotation_frame_field(m, QC::Axis::y, frames).symmetry_order;
      else
      {
        // user vectors (a fixed 3D direction, projected), read as a cross field
        auto dir = CGAL::Constant_property_map<face_descriptor, K::Vector_3>(K::Vector_3(0.3, -0.5, 0.81));
        symmetry = QC::frames_from_vectors(m, dir, frames).symmetry_order;
      }
      Analysis a = analyze(m, symmetry);
      BOOST_CHECK_EQUAL(a.index_sum_quarters, 4 * euler_characteristic(m));
      check_analysis(m, a, std::string(name) + " builder " + std::to_string(builder));
    }
}

BOOST_AUTO_TEST_CASE(meshes_with_boundary_and_several_components)
{
  for(const char* name : {"demosthenes_lowres.off", "plane_holes.off"})
  {
    Mesh m = read_mesh(name);
    auto frames = frame_map(m);
    const auto rep = QC::height_frame_field(m, QC::Axis::y, frames);
    Analysis a = analyze(m, rep.symmetry_order);
    check_analysis(m, a, name);
    // the cut joins every boundary loop: each loop has a vertex on the cut (if more than one loop)
    if(a.cut.boundary_loops > 1)
    {
      std::vector<int> on_cut(num_vertices(m), 0);
      for(auto e : edges(m))
        if(a.seams[e]) on_cut[source(halfedge(e, m), m)] = on_cut[target(halfedge(e, m), m)] = 1;
      std::vector<char> seen(num_halfedges(m), 0);
      for(auto h : halfedges(m))
        if(is_border(h, m) && !seen[h])
        {
          bool touched = false;
          for(auto g : CGAL::halfedges_around_face(h, m)) { seen[g] = 1; touched |= bool(on_cut[target(g, m)]); }
          BOOST_CHECK(touched);
        }
    }
  }
  // several components: a sphere, a torus and a graph in one mesh
  Mesh m;
  QC::make_icosphere(m, 2);
  QC::make_torus(m, 2.0, 0.5, 30, 12);
  QC::make_sin_cos_graph(m, 4);
  auto frames = frame_map(m);
  QC::height_frame_field(m, QC::Axis::z, frames);
  Analysis a = analyze(m, 1);
  BOOST_CHECK_EQUAL(a.cut.components, 3u);
  BOOST_CHECK_EQUAL(a.cut.boundary_loops, 1u);
  check_analysis(m, a, "three components");
}

// cancel_cone_pairs() on real meshes and noisy fields: every cancelled cone is a ±1/4 cone with a
// partner of opposite index within the distance; no index appears or moves elsewhere; the jumps
// stay antisymmetric and change only on a path's edges; cones on features and the border stay.
BOOST_AUTO_TEST_CASE(close_cone_pairs_are_cancelled_by_a_change_of_matching)
{
  struct Case { const char* mesh; bool curvature; };
  for(const Case c : {Case{"demosthenes_lowres.off", true}, Case{"plane_holes.off", false}})
    BOOST_TEST_CONTEXT(c.mesh)
    {
      Mesh m = read_mesh(c.mesh);
      auto frames = frame_map(m);
      auto feature = m.add_property_map<edge_descriptor, bool>("e:feature", false).first;
      if(c.curvature) QC::curvature_frame_field(m, frames);
      else
      {
        QC::detect_feature_edges(m, feature);
        QC::smoothest_frame_field(m, frames, QC::parameters::feature_edge_map(feature));
      }
      auto jumps = m.add_property_map<halfedge_descriptor, int>("h:jump", 0).first;
      QC::compute_period_jumps(m, frames, jumps);
      std::vector<int> before(num_vertices(m), 0), after(num_vertices(m), 0);
      for(const auto& s : QC::compute_singularities(m, jumps)) before[s.vertex] = s.quarter_index;
      const std::vector<int> old_jumps(jumps.begin(), jumps.end());
      CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(m);
      const double cell = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                    CGAL::square(box.zmax() - box.zmin())) / 50;
      auto written = m.add_property_map<vertex_descriptor, int>("v:quarter", 99).first;
      const std::size_t pairs = QC::cancel_cone_pairs(m, jumps, cell, QC::parameters::combine(QC::parameters::feature_edge_map(feature),
                                                                                             QC::parameters::singularity_index_map(written)));
      BOOST_CHECK_GT(pairs, 0u);
      for(const auto& s : QC::compute_singularities(m, jumps)) after[s.vertex] = s.quarter_index;
      for(vertex_descriptor v : vertices(m)) BOOST_CHECK_EQUAL(written[v], after[v]); // the indices after the cancellation

      std::vector<vertex_descriptor> gone_plus, gone_minus;
      long sum_before = 0, sum_after = 0;
      for(vertex_descriptor v : vertices(m))
      {
        sum_before += before[v];
        sum_after += after[v];
        if(after[v] == before[v]) continue;
        BOOST_CHECK_EQUAL(after[v], 0); // a cone vanishes, none appears or changes
        BOOST_CHECK(before[v] == 1 || before[v] == -1);
        BOOST_CHECK(!m.is_border(v));
        for(halfedge_descriptor h : CGAL::halfedges_around_target(v, m)) BOOST_CHECK(!feature[m.edge(h)]);
        (before[v] == 1 ? gone_plus : gone_minus).push_back(v);
      }
      BOOST_CHECK_EQUAL(sum_after, sum_before);
      BOOST_CHECK_EQUAL(gone_plus.size(), pairs);
      BOOST_CHECK_EQUAL(gone_minus.size(), pairs);
      for(vertex_descriptor a : gone_plus) // a partner within the distance (a path is no shorter than the chord)
      {
        double nearest = std::numeric_limits<double>::infinity();
        for(vertex_descriptor b : gone_minus) nearest = (std::min)(nearest, std::sqrt(CGAL::squared_distance(m.point(a), m.point(b))));
        BOOST_CHECK_LE(nearest, cell);
      }
      std::size_t changed = 0;
      for(halfedge_descriptor h : halfedges(m))
      {
        BOOST_CHECK_EQUAL(jumps[h], -jumps[m.opposite(h)]);
        if(jumps[h] != old_jumps[std::size_t(h)])
        {
          ++changed;
          BOOST_CHECK(!feature[m.edge(h)] && !m.is_border(m.edge(h)));
        }
      }
      BOOST_CHECK_GE(changed, 2 * pairs); // each path has an edge
      BOOST_TEST_MESSAGE(c.mesh << ": " << pairs << " pairs cancelled, " << changed / 2 << " edges changed");
    }
  // nothing with distance 0; a negative or non-finite distance is refused
  Mesh m = read_mesh("skull_lowres.off");
  auto frames = frame_map(m);
  QC::curvature_frame_field(m, frames);
  auto jumps = m.add_property_map<halfedge_descriptor, int>("h:jump", 0).first;
  QC::compute_period_jumps(m, frames, jumps);
  const std::vector<int> old_jumps(jumps.begin(), jumps.end());
  BOOST_CHECK_EQUAL(QC::cancel_cone_pairs(m, jumps, 0.0), 0u);
  BOOST_CHECK(std::equal(old_jumps.begin(), old_jumps.end(), jumps.begin()));
  BOOST_CHECK_THROW(QC::cancel_cone_pairs(m, jumps, -1.0), QC::Invalid_input);
  BOOST_CHECK_THROW(QC::cancel_cone_pairs(m, jumps, std::numeric_limits<double>::quiet_NaN()), QC::Invalid_input);
  BOOST_CHECK(std::equal(old_jumps.begin(), old_jumps.end(), jumps.begin()));
}
