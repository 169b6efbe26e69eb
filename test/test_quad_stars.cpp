// SPDX-License-Identifier: GPL-3.0-or-later
// Singularities of positive integral index: cut open, solve, degenerate quad stars (DESIGN §4).
#define BOOST_TEST_MODULE quad_cover_quad_stars
#include "test_util.h"

#include <cmath>
#include <map>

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
