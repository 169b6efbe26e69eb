// SPDX-License-Identifier: GPL-3.0-or-later
// Times each stage of the frame-field analysis (field, period jumps, singularities, cut graph)
// on icospheres of about 20k, 80k, 330k and 1.3M faces, or on the meshes given as arguments,
// and prints one JSON line per run with the peak resident memory.
// Usage: benchmark_analysis [--max-level L] [mesh ...]
#include <CGAL/Quad_cover.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <sys/resource.h>

#include <chrono>
#include <cstring>
#include <iostream>
#include <string>

namespace QC = CGAL::Quad_cover;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

namespace {

double peak_rss_mib()
{
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0; // kilobytes on Linux
}

void run(const std::string& name, Mesh& mesh)
{
  using clock = std::chrono::steady_clock;
  auto t = clock::now();
  auto lap = [&t]() {
    const auto now = clock::now();
    const double s = std::chrono::duration<double>(now - t).count();
    t = now;
    return s;
  };
  auto frames = mesh.add_property_map<Mesh::Face_index, QC::Frame<K::Vector_3>>("f:frame").first;
  auto jumps = mesh.add_property_map<Mesh::Halfedge_index, int>("h:jump", 0).first;
  auto seams = mesh.add_property_map<Mesh::Edge_index, bool>("e:seam", false).first;
  lap();
  const auto field = QC::height_frame_field(mesh, QC::Axis::z, frames);
  const double t_field = lap();
  QC::compute_period_jumps(mesh, frames, jumps, QC::parameters::symmetry_order(field.symmetry_order));
  const double t_jumps = lap();
  const auto sing = QC::compute_singularities(mesh, jumps);
  const double t_sing = lap();
  const auto cut = QC::compute_cut_graph(mesh, jumps, sing, seams);
  const double t_cut = lap();
  std::cout << "{\"benchmark\": \"analysis\", \"mesh\": \"" << name << "\", \"faces\": " << num_faces(mesh)
            << ", \"singularities\": " << sing.size() << ", \"cut_edges\": " << cut.cut_edges
            << ", \"field_s\": " << t_field << ", \"period_jumps_s\": " << t_jumps
            << ", \"singularities_s\": " << t_sing << ", \"cut_graph_s\": " << t_cut
            << ", \"total_s\": " << t_field + t_jumps + t_sing + t_cut << ", \"peak_rss_mib\": " << peak_rss_mib()
            << "}" << std::endl;
}

} // namespace

int main(int argc, char** argv)
{
  int max_level = 8;
  std::vector<std::string> files;
  for(int i = 1; i < argc; ++i)
  {
    if(!std::strcmp(argv[i], "--max-level") && i + 1 < argc) max_level = std::atoi(argv[++i]);
    else files.push_back(argv[i]);
  }
  try
  {
    if(files.empty())
      for(int level = 5; level <= max_level; ++level)
      {
        Mesh m;
        QC::make_icosphere(m, level);
        run("icosphere_" + std::to_string(level), m);
      }
    for(const auto& f : files)
    {
      Mesh m;
      QC::read_triangle_mesh(f, m);
      run(f, m);
    }
  }
  catch(const std::exception& e)
  {
    std::cerr << "benchmark_analysis: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
