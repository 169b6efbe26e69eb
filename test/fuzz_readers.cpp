// SPDX-License-Identifier: GPL-3.0-or-later
// Seeded mutation fuzzing of the mesh and field readers and of the pipeline behind them.
//
// Valid seed files (ASCII and binary OFF, OBJ, PLY and STL, field files) are mutated (bytes
// flipped, inserted, deleted, repeated, tokens replaced by extreme ones, truncated) and every
// mutant is read, read with repair and, when it reads, parameterized. Each must end in one of
// the documented outcomes: a valid mesh (or field) with every face its PLY or binary STL
// header declares, or `Invalid_input`; a solve either returns
// a map whose report is true (finite texture coordinates, Σ ind = χ per component, flips as
// counted here with exact predicates) or throws `Invalid_input` / `Numerical_failure` leaving
// the mesh unchanged. Anything else (another exception, a crash, a sanitizer report) fails.
//
// The run is reproducible: QUAD_COVER_FUZZ_SEED (default 1) and QUAD_COVER_FUZZ_ITERATIONS
// (default 20000) choose the mutants; QUAD_COVER_FUZZ_SECONDS (default 60) stops the run early so
// that a slow build (sanitizers) stays within its budget. A failing mutant is saved beside the
// temporary files and its name printed, to be replayed with QUAD_COVER_FUZZ_REPLAY=PATH.
#define BOOST_TEST_MODULE fuzz_readers
#include "test_util.h"

#include <CGAL/Polygon_mesh_processing/orientation.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Seed
{
  std::string extension; // "off", "obj", "ply", "stl" or "txt" (a field file)
  std::string text;
};

const char* const octa_vertices[] = {"1 0 0", "-1 0 0", "0 1 0", "0 -1 0", "0 0 1", "0 0 -1"};
const int octa_faces[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};

// A binary PLY octahedron with indices of the type `index` (int or ushort).
std::string binary_ply(const std::string& index = "int")
{
  std::string s = "ply\nformat binary_little_endian 1.0\nelement vertex 6\nproperty float x\nproperty float y\n"
                  "property float z\nelement face 8\nproperty list uchar " + index + " vertex_indices\nend_header\n";
  auto put = [&s](const void* p, std::size_t n) { s.append(static_cast<const char*>(p), n); }; // little endian host
  for(const char* v : octa_vertices)
  {
    std::istringstream in(v);
    for(int i = 0; i < 3; ++i)
    {
      float x = 0;
      in >> x;
      put(&x, 4);
    }
  }
  for(const auto& f : octa_faces)
  {
    const unsigned char three = 3;
    put(&three, 1);
    for(int i = 0; i < 3; ++i) put(&f[i], index == "ushort" ? 2 : 4);
  }
  return s;
}

// Big-endian int32 / float32, as in OFF BINARY; little-endian as in binary STL.
void put_be(std::string& s, std::uint32_t u)
{ for(int k = 3; k >= 0; --k) s += char((u >> (8 * k)) & 255); }
void put_le(std::string& s, std::uint32_t u)
{ for(int k = 0; k < 4; ++k) s += char((u >> (8 * k)) & 255); }
std::uint32_t bits(float f)
{
  std::uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}

float coordinate(int vertex, int axis)
{
  std::istringstream in(octa_vertices[vertex]);
  float x[3] = {0, 0, 0};
  in >> x[0] >> x[1] >> x[2];
  return x[axis];
}

std::string binary_off()
{
  std::string s = "OFF BINARY\n";
  put_be(s, 6); put_be(s, 8); put_be(s, 0);
  for(int v = 0; v < 6; ++v)
    for(int a = 0; a < 3; ++a) put_be(s, bits(coordinate(v, a)));
  for(const auto& f : octa_faces)
  {
    put_be(s, 3);
    for(int i = 0; i < 3; ++i) put_be(s, std::uint32_t(f[i]));
    put_be(s, 0);
  }
  return s;
}

std::string binary_stl()
{
  std::string s(80, ' ');
  put_le(s, 8);
  for(const auto& f : octa_faces)
  {
    for(int a = 0; a < 3; ++a) put_le(s, bits(0.f)); // normal
    for(int i = 0; i < 3; ++i)
      for(int a = 0; a < 3; ++a) put_le(s, bits(coordinate(f[i], a)));
    s += std::string(2, '\0');
  }
  return s;
}

std::vector<Seed> seeds()
{
  std::string v, f, obj, ply = "ply\nformat ascii 1.0\nelement vertex 6\nproperty float x\nproperty float y\n"
                               "property float z\nelement face 8\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string ply_uchar = "ply\nformat ascii 1.0\nelement vertex 6\nproperty double x\nproperty double y\n"
                                "property double z\nelement face 8\nproperty list uchar uchar vertex_indices\nend_header\n";
  for(const char* p : octa_vertices) v += std::string(p) + "\n";
  for(const auto& t : octa_faces) f += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
  for(const char* p : octa_vertices) obj += "v " + std::string(p) + "\n";
  obj += "vt 0 0\nvn 0 0 1\n";
  for(const auto& t : octa_faces)
    obj += "f " + std::to_string(t[0] + 1) + "/1/1 " + std::to_string(t[1] + 1) + "//1 " + std::to_string(t[2] - 6) + "\n";
  std::string stl = "solid octahedron\n";
  for(const auto& t : octa_faces)
  {
    stl += " facet normal 0 0 0\n  outer loop\n";
    for(int i = 0; i < 3; ++i) stl += "   vertex " + std::string(octa_vertices[t[i]]) + "\n";
    stl += "  endloop\n endfacet\n";
  }
  stl += "endsolid octahedron\n";
  std::string field3, field6;
  for(int i = 0; i < 8; ++i)
  {
    field3 += "0.3 0.8 " + std::to_string(0.1 * i) + "\n";
    field6 += "1 0.2 0 0 1 " + std::to_string(0.05 * i) + " # face " + std::to_string(i) + "\n";
  }
  // an icosphere: more vertices and faces for the mutations to reach the algorithms
  Mesh ico;
  QC::make_icosphere(ico, 1);
  std::ostringstream big;
  big.precision(17);
  big << "OFF\n" << num_vertices(ico) << ' ' << num_faces(ico) << " 0\n";
  for(auto x : vertices(ico)) big << ico.point(x) << '\n';
  for(auto t : faces(ico))
  {
    big << '3';
    for(auto h : CGAL::halfedges_around_face(halfedge(t, ico), ico)) big << ' ' << std::size_t(target(h, ico));
    big << '\n';
  }
  return {{"off", "OFF\n6 8 0\n" + v + f}, {"off", big.str()}, {"obj", obj}, {"ply", ply + v + f},
          {"ply", binary_ply()}, {"stl", stl}, {"off", binary_off()}, {"stl", binary_stl()},
          {"txt", field3}, {"txt", field6}, {"ply", binary_ply("ushort")}, {"ply", ply_uchar + v + f}};
}

// The tokens a mutation may insert: extreme numbers, keywords of the formats, separators.
const char* const interesting[] = {"-1", "0", "1", "3", "4", "-0", "7", "255", "256", "65536", "2147483648", "4294967296",
  "99999999999999999999", "1e308", "1e309", "-1e309", "1e-320", "nan", "-nan", "inf", "0x1p-1074", "1.5", "3.", ".",
  "-", "+", "e", "#", "\n", "\r\n", "\r", "\t", " ", "", "/", "//", "1/2/3", "1//", "v", "f", "vt", "OFF", "COFF",
  "NOFF", "STOFF", "4OFF", "OFF BINARY", "ply", "element", "property", "list", "uchar", "int", "float", "double",
  "end_header", "format ascii 1.0", "format binary_big_endian 1.0", "element face 1000000000", "property list int int",
  "solid", "facet", "vertex", "endloop", "endfacet", "endsolid", "\xff\xfe"}; // a NUL byte: token() adds it

class Mutator
{
public:
  explicit Mutator(std::uint64_t seed) : rng_(seed) {}

  std::size_t below(std::size_t n) { return n == 0 ? 0 : std::size_t(rng_() % n); }

  std::string token()
  {
    if(below(8) == 0) // random bytes
    {
      std::string s(1 + below(6), ' ');
      for(char& c : s) c = char(below(256));
      return s;
    }
    if(below(12) == 0) return std::string(1, '\0');
    return interesting[below(sizeof(interesting) / sizeof(interesting[0]))];
  }

  std::string mutate(std::string s)
  {
    const std::size_t rounds = 1 + below(4);
    for(std::size_t r = 0; r < rounds; ++r)
    {
      const std::size_t at = below(s.size() + 1);
      switch(below(7))
      {
        case 0: if(!s.empty()) s[below(s.size())] = char(below(256)); break;
        case 1: s.insert(at, token()); break;
        case 2: s.erase(at, 1 + below(16)); break;
        case 3: // repeat a range (more records than declared, duplicated faces)
        {
          const std::size_t from = below(s.size() + 1), n = below(64);
          s.insert(at, s.substr(from, n));
          break;
        }
        case 4: s.resize(at); break; // truncated
        case 5: // replace the token at `at` by an interesting one
        {
          std::size_t b = at, e = at;
          while(b > 0 && !std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
          while(e < s.size() && !std::isspace(static_cast<unsigned char>(s[e]))) ++e;
          s.replace(b, e - b, token());
          break;
        }
        default: // a digit changed: other indices and counts
          for(std::size_t i = at, k = 0; k < s.size(); ++k, i = (i + 1) % s.size())
            if(std::isdigit(static_cast<unsigned char>(s[i]))) { s[i] = char('0' + below(10)); break; }
      }
    }
    return s;
  }

private:
  std::mt19937_64 rng_;
};

std::size_t environment(const char* name, std::size_t fallback)
{
  const char* v = std::getenv(name);
  return v != nullptr && *v != '\0' ? std::size_t(std::strtoull(v, nullptr, 10)) : fallback;
}

std::filesystem::path work_folder()
{
  const auto p = std::filesystem::temp_directory_path() / ("quad_cover_fuzz_" + std::to_string(::getpid()));
  std::filesystem::create_directories(p);
  return p;
}

void write_file(const std::filesystem::path& p, const std::string& text)
{
  std::ofstream out(p, std::ios::binary);
  out << text;
}

using Outcomes = std::map<std::string, std::size_t>;

/// Faces of `m` whose (u, v) triangle (or quad's corner triangles) is not positively oriented,
/// counted with exact predicates, as the report claims to count them.
template <class UVMap>
std::size_t count_flips(const Mesh& m, const UVMap& uv)
{
  std::size_t flips = 0;
  for(auto f : faces(m))
  {
    std::vector<K::Point_2> p;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, m), m)) p.push_back(get(uv, h));
    if(p.size() == 3 && CGAL::orientation(p[0], p[1], p[2]) != CGAL::LEFT_TURN) ++flips;
  }
  return flips;
}

/// Solves `m` with the height field and checks what the report claims; false with a reason
/// when an outcome is not a documented one.
bool solve_and_check(Mesh& m, Outcomes& outcomes, std::string& why)
{
  auto frames = m.add_property_map<face_descriptor, Frame>("f:fuzz_frame").first;
  auto uv = m.add_property_map<halfedge_descriptor, K::Point_2>("h:fuzz_uv").first;
  const std::size_t nv = num_vertices(m), nf = num_faces(m);
  std::vector<K::Point_3> points(m.points().begin(), m.points().end());
  try
  {
    const auto field = QC::height_frame_field(m, QC::Axis::z, frames);
    const auto r = QC::parameterize_with_quad_stars(m, frames, uv, QC::parameters::symmetry_order(field.symmetry_order));
    for(auto h : halfedges(m))
      if(!is_border(h, m) && (!std::isfinite(get(uv, h).x()) || !std::isfinite(get(uv, h).y())))
      { why = "a texture coordinate is not finite"; return false; }
    for(const auto& c : r.parameterization.index_sums)
      if(!c.holds()) { why = "a component's indices do not sum to its Euler characteristic"; return false; }
    if(count_flips(m, uv) > r.parameterization.flipped_faces) // quads are not counted here
    { why = "more flipped triangles than the report says"; return false; }
    if(!m.is_valid(false)) { why = "the output mesh is not valid"; return false; }
    ++outcomes["solved"];
    m.remove_property_map(frames);
    m.remove_property_map(uv);
    return true;
  }
  catch(const QC::Invalid_input&)
  {
    ++outcomes["solve refused (invalid input)"];
  }
  catch(const QC::Numerical_failure&)
  {
    ++outcomes["solve failed (numerical failure)"];
  }
  catch(const std::exception& e)
  {
    why = std::string("the solve threw an undocumented exception: ") + e.what();
    return false;
  }
  // a failed solve leaves the caller's mesh as it was
  bool same = num_faces(m) == nf && num_vertices(m) == nv;
  for(std::size_t i = 0; same && i < points.size(); ++i)
  {
    const K::Point_3& p = m.point(vertex_descriptor(static_cast<Mesh::size_type>(i)));
    same = (p == points[i]) || (std::isnan(p.x()) || std::isnan(p.y()) || std::isnan(p.z()));
  }
  if(!same) { why = "a failed solve changed the mesh"; return false; }
  m.remove_property_map(frames);
  m.remove_property_map(uv);
  return true;
}

/// The faces a PLY or binary STL file declares (its first `element face N` line, the count at
/// byte 80 of a binary STL file), or -1: a strict read that succeeds has exactly that many.
long long declared_faces(const std::filesystem::path& file, const std::string& extension)
{
  std::ifstream in(file, std::ios::binary);
  std::ostringstream all;
  all << in.rdbuf();
  const std::string text = all.str();
  if(extension == "ply")
  {
    std::istringstream header(text.substr(0, text.find("end_header")));
    std::string line;
    while(std::getline(header, line))
    {
      std::istringstream l(line);
      std::string element, name, rest;
      long long n = 0;
      if(l >> element >> name >> n && element == "element" && name == "face" && !(l >> rest)) return n;
    }
    return -1;
  }
  const std::size_t start = text.find_first_not_of(" \t\r\n\f\v");
  if(extension == "stl" && text.size() >= 84 && (start == std::string::npos || text.compare(start, 5, "solid") != 0))
    return (long long)(static_cast<unsigned char>(text[80])) | ((long long)(static_cast<unsigned char>(text[81])) << 8) |
           ((long long)(static_cast<unsigned char>(text[82])) << 16) | ((long long)(static_cast<unsigned char>(text[83])) << 24);
  return -1;
}

/// Reads one mutant every way; false with a reason when an outcome is not a documented one.
bool run_one(const std::filesystem::path& file, const std::string& extension, Outcomes& outcomes, std::string& why)
{
  if(extension == "txt")
  {
    try
    {
      const auto field = QC::read_frame_field<K::Vector_3>(file.string());
      ++outcomes["field read"];
      Mesh octa;
      std::istringstream in("OFF\n6 8 0\n1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n3 0 2 4\n3 2 1 4\n3 1 3 4\n"
                            "3 3 0 4\n3 2 0 5\n3 1 2 5\n3 3 1 5\n3 0 3 5\n");
      CGAL::IO::read_OFF(in, octa);
      auto frames = octa.add_property_map<face_descriptor, Frame>("f:frame").first;
      auto copy = field;
      QC::scale_to_longest_unit(copy);
      try
      {
        if(copy.k1.empty() || copy.k1.size() != copy.k0.size()) QC::frames_from_vectors(octa, copy.k0, frames);
        else
        {
          auto k1 = boost::make_function_property_map<face_descriptor>([&](face_descriptor f) { return copy.k1[f]; });
          QC::frames_from_vectors(octa, copy.k0, frames, QC::parameters::second_vector_map(k1));
        }
        for(auto f : faces(octa))
          if(!std::isfinite(frames[f].k0.x() + frames[f].k0.y() + frames[f].k0.z()))
          { why = "a frame is not finite"; return false; }
        ++outcomes["field used"];
      }
      catch(const QC::Invalid_input&) { ++outcomes["field refused (invalid input)"]; }
    }
    catch(const QC::Invalid_input&) { ++outcomes["field file refused"]; }
    catch(const std::exception& e) { why = std::string("undocumented exception: ") + e.what(); return false; }
    return true;
  }
  Mesh strict, repaired;
  QC::make_icosphere(strict, 0); // must stay as it is when the read fails
  const std::size_t before = num_faces(strict);
  try
  {
    QC::read_triangle_mesh(file.string(), strict);
    ++outcomes["read"];
    if(!strict.is_valid(false) || !CGAL::is_triangle_mesh(strict))
    { why = "read_triangle_mesh gave an invalid triangle mesh"; return false; }
    const long long declared = declared_faces(file, extension);
    if(declared >= 0 && std::size_t(declared) != num_faces(strict))
    {
      why = "the read kept " + std::to_string(num_faces(strict)) + " faces of the " + std::to_string(declared) + " the header declares";
      return false;
    }
    if(!solve_and_check(strict, outcomes, why)) return false;
  }
  catch(const QC::Invalid_input& e)
  {
    ++outcomes[e.repairable() ? "refused (repairable)" : "refused"];
    if(num_faces(strict) != before) { why = "the mesh was changed by a failed read"; return false; }
    if(std::strchr(e.what(), '\n') != nullptr) { why = "the message is not one line"; return false; }
  }
  catch(const std::exception& e)
  {
    why = std::string("read_triangle_mesh threw an undocumented exception: ") + e.what();
    return false;
  }
  try
  {
    QC::read_and_repair_triangle_mesh(file.string(), repaired);
    ++outcomes["repaired"];
    if(!repaired.is_valid(false) || !CGAL::is_triangle_mesh(repaired))
    { why = "the repair gave an invalid triangle mesh"; return false; }
    if(!solve_and_check(repaired, outcomes, why)) return false;
  }
  catch(const QC::Invalid_input&)
  {
    ++outcomes["repair refused"];
  }
  catch(const std::exception& e)
  {
    why = std::string("read_and_repair_triangle_mesh threw an undocumented exception: ") + e.what();
    return false;
  }
  return true;
}

} // namespace

BOOST_AUTO_TEST_CASE(mutated_files_end_in_documented_outcomes)
{
  const auto folder = work_folder();
  if(const char* replay = std::getenv("QUAD_COVER_FUZZ_REPLAY"))
  {
    const std::filesystem::path p(replay);
    Outcomes outcomes;
    std::string why;
    BOOST_CHECK_MESSAGE(run_one(p, p.extension().string().substr(1), outcomes, why), p << ": " << why);
    return;
  }
  const std::size_t seed = environment("QUAD_COVER_FUZZ_SEED", 1);
  const std::size_t iterations = environment("QUAD_COVER_FUZZ_ITERATIONS", 20000);
  const double budget = double(environment("QUAD_COVER_FUZZ_SECONDS", 60));
  const std::vector<Seed> start = seeds();
  Mutator mutator(seed);
  Outcomes outcomes;
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t done = 0, failures = 0, slowest_mutant = 0;
  double slowest = 0;
  for(; done < iterations; ++done)
  {
    if(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > budget) break;
    const Seed& s = start[done % start.size()];
    const std::string text = done < start.size() ? s.text : mutator.mutate(s.text); // the seeds themselves first
    const auto file = folder / ("mutant." + s.extension);
    write_file(file, text);
    std::string why;
    const auto m0 = std::chrono::steady_clock::now();
    const bool ok = run_one(file, s.extension, outcomes, why);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - m0).count();
    if(seconds > slowest)
    {
      slowest = seconds;
      slowest_mutant = done;
      std::filesystem::copy_file(file, folder / ("slowest." + s.extension), std::filesystem::copy_options::overwrite_existing);
    }
    if(!ok)
    {
      const auto kept = folder / ("failure_" + std::to_string(done) + "." + s.extension);
      std::filesystem::copy_file(file, kept, std::filesystem::copy_options::overwrite_existing);
      BOOST_ERROR("mutant " << done << " (seed " << seed << "): " << why << "; kept as " << kept.string());
      if(++failures == 10) break;
    }
  }
  std::ostringstream summary;
  for(const auto& o : outcomes) summary << "  " << o.first << ": " << o.second << "\n";
  BOOST_TEST_MESSAGE(done << " mutants (seed " << seed << ") in "
                          << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s:\n"
                          << summary.str());
  std::cout << done << " mutants, outcomes:\n" << summary.str() << "slowest: mutant " << slowest_mutant << ", "
            << slowest << " s\n";
  // the seeds themselves must read and solve (else the mutants test nothing)
  BOOST_CHECK_GE(outcomes["read"], 10u);
  BOOST_CHECK_GE(outcomes["field used"], 2u);
  BOOST_CHECK_GE(done, std::min<std::size_t>(iterations, 200));
  // no input may make the readers or the solve of an octahedron-sized mesh run away
  const double slow = double(environment("QUAD_COVER_FUZZ_SLOW_SECONDS", 20));
  BOOST_CHECK_MESSAGE(slowest <= slow, "mutant " << slowest_mutant << " took " << slowest << " s (more than " << slow
                                                 << "); kept as " << (folder / "slowest.*").string());
  if(failures == 0 && slowest <= slow) std::filesystem::remove_all(folder);
}
