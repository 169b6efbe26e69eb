// SPDX-License-Identifier: GPL-3.0-or-later
// The QuadCover solve: seamless maps with integer gaps (DESIGN §3).
#define BOOST_TEST_MODULE quad_cover_solve
#include "test_util.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <map>
#include <random>
#include <set>

using UV = Mesh::Property_map<halfedge_descriptor, K::Point_2>;
using Report = QC::Seamless_parameterizer<Mesh>::Report;

namespace {

UV uv_map(Mesh& m) { return m.add_property_map<halfedge_descriptor, K::Point_2>("h:uv", K::Point_2(0, 0)).first; }

// Seam integrality checked independently of the report: for every cut path, both ends of
// every edge have uv_right = J^r uv_left + d with one integral d.
double independent_seam_error(const Mesh& m, const UV& uv, const Report& r)
{
  double err = 0, range = 1;
  for(auto h : halfedges(m))
    if(!is_border(h, m)) range = (std::max)(range, (std::max)(std::abs(uv[h].x()), std::abs(uv[h].y())));
  for(const auto& P : r.cut_paths)
  {
    auto J = [&](const K::Point_2& p) {
      double u = p.x(), v = p.y();
      for(int k = 0; k < P.matching; ++k) { const double t = u; u = -v; v = t; }
      return std::array<double, 2>{u, v};
    };
    for(auto h : P.halfedges)
    {
      const auto o = opposite(h, m);
      // left: face(h); right: face(o). Corner at target(h) in left is h, at source(h) is prev(h).
      const auto la = J(uv[prev(h, m)]), lb = J(uv[h]);
      const auto ra = uv[o], rb = uv[prev(o, m)];
      for(int c = 0; c < 2; ++c)
      {
        const double da = (c ? ra.y() : ra.x()) - la[c], db = (c ? rb.y() : rb.x()) - lb[c];
        err = (std::max)(err, std::abs(da - P.gap[c]));
        err = (std::max)(err, std::abs(db - P.gap[c]));
        err = (std::max)(err, std::abs(P.gap[c] - std::round(P.gap[c])));
      }
    }
  }
  return err / range;
}

// The icosphere with the cube-projection cross field (eight cones of index +1/4).
Mesh::Property_map<face_descriptor, Frame> cube_sphere(Mesh& m)
{
  QC::make_icosphere(m, 4);
  auto frames = frame_map(m);
  QC::cube_projection_frame_field(m, frames);
  return frames;
}

// Every corner at v on an integer point of the grid.
void check_on_integer_point(const Mesh& m, const UV& uv, vertex_descriptor v)
{
  for(auto h : CGAL::halfedges_around_target(v, m))
  {
    BOOST_CHECK_SMALL(uv[h].x() - std::round(uv[h].x()), 1e-9);
    BOOST_CHECK_SMALL(uv[h].y() - std::round(uv[h].y()), 1e-9);
  }
}

// The same cut paths with the same gaps.
void check_same_gaps(const Report& r, const Report& before)
{
  BOOST_REQUIRE_EQUAL(r.cut_paths.size(), before.cut_paths.size());
  for(std::size_t i = 0; i < r.cut_paths.size(); ++i)
    for(int c = 0; c < 2; ++c) BOOST_CHECK_EQUAL(r.cut_paths[i].gap[c], before.cut_paths[i].gap[c]);
}

bool all_finite(const Mesh& m, const UV& uv)
{
  for(auto h : halfedges(m))
    if(!is_border(h, m) && !(std::isfinite(uv[h].x()) && std::isfinite(uv[h].y()))) return false;
  return true;
}

} // namespace

BOOST_AUTO_TEST_CASE(torus_around_z_is_seamless_without_flips)
{
  Mesh m;
  QC::make_torus(m, 2.0, 0.7, 48, 16);
  auto frames = frame_map(m);
  QC::rotation_frame_field(m, QC::Axis::z, frames);
  UV uv = uv_map(m);
  const Report r = QC::parameterize(m, frames, uv, QC::parameters::combine(QC::parameters::symmetry_order(1),
                                                                           QC::parameters::density(3.0)));
  BOOST_CHECK(r.singularities.empty());
  BOOST_CHECK(all_finite(m, uv));
  BOOST_CHECK_EQUAL(r.flipped_faces, 0u);
  BOOST_CHECK_LT(r.seam_max_error, 1e-9);
  BOOST_CHECK_LT(independent_seam_error(m, uv, r), 1e-9);
  BOOST_CHECK_GE(r.energy, r.energy_first_pass - 1e-9 * r.energy_first_pass);
  BOOST_CHECK(!r.cut_paths.empty());
}

namespace {

// Checks every property a returned map must have.
void check_map(const Mesh& m, const UV& uv, const Report& r, bool rounded, const std::string& what)
{
  BOOST_TEST_CONTEXT(what)
  {
    BOOST_CHECK(all_finite(m, uv));
    BOOST_CHECK_GE(r.energy, r.energy_first_pass * (1 - 1e-12));
    if(rounded)
    {
      BOOST_CHECK_LT(r.seam_max_error, 1e-9);
      BOOST_CHECK_LT(independent_seam_error(m, uv, r), 1e-9);
    }
  }
}

} // namespace

BOOST_AUTO_TEST_CASE(sphere_cube_field_has_eight_cones_on_integer_points)
{
  Mesh m;
  const auto frames = cube_sphere(m);
  UV uv = uv_map(m);
  QC::Seamless_parameterizer<Mesh> p(m, frames, QC::parameters::integer_singularities(true));
  BOOST_REQUIRE_EQUAL(p.singularities().size(), 8u);
  BOOST_CHECK(!p.decoupled()); // quarter-turn matchings couple u and v
  for(const auto& s : p.singularities()) BOOST_CHECK_EQUAL(s.quarter_index, 1);
  const Report r = p.solve(uv, QC::parameters::density(4.0));
  check_map(m, uv, r, true, "cube field, integer singularities");
  BOOST_CHECK_EQUAL(r.flipped_faces, 0u);
  for(const auto& s : r.singularities) check_on_integer_point(m, uv, s.vertex);
  BOOST_CHECK_LT(r.cone_max_error, 1e-12); // the report's own check agrees
  const Report unrounded = p.solve(uv, QC::parameters::combine(QC::parameters::density(4.0), QC::parameters::rounding(QC::Rounding::none)));
  BOOST_CHECK_EQUAL(unrounded.cone_max_error, 0.0); // not claimed without rounding
  p.solve(uv, QC::parameters::density(4.0));
  // without integer singular positions: still seamless and without flips
  UV uv2 = m.add_property_map<halfedge_descriptor, K::Point_2>("h:uv2").first;
  const Report r2 = QC::parameterize(m, frames, uv2, QC::parameters::density(4.0));
  check_map(m, uv2, r2, true, "cube field");
  BOOST_CHECK_EQUAL(r2.flipped_faces, 0u);
  // the same continuous problem (cone positions are free in the first pass either way)
  BOOST_CHECK_CLOSE(r2.energy_first_pass, r.energy_first_pass, 1e-6);
}

BOOST_AUTO_TEST_CASE(rounding_none_leaves_gaps_that_direct_and_greedy_round)
{
  Mesh m = read_mesh("torus.off");
  auto frames = frame_map(m);
  QC::frames_from_vectors(m, CGAL::Constant_property_map<face_descriptor, K::Vector_3>(K::Vector_3(0.3, 0.8, 0.5)), frames);
  QC::Seamless_parameterizer<Mesh> p(m, frames);
  const std::size_t factorized = p.factorizations(); // one factor serves both passes
  BOOST_CHECK_EQUAL(factorized, 1u);
  UV uv = uv_map(m);
  const double density = 7.3;
  const Report none = p.solve(uv, QC::parameters::combine(QC::parameters::rounding(QC::Rounding::none), QC::parameters::density(density)));
  check_map(m, uv, none, false, "none");
  double worst = 0;
  for(const auto& P : none.cut_paths)
    for(double d : P.gap) worst = (std::max)(worst, std::abs(d - std::round(d)));
  BOOST_CHECK_GT(worst, 1e-3);
  for(QC::Rounding mode : {QC::Rounding::direct, QC::Rounding::greedy})
  {
    const Report r = p.solve(uv, QC::parameters::combine(QC::parameters::rounding(mode), QC::parameters::density(density)));
    check_map(m, uv, r, true, mode == QC::Rounding::direct ? "direct" : "greedy");
    for(const auto& P : r.cut_paths)
      for(double d : P.gap) BOOST_CHECK_EQUAL(d, std::round(d));
  }
  BOOST_CHECK_EQUAL(p.factorizations(), factorized); // three solves, no new factorization
}

// The solver orders the integer unknowns last, so that the leading block of one factor solves
// the system with them fixed: checked against dense solves, for both back ends and both modes.
BOOST_AUTO_TEST_CASE(leading_block_solves_match_dense_solves)
{
  const int n = 60;
  std::vector<Eigen::Triplet<double>> T;
  for(int i = 0; i < n; ++i) T.emplace_back(i, i, 4.0 + 0.01 * i);
  for(int i = 0; i + 1 < n; ++i)
  {
    T.emplace_back(i, i + 1, -1.0); T.emplace_back(i + 1, i, -1.0);
    if(i + 7 < n) { T.emplace_back(i, i + 7, -0.5); T.emplace_back(i + 7, i, -0.5); }
  }
  Eigen::SparseMatrix<double> B(n, n);
  B.setFromTriplets(T.begin(), T.end());
  const std::vector<int> trailing = {3, 17, 41, 42, 59};
  Eigen::VectorXd b(n);
  for(int i = 0; i < n; ++i) b[i] = std::sin(1.0 + i);
  // dense references: H^-1 b, and the system without the trailing rows and columns
  std::vector<int> rest;
  for(int i = 0; i < n; ++i)
    if(std::find(trailing.begin(), trailing.end(), i) == trailing.end()) rest.push_back(i);
  const Eigen::MatrixXd D = Eigen::MatrixXd(B);
  const Eigen::VectorXd full = D.ldlt().solve(b);
  Eigen::MatrixXd A(rest.size(), rest.size());
  Eigen::VectorXd br(rest.size());
  for(std::size_t i = 0; i < rest.size(); ++i)
  {
    br[Eigen::Index(i)] = b[rest[i]];
    for(std::size_t j = 0; j < rest.size(); ++j) A(Eigen::Index(i), Eigen::Index(j)) = D(rest[i], rest[j]);
  }
  const Eigen::VectorXd reduced = A.ldlt().solve(br);
  std::vector<bool> backends = {false};
  if(QC::internal::Spd_solver::cholmod_available()) backends.push_back(true);
  for(bool cholmod : backends)
  {
    QC::internal::Spd_solver S(cholmod);
    BOOST_REQUIRE(S.factorize(B, 0, false, trailing));
    BOOST_CHECK_LT((S.solve(b) - full).norm(), 1e-12 * full.norm());
    const Eigen::VectorXd x = S.solve_leading(b);
    for(std::size_t i = 0; i < rest.size(); ++i) BOOST_CHECK_SMALL(x[rest[i]] - reduced[Eigen::Index(i)], 1e-12);
    for(int k : trailing) BOOST_CHECK_EQUAL(x[k], 0.0);
    // decoupled: H = diag(B, B), the trailing set given on both halves
    Eigen::SparseMatrix<double> H(2 * n, 2 * n);
    std::vector<Eigen::Triplet<double>> T2 = T;
    for(const auto& t : T) T2.emplace_back(t.row() + n, t.col() + n, t.value());
    H.setFromTriplets(T2.begin(), T2.end());
    std::vector<int> both = trailing;
    for(int k : trailing) both.push_back(k + n);
    QC::internal::Spd_solver S2(cholmod);
    BOOST_REQUIRE(S2.factorize(H, n, false, both));
    Eigen::VectorXd b2(2 * n);
    b2 << b, 2 * b;
    const Eigen::VectorXd x2 = S2.solve_leading(b2);
    BOOST_CHECK_LT((x2.head(n) - x).norm(), 1e-12);
    BOOST_CHECK_LT((x2.tail(n) - 2 * x).norm(), 1e-12);
    // same pattern, new values: the symbolic analysis is reused
    Eigen::SparseMatrix<double> B2 = 2 * B;
    BOOST_REQUIRE(S.factorize(B2, 0, true, trailing));
    BOOST_CHECK_LT((S.solve(b) - 0.5 * full).norm(), 1e-12 * full.norm());
  }
}

BOOST_AUTO_TEST_CASE(design_cases_and_shared_meshes_are_seamless)
{
  struct Case { std::string name; std::function<void(Mesh&)> make; int field; };
  // field: 0 height z (N = 1), 1 around z (N = 1), 2 cross field from a projected direction (N = 4)
  std::vector<Case> cases = {
    {"sphere height", [](Mesh& m) { QC::make_icosphere(m, 3); }, 0},
    {"sin cos graph", [](Mesh& m) { QC::make_sin_cos_graph(m, 8); }, 0},
    {"3holes height", [](Mesh& m) { m = read_mesh("3holes.off"); }, 0},
    {"skull cross", [](Mesh& m) { m = read_mesh("skull_lowres.off"); }, 2},
    {"fandisk cross", [](Mesh& m) { m = read_mesh("fandisk.off"); }, 2},
    {"bamboo pen around", [](Mesh& m) { m = read_mesh("bamboo_pen.off"); }, 1},
    {"demosthenes height (boundary)", [](Mesh& m) { m = read_mesh("demosthenes_lowres.off"); }, 0},
    {"plane with 27 holes, cross", [](Mesh& m) { m = read_mesh("plane_holes.off"); }, 2},
    {"three components", [](Mesh& m) { QC::make_icosphere(m, 2); QC::make_torus(m, 2, 0.5, 30, 12); QC::make_sin_cos_graph(m, 4); }, 0},
  };
  for(const auto& c : cases)
  {
    Mesh m;
    c.make(m);
    auto frames = frame_map(m);
    int N = 1;
    if(c.field == 0) QC::height_frame_field(m, QC::Axis::z, frames);
    else if(c.field == 1) QC::rotation_frame_field(m, QC::Axis::z, frames);
    else
    {
      QC::frames_from_vectors(m, CGAL::Constant_property_map<face_descriptor, K::Vector_3>(K::Vector_3(0.2, 0.9, 0.4)), frames);
      N = 4;
    }
    UV uv = uv_map(m);
    const Report r = QC::parameterize(m, frames, uv, QC::parameters::symmetry_order(N));
    check_map(m, uv, r, true, c.name);
    long sum = 0;
    for(const auto& s : r.singularities) sum += s.quarter_index;
    if(c.name == "3holes height") BOOST_CHECK_EQUAL(sum, -16);
  }
}

BOOST_AUTO_TEST_CASE(class_and_free_function_agree_and_density_reuses_the_factorization)
{
  Mesh m = read_mesh("3holes.off");
  auto frames = frame_map(m);
  QC::rotation_frame_field(m, QC::Axis::x, frames);
  const auto np = QC::parameters::combine(QC::parameters::symmetry_order(1), QC::parameters::density(5.0));
  UV a = uv_map(m);
  UV b = m.add_property_map<halfedge_descriptor, K::Point_2>("h:uv_b").first;
  const Report ra = QC::parameterize(m, frames, a, np);
  QC::Seamless_parameterizer<Mesh> p(m, frames, QC::parameters::symmetry_order(1));
  const std::size_t factorized = p.factorizations();
  BOOST_CHECK(p.decoupled()); // N = 1: only matchings 0, u and v systems share one matrix
  const Report rb = p.solve(b, QC::parameters::density(5.0));
  for(auto h : halfedges(m))
    if(!is_border(h, m)) BOOST_CHECK(a[h] == b[h]);
  BOOST_CHECK_EQUAL(ra.energy, rb.energy);
  // a second density: no second factorization, and a seamless map again
  const Report rc = p.solve(b, QC::parameters::target_edge_length(0.05));
  BOOST_CHECK_EQUAL(p.factorizations(), factorized);
  BOOST_CHECK_EQUAL(rc.factorizations, factorized);
  BOOST_CHECK_CLOSE(rc.density, 20.0, 1e-12);
  check_map(m, b, rc, true, "second density");
  // bad options
  BOOST_CHECK_THROW(p.solve(b, QC::parameters::density(-1.0)), QC::Invalid_input);
  // both sparse solvers give the same map (to round-off)
  QC::Seamless_parameterizer<Mesh> q(m, frames, QC::parameters::combine(QC::parameters::symmetry_order(1),
                                     QC::parameters::linear_solver(QC::Linear_solver::eigen_ldlt)));
  UV c = m.add_property_map<halfedge_descriptor, K::Point_2>("h:uv_c").first;
  q.solve(c, QC::parameters::density(5.0));
  double diff = 0;
  for(auto h : halfedges(m))
    if(!is_border(h, m)) diff = (std::max)(diff, std::abs(a[h].x() - c[h].x()) + std::abs(a[h].y() - c[h].y()));
  BOOST_CHECK_LT(diff, 1e-8);
  BOOST_CHECK_THROW(p.solve(b, QC::parameters::density(std::numeric_limits<double>::quiet_NaN())), QC::Invalid_input);
}

BOOST_AUTO_TEST_CASE(scaled_meshes_give_the_same_energy)
{
  // The energy depends on the mesh only through density * lengths: scaling by 1e8 (1e-8) with
  // the density divided by the same factor gives the same first-pass energy and a seamless map
  // again (libigl-style scale test). Texture coordinates themselves may differ by a grid
  // automorphism when equal edge lengths order differently after scaling (another cut).
  Mesh m;
  QC::make_torus(m, 2.0, 0.7, 32, 12);
  auto frames = frame_map(m);
  QC::rotation_frame_field(m, QC::Axis::z, frames);
  UV a = uv_map(m);
  const Report ra = QC::parameterize(m, frames, a, QC::parameters::combine(QC::parameters::symmetry_order(1), QC::parameters::density(3.0)));
  for(double s : {1e8, 1e-8})
  {
    auto scaled = m.add_property_map<vertex_descriptor, K::Point_3>("v:scaled").first;
    for(auto v : vertices(m)) scaled[v] = K::Point_3(s * m.point(v).x(), s * m.point(v).y(), s * m.point(v).z());
    UV b = m.add_property_map<halfedge_descriptor, K::Point_2>("h:uv_scaled").first;
    const Report r = QC::parameterize(m, frames, b, QC::parameters::combine(QC::parameters::symmetry_order(1),
                                      QC::parameters::density(3.0 / s), CGAL::parameters::vertex_point_map(scaled)));
    BOOST_CHECK_LT(r.seam_max_error, 1e-9);
    BOOST_CHECK_CLOSE(r.energy_first_pass, ra.energy_first_pass, 1e-7);
    BOOST_CHECK_EQUAL(r.flipped_faces, ra.flipped_faces);
    m.remove_property_map(scaled);
    m.remove_property_map(b);
  }
}

BOOST_AUTO_TEST_CASE(stiffening_does_not_add_flips_and_keeps_the_map_seamless)
{
  // a rough cross field (a projected constant direction) on a genus-2 mesh folds some faces
  Mesh m = read_mesh("skull_lowres.off");
  auto frames = frame_map(m);
  QC::frames_from_vectors(m, CGAL::Constant_property_map<face_descriptor, K::Vector_3>(K::Vector_3(0.2, 0.9, 0.4)), frames);
  QC::Seamless_parameterizer<Mesh> p(m, frames);
  const std::size_t factorized = p.factorizations();
  UV uv = uv_map(m);
  const Report plain = p.solve(uv, QC::parameters::untangle(false));
  const Report stiff = p.solve(uv, QC::parameters::combine(QC::parameters::stiffening_rounds(4), QC::parameters::untangle(false)));
  BOOST_CHECK_EQUAL(stiff.flipped_faces_before_stiffening, plain.flipped_faces);
  BOOST_CHECK_LE(stiff.flipped_faces, plain.flipped_faces);
  BOOST_CHECK_LE(stiff.stiffening_rounds, 4);
  BOOST_TEST_MESSAGE("stiffening: " << plain.flipped_faces << " -> " << stiff.flipped_faces << " flipped faces");
  check_map(m, uv, stiff, true, "stiffened");
  BOOST_CHECK_EQUAL(p.factorizations(), factorized * (1 + std::size_t(stiff.stiffening_rounds)));
  // the next solve starts from unit weights again: the plain map comes back
  UV again = m.add_property_map<halfedge_descriptor, K::Point_2>("h:uv_again").first;
  const Report back = p.solve(again, QC::parameters::untangle(false));
  BOOST_CHECK_EQUAL(back.flipped_faces, plain.flipped_faces);
  BOOST_CHECK_CLOSE(back.energy, plain.energy, 1e-6);
  BOOST_CHECK_THROW(p.solve(uv, QC::parameters::stiffening_rounds(-1)), QC::Invalid_input);
}

BOOST_AUTO_TEST_CASE(the_map_does_not_depend_on_the_vertex_order)
{
  // The same surface with its vertices listed in reverse order (faces in the same order, each
  // with the same first corner) gives the same texture coordinates at every face corner, up to
  // the fold-over removal (a nonconvex minimisation that floating-point rounding in the sparse
  // solves can steer to another local minimum; it is off here).
  for(const std::string name : {"3holes.off", "demosthenes_lowres.off", "skull_lowres.off"})
  {
    const bool cross = name == "skull_lowres.off"; // N = 4 with many cones and cut-graph junctions
    Mesh a = read_mesh(name);
    const std::size_t n = num_vertices(a);
    std::vector<vertex_descriptor> image(n); // vertex i of a is vertex n - 1 - i of r
    for(std::size_t i = 0; i < n; ++i) image[i] = vertex_descriptor(std::uint32_t(n - 1 - i));
    Mesh r;
    for(std::size_t i = 0; i < n; ++i) r.add_vertex(a.point(vertex_descriptor(std::uint32_t(n - 1 - i))));
    for(auto f : faces(a))
    {
      std::vector<vertex_descriptor> corners;
      for(auto v : CGAL::vertices_around_face(halfedge(f, a), a)) corners.push_back(image[v]);
      BOOST_REQUIRE(r.add_face(corners) != Mesh::null_face());
    }
    std::vector<Report> reports;
    std::vector<std::map<std::pair<std::size_t, std::size_t>, K::Point_2>> corner_uv(2);
    for(int k = 0; k < 2; ++k)
    {
      Mesh& m = k == 0 ? a : r;
      auto frames = frame_map(m);
      if(cross)
        QC::frames_from_vectors(m, CGAL::Constant_property_map<face_descriptor, K::Vector_3>(K::Vector_3(0.2, 0.9, 0.4)), frames);
      else
        QC::height_frame_field(m, QC::Axis::y, frames);
      UV uv = uv_map(m);
      reports.push_back(QC::parameterize(m, frames, uv, QC::parameters::combine(QC::parameters::symmetry_order(cross ? 4 : 1),
                                                                                QC::parameters::untangle(false))));
      for(auto h : halfedges(m))
        if(!is_border(h, m))
        {
          const std::size_t v = k == 0 ? std::size_t(target(h, m)) : n - 1 - std::size_t(target(h, m));
          corner_uv[k][{std::size_t(face(h, m)), v}] = uv[h];
        }
    }
    BOOST_CHECK_CLOSE(reports[0].energy, reports[1].energy, 1e-9);
    double diff = 0;
    for(const auto& c : corner_uv[0])
    {
      const auto& q = corner_uv[1].at(c.first);
      diff = (std::max)(diff, std::abs(c.second.x() - q.x()) + std::abs(c.second.y() - q.y()));
    }
    BOOST_TEST_CONTEXT(name) { BOOST_CHECK_LT(diff, 1e-9); }
  }
}

namespace {

std::size_t independent_flips(const Mesh& m, const UV& uv)
{
  std::size_t n = 0;
  for(auto f : faces(m))
  {
    const auto h = halfedge(f, m);
    n += CGAL::orientation(uv[prev(h, m)], uv[h], uv[next(h, m)]) != CGAL::LEFT_TURN;
  }
  return n;
}

} // namespace

// The fold-over removal stage on real meshes whose rounded maps fold: no flipped triangle left,
// the map still seamless with the same gaps and singularities, the energy above the first pass.
BOOST_AUTO_TEST_CASE(fold_overs_of_real_meshes_are_removed)
{
  for(const std::string name : {"skull_lowres.off", "fandisk.off", "bamboo_pen.off"})
    BOOST_TEST_CONTEXT(name)
    {
      Mesh m = read_mesh(name);
      auto frames = frame_map(m);
      QC::curvature_frame_field(m, frames);
      UV folded = m.add_property_map<halfedge_descriptor, K::Point_2>("h:folded").first;
      UV uv = uv_map(m);
      QC::Seamless_parameterizer<Mesh> p(m, frames);
      const Report before = p.solve(folded, QC::parameters::untangle(false));
      BOOST_REQUIRE_GT(before.flipped_faces, 0u); // otherwise this case tests nothing
      const Report r = p.solve(uv);
      BOOST_TEST_MESSAGE(name << ": " << before.flipped_faces << " -> " << r.flipped_faces << " flipped, energy "
                              << before.energy << " -> " << r.energy << ", " << r.untangle.newton_steps << " Newton steps");
      BOOST_CHECK(r.untangle.enabled);
      BOOST_CHECK_EQUAL(r.untangle.inverted_after, 0u);
      BOOST_CHECK_EQUAL(r.flipped_faces, 0u);
      BOOST_CHECK_EQUAL(independent_flips(m, uv), 0u);
      BOOST_CHECK_GT(r.untangle.min_det_after, 0);
      BOOST_CHECK(!r.untangle.budget_spent);
      check_map(m, uv, r, true, name);
      check_same_gaps(r, before);
      BOOST_CHECK_EQUAL(r.singularities.size(), before.singularities.size());
      for(const auto& sum : r.index_sums) BOOST_CHECK(sum.holds());
    }
}

// Noisy fields (the curvature directions of scanned meshes) hold pairs of ±1/4 cones closer than
// a grid cell, which no grid resolves: the free function cancels them by default (one cell), and
// the map has no flip; the class does the same when given the distance.
BOOST_AUTO_TEST_CASE(close_cones_of_noisy_fields_are_cancelled_in_the_solve)
{
  for(const std::string name : {"demosthenes_lowres.off", "plane_holes.off"})
    BOOST_TEST_CONTEXT(name)
    {
      Mesh m = read_mesh(name);
      auto frames = frame_map(m);
      QC::curvature_frame_field(m, frames);
      UV kept_uv = m.add_property_map<halfedge_descriptor, K::Point_2>("h:kept").first;
      UV uv = uv_map(m);
      const Report kept = QC::parameterize(m, frames, kept_uv, QC::parameters::cone_cancellation_distance(0.0));
      const Report r = QC::parameterize(m, frames, uv);
      BOOST_TEST_MESSAGE(name << ": " << r.cancelled_cone_pairs << " pairs cancelled, " << kept.flipped_faces << " -> "
                              << r.flipped_faces << " flipped");
      BOOST_CHECK_EQUAL(kept.cancelled_cone_pairs, 0u);
      BOOST_CHECK_GT(r.cancelled_cone_pairs, 0u);
      BOOST_CHECK_EQUAL(r.singularities.size() + 2 * r.cancelled_cone_pairs, kept.singularities.size());
      BOOST_CHECK_EQUAL(r.flipped_faces, 0u);
      BOOST_CHECK_EQUAL(independent_flips(m, uv), 0u);
      check_map(m, uv, r, true, name);
      for(const auto& sum : r.index_sums) BOOST_CHECK(sum.holds());

      QC::Seamless_parameterizer<Mesh> p(m, frames, QC::parameters::cone_cancellation_distance(1 / r.density));
      UV b = m.add_property_map<halfedge_descriptor, K::Point_2>("h:uv_b").first;
      const Report rb = p.solve(b);
      BOOST_CHECK_EQUAL(rb.cancelled_cone_pairs, r.cancelled_cone_pairs);
      BOOST_CHECK_CLOSE(rb.energy, r.energy, 1e-6);
      BOOST_CHECK_THROW(QC::Seamless_parameterizer<Mesh>(m, frames, QC::parameters::cone_cancellation_distance(-1.0)), QC::Invalid_input);
    }
}

// The fold-over removal's element energy f_ε(J) (internal/untangle.h): its gradient against
// central differences of f, and its closed-form projected Hessian against the central differences
// of the gradient projected on the positive semi-definite matrices by a 4×4 eigensolver, on
// Jacobians of both orientations and on the special ones where the closed form takes another
// branch (conformal, anti-conformal, zero).
BOOST_AUTO_TEST_CASE(untangle_energy_projected_hessian)
{
  using Vec4 = Eigen::Matrix<double, 4, 1>;
  using Mat4 = Eigen::Matrix<double, 4, 4>;
  const double theta = 1.0 / 128;
  std::mt19937 rng(11);
  std::normal_distribution<double> normal;
  double worst_g = 0, worst_h = 0, worst_psd = 0;
  int inverted = 0;
  for(double eps : {0.5, 0.1, 0.01})
    for(int k = 0; k < 400; ++k)
    {
      Vec4 x(normal(rng), normal(rng), normal(rng), normal(rng));
      if(k % 5 == 1) x = Vec4(x[0], x[1], -x[1], x[0]); // conformal
      if(k % 5 == 2) x = Vec4(x[0], x[1], x[1], -x[0]); // anti-conformal
      if(k == 3) x.setZero();
      inverted += x[0] * x[3] - x[1] * x[2] < 0;
      Vec4 g;
      Mat4 H;
      const double f = QC::internal::untangle_energy(x, eps, theta, &g, &H);
      const double h = 1e-6 * eps;
      Vec4 g_fd;
      Mat4 H_fd;
      for(int i = 0; i < 4; ++i)
      {
        Vec4 a = x, b = x, ga, gb;
        a[i] += h;
        b[i] -= h;
        Mat4 unused;
        g_fd[i] = (QC::internal::untangle_energy(a, eps, theta, &ga, &unused) - QC::internal::untangle_energy(b, eps, theta, &gb, &unused)) / (2 * h);
        H_fd.col(i) = (ga - gb) / (2 * h);
      }
      H_fd = 0.5 * (H_fd + H_fd.transpose()).eval();
      Eigen::SelfAdjointEigenSolver<Mat4> es(H_fd);
      const Mat4 P = es.eigenvectors() * es.eigenvalues().cwiseMax(0.0).asDiagonal() * es.eigenvectors().transpose();
      BOOST_REQUIRE(std::isfinite(f));
      worst_g = (std::max)(worst_g, (g - g_fd).norm() / (1 + g.norm()));
      worst_h = (std::max)(worst_h, (H - P).norm() / (1 + P.norm()));
      worst_psd = (std::max)(worst_psd, -Eigen::SelfAdjointEigenSolver<Mat4>(H).eigenvalues().minCoeff() / (1 + H.norm()));
      worst_psd = (std::max)(worst_psd, (H - H.transpose()).norm() / (1 + H.norm()));
    }
  BOOST_TEST_MESSAGE("untangle energy: gradient " << worst_g << ", projected Hessian " << worst_h << ", " << inverted << " inverted");
  BOOST_CHECK_GT(inverted, 300);
  BOOST_CHECK_LT(worst_g, 1e-6);
  BOOST_CHECK_LT(worst_h, 1e-5);
  BOOST_CHECK_LT(worst_psd, 1e-12);
}

// Flips put into a good map by hand are removed by Seamless_parameterizer::untangle(), with the
// transitions, the gaps and the cones (on integer points) of the solve kept.
BOOST_AUTO_TEST_CASE(untangle_removes_injected_flips)
{
  Mesh m;
  const auto frames = cube_sphere(m);
  UV uv = uv_map(m);
  QC::Seamless_parameterizer<Mesh> p(m, frames, QC::parameters::integer_singularities(true));
  const Report solved = p.solve(uv, QC::parameters::density(4.0));
  BOOST_REQUIRE_EQUAL(solved.flipped_faces, 0u);
  std::set<vertex_descriptor> cones;
  for(const auto& s : solved.singularities) cones.insert(s.vertex);
  // move the corners of a few vertices away from the cones by 1.5 grid cells
  std::size_t moved = 0;
  for(auto v : vertices(m))
  {
    if(std::size_t(v) % 397 != 5 || cones.count(v)) continue;
    for(auto h : CGAL::halfedges_around_target(v, m))
      if(!is_border(h, m)) uv[h] = K::Point_2(uv[h].x() + 1.5, uv[h].y() - 1.0);
    ++moved;
  }
  BOOST_REQUIRE_GE(moved, 5u);
  const std::size_t injected = independent_flips(m, uv);
  BOOST_REQUIRE_GT(injected, 0u);
  const Report r = p.untangle(uv);
  BOOST_TEST_MESSAGE("injected " << injected << " flips at " << moved << " vertices -> " << r.flipped_faces);
  BOOST_CHECK_GT(r.untangle.inverted_before, 0u);
  BOOST_CHECK_EQUAL(r.flipped_faces, 0u);
  BOOST_CHECK_EQUAL(independent_flips(m, uv), 0u);
  BOOST_CHECK_LT(r.seam_max_error, 1e-9);
  BOOST_CHECK_LT(independent_seam_error(m, uv, r), 1e-9);
  check_same_gaps(r, solved);
  for(auto v : cones) check_on_integer_point(m, uv, v);
  BOOST_CHECK_LT(r.cone_max_error, 1e-12);
  Mesh other;
  QC::make_icosphere(other, 2);
  auto other_frames = frame_map(other);
  QC::cube_projection_frame_field(other, other_frames);
  QC::Seamless_parameterizer<Mesh> fresh(other, other_frames);
  UV other_uv = uv_map(other);
  BOOST_CHECK_THROW(fresh.untangle(other_uv), QC::Invalid_input); // no solve() yet
}

BOOST_AUTO_TEST_CASE(bad_input_to_the_solve_is_an_error_and_leaves_the_map)
{
  Mesh m = read_mesh("bamboo_pen_quads.off"); // quads
  auto frames = m.add_property_map<face_descriptor, Frame>("f:frame", Frame{K::Vector_3(1, 0, 0), K::Vector_3(0, 1, 0)}).first;
  UV uv = m.add_property_map<halfedge_descriptor, K::Point_2>("h:uv", K::Point_2(7, 7)).first;
  BOOST_CHECK_THROW(QC::parameterize(m, frames, uv), QC::Invalid_input);
  Mesh t;
  QC::make_torus(t, 2.0, 0.7, 24, 8);
  auto tf = t.add_property_map<face_descriptor, Frame>("f:frame", Frame{K::Vector_3(0, 0, 0), K::Vector_3(0, 0, 0)}).first;
  UV tuv = t.add_property_map<halfedge_descriptor, K::Point_2>("h:uv", K::Point_2(7, 7)).first;
  BOOST_CHECK_THROW(QC::parameterize(t, tf, tuv), QC::Invalid_input); // zero frame vectors
  for(auto h : halfedges(t)) BOOST_CHECK(tuv[h] == K::Point_2(7, 7));
  QC::rotation_frame_field(t, QC::Axis::z, tf);
  QC::Seamless_parameterizer<Mesh> p(t, tf, QC::parameters::symmetry_order(1));
  BOOST_CHECK_THROW(p.solve(tuv, QC::parameters::target_edge_length(-1.0)), QC::Invalid_input);
  BOOST_CHECK_THROW(p.solve(tuv, QC::parameters::target_edge_length(0.0)), QC::Invalid_input);
  BOOST_CHECK_THROW(p.solve(tuv, QC::parameters::density(0.0)), QC::Invalid_input);
  for(auto h : halfedges(t)) BOOST_CHECK(tuv[h] == K::Point_2(7, 7));
}

// ---- Sharp features and borders on grid lines ----

namespace {

using Feature_map = Mesh::Property_map<Mesh::Edge_index, bool>;

Feature_map feature_map(Mesh& m) { return m.add_property_map<Mesh::Edge_index, bool>("e:feature", false).first; }

// Checked on the uv map alone: the number of feature edges of which no side has one coordinate
// equal at both ends and (when `integral`) an integer, to `tol` relative to the parameter range.
std::size_t edges_off_iso_lines(const Mesh& m, const UV& uv, const Feature_map& fe, bool integral, double tol)
{
  double range = 1;
  for(auto h : halfedges(m))
    if(!is_border(h, m)) range = (std::max)(range, (std::max)(std::abs(uv[h].x()), std::abs(uv[h].y())));
  std::size_t off = 0;
  for(auto e : edges(m))
  {
    if(!fe[e]) continue;
    bool on = false;
    for(int k = 0; k < 2; ++k)
    {
      const auto h = m.halfedge(e, k);
      if(is_border(h, m)) continue;
      const K::Point_2 a = uv[prev(h, m)], b = uv[h];
      for(int c = 0; c < 2; ++c)
      {
        const double x = c ? a.y() : a.x(), y = c ? b.y() : b.x();
        const double err = (std::max)(std::abs(x - y), integral ? std::abs(x - std::round(x)) : 0.0);
        on = on || err <= tol * range;
      }
    }
    off += on ? 0 : 1;
  }
  return off;
}

// The smoothest cross field along the features, then the map with them on iso-lines.
Report solve_with_features(Mesh& m, const Feature_map& fe, const UV& uv, bool integer_singularities)
{
  auto frames = frame_map(m);
  QC::smoothest_frame_field(m, frames, QC::parameters::feature_edge_map(fe));
  return QC::parameterize(m, frames, uv, QC::parameters::combine(QC::parameters::feature_edge_map(fe),
                                                                 QC::parameters::integer_singularities(integer_singularities)));
}

} // namespace

BOOST_AUTO_TEST_CASE(cube_edges_are_feature_curves_and_corners)
{
  Mesh m;
  QC::make_cube(m, 3);
  auto fe = feature_map(m);
  const QC::Feature_report R = QC::detect_feature_edges(m, fe);
  BOOST_CHECK_EQUAL(R.feature_edges, 36u); // 12 cube edges of 3 mesh edges
  BOOST_CHECK_EQUAL(R.sharp_edges, 36u);
  BOOST_CHECK_EQUAL(R.border_edges, 0u);
  BOOST_CHECK_EQUAL(R.curves, 12u);
  BOOST_CHECK_EQUAL(R.corners, 8u);
  std::size_t marked = 0;
  for(auto e : edges(m)) marked += fe[e] ? 1 : 0;
  BOOST_CHECK_EQUAL(marked, 36u);

  // Curves shorter than the minimum length (a fraction of the diagonal 2√3) are left out,
  // unless the caller marked an edge of theirs.
  auto short_fe = m.add_property_map<Mesh::Edge_index, bool>("e:short", false).first;
  const QC::Feature_report S = QC::detect_feature_edges(m, short_fe, QC::parameters::feature_min_length(0.6));
  BOOST_CHECK_EQUAL(S.feature_edges, 0u);
  BOOST_CHECK_EQUAL(S.short_curve_edges, 36u);
  const auto h = *std::find_if(halfedges(m).begin(), halfedges(m).end(), [&](auto g) { return fe[m.edge(g)]; });
  short_fe[m.edge(h)] = true;
  const QC::Feature_report G = QC::detect_feature_edges(m, short_fe, QC::parameters::feature_min_length(0.6));
  BOOST_CHECK_EQUAL(G.given_edges, 1u);
  BOOST_CHECK_EQUAL(G.feature_edges, 3u); // the whole cube edge of the given one

  // Nonsense thresholds are refused, the map untouched.
  auto untouched = m.add_property_map<Mesh::Edge_index, bool>("e:untouched", false).first;
  BOOST_CHECK_THROW(QC::detect_feature_edges(m, untouched, QC::parameters::feature_angle(0)), QC::Invalid_input);
  BOOST_CHECK_THROW(QC::detect_feature_edges(m, untouched, QC::parameters::feature_angle(200)), QC::Invalid_input);
  BOOST_CHECK_THROW(QC::detect_feature_edges(m, untouched, QC::parameters::feature_angle(std::nan(""))), QC::Invalid_input);
  BOOST_CHECK_THROW(QC::detect_feature_edges(m, untouched, QC::parameters::feature_min_length(-1)), QC::Invalid_input);
  for(auto e : edges(m)) BOOST_CHECK(!untouched[e]);
  Mesh empty;
  auto none = feature_map(empty);
  BOOST_CHECK_THROW(QC::detect_feature_edges(empty, none), QC::Invalid_input);
}

BOOST_AUTO_TEST_CASE(cube_features_give_six_grids_and_eight_valence_three_corners)
{
  for(std::size_t n : {2, 4, 12})
  {
    Mesh m;
    QC::make_cube(m, n);
    auto fe = feature_map(m);
    QC::detect_feature_edges(m, fe);
    const UV uv = uv_map(m);
    const Report r = solve_with_features(m, fe, uv, false);
    BOOST_CHECK_EQUAL(r.feature_edges, 12 * n);
    BOOST_CHECK_EQUAL(r.unaligned_feature_edges, 0u);
    BOOST_CHECK_SMALL(r.feature_max_error, 1e-9);
    BOOST_CHECK_EQUAL(edges_off_iso_lines(m, uv, fe, true, 1e-9), 0u);
    BOOST_CHECK_EQUAL(r.flipped_faces, 0u);
    BOOST_CHECK_SMALL(independent_seam_error(m, uv, r), 1e-9);
    BOOST_REQUIRE_EQUAL(r.singularities.size(), 8u); // at the cube's corners, +1/4 each
    for(const auto& s : r.singularities)
    {
      BOOST_CHECK_EQUAL(s.quarter_index, 1);
      const auto p = m.point(s.vertex);
      BOOST_CHECK(std::abs(p.x()) == 1 && std::abs(p.y()) == 1 && std::abs(p.z()) == 1);
      check_on_integer_point(m, uv, s.vertex); // a cone on a feature is an integer point
    }
    for(const auto& c : r.index_sums) BOOST_CHECK(c.holds());
    // The rounded map is a scaling on each side, to an a × b cell rectangle: its energy is that
    // of a box of integer sides a, b, c, E = 16 Σ (a/2 − s)² (sides of length 2 at density s, a
    // unit frame). The map's translation is left to the rounded integers: a vertex held at its
    // first-pass place would bend the map around it.
    const double s = r.density;
    bool box_energy = false;
    for(double a = std::floor(2 * s) - 1; a <= std::ceil(2 * s) + 1; ++a)
      for(double b = a; b <= std::ceil(2 * s) + 1; ++b)
        for(double c = b; c <= std::ceil(2 * s) + 1; ++c)
        {
          const double e = 16 * ((a / 2 - s) * (a / 2 - s) + (b / 2 - s) * (b / 2 - s) + (c / 2 - s) * (c / 2 - s));
          box_energy = box_energy || std::abs(r.energy - e) <= 1e-7 * (1 + e);
        }
    BOOST_CHECK_MESSAGE(box_energy, "cube of " << n << " cells: energy " << r.energy << " is not that of a box of integer sides");
    BOOST_CHECK_EQUAL(r.untangle.inverted_before, 0u);

    Mesh q;
    const QC::Quad_mesh_extraction_report X = QC::extract_quad_mesh(m, uv, q);
    BOOST_CHECK(X.complete());
    BOOST_CHECK_EQUAL(X.triangles + X.other_polygons, 0u);
    BOOST_CHECK_EQUAL(X.irregular_vertices, 8u);
    BOOST_CHECK_EQUAL(X.interior_valences.at(3), 8u);
    BOOST_CHECK_EQUAL(X.interior_valences.size(), 2u); // valences 3 and 4 only
    // six regular grids, a × b, b × c and c × a cells, twice (a, b, c the cells along the cube's
    // edges in each direction, within one of each other)
    const long k = std::lround(std::sqrt(double(X.quads) / 6));
    bool box = false;
    for(long a = k - 2; a <= k + 2; ++a)
      for(long b = a; b <= a + 1; ++b)
        for(long c = b; c <= a + 1; ++c) box = box || 2 * (a * b + b * c + c * a) == long(X.quads);
    BOOST_CHECK_MESSAGE(box, X.quads << " quads are not six regular grids of a box");
    BOOST_CHECK_EQUAL(X.euler_characteristic, 2);
  }
}

BOOST_AUTO_TEST_CASE(open_cylinder_borders_lie_on_iso_lines)
{
  Mesh m;
  QC::make_open_cylinder(m, 2.5, 24, 9);
  auto fe = feature_map(m);
  const QC::Feature_report F = QC::detect_feature_edges(m, fe);
  BOOST_CHECK_EQUAL(F.border_edges, 48u);
  BOOST_CHECK_EQUAL(F.curves, 2u);
  BOOST_CHECK_EQUAL(F.corners, 0u);
  const UV uv = uv_map(m);
  const Report r = solve_with_features(m, fe, uv, false);
  BOOST_CHECK_EQUAL(r.feature_edges, 48u);
  BOOST_CHECK_SMALL(r.feature_max_error, 1e-9);
  BOOST_CHECK_EQUAL(edges_off_iso_lines(m, uv, fe, true, 1e-9), 0u);
  BOOST_CHECK_EQUAL(r.flipped_faces, 0u);
  BOOST_CHECK_SMALL(independent_seam_error(m, uv, r), 1e-9);
  Mesh q;
  const QC::Quad_mesh_extraction_report X = QC::extract_quad_mesh(m, uv, q);
  BOOST_CHECK(X.complete());
  BOOST_CHECK_EQUAL(X.triangles + X.other_polygons, 0u); // no cell clipped by a border
  BOOST_CHECK_EQUAL(X.boundary_loops, 2u);
  BOOST_CHECK_EQUAL(X.irregular_vertices, 0u);

  // Without the features the same field leaves the borders between grid lines.
  const UV plain = m.add_property_map<halfedge_descriptor, K::Point_2>("h:plain", K::Point_2(0, 0)).first;
  auto frames = frame_map(m);
  QC::smoothest_frame_field(m, frames, QC::parameters::boundary_alignment(true));
  const Report p = QC::parameterize(m, frames, plain);
  BOOST_CHECK_EQUAL(p.feature_edges, 0u);
  BOOST_CHECK_GT(edges_off_iso_lines(m, plain, fe, true, 1e-9), 0u);
}

BOOST_AUTO_TEST_CASE(fandisk_feature_edges_lie_on_integer_iso_lines)
{
  Mesh m = read_mesh("fandisk.off");
  auto fe = feature_map(m);
  const QC::Feature_report F = QC::detect_feature_edges(m, fe);
  BOOST_CHECK_GT(F.feature_edges, 600u);
  BOOST_CHECK_GT(F.corners, 10u);
  const UV uv = uv_map(m);
  const Report r = solve_with_features(m, fe, uv, false);
  // Every edge is aligned but the less aligned of two feature edges in one face (and the curves
  // released next to a fold-over).
  BOOST_CHECK_EQUAL(r.feature_edges + r.unaligned_feature_edges + r.released_feature_edges, F.feature_edges);
  BOOST_CHECK_LE(r.unaligned_feature_edges + r.released_feature_edges, F.feature_edges / 20);
  BOOST_CHECK_SMALL(r.feature_max_error, 1e-9);
  BOOST_CHECK_LE(edges_off_iso_lines(m, uv, fe, true, 1e-9), r.unaligned_feature_edges + r.released_feature_edges);
  BOOST_CHECK_SMALL(independent_seam_error(m, uv, r), 1e-9);
  for(const auto& c : r.index_sums) BOOST_CHECK(c.holds());
  // The rounding keeps every cone on its first-pass side of the curves' iso-lines next to it
  // (internal/fixed_corners.h): 7 triangles inverted after rounding, 15 without that check
  // (most of them next to a cone).
  BOOST_CHECK_EQUAL(r.flipped_faces, 0u);
  BOOST_CHECK_LE(r.untangle.inverted_before, 10u);
  BOOST_TEST_MESSAGE("fandisk with features: " << r.flipped_faces << " flipped faces, " << r.unaligned_feature_edges
                     << " of " << F.feature_edges << " feature edges unaligned");

  // Greedy rounding with stiffening leaves no fold-over, with the features still on their
  // iso-lines; with every cone on an integer point too, the quad mesh is complete.
  auto frames_f = m.add_property_map<face_descriptor, Frame>("f:features").first;
  QC::smoothest_frame_field(m, frames_f, QC::parameters::feature_edge_map(fe));
  for(bool integer : {false, true})
  {
    const UV g = m.add_property_map<halfedge_descriptor, K::Point_2>(integer ? "h:gi" : "h:g", K::Point_2(0, 0)).first;
    QC::Seamless_parameterizer<Mesh> p(m, frames_f, QC::parameters::combine(QC::parameters::feature_edge_map(fe),
                                                                            QC::parameters::integer_singularities(integer)));
    const Report rg = p.solve(g, QC::parameters::combine(QC::parameters::rounding(QC::Rounding::greedy),
                                                         QC::parameters::stiffening_rounds(3)));
    BOOST_CHECK_EQUAL(rg.flipped_faces, 0u);
    BOOST_CHECK_SMALL(rg.feature_max_error, 1e-9);
    BOOST_CHECK_SMALL(independent_seam_error(m, g, rg), 1e-9);
    BOOST_CHECK_EQUAL(rg.released_feature_edges, 0u);
    BOOST_CHECK_LE(edges_off_iso_lines(m, g, fe, true, 1e-9), rg.unaligned_feature_edges);
    if(!integer) continue;
    Mesh q;
    const QC::Quad_mesh_extraction_report X = QC::extract_quad_mesh(m, g, q);
    BOOST_CHECK(X.complete());
    BOOST_CHECK_EQUAL(X.euler_characteristic, 2);
  }

  // The caller's map (an all-false one) changes nothing.
  auto none = m.add_property_map<Mesh::Edge_index, bool>("e:none", false).first;
  auto frames = frame_map(m);
  QC::smoothest_frame_field(m, frames);
  const UV a = uv_map(m), b = m.add_property_map<halfedge_descriptor, K::Point_2>("h:b", K::Point_2(0, 0)).first;
  const Report ra = QC::parameterize(m, frames, a), rb = QC::parameterize(m, frames, b, QC::parameters::feature_edge_map(none));
  BOOST_CHECK_EQUAL(ra.energy, rb.energy);
  for(auto h : halfedges(m))
    if(!is_border(h, m)) BOOST_CHECK(a[h] == b[h]);
}

// A window border is a closed feature curve without corners; at a density of 2.2 each of
// plane_holes' 25 windows is about 1.25 grid cells across, too small for an iso-line loop around
// it, and the strictly aligned map folds there (at the default density, 2.47, one triangle). The feature release takes exactly those curves
// off their iso-lines: fewer flips, every other feature edge still exactly on its line.
BOOST_AUTO_TEST_CASE(feature_curves_next_to_fold_overs_are_released)
{
  Mesh m = read_mesh("plane_holes.off");
  auto fe = feature_map(m);
  const QC::Feature_report F = QC::detect_feature_edges(m, fe, QC::parameters::feature_angle(180)); // the borders
  BOOST_REQUIRE_EQUAL(F.border_edges, 341u);
  BOOST_REQUIRE_EQUAL(F.feature_edges, 341u);
  auto frames = frame_map(m);
  QC::smoothest_frame_field(m, frames, QC::parameters::combine(QC::parameters::boundary_alignment(true),
                                                               QC::parameters::feature_edge_map(fe)));
  QC::Seamless_parameterizer<Mesh> p(m, frames, QC::parameters::feature_edge_map(fe));
  const UV strict = uv_map(m);
  const auto density = QC::parameters::density(2.2);
  const Report r0 = p.solve(strict, QC::parameters::combine(density, QC::parameters::feature_release_rounds(0)));
  BOOST_CHECK_EQUAL(r0.released_feature_edges, 0u);
  BOOST_CHECK_EQUAL(r0.feature_release_rounds, 0);
  BOOST_CHECK_EQUAL(r0.feature_edges + r0.unaligned_feature_edges, F.feature_edges);
  BOOST_CHECK_GT(r0.flipped_faces, 20u);

  const UV uv = m.add_property_map<halfedge_descriptor, K::Point_2>("h:released", K::Point_2(0, 0)).first;
  const Report r = p.solve(uv, density);
  BOOST_CHECK_GT(r.released_feature_edges, 0u);
  BOOST_CHECK_LT(r.released_feature_edges, F.feature_edges);
  BOOST_CHECK(r.feature_release_rounds >= 1 && r.feature_release_rounds <= 3);
  BOOST_CHECK_EQUAL(r.feature_edges + r.unaligned_feature_edges + r.released_feature_edges, F.feature_edges);
  BOOST_CHECK_LT(4 * r.flipped_faces, r0.flipped_faces);
  BOOST_CHECK_SMALL(r.feature_max_error, 1e-9);
  BOOST_CHECK_LE(edges_off_iso_lines(m, uv, fe, true, 1e-9), r.unaligned_feature_edges + r.released_feature_edges);
  BOOST_CHECK_SMALL(independent_seam_error(m, uv, r), 1e-9);
  for(const auto& c : r.index_sums) BOOST_CHECK(c.holds());
  BOOST_TEST_MESSAGE("plane_holes borders: " << r0.flipped_faces << " flips strictly aligned, " << r.flipped_faces << " after releasing "
                     << r.released_feature_edges << " edges in " << r.feature_release_rounds << " rounds");
  // The release rounds go on from the untangled map: the rounded pass (its gaps) and the first
  // pass are those of the strict solve, and no new factorization is made for them (one, when the
  // map still folds, for the last layout solved anew, here not kept).
  BOOST_REQUIRE_EQUAL(r.cut_paths.size(), r0.cut_paths.size());
  for(std::size_t i = 0; i < r.cut_paths.size(); ++i)
    for(int c = 0; c < 2; ++c)
    {
      BOOST_CHECK_EQUAL(r.cut_paths[i].gap[c], r0.cut_paths[i].gap[c]);
      BOOST_CHECK_EQUAL(r.cut_paths[i].gap_first_pass[c], r0.cut_paths[i].gap_first_pass[c]);
    }
  BOOST_CHECK_EQUAL(r.energy_first_pass, r0.energy_first_pass);
  BOOST_CHECK_EQUAL(r.untangle.inverted_before, r0.untangle.inverted_before);
  BOOST_CHECK_LE(r.untangle.inverted_after, r0.untangle.inverted_after);
  BOOST_CHECK_LE(r.factorizations, r0.factorizations + (r.flipped_faces > 0 ? 1 : 0));
  // Without the untangle each release round solves the new layout again (a new factorization).
  const UV plain = m.add_property_map<halfedge_descriptor, K::Point_2>("h:plain", K::Point_2(0, 0)).first;
  const Report rp = p.solve(plain, QC::parameters::combine(density, QC::parameters::untangle(false)));
  BOOST_CHECK_GT(rp.released_feature_edges, 0u);
  BOOST_CHECK_GE(rp.factorizations, r.factorizations + 1 + std::size_t(rp.feature_release_rounds));
  BOOST_CHECK_SMALL(rp.feature_max_error, 1e-9);
  BOOST_CHECK_SMALL(independent_seam_error(m, plain, rp), 1e-9);

  // Every solve starts with all the features: the strict solve again gives the same map.
  const UV again = m.add_property_map<halfedge_descriptor, K::Point_2>("h:again", K::Point_2(0, 0)).first;
  const Report r1 = p.solve(again, QC::parameters::combine(density, QC::parameters::feature_release_rounds(0)));
  BOOST_CHECK_EQUAL(r1.flipped_faces, r0.flipped_faces);
  BOOST_CHECK_EQUAL(r1.feature_edges, r0.feature_edges);
  std::size_t differ = 0;
  for(auto h : halfedges(m))
    if(!is_border(h, m)) differ += get(again, h) != get(strict, h);
  BOOST_CHECK_EQUAL(differ, 0u);
  BOOST_CHECK_THROW(p.solve(again, QC::parameters::feature_release_rounds(-1)), QC::Invalid_input);
}

// parameters::quad_count(): the density at which the first pass covers N cells; the quad mesh of
// the integer-grid map then has N faces within 10 %, on a torus and on a real mesh.
BOOST_AUTO_TEST_CASE(quad_count_gives_the_number_of_quads)
{
  for(const std::string name : {"torus.off", "fandisk.off"})
    for(std::size_t n : {300u, 2000u})
    {
      BOOST_TEST_CONTEXT(name << ", " << n << " quads asked for")
      {
        Mesh m = read_mesh(name);
        auto frames = frame_map(m);
        QC::smoothest_frame_field(m, frames);
        UV uv = uv_map(m);
        const Report r = QC::parameterize(m, frames, uv, QC::parameters::combine(QC::parameters::quad_count(n),
                                                                                 QC::parameters::integer_singularities(true)));
        check_map(m, uv, r, true, name);
        // the same density from the class (within 1 %: parameterize() also cancels close cone pairs)
        QC::Seamless_parameterizer<Mesh> p(m, frames, QC::parameters::integer_singularities(true));
        BOOST_CHECK_CLOSE(r.density, p.density_for_quad_count(n), 1.0);
        // the default with integer singularities: greedy where the field has cones
        const bool cones = std::any_of(r.singularities.begin(), r.singularities.end(), [](const auto& x) { return x.quarter_index % 4 != 0; });
        BOOST_CHECK(r.rounding == (cones ? QC::Rounding::greedy : QC::Rounding::direct));
        Mesh q;
        const QC::Quad_mesh_extraction_report X = QC::extract_quad_mesh(m, uv, q);
        BOOST_CHECK_LE(std::abs(double(X.faces) - double(n)), 0.1 * double(n));
        // a map of more cells than allowed is refused before the quad mesh is built
        Mesh q2;
        BOOST_CHECK_THROW(QC::extract_quad_mesh(m, uv, q2, QC::parameters::maximum_quad_count(n / 2)), QC::Invalid_input);
        BOOST_CHECK(is_empty(q2));
      }
    }
  Mesh m = read_mesh("torus.off");
  auto frames = frame_map(m);
  QC::smoothest_frame_field(m, frames);
  UV uv = uv_map(m);
  BOOST_CHECK_THROW(QC::parameterize(m, frames, uv, QC::parameters::quad_count(0)), QC::Invalid_input);
}

// Cones closer than a cell: rounding each on its own puts two on one integer point, where no
// fold-free map exists between them. On the sphere with the cube field at densities where the
// eight cones are about 0.7 to 1.2 cells apart, no two cones share a point (no valence-2 vertex),
// the map is fold-free and the quad mesh is complete, with the eight cones as vertices of
// valence 3.
BOOST_AUTO_TEST_CASE(cones_closer_than_a_cell_are_not_rounded_onto_one_point)
{
  Mesh m;
  const auto frames = cube_sphere(m);
  for(double s : {0.6, 0.7, 0.8, 0.9, 1.0})
  {
    BOOST_TEST_CONTEXT("density " << s)
    {
      UV uv = uv_map(m);
      const Report r = QC::parameterize(m, frames, uv, QC::parameters::combine(QC::parameters::density(s),
                                                                               QC::parameters::integer_singularities(true)));
      check_map(m, uv, r, true, "cube field");
      BOOST_CHECK_EQUAL(r.flipped_faces, 0u);
      Mesh q;
      const QC::Quad_mesh_extraction_report X = QC::extract_quad_mesh(m, uv, q);
      BOOST_CHECK(X.complete());
      BOOST_CHECK_EQUAL(X.euler_characteristic, 2);
      BOOST_CHECK_EQUAL(X.interior_valences.count(2), 0u); // no two cones merged
      BOOST_CHECK_EQUAL(X.interior_valences.count(3) ? X.interior_valences.at(3) : 0u, 8u);
    }
  }
}
