// SPDX-License-Identifier: GPL-3.0-or-later
// Bad input gets a clear error and leaves the caller's mesh and maps untouched; every public
// function instantiates with Surface_mesh, Polyhedron_3 and minimal models of the concepts.
#define BOOST_TEST_MODULE quad_cover_input_and_genericity
#include "test_util.h"

#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <sstream>

namespace {

// Runs every entry point on `m` and expects each to throw Invalid_input whose message contains
// `needle`; checks that neither the points nor the caller's maps changed.
void expect_rejected(Mesh& m, const std::string& needle, const std::string& what)
{
  BOOST_TEST_CONTEXT(what)
  {
    std::vector<K::Point_3> before;
    for(auto v : vertices(m)) before.push_back(m.point(v));
    Frame sentinel{K::Vector_3(7, 7, 7), K::Vector_3(7, 7, 7)};
    auto frames = m.add_property_map<face_descriptor, Frame>("f:test_frame", sentinel).first;
    auto jumps = m.add_property_map<halfedge_descriptor, int>("h:test_jump", 99).first;
    auto seams = m.add_property_map<edge_descriptor, bool>("e:test_seam", true).first;
    auto dir = CGAL::Constant_property_map<face_descriptor, K::Vector_3>(K::Vector_3(1, 0, 0));
    std::vector<std::function<void()>> calls = {
      [&] { QC::frames_from_vectors(m, dir, frames); },
      [&] { QC::height_frame_field(m, QC::Axis::z, frames); },
      [&] { QC::rotation_frame_field(m, QC::Axis::z, frames); },
      [&] { QC::compute_period_jumps(m, frames, jumps); },
      [&] { QC::compute_singularities(m, jumps); },
      [&] { QC::compute_cut_graph(m, jumps, std::vector<QC::Singularity<vertex_descriptor>>(), seams); },
    };
    for(std::size_t i = 0; i < calls.size(); ++i)
    {
      bool thrown = false;
      try { calls[i](); }
      catch(const QC::Invalid_input& e)
      {
        thrown = true;
        BOOST_CHECK_MESSAGE(std::string(e.what()).find(needle) != std::string::npos,
                            "call " << i << ": message '" << e.what() << "' lacks '" << needle << "'");
      }
      BOOST_CHECK_MESSAGE(thrown, "call " << i << " did not throw Invalid_input");
    }
    auto same = [](double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); };
    std::size_t i = 0;
    for(auto v : vertices(m))
    {
      const K::Point_3 p = m.point(v), q = before[i++];
      BOOST_CHECK(same(p.x(), q.x()) && same(p.y(), q.y()) && same(p.z(), q.z()));
    }
    for(auto f : faces(m)) BOOST_CHECK(frames[f].k0 == sentinel.k0);
    for(auto h : halfedges(m)) BOOST_CHECK_EQUAL(jumps[h], 99);
    for(auto e : edges(m)) BOOST_CHECK(seams[e]);
    m.remove_property_map(frames);
    m.remove_property_map(jumps);
    m.remove_property_map(seams);
  }
}

template <class Call>
std::string error_of(Call call)
{
  try { call(); }
  catch(const QC::Invalid_input& e) { return e.what(); }
  return "";
}

} // namespace

BOOST_AUTO_TEST_CASE(non_triangle_faces_are_rejected)
{
  Mesh m = read_mesh("bamboo_pen_quads.off");
  expect_rejected(m, "is not a triangle", "quads");
}

BOOST_AUTO_TEST_CASE(empty_mesh_is_rejected)
{
  Mesh m;
  expect_rejected(m, "empty", "empty mesh");
}

BOOST_AUTO_TEST_CASE(degenerate_faces_are_rejected)
{
  Mesh m = read_mesh("capsule.off"); // 200 zero-area triangles at the poles
  expect_rejected(m, "degenerate", "capsule");
  Mesh t;
  auto a = t.add_vertex({0, 0, 0}), b = t.add_vertex({1, 0, 0}), c = t.add_vertex({2, 0, 0}), d = t.add_vertex({1, 1, 0});
  t.add_face(a, b, d);
  t.add_face(b, c, d);
  t.add_face(a, d, c); // would close a fan; collinear a, b, c is not a face here
  Mesh u;
  auto p = u.add_vertex({0, 0, 0}), q = u.add_vertex({1, 1e-300, 0}), r = u.add_vertex({2, 0, 0});
  u.add_face(p, q, r); // tiny but non-zero area: accepted by the exact test
  auto frames = frame_map(u);
  BOOST_CHECK_NO_THROW(QC::frames_from_vectors(u, CGAL::Constant_property_map<face_descriptor, K::Vector_3>(K::Vector_3(1, 0, 0)), frames));
  Mesh w;
  auto x = w.add_vertex({0, 0, 0}), y = w.add_vertex({1, 0, 0}), z = w.add_vertex({3, 0, 0});
  w.add_face(x, y, z);
  expect_rejected(w, "face 0 is degenerate", "collinear triangle");
}

BOOST_AUTO_TEST_CASE(non_finite_points_are_rejected)
{
  Mesh n;
  QC::make_icosphere(n, 1);
  n.point(vertex_descriptor(3)) = K::Point_3(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  expect_rejected(n, "vertex 3 has a non-finite coordinate", "NaN point");
  n.point(vertex_descriptor(3)) = K::Point_3(std::numeric_limits<double>::infinity(), 0, 0);
  expect_rejected(n, "vertex 3 has a non-finite coordinate", "infinite point");
}

// Isolated vertices (unreferenced vertex records, common in scans and exports) change nothing:
// the same mesh with isolated vertices first, in the middle and last, one of them far away and
// one not even finite, gives the same fields, singularities and map at the same vertices.
BOOST_AUTO_TEST_CASE(isolated_vertices_are_ignored)
{
  const Mesh a = read_mesh("3holes.off");
  const std::size_t nv = num_vertices(a), mid = nv / 2;
  auto shifted = [&](vertex_descriptor v) { return vertex_descriptor(Mesh::size_type(std::size_t(v) + (std::size_t(v) < mid ? 1 : 2))); };
  Mesh b;
  b.add_vertex(K::Point_3(1e30, -1e30, 7));
  for(std::size_t i = 0; i < nv; ++i)
  {
    if(i == mid) b.add_vertex(K::Point_3(std::numeric_limits<double>::quiet_NaN(), 0, 0));
    b.add_vertex(a.point(vertex_descriptor(Mesh::size_type(i))));
  }
  b.add_vertex(K::Point_3(0.1, 0.2, 0.3));
  for(face_descriptor f : faces(a))
  {
    std::vector<vertex_descriptor> corners;
    for(vertex_descriptor v : CGAL::vertices_around_face(halfedge(f, a), a)) corners.push_back(shifted(v));
    BOOST_REQUIRE(b.add_face(corners) != Mesh::null_face());
  }
  BOOST_REQUIRE_EQUAL(num_vertices(b), nv + 3);

  for(const std::string field : {"height", "smooth", "curvature", "geodesic"})
  {
    Mesh A = a, B = b;
    auto fa = frame_map(A), fb = frame_map(B);
    int order = 4;
    if(field == "height") { order = QC::height_frame_field(A, QC::Axis::z, fa).symmetry_order; QC::height_frame_field(B, QC::Axis::z, fb); }
    if(field == "smooth") { QC::smoothest_frame_field(A, fa); QC::smoothest_frame_field(B, fb); }
    if(field == "curvature") { QC::curvature_frame_field(A, fa); QC::curvature_frame_field(B, fb); }
    if(field == "geodesic")
    {
      order = QC::geodesic_polar_frame_field(A, vertex_descriptor(5), fa).symmetry_order;
      QC::geodesic_polar_frame_field(B, shifted(vertex_descriptor(5)), fb);
      BOOST_CHECK_NE(error_of([&] { QC::geodesic_polar_frame_field(B, vertex_descriptor(0), fb); }).find("vertex 0 is isolated"),
                     std::string::npos);
    }
    for(face_descriptor f : faces(A)) // same face order
      BOOST_CHECK_SMALL((get(fa, f).k0 - get(fb, f).k0).squared_length(), 1e-20);

    auto ua = A.add_property_map<halfedge_descriptor, K::Point_2>("h:uv").first;
    auto ub = B.add_property_map<halfedge_descriptor, K::Point_2>("h:uv").first;
    const auto np = QC::parameters::symmetry_order(order);
    const auto ra = QC::parameterize_with_quad_stars(A, fa, ua, np), rb = QC::parameterize_with_quad_stars(B, fb, ub, np);
    BOOST_TEST_CONTEXT(field)
    {
      BOOST_CHECK_EQUAL(ra.parameterization.singularities.size(), rb.parameterization.singularities.size());
      for(std::size_t i = 0; i < (std::min)(ra.parameterization.singularities.size(), rb.parameterization.singularities.size()); ++i)
      {
        BOOST_CHECK(shifted(ra.parameterization.singularities[i].vertex) == rb.parameterization.singularities[i].vertex);
        BOOST_CHECK_EQUAL(ra.parameterization.singularities[i].quarter_index, rb.parameterization.singularities[i].quarter_index);
      }
      BOOST_CHECK_EQUAL(ra.stars.size(), rb.stars.size());
      for(std::size_t i = 0; i < (std::min)(ra.stars.size(), rb.stars.size()); ++i)
        BOOST_CHECK(shifted(vertex_descriptor(Mesh::size_type(ra.stars[i].vertex))) == vertex_descriptor(Mesh::size_type(rb.stars[i].vertex)));
      BOOST_CHECK_CLOSE(ra.parameterization.energy, rb.parameterization.energy, 1e-6);
      BOOST_CHECK_EQUAL(ra.parameterization.flipped_faces, rb.parameterization.flipped_faces);
      BOOST_CHECK(rb.check.ok());
      for(const auto& c : rb.parameterization.index_sums) BOOST_CHECK(c.holds());
      BOOST_CHECK_EQUAL(num_faces(A), num_faces(B));
      double d = 0;
      for(face_descriptor f : faces(A)) // the in-place rebuild keeps the face order
        for(int k = 0; k < 3; ++k)
        {
          halfedge_descriptor ha = halfedge(f, A), hb = halfedge(f, B);
          for(int j = 0; j < k; ++j) { ha = next(ha, A); hb = next(hb, B); }
          d = (std::max)(d, (get(ua, ha) - get(ub, hb)).squared_length());
        }
      BOOST_CHECK_SMALL(d, 1e-16);
    }
  }
}

BOOST_AUTO_TEST_CASE(non_manifold_vertices_are_rejected)
{
  // two triangles that share only vertex 0: a vertex with two fans
  Mesh m;
  auto o = m.add_vertex({0, 0, 0});
  auto a = m.add_vertex({1, 0, 0}), b = m.add_vertex({0, 1, 0});
  auto c = m.add_vertex({-1, 0, 0}), d = m.add_vertex({0, -1, 0});
  BOOST_REQUIRE(m.add_face(o, a, b) != Mesh::null_face());
  BOOST_REQUIRE(m.add_face(o, c, d) != Mesh::null_face());
  expect_rejected(m, "vertex 0 is non-manifold", "bow tie");
}

BOOST_AUTO_TEST_CASE(bad_field_vectors_are_rejected_with_the_face)
{
  Mesh m;
  QC::make_icosphere(m, 1);
  auto frames = m.add_property_map<face_descriptor, Frame>("f:frame", Frame{K::Vector_3(7, 7, 7), K::Vector_3(7, 7, 7)}).first;
  std::vector<K::Vector_3> v(num_faces(m), K::Vector_3(1, 0.5, 0.25));
  v[17] = K::Vector_3(0, 0, 0);
  BOOST_CHECK_NE(error_of([&] { QC::frames_from_vectors(m, v, frames); }).find("face 17"), std::string::npos);
  v[17] = K::Vector_3(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  BOOST_CHECK_NE(error_of([&] { QC::frames_from_vectors(m, v, frames); }).find("face 17"), std::string::npos);
  v[17] = K::Vector_3(1, 0, 0);
  v.pop_back();
  BOOST_CHECK_NE(error_of([&] { QC::frames_from_vectors(m, v, frames); }).find("vectors for a mesh of 80 faces"),
                 std::string::npos);
  // a vector along the face normal has no tangent part
  v.push_back(K::Vector_3(1, 0, 0));
  const auto h = halfedge(face_descriptor(5), m);
  v[5] = CGAL::cross_product(m.point(target(h, m)) - m.point(source(h, m)), m.point(target(next(h, m), m)) - m.point(source(h, m)));
  BOOST_CHECK_NE(error_of([&] { QC::frames_from_vectors(m, v, frames); }).find("face 5"), std::string::npos);
  for(auto f : faces(m)) BOOST_CHECK(frames[f].k0 == K::Vector_3(7, 7, 7)); // untouched
  // nonsense options
  v[5] = K::Vector_3(1, 0, 0);
  BOOST_CHECK_NE(error_of([&] { QC::frames_from_vectors(m, v, frames, QC::parameters::symmetry_order(3)); }).find("symmetry order 3"),
                 std::string::npos);
  QC::frames_from_vectors(m, v, frames);
  auto jumps = m.add_property_map<halfedge_descriptor, int>("h:jump", 0).first;
  BOOST_CHECK_NE(error_of([&] { QC::compute_period_jumps(m, frames, jumps, QC::parameters::symmetry_order(0)); }).find("symmetry order 0"),
                 std::string::npos);
  // user matchings that are not antisymmetric
  auto r = m.add_property_map<halfedge_descriptor, int>("h:matching", 0).first;
  r[halfedge_descriptor(10)] = 1;
  const std::string edge10 = "edge " + std::to_string(std::size_t(source(halfedge_descriptor(10), m))) + "-" +
                             std::to_string(std::size_t(target(halfedge_descriptor(10), m)));
  BOOST_CHECK_NE(error_of([&] { QC::compute_period_jumps(m, frames, jumps, QC::parameters::matching_map(r)); }).find(edge10),
                 std::string::npos);
  // jumps that are not antisymmetric
  jumps[halfedge_descriptor(10)] = 4;
  BOOST_CHECK_NE(error_of([&] { QC::compute_singularities(m, jumps); }).find(edge10), std::string::npos);
}

BOOST_AUTO_TEST_CASE(components_without_direction_get_a_height_field_and_flat_faces_are_filled)
{
  // a constant function: the component gets the gradient of a coordinate (reported), and so a
  // valid field with Σ index = χ
  Mesh m;
  QC::make_icosphere(m, 1);
  auto frames = frame_map(m);
  auto constant = CGAL::Constant_property_map<vertex_descriptor, double>(2.0);
  const auto cr = QC::frames_from_gradient(m, constant, frames);
  BOOST_CHECK_EQUAL(cr.height_filled_regions, 1u);
  BOOST_CHECK_EQUAL(cr.filled_faces, num_faces(m));
  BOOST_CHECK_EQUAL(analyze(m, 1).index_sum_quarters, 8);
  // a flat square grid with height:z and with the curvature field: a constant field in its
  // plane, no singularity, beside a sphere whose field is its own
  Mesh flat;
  const int n = 6;
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i) flat.add_vertex(K::Point_3(i, j + 0.3 * i, 5));
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i)
    {
      auto v = [&](int a, int b) { return vertex_descriptor(static_cast<Mesh::size_type>(b * (n + 1) + a)); };
      flat.add_face(v(i, j), v(i + 1, j), v(i + 1, j + 1));
      flat.add_face(v(i, j), v(i + 1, j + 1), v(i, j + 1));
    }
  Mesh sphere;
  QC::make_icosphere(sphere, 2);
  CGAL::copy_face_graph(sphere, flat);
  for(int curvature = 0; curvature < 2; ++curvature)
  {
    auto ff = frame_map(flat);
    const auto fr = curvature ? QC::curvature_frame_field(flat, ff) : QC::height_frame_field(flat, QC::Axis::z, ff);
    BOOST_CHECK_EQUAL(fr.height_filled_regions, 1u);
    for(std::size_t f = 0; f < std::size_t(2 * n * n); ++f) // constant on the plane: along x, the coordinate most tangent
    {
      const K::Vector_3 d = ff[face_descriptor(static_cast<Mesh::size_type>(f))].k0;
      BOOST_CHECK_SMALL(d.y() * d.y() + d.z() * d.z(), 1e-20);
    }
    Analysis a = analyze(flat, fr.symmetry_order);
    std::size_t on_plane = 0;
    for(const auto& s : a.singularities) on_plane += std::size_t(s.vertex) < std::size_t((n + 1) * (n + 1)) ? 1 : 0;
    BOOST_CHECK_EQUAL(on_plane, 0u);
  }
  // height along z on a sphere with a flat cap (z clamped to 0.95): the flat faces are filled
  // from their neighbours, Σ index stays χ = 2
  Mesh t;
  QC::make_icosphere(t, 3);
  for(auto v : vertices(t))
    if(t.point(v).z() > 0.95) t.point(v) = K::Point_3(t.point(v).x(), t.point(v).y(), 0.95);
  auto tf = frame_map(t);
  const auto rep = QC::height_frame_field(t, QC::Axis::z, tf);
  BOOST_CHECK_GT(rep.filled_faces, 0u);
  Analysis a = analyze(t, 1);
  BOOST_CHECK_EQUAL(a.index_sum_quarters, 8);
}

BOOST_AUTO_TEST_CASE(user_matchings_are_respected)
{
  // The matchings derived from the field, given back by the caller, give the same jumps; all
  // zero matchings on a cross field give jumps ≡ 0 mod 4 and still Σ = χ.
  Mesh m = read_mesh("torus.off");
  auto frames = frame_map(m);
  QC::frames_from_vectors(m, CGAL::Constant_property_map<face_descriptor, K::Vector_3>(K::Vector_3(0.2, 0.9, 0.4)), frames);
  auto p = m.add_property_map<halfedge_descriptor, int>("h:p", 0).first;
  auto q = m.add_property_map<halfedge_descriptor, int>("h:q", 0).first;
  auto r = m.add_property_map<halfedge_descriptor, int>("h:r", 0).first;
  QC::compute_period_jumps(m, frames, p);
  for(auto h : halfedges(m)) r[h] = QC::matching(p[h]);
  QC::compute_period_jumps(m, frames, q, QC::parameters::matching_map(r));
  for(auto h : halfedges(m)) BOOST_CHECK_EQUAL(p[h], q[h]);
  for(auto h : halfedges(m)) r[h] = 0;
  QC::compute_period_jumps(m, frames, q, QC::parameters::matching_map(r));
  long sum = 0;
  for(auto h : halfedges(m)) BOOST_CHECK_EQUAL(QC::matching(q[h]), 0);
  for(const auto& s : QC::compute_singularities(m, q)) sum += s.quarter_index;
  BOOST_CHECK_EQUAL(sum, 0);
}

// ---- Genericity: Polyhedron_3 and minimal models of the package's concepts -------------------

namespace {

using Polyhedron = CGAL::Polyhedron_3<K>;
using P_face = boost::graph_traits<Polyhedron>::face_descriptor;
using P_halfedge = boost::graph_traits<Polyhedron>::halfedge_descriptor;
using P_edge = boost::graph_traits<Polyhedron>::edge_descriptor;

// Minimal FaceFrameMap / PeriodJumpMap / SeamMap models: only get/put and the four typedefs.
struct Minimal_frame_map
{
  using key_type = P_face;
  using value_type = Frame;
  using reference = Frame;
  using category = boost::read_write_property_map_tag;
  std::shared_ptr<std::map<P_face, Frame>> data = std::make_shared<std::map<P_face, Frame>>();
  friend Frame get(const Minimal_frame_map& m, P_face f) { return m.data->at(f); }
  friend void put(const Minimal_frame_map& m, P_face f, const Frame& v) { (*m.data)[f] = v; }
};

struct Minimal_jump_map
{
  using key_type = P_halfedge;
  using value_type = int;
  using reference = int;
  using category = boost::read_write_property_map_tag;
  std::shared_ptr<std::map<P_halfedge, int>> data = std::make_shared<std::map<P_halfedge, int>>();
  friend int get(const Minimal_jump_map& m, P_halfedge h) { return m.data->at(h); }
  friend void put(const Minimal_jump_map& m, P_halfedge h, int v) { (*m.data)[h] = v; }
};

struct Minimal_seam_map
{
  using key_type = P_edge;
  using value_type = bool;
  using reference = bool;
  using category = boost::writable_property_map_tag;
  std::shared_ptr<std::size_t> count = std::make_shared<std::size_t>(0);
  friend void put(const Minimal_seam_map& m, P_edge, bool v) { *m.count += v; }
};

} // namespace

BOOST_AUTO_TEST_CASE(polyhedron_and_minimal_models_give_the_surface_mesh_results)
{
  for(const char* name : {"3holes.off", "demosthenes_lowres.off"})
  {
    Mesh sm = read_mesh(name);
    auto sframes = frame_map(sm);
    QC::height_frame_field(sm, QC::Axis::z, sframes);
    Analysis a = analyze(sm, 1);

    Polyhedron P;
    BOOST_REQUIRE(CGAL::IO::read_polygon_mesh(data_path(name), P));
    Minimal_frame_map frames;
    const auto rep = QC::height_frame_field(P, QC::Axis::z, frames);
    Minimal_jump_map jumps;
    QC::compute_period_jumps(P, frames, jumps, QC::parameters::symmetry_order(rep.symmetry_order));
    auto sing = QC::compute_singularities(P, jumps);
    Minimal_seam_map seams;
    const auto cut = QC::compute_cut_graph(P, jumps, sing, seams);

    BOOST_CHECK_EQUAL(sing.size(), a.singularities.size());
    long sum = 0;
    for(const auto& s : sing) sum += s.quarter_index;
    BOOST_CHECK_EQUAL(sum, a.index_sum_quarters);
    BOOST_CHECK_EQUAL(cut.cut_edges, a.cut.cut_edges);
    BOOST_CHECK_EQUAL(*seams.count, cut.cut_edges);
    for(long chi : cut.cut_mesh_euler_characteristic) BOOST_CHECK_EQUAL(chi, 1);

    // the other builders and the user-vector path instantiate too
    QC::rotation_frame_field(P, QC::Axis::x, frames);
    QC::frames_from_vectors(P, CGAL::Constant_property_map<P_face, K::Vector_3>(K::Vector_3(1, 2, 3)), frames,
                            QC::parameters::combine(QC::parameters::symmetry_order(2),
                                                    CGAL::parameters::geom_traits(K())));
  }
}

// The quad-star extension rebuilds a Polyhedron_3 in place as it does a Surface_mesh.
BOOST_AUTO_TEST_CASE(quad_stars_on_polyhedron)
{
  Mesh sm = read_mesh("3holes.off");
  auto sframes = frame_map(sm);
  QC::height_frame_field(sm, QC::Axis::y, sframes);
  auto suv = sm.add_property_map<halfedge_descriptor, K::Point_2>("h:uv").first;
  const auto sr = QC::parameterize_with_quad_stars(sm, sframes, suv, QC::parameters::symmetry_order(1));

  Polyhedron P;
  BOOST_REQUIRE(CGAL::IO::read_polygon_mesh(data_path("3holes.off"), P));
  Minimal_frame_map frames;
  QC::height_frame_field(P, QC::Axis::y, frames);
  std::map<P_halfedge, K::Point_2> uv_store;
  std::map<P_face, std::size_t> origin_store;
  const std::size_t faces_before = num_faces(P);
  const auto pr = QC::parameterize_with_quad_stars(P, frames, boost::make_assoc_property_map(uv_store),
    QC::parameters::combine(QC::parameters::symmetry_order(1), QC::parameters::face_origin_map(boost::make_assoc_property_map(origin_store))));
  BOOST_CHECK_EQUAL(pr.stars.size(), sr.stars.size());
  BOOST_CHECK_GT(pr.stars.size(), 0u);
  BOOST_CHECK(pr.check.ok());
  BOOST_CHECK_EQUAL(pr.check.quads, sr.check.quads);
  BOOST_CHECK_CLOSE(pr.parameterization.energy, sr.parameterization.energy, 1e-6);
  BOOST_CHECK_EQUAL(num_faces(P), faces_before);
  BOOST_CHECK(CGAL::is_valid_polygon_mesh(P));
  BOOST_CHECK_EQUAL(origin_store.size(), faces_before);
}

// The field builders of the surface alone give the Surface_mesh results on a Polyhedron_3.
BOOST_AUTO_TEST_CASE(field_builders_on_polyhedron)
{
  Mesh sm = read_mesh("3holes.off");
  auto sframes = frame_map(sm);
  Polyhedron P;
  BOOST_REQUIRE(CGAL::IO::read_polygon_mesh(data_path("3holes.off"), P));
  Minimal_frame_map frames;
  auto compare = [&](int N, const char* what) {
    Minimal_jump_map jumps;
    QC::compute_period_jumps(P, frames, jumps, QC::parameters::symmetry_order(N));
    BOOST_CHECK_MESSAGE(QC::compute_singularities(P, jumps).size() == analyze(sm, N).singularities.size(), what);
    BOOST_CHECK_CLOSE(QC::smoothness_energy(P, frames, QC::parameters::symmetry_order(N)),
                      QC::smoothness_energy(sm, sframes, QC::parameters::symmetry_order(N)), 1e-6);
  };
  std::map<P_face, double> confidence;
  QC::curvature_frame_field(P, frames, QC::parameters::confidence_map(boost::make_assoc_property_map(confidence)));
  QC::curvature_frame_field(sm, sframes);
  compare(4, "curvature");
  BOOST_CHECK_EQUAL(confidence.size(), num_faces(P));
  QC::smoothest_frame_field(P, frames, QC::parameters::alignment_weight(10.0));
  QC::smoothest_frame_field(sm, sframes, QC::parameters::alignment_weight(10.0));
  compare(4, "smoothest, aligned");
  QC::geodesic_polar_frame_field(P, *vertices(P).begin(), frames);
  QC::geodesic_polar_frame_field(sm, *vertices(sm).begin(), sframes);
  compare(1, "geodesic");
}

BOOST_AUTO_TEST_CASE(named_parameters_combine_with_cgal_ones)
{
  // a vertex_point_map other than the internal one is honoured: a scaled copy of the points
  Mesh m;
  QC::make_icosphere(m, 2);
  auto scaled = m.add_property_map<vertex_descriptor, K::Point_3>("v:scaled").first;
  for(auto v : vertices(m)) scaled[v] = K::Point_3(3 * m.point(v).x(), 3 * m.point(v).y(), 0.5 * m.point(v).z());
  auto frames = frame_map(m);
  const auto vpm = CGAL::parameters::vertex_point_map(scaled);
  QC::height_frame_field(m, QC::Axis::z, frames, vpm);
  auto jumps = m.add_property_map<halfedge_descriptor, int>("h:jump", 0).first;
  QC::compute_period_jumps(m, frames, jumps, QC::parameters::combine(QC::parameters::symmetry_order(1), vpm));
  auto idx = m.add_property_map<vertex_descriptor, int>("v:index", 0).first;
  auto sing = QC::compute_singularities(m, jumps, QC::parameters::combine(QC::parameters::singularity_index_map(idx), vpm));
  BOOST_CHECK_EQUAL(sing.size(), 2u);
  int nonzero = 0;
  for(auto v : vertices(m)) nonzero += idx[v] != 0;
  BOOST_CHECK_EQUAL(nonzero, 2);
  // scale invariance of the exact indices (libigl-style 1e8 / 1e-8)
  for(double s : {1e8, 1e-8})
  {
    for(auto v : vertices(m)) scaled[v] = K::Point_3(s * m.point(v).x(), s * m.point(v).y(), s * m.point(v).z());
    QC::height_frame_field(m, QC::Axis::z, frames, vpm);
    QC::compute_period_jumps(m, frames, jumps, QC::parameters::combine(QC::parameters::symmetry_order(1), vpm));
    auto sg = QC::compute_singularities(m, jumps, vpm);
    BOOST_CHECK_EQUAL(sg.size(), 2u);
    for(const auto& x : sg) BOOST_CHECK_EQUAL(x.quarter_index, 4);
  }
}

BOOST_AUTO_TEST_CASE(field_file_round_trip_and_malformed_lines)
{
  Mesh m = read_mesh("3holes.off");
  auto frames = frame_map(m);
  QC::rotation_frame_field(m, QC::Axis::x, frames);
  std::stringstream file;
  QC::write_frame_field(file, m, frames);
  const auto back = QC::read_frame_field<K::Vector_3>(file);
  BOOST_REQUIRE_EQUAL(back.k0.size(), num_faces(m));
  BOOST_REQUIRE_EQUAL(back.k1.size(), num_faces(m));
  auto again = m.add_property_map<face_descriptor, Frame>("f:again").first;
  auto k1 = boost::make_function_property_map<face_descriptor>([&](face_descriptor f) { return back.k1[f]; });
  QC::frames_from_vectors(m, back.k0, again, QC::parameters::second_vector_map(k1));
  for(auto f : faces(m))
  {
    BOOST_CHECK_SMALL((frames[f].k0 - again[f].k0).squared_length(), 1e-24); // re-projected to the plane
    BOOST_CHECK_SMALL((frames[f].k1 - again[f].k1).squared_length(), 1e-24); // re-projected to the plane
  }
  auto message = [](const std::string& text) {
    std::istringstream in(text);
    return error_of([&] { QC::read_frame_field<K::Vector_3>(in, "f.txt"); });
  };
  BOOST_CHECK_EQUAL(message("1 0 0\n# comment\n\n1 2\n"), "f.txt, line 4: expected 3 or 6 numbers, found 2");
  BOOST_CHECK_EQUAL(message("1 0 0\n1 0 x\n"), "f.txt, line 2: 'x' is not a finite number");
  BOOST_CHECK_EQUAL(message("1 0 0\nnan 0 0\n"), "f.txt, line 2: 'nan' is not a finite number");
  BOOST_CHECK_EQUAL(message("1 0 0\n1 0 0 0 1 0\n"),
                    "f.txt, line 2: lines of 3 and of 6 numbers are mixed (the first field line has 3)");
  BOOST_CHECK_EQUAL(message("1 0 0 0 1 0 0\n"), "f.txt, line 1: expected 3 or 6 numbers, found more than 6");
  // a long token is cut in the message, a line longer than 16 MiB is refused
  BOOST_CHECK_EQUAL(message("1 0 " + std::string(10000000, '7') + "x\n"),
                    "f.txt, line 1: '7777777777777777777777777777777777777777...' is not a finite number");
  BOOST_CHECK_EQUAL(message("1 0 0\n" + std::string(17 << 20, ' ') + "\n"), "f.txt, line 2: the line is longer than 16 MiB (is it a text file?)");
  // subnormal and hexadecimal numbers are numbers
  {
    std::istringstream in("1e-310 1 0\n0x1p-3 -0 4.9e-324\n");
    const auto f = QC::read_frame_field<K::Vector_3>(in, "f.txt");
    BOOST_REQUIRE_EQUAL(f.k0.size(), 2u);
    BOOST_CHECK_EQUAL(f.k0[0].x(), 1e-310);
    BOOST_CHECK_EQUAL(f.k0[1].x(), 0.125);
    BOOST_CHECK_GT(f.k0[1].z(), 0);
  }
  // lengths in any unit: scaled so that the longest is 1, ratios kept; usable at any length
  for(const double unit : {1e-310, 1e-150, 1.0, 1e150, 1e308})
  {
    QC::Frame_field_file<K::Vector_3> f;
    for(auto fd : faces(m)) f.k0.push_back(back.k0[std::size_t(fd)] * (unit * (std::size_t(fd) % 2 ? 1 : 0.5)));
    auto direct = m.add_property_map<face_descriptor, Frame>("f:direct").first;
    BOOST_CHECK_NO_THROW(QC::frames_from_vectors(m, f.k0, direct)); // the vectors as they are
    auto unit_vector = [](const K::Vector_3& v) { // v / |v| without overflow or underflow
      const double m = (std::max)({std::abs(v.x()), std::abs(v.y()), std::abs(v.z())});
      const K::Vector_3 w(v.x() / m, v.y() / m, v.z() / m);
      return w / std::sqrt(w.squared_length());
    };
    double worst = 0;
    for(auto fd : faces(m))
      worst = (std::max)(worst, (unit_vector(direct[fd].k0) - unit_vector(frames[fd].k0)).squared_length());
    BOOST_CHECK_SMALL(worst, unit < 1e-300 ? 1e-18 : 1e-24);
    m.remove_property_map(direct);
    QC::scale_to_longest_unit(f);
    double longest = 0;
    for(auto fd : faces(m))
    {
      const double l = std::sqrt(f.k0[std::size_t(fd)].squared_length());
      longest = (std::max)(longest, l);
      BOOST_CHECK_CLOSE(l, std::sqrt(frames[fd].k0.squared_length()) * (std::size_t(fd) % 2 ? 1 : 0.5),
                        unit < 1e-300 ? 1e-6 : 1e-12);
    }
    BOOST_CHECK_CLOSE(longest, 1.0, 1e-12);
  }
  BOOST_CHECK_EQUAL(error_of([] { QC::read_frame_field<K::Vector_3>("/no/such/file"); }),
                    "cannot open the field file '/no/such/file'");
}

BOOST_AUTO_TEST_CASE(reading_meshes_names_what_is_wrong)
{
  Mesh m;
  QC::make_icosphere(m, 1);
  const std::size_t n = num_faces(m);
  BOOST_CHECK_NE(error_of([&] { QC::read_triangle_mesh(data_path("bamboo_pen_quads.off"), m); }).find("face 0 of"),
                 std::string::npos);
  BOOST_CHECK_NE(error_of([&] { QC::read_triangle_mesh(data_path("missing.off"), m); }).find("cannot open"),
                 std::string::npos);
  BOOST_CHECK_NE(error_of([&] { QC::read_triangle_mesh(data_path("bad_field.txt"), m); }).find("cannot read"),
                 std::string::npos);
  BOOST_CHECK_EQUAL(num_faces(m), n); // unchanged on failure
  QC::read_triangle_mesh(data_path("torus.off"), m);
  BOOST_CHECK_EQUAL(num_faces(m), 4608u);
}

namespace {

// Writes `text` (bytes as given: CRLF and binary survive) to a file in the temporary folder.
std::string temporary_file(const std::string& name, const std::string& text)
{
  const std::string path = (std::filesystem::temp_directory_path() / ("quad_cover_io_" + name)).string();
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// The octahedron of test/data/bad/, as lines "x y z" and "3 i j k" (0-based indices).
const char* const octa_vertices[] = {"1 0 0", "-1 0 0", "0 1 0", "0 -1 0", "0 0 1", "0 0 -1"};
const int octa_faces[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};

// Same vertex points and the same face cycles, in the same order.
bool same_mesh(const Mesh& a, const Mesh& b)
{
  if(num_vertices(a) != num_vertices(b) || num_faces(a) != num_faces(b)) return false;
  for(auto v : vertices(a))
    if(a.point(v) != b.point(v)) return false;
  for(auto f : faces(a))
  {
    std::vector<vertex_descriptor> ca, cb;
    for(auto v : vertices_around_face(halfedge(f, a), a)) ca.push_back(v);
    for(auto v : vertices_around_face(halfedge(f, b), b)) cb.push_back(v);
    if(ca != cb) return false;
  }
  return true;
}

} // namespace

BOOST_AUTO_TEST_CASE(malformed_mesh_files_name_the_line)
{
  // test/data/bad/ and its README: the file and the fragment of the expected message
  const std::pair<const char*, const char*> bad[] = {
    {"coord_letters.off", "line 8: '-1abc' is not a number"},
    {"huge_count_1e8f.off", "line 2: the header declares 100000000 faces, but the file (65 bytes) can hold at most 3"},
    {"huge_count_1e9f.off", "line 2: the header declares 1000000000 faces, but the file (122 bytes) can hold at most 10"},
    {"huge_polygon_2e9.off", "line 9: a polygon of 2000000000 corners, but the line has 3 numbers"},
    {"huge_polygon_neg.off", "line 9: the polygon size '-3' is not a positive integer"},
    {"huge_polygon_size.off", "line 9: a polygon of 1000000000000 corners"},
    {"index_float.off", "line 16: the vertex index '5.5' is not an integer"},
    {"more_faces_than_declared.off", "line 16: more faces than the header declares (7)"},
    {"obj_index_huge.obj", "line 14: vertex index 99999999999999999999999 out of range"},
    {"ply_property_before_element.ply", "line 3: property before any element"},
    {"ply_typo_element.ply", "line 3: 'elemnt' is not a PLY header line"},
    {"plymut_m0022.ply", "line 2: expected 'format ascii|binary_little_endian|binary_big_endian 1.0'"},
  };
  Mesh m;
  QC::make_icosphere(m, 1);
  const std::size_t n = num_faces(m);
  for(const auto& b : bad)
  {
    const std::string path = data_path(std::string("bad/") + b.first);
    const std::string what = error_of([&] { QC::read_triangle_mesh(path, m); });
    BOOST_CHECK_MESSAGE(what.find(path + ", " + b.second) != std::string::npos,
                        b.first << ": message '" << what << "' lacks '" << b.second << "'");
  }
  BOOST_CHECK_EQUAL(num_faces(m), n); // unchanged on failure

  std::string vertices, faces, obj;
  for(const char* v : octa_vertices) vertices += std::string(v) + "\n";
  for(const auto& f : octa_faces)
    faces += "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) + "\n";
  // truncated: the last face line is missing (long coordinates pass the size check)
  std::string long_vertices;
  for(const char* v : octa_vertices) long_vertices += std::string(v) + " # 0.000000000000000000000000000\n";
  const std::string truncated = "OFF\n6 8 0\n" + long_vertices + faces.substr(0, faces.size() - 8);
  BOOST_CHECK_NE(error_of([&] { QC::read_triangle_mesh(temporary_file("truncated.off", truncated), m); })
                   .find("line 15: the file ends after 7 of the 8 faces the header declares"), std::string::npos);
  std::string garbage;
  for(int i = 0; i < 1024; ++i) garbage += char((i * 37) & 255);
  BOOST_CHECK_NE(error_of([&] { QC::read_triangle_mesh(temporary_file("garbage.off", garbage), m); })
                   .find("line 1: '\\x00%J"), std::string::npos);
  BOOST_CHECK_NE(error_of([&] { QC::read_triangle_mesh(temporary_file("garbage.obj", garbage), m); })
                   .find("line 1: '\\x00%J"), std::string::npos);
  BOOST_CHECK_NE(error_of([&] { QC::read_triangle_mesh(temporary_file("garbage.ply", garbage), m); })
                   .find("line 1: expected 'ply'"), std::string::npos);
  BOOST_CHECK_NE(error_of([&] { QC::read_triangle_mesh(temporary_file("index.off", "OFF\n6 8 0\n" + vertices + "3 0 1 6\n" + faces), m); })
                   .find("line 9: vertex index 6 out of range (the file has 6 vertices)"), std::string::npos);
  BOOST_CHECK_EQUAL(num_faces(m), n);

  // valid files: plain, CRLF with comments and blank lines, OBJ with i/j/k and negative indices
  Mesh plain, crlf, commented, from_obj;
  QC::read_triangle_mesh(temporary_file("plain.off", "OFF\n6 8 0\n" + vertices + faces), plain);
  BOOST_CHECK_EQUAL(num_faces(plain), 8u);
  std::string crlf_text = "OFF\n6 8 0\n" + vertices + faces;
  for(std::size_t i = crlf_text.find('\n'); i != std::string::npos; i = crlf_text.find('\n', i + 2))
    crlf_text.replace(i, 1, "\r\n");
  QC::read_triangle_mesh(temporary_file("crlf.off", crlf_text), crlf);
  BOOST_CHECK(same_mesh(plain, crlf));
  QC::read_triangle_mesh(temporary_file("commented.off", "# an octahedron\nOFF # header\n\n6 8 0\n# vertices\n" + vertices +
                                                           "\n# faces\n" + faces + "# end\n"), commented);
  BOOST_CHECK(same_mesh(plain, commented));
  obj = "# octahedron\r\nv 1 0 0\r\nv -1 0 0\r\nv 0 1 0\r\nvt 0 0\nvn 0 0 1\ng part\nv 0 -1 0\nv 0 0 1\nv 0 0 -1\n";
  for(std::size_t i = 0; i < 8; ++i)
  {
    const int* f = octa_faces[i];
    if(i == 0) obj += "f 1/1/1 3/1/1 5/1/1\n";
    else if(i < 4) obj += "f " + std::to_string(f[0] + 1) + "//1 " + std::to_string(f[1] + 1) + "/1 " +
                          std::to_string(f[2] + 1) + "\n";
    else obj += "f " + std::to_string(f[0] - 6) + " " + std::to_string(f[1] - 6) + " " + std::to_string(f[2] - 6) + "\n";
  }
  QC::read_triangle_mesh(temporary_file("octa.obj", obj), from_obj);
  BOOST_CHECK(same_mesh(plain, from_obj));
  // OFF BINARY (Geomview's format: big-endian int32 and float32, a color count per face), and its faults
  {
    std::string binary = "OFF BINARY\n";
    auto put = [&binary](std::uint32_t u) { for(int k = 3; k >= 0; --k) binary += char((u >> (8 * k)) & 255); };
    put(6); put(8); put(0);
    for(const char* v : octa_vertices)
    {
      std::istringstream in(v);
      for(int i = 0; i < 3; ++i)
      {
        float x = 0;
        in >> x;
        std::uint32_t u = 0;
        std::memcpy(&u, &x, 4);
        put(u);
      }
    }
    for(const auto& f : octa_faces)
    {
      put(3); put(std::uint32_t(f[0])); put(std::uint32_t(f[1])); put(std::uint32_t(f[2]));
      put(0);
    }
    Mesh from_binary;
    QC::read_triangle_mesh(temporary_file("binary.off", binary), from_binary);
    BOOST_CHECK(same_mesh(plain, from_binary));
    std::string big = binary;
    big[binary.find('\n') + 4] = '\x7f'; // the vertex count's top byte
    const std::string too_big = error_of([&] { QC::read_triangle_mesh(temporary_file("big.off", big), m); });
    BOOST_CHECK_MESSAGE(too_big.find("vertices and 8 faces, but the") != std::string::npos, too_big);
    const std::string cut = error_of([&] { QC::read_triangle_mesh(temporary_file("cut.off", binary.substr(0, binary.size() - 9)), m); });
    BOOST_CHECK_MESSAGE(cut.find("byte 239: face 7 declares 3 corners, but the file ends before them") != std::string::npos, cut);
    BOOST_CHECK_NE(error_of([&] { QC::read_triangle_mesh(temporary_file("four.off", "4OFF\n1 0 0\n"), m); })
                     .find("line 1: '4OFF' files (homogeneous, n-dimensional or skeleton) are not read"), std::string::npos);
  }
  Mesh triangle_off, triangle_obj;
  QC::read_triangle_mesh(temporary_file("triangle.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), triangle_off);
  QC::read_triangle_mesh(temporary_file("triangle.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
                                                        "vn 0 0 1\nvn 0 0 1\nvn 0 0 1\nf 1/1/1 2/2/2 3/3/3\n"), triangle_obj);
  BOOST_CHECK(same_mesh(triangle_off, triangle_obj));
  BOOST_CHECK_NE(error_of([&] { QC::read_triangle_mesh(temporary_file("zero.obj", obj + "f 0 1 2\n"), m); })
                   .find("line 19: vertex index 0 out of range"), std::string::npos);
}

namespace {

// The octahedron as a binary STL file declaring `declared` triangles; the first point of
// triangle `nan_at` (if any) is at (NaN, 0, 0).
std::string binary_stl_octahedron(std::uint32_t declared, int nan_at = -1)
{
  std::string s(80, '\0');
  auto put = [&s](std::uint32_t u) { for(int k = 0; k < 4; ++k) s += char((u >> (8 * k)) & 255); };
  auto put_float = [&put](float f) { std::uint32_t u; std::memcpy(&u, &f, 4); put(u); };
  put(declared);
  for(int t = 0; t < 8; ++t)
  {
    for(int i = 0; i < 3; ++i) put_float(0); // the normal
    for(int k = 0; k < 3; ++k)
    {
      std::istringstream in(octa_vertices[octa_faces[t][k]]);
      float x[3];
      in >> x[0] >> x[1] >> x[2];
      if(t == nan_at && k == 0) x[0] = std::numeric_limits<float>::quiet_NaN();
      for(float c : x) put_float(c);
    }
    s += std::string(2, '\0');
  }
  return s;
}

// The octahedron as a PLY file (ASCII or binary little-endian) declaring `faces` faces, with
// vertex indices of the type `index_type`.
std::string ply_octahedron(bool ascii, int faces, const std::string& index_type)
{
  std::string s = std::string("ply\nformat ") + (ascii ? "ascii" : "binary_little_endian") +
                  " 1.0\nelement vertex 6\nproperty float x\nproperty float y\nproperty float z\nelement face " +
                  std::to_string(faces) + "\nproperty list uchar " + index_type + " vertex_indices\nend_header\n";
  const std::size_t bytes = QC::internal::PLY_type_size(index_type);
  for(const char* v : octa_vertices)
  {
    if(ascii) { s += std::string(v) + "\n"; continue; }
    std::istringstream in(v);
    for(int i = 0; i < 3; ++i)
    {
      float x = 0;
      in >> x;
      char b[4];
      std::memcpy(b, &x, 4);
      s.append(b, 4);
    }
  }
  for(const auto& f : octa_faces)
  {
    if(ascii) { s += "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) + "\n"; continue; }
    s += char(3);
    for(int c : f)
      for(std::size_t k = 0; k < bytes; ++k) s += char(k == 0 ? c : 0);
  }
  return s;
}

} // namespace

// Every reader accounts for every record: STL and PLY files whose header declares fewer or more
// faces than the file holds are refused naming both counts, never read with a face dropped.
// PLY indices of every integer type are read; a non-finite STL coordinate is named as such, and
// so is an isolated non-finite vertex in any format.
BOOST_AUTO_TEST_CASE(header_counts_index_types_and_non_finite_points)
{
  std::string vertices, faces;
  for(const char* v : octa_vertices) vertices += std::string(v) + "\n";
  for(const auto& f : octa_faces)
    faces += "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) + "\n";
  Mesh plain, m;
  QC::read_triangle_mesh(temporary_file("counts.off", "OFF\n6 8 0\n" + vertices + faces), plain);
  auto message = [&](const std::string& name, const std::string& text) {
    return error_of([&] { QC::read_triangle_mesh(temporary_file(name, text), m); });
  };
  auto check_message = [&](const std::string& name, const std::string& text, const std::string& expected) {
    const std::string what = message(name, text);
    BOOST_CHECK_MESSAGE(what.find(expected) != std::string::npos, name << ": '" << what << "' lacks '" << expected << "'");
    BOOST_CHECK_MESSAGE(what.find('\n') == std::string::npos, name << ": not one line");
  };
  // binary STL: the count at byte 80 against the file's size
  Mesh from_stl;
  QC::read_triangle_mesh(temporary_file("octa_binary.stl", binary_stl_octahedron(8)), from_stl);
  BOOST_CHECK_EQUAL(num_faces(from_stl), 8u);
  BOOST_CHECK_EQUAL(num_vertices(from_stl), 6u);
  check_message("fewer.stl", binary_stl_octahedron(7),
                "the binary STL header declares 7 triangles (84 + 50 x 7 = 434 bytes), but the file has 484 bytes (8 triangles)");
  check_message("more.stl", binary_stl_octahedron(9), "declares 9 triangles (84 + 50 x 9 = 534 bytes), but the file has 484 bytes");
  check_message("nan.stl", binary_stl_octahedron(8, 2), "point 0 of triangle 2 has a non-finite coordinate (NaN)");
  std::string solid_header = binary_stl_octahedron(8); // a binary header that starts with "solid", as some exporters write
  solid_header.replace(0, 12, "solid export");
  Mesh from_solid_header;
  QC::read_triangle_mesh(temporary_file("solid_header.stl", solid_header), from_solid_header);
  BOOST_CHECK_EQUAL(num_faces(from_solid_header), 8u);
  check_message("solid_header_fewer.stl", solid_header.substr(0, 80) + binary_stl_octahedron(7).substr(80),
                "as binary STL its header declares 7 triangles, 84 + 50 x 7 = 434 bytes, but the file has 484");
  // ASCII STL: every token accounted for; a NaN coordinate is named, not taken for a topology fault
  std::string stl = "solid octahedron\n";
  for(const auto& f : octa_faces)
  {
    stl += " facet normal 0 0 0\n  outer loop\n";
    for(int k : f) stl += "   vertex " + std::string(octa_vertices[k]) + "\n";
    stl += "  endloop\n endfacet\n";
  }
  Mesh from_ascii_stl;
  QC::read_triangle_mesh(temporary_file("octa_ascii.stl", stl + "endsolid octahedron\n"), from_ascii_stl);
  BOOST_CHECK_EQUAL(num_faces(from_ascii_stl), 8u);
  BOOST_CHECK_EQUAL(num_vertices(from_ascii_stl), 6u);
  check_message("after_end.stl", stl + "endsolid octahedron\n facet normal 0 0 0\n", "line 59: expected 'solid', found 'facet'");
  check_message("no_end.stl", stl, "the file ends before 'endsolid'");
  std::string nan_stl = stl;
  nan_stl.replace(nan_stl.find("vertex 0 1 0"), 12, "vertex nan 1 0");
  check_message("nan_ascii.stl", nan_stl + "endsolid\n", "line 5: the coordinate 'nan' is not finite (NaN)");
  // PLY, ASCII and binary: the same mesh with indices of any integer type; counts checked both ways
  for(bool ascii : {true, false})
  {
    for(const char* type : {"char", "uchar", "short", "ushort", "int", "uint", "int8", "uint16", "int32"})
    {
      Mesh from_ply;
      const std::string name = std::string("octa_") + type + (ascii ? "_ascii.ply" : "_binary.ply");
      BOOST_CHECK_NO_THROW(QC::read_triangle_mesh(temporary_file(name, ply_octahedron(ascii, 8, type)), from_ply));
      BOOST_CHECK_MESSAGE(same_mesh(plain, from_ply), name);
    }
    const std::string kind = ascii ? "ascii" : "binary";
    check_message("fewer_" + kind + ".ply", ply_octahedron(ascii, 7, "int"),
                  std::string("the header declares 7 'face' elements, but ") + (ascii ? "1 more line(s)" : "13 more byte(s)") +
                  " follow them");
    check_message("more_" + kind + ".ply", ply_octahedron(ascii, 9, "int"),
                  "the file ends after 8 of the 9 'face' elements the header declares");
    check_message("float_" + kind + ".ply", ply_octahedron(ascii, 8, "float"),
                  "line 8: the vertex indices of 'face' are of type 'float', which is not supported");
  }
  // an isolated vertex (in no face) at NaN or infinity: refused, named (OFF, OBJ, PLY)
  check_message("isolated_nan.off", "OFF\n7 8 0\n" + vertices + "nan 0 0\n" + faces, "vertex 6 of");
  check_message("isolated_inf.off", "OFF\n7 8 0\n" + vertices + "0 inf 0\n" + faces, "(in no face) has a non-finite coordinate");
  std::string obj = "v nan 0 0\n";
  for(const char* v : octa_vertices) obj += "v " + std::string(v) + "\n";
  for(const auto& f : octa_faces) obj += "f " + std::to_string(f[0] + 2) + " " + std::to_string(f[1] + 2) + " " + std::to_string(f[2] + 2) + "\n";
  check_message("isolated_nan.obj", obj, "vertex 0 of");
  std::string ply = ply_octahedron(true, 8, "int");
  ply.replace(ply.find("element vertex 6"), 16, "element vertex 7");
  ply.insert(ply.find("3 0 2 4"), "-inf 0 0\n");
  check_message("isolated_inf.ply", ply, "vertex 6 of");
  // paths that are no mesh files: a directory, a file whose reads fail
  const std::string dir = std::filesystem::temp_directory_path().string();
  BOOST_CHECK_NE(error_of([&] { QC::read_triangle_mesh(dir, m); }).find("is a directory"), std::string::npos);
  BOOST_CHECK_NE(error_of([&] { QC::read_frame_field<K::Vector_3>(dir); }).find("the field file '" + dir + "' is a directory"),
                 std::string::npos);
  if(std::filesystem::exists("/proc/self/mem"))
  {
    const std::string mem = std::filesystem::temp_directory_path().string() + "/quad_cover_io_mem.off";
    std::filesystem::remove(mem);
    std::filesystem::create_symlink("/proc/self/mem", mem);
    BOOST_CHECK_NE(error_of([&] { QC::read_triangle_mesh(mem, m); }).find("a read failed"), std::string::npos);
    BOOST_CHECK_NE(error_of([&] { QC::read_frame_field<K::Vector_3>("/proc/self/mem"); }).find("cannot read the field file"),
                   std::string::npos);
  }
}

namespace {

std::vector<std::vector<std::size_t>> soup(std::initializer_list<std::array<std::size_t, 3>> faces)
{
  std::vector<std::vector<std::size_t>> out;
  for(const auto& f : faces) out.push_back({f[0], f[1], f[2]});
  return out;
}

// The octahedron's points and faces (consistently oriented, outward).
const std::vector<K::Point_3> octahedron_points = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
std::vector<std::vector<std::size_t>> octahedron_faces()
{
  return soup({{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}});
}

} // namespace

// The strict reader names the first fault of each kind and counts the others, and says the
// repair would remove it; every message of this kind is one line.
BOOST_AUTO_TEST_CASE(non_manifold_files_name_the_element)
{
  auto message_of = [](const std::vector<K::Point_3>& P, const std::vector<std::vector<std::size_t>>& F) {
    std::ostringstream off;
    off << "OFF\n" << P.size() << ' ' << F.size() << " 0\n";
    for(const auto& p : P) off << p << '\n';
    for(const auto& f : F) off << "3 " << f[0] << ' ' << f[1] << ' ' << f[2] << '\n';
    const std::string path = temporary_file("fault.off", off.str());
    Mesh m;
    try { QC::read_triangle_mesh(path, m); }
    catch(const QC::Invalid_input& e)
    {
      BOOST_CHECK(e.repairable());
      BOOST_CHECK(num_faces(m) == 0);
      return std::string(e.what());
    }
    return std::string();
  };
  auto F = octahedron_faces();
  std::swap(F[1][0], F[1][1]); // face 1 reversed
  BOOST_CHECK_NE(message_of(octahedron_points, F).find("faces 1 and 5 are oriented inconsistently (both use edge 1-2 in the same direction); 2 more edges between"), std::string::npos);
  // a third face on edge 0-2 (to a seventh point)
  auto P = octahedron_points;
  P.push_back({0.5, 0.5, 3});
  F = octahedron_faces();
  F.push_back({0, 2, 6});
  BOOST_CHECK_NE(message_of(P, F).find("edge 0-2 is non-manifold (it is in 3 faces: 0, 4, 8)"), std::string::npos);
  // two octahedra sharing vertex 0 and vertex 1 (two bow ties)
  P = octahedron_points;
  F = octahedron_faces();
  for(const auto& p : octahedron_points) P.push_back(p + K::Vector_3(2, 0, 0));
  for(auto f : octahedron_faces())
  {
    for(auto& v : f) v = v == 1 ? 0 : v + 6; // the second one's vertex 1 is the first one's 0
    F.push_back(f);
  }
  BOOST_CHECK_NE(message_of(P, F).find("vertex 0 is non-manifold (its faces form 2 fans)"), std::string::npos);
}

BOOST_AUTO_TEST_CASE(repair_of_soups)
{
  // a clean soup comes out unchanged, every vertex at its own point
  {
    Mesh m;
    const auto R = QC::repair_polygon_soup_into_triangle_mesh(octahedron_points, octahedron_faces(), m);
    BOOST_CHECK(!R.changed());
    BOOST_CHECK_EQUAL(num_vertices(m), 6u);
    BOOST_CHECK_EQUAL(num_faces(m), 8u);
    for(auto v : vertices(m)) BOOST_CHECK_EQUAL(R.input_point[std::size_t(v)], std::size_t(v));
  }
  // every fault at once: a duplicate point used by a face, a face reversed, a face repeated, a
  // face with a repeated corner, a quad, an unused point, a non-manifold edge
  {
    auto P = octahedron_points;
    P.push_back({0, 0, 1});     // 6: a copy of point 4
    P.push_back({7, 7, 7});     // 7: unused
    P.push_back({0.5, 0.5, 3}); // 8: a fin on edge 0-2
    auto F = octahedron_faces();
    F[1] = {2, 1, 6};           // uses the copy of 4
    std::swap(F[2][0], F[2][1]); // reversed
    F.push_back({0, 2, 4});     // repeated
    F.push_back({3, 3, 5});     // repeated corner: degenerate
    F.push_back({0, 2, 8});     // non-manifold edge 0-2
    Mesh m;
    const auto R = QC::repair_polygon_soup_into_triangle_mesh(P, F, m);
    BOOST_CHECK_EQUAL(R.input_points, 9u);
    BOOST_CHECK_EQUAL(R.duplicate_points_merged, 1u);
    BOOST_CHECK_EQUAL(R.degenerate_polygons_removed, 1u);
    BOOST_CHECK_EQUAL(R.duplicate_polygons_removed, 1u);
    BOOST_CHECK_EQUAL(R.isolated_points_removed, 1u);
    BOOST_CHECK_EQUAL(R.non_manifold_edges, 1u);
    BOOST_CHECK_GE(R.polygons_reoriented, 1u);
    BOOST_CHECK(CGAL::is_valid_polygon_mesh(m));
    for(auto f : faces(m)) BOOST_CHECK(CGAL::is_triangle(halfedge(f, m), m));
    for(auto v : vertices(m))
    {
      const std::size_t p = R.input_point[std::size_t(v)];
      BOOST_REQUIRE(p != QC::Mesh_repair_report::none);
      BOOST_CHECK(P[p] == m.point(v));
    }
    auto frames = frame_map(m);
    BOOST_CHECK_NO_THROW(QC::rotation_frame_field(m, QC::Axis::z, frames)); // the mesh checks pass
  }
  // a polygon pinched at a corner (through it twice, not in a row): split into its loops
  {
    auto F = octahedron_faces();
    const auto a = F[0], b = F[1]; // {0, 2, 4} and {2, 1, 4}, which share the edge 2-4
    F.erase(F.begin(), F.begin() + 2);
    F.push_back({a[0], a[1], a[2], b[1], b[2]}); // 0 2 4 1 4: through corner 4 twice
    Mesh m;
    const auto R = QC::repair_polygon_soup_into_triangle_mesh(octahedron_points, F, m);
    BOOST_CHECK_EQUAL(R.pinched_polygons_split, 1u);
    BOOST_CHECK(CGAL::is_valid_polygon_mesh(m));
    BOOST_CHECK(CGAL::is_triangle_mesh(m));
  }
  // non-finite points used by a face cannot be repaired; unused ones are dropped
  {
    auto P = octahedron_points;
    P.push_back({std::numeric_limits<double>::quiet_NaN(), 0, 0});
    Mesh m;
    BOOST_CHECK_EQUAL(QC::repair_polygon_soup_into_triangle_mesh(P, octahedron_faces(), m).isolated_points_removed, 1u);
    auto F = octahedron_faces();
    F.push_back({0, 2, 6});
    Mesh n;
    BOOST_CHECK_NE(error_of([&] { QC::repair_polygon_soup_into_triangle_mesh(P, F, n); }).find("point 6 (used by face 8) has a non-finite coordinate"),
                   std::string::npos);
    BOOST_CHECK(num_faces(n) == 0);
  }
}

// The dirty meshes of the test data: the report's counts are the files' faults, and the
// repaired meshes parameterize with no flip and Σ ind = χ.
BOOST_AUTO_TEST_CASE(repair_of_dirty_files)
{
  Mesh strict;
  const std::string capsule = error_of([&] { QC::read_triangle_mesh(data_path("capsule.off"), strict); });
  const std::string quads = error_of([&] { QC::read_triangle_mesh(data_path("bamboo_pen_quads.off"), strict); });
  BOOST_CHECK_NE(quads.find("is not a triangle (4 corners); 1159 more faces are not triangles"), std::string::npos);

  Mesh c;
  const auto R = QC::read_and_repair_triangle_mesh(data_path("capsule.off"), c);
  BOOST_CHECK_EQUAL(R.duplicate_points_merged, 250u);      // the unwelded seam and the two poles
  BOOST_CHECK_EQUAL(R.degenerate_polygons_removed, 200u);  // the zero-area triangles at the poles
  BOOST_CHECK_EQUAL(R.degenerate_faces_removed, 0u);
  BOOST_CHECK_EQUAL(num_faces(c), 10000u);
  BOOST_CHECK_EQUAL(euler_characteristic(c), 2);
  BOOST_CHECK(CGAL::is_closed(c));

  Mesh q;
  const auto Q = QC::read_and_repair_triangle_mesh(data_path("bamboo_pen_quads.off"), q);
  BOOST_CHECK_EQUAL(Q.polygons_triangulated, 1160u);
  BOOST_CHECK_EQUAL(num_faces(q), 2320u);
  BOOST_CHECK_EQUAL(euler_characteristic(q), -14); // genus 8

  for(Mesh* m : {&c, &q})
  {
    auto frames = frame_map(*m);
    QC::height_frame_field(*m, QC::Axis::z, frames);
    auto uv = m->add_property_map<halfedge_descriptor, K::Point_2>("h:uv").first;
    const auto r = QC::parameterize_with_quad_stars(*m, frames, uv, QC::parameters::symmetry_order(1));
    BOOST_CHECK_EQUAL(r.parameterization.flipped_faces, 0u);
    BOOST_CHECK(r.check.ok());
    for(const auto& s : r.parameterization.index_sums) BOOST_CHECK(s.holds());
  }
}

// Coordinates are normalized inside (internal/normalized_points.h): the same mesh at any scale
// and position gives the same fields, singularities, flips and map. Scaling by a power of two is
// exact, so the maps are the same up to the solver's rounding (fandisk, whose flat regions make the fields
// sensitive to any rounding); scalings like 1e-30 and translations by 1e8 round the input, and
// on a mesh without flat regions (spot) give the same singularities and flips.
BOOST_AUTO_TEST_CASE(results_do_not_depend_on_scale_and_position)
{
  struct Run { std::vector<std::pair<std::size_t, int>> singular; std::size_t flips; double first_pass, energy, density; std::vector<K::Point_2> uv; };
  auto run = [](Mesh m, const std::string& field) {
    auto frames = frame_map(m);
    int order = 4;
    if(field == "curvature") QC::curvature_frame_field(m, frames);
    else order = QC::height_frame_field(m, QC::Axis::y, frames).symmetry_order;
    auto uv = m.add_property_map<halfedge_descriptor, K::Point_2>("h:uv").first;
    const auto r = QC::parameterize_with_quad_stars(m, frames, uv, QC::parameters::symmetry_order(order));
    Run out{{}, r.parameterization.flipped_faces, r.parameterization.energy_first_pass, r.parameterization.energy, r.parameterization.density, {}};
    for(const auto& s : r.parameterization.singularities) out.singular.emplace_back(std::size_t(s.vertex), s.quarter_index);
    for(const auto& s : r.stars) out.singular.emplace_back(s.vertex, 4 * s.index);
    std::sort(out.singular.begin(), out.singular.end());
    for(auto h : halfedges(m)) out.uv.push_back(uv[h]);
    return out;
  };
  struct Change { const char* name; double scale; K::Vector_3 shift; };
  for(const char* name : {"fandisk.off", "spot.off"})
  {
    const Mesh original = read_mesh(name);
    const bool exact = std::string(name) == "fandisk.off";
    const std::vector<Change> changes = exact ? std::vector<Change>{{"x 2^-70", std::ldexp(1.0, -70), {0, 0, 0}}, {"x 2^90", std::ldexp(1.0, 90), {0, 0, 0}}}
                                              : std::vector<Change>{{"x 1e-30", 1e-30, {0, 0, 0}}, {"x 1e30", 1e30, {0, 0, 0}},
                                                                    {"x 1e80", 1e80, {0, 0, 0}}, {"+ 1e8", 1.0, {1e8, -1e8, 1e8}}};
    for(const std::string field : {"curvature", "height"})
    {
      const Run base = run(original, field);
      for(const Change& c : changes)
      {
        Mesh m = original;
        for(auto v : vertices(m)) m.point(v) = CGAL::ORIGIN + c.scale * (m.point(v) - CGAL::ORIGIN) + c.shift;
        const Run r = run(m, field);
        BOOST_TEST_CONTEXT(name << " " << field << " " << c.name)
        {
          BOOST_CHECK(r.singular == base.singular);
          BOOST_CHECK_EQUAL(r.flips, base.flips);
          // the first pass is continuous in the input; rounding to integer gaps is not (a gap
          // near a half-integer may round the other way), so the rounded energy is only close
          BOOST_CHECK_CLOSE(r.first_pass, base.first_pass, exact ? 1e-9 : 1e-4); // percent
          BOOST_CHECK_CLOSE(r.energy, base.energy, exact ? 1e-9 : 5.0);
          BOOST_CHECK_CLOSE(r.density * c.scale, base.density, exact ? 1e-12 : 1e-6); // the same number of grid cells
          if(exact && r.uv.size() == base.uv.size()) // the same to the sparse solver's rounding (its order may vary)
          {
            double d = 0;
            for(std::size_t i = 0; i < r.uv.size(); ++i) d = (std::max)(d, std::sqrt((r.uv[i] - base.uv[i]).squared_length()));
            BOOST_CHECK_SMALL(d, 1e-9);
          }
        }
      }
    }
  }
}
