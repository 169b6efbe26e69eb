// SPDX-License-Identifier: GPL-3.0-or-later
// The frame-field builders of DESIGN §5: principal curvature, smoothest field (with alignment,
// boundary alignment and hard constraints), geodesic polar field; bad input for each.
#define BOOST_TEST_MODULE fields
#include "test_util.h"

#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Quad_cover/internal/jet_fitting.h>
#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Random.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace {

using Vec3 = Eigen::Vector3d;

Vec3 v3(const K::Vector_3& v) { return Vec3(v.x(), v.y(), v.z()); }
Vec3 v3(const K::Point_3& p) { return Vec3(p.x(), p.y(), p.z()); }

Vec3 centroid(const Mesh& m, face_descriptor f)
{
  Vec3 c = Vec3::Zero();
  for(auto v : CGAL::vertices_around_face(m.halfedge(f), m)) c += v3(m.point(v)) / 3;
  return c;
}

Vec3 normal(const Mesh& m, face_descriptor f)
{
  const auto h = m.halfedge(f);
  const Vec3 a = v3(m.point(m.source(h))), b = v3(m.point(m.target(h))), c = v3(m.point(m.target(m.next(h))));
  return (b - a).cross(c - a).normalized();
}

/// The angle in degrees between the tangent directions a and b, modulo 360°/N.
double angle_mod(const Vec3& a, const Vec3& b, const Vec3& n, int N)
{
  const double t = std::atan2(n.dot(a.cross(b)), a.dot(b)) * N;
  return std::abs(std::remainder(t, 2 * CGAL_PI)) / N * 180 / CGAL_PI;
}

std::vector<std::array<double, 3>> points;
std::vector<std::array<std::size_t, 3>> triangles;

/// The ellipsoid x²/a² + y²/b² + z²/c² = 1: a scaled icosphere.
Mesh make_ellipsoid(const Vec3& axes, int level)
{
  Mesh m;
  QC::make_icosphere(m, level);
  for(auto v : m.vertices())
  {
    const auto& p = m.point(v);
    m.point(v) = K::Point_3(axes[0] * p.x(), axes[1] * p.y(), axes[2] * p.z());
  }
  return m;
}

/// Open cylinder of radius 1 about z, height `height`, `nu` × `nz` grid.
Mesh make_cylinder(std::size_t nu, std::size_t nz, double height)
{
  points.clear();
  triangles.clear();
  for(std::size_t j = 0; j <= nz; ++j)
    for(std::size_t i = 0; i < nu; ++i)
    {
      const double a = 2 * CGAL_PI * (double(i) + 0.5 * double(j % 2)) / double(nu);
      points.push_back({std::cos(a), std::sin(a), height * double(j) / double(nz)});
    }
  auto id = [&](std::size_t i, std::size_t j) { return j * nu + i % nu; };
  for(std::size_t j = 0; j < nz; ++j)
    for(std::size_t i = 0; i < nu; ++i)
    {
      triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  Mesh m;
  QC::internal::soup_to_mesh(points, triangles, m);
  return m;
}

/// A flat disk of radius 1: `rings` rings of points, ring k with 6k points, fan-connected.
Mesh make_disk(std::size_t rings)
{
  points.assign(1, {0, 0, 0});
  triangles.clear();
  std::vector<std::size_t> first(rings + 1, 0);
  for(std::size_t k = 1; k <= rings; ++k)
  {
    first[k] = points.size();
    for(std::size_t i = 0; i < 6 * k; ++i)
    {
      const double a = 2 * CGAL_PI * double(i) / double(6 * k), r = double(k) / double(rings);
      points.push_back({r * std::cos(a), r * std::sin(a), 0});
    }
  }
  auto at = [&](std::size_t k, std::size_t i) { return k == 0 ? std::size_t(0) : first[k] + i % (6 * k); };
  for(std::size_t k = 0; k < rings; ++k)
  {
    // Walk both rings by angle: inner ring k (6k points, or the centre), outer ring k + 1.
    const std::size_t n_in = k == 0 ? 1 : 6 * k, n_out = 6 * (k + 1);
    std::size_t i = 0, o = 0;
    while(i < (k == 0 ? 0 : n_in) || o < n_out)
    {
      const double a_in = k == 0 ? 1e9 : double(i + 1) / double(n_in), a_out = double(o + 1) / double(n_out);
      if(o < n_out && (a_out <= a_in || i >= n_in))
      {
        triangles.push_back({at(k, i), at(k + 1, o), at(k + 1, o + 1)});
        ++o;
      }
      else
      {
        triangles.push_back({at(k, i), at(k + 1, o), at(k, i + 1)});
        ++i;
      }
    }
  }
  Mesh m;
  QC::internal::soup_to_mesh(points, triangles, m);
  return m;
}

/// Analytic principal directions of the ellipsoid at (the radial projection of) c:
/// the eigenvectors of the shape operator P H P / |∇F| on the tangent plane.
void ellipsoid_directions(const Vec3& axes, Vec3 c, Vec3& n, Vec3& d_max, double& anisotropy)
{
  const Vec3 q(c.x() / axes[0], c.y() / axes[1], c.z() / axes[2]);
  c /= q.norm();
  const Eigen::Matrix3d H = Vec3(2 / (axes[0] * axes[0]), 2 / (axes[1] * axes[1]), 2 / (axes[2] * axes[2])).asDiagonal();
  const Vec3 g = H * c;
  n = g.normalized();
  const Vec3 t1 = n.unitOrthogonal(), t2 = n.cross(t1);
  Eigen::Matrix2d S;
  S << t1.dot(H * t1), t1.dot(H * t2), t2.dot(H * t1), t2.dot(H * t2);
  S /= g.norm();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(S);
  const double k_min = es.eigenvalues()[0], k_max = es.eigenvalues()[1];
  d_max = es.eigenvectors()(0, 1) * t1 + es.eigenvectors()(1, 1) * t2;
  anisotropy = (k_max - k_min) / (k_max + k_min);
}

std::vector<std::string> closed_meshes() { return {"3holes.off", "fandisk.off", "skull_lowres.off", "torus.off"}; }

} // namespace

// DESIGN §7: the smoothest cross field of a well-shaped sphere has exactly eight cones of
// index +1/4; for N = 1 and 2 the index sum is still χ = 2.
BOOST_AUTO_TEST_CASE(smoothest_field_on_sphere)
{
  Mesh m;
  QC::make_icosphere(m, 4);
  auto frames = frame_map(m);
  const QC::Frame_field_report rep = QC::smoothest_frame_field(m, frames);
  BOOST_CHECK_EQUAL(rep.symmetry_order, 4);
  const Analysis a = analyze(m, 4);
  BOOST_CHECK_EQUAL(a.index_sum_quarters, 8);
  BOOST_CHECK_EQUAL(a.singularities.size(), 8u);
  for(const auto& s : a.singularities) BOOST_CHECK_EQUAL(s.quarter_index, 1);

  for(int N : {1, 2})
  {
    QC::smoothest_frame_field(m, frames, QC::parameters::symmetry_order(N));
    const Analysis b = analyze(m, N);
    BOOST_CHECK_EQUAL(b.index_sum_quarters, 8);
    for(const auto& s : b.singularities) BOOST_CHECK_EQUAL(std::abs(s.quarter_index), 4 / N);
  }
}

BOOST_AUTO_TEST_CASE(smoothest_field_on_torus_of_revolution)
{
  Mesh m;
  QC::make_torus(m, 2.0, 0.7, 96, 36);
  auto frames = frame_map(m);
  for(int N : {1, 2, 4})
  {
    QC::smoothest_frame_field(m, frames, QC::parameters::symmetry_order(N)); // genus 1: s = 1 by default
    const Analysis a = analyze(m, N);
    BOOST_CHECK_MESSAGE(a.singularities.empty(), "N = " << N << ": " << a.singularities.size() << " singularities");
    QC::smoothest_frame_field(m, frames, QC::parameters::combine(QC::parameters::symmetry_order(N),
                                                                QC::parameters::curvature_coupling(0.0)));
    BOOST_TEST_MESSAGE("N = " << N << ", s = 0: " << analyze(m, N).singularities.size() << " singularities");
  }
}

// On every closed test mesh: Σ ind = χ exactly, and the smoothest field is no rougher than the
// principal curvature field (both measured by the same energy); on the torus, no cone.
BOOST_AUTO_TEST_CASE(smoothest_field_on_closed_meshes)
{
  for(const std::string& name : closed_meshes())
  {
    Mesh m = read_mesh(name);
    auto frames = frame_map(m);
    QC::smoothest_frame_field(m, frames);
    const Analysis a = analyze(m, 4);
    BOOST_CHECK_MESSAGE(a.index_sum_quarters == 4 * euler_characteristic(m),
                        name << ": Σ = " << a.index_sum_quarters << "/4, χ = " << euler_characteristic(m));
    const double smooth = QC::smoothness_energy(m, frames);
    QC::curvature_frame_field(m, frames);
    const double curvature = QC::smoothness_energy(m, frames);
    BOOST_CHECK_MESSAGE(smooth <= curvature, name << ": smoothest " << smooth << " > curvature " << curvature);
    if(euler_characteristic(m) == 0) BOOST_CHECK_EQUAL(a.singularities.size(), 0u);
    BOOST_TEST_MESSAGE(name << ": " << a.singularities.size() << " cones, E_smooth " << smooth << " vs curvature "
                            << curvature);
  }
}

// Jet-fitted principal directions against the analytic ones, away from the umbilics.
BOOST_AUTO_TEST_CASE(curvature_field_on_ellipsoid_and_cylinder)
{
  const Vec3 axes(1.0, 1.5, 2.2);
  Mesh e = make_ellipsoid(axes, 5);
  auto frames = frame_map(e);
  auto confidence = e.add_property_map<face_descriptor, double>("f:confidence", -1).first;
  const QC::Frame_field_report rep = QC::curvature_frame_field(e, frames, QC::parameters::confidence_map(confidence));
  BOOST_CHECK_EQUAL(rep.symmetry_order, 4);
  double worst = 0;
  std::size_t checked = 0;
  for(auto f : e.faces())
  {
    Vec3 n, d;
    double anisotropy;
    ellipsoid_directions(axes, centroid(e, f), n, d, anisotropy);
    BOOST_CHECK(confidence[f] >= 0 && confidence[f] < 1);
    if(anisotropy < 0.1) continue; // near an umbilic
    ++checked;
    worst = (std::max)(worst, angle_mod(v3(frames[f].k0), d, normal(e, f), 4));
  }
  BOOST_TEST_MESSAGE("ellipsoid: worst deviation " << worst << "° on " << checked << " faces");
  BOOST_CHECK_GT(checked, num_faces(e) / 2);
  BOOST_CHECK_LT(worst, 5.0);

  Mesh c = make_cylinder(96, 48, 3.0);
  auto cf = frame_map(c);
  auto cc = c.add_property_map<face_descriptor, double>("f:confidence", -1).first;
  QC::curvature_frame_field(c, cf, QC::parameters::combine(QC::parameters::symmetry_order(2),
                                                          QC::parameters::confidence_map(cc)));
  worst = 0;
  for(auto f : c.faces())
  {
    const Vec3 p = centroid(c, f), around = Vec3(-p.y(), p.x(), 0).normalized();
    worst = (std::max)(worst, angle_mod(v3(cf[f].k0), around, normal(c, f), 2)); // N = 2: the line of κ_max
    BOOST_CHECK_GT(cc[f], 0.5);
  }
  BOOST_TEST_MESSAGE("cylinder: worst deviation " << worst << "°");
  BOOST_CHECK_LT(worst, 5.0);
}

// The package's fixed-size jet fit is CGAL's Monge_via_jet_fitting (degrees 2, 2), computed
// without its generic matrices: the same principal curvatures and directions on patches of
// random quadrics, with and without noise, in any position.
BOOST_AUTO_TEST_CASE(jet_fit_matches_cgal_monge_via_jet_fitting)
{
  using SC = CGAL::Simple_cartesian<double>;
  CGAL::Random rng(7);
  Eigen::Matrix<double, Eigen::Dynamic, 6> rows;
  double worst_k = 0, worst_d = 0;
  for(int trial = 0; trial < 200; ++trial)
  {
    // z = a x² + b xy + c y² + d x + e y (+ noise), rotated and moved
    const double a = rng.get_double(-2, 2), b = rng.get_double(-2, 2), c = rng.get_double(-2, 2);
    const double d = rng.get_double(-0.5, 0.5), e = rng.get_double(-0.5, 0.5), noise = trial % 2 ? 1e-3 : 0;
    const Eigen::Matrix3d Q = Eigen::Quaterniond(rng.get_double(-1, 1), rng.get_double(-1, 1), rng.get_double(-1, 1),
                                                 rng.get_double(-1, 1)).normalized().toRotationMatrix();
    const Vec3 shift(rng.get_double(-10, 10), rng.get_double(-10, 10), rng.get_double(-10, 10));
    const int n = 8 + trial % 25;
    std::vector<Vec3> pts;
    std::vector<SC::Point_3> cgal_pts;
    for(int i = 0; i < n; ++i)
    {
      const double x = i ? rng.get_double(-0.1, 0.1) : 0, y = i ? rng.get_double(-0.1, 0.1) : 0;
      const Vec3 p = Q * Vec3(x, y, a * x * x + b * x * y + c * y * y + d * x + e * y + noise * rng.get_double(-1, 1)) + shift;
      pts.push_back(p);
      cgal_pts.emplace_back(p.x(), p.y(), p.z());
    }
    const Vec3 given = Q.col(2);
    QC::internal::Jet_curvatures jet;
    BOOST_REQUIRE(QC::internal::fit_jet2(pts, given, rows, jet));
    CGAL::Monge_via_jet_fitting<SC> fit;
    auto monge = fit(cgal_pts.begin(), cgal_pts.end(), 2, 2);
    monge.comply_wrt_given_normal(SC::Vector_3(given.x(), given.y(), given.z()));
    const double k1 = monge.principal_curvatures(0), k2 = monge.principal_curvatures(1);
    const double scale = 1 + std::abs(k1) + std::abs(k2);
    worst_k = (std::max)({worst_k, std::abs(jet.k_max - k1) / scale, std::abs(jet.k_min - k2) / scale});
    const auto dm = monge.maximal_principal_direction();
    const Vec3 dmax(dm.x(), dm.y(), dm.z());
    if(std::abs(k1 - k2) > 1e-3 * scale) // directions are defined away from umbilics
      worst_d = (std::max)(worst_d, 1 - std::abs(dmax.dot(jet.d_max)));
    const auto nm = monge.normal_direction();
    BOOST_CHECK_GT(Vec3(nm.x(), nm.y(), nm.z()).dot(jet.normal), 1 - 1e-9);
  }
  BOOST_TEST_MESSAGE("jet fit against CGAL: curvature " << worst_k << ", direction 1 - |cos| " << worst_d);
  BOOST_CHECK_LT(worst_k, 1e-8);
  BOOST_CHECK_LT(worst_d, 1e-8);
}

// Soft alignment: a larger weight pulls the smoothest field towards the curvature directions.
BOOST_AUTO_TEST_CASE(smoothest_field_aligned_with_curvature)
{
  const Vec3 axes(1.0, 1.5, 2.2);
  Mesh e = make_ellipsoid(axes, 4);
  auto frames = frame_map(e);
  auto deviation = [&](double w) {
    QC::smoothest_frame_field(e, frames, QC::parameters::alignment_weight(w));
    std::vector<double> dev;
    for(auto f : e.faces())
    {
      Vec3 n, d;
      double anisotropy;
      ellipsoid_directions(axes, centroid(e, f), n, d, anisotropy);
      if(anisotropy > 0.1) dev.push_back(angle_mod(v3(frames[f].k0), d, normal(e, f), 4));
    }
    std::sort(dev.begin(), dev.end());
    return dev[dev.size() / 2];
  };
  const double free = deviation(0), weak = deviation(1), strong = deviation(1000);
  BOOST_TEST_MESSAGE("median deviation from the principal directions: " << free << "°, " << weak << "°, " << strong << "°");
  BOOST_CHECK_LT(strong, weak);
  BOOST_CHECK_LT(strong, 2.0);
  const Analysis a = analyze(e, 4);
  BOOST_CHECK_EQUAL(a.index_sum_quarters, 8);
}

// Boundary alignment on a disk: every face with a boundary edge is aligned with it (the
// requirement is 1°); hard constraints on chosen faces hold exactly.
BOOST_AUTO_TEST_CASE(boundary_alignment_and_constraints)
{
  Mesh d = make_disk(16);
  auto frames = frame_map(d);
  for(int N : {1, 2, 4})
  {
    QC::smoothest_frame_field(d, frames, QC::parameters::combine(QC::parameters::symmetry_order(N),
                                                                QC::parameters::boundary_alignment(true)));
    std::size_t border_faces = 0;
    double worst = 0;
    for(auto h : d.halfedges())
    {
      if(!d.is_border(d.opposite(h)) || d.is_border(h)) continue;
      const face_descriptor f = d.face(h);
      double longest = 0;
      for(auto g : CGAL::halfedges_around_face(d.halfedge(f), d))
        if(d.is_border(d.opposite(g))) longest = (std::max)(longest, std::sqrt(CGAL::squared_distance(d.point(d.source(g)), d.point(d.target(g)))));
      const Vec3 e = v3(d.point(d.target(h))) - v3(d.point(d.source(h)));
      if(e.norm() < longest) continue; // the face is aligned with its longer boundary edge
      ++border_faces;
      worst = (std::max)(worst, angle_mod(v3(frames[f].k0), e, normal(d, f), N));
    }
    BOOST_CHECK_EQUAL(border_faces, 6u * 16u);
    BOOST_CHECK_MESSAGE(worst < 1.0, "N = " << N << ": worst " << worst << "°");
  }

  // Hard constraints on a sphere: three faces keep the given directions exactly.
  Mesh s;
  QC::make_icosphere(s, 3);
  auto sf = frame_map(s);
  auto constraint = s.add_property_map<face_descriptor, K::Vector_3>("f:constraint", CGAL::NULL_VECTOR).first;
  const std::vector<face_descriptor> chosen = {face_descriptor(0), face_descriptor(100), face_descriptor(1000)};
  for(auto f : chosen) constraint[f] = K::Vector_3(1, 2, 3);
  QC::smoothest_frame_field(s, sf, QC::parameters::face_constraint_map(constraint));
  for(auto f : chosen)
  {
    const Vec3 n = normal(s, f), want = Vec3(1, 2, 3) - Vec3(1, 2, 3).dot(n) * n;
    BOOST_CHECK_LT(angle_mod(v3(sf[f].k0), want, n, 4), 1e-9);
  }
  BOOST_CHECK_EQUAL(analyze(s, 4).index_sum_quarters, 8);

  // On the flat disk the parallel field is the smoothest: with one face given and the border
  // free, the face-based solve gives every face that direction. The face bases differ, so the
  // transport angles κ are not 0 and the rotations of the edge terms are exercised.
  for(int N : {1, 2, 4})
  {
    auto given = d.add_property_map<face_descriptor, K::Vector_3>("f:given" + std::to_string(N), CGAL::NULL_VECTOR).first;
    given[face_descriptor(7)] = K::Vector_3(1, 0.3, 0);
    QC::smoothest_frame_field(d, frames, QC::parameters::combine(QC::parameters::symmetry_order(N),
                                                                QC::parameters::boundary_alignment(false),
                                                                QC::parameters::face_constraint_map(given)));
    double worst = 0;
    for(auto f : d.faces()) worst = (std::max)(worst, angle_mod(v3(frames[f].k0), Vec3(1, 0.3, 0), normal(d, f), N));
    BOOST_CHECK_MESSAGE(worst < 1e-6, "N = " << N << ": worst " << worst << "°");
  }
}

// DESIGN §5: the geodesic polar field has index +1 at its source and, on a sphere, at the
// antipode; the quad stars turn it into a polar map around the source.
BOOST_AUTO_TEST_CASE(geodesic_polar_field)
{
  Mesh m;
  QC::make_icosphere(m, 4);
  auto frames = frame_map(m);
  for(std::size_t src : {std::size_t(0), std::size_t(700)})
  {
    const vertex_descriptor s(static_cast<Mesh::size_type>(src));
    const QC::Frame_field_report rep = QC::geodesic_polar_frame_field(m, s, frames);
    BOOST_CHECK_EQUAL(rep.symmetry_order, 1);
    const Analysis a = analyze(m, 1);
    BOOST_CHECK_EQUAL(a.index_sum_quarters, 8);
    bool at_source = false, at_antipode = false;
    for(const auto& x : a.singularities)
    {
      if(x.vertex == s) at_source = x.quarter_index == 4;
      const K::Vector_3 d = m.point(x.vertex) - CGAL::ORIGIN + (m.point(s) - CGAL::ORIGIN);
      if(x.quarter_index == 4 && d.squared_length() < 0.04) at_antipode = true;
    }
    BOOST_CHECK_MESSAGE(at_source, "source " << src);
    BOOST_CHECK_MESSAGE(at_antipode, "source " << src);
    BOOST_CHECK_EQUAL(a.singularities.size(), 2u);
    // The field points away from the source: K0 · (c_f − p_s) > 0 on almost every face.
    std::size_t away = 0;
    for(auto f : m.faces())
      if(v3(frames[f].k0).dot(centroid(m, f) - v3(m.point(s))) > 0) ++away;
    BOOST_CHECK_GT(away, num_faces(m) * 99 / 100);
  }

  // A long thin torus (half its length is about 1000 mean edge lengths): the heat of one
  // step of time h² would underflow to 0 on the far side; the distance stays a Morse function
  // (one minimum, one maximum, two saddles).
  Mesh ring;
  QC::make_torus(ring, 100.0, 1.0, 4000, 16);
  auto rf = frame_map(ring);
  QC::geodesic_polar_frame_field(ring, vertex_descriptor(0), rf);
  const Analysis r = analyze(ring, 1);
  BOOST_CHECK_EQUAL(r.index_sum_quarters, 0);
  BOOST_CHECK_LE(r.singularities.size(), 4u);

  // A real mesh (genus 0 with boundary): +1 at the source, and the extension resolves it.
  Mesh b = read_mesh("demosthenes_lowres.off");
  auto bf = frame_map(b);
  const vertex_descriptor s(static_cast<Mesh::size_type>(num_vertices(b) / 2));
  QC::geodesic_polar_frame_field(b, s, bf);
  bool at_source = false;
  for(const auto& x : analyze(b, 1).singularities) at_source = at_source || (x.vertex == s && x.quarter_index == 4);
  BOOST_CHECK(at_source);
}

// Both sparse back ends give the same fields (Eigen's LDLT is what users without SuiteSparse get).
BOOST_AUTO_TEST_CASE(both_linear_solvers_agree)
{
  if(!QC::internal::Spd_solver::cholmod_available()) return;
  Mesh m = read_mesh("fandisk.off");
  auto frames = frame_map(m);
  auto run = [&](QC::Linear_solver solver, int what) {
    const auto ls = QC::parameters::linear_solver(solver);
    if(what == 0) QC::smoothest_frame_field(m, frames, ls);
    else if(what == 1) QC::smoothest_frame_field(m, frames, QC::parameters::combine(ls, QC::parameters::alignment_weight(10.0)));
    else QC::geodesic_polar_frame_field(m, vertex_descriptor(0), frames, ls);
    const int N = what == 2 ? 1 : 4;
    return std::make_pair(analyze(m, N).singularities.size(), QC::smoothness_energy(m, frames, QC::parameters::symmetry_order(N)));
  };
  for(int what : {0, 1, 2})
  {
    const auto a = run(QC::Linear_solver::cholmod, what), b = run(QC::Linear_solver::eigen_ldlt, what);
    BOOST_CHECK_EQUAL(a.first, b.first);
    BOOST_CHECK_CLOSE(a.second, b.second, 1e-3);
  }
}

// Bad input: a clear error, and the caller's frames are not touched.
BOOST_AUTO_TEST_CASE(field_builders_reject_bad_input)
{
  Mesh m;
  QC::make_icosphere(m, 2);
  auto frames = frame_map(m);
  const Frame mark{K::Vector_3(7, 7, 7), K::Vector_3(7, 7, 7)};
  for(auto f : m.faces()) frames[f] = mark;
  auto untouched = [&] {
    for(auto f : m.faces())
      if(frames[f].k0 != mark.k0) return false;
    return true;
  };
  BOOST_CHECK_THROW(QC::curvature_frame_field(m, frames, QC::parameters::symmetry_order(1)), QC::Invalid_input);
  BOOST_CHECK_THROW(QC::smoothest_frame_field(m, frames, QC::parameters::alignment_weight(-1)), QC::Invalid_input);
  BOOST_CHECK_THROW(QC::smoothest_frame_field(m, frames, QC::parameters::alignment_weight(std::nan(""))), QC::Invalid_input);
  BOOST_CHECK_THROW(QC::smoothest_frame_field(m, frames, QC::parameters::combine(QC::parameters::symmetry_order(1),
                                                                                 QC::parameters::alignment_weight(10))),
                    QC::Invalid_input);
  BOOST_CHECK_THROW(QC::smoothest_frame_field(m, frames, QC::parameters::symmetry_order(3)), QC::Invalid_input);
  auto constraint = m.add_property_map<face_descriptor, K::Vector_3>("f:constraint", CGAL::NULL_VECTOR).first;
  constraint[face_descriptor(5)] = K::Vector_3(std::nan(""), 0, 0);
  BOOST_CHECK_THROW(QC::smoothest_frame_field(m, frames, QC::parameters::face_constraint_map(constraint)), QC::Invalid_input);
  constraint[face_descriptor(5)] = [&] { // normal to the face
    const Vec3 n = normal(m, face_descriptor(5));
    return K::Vector_3(n.x(), n.y(), n.z());
  }();
  BOOST_CHECK_THROW(QC::smoothest_frame_field(m, frames, QC::parameters::face_constraint_map(constraint)), QC::Invalid_input);

  Mesh two;
  QC::make_icosphere(two, 1);
  QC::make_icosphere(two, 1); // a second component
  auto tf = frame_map(two);
  BOOST_CHECK_THROW(QC::geodesic_polar_frame_field(two, vertex_descriptor(0), tf), QC::Invalid_input);
  Mesh flat = make_disk(4);
  auto ff = frame_map(flat);
  BOOST_CHECK(untouched());
  // a plane has no principal direction: it gets a constant field (a height field's), no singularity
  const auto flat_report = QC::curvature_frame_field(flat, ff);
  BOOST_CHECK_EQUAL(flat_report.height_filled_regions, 1u);
  BOOST_CHECK_EQUAL(flat_report.filled_faces, num_faces(flat));
  BOOST_CHECK(analyze(flat, 4).singularities.empty());

  // Several components: each gets its own smoothest field (Σ = χ = 4 on two spheres).
  QC::smoothest_frame_field(two, tf);
  BOOST_CHECK_EQUAL(analyze(two, 4).index_sum_quarters, 16);
}

BOOST_AUTO_TEST_CASE(smoothed_height_keeps_the_shape_extrema_only)
{
  // a sphere with 1 % noise on its vertices (deterministic): the plain height field has the
  // noise's extrema and saddles, the smoothed one the sphere's two poles, at any scale
  Mesh m;
  QC::make_icosphere(m, 4);
  std::uint64_t state = 12345;
  auto noise = [&state] { // in [-0.01, 0.01)
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return 0.02 * (double(state >> 11) / 9007199254740992.0 - 0.5);
  };
  for(auto v : vertices(m))
  {
    const K::Point_3 p = m.point(v);
    const double s = 1 + noise();
    m.point(v) = K::Point_3(p.x() * s, p.y() * s, p.z() * s);
  }
  auto frames = frame_map(m);
  QC::height_frame_field(m, QC::Axis::z, frames);
  const std::size_t noisy = analyze(m, 1).singularities.size();
  BOOST_CHECK_GT(noisy, 2u);
  std::vector<vertex_descriptor> poles;
  for(const double scale : {1.0, 1e-6, 1e6})
  {
    Mesh s = m;
    for(auto v : vertices(s))
      s.point(v) = K::Point_3(s.point(v).x() * scale + 1e6 * (scale == 1e6), s.point(v).y() * scale, s.point(v).z() * scale);
    auto sf = frame_map(s);
    const auto r = QC::height_frame_field(s, QC::Axis::z, sf, QC::parameters::smoothing_time(10));
    BOOST_CHECK(!r.timings.empty() && r.timings.front().first == "smoothing");
    const Analysis a = analyze(s, 1);
    BOOST_REQUIRE_EQUAL(a.singularities.size(), 2u);
    std::vector<vertex_descriptor> found;
    for(const auto& x : a.singularities)
    {
      BOOST_CHECK_EQUAL(x.quarter_index, 4);
      BOOST_CHECK_GT(std::abs(m.point(x.vertex).z()), 0.9); // at the poles
      found.push_back(x.vertex);
    }
    if(poles.empty()) poles = found;
    BOOST_CHECK(found == poles); // the same vertices at every scale and position
  }
  BOOST_TEST_MESSAGE("noisy sphere: " << noisy << " singularities of the plain height field, 2 smoothed");
  // the geodesic distance from a pole likewise: the source and its antipode only, once smoothed
  QC::geodesic_polar_frame_field(m, poles.front(), frames);
  const std::size_t noisy_geodesic = analyze(m, 1).singularities.size();
  const auto gr = QC::geodesic_polar_frame_field(m, poles.front(), frames, QC::parameters::smoothing_time(10));
  BOOST_CHECK(std::any_of(gr.timings.begin(), gr.timings.end(), [](const auto& t) { return t.first == "smoothing"; }));
  const Analysis g = analyze(m, 1);
  BOOST_CHECK_EQUAL(g.singularities.size(), 2u);
  for(const auto& x : g.singularities) BOOST_CHECK_EQUAL(x.quarter_index, 4);
  BOOST_TEST_MESSAGE("noisy sphere: " << noisy_geodesic << " singularities of the plain geodesic field, "
                                      << g.singularities.size() << " smoothed");
  BOOST_CHECK_THROW(QC::geodesic_polar_frame_field(m, poles.front(), frames, QC::parameters::smoothing_time(-2)),
                    QC::Invalid_input);
  // on a real surface the distance has extrema and saddles at its bumps: smoothing removes most
  Mesh spot = read_mesh("spot.off");
  auto sf = frame_map(spot);
  QC::geodesic_polar_frame_field(spot, vertex_descriptor(0), sf);
  const Analysis plain = analyze(spot, 1);
  QC::geodesic_polar_frame_field(spot, vertex_descriptor(0), sf, QC::parameters::smoothing_time(10));
  const Analysis smoothed = analyze(spot, 1);
  BOOST_CHECK_LT(smoothed.singularities.size() * 3, plain.singularities.size() * 2);
  BOOST_CHECK_EQUAL(smoothed.index_sum_quarters, 4 * euler_characteristic(spot));
  BOOST_TEST_MESSAGE("spot: " << plain.singularities.size() << " singularities of the geodesic field, "
                              << smoothed.singularities.size() << " smoothed");
  BOOST_CHECK_THROW(QC::height_frame_field(m, QC::Axis::z, frames, QC::parameters::smoothing_time(-1)), QC::Invalid_input);
  BOOST_CHECK_THROW(QC::height_frame_field(m, QC::Axis::z, frames, QC::parameters::smoothing_time(std::nan(""))),
                    QC::Invalid_input);
}

// Every field builder is invariant under scaling and translation (issue: a field must not
// change when the mesh is scaled or moved): the mesh scaled by 1e-6 and 1e6 gives the same
// singularities and the same frames (their N-th powers, to 1e-9); moved by 1e6, the input
// coordinates themselves are rounded to 1e6 · 2^-52 ≈ 1e-10 (3e-9 of an edge of spot), a
// different mesh: the frames agree to 1e-5 there (the curvature directions amplify the rounding
// most, near umbilics), and the singularities are the same.
BOOST_AUTO_TEST_CASE(every_builder_is_invariant_under_scale_and_translation)
{
  const Mesh base = read_mesh("spot.off");
  struct Builder
  {
    const char* name;
    int N;
    std::function<void(Mesh&, Mesh::Property_map<face_descriptor, Frame>)> build;
  };
  const std::vector<Builder> builders = {
    {"height", 1, [](Mesh& m, auto f) { QC::height_frame_field(m, QC::Axis::z, f); }},
    {"height smoothed", 1, [](Mesh& m, auto f) { QC::height_frame_field(m, QC::Axis::z, f, QC::parameters::smoothing_time(10)); }},
    {"geodesic", 1, [](Mesh& m, auto f) { QC::geodesic_polar_frame_field(m, vertex_descriptor(7), f); }},
    {"geodesic smoothed", 1, [](Mesh& m, auto f) {
       QC::geodesic_polar_frame_field(m, vertex_descriptor(7), f, QC::parameters::smoothing_time(10));
     }},
    {"around", 1, [](Mesh& m, auto f) { QC::rotation_frame_field(m, QC::Axis::y, f); }},
    {"curvature", 4, [](Mesh& m, auto f) { QC::curvature_frame_field(m, f); }},
    {"smooth", 4, [](Mesh& m, auto f) { QC::smoothest_frame_field(m, f); }},
    {"smooth N = 2", 2, [](Mesh& m, auto f) { QC::smoothest_frame_field(m, f, QC::parameters::symmetry_order(2)); }},
    {"smooth aligned", 4, [](Mesh& m, auto f) { QC::smoothest_frame_field(m, f, QC::parameters::alignment_weight(10.0)); }},
  };
  struct Transform
  {
    double scale, shift, tolerance;
  };
  for(const Builder& b : builders)
  {
    Mesh ref = base;
    auto rf = frame_map(ref);
    b.build(ref, rf);
    const Analysis ra = analyze(ref, b.N);
    for(const Transform t : {Transform{1e-6, 0, 1e-9}, Transform{1e6, 0, 1e-9}, Transform{1, 1e6, 1e-5}})
    {
      Mesh m = base;
      for(auto v : vertices(m))
      {
        const K::Point_3& p = m.point(v);
        m.point(v) = K::Point_3(p.x() * t.scale + t.shift, p.y() * t.scale + t.shift, p.z() * t.scale + t.shift);
      }
      auto mf = frame_map(m);
      b.build(m, mf);
      const Analysis ma = analyze(m, b.N);
      double worst = 0;
      for(face_descriptor f : faces(ref))
      {
        const QC::internal::Face_basis B = QC::internal::face_basis(f, ref, ref.points());
        auto power = [&](const K::Vector_3& k) {
          return QC::internal::power_of(B, B.project(Vec3(k.x(), k.y(), k.z())).normalized(), b.N);
        };
        worst = (std::max)(worst, std::abs(power(rf[f].k0) - power(mf[f].k0)));
      }
      BOOST_TEST_CONTEXT(b.name << ", scale " << t.scale << ", shift " << t.shift)
      {
        BOOST_CHECK_LE(worst, t.tolerance);
        BOOST_REQUIRE_EQUAL(ma.singularities.size(), ra.singularities.size());
        for(std::size_t i = 0; i < ra.singularities.size(); ++i)
        {
          BOOST_CHECK(ma.singularities[i].vertex == ra.singularities[i].vertex);
          BOOST_CHECK_EQUAL(ma.singularities[i].quarter_index, ra.singularities[i].quarter_index);
        }
      }
      BOOST_TEST_MESSAGE(b.name << ", scale " << t.scale << ", shift " << t.shift << ": frames within " << worst);
    }
  }
}
