// SPDX-License-Identifier: GPL-3.0-or-later
// quad_cover: the package's command-line tool. Reads a triangle mesh (or builds a reference
// surface), builds a frame field, reports its exact singularity indices, and computes the
// QuadCover parameterization with the vertices of positive integral index as degenerate quad
// stars (or, with --classic, without), and writes what was asked for: OBJ, tessellated OBJ, SVG
// of the texture domain, PNG render, and the quad mesh extracted from the integer-grid map. Without arguments it writes all of them for the built-in
// sphere into the folder quad_cover_output. Exit codes: 0 success, 2 bad usage, 3 invalid input,
// 4 numerical failure, 5 result written but failing a check (flipped triangles, star checks,
// seams, an incomplete quad mesh), which stderr and the report name.
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Quad_cover.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <vector>
#if defined(__linux__) && defined(__GLIBC__)
#include <unistd.h>
#endif

namespace QC = CGAL::Quad_cover;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using Frame = QC::Frame<K::Vector_3>;

namespace {

const char* const usage =
  "usage: quad_cover [MESH] [--repair] [--demo sphere|torus|graph] [--field SPEC] [--symmetry N] [--report FILE.json]\n"
  "                  [--out FILE.obj] [--density S | --edge-length H | --quad-count N] [--rounding none|direct|greedy]\n"
  "                  [--integer-singularities] [--cancel-cones CELLS|none] [--stiffening ROUNDS]\n"
  "                  [--no-untangle] [--classic]\n"
  "                  [--tessellated FILE.obj] [--tessellation K] [--svg FILE.svg]\n"
  "                  [--png FILE.png] [--view VIEW] [--size WxH] [--texture PATTERN] [--marks] [--edges]\n"
  "                  [--quads FILE.obj|FILE.off] [--quads-png FILE.png] [--quad-smoothing N] [--features ANGLE|none]\n"
  "  (no arguments: the built-in sphere's OBJ, tessellated OBJ, PNG, SVG, quad mesh and report into the\n"
  "  folder quad_cover_output)\n"
  "  MESH             OFF, OBJ, PLY or STL triangle mesh (ASCII or binary); without it the built-in sphere\n"
  "                   (--demo) is used\n"
  "  --repair         repair the mesh first (duplicate points merged, degenerate, duplicate and\n"
  "                   non-triangle faces removed or divided, orientation made consistent,\n"
  "                   non-manifold elements cut apart, isolated vertices removed; counted in the\n"
  "                   summary and the report)\n"
  "  --demo NAME      sphere (subdivided icosahedron, a vertex at each pole), torus (of revolution\n"
  "                   about z), graph (z = sin x cos y); default sphere\n"
  "  --field SPEC     height:x|y|z[:T] (T: smoothing time in squared mean edge lengths, so that\n"
  "                   small bumps give no singularity), around:x|y|z, geodesic:VERTEX[:T]\n"
  "                   (gradient of the geodesic distance from a vertex, smoothed as the height\n"
  "                   with T > 0), curvature (principal\n"
  "                   directions), smooth[:W] (smoothest field, aligned with the boundary, and\n"
  "                   with weight W >= 0 with the principal directions), file:PATH (one line\n"
  "                   per face: K0, or K0 K1; '#' comments; lengths are sizes relative to the\n"
  "                   longest, which is scaled to 1); default height:z, and around:z on the demo torus\n"
  "  --symmetry N     symmetry order 1, 2 or 4 (default: the field's own: 1 for height, around\n"
  "                   and geodesic, 4 for curvature, smooth and file)\n"
  "  --report FILE    write a JSON report (FILE.json, or a pipe or device such as /dev/stdout)\n"
  "  --out FILE.obj   write the output mesh (triangles and the quads of the stars) with its texture\n"
  "                   coordinates (v, vt, f v/vt)\n"
  "  --density S      grid density: parameter units per length unit (default 50 / bbox diagonal)\n"
  "  --edge-length H  target quad edge length (the same as --density 1/H)\n"
  "  --quad-count N   the density at which the map covers about N grid cells, so that the quad\n"
  "                   mesh has about N faces\n"
  "  --rounding MODE  none (first pass only), direct (default), greedy (the default with\n"
  "                   --integer-singularities, --quads and --quads-png on a field with cones)\n"
  "  --integer-singularities  also put every cone on an integer point\n"
  "  --cancel-cones C cancel the pairs of cones of index +1/4 and -1/4 closer than C grid cells\n"
  "                   (along edges) by a change of matching; none keeps every cone (default 1)\n"
  "  --stiffening R   up to R rounds of re-weighting flipped and distorted faces (default 0)\n"
  "  --no-untangle    skip the fold-over removal after rounding (on by default: the vertices near\n"
  "                   flipped triangles and non-convex quads move, gaps and cones stay)\n"
  "  --classic        classic QuadCover: do not resolve the vertices of positive integral index by\n"
  "                   degenerate quad stars\n"
  "  --tessellated FILE.obj  write an OBJ of triangles only, each quad as K x K bilinear cells, with\n"
  "                   a material file FILE.mtl and a grid texture FILE_grid.png, for any viewer\n"
  "  --tessellation K cells per quad side in --tessellated (1 to 1024, default 8)\n"
  "  --svg FILE.svg   draw the texture domain: faces at (u, v), quads grey, cut edges red,\n"
  "                   singularities with their index, integer grid lines\n"
  "  --png FILE.png   render the textured surface (bilinear on quads, linear on triangles)\n"
  "  --view VIEW      auto (default), x, -x, y, -y, z, -z (the side seen from) or DX,DY,DZ (the\n"
  "                   direction towards the viewer)\n"
  "  --size WxH       image size in pixels, 1 to 16384 each, 2^27 in all (default 800x600)\n"
  "  --texture NAME   checker-grid (default), checker or grid\n"
  "  --marks          mark the singularities in the PNG (red +1, orange other positive, blue negative)\n"
  "  --edges          draw the mesh edges in the PNG\n"
  "  --quads FILE     extract the quad mesh of the integer-grid map (vertices at the integer points,\n"
  "                   edges along the integer iso-lines, a fan of triangles at each pole) and write\n"
  "                   it as OBJ or OFF; turns --integer-singularities on\n"
  "  --quads-png FILE render the quad mesh with its edges (--view and --size apply); turns\n"
  "                   --integer-singularities on\n"
  "  --quad-smoothing N  iterations of the smoothing of the quad mesh on the surface, which brings\n"
  "                   its corners toward 90 degrees (vertices on features and borders move along\n"
  "                   them, poles stay, no quad folds); 0 keeps the vertices at the integer points;\n"
  "                   default 5\n"
  "  --features A     sharp edges (dihedral angle above A degrees, in curves of at least 5 % of the\n"
  "                   bounding box diagonal) and the border as features: the smooth field follows\n"
  "                   them, and the map puts them on integer iso-lines (cones on them on integer\n"
  "                   points; curves next to a fold-over are released); when the map of the field\n"
  "                   that follows them folds or releases curves, the map of the field solved\n"
  "                   without them is tried as well and the better kept (fewer flipped triangles,\n"
  "                   then more feature edges on iso-lines); none for no features; default 35\n"
  "                   with --field smooth, none with the other fields\n"
  "  --help           this text\n"
  "  outputs: each option writes the format its file name ends in (.obj, .off for --quads, .svg, .png,\n"
  "  .json), or into a device or pipe; no output may name an input or another output; each is written\n"
  "  to a temporary of its own and renamed once complete (removed on SIGINT, SIGTERM, SIGHUP)\n"
  "  exit codes: 0 success, 2 bad usage (also an empty argument, an output naming an input or another\n"
  "  output), 3 invalid input (also a directory or an unreadable file as input), 4 numerical failure,\n"
  "  5 result written but failing a check (flipped triangles, quad star checks, seams, parts of the map\n"
  "  left out of the quad mesh; listed on stderr and in the report)\n";

struct Usage_error : std::runtime_error { using std::runtime_error::runtime_error; };

// The parts of --field, parsed once (parse_field()).
struct Field_spec
{
  std::string kind;             // height, around, geodesic, curvature, smooth or file
  QC::Axis axis = QC::Axis::z;  // of height and around
  double time = 0;              // the smoothing time of height and geodesic
  double weight = 0;            // the alignment weight of smooth
  std::size_t vertex = 0;       // of geodesic
  std::string path;             // of file
};

struct Options
{
  std::string mesh, demo = "sphere", field, report, out; // field "" : height:z, around:z on the torus
  bool demo_given = false; // --demo, which excludes a mesh
  std::string tessellated, svg, png;
  std::string quads, quads_png; // the extracted quad mesh (OBJ or OFF) and its render
  int tessellation = 8;
  std::array<int, 2> size{{800, 600}};
  bool view_given = false, marks = false, edges = false;
  std::array<double, 3> view{{0, 0, 1}};
  QC::Texture_pattern texture = QC::Texture_pattern::checker_grid;
  std::string output_folder; // set when run without arguments
  int symmetry = 0; // 0: the field's own
  double density = 0, edge_length = 0;
  std::size_t quad_count = 0; // --quad-count (0: not given)
  QC::Rounding rounding = QC::Rounding::direct;
  bool rounding_given = false; // else the library's default (greedy with integer singularities and cones)
  bool integer_singularities = false, classic = false, untangle = true, repair = false;
  double cancel_cones = 1; // --cancel-cones, in grid cells
  int stiffening = 0;
  int quad_smoothing = 5; // --quad-smoothing: iterations
  double features = -1; // --features: the dihedral angle of sharp edges, 0 for none, -1 for the field's default
  Field_spec spec; // --field, parsed

  bool smooth_field() const { return field.substr(0, field.find(':')) == "smooth"; }

  double feature_angle() const // the smooth field follows features by default
  {
    return features >= 0 ? features : smooth_field() ? 35.0 : 0.0;
  }
};

void check_distinct_files(const Options& o);

// Without arguments: everything for the built-in sphere, into one folder.
void set_default_outputs(Options& o)
{
  o.output_folder = "quad_cover_output";
  o.report = o.output_folder + "/report.json";
  o.out = o.output_folder + "/sphere.obj";
  o.tessellated = o.output_folder + "/sphere_tessellated.obj";
  o.svg = o.output_folder + "/sphere_texture.svg";
  o.png = o.output_folder + "/sphere.png";
  o.quads = o.output_folder + "/sphere_quads.obj";
}

// `v` as a one-line message shows it: control characters (and the backslash, with
// `backslash`) escaped (\n, \xHH), cut after `limit` bytes with "...".
std::string escaped(const std::string& v, std::size_t limit, bool backslash = true)
{
  static const char* hex = "0123456789abcdef";
  std::string s;
  for(std::size_t i = 0; i < v.size() && i < limit; ++i)
  {
    const unsigned char c = static_cast<unsigned char>(v[i]);
    if(c == '\n') s += "\\n";
    else if(c < 0x20 || c == 0x7f || (backslash && c == '\\')) { s += "\\x"; s += hex[c >> 4]; s += hex[c & 15]; }
    else s += char(c);
  }
  return v.size() > limit ? s + "..." : s;
}

// An argument echoed in a message: in quotes, escaped, at most 200 bytes of it.
std::string quote(const std::string& v) { return "'" + escaped(v, 200) + "'"; }

// A message of the library (which names paths as given) as one line: control characters escaped
// (its own escapes kept), and at most about 1000 bytes (its start and its end kept).
std::string one_line(const std::string& m)
{
  if(m.size() <= 1000) return escaped(m, 1000, false);
  return escaped(m.substr(0, 600), 600, false) + " ... " + escaped(m.substr(m.size() - 300), 300, false);
}

// Whether `s` is a whole number of 1 to `max_digits` decimal digits (no sign, no space).
bool is_whole_number(const std::string& s, std::size_t max_digits)
{
  return !s.empty() && s.size() <= max_digits && s.find_first_not_of("0123456789") == std::string::npos;
}

// The real number `s` if all of it is one (strtod's syntax without leading space; a subnormal
// such as 1e-310 is a number) and it is finite.
std::optional<double> real_number(const std::string& s)
{
  if(s.empty() || std::isspace(static_cast<unsigned char>(s[0]))) return std::nullopt;
  char* end = nullptr;
  const double x = std::strtod(s.c_str(), &end);
  if(end != s.c_str() + s.size() || !std::isfinite(x)) return std::nullopt;
  return x;
}

// The number `s` if it is one (all of it) and >= 0: a smoothing time or an alignment weight.
std::optional<double> non_negative_number(const std::string& s)
{
  const std::optional<double> x = real_number(s);
  if(!x || !(*x >= 0)) return std::nullopt;
  return x;
}

// The values of the options that take one, checked: each returns the value or throws the
// Usage_error that says what the option takes.

int parse_tessellation(const std::string& v)
{
  if(!is_whole_number(v, 4) || std::stoi(v) < 1 || std::stoi(v) > 1024)
    throw Usage_error("--tessellation takes a number of cells from 1 to 1024, not " + quote(v));
  return std::stoi(v);
}

std::array<int, 2> parse_size(const std::string& v)
{
  const auto x = v.find('x');
  auto number = [](const std::string& t) { return is_whole_number(t, 5) ? std::stoi(t) : 0; };
  const int w = x == std::string::npos ? 0 : number(v.substr(0, x)), h = x == std::string::npos ? 0 : number(v.substr(x + 1));
  if(w < 1 || h < 1 || w > 16384 || h > 16384)
    throw Usage_error("--size takes WIDTHxHEIGHT in pixels, 1 to 16384 each (e.g. 800x600), not " + quote(v));
  if(double(w) * h > double(1 << 27)) // the renderer's limit, checked before the solve
    throw Usage_error("--size " + v + " has " + std::to_string(std::int64_t(w) * h) + " pixels; at most 2^27 = 134217728 (e.g. 11585x11585)");
  return {{w, h}};
}

// --view: auto, the side seen from (x, -x, ..., -z) or the direction DX,DY,DZ towards the viewer.
void parse_view(const std::string& v, Options& o)
{
  o.view_given = v != "auto";
  if(!o.view_given) return;
  const char* axes[] = {"x", "y", "z"};
  for(int c = 0; c < 3; ++c)
    for(int sign : {1, -1})
      if(v == (sign < 0 ? "-" : "") + std::string(axes[c]))
      {
        o.view = {{0, 0, 0}};
        o.view[std::size_t(c)] = sign;
        return;
      }
  const std::size_t c1 = v.find(','), c2 = c1 == std::string::npos ? c1 : v.find(',', c1 + 1);
  std::optional<double> d[3];
  if(c2 != std::string::npos)
  {
    d[0] = real_number(v.substr(0, c1));
    d[1] = real_number(v.substr(c1 + 1, c2 - c1 - 1));
    d[2] = real_number(v.substr(c2 + 1));
  }
  const double x = d[0].value_or(0), y = d[1].value_or(0), z = d[2].value_or(0);
  if(!d[0] || !d[1] || !d[2] || (x == 0 && y == 0 && z == 0))
    throw Usage_error("--view takes auto, x, -x, y, -y, z, -z or a non-zero direction DX,DY,DZ, not " + quote(v));
  const double m = (std::max)({std::abs(x), std::abs(y), std::abs(z)}); // huge or tiny directions are fine
  o.view = {{x / m, y / m, z / m}};
}

QC::Texture_pattern parse_texture(const std::string& v)
{
  if(v == "checker-grid") return QC::Texture_pattern::checker_grid;
  if(v == "checker") return QC::Texture_pattern::checker;
  if(v == "grid") return QC::Texture_pattern::grid;
  throw Usage_error("--texture takes checker-grid, checker or grid, not " + quote(v));
}

int parse_stiffening(const std::string& v)
{
  if(!is_whole_number(v, 3)) throw Usage_error("--stiffening takes a number of rounds (0 to 999), not " + quote(v));
  return std::stoi(v);
}

// --density and --edge-length
double parse_positive(const std::string& option, const std::string& v)
{
  const std::optional<double> x = real_number(v);
  if(!x || !(*x > 0)) throw Usage_error(option + " takes a positive number, not " + quote(v));
  return *x;
}

const char* rounding_name(QC::Rounding r)
{
  return r == QC::Rounding::none ? "none" : r == QC::Rounding::direct ? "direct" : "greedy";
}

QC::Rounding parse_rounding(const std::string& v)
{
  if(v == "none") return QC::Rounding::none;
  if(v == "direct") return QC::Rounding::direct;
  if(v == "greedy") return QC::Rounding::greedy;
  throw Usage_error("--rounding takes none, direct or greedy, not " + quote(v));
}

double parse_features(const std::string& v)
{
  if(v == "none") return 0;
  const std::optional<double> x = real_number(v);
  if(!x || !(*x > 0 && *x <= 180)) throw Usage_error("--features takes an angle in (0, 180] degrees or none, not " + quote(v));
  return *x;
}

double parse_cancel_cones(const std::string& v)
{
  if(v == "none") return 0;
  const std::optional<double> x = real_number(v);
  if(!x || !(*x >= 0 && *x <= 100)) throw Usage_error("--cancel-cones takes a number of grid cells in [0, 100] or none, not " + quote(v));
  return *x;
}

int parse_symmetry(const std::string& v)
{
  if(v != "1" && v != "2" && v != "4") throw Usage_error("--symmetry takes 1, 2 or 4, not " + quote(v));
  return std::stoi(v);
}

void print_usage_and_exit(Options&, const std::string&)
{
  std::cout << usage;
  std::exit(0);
}

// One command-line option: its name, whether it takes a value, and what it sets.
struct Option_rule
{
  const char* name;
  bool takes_value;
  void (*set)(Options& o, const std::string& value);
};

const Option_rule option_rules[] = {
  {"--help", false, print_usage_and_exit},
  {"-h", false, print_usage_and_exit},
  // input and field
  {"--repair", false, [](Options& o, const std::string&) { o.repair = true; }},
  {"--demo", true, [](Options& o, const std::string& v) { o.demo = v; o.demo_given = true; }},
  {"--field", true, [](Options& o, const std::string& v) { o.field = v; }},
  {"--symmetry", true, [](Options& o, const std::string& v) { o.symmetry = parse_symmetry(v); }},
  {"--features", true, [](Options& o, const std::string& v) { o.features = parse_features(v); }},
  // the solve
  {"--density", true, [](Options& o, const std::string& v) { o.density = parse_positive("--density", v); }},
  {"--edge-length", true, [](Options& o, const std::string& v) { o.edge_length = parse_positive("--edge-length", v); }},
  {"--quad-count", true, [](Options& o, const std::string& v) {
     if(!is_whole_number(v, 7) || std::stoull(v) == 0 || std::stoull(v) > 5000000) throw Usage_error("--quad-count takes a whole number from 1 to 5000000, not " + quote(v));
     o.quad_count = std::size_t(std::stoull(v));
   }},
  {"--rounding", true, [](Options& o, const std::string& v) { o.rounding = parse_rounding(v); o.rounding_given = true; }},
  {"--integer-singularities", false, [](Options& o, const std::string&) { o.integer_singularities = true; }},
  {"--cancel-cones", true, [](Options& o, const std::string& v) { o.cancel_cones = parse_cancel_cones(v); }},
  {"--stiffening", true, [](Options& o, const std::string& v) { o.stiffening = parse_stiffening(v); }},
  {"--no-untangle", false, [](Options& o, const std::string&) { o.untangle = false; }},
  {"--classic", false, [](Options& o, const std::string&) { o.classic = true; }},
  // outputs
  {"--report", true, [](Options& o, const std::string& v) { o.report = v; }},
  {"--out", true, [](Options& o, const std::string& v) { o.out = v; }},
  {"--tessellated", true, [](Options& o, const std::string& v) { o.tessellated = v; }},
  {"--tessellation", true, [](Options& o, const std::string& v) { o.tessellation = parse_tessellation(v); }},
  {"--svg", true, [](Options& o, const std::string& v) { o.svg = v; }},
  // the PNG render
  {"--png", true, [](Options& o, const std::string& v) { o.png = v; }},
  {"--view", true, [](Options& o, const std::string& v) { parse_view(v, o); }},
  {"--size", true, [](Options& o, const std::string& v) { o.size = parse_size(v); }},
  {"--texture", true, [](Options& o, const std::string& v) { o.texture = parse_texture(v); }},
  {"--marks", false, [](Options& o, const std::string&) { o.marks = true; }},
  {"--edges", false, [](Options& o, const std::string&) { o.edges = true; }},
  {"--quads", true, [](Options& o, const std::string& v) { o.quads = v; }},
  {"--quads-png", true, [](Options& o, const std::string& v) { o.quads_png = v; }},
  {"--quad-smoothing", true, [](Options& o, const std::string& v) {
     if(!is_whole_number(v, 3)) throw Usage_error("--quad-smoothing takes a number of iterations (0 to 999), not " + quote(v));
     o.quad_smoothing = std::stoi(v);
   }},
};

// The arguments in order: the options of option_rules with their values, and at most one mesh.
void read_arguments(int argc, char** argv, Options& o)
{
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    const Option_rule* rule = std::find_if(std::begin(option_rules), std::end(option_rules),
                                           [&](const Option_rule& r) { return a == r.name; });
    if(rule != std::end(option_rules))
    {
      std::string value;
      if(rule->takes_value)
      {
        if(i + 1 >= argc) throw Usage_error("option " + a + " needs a value");
        value = argv[++i];
        if(value.empty()) throw Usage_error("option " + a + " needs a value, not an empty argument");
      }
      rule->set(o, value);
    }
    else if(a.empty()) throw Usage_error("an empty argument where a mesh file or an option was expected");
    else if(a[0] == '-') throw Usage_error("unknown option " + escaped(a, 200));
    else if(o.mesh.empty()) o.mesh = a;
    else throw Usage_error("more than one mesh given (" + quote(o.mesh) + ", " + quote(a) + ")");
  }
}

// Whether an output path names a file that is written in place or refused anyway: a device, a
// pipe, a terminal, /dev/stdout (internal/output_file.h), or a directory. Its name need not say
// the format.
bool written_in_place(const std::string& path)
{
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  return (std::filesystem::exists(st) && !std::filesystem::is_regular_file(st)) || QC::internal::through_open_descriptor(path);
}

// Every output file is written in the format its option gives, and its name must say so (in any
// case): a file name that says another format is refused rather than written.
void check_extensions(const Options& o)
{
  struct Format { const char* option; const std::string* path; const char* format; std::vector<std::string> extensions; };
  const Format formats[] = {{"--report", &o.report, "JSON", {"json"}}, {"--out", &o.out, "OBJ", {"obj"}},
                            {"--tessellated", &o.tessellated, "OBJ", {"obj"}}, {"--svg", &o.svg, "SVG", {"svg"}},
                            {"--png", &o.png, "PNG", {"png"}}, {"--quads", &o.quads, "OBJ or OFF", {"obj", "off"}},
                            {"--quads-png", &o.quads_png, "PNG", {"png"}}};
  for(const Format& f : formats)
  {
    if(f.path->empty() || written_in_place(*f.path)) continue;
    const std::string ext = QC::internal::lower_case_extension(*f.path);
    if(std::find(f.extensions.begin(), f.extensions.end(), ext) != f.extensions.end()) continue;
    std::string names;
    for(const std::string& e : f.extensions) names += (names.empty() ? "." : " or .") + e;
    throw Usage_error(std::string(f.option) + " writes " + f.format + ": the file name must end in " + names +
                      " (or name a device or pipe such as /dev/stdout), not " + quote(*f.path));
  }
}

// The checks once every argument is read: the demo's name, and the options that exclude each other.
void check_choices(const Options& o)
{
  if(o.demo != "sphere" && o.demo != "torus" && o.demo != "graph")
    throw Usage_error("--demo takes sphere, torus or graph, not " + quote(o.demo));
  if(o.demo_given && !o.mesh.empty()) throw Usage_error("give either a mesh or --demo, not both");
  if(int(o.density > 0) + int(o.edge_length > 0) + int(o.quad_count > 0) > 1)
    throw Usage_error("give one of --density, --edge-length and --quad-count, not several");
  check_extensions(o);
  if((!o.quads.empty() || !o.quads_png.empty()) && o.rounding == QC::Rounding::none)
    throw Usage_error("--quads and --quads-png need an integer-grid map: --rounding direct or greedy, not none");
}

// --field KIND[:ARG]: the argument each kind takes, parsed once, before the mesh is read.
void parse_field(Options& o)
{
  const auto colon = o.field.find(':');
  const std::string kind = o.field.substr(0, colon), arg = colon == std::string::npos ? "" : o.field.substr(colon + 1);
  Field_spec& F = o.spec;
  F.kind = kind;
  if(kind == "height" && arg.size() > 2 && arg[1] == ':') // height:AXIS:T, the smoothing time
  {
    const std::optional<double> t = non_negative_number(arg.substr(2));
    if(!t || (arg[0] != 'x' && arg[0] != 'y' && arg[0] != 'z'))
      throw Usage_error("--field height:AXIS:T takes x, y or z and a smoothing time T >= 0, not " + quote(arg));
    F.axis = QC::Axis(arg[0] - 'x');
    F.time = *t;
  }
  else if(kind == "height" || kind == "around")
  {
    if(arg != "x" && arg != "y" && arg != "z") throw Usage_error("--field " + kind + ": takes x, y or z, not " + quote(arg));
    F.axis = QC::Axis(arg[0] - 'x');
  }
  else if(kind == "file")
  {
    if(arg.empty()) throw Usage_error("--field file: needs a path");
    F.path = arg;
  }
  else if(kind == "geodesic")
  {
    const std::string vertex = arg.substr(0, arg.find(':'));
    if(!is_whole_number(vertex, 12)) throw Usage_error("--field geodesic: takes a vertex index, not " + quote(arg));
    F.vertex = std::size_t(std::stoull(vertex)); // at most 12 digits
    if(vertex.size() < arg.size()) // geodesic:VERTEX:T, the smoothing time
    {
      const std::optional<double> t = non_negative_number(arg.substr(vertex.size() + 1));
      if(!t) throw Usage_error("--field geodesic:VERTEX:T takes a smoothing time T >= 0, not " + quote(arg.substr(vertex.size() + 1)));
      F.time = *t;
    }
  }
  else if(kind == "curvature")
  {
    if(colon != std::string::npos) throw Usage_error("--field curvature takes no value");
    if(o.symmetry == 1) throw Usage_error("--field curvature needs symmetry order 2 or 4 (principal directions have no orientation)");
  }
  else if(kind == "smooth")
  {
    if(colon == std::string::npos) return;
    const std::optional<double> w = non_negative_number(arg);
    if(!w) throw Usage_error("--field smooth: the alignment weight must be a number >= 0, not " + quote(arg));
    if(o.symmetry == 1 && *w > 0)
      throw Usage_error("--field smooth:W aligns with principal directions, which needs symmetry order 2 or 4");
    F.weight = *w;
  }
  else
    throw Usage_error("unknown field " + quote(o.field) +
                      " (height:AXIS[:T], around:AXIS, geodesic:VERTEX[:T], curvature, smooth[:W], file:PATH)");
}

Options parse(int argc, char** argv)
{
  Options o;
  if(argc == 1) set_default_outputs(o);
  read_arguments(argc, argv, o);
  check_choices(o);
  if(o.field.empty()) o.field = (o.mesh.empty() && o.demo == "torus") ? "around:z" : "height:z";
  parse_field(o);
  check_distinct_files(o);
  if(!o.quads.empty() || !o.quads_png.empty()) o.integer_singularities = true; // every cone on an integer point
  return o;
}


// Fails early, before the solve, if an output file cannot be written (a missing or read-only
// folder, a directory, a broken link); the writers follow the same policy
// (internal/output_file.h).
void check_writable(const std::string& path)
{
  if(!path.empty()) QC::internal::check_output_path(path);
}

// Two files of the run that are one file: an output would overwrite an input or another output.
// Every output (with the companions of --tessellated) against every input (the mesh, the field
// file) and every other output, by identity: the same file when it exists, else the same path
// once made absolute, normalized and followed through links. Checked before anything is read or
// written.
void check_distinct_files(const Options& o)
{
  namespace qi = QC::internal;
  struct Named { std::string name, path; qi::File_identity id; };
  std::vector<Named> outputs, inputs;
  for(const auto& f : std::vector<std::pair<std::string, std::string>>{{"--report", o.report}, {"--out", o.out}, {"--svg", o.svg},
                                                                       {"--png", o.png}, {"--quads", o.quads}, {"--quads-png", o.quads_png}})
    if(!f.second.empty()) outputs.push_back({f.first, f.second, {}});
  if(!o.tessellated.empty())
  {
    const auto companions = qi::tessellated_companions(o.tessellated);
    outputs.push_back({"--tessellated", o.tessellated, {}});
    outputs.push_back({"--tessellated (its .mtl)", companions.first, {}});
    outputs.push_back({"--tessellated (its _grid.png)", companions.second, {}});
  }
  for(Named& f : outputs)
  {
    std::string target = f.path; // the file a link leads to, which is the one written
    try { bool direct = false; target = qi::output_target(f.path, f.name, direct); }
    catch(const QC::Invalid_input&) {} // refused with exit code 3 before anything is written
    f.id = qi::file_identity(target);
  }
  if(!o.mesh.empty()) inputs.push_back({"the mesh", o.mesh, qi::file_identity(o.mesh)});
  if(!o.spec.path.empty()) inputs.push_back({"the field file", o.spec.path, qi::file_identity(o.spec.path)});
  for(std::size_t i = 0; i < outputs.size(); ++i)
  {
    for(const Named& in : inputs)
      if(qi::same_file(outputs[i].id, in.id))
        throw Usage_error(outputs[i].name + " names " + in.name + " " + quote(in.path) + ": an output never replaces an input");
    for(std::size_t j = i + 1; j < outputs.size(); ++j)
      if(qi::same_file(outputs[i].id, outputs[j].id))
        throw Usage_error(outputs[i].name + " and " + outputs[j].name + " name the same file " + quote(outputs[j].path));
  }
}

// Progress on stderr for the stages that take more than about a second: those on meshes of
// 100k faces or more.
class Progress
{
public:
  void enable(bool on) { on_ = on; }
  void begin(const std::string& what)
  {
    if(on_) std::cerr << "quad_cover: " << what << " ..." << std::flush;
    start_ = std::chrono::steady_clock::now();
  }
  void end()
  {
    if(on_) std::cerr << " " << std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count() << " s\n";
  }

private:
  bool on_ = false;
  std::chrono::steady_clock::time_point start_;
};

// A JSON string: quotes, backslashes and control characters escaped; valid UTF-8 kept; a byte
// that is not part of valid UTF-8 (a path in another encoding) becomes \u00XX, its Latin-1 reading.
std::string json_string(const std::string& s)
{
  std::string out = "\"";
  auto escaped = [&](unsigned char c) { char b[8]; std::snprintf(b, sizeof b, "\\u%04x", unsigned(c)); out += b; };
  for(std::size_t i = 0; i < s.size();)
  {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if(c == '"' || c == '\\') { out += '\\'; out += char(c); ++i; continue; }
    if(c < 0x20 || c == 0x7f) { escaped(c); ++i; continue; }
    if(c < 0x80) { out += char(c); ++i; continue; }
    // the length of a valid UTF-8 sequence starting here (overlong forms and surrogates excluded), or 0
    std::size_t n = c >= 0xc2 && c <= 0xdf ? 2 : c >= 0xe0 && c <= 0xef ? 3 : c >= 0xf0 && c <= 0xf4 ? 4 : 0;
    if(n && i + n <= s.size())
    {
      const unsigned char c1 = static_cast<unsigned char>(s[i + 1]);
      const bool second_ok = (c == 0xe0 ? c1 >= 0xa0 : c == 0xed ? c1 < 0xa0 : c == 0xf0 ? c1 >= 0x90 : c == 0xf4 ? c1 < 0x90 : true);
      bool ok = second_ok;
      for(std::size_t k = 1; k < n; ++k) ok = ok && (static_cast<unsigned char>(s[i + k]) & 0xc0) == 0x80;
      if(!ok) n = 0;
    }
    else n = 0;
    if(n) { out.append(s, i, n); i += n; }
    else { escaped(c); ++i; }
  }
  return out + "\"";
}

class Stopwatch
{
public:
  void stage(const std::string& name)
  {
    const auto now = std::chrono::steady_clock::now();
    stages_.emplace_back(name, std::chrono::duration<double>(now - last_).count());
    last_ = now;
  }
  const std::vector<std::pair<std::string, double>>& stages() const { return stages_; }

private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
  std::vector<std::pair<std::string, double>> stages_;
};

using Result = QC::Quad_star_parameterization_report<Mesh::Vertex_index, Mesh::Halfedge_index>;
using Frame_map = Mesh::Property_map<Mesh::Face_index, Frame>;
using Uv_map = Mesh::Property_map<Mesh::Halfedge_index, K::Point_2>;

// Where the mesh came from, as the summary and the report name it.
struct Input
{
  std::string source; // the mesh file, or demo:NAME
  std::optional<QC::Mesh_repair_report> repair; // with --repair
};

// The frame field and the symmetry order the solve uses (--symmetry, or the field's own).
// What the map of the field that follows the features gave, when another map was kept.
struct Feature_attempt
{
  std::size_t flipped_faces = 0, aligned_edges = 0, released_edges = 0;
};

struct Field
{
  Frame_map frames;
  QC::Frame_field_report report;
  int symmetry;
  Mesh::Property_map<Mesh::Edge_index, bool> features; // --features (all false without)
  std::optional<QC::Feature_report> feature_report;
  bool follows_features = false; // the smooth field's K0 is fixed along the feature edges
  std::optional<Feature_attempt> followed; // this field is free: what the one that followed them gave
  std::string free_field_failure;          // this field follows them: why the free field's attempt failed
};

// The input's sizes, before the quad stars change the mesh.
struct Input_counts
{
  std::size_t vertices = 0, faces = 0;
  std::size_t isolated = 0; // belong to no face: ignored by every stage
  long chi = 0; // of the mesh without its isolated vertices
};

// The input's singularities (those left in the map and the resolved stars) and the counts the
// summary and the report show.
struct Summary
{
  std::vector<std::pair<std::size_t, int>> singularities; // (vertex, 4·ind), by vertex
  long index_quarters = 0;
  int count[4] = {0, 0, 0, 0}; // by Singularity_class
  std::size_t quads = 0, boundary_loops = 0, input_vertices = 0, input_faces = 0, isolated_vertices = 0;
  std::size_t output_vertices = 0, output_faces = 0;
  long chi = 0;
  std::optional<QC::Mesh_repair_report> repair; // with --repair
};

// The repair's non-zero counts, by kind.
std::vector<std::pair<std::string, std::size_t>> repair_counts(const QC::Mesh_repair_report& R)
{
  const std::pair<const char*, std::size_t> all[] = {
    {"duplicate_points_merged", R.duplicate_points_merged}, {"repeated_corners_removed", R.repeated_corners_removed},
    {"degenerate_polygons_removed", R.degenerate_polygons_removed}, {"pinched_polygons_split", R.pinched_polygons_split},
    {"duplicate_polygons_removed", R.duplicate_polygons_removed},
    {"isolated_points_removed", R.isolated_points_removed}, {"non_manifold_edges", R.non_manifold_edges},
    {"polygons_reoriented", R.polygons_reoriented}, {"vertices_duplicated", R.vertices_duplicated},
    {"polygons_triangulated", R.polygons_triangulated}, {"borders_stitched", R.borders_stitched},
    {"degenerate_faces_removed", R.degenerate_faces_removed}};
  std::vector<std::pair<std::string, std::size_t>> out;
  for(const auto& x : all) out.emplace_back(x.first, x.second);
  return out;
}

Summary summarize(const Result& result, const Input& input, const Input_counts& counts, const Mesh& output)
{
  Summary S;
  S.isolated_vertices = counts.isolated;
  for(const auto& s : result.parameterization.singularities) S.singularities.emplace_back(std::size_t(s.vertex), s.quarter_index);
  for(const auto& s : result.stars) S.singularities.emplace_back(s.vertex, 4 * s.index);
  std::sort(S.singularities.begin(), S.singularities.end());
  for(const auto& s : S.singularities)
  {
    S.index_quarters += s.second;
    ++S.count[int(QC::singularity_class(s.second))];
  }
  for(const auto& s : result.stars) S.quads += s.valence;
  S.boundary_loops = result.cut_graph.boundary_loops - result.stars.size(); // each star's hole is one loop
  S.input_vertices = counts.vertices;
  S.input_faces = counts.faces;
  S.output_vertices = num_vertices(output);
  S.output_faces = num_faces(output);
  S.chi = counts.chi;
  S.repair = input.repair;
  return S;
}

// A JSON number (null when not finite, which JSON cannot say).
std::string number(double x)
{
  if(!std::isfinite(x)) return "null";
  std::ostringstream s;
  s << x;
  return s.str();
}

using Extraction = std::optional<QC::Quad_mesh_extraction_report>;

// What the result claims and does not hold: the exit code is 5 when this is not empty.
std::vector<std::string> failed_checks(const Result& result, const Extraction& quads, const Options& o)
{
  std::vector<std::string> failed;
  const auto& P = result.parameterization;
  if(P.flipped_faces > 0)
  {
    std::ostringstream s;
    s << P.flipped_faces << " flipped triangle(s), in input face(s)";
    for(std::size_t i = 0; i < P.flipped_face_indices.size() && i < 8; ++i) s << ' ' << P.flipped_face_indices[i];
    if(P.flipped_face_indices.size() > 8) s << " ...";
    if(!P.singularities_near_flips.empty())
    {
      s << "; singular vertices nearby:";
      for(std::size_t i = 0; i < P.singularities_near_flips.size() && i < 8; ++i) s << ' ' << std::size_t(P.singularities_near_flips[i]);
      if(P.singularities_near_flips.size() > 8) s << " ...";
    }
    if(P.untangle.positive_index_vertices > 0) s << " (vertices of positive integral index left in the map: no fold-free map exists there)";
    else if(!P.untangle.enabled) s << " (--no-untangle)";
    failed.push_back(s.str());
  }
  if(!result.check.ok())
    failed.push_back(std::to_string(result.check.failures.size()) + " quad star check(s) failed, first: " + result.check.failures[0].message);
  if(!(P.seam_max_error <= 1e-9))
    failed.push_back("seam error " + number(P.seam_max_error) + (o.rounding == QC::Rounding::none ? "" : " (gaps not integral)"));
  if(!(P.cone_max_error <= 1e-9))
    failed.push_back("a cone is off the integer grid by " + number(P.cone_max_error) + " (relative), though --integer-singularities or --features asks for it");
  if(!(P.feature_max_error <= 1e-9))
    failed.push_back("a feature edge is off its iso-line by " + number(P.feature_max_error) + " (relative)");
  if(!std::isfinite(P.energy)) failed.push_back("the energy is not finite (the map's values overflow)");
  if(quads && !quads->complete())
  {
    std::ostringstream s;
    s << "quad mesh incomplete: " << quads->unextracted_faces.size() << " face(s) of the map not extracted";
    for(std::size_t i = 0; i < quads->unextracted_faces.size() && i < 8; ++i) s << (i ? " " : " (") << quads->unextracted_faces[i];
    if(!quads->unextracted_faces.empty()) s << (quads->unextracted_faces.size() > 8 ? " ...)" : ")");
    s << ", " << quads->dropped_polygons << " cell(s) dropped, " << quads->split_vertices << " vertex(es) split";
    failed.push_back(s.str());
  }
  return failed;
}

void print_summary(std::ostream& out, const Options& o, const std::string& source, const Field& F, const Summary& S,
                   const Result& result)
{
  const QC::Frame_field_report& field = F.report;
  const auto& solved = result.parameterization;
  const QC::Cut_graph_report& cut = result.cut_graph;
  if(S.repair)
  {
    out << "repair: " << S.repair->input_points << " points, " << S.repair->input_polygons << " polygons read;";
    bool any = false;
    for(const auto& c : repair_counts(*S.repair))
      if(c.second != 0)
      {
        std::string words = c.first;
        std::replace(words.begin(), words.end(), '_', ' ');
        out << (any ? "," : "") << " " << c.second << " " << words;
        any = true;
      }
    out << (any ? "" : " nothing to repair") << "\n";
  }
  out << source << ": " << S.input_vertices << " vertices"
      << (S.isolated_vertices ? " (" + std::to_string(S.isolated_vertices) + " isolated, ignored)" : std::string()) << ", " << S.input_faces << " faces, " << cut.components << " component(s), "
      << S.boundary_loops << " boundary loop(s), Euler characteristic " << S.chi << "\n"
      << "field " << o.field << " (symmetry " << F.symmetry << ", " << field.filled_faces << " faces filled from neighbours"
      << (field.height_filled_regions > 0 ? ", " + std::to_string(field.height_filled_regions) +
                                                " region(s) without a direction given a height field"
                                             : std::string())
      << ")\n"
      << S.singularities.size() << " singularities: " << S.count[int(QC::Singularity_class::fractional)] << " fractional, "
      << S.count[int(QC::Singularity_class::negative_integer)] << " negative integer, "
      << S.count[int(QC::Singularity_class::positive_integer)] << " positive integer; index sum " << number(S.index_quarters / 4.0)
      << "; " << solved.cancelled_cone_pairs << " pair(s) of cones +-1/4 cancelled (closer than " << number(o.cancel_cones) << " cell(s))\n";
  if(o.classic) out << "classic QuadCover: positive-index vertices not resolved\n";
  else
    out << result.stars.size() << " quad star(s), " << S.quads << " quads (" << result.refined_stars << " refined first, "
        << result.refinement_vertices << " vertices added), exact checks "
        << (result.check.ok() ? "passed" : std::to_string(result.check.failures.size()) + " failed") << "\n";
  out << "cut graph: " << cut.cut_edges << " edges, " << solved.cut_paths.size() << " cut paths\n";
  const QC::Untangle_report& U = solved.untangle;
  if(!U.enabled) out << "fold-over removal: off\n";
  else if(U.positive_index_vertices > 0) out << "fold-over removal: not run (" << U.positive_index_vertices << " vertices of positive integral index in the map)\n";
  else
    out << "fold-over removal: " << U.inverted_before << " -> " << U.inverted_after << " inverted elements (min det J "
        << number(U.min_det_before) << " -> " << number(U.min_det_after) << "), " << U.newton_steps << " Newton steps, "
        << U.free_vertices << " free vertices, " << number(U.seconds) << " s" << (U.budget_spent ? " (work limit reached)" : "") << "\n";
  out << "parameterization: density " << solved.density << ", rounding " << rounding_name(solved.rounding) << ", energy " << solved.energy_first_pass << " (first pass) "
      << solved.energy << " (returned), " << solved.flipped_faces << " flipped triangles";
  if(solved.stiffening_rounds > 0)
    out << " (" << solved.flipped_faces_before_stiffening << " before " << solved.stiffening_rounds << " stiffening rounds"
        << (solved.stiffening_stopped ? ", stopped: the next round's weights could not be factorized" : "") << ")";
  out << ", seam error " << solved.seam_max_error << "\n";
  if(F.feature_report)
  {
    const QC::Feature_report& R = *F.feature_report;
    out << "features: " << R.feature_edges << " edges (" << R.sharp_edges << " sharp, " << R.border_edges << " border, "
        << R.short_curve_edges << " sharp ones in short curves left out), " << R.curves << " curves, " << R.corners
        << " corners; on iso-lines: " << solved.feature_edges << " edges, " << solved.unaligned_feature_edges
        << " left off (the less aligned of two in one face), " << solved.released_feature_edges << " released ("
        << solved.feature_release_rounds << (solved.feature_release_rounds == 1 ? " round" : " rounds")
        << ": curves next to fold-overs), alignment error " << solved.feature_max_error << "\n";
    if(F.followed)
      out << "features: the field solved without them kept; the map of the field that follows them had "
          << F.followed->flipped_faces << " flipped triangles, " << F.followed->aligned_edges << " edges on iso-lines, "
          << F.followed->released_edges << " released\n";
    if(!F.free_field_failure.empty()) out << "features: the field solved without them failed: " << F.free_field_failure << "\n";
  }
}

void print_quad_mesh_summary(std::ostream& out, const QC::Quad_mesh_extraction_report& q)
{
  out << "quad mesh: " << q.vertices << " vertices, " << q.faces << " faces (" << q.quads << " quads, " << q.triangles
      << " triangles, " << q.pole_triangles << " of them about " << q.pole_vertices << " pole(s), " << q.other_polygons
      << " other polygons), interior valences";
  for(const auto& v : q.interior_valences) out << " " << v.first << ":" << v.second;
  out << ", Euler characteristic " << q.euler_characteristic << ", " << q.boundary_loops << " boundary loop(s), quad angles "
      << number(q.min_quad_angle) << " to " << number(q.max_quad_angle) << " degrees, mean |angle - 90| "
      << number(q.mean_quad_angle_deviation) << ", " << number(q.seconds) << " s";
  if(q.smoothing.iterations > 0)
    out << "; smoothed " << q.smoothing.iterations << " times (" << number(q.smoothing.seconds) << " s) from angles "
        << number(q.smoothing.min_quad_angle_before) << " to " << number(q.smoothing.max_quad_angle_before) << ", mean |angle - 90| "
        << number(q.smoothing.mean_quad_angle_deviation_before);
  if(!q.complete())
    out << "; " << q.unextracted_faces.size() << " face(s) of the map not extracted (" << q.folded_faces << " folded), "
        << q.dropped_polygons << " cell(s) dropped, " << q.split_vertices << " vertex(es) split";
  out << "\n";
}

template <class List, class Item>
void json_list(std::ostream& out, const List& list, const Item& item, const char* indent = "\n    ")
{
  out << "[";
  bool first = true;
  for(const auto& x : list)
  {
    out << (first ? indent : std::string(",") + indent);
    item(x);
    first = false;
  }
  out << (list.empty() ? "" : "\n  ") << "]";
}

// The report's "repair": null without --repair, else the counts and the input point of each vertex.
void write_repair_json(std::ostream& out, const std::optional<QC::Mesh_repair_report>& repair)
{
  if(!repair)
  {
    out << "null";
    return;
  }
  out << "{\"input_points\": " << repair->input_points << ", \"input_polygons\": " << repair->input_polygons;
  for(const auto& c : repair_counts(*repair)) out << ", " << json_string(c.first) << ": " << c.second;
  out << ",\n    \"input_point_of_vertex\": [";
  for(std::size_t i = 0; i < repair->input_point.size(); ++i)
  {
    const std::size_t p = repair->input_point[i];
    out << (i ? (i % 20 ? ", " : ",\n      ") : "");
    if(p == QC::Mesh_repair_report::none) out << "null";
    else out << p;
  }
  out << "]}";
}

void write_untangle_json(std::ostream& out, const QC::Untangle_report& U)
{
  out << "{\"enabled\": " << (U.enabled ? "true" : "false") << ", \"positive_index_vertices\": " << U.positive_index_vertices
      << ", \"inverted_before\": " << U.inverted_before << ", \"inverted_after\": " << U.inverted_after
      << ", \"min_det_before\": " << number(U.min_det_before) << ", \"min_det_after\": " << number(U.min_det_after)
      << ", \"rounds\": " << U.rounds << ", \"iterations\": " << U.iterations << ", \"newton_steps\": " << U.newton_steps
      << ", \"free_vertices\": " << U.free_vertices << ", \"budget_spent\": " << (U.budget_spent ? "true" : "false") << ", \"seconds\": " << number(U.seconds) << "}";
}

// {"stage": seconds, ...}, in the order of first appearance; a stage run several times (the
// fold-over removal, once per feature release round) is summed
void write_timings_json(std::ostream& out, const std::vector<std::pair<std::string, double>>& timings)
{
  std::vector<std::pair<std::string, double>> sum;
  for(const auto& t : timings)
  {
    auto it = std::find_if(sum.begin(), sum.end(), [&](const auto& x) { return x.first == t.first; });
    if(it == sum.end()) sum.push_back(t);
    else it->second += t.second;
  }
  out << "{";
  for(std::size_t i = 0; i < sum.size(); ++i) out << (i ? ", " : "") << json_string(sum[i].first) << ": " << number(sum[i].second);
  out << "}";
}

void write_quad_mesh_json(std::ostream& out, const Extraction& quads)
{
  if(!quads) { out << "null"; return; }
  const QC::Quad_mesh_extraction_report& q = *quads;
  out << "{\"vertices\": " << q.vertices << ", \"faces\": " << q.faces << ", \"quads\": " << q.quads << ", \"triangles\": " << q.triangles
      << ", \"pole_triangles\": " << q.pole_triangles << ", \"other_polygons\": " << q.other_polygons << ", \"pole_vertices\": " << q.pole_vertices
      << ",\n    \"interior_valences\": {";
  bool first = true;
  for(const auto& v : q.interior_valences)
  {
    out << (first ? "" : ", ") << "\"" << v.first << "\": " << v.second;
    first = false;
  }
  out << "}, \"irregular_vertices\": " << q.irregular_vertices << ", \"boundary_loops\": " << q.boundary_loops
      << ", \"euler_characteristic\": " << q.euler_characteristic << ",\n    \"unextracted_faces\": " << q.unextracted_faces.size()
      << ", \"unextracted_face_list\": ";
  json_list(out, q.unextracted_faces, [&](std::size_t f) { out << f; }, " ");
  out << ", \"folded_faces\": " << q.folded_faces << ", \"dropped_polygons\": " << q.dropped_polygons << ", \"split_vertices\": " << q.split_vertices
      << ", \"border_loops_without_iso_lines\": " << q.border_loops_without_iso_lines << ", \"vertices_inside_faces\": " << q.vertices_inside_faces << ",\n    \"parameter_area\": " << number(q.parameter_area)
      << ", \"min_quad_angle\": " << number(q.min_quad_angle) << ", \"max_quad_angle\": " << number(q.max_quad_angle)
      << ", \"mean_quad_angle_deviation\": " << number(q.mean_quad_angle_deviation)
      << ", \"complete\": " << (q.complete() ? "true" : "false") << ", \"seconds\": " << number(q.seconds);
  const QC::Quad_mesh_smoothing_report& m = q.smoothing;
  out << ",\n    \"smoothing\": {\"iterations\": " << m.iterations << ", \"surface_vertices\": " << m.surface_vertices
      << ", \"crease_vertices\": " << m.crease_vertices << ", \"fixed_vertices\": " << m.fixed_vertices << ", \"moves\": " << m.moves
      << ", \"min_quad_angle_before\": " << number(m.min_quad_angle_before) << ", \"max_quad_angle_before\": " << number(m.max_quad_angle_before)
      << ", \"mean_quad_angle_deviation_before\": " << number(m.mean_quad_angle_deviation_before) << ", \"seconds\": " << number(m.seconds) << "}}";
}

void write_report(const Options& o, const std::string& source, const Field& F, const Summary& S, const Result& result,
                  const Extraction& quads, const std::vector<std::string>& failed, const std::vector<std::pair<std::string, double>>& stages)
{
  const QC::Frame_field_report& field = F.report;
  const auto& solved = result.parameterization;
  QC::internal::Output_file file(o.report, "the report");
  std::ostream& out = file.stream();
  out << "{\n  \"input\": " << json_string(source) << ",\n  \"field\": " << json_string(o.field)
      << ",\n  \"symmetry_order\": " << F.symmetry << ",\n  \"filled_faces\": " << field.filled_faces
      << ",\n  \"height_filled_regions\": " << field.height_filled_regions
      << ",\n  \"vertices\": " << S.input_vertices << ",\n  \"isolated_vertices\": " << S.isolated_vertices
      << ",\n  \"faces\": " << S.input_faces << ",\n  \"repair\": ";
  write_repair_json(out, S.repair);
  out
      << ",\n  \"components\": " << result.cut_graph.components << ",\n  \"boundary_loops\": " << S.boundary_loops
      << ",\n  \"euler_characteristic\": " << S.chi << ",\n  \"cancelled_cone_pairs\": " << solved.cancelled_cone_pairs
      << ",\n  \"singularities\": ";
  json_list(out, S.singularities, [&](const auto& x) { out << "{\"vertex\": " << x.first << ", \"index\": " << x.second / 4.0 << "}"; });
  out << ",\n  \"index_sum\": " << number(S.index_quarters / 4.0) << ",\n  \"index_sums\": ";
  json_list(out, solved.index_sums, [&](const QC::Component_index_sum& c) {
    out << "{\"faces\": " << c.faces << ", \"euler_characteristic\": " << c.euler_characteristic << ", \"boundary_loops\": "
        << c.boundary_loops << ", \"index_sum\": " << c.quarter_index_sum / 4.0 << ", \"boundary_turning\": " << number(c.boundary_turning)
        << ", \"holds\": " << (c.holds() ? "true" : "false") << "}";
  });
  out << ",\n  \"classic\": " << (o.classic ? "true" : "false") << ",\n  \"quad_stars\": ";
  json_list(out, result.stars, [&](const QC::Quad_star& st) {
    out << "{\"vertex\": " << st.vertex << ", \"index\": " << st.index << ", \"valence\": " << st.valence << ", \"period\": ["
        << st.period[0] << ", " << st.period[1] << "], \"refined\": " << (st.refined ? "true" : "false") << "}";
  });
  out << ",\n  \"refined_stars\": " << result.refined_stars << ",\n  \"refinement_vertices\": " << result.refinement_vertices
      << ",\n  \"quad_star_checks\": {\"stars\": " << result.check.stars << ", \"quads\": " << result.check.quads << ", \"failures\": ";
  json_list(out, result.check.failures, [&](const QC::Quad_star_failure& f) { out << json_string(f.message); }, " ");
  out << "},\n  \"output_vertices\": " << S.output_vertices << ",\n  \"output_faces\": " << S.output_faces
      << ",\n  \"cut_edges\": " << result.cut_graph.cut_edges << ",\n  \"density\": " << number(solved.density) << ",\n  \"rounding\": \"" << rounding_name(solved.rounding) << "\""
      << ",\n  \"energy_first_pass\": " << number(solved.energy_first_pass) << ",\n  \"energy\": " << number(solved.energy)
      << ",\n  \"flipped_faces\": " << solved.flipped_faces << ",\n  \"flipped_face_list\": ";
  json_list(out, solved.flipped_face_indices, [&](std::size_t f) { out << f; }, " ");
  out << ",\n  \"singularities_near_flips\": ";
  json_list(out, solved.singularities_near_flips, [&](Mesh::Vertex_index v) { out << std::size_t(v); }, " ");
  out << ",\n  \"flipped_faces_before_stiffening\": " << solved.flipped_faces_before_stiffening
      << ",\n  \"stiffening_rounds\": " << solved.stiffening_rounds
      << ",\n  \"stiffening_stopped\": " << (solved.stiffening_stopped ? "true" : "false") << ",\n  \"untangle\": ";
  write_untangle_json(out, solved.untangle);
  out << ",\n  \"seam_max_error\": " << number(solved.seam_max_error)
      << ",\n  \"cone_max_error\": " << number(solved.cone_max_error) << ",\n  \"features\": ";
  if(!F.feature_report) out << "null";
  else
  {
    const QC::Feature_report& R = *F.feature_report;
    out << "{\"angle\": " << number(o.feature_angle()) << ", \"edges\": " << R.feature_edges << ", \"sharp_edges\": " << R.sharp_edges
        << ", \"border_edges\": " << R.border_edges << ", \"short_curve_edges\": " << R.short_curve_edges << ", \"curves\": " << R.curves
        << ", \"corners\": " << R.corners << ", \"aligned_edges\": " << solved.feature_edges << ", \"unaligned_edges\": "
        << solved.unaligned_feature_edges << ", \"released_edges\": " << solved.released_feature_edges
        << ", \"release_rounds\": " << solved.feature_release_rounds << ", \"max_error\": " << number(solved.feature_max_error)
        << ", \"field_follows\": " << (F.follows_features ? "true" : "false") << ", \"followed_field\": ";
    if(!F.followed) out << "null";
    else
      out << "{\"flipped_faces\": " << F.followed->flipped_faces << ", \"aligned_edges\": " << F.followed->aligned_edges
          << ", \"released_edges\": " << F.followed->released_edges << "}";
    out << "}";
  }
  out << ",\n  \"gaps\": ";
  json_list(out, solved.cut_paths, [&](const auto& P) {
    out << "{\"edges\": " << P.halfedges.size() << ", \"matching\": " << P.matching << ", \"first_pass\": [" << number(P.gap_first_pass[0])
        << ", " << number(P.gap_first_pass[1]) << "], \"rounded\": [" << number(P.gap[0]) << ", " << number(P.gap[1]) << "]}";
  });
  out << ",\n  \"quad_mesh\": ";
  write_quad_mesh_json(out, quads);
  out << ",\n  \"failed_checks\": ";
  json_list(out, failed, [&](const std::string& f) { out << json_string(f); });
  out << ",\n  \"timings\": ";
  write_timings_json(out, stages);
  out << ",\n  \"field_timings\": ";
  write_timings_json(out, field.timings);
  out << ",\n  \"parameterization_timings\": ";
  write_timings_json(out, solved.timings);
  out << "\n}\n";
  file.commit();
}

// Fails before the mesh is read if an output cannot be written; creates the output folder of
// the run without arguments.
void prepare_outputs(const Options& o)
{
  if(!o.output_folder.empty()) ::mkdir(o.output_folder.c_str(), 0777); // exists already: fine
  for(const std::string* p : {&o.report, &o.out, &o.tessellated, &o.svg, &o.png, &o.quads, &o.quads_png}) check_writable(*p);
}

// Reads the mesh (repaired with --repair) or builds the demo surface.
Input read_input(const Options& o, Mesh& mesh, Progress& progress)
{
  Input input;
  if(!o.mesh.empty())
  {
    struct stat st;
    progress.enable(::stat(o.mesh.c_str(), &st) == 0 && st.st_size > 8000000);
    progress.begin("reading " + o.mesh);
    if(o.repair) input.repair = QC::read_and_repair_triangle_mesh(o.mesh, mesh);
    else QC::read_triangle_mesh(o.mesh, mesh);
    progress.end();
    input.source = o.mesh;
  }
  else if(o.demo == "sphere") { QC::make_icosphere(mesh, 4); input.source = "demo:sphere"; }
  else if(o.demo == "torus") { QC::make_torus(mesh, 2.0, 0.7, 96, 32); input.source = "demo:torus"; }
  else { QC::make_sin_cos_graph(mesh, 16); input.source = "demo:graph"; }
  return input;
}

// --field geodesic:VERTEX[:T]; the vertex is checked here, once the mesh is known.
QC::Frame_field_report geodesic_field(const Field_spec& spec, const Mesh& mesh, Frame_map frames)
{
  const std::size_t v = spec.vertex;
  if(v >= num_vertices(mesh))
    throw QC::Invalid_input("--field geodesic: vertex " + std::to_string(v) + " does not exist (the mesh has " +
                            std::to_string(num_vertices(mesh)) + " vertices)");
  return QC::geodesic_polar_frame_field(mesh, Mesh::Vertex_index(static_cast<Mesh::size_type>(v)), frames,
                                        QC::parameters::smoothing_time(spec.time));
}

// --field file:PATH, one line per face: K0, or K0 K1.
QC::Frame_field_report field_from_file(const std::string& path, const Mesh& mesh, Frame_map frames, int symmetry)
{
  // the vectors' lengths are sizes relative to the longest; --density gives the unit
  auto file = QC::read_frame_field<K::Vector_3>(path);
  QC::scale_to_longest_unit(file);
  const auto order = QC::parameters::symmetry_order(symmetry); // --symmetry, 4 by default
  if(file.k1.empty()) return QC::frames_from_vectors(mesh, file.k0, frames, order);
  if(file.k1.size() != num_faces(mesh))
    throw QC::Invalid_input("the field file has " + std::to_string(file.k1.size()) + " lines of K0 K1 for a mesh of " +
                            std::to_string(num_faces(mesh)) + " faces");
  auto k1 = boost::make_function_property_map<Mesh::Face_index>([&](Mesh::Face_index f) { return file.k1[f]; });
  return QC::frames_from_vectors(mesh, file.k0, frames, QC::parameters::combine(order, QC::parameters::second_vector_map(k1)));
}

// The frame field --field names (checked by check_field()), in the face property "f:frame"; the
// smooth field follows the features unless `follow_features` is false.
Field build_field(const Options& o, Mesh& mesh, bool follow_features = true)
{
  Frame_map frames = mesh.add_property_map<Mesh::Face_index, Frame>("f:frame").first;
  const auto features = mesh.add_property_map<Mesh::Edge_index, bool>("e:feature", false).first;
  std::optional<QC::Feature_report> feature_report;
  const std::string& kind = o.spec.kind;
  if(o.feature_angle() > 0) feature_report = QC::detect_feature_edges(mesh, features, QC::parameters::feature_angle(o.feature_angle()));
  QC::Frame_field_report field;
  bool follows = false;
  const int cross_symmetry = o.symmetry != 0 ? o.symmetry : 4; // of the curvature, smooth and file fields
  if(kind == "height")
    field = QC::height_frame_field(mesh, o.spec.axis, frames, QC::parameters::smoothing_time(o.spec.time));
  else if(kind == "around") field = QC::rotation_frame_field(mesh, o.spec.axis, frames);
  else if(kind == "geodesic") field = geodesic_field(o.spec, mesh, frames);
  else if(kind == "curvature") field = QC::curvature_frame_field(mesh, frames, QC::parameters::symmetry_order(cross_symmetry));
  else if(kind == "smooth")
  {
    const double w = o.spec.weight;
    const auto common = QC::parameters::combine(QC::parameters::symmetry_order(cross_symmetry), QC::parameters::alignment_weight(w),
                                                QC::parameters::boundary_alignment(true));
    follows = follow_features && feature_report && feature_report->feature_edges > 0;
    field = follows ? QC::smoothest_frame_field(mesh, frames, QC::parameters::combine(common, QC::parameters::feature_edge_map(features)))
                    : QC::smoothest_frame_field(mesh, frames, common);
  }
  else field = field_from_file(o.spec.path, mesh, frames, cross_symmetry);
  const int symmetry = o.symmetry != 0 ? o.symmetry : field.symmetry_order;
  return Field{frames, field, symmetry, features, feature_report, follows, std::nullopt, std::string()};
}

Input_counts count_input(const Mesh& mesh)
{
  Input_counts counts;
  counts.vertices = num_vertices(mesh);
  counts.faces = num_faces(mesh);
  for(auto v : vertices(mesh)) counts.isolated += mesh.is_isolated(v) ? 1 : 0;
  counts.chi = long(num_vertices(mesh) - counts.isolated) - long(num_edges(mesh)) + long(num_faces(mesh));
  return counts;
}

// The QuadCover solve, with the vertices of positive integral index as quad stars (but with
// --classic).
// The most quads --quads builds (extract_quad_mesh()'s default maximum_quad_count()).
constexpr std::size_t max_quads = 5000000;

Result parameterize(const Options& o, const Field& field, Mesh& mesh, Uv_map uv, Progress& progress)
{
  const double density = o.edge_length > 0 ? 1 / o.edge_length : o.density; // 0: default
  double cell = density > 0 ? 1 / density : 0; // of --cancel-cones; the default density is 50 / bbox diagonal
  if(o.quad_count > 0) // the cell of unit frames: N cells cover the surface
  {
    const double area = CGAL::Polygon_mesh_processing::area(mesh);
    cell = area > 0 && std::isfinite(area) ? std::sqrt(area / double(o.quad_count)) : 0;
  }
  else if(density == 0)
  {
    CGAL::Bbox_3 box;
    for(Mesh::Vertex_index v : mesh.vertices())
      if(!mesh.is_isolated(v)) box += mesh.point(v).bbox();
    const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                      CGAL::square(box.zmax() - box.zmin()));
    cell = diagonal > 0 && std::isfinite(diagonal) ? diagonal / 50 : 0; // 0: no extent, which the checks name
  }
  // The quad mesh has about one face per cell: (area / cell²) for unit frames, shorter ones give
  // fewer. One far too large is refused before the solve (extract_quad_mesh() refuses the map
  // itself if rounding blows it up).
  if((!o.quads.empty() || !o.quads_png.empty()) && cell > 0)
  {
    const double cells = CGAL::Polygon_mesh_processing::area(mesh) / (cell * cell);
    if(cells > double(max_quads))
      throw Usage_error("the density gives about " + number(cells) + " quads; --quads builds at most " +
                        std::to_string(max_quads) + " (about 1.6 KB each while it is built): lower --density or set --quad-count");
  }
  const auto options = QC::parameters::combine(QC::parameters::symmetry_order(field.symmetry),
                                               QC::parameters::cone_cancellation_distance(o.cancel_cones * cell),
                                               QC::parameters::integer_singularities(o.integer_singularities),
                                               QC::parameters::stiffening_rounds(o.stiffening),
                                               QC::parameters::untangle(o.untangle),
                                               QC::parameters::positive_index_stars(!o.classic),
                                               QC::parameters::feature_edge_map(field.features));
  progress.begin("parameterizing " + std::to_string(num_faces(mesh)) + " faces");
  // --rounding when given, else the library's default (Seamless_parameterizer::default_rounding())
  auto solve = [&](const auto& np) {
    return o.quad_count > 0 ? QC::parameterize_with_quad_stars(mesh, field.frames, uv, QC::parameters::combine(np, QC::parameters::quad_count(o.quad_count)))
         : density > 0      ? QC::parameterize_with_quad_stars(mesh, field.frames, uv, QC::parameters::combine(np, QC::parameters::density(density)))
                            : QC::parameterize_with_quad_stars(mesh, field.frames, uv, np);
  };
  Result result = o.rounding_given ? solve(QC::parameters::combine(options, QC::parameters::rounding(o.rounding))) : solve(options);
  progress.end();
  return result;
}

// The files asked for: OBJ, tessellated OBJ, SVG of the texture domain, PNG render.
void write_outputs(const Options& o, const Mesh& mesh, Uv_map uv, Progress& progress)
{
  std::cout.flush(); // an output may be /dev/stdout: what was printed comes first
  if(!o.out.empty())
  {
    progress.begin("writing " + o.out);
    QC::write_obj(o.out, mesh, uv);
    progress.end();
  }
  if(!o.tessellated.empty())
  {
    progress.begin("writing " + o.tessellated);
    QC::write_tessellated_obj(o.tessellated, mesh, uv, QC::parameters::tessellation_level(o.tessellation));
    progress.end();
  }
  if(!o.svg.empty())
  {
    progress.begin("drawing " + o.svg);
    QC::write_texture_svg(o.svg, mesh, uv);
    progress.end();
  }
  if(!o.png.empty())
  {
    progress.begin("rendering " + o.png);
    const auto common = QC::parameters::combine(QC::parameters::image_size(o.size[0], o.size[1]),
                                                QC::parameters::texture_pattern(o.texture),
                                                QC::parameters::mark_singularities(o.marks),
                                                QC::parameters::draw_edges(o.edges));
    if(o.view_given) QC::render_png(o.png, mesh, uv, QC::parameters::combine(common, QC::parameters::view_direction(o.view[0], o.view[1], o.view[2])));
    else QC::render_png(o.png, mesh, uv, common);
    progress.end();
  }
}

// The quad mesh as OBJ or OFF, by the file name's ending.
void write_quad_mesh(const std::string& path, const Mesh& q)
{
  QC::internal::Output_file file(path, "the quad mesh");
  std::ostream& out = file.stream();
  out.precision(17);
  const bool off = QC::internal::lower_case_extension(path) == "off"; // OBJ otherwise (/dev/stdout)
  if(off) out << "OFF\n" << num_vertices(q) << ' ' << num_faces(q) << " 0\n";
  for(Mesh::Vertex_index v : vertices(q))
  {
    const K::Point_3& p = q.point(v);
    out << (off ? "" : "v ") << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  }
  for(Mesh::Face_index f : faces(q))
  {
    if(off) out << q.degree(f);
    else out << 'f';
    for(Mesh::Halfedge_index h : CGAL::halfedges_around_face(q.halfedge(f), q)) out << ' ' << std::size_t(q.target(h)) + (off ? 0 : 1);
    out << '\n';
  }
  file.commit();
}

// The quad mesh rendered with its edges: each polygon as a fan of triangles about its centroid,
// with texture coordinates that put each polygon edge, and only it, on a grid line.
void render_quad_mesh_png(const Options& o, const Mesh& q)
{
  Mesh t;
  Uv_map uv = t.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv").first;
  for(Mesh::Vertex_index v : vertices(q)) t.add_vertex(q.point(v));
  for(Mesh::Face_index f : faces(q))
  {
    std::vector<Mesh::Vertex_index> corners;
    for(Mesh::Halfedge_index h : CGAL::halfedges_around_face(q.halfedge(f), q)) corners.push_back(q.target(h));
    double c[3] = {0, 0, 0};
    for(Mesh::Vertex_index v : corners)
      for(int i = 0; i < 3; ++i) c[i] += q.point(v)[i] / double(corners.size());
    const Mesh::Vertex_index centre = t.add_vertex(K::Point_3(c[0], c[1], c[2]));
    for(std::size_t k = 0; k < corners.size(); ++k)
    {
      const Mesh::Vertex_index a = corners[k], b = corners[(k + 1) % corners.size()];
      const Mesh::Face_index g = t.add_face(centre, a, b);
      if(g == Mesh::null_face()) continue;
      for(Mesh::Halfedge_index h : CGAL::halfedges_around_face(t.halfedge(g), t))
        uv[h] = t.target(h) == centre ? K::Point_2(0.5, 0.5) : t.target(h) == a ? K::Point_2(0, 0) : K::Point_2(1, 0);
    }
  }
  const auto common = QC::parameters::combine(QC::parameters::image_size(o.size[0], o.size[1]),
                                              QC::parameters::texture_pattern(QC::Texture_pattern::grid));
  if(o.view_given) QC::render_png(o.quads_png, t, uv, QC::parameters::combine(common, QC::parameters::view_direction(o.view[0], o.view[1], o.view[2])));
  else QC::render_png(o.quads_png, t, uv, common);
}

// With --quads or --quads-png: the quad mesh of the map, written and rendered.
Extraction extract_quads(const Options& o, const Mesh& mesh, Uv_map uv, Progress& progress)
{
  if(o.quads.empty() && o.quads_png.empty()) return std::nullopt;
  progress.begin("extracting the quad mesh");
  Mesh q;
  QC::Quad_mesh_extraction_report r;
  try
  {
    const auto smoothing = QC::parameters::quad_smoothing_iterations(o.quad_smoothing);
    const auto features = mesh.property_map<Mesh::Edge_index, bool>("e:feature"); // the edges the map follows
    r = features.second ? QC::extract_quad_mesh(mesh, uv, q, QC::parameters::combine(smoothing, QC::parameters::feature_edge_map(features.first)))
                        : QC::extract_quad_mesh(mesh, uv, q, smoothing);
  }
  catch(const QC::Invalid_input& e) // the solve's own map: not the user's input
  {
    throw QC::Numerical_failure(std::string("the quad mesh of the map cannot be built: ") + e.what());
  }
  progress.end();
  std::cout.flush();
  if(!o.quads.empty()) write_quad_mesh(o.quads, q);
  if(!o.quads_png.empty())
  {
    progress.begin("rendering " + o.quads_png);
    render_quad_mesh_png(o, q);
    progress.end();
  }
  return r;
}

void print_written_files(const Options& o)
{
  for(const std::string* p : {&o.out, &o.tessellated, &o.svg, &o.png, &o.quads, &o.quads_png})
    if(!p->empty()) std::cout << "wrote " << *p << (p == &o.tessellated ? " (with its .mtl and _grid.png)" : "") << "\n";
}

void print_output_folder(const Options& o)
{
  if(o.output_folder.empty()) return;
  char* here = ::realpath(o.output_folder.c_str(), nullptr);
  std::cout << "output folder: " << (here ? std::string(here) : o.output_folder)
            << " (the built-in sphere: OBJ, tessellated OBJ, PNG, SVG, quad mesh, report; see --help for options)\n";
  std::free(here);
}

int run(const Options& o)
{
  Stopwatch clock;
  Progress progress;
  prepare_outputs(o);
  Mesh first_mesh;
  const Input input = read_input(o, first_mesh, progress);
  clock.stage("input");
  const Input_counts counts = count_input(first_mesh);
  progress.enable(num_faces(first_mesh) >= 100000);
  // A second attempt, if the field follows the features, on a copy of the input (the quad stars
  // change the mesh): the map of a field that follows noisy creases can fold where the free
  // field's map puts the same curves on iso-lines.
  Mesh second_mesh;
  if(o.feature_angle() > 0 && o.smooth_field()) second_mesh = first_mesh;
  Field field = build_field(o, first_mesh);
  clock.stage("field");
  Uv_map uv = first_mesh.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv").first;
  Result result = parameterize(o, field, first_mesh, uv, progress);
  clock.stage("parameterization");
  Mesh* chosen = &first_mesh;
  const auto& P = result.parameterization;
  if(field.follows_features && (P.flipped_faces > 0 || P.released_feature_edges > 0))
  {
    try
    {
      Field free_field = build_field(o, second_mesh, false);
      Uv_map free_uv = second_mesh.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv").first;
      Result free_result = parameterize(o, free_field, second_mesh, free_uv, progress);
      const auto& Q = free_result.parameterization;
      if(Q.flipped_faces < P.flipped_faces || (Q.flipped_faces == P.flipped_faces && Q.feature_edges > P.feature_edges))
      {
        free_field.followed = Feature_attempt{P.flipped_faces, P.feature_edges, P.released_feature_edges};
        field = free_field;
        uv = free_uv;
        result = std::move(free_result);
        chosen = &second_mesh;
      }
    }
    catch(const std::runtime_error& e) // Invalid_input, Numerical_failure: the first map stands
    {
      field.free_field_failure = e.what();
    }
    clock.stage("second parameterization (free field)");
  }
  Mesh& mesh = *chosen;
  write_outputs(o, mesh, uv, progress);
  clock.stage("output");
  const Extraction quads = extract_quads(o, mesh, uv, progress);
  if(quads) clock.stage("quad mesh");

  const Summary summary = summarize(result, input, counts, mesh);
  print_summary(std::cout, o, input.source, field, summary, result);
  if(quads) print_quad_mesh_summary(std::cout, *quads);
  print_written_files(o);
  const std::vector<std::string> failed = failed_checks(result, quads, o);
  if(!o.report.empty())
  {
    std::cout.flush();
    write_report(o, input.source, field, summary, result, quads, failed, clock.stages());
    std::cout << "wrote " << o.report << "\n";
  }
  print_output_folder(o);
  for(const std::string& f : failed) std::cerr << "quad_cover: check failed: " << f << "\n";
  return failed.empty() ? 0 : 5;
}

// A run on a large mesh allocates and frees several GiB (sparse factors, assembly buffers). By
// default glibc returns large freed blocks to the system and maps new memory in 4 KiB pages, so
// every new block is paid for again in page faults: a third of a million-face run on a virtual
// machine. On Linux with glibc the tool therefore restarts itself once with malloc told to keep
// freed memory for reuse (mmap_max=0, trim_threshold) and to use transparent huge pages
// (hugetlb=1). A GLIBC_TUNABLES already in the environment (even empty) is left alone.
void restart_with_reusing_allocator(char** argv)
{
#if defined(__linux__) && defined(__GLIBC__)
  if(std::getenv("GLIBC_TUNABLES") != nullptr) return; // the caller's settings, or restarted already
  if(::setenv("GLIBC_TUNABLES", "glibc.malloc.hugetlb=1:glibc.malloc.mmap_max=0:glibc.malloc.trim_threshold=68719476736", 0) != 0)
    return;
  ::execv("/proc/self/exe", argv);
  ::unsetenv("GLIBC_TUNABLES"); // no restart (no /proc): go on with the default allocator
#else
  (void)argv;
#endif
}

} // namespace

int main(int argc, char** argv)
{
  restart_with_reusing_allocator(argv);
  QC::internal::remove_temporaries_on_signals(); // no partial output left by Ctrl-C or kill
  Options o;
  try
  {
    o = parse(argc, argv);
    return run(o);
  }
  catch(const Usage_error& e)
  {
    std::cerr << "quad_cover: " << one_line(e.what()) << " (quad_cover --help lists the options)\n";
    return 2;
  }
  catch(const QC::Invalid_input& e)
  {
    std::cerr << "quad_cover: invalid input: " << one_line(e.what()) << (e.repairable() && !o.repair && !o.mesh.empty() ? " (try --repair)" : "") << "\n";
    return 3;
  }
  catch(const QC::Numerical_failure& e)
  {
    std::cerr << "quad_cover: numerical failure: " << one_line(e.what()) << "\n";
    return 4;
  }
  catch(const std::exception& e) // anything else (out of memory, ...): reported as a failure
  {
    std::cerr << "quad_cover: error: " << one_line(e.what()) << "\n";
    return 4;
  }
}
