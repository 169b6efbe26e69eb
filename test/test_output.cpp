// SPDX-License-Identifier: GPL-3.0-or-later
// The viewer outputs: tessellated OBJ (exact bilinear values), texture-domain SVG, PNG render;
// and the quad mesh extracted from the integer-grid map.
#define BOOST_TEST_MODULE quad_cover_output
#include "test_util.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <boost/gil.hpp>
#include <boost/gil/extension/io/png.hpp>
#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

using UV = Mesh::Property_map<halfedge_descriptor, K::Point_2>;

namespace {

std::string out_path(const std::string& name) { return "test_output_" + name; }

bool exists(const std::string& path) { return std::ifstream(path).good(); }

// The sphere of the reference case with its height field, solved classic or extended.
struct Solved_sphere
{
  Mesh m;
  UV uv;
  explicit Solved_sphere(bool extended, int subdivisions = 4)
  {
    QC::make_icosphere(m, subdivisions);
    auto frames = frame_map(m);
    QC::height_frame_field(m, QC::Axis::z, frames);
    uv = m.add_property_map<halfedge_descriptor, K::Point_2>("h:uv", K::Point_2(0, 0)).first;
    QC::parameterize_with_quad_stars(m, frames, uv, QC::parameters::combine(QC::parameters::symmetry_order(1),
                                                                            QC::parameters::positive_index_stars(extended)));
  }
};

const Solved_sphere& extended_sphere() { static const Solved_sphere s(true); return s; }
const Solved_sphere& classic_sphere() { static const Solved_sphere s(false); return s; }

std::size_t count_quads(const Mesh& m)
{
  std::size_t n = 0;
  for(auto f : faces(m)) n += m.degree(f) == 4;
  return n;
}

struct Obj
{
  std::vector<std::array<double, 3>> v;
  std::vector<std::array<double, 2>> vt;
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> f; // (v, vt), 1-based
  std::string mtllib;
};

Obj read_obj(const std::string& path)
{
  Obj o;
  std::ifstream in(path);
  BOOST_REQUIRE_MESSAGE(in, "cannot read " << path);
  std::string line;
  while(std::getline(in, line))
  {
    std::istringstream s(line);
    std::string tag;
    s >> tag;
    if(tag == "v") { std::array<double, 3> p; s >> p[0] >> p[1] >> p[2]; o.v.push_back(p); }
    else if(tag == "vt") { std::array<double, 2> p; s >> p[0] >> p[1]; o.vt.push_back(p); }
    else if(tag == "mtllib") s >> o.mtllib;
    else if(tag == "f")
    {
      o.f.emplace_back();
      std::string c;
      while(s >> c)
      {
        const auto slash = c.find('/');
        o.f.back().emplace_back(std::stoul(c.substr(0, slash)), std::stoul(c.substr(slash + 1)));
      }
    }
  }
  return o;
}

// Brightness of an RGB pixel of the decoded render.
double luminance(const boost::gil::rgb8_image_t::const_view_t& v, int x, int y)
{
  const auto p = v(x, y);
  return 0.3 * p[0] + 0.59 * p[1] + 0.11 * p[2];
}

// Colour changes along a circle of radius r around (cx, cy): the checker cells crossed.
std::size_t flips_on_circle(const boost::gil::rgb8_image_t::const_view_t& v, double cx, double cy, double r)
{
  const int n = 720;
  std::vector<int> cls;
  for(int i = 0; i < n; ++i)
  {
    const double a = 2 * std::acos(-1.0) * i / n;
    const int x = int(cx + r * std::cos(a)), y = int(cy + r * std::sin(a));
    const auto p = v(x, y);
    cls.push_back(p[2] > 150 ? 1 : 0); // light cells are bluish white, dark cells orange
  }
  std::size_t flips = 0;
  for(int i = 0; i < n; ++i) flips += cls[std::size_t(i)] != cls[std::size_t((i + 1) % n)];
  return flips;
}

} // namespace

// Every sample of a tessellated quad carries exactly evaluate_uv()'s bilinear value; the file
// holds triangles only, 2k² per quad, and names its material and texture.
BOOST_AUTO_TEST_CASE(tessellated_obj_is_exact_and_triangles_only)
{
  const Solved_sphere& S = extended_sphere();
  const int k = 5;
  const std::string path = out_path("sphere_tessellated.obj");
  const QC::Tessellated_obj_report r = QC::write_tessellated_obj(path, S.m, S.uv, QC::parameters::tessellation_level(k));
  const std::size_t quads = count_quads(S.m);
  BOOST_CHECK_EQUAL(quads, 10u);
  BOOST_CHECK_EQUAL(r.quads, quads);
  BOOST_CHECK_EQUAL(r.triangles, num_faces(S.m) - quads + 2 * k * k * quads);
  BOOST_CHECK(exists(r.mtl));
  BOOST_CHECK(exists(r.texture));
  const Obj o = read_obj(path);
  BOOST_CHECK_EQUAL(o.mtllib, "test_output_sphere_tessellated.mtl");
  BOOST_CHECK_EQUAL(o.f.size(), r.triangles);
  BOOST_CHECK_EQUAL(o.v.size(), r.vertices);
  BOOST_CHECK_EQUAL(o.vt.size(), r.texture_coordinates);
  std::set<std::pair<std::array<double, 3>, std::array<double, 2>>> corners;
  for(const auto& f : o.f)
  {
    BOOST_CHECK_EQUAL(f.size(), 3u);
    for(const auto& c : f)
    {
      BOOST_REQUIRE(c.first >= 1 && c.first <= o.v.size() && c.second >= 1 && c.second <= o.vt.size());
      corners.emplace(o.v[c.first - 1], o.vt[c.second - 1]);
    }
  }
  // Each sample (s, t) = (i/k, j/k) of each quad: its point and its bilinear value, exactly.
  std::size_t checked = 0;
  for(auto f : faces(S.m))
  {
    if(S.m.degree(f) != 4) continue;
    halfedge_descriptor inner;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, S.m), S.m))
      if(is_border(opposite(h, S.m), S.m)) inner = h;
    const K::Point_3 P[3] = {S.m.point(target(inner, S.m)), S.m.point(target(next(inner, S.m), S.m)),
                             S.m.point(target(next(next(inner, S.m), S.m), S.m))};
    for(int i = 0; i <= k; ++i)
      for(int j = 0; j <= k; ++j)
      {
        const double s = double(i) / k, t = double(j) / k;
        const std::array<double, 3> b{{1 - s, s * (1 - t), s * t}};
        std::array<double, 3> p;
        for(int c = 0; c < 3; ++c) p[c] = b[0] * P[0][c] + b[1] * P[1][c] + b[2] * P[2][c];
        const std::array<double, 2> expected = QC::evaluate_uv(S.m, S.uv, f, b);
        BOOST_CHECK_MESSAGE(corners.count({p, expected}) == 1, "sample (" << i << ", " << j << ") of face " << f);
        ++checked;
      }
  }
  BOOST_CHECK_EQUAL(checked, quads * (k + 1) * (k + 1));
  // The triangles are written as they are.
  for(auto f : faces(S.m))
    if(S.m.degree(f) == 3)
      for(auto h : CGAL::halfedges_around_face(halfedge(f, S.m), S.m))
      {
        const K::Point_3 q = S.m.point(target(h, S.m));
        BOOST_CHECK(corners.count({{{q.x(), q.y(), q.z()}}, {{S.uv[h].x(), S.uv[h].y()}}}) == 1);
      }
}

// The SVG is well-formed XML with one polygon per face, red cut edges, and the two poles
// marked +1.
BOOST_AUTO_TEST_CASE(texture_svg_parses_with_one_polygon_per_face)
{
  const Solved_sphere& S = extended_sphere();
  const std::string path = out_path("sphere.svg");
  const QC::Texture_svg_report r = QC::write_texture_svg(path, S.m, S.uv);
  BOOST_CHECK_EQUAL(r.polygons, num_faces(S.m));
  BOOST_CHECK_EQUAL(r.quads, 10u);
  BOOST_CHECK_GT(r.cut_edges, 0u);
  BOOST_CHECK_GT(r.grid_lines, 10u);
  boost::property_tree::ptree tree;
  BOOST_REQUIRE_NO_THROW(boost::property_tree::read_xml(path, tree));
  std::size_t polygons = 0, quads = 0, labels = 0;
  for(const auto& g : tree.get_child("svg"))
    if(g.first == "g")
      for(const auto& e : g.second)
      {
        if(e.first == "polygon")
        {
          ++polygons;
          quads += e.second.get<std::string>("<xmlattr>.class") == "q";
        }
        if(e.first == "text") labels += e.second.get_value<std::string>() == "+1";
      }
  BOOST_CHECK_EQUAL(polygons, num_faces(S.m));
  BOOST_CHECK_EQUAL(quads, 10u);
  BOOST_CHECK_EQUAL(r.singularities, 2u); // the two stars; nothing else is singular
  BOOST_CHECK_EQUAL(labels, 2u);
}

// Classic QuadCover leaves the two poles as vertices of index +1 in the map.
BOOST_AUTO_TEST_CASE(texture_svg_marks_the_classic_poles)
{
  const Solved_sphere& S = classic_sphere();
  const QC::Texture_svg_report r = QC::write_texture_svg(out_path("sphere_classic.svg"), S.m, S.uv);
  BOOST_CHECK_EQUAL(r.quads, 0u);
  BOOST_CHECK_EQUAL(r.polygons, num_faces(S.m));
}

// The cube-projection cross field: eight cones of index +1/4 marked in the texture domain.
BOOST_AUTO_TEST_CASE(texture_svg_marks_eight_cones)
{
  Mesh m;
  QC::make_icosphere(m, 3);
  auto frames = frame_map(m);
  QC::cube_projection_frame_field(m, frames);
  UV uv = m.add_property_map<halfedge_descriptor, K::Point_2>("h:uv", K::Point_2(0, 0)).first;
  QC::parameterize_with_quad_stars(m, frames, uv, QC::parameters::symmetry_order(4));
  const QC::Texture_svg_report r = QC::write_texture_svg(out_path("sphere_cube.svg"), m, uv);
  BOOST_CHECK_EQUAL(r.singularities, 8u);
  boost::property_tree::ptree tree;
  BOOST_REQUIRE_NO_THROW(boost::property_tree::read_xml(out_path("sphere_cube.svg"), tree));
  // Seen along a cube diagonal, four of the eight cones (the corners of the cube) face the
  // viewer and four are behind the sphere: only the four are drawn.
  const QC::Render_report p = QC::render_png(out_path("sphere_cube.png"), m, uv, QC::parameters::combine(
    QC::parameters::view_direction(1, 1.1, 1.2), QC::parameters::mark_singularities(true)));
  BOOST_CHECK_EQUAL(p.marks, 8u);
  BOOST_CHECK_EQUAL(p.visible_marks, 4u);
}

// The PNG decodes with the requested size; seen from above the north pole, the extended map's
// checker cells run into the pole (many cells on a small circle around it), the classic map's
// do not (v is almost constant there).
BOOST_AUTO_TEST_CASE(png_render_decodes_and_shows_the_vortex)
{
  const int w = 400, h = 300;
  std::size_t flips[2];
  for(int extended = 0; extended < 2; ++extended)
  {
    const Solved_sphere& S = extended ? extended_sphere() : classic_sphere();
    const std::string path = out_path(extended ? "sphere_extended.png" : "sphere_classic.png");
    const QC::Render_report r = QC::render_png(path, S.m, S.uv, QC::parameters::combine(
      QC::parameters::image_size(w, h), QC::parameters::view_direction(0, 0, 1),
      QC::parameters::texture_pattern(QC::Texture_pattern::checker)));
    BOOST_CHECK_EQUAL(r.width, w);
    BOOST_CHECK_EQUAL(r.height, h);
    BOOST_CHECK_GT(r.covered_pixels, std::size_t(0.5 * 3.14 * 0.46 * h * 0.46 * h)); // the disc of the sphere
    boost::gil::rgb8_image_t img;
    BOOST_REQUIRE_NO_THROW(boost::gil::read_image(path, img, boost::gil::png_tag()));
    BOOST_CHECK_EQUAL(img.width(), w);
    BOOST_CHECK_EQUAL(img.height(), h);
    const auto v = boost::gil::const_view(img);
    BOOST_CHECK_GT(luminance(v, 0, 0), 250); // background
    // The pole is at the image centre; the sphere's radius is 0.46 h.
    // Several circles, as one may run along a cell border: the fewest flips count.
    flips[extended] = std::size_t(-1);
    for(double f : {0.15, 0.2, 0.3, 0.35}) flips[extended] = (std::min)(flips[extended], flips_on_circle(v, w / 2.0, h / 2.0, f * 0.46 * h));
  }
  BOOST_TEST_MESSAGE("checker flips around the pole: classic " << flips[0] << ", extended " << flips[1]);
  BOOST_CHECK_GE(flips[1], 24u); // the period of v around the pole (38 here): one cell per unit
  BOOST_CHECK_LE(flips[0], 16u); // only where a cut path crosses (v jumps by its gap)
}

// Singularities as dots: the render with marks differs from the one without near the pole.
BOOST_AUTO_TEST_CASE(png_render_marks_and_automatic_view)
{
  const Solved_sphere& S = extended_sphere();
  const QC::Render_report r = QC::render_png(out_path("sphere_marks.png"), S.m, S.uv, QC::parameters::combine(
    QC::parameters::image_size(120, 100), QC::parameters::mark_singularities(true), QC::parameters::supersampling(1)));
  BOOST_CHECK_EQUAL(r.marks, 2u);
  BOOST_CHECK_GT(r.view[2], 0.5); // the automatic view looks down on the north pole
  BOOST_CHECK_GT(r.covered_pixels, 3000u);
  // With the mesh edges drawn: more dark pixels than without.
  auto dark = [](const std::string& path) {
    boost::gil::rgb8_image_t img;
    boost::gil::read_image(path, img, boost::gil::png_tag());
    const auto v = boost::gil::const_view(img);
    std::size_t n = 0;
    for(int y = 0; y < v.height(); ++y)
      for(int x = 0; x < v.width(); ++x) n += luminance(v, x, y) < 60;
    return n;
  };
  const auto options = QC::parameters::combine(QC::parameters::image_size(300, 300), QC::parameters::texture_pattern(QC::Texture_pattern::checker));
  QC::render_png(out_path("sphere_plain.png"), S.m, S.uv, options);
  QC::render_png(out_path("sphere_edges.png"), S.m, S.uv, QC::parameters::combine(options, QC::parameters::draw_edges(true)));
  BOOST_CHECK_GT(dark(out_path("sphere_edges.png")), dark(out_path("sphere_plain.png")) + 1000);
}

// Bad input: clear errors, and no file left behind.
BOOST_AUTO_TEST_CASE(output_errors)
{
  const Solved_sphere& S = extended_sphere();
  const std::string nowhere = "/nonexistent-directory/out";
  BOOST_CHECK_THROW(QC::render_png(nowhere + ".png", S.m, S.uv), QC::Invalid_input);
  BOOST_CHECK_THROW(QC::write_texture_svg(nowhere + ".svg", S.m, S.uv), QC::Invalid_input);
  BOOST_CHECK_THROW(QC::write_tessellated_obj(nowhere + ".obj", S.m, S.uv), QC::Invalid_input);
  const std::string p = out_path("bad.png");
  std::remove(p.c_str());
  BOOST_CHECK_THROW(QC::render_png(p, S.m, S.uv, QC::parameters::image_size(0, 10)), QC::Invalid_input);
  BOOST_CHECK_THROW(QC::render_png(p, S.m, S.uv, QC::parameters::image_size(100, 20000)), QC::Invalid_input);
  BOOST_CHECK_THROW(QC::render_png(p, S.m, S.uv, QC::parameters::view_direction(0, 0, 0)), QC::Invalid_input);
  BOOST_CHECK_THROW(QC::render_png(p, S.m, S.uv, QC::parameters::view_direction(0, std::nan(""), 1)), QC::Invalid_input);
  BOOST_CHECK_THROW(QC::render_png(p, S.m, S.uv, QC::parameters::supersampling(9)), QC::Invalid_input);
  BOOST_CHECK_THROW(QC::render_png(p, S.m, S.uv, QC::parameters::combine(QC::parameters::image_size(16384, 16384),
                                                                        QC::parameters::supersampling(1))), QC::Invalid_input);
  BOOST_CHECK(!exists(p));
  BOOST_CHECK_THROW(QC::write_tessellated_obj(out_path("bad.obj"), S.m, S.uv, QC::parameters::tessellation_level(0)), QC::Invalid_input);
  BOOST_CHECK(!exists(out_path("bad.obj")));
  // A texture coordinate that is not finite.
  Mesh m = S.m;
  UV uv = m.property_map<halfedge_descriptor, K::Point_2>("h:uv").first;
  uv[halfedge(*faces(m).begin(), m)] = K::Point_2(std::numeric_limits<double>::infinity(), 0);
  BOOST_CHECK_THROW(QC::render_png(p, m, uv), QC::Invalid_input);
  BOOST_CHECK_THROW(QC::write_texture_svg(out_path("bad.svg"), m, uv), QC::Invalid_input);
  BOOST_CHECK_THROW(QC::write_tessellated_obj(out_path("bad.obj"), m, uv), QC::Invalid_input);
  BOOST_CHECK(!exists(p) && !exists(out_path("bad.svg")) && !exists(out_path("bad.obj")));
  // A point that is not finite.
  Mesh bad = S.m;
  bad.point(*vertices(bad).begin()) = K::Point_3(std::nan(""), 0, 0);
  UV buv = bad.property_map<halfedge_descriptor, K::Point_2>("h:uv").first;
  BOOST_CHECK_THROW(QC::render_png(p, bad, buv), QC::Invalid_input);
  // A face that is neither a triangle nor a star quad.
  Mesh q;
  const auto a = q.add_vertex(K::Point_3(0, 0, 0)), b = q.add_vertex(K::Point_3(1, 0, 0)), c = q.add_vertex(K::Point_3(1, 1, 0)),
             d = q.add_vertex(K::Point_3(0, 1, 0));
  q.add_face(a, b, c, d);
  UV quv = q.add_property_map<halfedge_descriptor, K::Point_2>("h:uv", K::Point_2(0, 0)).first;
  BOOST_CHECK_THROW(QC::render_png(p, q, quv), QC::Invalid_input);
  BOOST_CHECK_THROW(QC::write_texture_svg(out_path("bad.svg"), q, quv), QC::Invalid_input);
  Mesh empty;
  UV euv = empty.add_property_map<halfedge_descriptor, K::Point_2>("h:uv", K::Point_2(0, 0)).first;
  BOOST_CHECK_THROW(QC::render_png(p, empty, euv), QC::Invalid_input);
}

// One policy for every output file: written through symbolic links (the link stays), never
// replacing a special file, a directory refused, nothing partial left when a write fails, and
// sizes bounded before writing.
BOOST_AUTO_TEST_CASE(output_file_policy)
{
  namespace fs = std::filesystem;
  const Solved_sphere& S = extended_sphere();
  const fs::path dir = fs::path(out_path("policy"));
  fs::remove_all(dir);
  fs::create_directories(dir);
  // through a link to an existing file, and to one that does not exist yet
  const fs::path target = dir / "target.obj", link = dir / "link.obj", fresh = dir / "fresh.obj", fresh_link = dir / "fresh_link.obj";
  { std::ofstream(target) << "old\n"; }
  fs::create_symlink("target.obj", link);
  fs::create_symlink("fresh.obj", fresh_link);
  QC::write_obj(link.string(), S.m, S.uv);
  QC::write_obj(fresh_link.string(), S.m, S.uv);
  BOOST_CHECK(fs::is_symlink(fs::symlink_status(link)));
  BOOST_CHECK(fs::is_symlink(fs::symlink_status(fresh_link)));
  BOOST_CHECK_GT(fs::file_size(target), 100u);
  BOOST_CHECK_GT(fs::file_size(fresh), 100u);
  BOOST_CHECK(!fs::exists(dir / "target.obj.part"));
  // a directory is refused; a link to a link to nothing cannot be resolved
  BOOST_CHECK_THROW(QC::write_obj(dir.string(), S.m, S.uv), QC::Invalid_input);
  fs::create_symlink("nothing.obj", dir / "second.obj");
  fs::create_symlink("second.obj", dir / "first.obj");
  BOOST_CHECK_THROW(QC::write_obj((dir / "first.obj").string(), S.m, S.uv), QC::Invalid_input);
  // a device is written, not replaced: /dev/full fails every write
  if(fs::exists("/dev/full"))
  {
    BOOST_CHECK_THROW(QC::write_obj("/dev/full", S.m, S.uv), QC::Invalid_input);
    BOOST_CHECK_THROW(QC::render_png("/dev/full", S.m, S.uv), QC::Invalid_input);
    BOOST_CHECK(fs::is_character_file("/dev/full"));
  }
  // a tessellation that would write more than 1 GiB is refused before writing
  const fs::path big = dir / "big.obj";
  BOOST_CHECK_THROW(QC::write_tessellated_obj(big.string(), S.m, S.uv, QC::parameters::tessellation_level(1024)), QC::Invalid_input);
  BOOST_CHECK(!fs::exists(big) && !fs::exists(dir / "big.obj.part"));
}

namespace {

// The files of `dir` whose name contains ".part" (temporaries, or the caller's own).
std::vector<std::string> part_files(const std::filesystem::path& dir)
{
  std::vector<std::string> out;
  for(const auto& e : std::filesystem::directory_iterator(dir))
    if(e.path().filename().string().find(".part") != std::string::npos) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::string contents(const std::filesystem::path& p)
{
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

} // namespace

// An output never touches a file that is not its own temporary: the caller's FILE.part stays as
// it is (on success and on failure), two writers of one file each have their own temporary and
// the file ends as one of them wrote it, never a mix, and a signal removes the temporaries.
BOOST_AUTO_TEST_CASE(outputs_touch_no_other_file)
{
  namespace fs = std::filesystem;
  namespace qi = QC::internal;
  const Solved_sphere& S = extended_sphere();
  const fs::path dir = fs::path(out_path("own_files"));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path obj = dir / "x.obj", part = dir / "x.obj.part";
  { std::ofstream(part) << "the caller's file\n"; }
  QC::write_obj(obj.string(), S.m, S.uv);
  BOOST_CHECK_GT(fs::file_size(obj), 100u);
  BOOST_CHECK_EQUAL(contents(part), "the caller's file\n");
  BOOST_CHECK_NO_THROW(qi::check_output_path(obj.string()));
  BOOST_CHECK_THROW(QC::write_tessellated_obj(obj.string(), S.m, S.uv, QC::parameters::tessellation_level(1024)), QC::Invalid_input);
  BOOST_CHECK_EQUAL(contents(part), "the caller's file\n");
  BOOST_CHECK(part_files(dir) == std::vector<std::string>{"x.obj.part"});

  // two writers at once: distinct temporaries; the file is one writer's text, whole
  const std::string a(100000, 'a'), b(200000, 'b');
  {
    qi::Output_file first(obj.string(), "first"), second(obj.string(), "second");
    BOOST_CHECK_EQUAL(part_files(dir).size(), 3u); // the caller's and two temporaries
    first.stream() << a;
    second.stream() << b;
    second.commit();
    BOOST_CHECK(contents(obj) == b);
    first.commit();
  }
  BOOST_CHECK(contents(obj) == a);
  BOOST_CHECK(part_files(dir) == std::vector<std::string>{"x.obj.part"});
  // a writer that is not committed leaves the old file and no temporary
  {
    qi::Output_file abandoned(obj.string(), "abandoned");
    abandoned.stream() << b;
  }
  BOOST_CHECK(contents(obj) == a);
  BOOST_CHECK(part_files(dir) == std::vector<std::string>{"x.obj.part"});

  // SIGTERM or SIGINT while a file is written: the temporary is removed, the process ends by the signal
  for(int sig : {SIGTERM, SIGINT})
  {
    std::cout.flush();
    struct sigaction default_child = {}, test_child = {};
    default_child.sa_handler = SIG_DFL;
    ::sigaction(SIGCHLD, &default_child, &test_child); // the test framework's handler, if any, is put back below
    const pid_t child = ::fork();
    if(child == 0)
    {
      std::signal(sig, SIG_DFL);
      qi::remove_temporaries_on_signals();
      qi::Output_file killed((dir / "killed.obj").string(), "killed");
      killed.stream() << b << std::flush;
      std::raise(sig);
      ::_exit(0); // not reached
    }
    int status = 0;
    const pid_t waited = child > 0 ? ::waitpid(child, &status, 0) : -1;
    ::sigaction(SIGCHLD, &test_child, nullptr);
    BOOST_REQUIRE_GT(child, 0);
    BOOST_REQUIRE_EQUAL(waited, child);
    BOOST_CHECK(WIFSIGNALED(status) && WTERMSIG(status) == sig);
    BOOST_CHECK(!fs::exists(dir / "killed.obj"));
    BOOST_CHECK(part_files(dir) == std::vector<std::string>{"x.obj.part"});
  }
}

// What a path names: an open descriptor (/dev/stdout, /proc/self/fd/N) is written in place,
// appended to, never replaced; two paths are one file by identity, relative or absolute.
BOOST_AUTO_TEST_CASE(output_paths_by_identity)
{
  namespace fs = std::filesystem;
  namespace qi = QC::internal;
  const fs::path dir = fs::absolute(fs::path(out_path("identity")));
  fs::remove_all(dir);
  fs::create_directories(dir);
  BOOST_CHECK(qi::through_open_descriptor("/dev/stdout"));
  BOOST_CHECK(qi::through_open_descriptor("/proc/self/fd/1"));
  BOOST_CHECK(!qi::through_open_descriptor((dir / "plain.json").string()));
  // a regular file reached through a descriptor: appended to, the same file (inode) afterwards
  const fs::path log = dir / "log.json";
  { std::ofstream(log) << "before\n"; }
  const int fd = ::open(log.c_str(), O_WRONLY | O_APPEND);
  BOOST_REQUIRE_GE(fd, 0);
  const auto before = qi::file_identity(log.string());
  {
    qi::Output_file through("/proc/self/fd/" + std::to_string(fd), "report");
    through.stream() << "report\n";
    through.commit();
  }
  ::close(fd);
  BOOST_CHECK_EQUAL(contents(log), "before\nreport\n");
  BOOST_CHECK_EQUAL(qi::file_identity(log.string()).inode, before.inode);
  // one file under several names; special files are never "the same file" as another output
  const fs::path here = fs::current_path();
  fs::current_path(dir);
  BOOST_CHECK(qi::same_file(qi::file_identity("./x.obj"), qi::file_identity("x.obj")));
  BOOST_CHECK(qi::same_file(qi::file_identity("x.obj"), qi::file_identity((dir / "sub" / ".." / "x.obj").string())));
  BOOST_CHECK(!qi::same_file(qi::file_identity("x.obj"), qi::file_identity("y.obj")));
  fs::create_symlink("log.json", "link.json");
  BOOST_CHECK(qi::same_file(qi::file_identity("link.json"), qi::file_identity(log.string())));
  BOOST_CHECK(!qi::same_file(qi::file_identity("/dev/null"), qi::file_identity("/dev/null")));
  fs::current_path(here);
}

// Genericity: a uv map of exact points (Exact_predicates_exact_constructions_kernel) gives the
// same OBJ as the double map it was copied from.
BOOST_AUTO_TEST_CASE(obj_with_exact_uv_map)
{
  using EK = CGAL::Exact_predicates_exact_constructions_kernel;
  const Solved_sphere& S = extended_sphere();
  Mesh m = S.m;
  const UV uv = m.property_map<halfedge_descriptor, K::Point_2>("h:uv").first;
  auto exact_uv = m.add_property_map<halfedge_descriptor, EK::Point_2>("h:exact_uv", EK::Point_2(0, 0)).first;
  for(auto h : halfedges(m)) exact_uv[h] = EK::Point_2(uv[h].x(), uv[h].y());
  std::ostringstream from_double, from_exact;
  QC::write_obj(from_double, m, uv);
  QC::write_obj(from_exact, m, exact_uv);
  BOOST_CHECK_GT(from_double.str().size(), 100u);
  BOOST_CHECK(from_exact.str() == from_double.str());
  const std::string path = out_path("sphere_exact_uv.obj");
  QC::write_obj(path, m, exact_uv);
  const Obj o = read_obj(path);
  BOOST_CHECK_EQUAL(o.f.size(), num_faces(m));
  BOOST_CHECK_GT(o.vt.size(), 0u);
}

// Genericity: a mesh with a vertex point map given explicitly (here the mesh's own, scaled
// by 1e-6 through a function map) gives the same picture size and the same polygons.
BOOST_AUTO_TEST_CASE(outputs_with_vertex_point_map)
{
  const Solved_sphere& S = extended_sphere();
  auto scaled = boost::make_function_property_map<vertex_descriptor>(
    [&](vertex_descriptor v) { const K::Point_3& p = S.m.point(v); return K::Point_3(1e-6 * p.x(), 1e-6 * p.y(), 1e-6 * p.z()); });
  const QC::Render_report r = QC::render_png(out_path("sphere_small.png"), S.m, S.uv, QC::parameters::combine(
    QC::parameters::image_size(200, 150), CGAL::parameters::vertex_point_map(scaled)));
  BOOST_CHECK_GT(r.covered_pixels, 5000u);
  const QC::Tessellated_obj_report t = QC::write_tessellated_obj(out_path("sphere_small.obj"), S.m, S.uv,
    QC::parameters::combine(QC::parameters::tessellation_level(2), CGAL::parameters::vertex_point_map(scaled)));
  BOOST_CHECK_EQUAL(t.triangles, num_faces(S.m) - 10 + 10 * 8);
}

// ---------------------------------------------------------------------------------------------
// The quad mesh of the integer-grid map (extract_quad_mesh()).

namespace {

using Location = std::pair<face_descriptor, std::array<double, 3>>;

struct Extracted
{
  Mesh q;
  QC::Quad_mesh_extraction_report report;
  Mesh::Property_map<vertex_descriptor, Location> location;
  Mesh::Property_map<face_descriptor, std::vector<face_descriptor>> cover;
};

template <class NP>
Extracted extract_with(const Mesh& m, const UV& uv, const NP& np)
{
  Extracted e;
  e.location = e.q.add_property_map<vertex_descriptor, Location>("v:location").first;
  e.cover = e.q.add_property_map<face_descriptor, std::vector<face_descriptor>>("f:cover").first;
  e.report = QC::extract_quad_mesh(m, uv, e.q, QC::parameters::combine(np, QC::parameters::vertex_location_map(e.location), QC::parameters::face_cover_map(e.cover)));
  return e;
}

Extracted extract(const Mesh& m, const UV& uv) { return extract_with(m, uv, QC::parameters::quad_smoothing_iterations(0)); }

// The corners of m that a location's barycentric coordinates refer to: a triangle's, or on a
// degenerate quad those of its triangle (p, a_k, a_{k+1}), p the target of its inner halfedge.
std::vector<vertex_descriptor> location_corners(const Mesh& m, face_descriptor f)
{
  const halfedge_descriptor h0 = halfedge(f, m);
  if(m.degree(f) == 3) return {source(h0, m), target(h0, m), target(next(h0, m), m)};
  for(halfedge_descriptor h : CGAL::halfedges_around_face(h0, m))
    if(is_border(opposite(h, m), m)) return {target(h, m), target(next(h, m), m), target(next(next(h, m), m), m)};
  return {};
}

K::Point_3 location_point(const Mesh& m, const Location& L)
{
  const std::vector<vertex_descriptor> corners = location_corners(m, L.first);
  K::Vector_3 p(0, 0, 0);
  for(std::size_t i = 0; i < corners.size(); ++i) p = p + L.second[i] * (m.point(corners[i]) - CGAL::ORIGIN);
  return CGAL::ORIGIN + p;
}

// A map solved with every cone on an integer point (the extraction's input).
UV solve_for_quads(Mesh& m, const Mesh::Property_map<face_descriptor, Frame>& frames, double density = 0)
{
  UV uv = m.add_property_map<halfedge_descriptor, K::Point_2>("h:uv", K::Point_2(0, 0)).first;
  const auto np = QC::parameters::integer_singularities(true);
  const auto r = density > 0 ? QC::parameterize_with_quad_stars(m, frames, uv, QC::parameters::combine(np, QC::parameters::density(density)))
                             : QC::parameterize_with_quad_stars(m, frames, uv, np);
  BOOST_REQUIRE_EQUAL(r.parameterization.flipped_faces, 0u);
  BOOST_REQUIRE(r.check.ok());
  return uv;
}

// What every extraction of a fold-free map must hold: complete, a valid polygon mesh of the
// expected Euler characteristic; every vertex on the surface where its location says, and
// every vertex that is neither on a border nor a pole at an integer point of the map; the
// covers together are every face of the map.
void check_extraction(const Mesh& m, const UV& uv, const Extracted& e, long chi, const std::string& name)
{
  BOOST_TEST_CONTEXT(name)
  {
    const QC::Quad_mesh_extraction_report& r = e.report;
    BOOST_CHECK(r.complete());
    BOOST_CHECK_EQUAL(r.unextracted_faces.size(), 0u);
    BOOST_CHECK(CGAL::is_valid_polygon_mesh(e.q));
    BOOST_CHECK_EQUAL(euler_characteristic(e.q), chi);
    BOOST_CHECK_EQUAL(r.euler_characteristic, chi);
    BOOST_CHECK_EQUAL(r.faces, num_faces(e.q));
    BOOST_CHECK_EQUAL(r.quads + r.triangles + r.other_polygons, num_faces(e.q));
    std::size_t off_grid = 0, off_surface = 0;
    for(vertex_descriptor v : vertices(e.q))
    {
      const Location& L = e.location[v];
      double sum = 0;
      for(int i = 0; i < 3; ++i)
      {
        BOOST_CHECK(L.second[std::size_t(i)] >= -1e-12 && L.second[std::size_t(i)] <= 1 + 1e-12);
        sum += L.second[std::size_t(i)];
      }
      BOOST_CHECK_CLOSE_FRACTION(sum, 1.0, 1e-12);
      off_surface += std::sqrt(CGAL::squared_distance(location_point(m, L), e.q.point(v))) > 1e-9;
      if(is_border(v, e.q) || (m.degree(L.first) == 4 && L.second[0] > 1 - 1e-9)) continue; // border point, pole
      const std::array<double, 2> x = QC::evaluate_uv(m, uv, L.first, L.second);
      off_grid += std::abs(x[0] - std::round(x[0])) > 1e-6 || std::abs(x[1] - std::round(x[1])) > 1e-6;
    }
    BOOST_CHECK_EQUAL(off_surface, 0u);
    BOOST_CHECK_EQUAL(off_grid, 0u);
    std::set<face_descriptor> covered;
    for(face_descriptor f : faces(e.q))
    {
      BOOST_CHECK(!e.cover[f].empty());
      covered.insert(e.cover[f].begin(), e.cover[f].end());
    }
    BOOST_CHECK_EQUAL(covered.size(), num_faces(m));
  }
}

} // namespace

// Torus of revolution with the field along its circles: a regular grid, every vertex of valence
// 4, as many quads as the area of the fundamental domain of the two integer periods (their
// determinant) and as the map's parameter area.
BOOST_AUTO_TEST_CASE(quad_mesh_of_the_torus_is_a_regular_grid)
{
  Mesh m;
  QC::make_torus(m, 3, 1, 48, 16);
  auto frames = frame_map(m);
  QC::rotation_frame_field(m, QC::Axis::z, frames);
  UV uv = m.add_property_map<halfedge_descriptor, K::Point_2>("h:uv", K::Point_2(0, 0)).first;
  const auto r = QC::parameterize_with_quad_stars(m, frames, uv, QC::parameters::combine(QC::parameters::integer_singularities(true), QC::parameters::density(2.0)));
  BOOST_REQUIRE_EQUAL(r.parameterization.cut_paths.size(), 2u);
  const auto& g0 = r.parameterization.cut_paths[0].gap;
  const auto& g1 = r.parameterization.cut_paths[1].gap;
  const double periods = std::abs(g0[0] * g1[1] - g0[1] * g1[0]);
  BOOST_REQUIRE_GT(periods, 100);
  const Extracted e = extract(m, uv);
  check_extraction(m, uv, e, 0, "torus");
  BOOST_CHECK_EQUAL(double(e.report.quads), periods);
  BOOST_CHECK_EQUAL(e.report.faces, e.report.quads);
  BOOST_CHECK_EQUAL(e.report.irregular_vertices, 0u);
  BOOST_CHECK_CLOSE_FRACTION(e.report.parameter_area, double(e.report.quads), 1e-9);
  BOOST_CHECK_GT(e.report.min_quad_angle, 60.0);
}

// The sphere's height field, both poles resolved: two pole vertices, each with a fan of exactly
// its star's period of triangles; every other vertex of valence 4; closed, manifold, χ = 2.
BOOST_AUTO_TEST_CASE(quad_mesh_of_the_sphere_has_two_pole_fans)
{
  Mesh m;
  QC::make_icosphere(m, 4);
  auto frames = frame_map(m);
  QC::height_frame_field(m, QC::Axis::z, frames);
  UV uv = m.add_property_map<halfedge_descriptor, K::Point_2>("h:uv", K::Point_2(0, 0)).first;
  const auto r = QC::parameterize_with_quad_stars(m, frames, uv, QC::parameters::integer_singularities(true));
  BOOST_REQUIRE_EQUAL(r.stars.size(), 2u);
  const Extracted e = extract(m, uv);
  check_extraction(m, uv, e, 2, "sphere");
  std::size_t fan = 0;
  for(const QC::Quad_star& s : r.stars) fan += std::size_t(std::lround(std::abs(s.period[0]) + std::abs(s.period[1])));
  BOOST_CHECK_EQUAL(e.report.pole_vertices, 2u);
  BOOST_CHECK_EQUAL(e.report.pole_triangles, fan);
  BOOST_CHECK_EQUAL(e.report.triangles, fan);
  BOOST_CHECK_EQUAL(e.report.other_polygons, 0u);
  BOOST_CHECK_EQUAL(e.report.irregular_vertices, 2u);
  BOOST_CHECK_EQUAL(e.report.boundary_loops, 0u);
  std::size_t poles = 0;
  for(vertex_descriptor v : vertices(e.q))
    if(degree(v, e.q) != 4)
    {
      ++poles;
      BOOST_CHECK_EQUAL(2 * degree(v, e.q), fan);
    }
  BOOST_CHECK_EQUAL(poles, 2u);
}

// The icosphere with the cube-projection cross field: 8 vertices of valence 3 (the cones of
// index +1/4), every other vertex of valence 4, all quads, as many as the parameter area.
BOOST_AUTO_TEST_CASE(quad_mesh_of_the_cube_field_has_eight_valence_three_corners)
{
  Mesh m;
  QC::make_icosphere(m, 4);
  auto frames = frame_map(m);
  QC::cube_projection_frame_field(m, frames);
  const UV uv = solve_for_quads(m, frames);
  const Extracted e = extract(m, uv);
  check_extraction(m, uv, e, 2, "cube field");
  BOOST_CHECK_EQUAL(e.report.interior_valences.size(), 2u);
  BOOST_CHECK_EQUAL(e.report.interior_valences.at(3), 8u);
  BOOST_CHECK_EQUAL(e.report.faces, e.report.quads);
  BOOST_CHECK_CLOSE_FRACTION(e.report.parameter_area, double(e.report.quads), 1e-9);
}

// Real meshes: genus 3 with the smoothest field (cones of ±1/4 become vertices of valence 3
// and 5), and an open mesh with stars, saddles and a border (sin x cos y with its height field).
BOOST_AUTO_TEST_CASE(quad_mesh_of_genus_three_and_open_meshes)
{
  {
    Mesh m = read_mesh("3holes.off");
    auto frames = frame_map(m);
    QC::smoothest_frame_field(m, frames);
    const UV uv = solve_for_quads(m, frames);
    const Extracted e = extract(m, uv);
    check_extraction(m, uv, e, -4, "3holes smooth");
    BOOST_CHECK_EQUAL(e.report.faces, e.report.quads);
    BOOST_CHECK_GT(e.report.interior_valences.count(3) + e.report.interior_valences.count(5), 0u);
    BOOST_CHECK_CLOSE_FRACTION(e.report.parameter_area, double(e.report.quads), 1e-9);
  }
  {
    Mesh m;
    QC::make_sin_cos_graph(m, 8);
    const long chi = euler_characteristic(m);
    auto frames = frame_map(m);
    QC::height_frame_field(m, QC::Axis::z, frames);
    const UV uv = solve_for_quads(m, frames);
    const Extracted e = extract(m, uv);
    check_extraction(m, uv, e, chi, "sin cos graph");
    BOOST_CHECK_EQUAL(e.report.boundary_loops, 1u);
    BOOST_CHECK_GT(e.report.pole_triangles, 0u);
  }
}

// The same map with its vertices and faces in reverse order gives the same quad mesh, up to
// renumbering.
BOOST_AUTO_TEST_CASE(quad_mesh_is_independent_of_the_input_order)
{
  Mesh m;
  QC::make_icosphere(m, 3);
  auto frames = frame_map(m);
  QC::cube_projection_frame_field(m, frames);
  const UV uv = solve_for_quads(m, frames);
  Mesh r;
  UV ruv = r.add_property_map<halfedge_descriptor, K::Point_2>("h:uv", K::Point_2(0, 0)).first;
  std::vector<vertex_descriptor> old(vertices(m).begin(), vertices(m).end()), now(num_vertices(m));
  for(std::size_t i = old.size(); i-- > 0;) now[i] = r.add_vertex(m.point(old[i]));
  std::vector<face_descriptor> fs(faces(m).begin(), faces(m).end());
  for(std::size_t i = fs.size(); i-- > 0;)
  {
    std::vector<vertex_descriptor> c;
    std::vector<K::Point_2> x;
    for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(fs[i], m), m))
    {
      c.push_back(now[std::size_t(target(h, m))]);
      x.push_back(uv[h]);
    }
    const face_descriptor f = r.add_face(c);
    BOOST_REQUIRE(f != Mesh::null_face());
    for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, r), r))
      for(std::size_t k = 0; k < c.size(); ++k)
        if(target(h, r) == c[k]) ruv[h] = x[k];
  }
  const Extracted a = extract(m, uv), b = extract(r, ruv);
  check_extraction(r, ruv, b, 2, "reversed");
  BOOST_CHECK_EQUAL(a.report.vertices, b.report.vertices);
  BOOST_CHECK_EQUAL(a.report.faces, b.report.faces);
  BOOST_CHECK(a.report.interior_valences == b.report.interior_valences);
  auto sorted_points = [](const Mesh& q) {
    std::vector<std::array<double, 3>> p;
    for(vertex_descriptor v : vertices(q)) p.push_back({{std::round(q.point(v).x() * 1e9), std::round(q.point(v).y() * 1e9), std::round(q.point(v).z() * 1e9)}});
    std::sort(p.begin(), p.end());
    return p;
  };
  BOOST_CHECK(sorted_points(a.q) == sorted_points(b.q));
}

// ---------------------------------------------------------------------------------------------
// The smoothing of the quad mesh on the surface (quad_smoothing_iterations()).

namespace {

using Feature_map = Mesh::Property_map<edge_descriptor, bool>;

// Whether the location lies on a feature edge or a border edge of m (on one, or at a vertex of one).
bool on_crease(const Mesh& m, const Feature_map* features, const Location& L)
{
  const std::vector<vertex_descriptor> c = location_corners(m, L.first);
  auto crease = [&](edge_descriptor e) { return is_border(e, m) || (features && (*features)[e]); };
  for(std::size_t i = 0; i < 3; ++i)
  {
    if(L.second[i] >= 1 - 1e-9)
    {
      for(halfedge_descriptor h : CGAL::halfedges_around_target(c[i], m))
        if(crease(edge(h, m))) return true;
      return false;
    }
    if(L.second[i] > 1e-9) continue;
    const auto h = CGAL::halfedge(c[(i + 1) % 3], c[(i + 2) % 3], m); // the side opposite corner i
    return h.second && crease(edge(h.first, m));
  }
  return false;
}

// The signed corner angles of quad f about the normals of the faces of m its corners lie in.
std::array<double, 4> signed_angles(const Mesh& m, const Extracted& e, face_descriptor f)
{
  std::vector<vertex_descriptor> v;
  for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, e.q), e.q)) v.push_back(target(h, e.q));
  K::Vector_3 n(0, 0, 0);
  for(vertex_descriptor x : v)
  {
    const std::vector<vertex_descriptor> c = location_corners(m, e.location[x].first);
    const K::Vector_3 a = CGAL::cross_product(m.point(c[1]) - m.point(c[0]), m.point(c[2]) - m.point(c[0]));
    n = n + a / std::sqrt(a.squared_length());
  }
  std::array<double, 4> angle;
  for(std::size_t k = 0; k < 4; ++k)
  {
    const K::Vector_3 x = e.q.point(v[(k + 1) % 4]) - e.q.point(v[k]), y = e.q.point(v[(k + 3) % 4]) - e.q.point(v[k]);
    angle[k] = std::atan2(CGAL::cross_product(x, y) * n / std::sqrt(n.squared_length()), x * y) * 180 / CGAL_PI;
  }
  return angle;
}

// Smoothed against not smoothed: the same connectivity, every vertex on the surface where its
// location says (within 1e-9 of the bounding box diagonal), no quad whose corners all turned
// the right way has one that does not, the mean deviation from 90° lower, and every vertex that
// was on a feature edge or a border still on one.
void check_smoothing(const Mesh& m, const UV& uv, const Feature_map* features, int iterations, const std::string& name)
{
  BOOST_TEST_CONTEXT(name)
  {
    const Extracted a = extract(m, uv);
    const Extracted b = features ? extract_with(m, uv, QC::parameters::combine(QC::parameters::quad_smoothing_iterations(iterations),
                                                                             QC::parameters::feature_edge_map(*features)))
                                 : extract_with(m, uv, QC::parameters::quad_smoothing_iterations(iterations));
    const QC::Quad_mesh_extraction_report &ra = a.report, &rb = b.report;
    BOOST_CHECK_EQUAL(ra.smoothing.iterations, 0);
    BOOST_CHECK(rb.smoothing.iterations > 0 && rb.smoothing.iterations <= iterations);
    BOOST_CHECK(CGAL::is_valid_polygon_mesh(b.q));
    BOOST_CHECK_EQUAL(rb.vertices, ra.vertices);
    BOOST_CHECK_EQUAL(rb.faces, ra.faces);
    BOOST_CHECK_EQUAL(rb.quads, ra.quads);
    BOOST_CHECK_EQUAL(rb.triangles, ra.triangles);
    BOOST_CHECK_EQUAL(rb.euler_characteristic, ra.euler_characteristic);
    BOOST_CHECK_EQUAL(euler_characteristic(b.q), euler_characteristic(a.q));
    BOOST_CHECK(rb.interior_valences == ra.interior_valences);
    BOOST_CHECK_EQUAL(rb.boundary_loops, ra.boundary_loops);
    std::size_t other_faces = 0;
    for(face_descriptor f : faces(a.q))
    {
      std::vector<vertex_descriptor> fa, fb;
      for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, a.q), a.q)) fa.push_back(target(h, a.q));
      for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, b.q), b.q)) fb.push_back(target(h, b.q));
      other_faces += fa != fb;
    }
    BOOST_CHECK_EQUAL(other_faces, 0u);
    CGAL::Bbox_3 box;
    for(vertex_descriptor v : vertices(m)) box += m.point(v).bbox();
    const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) + CGAL::square(box.zmax() - box.zmin()));
    std::size_t off_surface = 0, off_crease = 0, crease_vertices = 0, moved = 0;
    for(vertex_descriptor v : vertices(b.q))
    {
      const Location& L = b.location[v];
      for(double x : L.second) BOOST_CHECK(x >= -1e-12 && x <= 1 + 1e-12);
      BOOST_CHECK_CLOSE_FRACTION(L.second[0] + L.second[1] + L.second[2], 1.0, 1e-12);
      off_surface += std::sqrt(CGAL::squared_distance(location_point(m, L), b.q.point(v))) > 1e-9 * diagonal;
      moved += b.q.point(v) != a.q.point(v);
      if(!on_crease(m, features, a.location[v])) continue;
      ++crease_vertices;
      off_crease += !on_crease(m, features, L);
    }
    BOOST_CHECK_EQUAL(off_surface, 0u);
    BOOST_CHECK_EQUAL(off_crease, 0u);
    BOOST_CHECK_GT(moved, num_vertices(b.q) / 2);
    std::size_t turned = 0;
    for(face_descriptor f : faces(a.q))
    {
      if(a.q.degree(f) != 4) continue;
      const std::array<double, 4> before = signed_angles(m, a, f), after = signed_angles(m, b, f);
      if(*std::min_element(before.begin(), before.end()) > 0) turned += *std::min_element(after.begin(), after.end()) <= 0;
    }
    BOOST_CHECK_EQUAL(turned, 0u);
    BOOST_CHECK_CLOSE_FRACTION(rb.smoothing.mean_quad_angle_deviation_before, ra.mean_quad_angle_deviation, 1e-9);
    BOOST_CHECK_EQUAL(rb.smoothing.min_quad_angle_before, ra.min_quad_angle);
    BOOST_CHECK_LT(rb.mean_quad_angle_deviation, ra.mean_quad_angle_deviation);
    BOOST_CHECK_GE(rb.min_quad_angle, ra.min_quad_angle);
    BOOST_CHECK_EQUAL(rb.smoothing.surface_vertices + rb.smoothing.crease_vertices + rb.smoothing.fixed_vertices, rb.vertices);
    BOOST_CHECK_GE(rb.smoothing.crease_vertices + rb.smoothing.fixed_vertices, crease_vertices);
    BOOST_TEST_MESSAGE(name << ": quad angles " << ra.min_quad_angle << " to " << ra.max_quad_angle << ", mean |angle - 90| "
                            << ra.mean_quad_angle_deviation << " -> " << rb.min_quad_angle << " to " << rb.max_quad_angle << ", "
                            << rb.mean_quad_angle_deviation << " (" << rb.smoothing.seconds << " s)");
  }
}

} // namespace

// fandisk with its sharp edges as features (on iso-lines, the smooth field along them): the
// vertices on them slide along them.
BOOST_AUTO_TEST_CASE(quad_mesh_smoothing_on_fandisk_keeps_the_features)
{
  Mesh m = read_mesh("fandisk.off");
  Feature_map features = m.add_property_map<edge_descriptor, bool>("e:feature", false).first;
  BOOST_REQUIRE_GT(QC::detect_feature_edges(m, features).feature_edges, 0u);
  auto frames = frame_map(m);
  QC::smoothest_frame_field(m, frames, QC::parameters::feature_edge_map(features));
  UV uv = m.add_property_map<halfedge_descriptor, K::Point_2>("h:uv", K::Point_2(0, 0)).first;
  const auto r = QC::parameterize_with_quad_stars(m, frames, uv, QC::parameters::combine(QC::parameters::integer_singularities(true),
                                                                                        QC::parameters::feature_edge_map(features)));
  BOOST_REQUIRE_EQUAL(r.parameterization.flipped_faces, 0u);
  check_smoothing(m, uv, &features, 5, "fandisk");
}

// The torus of the shared data with the smooth field: a grid sheared the same way all round,
// which the global step of the smoothing straightens; an open mesh with poles and a border.
BOOST_AUTO_TEST_CASE(quad_mesh_smoothing_on_the_torus_and_an_open_mesh)
{
  {
    Mesh m = read_mesh("torus.off");
    auto frames = frame_map(m);
    QC::smoothest_frame_field(m, frames);
    const UV uv = solve_for_quads(m, frames);
    check_smoothing(m, uv, nullptr, 5, "torus");
    Mesh q;
    const auto r = QC::extract_quad_mesh(m, uv, q, QC::parameters::quad_smoothing_iterations(5));
    BOOST_CHECK_LT(r.mean_quad_angle_deviation, 0.5 * r.smoothing.mean_quad_angle_deviation_before);
    for(double scale : {1e-8, 1e8}) // the same map on the mesh scaled: the same angles
    {
      Mesh scaled = m;
      for(vertex_descriptor v : vertices(scaled)) scaled.point(v) = CGAL::ORIGIN + scale * (scaled.point(v) - CGAL::ORIGIN);
      const UV suv = scaled.property_map<halfedge_descriptor, K::Point_2>("h:uv").first;
      Mesh sq;
      const auto s = QC::extract_quad_mesh(scaled, suv, sq, QC::parameters::quad_smoothing_iterations(5));
      BOOST_CHECK_EQUAL(s.smoothing.iterations, r.smoothing.iterations);
      BOOST_CHECK_CLOSE_FRACTION(s.mean_quad_angle_deviation, r.mean_quad_angle_deviation, 1e-3);
      BOOST_CHECK_CLOSE_FRACTION(s.min_quad_angle, r.min_quad_angle, 1e-3);
    }
  }
  {
    Mesh m;
    QC::make_sin_cos_graph(m, 8);
    auto frames = frame_map(m);
    QC::height_frame_field(m, QC::Axis::z, frames);
    const UV uv = solve_for_quads(m, frames);
    check_smoothing(m, uv, nullptr, 5, "sin cos graph");
  }
  Mesh m;
  QC::make_icosphere(m, 2);
  auto frames = frame_map(m);
  QC::cube_projection_frame_field(m, frames);
  const UV uv = solve_for_quads(m, frames);
  Mesh q;
  BOOST_CHECK_THROW(QC::extract_quad_mesh(m, uv, q, QC::parameters::quad_smoothing_iterations(-1)), QC::Invalid_input);
  BOOST_CHECK_EQUAL(num_vertices(q), 0u);
}

// A map that is not an integer-grid map is refused, naming the edge or the cone; so is an output
// mesh that is not empty. The caller's output is left as it was.
BOOST_AUTO_TEST_CASE(quad_mesh_refuses_maps_that_are_not_integer_grid_maps)
{
  auto refused = [](const Mesh& m, const UV& uv, const std::string& expected) {
    Mesh q;
    try
    {
      QC::extract_quad_mesh(m, uv, q);
      BOOST_ERROR("accepted a map that is not an integer-grid map (" << expected << ")");
    }
    catch(const QC::Invalid_input& e)
    {
      BOOST_CHECK_MESSAGE(std::string(e.what()).find(expected) != std::string::npos, e.what());
    }
    BOOST_CHECK_EQUAL(num_vertices(q), 0u);
  };
  Mesh m;
  QC::make_icosphere(m, 3);
  auto frames = frame_map(m);
  QC::cube_projection_frame_field(m, frames);
  UV uv = m.add_property_map<halfedge_descriptor, K::Point_2>("h:uv", K::Point_2(0, 0)).first;
  QC::parameterize(m, frames, uv, QC::parameters::rounding(QC::Rounding::none));
  refused(m, uv, "not an integer-grid map across the edge of vertices");
  QC::parameterize(m, frames, uv); // gaps rounded, cones at half-integer points
  refused(m, uv, "the cone at vertex");
  QC::parameterize(m, frames, uv, QC::parameters::integer_singularities(true));
  Mesh q;
  BOOST_CHECK_NO_THROW(QC::extract_quad_mesh(m, uv, q));
  const std::size_t n = num_faces(q);
  BOOST_CHECK_THROW(QC::extract_quad_mesh(m, uv, q), QC::Invalid_input);
  BOOST_CHECK_EQUAL(num_faces(q), n);
  Mesh empty;
  UV euv = empty.add_property_map<halfedge_descriptor, K::Point_2>("h:uv").first;
  Mesh q2;
  BOOST_CHECK_THROW(QC::extract_quad_mesh(empty, euv, q2), QC::Invalid_input);
}
