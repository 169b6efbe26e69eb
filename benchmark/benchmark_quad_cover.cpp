// SPDX-License-Identifier: GPL-3.0-or-later
// Times every stage of the QuadCover pipeline (field, matching, singularities, cut graph,
// layout, assembly, factorization, solve, rounding) and the peak memory, and, for reference, one
// sparse Cholesky factorization + solve of the same mesh's cotangent Laplacian; prints one JSON
// line per run with the ratio total / Laplacian.
//
// Usage: benchmark_quad_cover [--sizes 10000,100000,1000000] [--case torus|sphere|cube]
//                             [--stiffening R] [--subdivide K] [--quad-stars] [--fields]
//                             [--pipeline FIELD] [--extract] [--density S] [--features] [mesh.off ...]
//   --quad-stars: run parameterize_with_quad_stars() instead (the extension, in place).
//   --extract: with --quad-stars, solve with every cone on an integer point and time
//   extract_quad_mesh() on the result: its seconds, its ratio to the solve's, the quad mesh's
//   counts, and the peak memory before and after it; --density S sets the grid density of that
//   solve (default: 50 cells along the bounding-box diagonal), for grids as fine as the mesh.
//   --features: detect the sharp features (35°), then the smoothest field and the solve with and
//   without them (both run once untimed first, so that both find the memory the other freed):
//   the seconds of each, the ratio with / without, the edges aligned and the flips,
//   and the seconds of every solve stage ("with_stage_NAME_s", "without_stage_NAME_s"; rounding,
//   untangle and feature_release again in every release round, as NAME_2, NAME_3, ...)
//   (generated case: box, the cube of make_cube(), 12 n² faces).
//   --fields: time the frame-field builders instead (curvature, smoothest, smoothest aligned
//   with weight 100, geodesic polar field from the first vertex), each with its singularity
//   count and the seconds of its stages (Frame_field_report::timings).
//   --pipeline FIELD: run the quad_cover tool (beside this program) on an icosphere file with
//   --field FIELD, --out and --report, and print its wall seconds, peak memory and the stage
//   times of its report (timings, field_timings, parameterization_timings).
//   --stiffening R: also solve with up to R stiffening rounds and report the flipped faces with
//   and without (default 3; 0 skips it); --subdivide K: Loop-subdivide each mesh file K times.
//   generated cases: torus (around:z, N = 1, no singularity), sphere (height:z, N = 1, two +1
//   poles), cube (icosphere with the cube-projection cross field, N = 4, eight cones),
//   cubesphere (a cube grid projected to the sphere, 12 n² faces, with the same cross field);
//   mesh files take the height field, or with --case cube or --case smooth that cross field;
//   face counts are approximate (a grid, or the icosphere level nearest in log scale).
#include <CGAL/Quad_cover.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/subdivision_method_3.h>

#include <Eigen/SparseCholesky>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <algorithm>
#include <map>
#include <array>
#include <iostream>
#include <sstream>
#include <string>

namespace QC = CGAL::Quad_cover;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

namespace {

double peak_rss_mib()
{
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

// The allocator settings the in-process runs have (GLIBC_TUNABLES, empty if unset).
std::string tunables()
{
  const char* t = std::getenv("GLIBC_TUNABLES");
  return t ? t : "";
}

double seconds_since(std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// One Cholesky factorization + solve of the cotangent Laplacian (plus a tiny mass term so that
// it is definite) with the same sparse solver as the QuadCover solve: the reference cost of "a
// sparse factorization of the mesh's size".
double laplacian_seconds(const Mesh& m)
{
  const auto t = std::chrono::steady_clock::now();
  std::vector<Eigen::Triplet<double>> T;
  T.reserve(num_faces(m) * 12);
  for(auto f : faces(m))
  {
    auto h = halfedge(f, m);
    for(int k = 0; k < 3; ++k, h = next(h, m))
    {
      const auto a = source(h, m), b = target(h, m), c = target(next(h, m), m);
      const K::Vector_3 u = m.point(a) - m.point(c), v = m.point(b) - m.point(c);
      const double cot = (u * v) / std::sqrt(CGAL::cross_product(u, v).squared_length());
      T.emplace_back(a, b, -0.5 * cot);
      T.emplace_back(b, a, -0.5 * cot);
      T.emplace_back(a, a, 0.5 * cot + 1e-8);
      T.emplace_back(b, b, 0.5 * cot + 1e-8);
    }
  }
  Eigen::SparseMatrix<double> L(num_vertices(m), num_vertices(m));
  L.setFromTriplets(T.begin(), T.end());
  QC::internal::Spd_solver solver(QC::internal::Spd_solver::cholmod_available()); // the solve's own solver
  solver.factorize(L, 0, false, {});
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(num_vertices(m));
  const Eigen::VectorXd x = solver.solve(ones);
  if(!x.allFinite()) std::cerr << "benchmark: Laplacian solve failed\n";
  return seconds_since(t);
}

// The command line: what to run, on which meshes.
struct Settings
{
  bool fields = false, quad_stars = false, extract = false, features = false;
  double density = 0; // of --extract's solve; 0: the default
  std::string pipeline; // the field of --pipeline
  std::vector<double> sizes = {1e4, 1e5, 1e6};
  std::string kind = "torus";
  int stiffening = 3, subdivisions = 0;
  std::vector<std::string> files;
};

// The cube [0, n]³'s surface grid, two triangles per unit square, projected to the unit sphere.
void make_cube_sphere(Mesh& m, int n)
{
  std::map<std::array<int, 3>, Mesh::Vertex_index> id;
  auto vertex = [&](std::array<int, 3> g) {
    auto it = id.find(g);
    if(it != id.end()) return it->second;
    K::Vector_3 p(2.0 * g[0] / n - 1, 2.0 * g[1] / n - 1, 2.0 * g[2] / n - 1);
    p = p / std::sqrt(p.squared_length());
    return id[g] = m.add_vertex(K::Point_3(p.x(), p.y(), p.z()));
  };
  for(int a = 0; a < 3; ++a)
    for(int side : {0, n})
    {
      // (b, c) with e_b × e_c pointing outward
      int b = (a + 1) % 3, c = (a + 2) % 3;
      if(side == 0) std::swap(b, c);
      for(int u = 0; u < n; ++u)
        for(int v = 0; v < n; ++v)
        {
          auto g = [&](int du, int dv) {
            std::array<int, 3> x;
            x[a] = side;
            x[b] = u + du;
            x[c] = v + dv;
            return vertex(x);
          };
          m.add_face(g(0, 0), g(1, 0), g(1, 1));
          m.add_face(g(0, 0), g(1, 1), g(0, 1));
        }
    }
}

// The field of a run: "around" (about z), "height" (z), "smooth" (the smoothest cross field) or
// the cube-projection cross field.
template <class FrameMap>
QC::Frame_field_report make_field(const std::string& kind, const Mesh& mesh, FrameMap frames)
{
  if(kind == "around") return QC::rotation_frame_field(mesh, QC::Axis::z, frames);
  if(kind == "height") return QC::height_frame_field(mesh, QC::Axis::z, frames);
  if(kind == "smooth") return QC::smoothest_frame_field(mesh, frames);
  return QC::cube_projection_frame_field(mesh, frames);
}

// The extension: parameterize_with_quad_stars() in place (the Laplacian is timed first, on the
// input triangles).
void run_quad_stars(const std::string& name, const std::string& field_kind, Mesh& mesh, bool extract, double density)
{
  auto frames = mesh.add_property_map<Mesh::Face_index, QC::Frame<K::Vector_3>>("f:frame").first;
  auto uv = mesh.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv").first;
  const double lap = laplacian_seconds(mesh);
  const std::size_t faces = num_faces(mesh);
  auto t = std::chrono::steady_clock::now();
  const QC::Frame_field_report field = make_field(field_kind, mesh, frames);
  const double t_field = seconds_since(t);
  t = std::chrono::steady_clock::now();
  const auto options = QC::parameters::combine(QC::parameters::symmetry_order(field.symmetry_order),
                                               QC::parameters::integer_singularities(extract));
  const auto r = density > 0 ? QC::parameterize_with_quad_stars(mesh, frames, uv, QC::parameters::combine(options, QC::parameters::density(density)))
                             : QC::parameterize_with_quad_stars(mesh, frames, uv, options);
  const double t_solve = seconds_since(t), total = t_field + t_solve;
  const double rss_solve = peak_rss_mib();
  std::ostringstream line;
  line << "{\"benchmark\": \"quad_stars\", \"mesh\": \"" << name << "\", \"field\": \"" << field_kind
       << "\", \"faces\": " << faces << ", \"quad_stars\": " << r.stars.size() << ", \"quads\": " << r.check.quads
       << ", \"checks_passed\": " << (r.check.ok() ? "true" : "false")
       << ", \"singularities_left\": " << r.parameterization.singularities.size()
       << ", \"flipped_faces\": " << r.parameterization.flipped_faces << ", \"seam_max_error\": " << r.parameterization.seam_max_error
       << ", \"field_s\": " << t_field;
  for(const auto& st : r.parameterization.timings) line << ", \"" << st.first << "_s\": " << st.second;
  line << ", \"total_s\": " << total << ", \"laplacian_s\": " << lap << ", \"ratio_to_laplacian\": " << total / lap
       << ", \"peak_rss_mib\": " << rss_solve;
  if(extract)
  {
    Mesh q;
    t = std::chrono::steady_clock::now();
    const QC::Quad_mesh_extraction_report e = QC::extract_quad_mesh(mesh, uv, q);
    const double t_extract = seconds_since(t);
    line << ", \"extract_s\": " << t_extract << ", \"extract_to_solve\": " << t_extract / t_solve << ", \"quad_mesh_faces\": " << e.faces
         << ", \"quad_mesh_quads\": " << e.quads << ", \"quad_mesh_irregular_vertices\": " << e.irregular_vertices
         << ", \"quad_mesh_complete\": " << (e.complete() ? "true" : "false") << ", \"peak_rss_after_extract_mib\": " << peak_rss_mib();
  }
  line << ", \"glibc_tunables\": \"" << tunables() << "\"}";
  std::cout << line.str() << std::endl;
}

// Features: the field and the solve with the sharp features of the mesh, and without. Both
// run once untimed first: in one process a solve reuses the memory the one before it freed, with
// fewer page faults, which made whichever of the two ran second up to 30 % faster.
void run_features(const std::string& name, Mesh& mesh)
{
  auto fe = mesh.add_property_map<Mesh::Edge_index, bool>("e:feature", false).first;
  auto none = mesh.add_property_map<Mesh::Edge_index, bool>("e:none", false).first;
  auto frames = mesh.add_property_map<Mesh::Face_index, QC::Frame<K::Vector_3>>("f:frame").first;
  auto uv = mesh.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv").first;
  auto t = std::chrono::steady_clock::now();
  const QC::Feature_report F = QC::detect_feature_edges(mesh, fe);
  const double t_detect = seconds_since(t);
  std::ostringstream line;
  line << "{\"benchmark\": \"features\", \"mesh\": \"" << name << "\", \"faces\": " << num_faces(mesh)
       << ", \"feature_edges\": " << F.feature_edges << ", \"curves\": " << F.curves << ", \"corners\": " << F.corners
       << ", \"detect_s\": " << t_detect;
  double field_s[2], solve_s[2];
  for(int pass = 0; pass < 2; ++pass)
    for(int with = 1; with >= 0; --with)
    {
      const auto features = QC::parameters::feature_edge_map(with ? fe : none);
      t = std::chrono::steady_clock::now();
      QC::smoothest_frame_field(mesh, frames, features);
      field_s[with] = seconds_since(t);
      t = std::chrono::steady_clock::now();
      const auto r = QC::parameterize(mesh, frames, uv, features);
      solve_s[with] = seconds_since(t);
      if(pass == 0) continue; // the untimed first pass
      const char* tag = with ? "with" : "without";
      line << ", \"" << tag << "_field_s\": " << field_s[with] << ", \"" << tag << "_solve_s\": " << solve_s[with] << ", \"" << tag
           << "_flipped_faces\": " << r.flipped_faces << ", \"" << tag << "_singularities\": " << r.singularities.size();
      if(with)
        line << ", \"aligned_edges\": " << r.feature_edges << ", \"unaligned_edges\": " << r.unaligned_feature_edges
             << ", \"released_edges\": " << r.released_feature_edges << ", \"release_rounds\": " << r.feature_release_rounds
             << ", \"feature_max_error\": " << r.feature_max_error;
      std::map<std::string, int> seen; // a stage run again (a release round) gets _2, _3, ...
      for(const auto& st : r.timings)
      {
        const int k = ++seen[st.first];
        line << ", \"" << tag << "_stage_" << st.first << (k > 1 ? "_" + std::to_string(k) : std::string()) << "_s\": " << st.second;
      }
    }
  line << ", \"solve_ratio\": " << solve_s[1] / solve_s[0] << ", \"field_ratio\": " << field_s[1] / field_s[0]
       << ", \"peak_rss_mib\": " << peak_rss_mib() << "}";
  std::cout << line.str() << std::endl;
}

void run(const Settings& settings, const std::string& name, const std::string& field_kind, Mesh& mesh)
{
  if(settings.features) return run_features(name, mesh);
  if(settings.quad_stars) return run_quad_stars(name, field_kind, mesh, settings.extract, settings.density);
  std::ostringstream line;
  auto frames = mesh.add_property_map<Mesh::Face_index, QC::Frame<K::Vector_3>>("f:frame").first;
  auto uv = mesh.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv").first;
  auto t = std::chrono::steady_clock::now();
  const QC::Frame_field_report field = make_field(field_kind, mesh, frames);
  const double t_field = seconds_since(t);
  t = std::chrono::steady_clock::now();
  QC::Seamless_parameterizer<Mesh> p(mesh, frames, QC::parameters::symmetry_order(field.symmetry_order));
  const auto r = p.solve(uv);
  const double total = t_field + seconds_since(t);
  const double lap = laplacian_seconds(mesh);
  std::size_t stiffened_flips = r.flipped_faces;
  int rounds = 0;
  double t_stiff = 0;
  if(settings.stiffening > 0 && r.flipped_faces > 0)
  {
    t = std::chrono::steady_clock::now();
    const auto rs = p.solve(uv, QC::parameters::stiffening_rounds(settings.stiffening));
    t_stiff = seconds_since(t);
    stiffened_flips = rs.flipped_faces;
    rounds = rs.stiffening_rounds;
  }
  line << "{\"benchmark\": \"quad_cover\", \"mesh\": \"" << name << "\", \"field\": \"" << field_kind
       << "\", \"faces\": " << num_faces(mesh) << ", \"unknowns\": " << p.number_of_unknowns()
       << ", \"decoupled\": " << (p.decoupled() ? "true" : "false")
       << ", \"solver\": \"" << (QC::internal::Spd_solver::cholmod_available() ? "cholmod" : "eigen_ldlt") << "\""
       << ", \"singularities\": " << r.singularities.size() << ", \"cut_paths\": " << r.cut_paths.size()
       << ", \"flipped_faces\": " << r.flipped_faces << ", \"seam_max_error\": " << r.seam_max_error
       << ", \"field_s\": " << t_field;
  for(const auto& st : r.timings) line << ", \"" << st.first << "_s\": " << st.second;
  line << ", \"flipped_faces_stiffened\": " << stiffened_flips << ", \"stiffening_rounds\": " << rounds
       << ", \"stiffening_s\": " << t_stiff;
  line << ", \"total_s\": " << total << ", \"laplacian_s\": " << lap << ", \"ratio_to_laplacian\": " << total / lap
       << ", \"peak_rss_mib\": " << peak_rss_mib() << ", \"glibc_tunables\": \"" << tunables() << "\"}";
  std::cout << line.str() << std::endl;
}

} // namespace

// The frame-field builders on one mesh: one JSON line with the seconds and cones of each.
void run_fields(const std::string& name, Mesh& mesh)
{
  auto frames = mesh.add_property_map<Mesh::Face_index, QC::Frame<K::Vector_3>>("f:frame").first;
  auto jumps = mesh.add_property_map<Mesh::Halfedge_index, int>("h:period_jump", 0).first;
  std::ostringstream out;
  out << "{\"mesh\": \"" << name << "\", \"faces\": " << num_faces(mesh) << ", \"fields\": {";
  double slowest = 0;
  auto time = [&](const char* field, int N, auto&& build) {
    const auto t = std::chrono::steady_clock::now();
    const QC::Frame_field_report report = build();
    const double s = seconds_since(t);
    slowest = (std::max)(slowest, s);
    QC::compute_period_jumps(mesh, frames, jumps, QC::parameters::symmetry_order(N));
    out << (field[0] == 'c' ? "" : ", ") << "\"" << field << "\": {\"seconds\": " << s
        << ", \"singularities\": " << QC::compute_singularities(mesh, jumps).size() << ", \"stages\": {";
    for(std::size_t k = 0; k < report.timings.size(); ++k)
      out << (k ? ", " : "") << "\"" << report.timings[k].first << "\": " << report.timings[k].second;
    out << "}}";
  };
  time("curvature", 4, [&] { return QC::curvature_frame_field(mesh, frames); });
  time("smooth", 4, [&] { return QC::smoothest_frame_field(mesh, frames); });
  time("smooth_aligned", 4, [&] { return QC::smoothest_frame_field(mesh, frames, QC::parameters::alignment_weight(100.0)); });
  time("geodesic", 1, [&] { return QC::geodesic_polar_frame_field(mesh, *vertices(mesh).begin(), frames); });
  const double lap = laplacian_seconds(mesh);
  out << "}, \"laplacian_seconds\": " << lap << ", \"ratio_slowest\": " << slowest / lap
      << ", \"peak_rss_mib\": " << peak_rss_mib() << ", \"glibc_tunables\": \"" << tunables() << "\"}";
  std::cout << out.str() << std::endl;
}

// The whole command-line pipeline (read, field, solve, stars, checks, OBJ and JSON outputs) on
// an icosphere written to a file: one JSON line with the wall seconds and the tool's peak memory.
void run_pipeline(const std::string& tool, const std::string& field, Mesh& mesh)
{
  char dir[] = "/tmp/quad_cover_pipeline_XXXXXX";
  if(!mkdtemp(dir)) throw std::runtime_error("cannot create a temporary directory");
  const std::string d = dir, input = d + "/mesh.off";
  if(!CGAL::IO::write_OFF(input, mesh, CGAL::parameters::stream_precision(17)))
    throw std::runtime_error("cannot write " + input);
  const std::vector<std::string> args = {tool, input, "--field", field, "--out", d + "/out.obj", "--report", d + "/report.json"};
  const auto t = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if(pid == 0)
  {
    std::vector<char*> argv;
    for(const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, 1);
    execv(tool.c_str(), argv.data());
    _exit(127);
  }
  int status = 0;
  rusage u{};
  if(pid < 0 || wait4(pid, &status, 0, &u) != pid) throw std::runtime_error("cannot run " + tool);
  const double s = seconds_since(t);
  std::cout << "{\"benchmark\": \"pipeline\", \"field\": \"" << field << "\", \"faces\": " << num_faces(mesh)
            << ", \"exit_code\": " << (WIFEXITED(status) ? WEXITSTATUS(status) : -1) << ", \"seconds\": " << s
            << ", \"peak_rss_mib\": " << u.ru_maxrss / 1024.0;
  // the tool's own stage times, copied from its report
  std::ifstream in(d + "/report.json");
  const std::string report((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for(const std::string key : {"\"timings\"", "\"field_timings\"", "\"parameterization_timings\""})
  {
    const std::size_t a = report.find(key + ": {");
    const std::size_t b = a == std::string::npos ? a : report.find('}', a);
    if(b != std::string::npos)
    {
      std::string block = report.substr(a, b + 1 - a);
      block.erase(std::remove(block.begin(), block.end(), '\n'), block.end());
      std::cout << ", " << block;
    }
  }
  std::cout << "}" << std::endl;
  for(const char* f : {"/mesh.off", "/out.obj", "/out.mtl", "/out.png", "/report.json"}) std::remove((d + f).c_str());
  rmdir(dir);
}

Settings parse(int argc, char** argv)
{
  Settings s;
  for(int i = 1; i < argc; ++i)
  {
    if(!std::strcmp(argv[i], "--sizes") && i + 1 < argc)
    {
      s.sizes.clear();
      std::stringstream list(argv[++i]);
      std::string x;
      while(std::getline(list, x, ',')) s.sizes.push_back(std::stod(x));
    }
    else if(!std::strcmp(argv[i], "--case") && i + 1 < argc) s.kind = argv[++i];
    else if(!std::strcmp(argv[i], "--stiffening") && i + 1 < argc) s.stiffening = std::atoi(argv[++i]);
    else if(!std::strcmp(argv[i], "--subdivide") && i + 1 < argc) s.subdivisions = std::atoi(argv[++i]);
    else if(!std::strcmp(argv[i], "--quad-stars")) s.quad_stars = true;
    else if(!std::strcmp(argv[i], "--fields")) s.fields = true;
    else if(!std::strcmp(argv[i], "--features")) s.features = true;
    else if(!std::strcmp(argv[i], "--extract")) s.extract = s.quad_stars = true;
    else if(!std::strcmp(argv[i], "--density") && i + 1 < argc) s.density = std::atof(argv[++i]);
    else if(!std::strcmp(argv[i], "--pipeline") && i + 1 < argc) s.pipeline = argv[++i];
    else s.files.push_back(argv[i]);
  }
  return s;
}

// A run that is not reported: the first factorizations of a process also start the BLAS threads
// and grow the allocator's pools, which the first reported run would otherwise pay for.
void warm_up()
{
  Mesh w;
  QC::make_icosphere(w, 5);
  laplacian_seconds(w);
  auto frames = w.add_property_map<Mesh::Face_index, QC::Frame<K::Vector_3>>("f:frame").first;
  auto uv = w.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv").first;
  QC::cube_projection_frame_field(w, frames);
  QC::parameterize(w, frames, uv);
}

// The icosphere level whose face count 20 * 4^level is nearest to `faces` in log scale.
int icosphere_level(double faces) { return int(std::round(std::log(faces / 20) / std::log(4.0))); }

// One generated mesh of about n faces: an icosphere for --pipeline and --fields, else the
// surface of --case. --pipeline runs the quad_cover program beside `self`, this program.
void run_generated(const Settings& s, double n, const char* self)
{
  Mesh m;
  if(!s.pipeline.empty())
  {
    QC::make_icosphere(m, icosphere_level(n));
    const std::string program = self, bin = program.substr(0, program.find_last_of('/') + 1);
    run_pipeline(bin + "quad_cover", s.pipeline, m);
  }
  else if(s.fields)
  {
    QC::make_icosphere(m, icosphere_level(n));
    run_fields("icosphere", m);
  }
  else if(s.kind == "box" || s.features)
  {
    QC::make_cube(m, std::size_t(std::round(std::sqrt(n / 12))));
    run(s, "box", "smooth", m);
  }
  else if(s.kind == "torus")
  {
    const std::size_t nv = std::size_t(std::round(std::sqrt(n / 4))), nu = 2 * nv; // 2·nu·nv faces
    QC::make_torus(m, 2.0, 0.7, nu, nv);
    run(s, "torus", "around", m);
  }
  else if(s.kind == "cubesphere")
  {
    make_cube_sphere(m, int(std::round(std::sqrt(n / 12))));
    run(s, "cubesphere", "cube", m);
  }
  else
  {
    QC::make_icosphere(m, icosphere_level(n));
    run(s, "icosphere", s.kind == "sphere" ? "height" : "cube", m);
  }
}

// A mesh file, Loop-subdivided with --subdivide: the height field, or with --case cube or
// --case smooth that case's cross field.
void run_file(const Settings& s, const std::string& f)
{
  Mesh m;
  QC::read_triangle_mesh(f, m);
  if(s.subdivisions > 0)
    CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(s.subdivisions));
  const std::string name = f + (s.subdivisions > 0 ? " loop" + std::to_string(s.subdivisions) : std::string());
  if(s.fields) run_fields(name, m);
  else run(s, name, s.kind == "cube" || s.kind == "smooth" ? s.kind : "height", m);
}

int main(int argc, char** argv)
{
  const Settings settings = parse(argc, argv);
  try
  {
    warm_up();
    if(settings.files.empty())
      for(double n : settings.sizes) run_generated(settings, n, argv[0]);
    for(const auto& f : settings.files) run_file(settings, f);
  }
  catch(const std::exception& e)
  {
    std::cerr << "benchmark_quad_cover: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
