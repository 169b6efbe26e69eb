// SPDX-License-Identifier: GPL-3.0-or-later
// Singularities of positive integral index: cut open, solve, degenerate quad stars (DESIGN §4).
#define BOOST_TEST_MODULE quad_cover_quad_stars
#include "test_util.h"

#include <cmath>
#include <map>
#include <set>

using UV = Mesh::Property_map<halfedge_descriptor, K::Point_2>;
using Star_report = QC::Quad_star_parameterization_report<vertex_descriptor, halfedge_descriptor>;

namespace {

UV uv_map(Mesh& m) { return m.add_property_map<halfedge_descriptor, K::Point_2>("h:uv", K::Point_2(0, 0)).first; }

// The planar grid [-1, 1]² with n cells per side, all diagonals alike (interior valence 6).
Mesh make_grid(std::size_t n)
{
  Mesh m;
  std::vector<vertex_descriptor> v;
  for(std::size_t j = 0; j <= n; ++j)
    for(std::size_t i = 0; i <= n; ++i) v.push_back(m.add_vertex(K::Point_3(-1 + 2.0 * i / n, -1 + 2.0 * j / n, 0)));
  auto at = [&](std::size_t i, std::size_t j) { return v[j * (n + 1) + i]; };
  for(std::size_t j = 0; j < n; ++j)
    for(std::size_t i = 0; i < n; ++i)
    {
      m.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      m.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return m;
}

// Per-face gradient of a corner-valued function on a triangle of the output.
K::Vector_3 gradient(const Mesh& m, face_descriptor f, const UV& uv, int c)
{
  const halfedge_descriptor h = halfedge(f, m);
  const halfedge_descriptor hs[3] = {h, next(h, m), prev(h, m)};
  const K::Point_3 p[3] = {m.point(target(hs[0], m)), m.point(target(hs[1], m)), m.point(target(hs[2], m))};
  const K::Vector_3 n = CGAL::cross_product(p[1] - p[0], p[2] - p[0]);
  const double a2 = std::sqrt(n.squared_length());
  K::Vector_3 g(0, 0, 0);
  for(int i = 0; i < 3; ++i)
  {
    const K::Vector_3 e = p[(i + 2) % 3] - p[(i + 1) % 3]; // edge opposite vertex i, counter-clockwise
    const double value = c == 0 ? uv[hs[i]].x() : uv[hs[i]].y();
    g = g + value * CGAL::cross_product(n / a2, e) / a2;
  }
  return g;
}

double area(const Mesh& m, face_descriptor f)
{
  const halfedge_descriptor h = halfedge(f, m);
  return std::sqrt(K::Triangle_3(m.point(source(h, m)), m.point(target(h, m)), m.point(target(next(h, m), m))).squared_area());
}

bool is_tri(const Mesh& m, face_descriptor f) { return CGAL::halfedges_around_face(halfedge(f, m), m).size() == 3; }

std::size_t count_positive(const std::vector<QC::Singularity<vertex_descriptor>>& s)
{
  std::size_t n = 0;
  for(const auto& x : s) n += x.kind() == QC::Singularity_class::positive_integer;
  return n;
}

bool integral(const std::array<double, 2>& d) { return std::abs(d[0] - std::round(d[0])) < 1e-9 && std::abs(d[1] - std::round(d[1])) < 1e-9; }

// What every resolved output must satisfy.
void check_resolved(const Mesh& out, const Star_report& r, std::size_t stars)
{
  BOOST_CHECK_EQUAL(r.stars.size(), stars);
  BOOST_CHECK_EQUAL(r.check.stars, stars);
  BOOST_CHECK_MESSAGE(r.check.ok(), (r.check.failures.empty() ? std::string() : r.check.failures[0].message));
  BOOST_CHECK_EQUAL(count_positive(r.parameterization.singularities), 0u);
  BOOST_CHECK_LT(r.parameterization.seam_max_error, 1e-9);
  for(const auto& P : r.parameterization.cut_paths) BOOST_CHECK(integral(P.gap));
  for(const auto& s : r.stars)
  {
    BOOST_CHECK_EQUAL(s.monodromy_rotation, 0);
    BOOST_CHECK_MESSAGE(integral(s.period), "period " << s.period[0] << ' ' << s.period[1]);
  }
  std::size_t quads = 0, valence = 0;
  for(auto f : faces(out)) quads += !is_tri(out, f);
  for(const auto& s : r.stars) valence += s.valence;
  BOOST_CHECK_EQUAL(quads, valence);
}

struct Sphere
{
  Mesh m;
  Mesh::Property_map<face_descriptor, Frame> frames;
  Sphere(int subdivisions)
  {
    QC::make_icosphere(m, subdivisions);
    frames = frame_map(m);
    QC::height_frame_field(m, QC::Axis::z, frames);
  }
};

// Area-weighted mean of |∇v| / |∇u| over the triangles of `out`.
double gradient_ratio(const Mesh& out, const UV& uv)
{
  double a = 0, gu = 0, gv = 0;
  for(auto f : faces(out))
    if(is_tri(out, f))
    {
      const double A = area(out, f);
      a += A;
      gu += A * std::sqrt(gradient(out, f, uv, 0).squared_length());
      gv += A * std::sqrt(gradient(out, f, uv, 1).squared_length());
    }
  return gv / gu;
}

} // namespace

// Paper fig. 1 and DESIGN §4: classic QuadCover cannot follow the radial field of the height
// function (∇v ≈ 0); with the poles as quad stars, v is the longitude k·φ with k as in the
// closed form, and its period 2πk is rounded to an integer.
BOOST_AUTO_TEST_CASE(sphere_height_field_classic_and_extended)
{
  Sphere S(4);
  const std::size_t faces_in = num_faces(S.m);
  {
    Mesh m = S.m;
    UV uv = uv_map(m);
    const Star_report r = QC::parameterize_with_quad_stars(m, S.frames, uv,
      QC::parameters::combine(QC::parameters::symmetry_order(1), QC::parameters::positive_index_stars(false)));
    BOOST_CHECK_EQUAL(r.stars.size(), 0u);
    BOOST_CHECK_EQUAL(count_positive(r.parameterization.singularities), 2u);
    BOOST_CHECK_EQUAL(num_faces(m), faces_in);
    const double ratio = gradient_ratio(m, uv);
    BOOST_TEST_MESSAGE("classic |grad v| / |grad u| = " << ratio);
    BOOST_CHECK_LT(ratio, 0.1);
  }
  // Extended, before rounding: k against the closed form.
  Mesh out;
  UV uv = uv_map(out);
  const Star_report r = QC::parameterize_with_quad_stars_into(S.m, S.frames, out, uv,
    QC::parameters::combine(QC::parameters::symmetry_order(1), QC::parameters::rounding(QC::Rounding::none)));
  BOOST_REQUIRE_EQUAL(r.stars.size(), 2u);
  BOOST_CHECK(r.check.ok());
  const double s = r.parameterization.density;
  double k_num = 0, k_den = 0, a = 0, k_measured = 0;
  for(auto f : faces(out))
    if(is_tri(out, f))
    {
      const auto h = halfedge(f, out);
      const K::Point_3 c = CGAL::centroid(out.point(source(h, out)), out.point(target(h, out)), out.point(target(next(h, out), out)));
      const double rho = std::sqrt(c.x() * c.x() + c.y() * c.y());
      const K::Vector_3 e_phi(-c.y() / rho, c.x() / rho, 0);
      const double A = area(out, f);
      k_num += A / rho;
      k_den += A / (rho * rho);
      k_measured += A * (gradient(out, f, uv, 1) * e_phi) * rho;
      a += A;
    }
  const double k_closed = s * k_num / k_den;
  k_measured = std::abs(k_measured / a);
  BOOST_TEST_MESSAGE("k measured " << k_measured << ", closed form " << k_closed << ", ratio " << gradient_ratio(out, uv));
  BOOST_CHECK_CLOSE(k_measured, k_closed, 5.0); // percent
  BOOST_CHECK_GT(gradient_ratio(out, uv), 0.5);
  for(const auto& st : r.stars) BOOST_CHECK_CLOSE(std::abs(st.period[1]), 2 * CGAL_PI * k_closed, 5.0);

  // Extended and rounded: the full set of guarantees.
  Mesh out2;
  UV uv2 = uv_map(out2);
  const Star_report r2 = QC::parameterize_with_quad_stars_into(S.m, S.frames, out2, uv2, QC::parameters::symmetry_order(1));
  check_resolved(out2, r2, 2);
  BOOST_CHECK(r2.parameterization.singularities.empty()); // no cone left
  BOOST_CHECK_EQUAL(r2.parameterization.flipped_faces, 0u);
  for(std::size_t i = 0; i < 2; ++i) // the period 2πk rounded to an integer
  {
    BOOST_CHECK_EQUAL(r2.stars[i].index, 1);
    BOOST_CHECK_EQUAL(r2.stars[i].period[0], 0.0);
    BOOST_CHECK_LE(std::abs(r2.stars[i].period[1] - r.stars[i].period[1]), 1.0);
  }
  BOOST_CHECK_GE(r2.parameterization.energy, r.parameterization.energy_first_pass * (1 - 1e-12));
}

// Paper fig. 10 left: both extrema resolved, the saddles need nothing special, border handled.
BOOST_AUTO_TEST_CASE(sin_cos_graph)
{
  Mesh m;
  QC::make_sin_cos_graph(m, 16);
  auto frames = frame_map(m);
  QC::height_frame_field(m, QC::Axis::z, frames);
  Mesh out;
  UV uv = uv_map(out);
  const Star_report r = QC::parameterize_with_quad_stars_into(m, frames, out, uv, QC::parameters::symmetry_order(1));
  check_resolved(out, r, 2);
  std::size_t saddles = 0;
  for(const auto& s : r.parameterization.singularities) saddles += s.kind() == QC::Singularity_class::negative_integer;
  BOOST_CHECK_EQUAL(saddles, 2u);
  BOOST_CHECK_EQUAL(r.parameterization.flipped_faces, 0u);
}

// Paper fig. 10 right, with a genus-3 mesh: Σ ind = −4 and every +1 star resolved.
BOOST_AUTO_TEST_CASE(genus_three_height_field)
{
  Mesh m = read_mesh("3holes.off");
  auto frames = frame_map(m);
  QC::height_frame_field(m, QC::Axis::y, frames);
  const Analysis a = analyze(m, 1);
  BOOST_CHECK_EQUAL(a.index_sum_quarters, -16);
  std::size_t positive = count_positive(a.singularities);
  BOOST_CHECK_GE(positive, 2u);
  UV uv = uv_map(m);
  const Star_report r = QC::parameterize_with_quad_stars(m, frames, uv, QC::parameters::symmetry_order(1));
  check_resolved(m, r, positive);
  long sum = 0;
  for(const auto& s : r.stars) sum += 4 * s.index;
  for(const auto& s : r.parameterization.singularities) sum += s.quarter_index;
  BOOST_CHECK_EQUAL(sum, -16);
  BOOST_TEST_MESSAGE("genus 3: " << r.stars.size() << " stars, flipped " << r.parameterization.flipped_faces);
}

// Index +2 by the same method: K0 at angle 2φ around the centre of a planar grid (the direction
// field of z²). No orientation-preserving map follows such a field (its least-squares map turns
// the wrong way round the centre), so the star is built and checked, and the checker reports
// exactly the texture quads that are not convex, nothing else.
BOOST_AUTO_TEST_CASE(index_two)
{
  Mesh m = make_grid(20);
  auto frames = frame_map(m);
  for(auto f : faces(m))
  {
    const auto h = halfedge(f, m);
    const K::Point_3 c = CGAL::centroid(m.point(source(h, m)), m.point(target(h, m)), m.point(target(next(h, m), m)));
    const double phi = std::atan2(c.y(), c.x());
    frames[f] = Frame{K::Vector_3(std::cos(2 * phi), std::sin(2 * phi), 0), K::Vector_3(-std::sin(2 * phi), std::cos(2 * phi), 0), 1}; // a vector field: N = 1
  }
  Mesh out;
  UV uv = uv_map(out);
  const Star_report r = QC::parameterize_with_quad_stars_into(m, frames, out, uv, QC::parameters::symmetry_order(1));
  BOOST_REQUIRE_EQUAL(r.stars.size(), 1u);
  BOOST_CHECK_EQUAL(r.stars[0].index, 2);
  BOOST_CHECK_EQUAL(r.stars[0].valence, 6u);
  BOOST_CHECK_EQUAL(r.stars[0].monodromy_rotation, 0);
  BOOST_CHECK(integral(r.stars[0].period));
  BOOST_CHECK_EQUAL(count_positive(r.parameterization.singularities), 0u);
  BOOST_CHECK_LT(r.parameterization.seam_max_error, 1e-9);
  BOOST_CHECK_EQUAL(r.check.stars, 1u);
  BOOST_CHECK_EQUAL(r.check.quads, 6u);
  for(const auto& f : r.check.failures) BOOST_CHECK(f.defect == QC::Quad_star_defect::texture_not_convex);
  // the checker's verdict agrees with an independent orientation test of each texture quad
  std::size_t not_convex = 0;
  for(auto f : faces(out))
    if(!is_tri(out, f))
    {
      std::vector<K::Point_2> t;
      for(auto h : CGAL::halfedges_around_face(halfedge(f, out), out)) t.push_back(uv[h]);
      bool ok = true;
      for(int c = 0; c < 4; ++c) ok = ok && CGAL::orientation(t[c], t[(c + 1) % 4], t[(c + 2) % 4]) == CGAL::LEFT_TURN;
      not_convex += !ok;
    }
  BOOST_CHECK_EQUAL(r.check.failures.size(), not_convex);
  BOOST_TEST_MESSAGE("index 2: " << not_convex << " non-convex quads, " << r.parameterization.flipped_faces << " flipped triangles");
}

namespace {

// A copy of `m` whose single star has been broken by `breaker`, checked.
template <class Breaker>
QC::Quad_star_check_report broken(const Mesh& m, const UV& uv, Breaker breaker)
{
  Mesh b = m;
  UV buv = b.property_map<halfedge_descriptor, K::Point_2>("h:uv").first;
  halfedge_descriptor inner; // q_{k+1} -> q_k of some quad
  for(auto h : halfedges(b))
    if(is_border(h, b)) { inner = opposite(h, b); break; }
  breaker(b, buv, inner);
  (void)uv;
  return QC::check_quad_stars(b, buv);
}

// The gradient of two sharp bumps on `m`: +1 at each centre (a maximum at `up`, a minimum at `down`).
Mesh::Property_map<face_descriptor, Frame> field_with_extrema(Mesh& m, const K::Point_3& up, const K::Point_3& down)
{
  auto frames = frame_map(m);
  auto f = m.add_property_map<vertex_descriptor, double>("v:f", 0).first;
  for(auto v : vertices(m))
    f[v] = std::exp(-CGAL::squared_distance(m.point(v), up) / 0.0025) - std::exp(-CGAL::squared_distance(m.point(v), down) / 0.0025);
  QC::frames_from_gradient(m, f, frames);
  return frames;
}

bool has(const QC::Quad_star_check_report& r, QC::Quad_star_defect d)
{
  for(const auto& f : r.failures)
    if(f.defect == d) return true;
  return false;
}

} // namespace

// DESIGN §4.5: the checker rejects hand-broken stars, each with the right reason.
BOOST_AUTO_TEST_CASE(checker_rejects_broken_stars)
{
  Sphere S(3);
  Mesh out;
  UV uv = uv_map(out);
  const Star_report r = QC::parameterize_with_quad_stars_into(S.m, S.frames, out, uv, QC::parameters::symmetry_order(1));
  BOOST_REQUIRE(r.check.ok());
  BOOST_REQUIRE_EQUAL(QC::check_quad_stars(out, uv).quads, 10u);

  const auto moved = broken(out, uv, [](Mesh& b, UV&, halfedge_descriptor h) {
    b.point(target(h, b)) = b.point(target(h, b)) + K::Vector_3(0, 0, 1e-12);
  });
  BOOST_CHECK(has(moved, QC::Quad_star_defect::q_not_at_center));
  BOOST_CHECK(!has(moved, QC::Quad_star_defect::texture_not_convex));

  const auto flipped = broken(out, uv, [](Mesh& b, UV& t, halfedge_descriptor h) {
    const halfedge_descriptor a0 = next(h, b), a1 = next(a0, b);
    std::swap(t[a0], t[a1]);
  });
  BOOST_CHECK(has(flipped, QC::Quad_star_defect::texture_not_convex));

  const auto mismatched = broken(out, uv, [](Mesh& b, UV& t, halfedge_descriptor h) {
    const halfedge_descriptor a0 = next(h, b);
    t[a0] = K::Point_2(t[a0].x() + 1e-4, t[a0].y() + 1e-4);
  });
  BOOST_REQUIRE(!mismatched.ok());
  for(const auto& f : mismatched.failures) BOOST_CHECK(f.defect == QC::Quad_star_defect::shared_edge_mismatch);

  const auto collinear = broken(out, uv, [](Mesh& b, UV&, halfedge_descriptor h) {
    const auto q = b.point(target(h, b)), a0 = b.point(target(next(h, b), b));
    b.point(target(next(next(h, b), b), b)) = q + 2 * (a0 - q);
  });
  BOOST_CHECK(has(collinear, QC::Quad_star_defect::collinear_corners));
}

namespace {

// The planar direction field at angle Σ_i sign_i · atan2(p − c_i): index sign_i at each c_i.
Mesh::Property_map<face_descriptor, Frame> field_with_indices(Mesh& m, const std::vector<std::pair<K::Point_3, int>>& centres)
{
  auto frames = frame_map(m);
  for(auto f : faces(m))
  {
    const auto h = halfedge(f, m);
    const K::Point_3 c = CGAL::centroid(m.point(source(h, m)), m.point(target(h, m)), m.point(target(next(h, m), m)));
    double a = 0;
    for(const auto& [p, sign] : centres) a += sign * std::atan2(c.y() - p.y(), c.x() - p.x());
    frames[f] = Frame{K::Vector_3(std::cos(a), std::sin(a), 0), K::Vector_3(-std::sin(a), std::cos(a), 0), 1}; // N = 1
  }
  return frames;
}

// 4 · index per vertex index, for the singular vertices only.
using Indices = std::map<std::size_t, int>;

Indices field_indices(Mesh& m, int symmetry)
{
  Indices out;
  for(const auto& s : analyze(m, symmetry).singularities) out[std::size_t(s.vertex)] = s.quarter_index;
  return out;
}

Indices solved_indices(const Star_report& r)
{
  Indices out;
  for(const auto& s : r.stars) out[std::size_t(s.vertex)] = 4 * s.index;
  for(const auto& s : r.parameterization.singularities) out[std::size_t(s.vertex)] = s.quarter_index;
  return out;
}

std::size_t vertex_at(const Mesh& m, const K::Point_3& p)
{
  for(auto v : vertices(m))
    if(CGAL::squared_distance(m.point(v), p) < 1e-18) return std::size_t(v);
  return std::size_t(-1);
}

// Solves `m` (untouched: the copying variant) and checks everything a resolved map must
// satisfy, with the field's index at every input vertex kept and Poincaré–Hopf on every
// component; returns the report.
Star_report solve_and_check(Mesh& m, std::size_t stars, const std::string& what, int symmetry = 1)
{
  Star_report r;
  BOOST_TEST_CONTEXT(what)
  {
    const Indices expected = field_indices(m, symmetry);
    const Mesh before = m;
    Mesh out;
    UV uv = uv_map(out);
    r = QC::parameterize_with_quad_stars_into(m, m.property_map<face_descriptor, Frame>("f:frame").first, out, uv,
                                              QC::parameters::symmetry_order(symmetry));
    check_resolved(out, r, stars);
    BOOST_CHECK(solved_indices(r) == expected);
    BOOST_CHECK(!r.parameterization.index_sums.empty());
    for(const auto& sum : r.parameterization.index_sums) BOOST_CHECK(sum.holds());
    BOOST_CHECK_EQUAL(r.parameterization.flipped_faces, 0u);
    BOOST_CHECK(CGAL::is_valid_polygon_mesh(out));
    BOOST_CHECK_EQUAL(num_vertices(m), num_vertices(before));
    BOOST_CHECK_EQUAL(num_faces(m), num_faces(before));
    BOOST_TEST_MESSAGE(what << ": " << r.stars.size() << " stars, " << r.refined_stars << " refined (" << r.refinement_vertices
                            << " vertices added), " << r.parameterization.flipped_faces << " flipped");
  }
  return r;
}

} // namespace

// DESIGN §4.6: stars that share a face are refined around them until each is a clean disk;
// both indices are kept and both stars resolved; the input is untouched.
BOOST_AUTO_TEST_CASE(adjacent_stars_are_refined_and_keep_their_indices)
{
  Mesh m = make_grid(20);
  field_with_extrema(m, K::Point_3(0, 0, 0), K::Point_3(0.1, 0, 0)); // joined by an edge
  const Indices f = field_indices(m, 1);
  BOOST_REQUIRE_EQUAL(f.size(), 2u);
  BOOST_REQUIRE_EQUAL(f.at(vertex_at(m, K::Point_3(0, 0, 0))), 4);
  BOOST_REQUIRE_EQUAL(f.at(vertex_at(m, K::Point_3(0.1, 0, 0))), 4);
  const Star_report r = solve_and_check(m, 2, "two +1 joined by an edge");
  BOOST_CHECK_GE(r.refined_stars, 1u);
  BOOST_CHECK_GT(r.refinement_vertices, 0u);
}

// A +1 whose ring holds a saddle (−1): the saddle stays a singularity of the map, reported at
// its input vertex, instead of becoming a border vertex of the cut-open star.
BOOST_AUTO_TEST_CASE(positive_star_with_a_saddle_on_its_ring)
{
  Mesh m = make_grid(20);
  field_with_indices(m, {{K::Point_3(0, 0, 0), 1}, {K::Point_3(0.1, 0, 0), -1}});
  const Indices f = field_indices(m, 1);
  BOOST_REQUIRE_EQUAL(f.size(), 2u);
  BOOST_REQUIRE_EQUAL(f.at(vertex_at(m, K::Point_3(0, 0, 0))), 4);
  BOOST_REQUIRE_EQUAL(f.at(vertex_at(m, K::Point_3(0.1, 0, 0))), -4);
  const Star_report r = solve_and_check(m, 1, "+1 with -1 on its ring");
  BOOST_CHECK_EQUAL(r.refined_stars, 1u);
  BOOST_REQUIRE_EQUAL(r.parameterization.singularities.size(), 1u);
  BOOST_CHECK_EQUAL(std::size_t(r.parameterization.singularities[0].vertex), vertex_at(m, K::Point_3(0.1, 0, 0)));
}

// Five bumps two grid edges apart on a gentle bowl (the gradient of Σ exp(−|p − c_i|² / σ²)
// − 0.01 |p|²): five +1 vertices with saddles between them, on each other's rings. Every star
// is refined, all resolved, the saddles kept.
BOOST_AUTO_TEST_CASE(cluster_of_five_positive_stars)
{
  Mesh m = make_grid(40);
  const double d = 0.1;
  const std::vector<K::Point_3> c{{0, 0, 0}, {d, 0, 0}, {-d, 0, 0}, {0, d, 0}, {0, -d, 0}};
  auto frames = frame_map(m);
  auto height = m.add_property_map<vertex_descriptor, double>("v:f", 0).first;
  for(auto v : vertices(m))
  {
    const K::Point_3& p = m.point(v);
    height[v] = -0.01 * (p.x() * p.x() + p.y() * p.y());
    for(const auto& q : c) height[v] += std::exp(-CGAL::squared_distance(p, q) / 0.0016);
  }
  QC::frames_from_gradient(m, height, frames);
  const Indices f = field_indices(m, 1);
  std::size_t positive = 0, saddles = 0;
  for(const auto& x : f) (x.second == 4 ? positive : saddles) += 1;
  for(const auto& p : c) BOOST_REQUIRE_EQUAL(f.count(vertex_at(m, p)) ? f.at(vertex_at(m, p)) : 0, 4);
  // the grid's diagonals add a +1/−1 pair on each side of the centre bump
  BOOST_REQUIRE_GE(saddles, 4u);
  BOOST_REQUIRE_EQUAL(positive, saddles + 1); // Σ ind = 1 inside the bowl
  const Star_report r = solve_and_check(m, positive, "cluster of five +1");
  BOOST_CHECK_EQUAL(r.refined_stars, positive);
  BOOST_CHECK_EQUAL(r.parameterization.singularities.size(), saddles);
}

// The height fields of real meshes (issue of record: sums wrong, refusals, failed checks,
// folds): every +1 resolved, every other index kept at its vertex, Poincaré–Hopf, no flip.
BOOST_AUTO_TEST_CASE(height_fields_on_real_meshes)
{
  for(const std::string name : {"3holes.off", "torus.off", "fandisk.off", "spot.off", "demosthenes_lowres.off"})
    for(const QC::Axis axis : {QC::Axis::x, QC::Axis::y, QC::Axis::z})
    {
      Mesh m = read_mesh(name);
      auto frames = frame_map(m);
      QC::height_frame_field(m, axis, frames);
      std::size_t positive = 0;
      for(const auto& x : field_indices(m, 1)) positive += x.second > 0;
      solve_and_check(m, positive, name + " height:" + "xyz"[int(axis)]);
    }
}

// The geodesic polar field (polar coordinates around a vertex) on a real mesh.
BOOST_AUTO_TEST_CASE(geodesic_polar_field_on_real_meshes)
{
  for(const std::string name : {"spot.off", "skull_lowres.off"})
  {
    Mesh m = read_mesh(name);
    auto frames = frame_map(m);
    QC::geodesic_polar_frame_field(m, *vertices(m).begin(), frames);
    std::size_t positive = 0;
    for(const auto& x : field_indices(m, 1)) positive += x.second > 0;
    BOOST_CHECK_GE(positive, 2u);
    solve_and_check(m, positive, name + " geodesic:0");
  }
}

// A star whose ring touches the border, and two stars that share a ring vertex, are refined:
// their spokes are split at the midpoints, which become the quads' outer corners.
BOOST_AUTO_TEST_CASE(stars_touching_border_or_each_other_are_refined)
{
  // (-0.9, 0) is next to the border; (0, 0) and (0.2, 0) share the ring vertex (0.1, 0)
  for(const auto& c : {std::array<K::Point_3, 2>{{K::Point_3(-0.9, 0, 0), K::Point_3(0.5, 0, 0)}},
                       std::array<K::Point_3, 2>{{K::Point_3(0, 0, 0), K::Point_3(0.2, 0, 0)}}})
  {
    Mesh m = make_grid(20);
    auto frames = field_with_extrema(m, c[0], c[1]);
    const Mesh input = m;
    std::vector<face_descriptor> input_face(faces(input).begin(), faces(input).end());
    UV uv = uv_map(m);
    auto origin = m.add_property_map<face_descriptor, std::size_t>("f:origin", 0).first;
    const Star_report r = QC::parameterize_with_quad_stars(m, frames, uv,
      QC::parameters::combine(QC::parameters::symmetry_order(1), QC::parameters::face_origin_map(origin)));
    BOOST_REQUIRE_EQUAL(r.stars.size(), 2u);
    std::size_t refined = 0, valence = 0;
    for(const auto& st : r.stars)
    {
      refined += st.refined;
      if(st.refined) valence += st.valence;
    }
    BOOST_CHECK_GE(refined, 1u);
    check_resolved(m, r, 2);
    BOOST_TEST_MESSAGE("refined stars: " << refined << ", flipped triangles " << r.parameterization.flipped_faces);
    BOOST_CHECK(CGAL::is_valid_polygon_mesh(m));
    BOOST_CHECK_EQUAL(num_faces(m), num_faces(input) + 2 * valence); // each refined petal: a quad and two triangles
    // every output face lies in the input face it comes from (midpoints up to rounding)
    for(auto f : faces(m))
    {
      const auto h = halfedge(input_face[origin[f]], input);
      const K::Point_3 a = input.point(source(h, input)), b = input.point(target(h, input)), cc = input.point(target(next(h, input), input));
      for(auto v : CGAL::vertices_around_face(halfedge(f, m), m))
        BOOST_CHECK_MESSAGE(CGAL::squared_distance(m.point(v), K::Triangle_3(a, b, cc)) < 1e-24,
                            "face " << f << " from " << origin[f] << ": " << m.point(v) << " not in " << a << " | " << b << " | " << cc);
    }
    // the copying variant builds the same faces
    Mesh out;
    UV uv2 = uv_map(out);
    const Star_report r2 = QC::parameterize_with_quad_stars_into(input, input.property_map<face_descriptor, Frame>("f:frame").first, out, uv2,
                                                                 QC::parameters::symmetry_order(1));
    check_resolved(out, r2, 2);
    BOOST_CHECK_EQUAL(num_faces(out), num_faces(m));
    BOOST_CHECK_EQUAL(num_vertices(out), num_vertices(m));
    BOOST_CHECK_EQUAL(r2.parameterization.energy, r.parameterization.energy);
  }
}

// The face map sends every output face to the input face it covers; the in-place and the
// copying variants agree.
BOOST_AUTO_TEST_CASE(face_map_and_in_place)
{
  Sphere S(3);
  const Mesh input = S.m;
  std::vector<face_descriptor> input_face(faces(input).begin(), faces(input).end());
  Mesh m = S.m;
  UV uv = uv_map(m);
  auto origin = m.add_property_map<face_descriptor, std::size_t>("f:origin", 0).first;
  const Star_report r = QC::parameterize_with_quad_stars(m, S.frames, uv,
    QC::parameters::combine(QC::parameters::symmetry_order(1), QC::parameters::face_origin_map(origin)));
  check_resolved(m, r, 2);
  BOOST_CHECK(CGAL::is_valid_polygon_mesh(m));
  BOOST_CHECK_EQUAL(num_faces(m), num_faces(input));
  BOOST_CHECK_EQUAL(num_vertices(m), num_vertices(input) - 2 + 10);
  auto points = [](const Mesh& g, face_descriptor f) {
    std::set<std::array<double, 3>> s;
    for(auto v : CGAL::vertices_around_face(halfedge(f, g), g)) s.insert({g.point(v).x(), g.point(v).y(), g.point(v).z()});
    return s;
  };
  for(auto f : faces(m)) BOOST_CHECK(points(m, f) == points(input, input_face[origin[f]]));

  Mesh out;
  UV uv2 = uv_map(out);
  auto origin2 = out.add_property_map<face_descriptor, std::size_t>("f:origin", 0).first;
  QC::parameterize_with_quad_stars_into(input, S.frames, out, uv2,
    QC::parameters::combine(QC::parameters::symmetry_order(1), QC::parameters::face_origin_map(origin2)));
  std::map<std::size_t, face_descriptor> in_place;
  for(auto f : faces(m)) in_place[origin[f]] = f;
  for(auto f : faces(out))
  {
    BOOST_CHECK_EQUAL(origin2[f], std::size_t(f));
    std::map<std::array<double, 3>, std::set<std::pair<double, double>>> a, b;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, out), out)) a[{out.point(target(h, out)).x(), out.point(target(h, out)).y(), out.point(target(h, out)).z()}].insert({uv2[h].x(), uv2[h].y()});
    const face_descriptor g = in_place[origin2[f]];
    for(auto h : CGAL::halfedges_around_face(halfedge(g, m), m)) b[{m.point(target(h, m)).x(), m.point(target(h, m)).y(), m.point(target(h, m)).z()}].insert({uv[h].x(), uv[h].y()});
    BOOST_CHECK(a == b);
  }

  Mesh nonempty = input;
  BOOST_CHECK_THROW(QC::parameterize_with_quad_stars_into(input, S.frames, nonempty, uv2, QC::parameters::symmetry_order(1)), QC::Invalid_input);
  // a nonsense cone cancellation distance is refused before the mesh is changed
  Mesh kept = input;
  UV uv3 = uv_map(kept);
  BOOST_CHECK_THROW(QC::parameterize_with_quad_stars(kept, S.frames, uv3,
                      QC::parameters::combine(QC::parameters::symmetry_order(1), QC::parameters::cone_cancellation_distance(-1.0))),
                    QC::Invalid_input);
  BOOST_CHECK_EQUAL(num_vertices(kept), num_vertices(input));
  BOOST_CHECK_EQUAL(num_faces(kept), num_faces(input));
  BOOST_CHECK(CGAL::is_valid_polygon_mesh(kept));
}

// DESIGN §4.4: linear on triangles, bilinear on quads, continuous across the quads' shared edges.
BOOST_AUTO_TEST_CASE(evaluation)
{
  Sphere S(3);
  Mesh out;
  UV uv = uv_map(out);
  QC::parameterize_with_quad_stars_into(S.m, S.frames, out, uv, QC::parameters::symmetry_order(1));
  auto same = [](const std::array<double, 2>& a, const K::Point_2& b) { return std::abs(a[0] - b.x()) + std::abs(a[1] - b.y()) < 1e-12; };
  std::size_t quads = 0, continuous = 0;
  for(auto f : faces(out))
  {
    const auto h = halfedge(f, out);
    if(is_tri(out, f))
    {
      BOOST_CHECK(same(QC::evaluate_uv(out, uv, f, {{1, 0, 0}}), uv[prev(h, out)]));
      BOOST_CHECK(same(QC::evaluate_uv(out, uv, f, {{0, 0, 1}}), uv[next(h, out)]));
      continue;
    }
    ++quads;
    halfedge_descriptor inner = h;
    while(!is_border(opposite(inner, out), out)) inner = next(inner, out);
    const halfedge_descriptor a0 = next(inner, out), a1 = next(a0, out), q1 = next(a1, out);
    BOOST_CHECK(same(QC::evaluate_uv(out, uv, f, {{0, 1, 0}}), uv[a0]));
    BOOST_CHECK(same(QC::evaluate_uv(out, uv, f, {{0, 0, 1}}), uv[a1]));
    const auto centre = QC::evaluate_uv(out, uv, f, {{1, 0, 0}});
    BOOST_CHECK(same(centre, K::Point_2((uv[inner].x() + uv[q1].x()) / 2, (uv[inner].y() + uv[q1].y()) / 2)));
    // the middle of the spoke (p, a_k), from Q_k and from Q_{k-1}
    const halfedge_descriptor other = opposite(a0, out); // a_k -> q_k in Q_{k-1}
    if(uv[other] == uv[inner] && uv[prev(other, out)] == uv[a0]) // no seam between the two quads
    {
      const auto x = QC::evaluate_uv(out, uv, f, {{0.5, 0.5, 0}});
      const auto y = QC::evaluate_uv(out, uv, face(other, out), {{0.5, 0, 0.5}});
      BOOST_CHECK(same(x, K::Point_2(y[0], y[1])));
      ++continuous;
    }
  }
  BOOST_CHECK_EQUAL(quads, 10u);
  BOOST_CHECK_GT(continuous, 5u);
  BOOST_CHECK_THROW(QC::evaluate_uv(out, uv, *faces(out).begin(), {{std::nan(""), 0, 1}}), QC::Invalid_input);
}
