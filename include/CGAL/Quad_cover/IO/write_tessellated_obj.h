// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_IO_WRITE_TESSELLATED_OBJ_H
#define CGAL_QUAD_COVER_IO_WRITE_TESSELLATED_OBJ_H

/// \file IO/write_tessellated_obj.h
/// A viewer-ready OBJ: triangles only, every degenerate quad tessellated with the exact bilinear
/// values (paper §5.2, fig. 7), a material file and a grid texture. Needs libpng (link `PNG::PNG`).

#include <CGAL/Quad_cover/errors.h>
#include <CGAL/Quad_cover/evaluate.h>
#include <CGAL/Quad_cover/parameters.h>
#include <CGAL/Quad_cover/internal/output_faces.h>
#include <CGAL/Quad_cover/internal/png_image.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <cstring>
#include <functional>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Quad_cover {

/// \ingroup PkgQuadCoverIO
/// The files written by `write_tessellated_obj()` and their sizes.
struct Tessellated_obj_report
{
  std::string obj;               ///< the path of the OBJ file
  std::string mtl;               ///< the path of the material file
  std::string texture;           ///< the path of the texture image (PNG)
  std::size_t vertices = 0;      ///< `v` lines
  std::size_t texture_coordinates = 0; ///< `vt` lines
  std::size_t triangles = 0;     ///< `f` lines, all triangles
  std::size_t quads = 0;         ///< degenerate quads tessellated
};

namespace internal {

struct Exact_pair_hash
{
  std::size_t operator()(const std::array<double, 2>& p) const
  {
    std::uint64_t a, b;
    std::memcpy(&a, &p[0], 8);
    std::memcpy(&b, &p[1], 8);
    return std::hash<std::uint64_t>()(a * 0x9E3779B97F4A7C15ull ^ b);
  }
};
struct Exact_triple_hash
{
  std::size_t operator()(const std::array<double, 3>& p) const
  {
    std::uint64_t a, b, c;
    std::memcpy(&a, &p[0], 8);
    std::memcpy(&b, &p[1], 8);
    std::memcpy(&c, &p[2], 8);
    return std::hash<std::uint64_t>()((a * 0x9E3779B97F4A7C15ull ^ b) * 0xC2B2AE3D27D4EB4Full ^ c);
  }
};

inline std::string file_name_of(const std::string& path)
{
  const auto slash = path.find_last_of("/\\");
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// The material file and the grid texture written beside a tessellated OBJ: FILE.mtl, FILE_grid.png.
inline std::pair<std::string, std::string> tessellated_companions(const std::string& path)
{
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of("/\\");
  const std::string stem = (dot == std::string::npos || (slash != std::string::npos && dot < slash)) ? path : path.substr(0, dot);
  return {stem + ".mtl", stem + "_grid.png"};
}

// The file's size, estimated before writing (a quad: (k+1)² v and vt lines of about 130 bytes
// together, 2k² faces of about 45): at most 1 GiB.
template <class PolygonMesh>
void check_tessellated_size(const PolygonMesh& pm, int k, const char* who)
{
  double quads = 0;
  for(auto f : faces(pm)) quads += CGAL::halfedges_around_face(halfedge(f, pm), pm).size() == 4;
  const double bytes = 200.0 * double(num_faces(pm)) + quads * (130.0 * (k + 1.0) * (k + 1.0) + 90.0 * k * k);
  if(bytes > 1024.0 * 1024.0 * 1024.0)
    throw Invalid_input(std::string(who) + ": tessellation level " + std::to_string(k) + " would write about " +
                        std::to_string(long(bytes / (1024.0 * 1024.0))) + " MiB for " + std::to_string(long(quads)) +
                        " quads; the limit is 1024 MiB (use a lower level)");
}

// The lines of a tessellated OBJ as they are written: `v` lines (shared where the points
// coincide exactly) and `vt` lines (de-duplicated) at once, the corners of the `f` lines kept
// for the end.
struct Tessellated_obj_lines
{
  std::ostream& out;
  Tessellated_obj_report& report;
  std::unordered_map<Point3d, std::size_t, Exact_triple_hash> vertex_at;
  std::unordered_map<Point2d, std::size_t, Exact_pair_hash> vt_of;
  std::vector<std::size_t> v_list, vt_list; // per written corner

  Tessellated_obj_lines(std::ostream& out, Tessellated_obj_report& report) : out(out), report(report) {}

  // a new `v` line; its 1-based number
  std::size_t new_vertex(const Point3d& p)
  {
    ++report.vertices;
    out << "v " << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
    return report.vertices;
  }
  // the first `v` line at exactly `p`, written if there is none
  std::size_t vertex(const Point3d& p)
  {
    auto it = vertex_at.find(p);
    if(it == vertex_at.end()) it = vertex_at.emplace(p, new_vertex(p)).first;
    return it->second;
  }
  void corner(std::size_t v, const Point2d& t)
  {
    auto it = vt_of.find(t);
    if(it == vt_of.end())
    {
      it = vt_of.emplace(t, vt_of.size() + 1).first;
      out << "vt " << t[0] << ' ' << t[1] << '\n';
    }
    v_list.push_back(v);
    vt_list.push_back(it->second);
  }
  void write_triangles()
  {
    report.texture_coordinates = vt_of.size();
    report.triangles = v_list.size() / 3;
    for(std::size_t i = 0; i < v_list.size(); i += 3)
      out << "f " << v_list[i] << '/' << vt_list[i] << ' ' << v_list[i + 1] << '/' << vt_list[i + 1] << ' ' << v_list[i + 2] << '/'
          << vt_list[i + 2] << '\n';
  }
};

// The mesh's vertices, in the order of the vertex index map; their `v` numbers by vertex index.
template <class PolygonMesh, class VertexPointMap, class VertexIndexMap>
std::vector<std::size_t> write_mesh_vertices(Tessellated_obj_lines& lines, const PolygonMesh& pm, const VertexPointMap& vpm,
                                             const VertexIndexMap& vim)
{
  std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor> order(num_vertices(pm));
  for(auto v : vertices(pm)) order[get(vim, v)] = v;
  std::vector<std::size_t> obj_index(order.size());
  for(std::size_t i = 0; i < order.size(); ++i)
  {
    const Point3d p = point_at(vpm, order[i]);
    obj_index[i] = lines.new_vertex(p);
    lines.vertex_at.emplace(p, obj_index[i]);
  }
  return obj_index;
}

// The k × k cells of the quad `t` of face `f`: its samples (i/k, j/k) at their points on the
// triangle (p, a_k, a_{k+1}) with their exact bilinear values, then two triangles per cell.
template <class PolygonMesh, class UVMap, class VertexPointMap>
void write_quad_cells(Tessellated_obj_lines& lines, const PolygonMesh& pm, const UVMap& uv, const VertexPointMap& vpm,
                      typename boost::graph_traits<PolygonMesh>::face_descriptor f, const Face_triangle<PolygonMesh>& t, int k)
{
  std::vector<std::size_t> grid_v(std::size_t(k + 1) * std::size_t(k + 1));
  std::vector<Point2d> grid_t(grid_v.size());
  Point3d P[3];
  for(int i = 0; i < 3; ++i) P[i] = point_at(vpm, target(t.corner[i], pm));
  for(int i = 0; i <= k; ++i)
    for(int j = 0; j <= k; ++j)
    {
      const double s = double(i) / k, tt = double(j) / k;
      const std::array<double, 3> b{{1 - s, s * (1 - tt), s * tt}};
      const Point3d p{{b[0] * P[0][0] + b[1] * P[1][0] + b[2] * P[2][0], b[0] * P[0][1] + b[1] * P[1][1] + b[2] * P[2][1],
                       b[0] * P[0][2] + b[1] * P[1][2] + b[2] * P[2][2]}};
      const std::size_t g = std::size_t(i) * std::size_t(k + 1) + std::size_t(j);
      grid_v[g] = lines.vertex(p);
      grid_t[g] = evaluate_uv(pm, uv, f, b);
    }
  // cell (i, j): (i, j), (i+1, j), (i+1, j+1) and (i, j), (i+1, j+1), (i, j+1), counter-clockwise
  // like (p, a_k, a_{k+1})
  for(int i = 0; i < k; ++i)
    for(int j = 0; j < k; ++j)
    {
      const std::size_t g00 = std::size_t(i) * std::size_t(k + 1) + std::size_t(j), g10 = g00 + std::size_t(k + 1),
                        g11 = g10 + 1, g01 = g00 + 1;
      for(std::size_t g : {g00, g10, g11}) lines.corner(grid_v[g], grid_t[g]);
      for(std::size_t g : {g00, g11, g01}) lines.corner(grid_v[g], grid_t[g]);
    }
}

// The material file and its grid texture, committed before the OBJ that names them.
inline void write_grid_material(const Tessellated_obj_report& report, const char* who)
{
  Output_file mtl(report.mtl, who);
  mtl.stream() << "# QuadCover parameterization: the unit grid as a repeated texture\nnewmtl quad_cover_grid\n"
               << "Ka 1 1 1\nKd 1 1 1\nKs 0 0 0\nd 1\nillum 1\nmap_Kd " << file_name_of(report.texture) << '\n';
  write_grid_texture(report.texture, 256, who);
  mtl.commit();
}

} // namespace internal

/// \ingroup PkgQuadCoverIO
/// Writes the mesh with its texture as triangles only, so that any triangle renderer (MeshLab,
/// Blender, a web viewer) shows the true map: every triangle as it is, and every degenerate quad
/// `Q_k = (q_k, a_k, a_{k+1}, q_{k+1})` of a star divided into `k × k` cells of its bilinear
/// parameters `(s, t)` (see `evaluate_uv()`), each cell two triangles. The sample `(s_i, t_j) =
/// (i/k, j/k)` lies at `(1 − s) p + s (1 − t) a_k + s t a_{k+1}` on the triangle `(p, a_k, a_{k+1})`
/// that the quad covers, and its `vt` is `evaluate_uv()` at the barycentric coordinates
/// `(1 − s, s (1 − t), s t)`: the exact bilinear value. The cells next to `p` have two corners at
/// `p` (zero area on the surface, not in the texture), as the parameter lines all run into the
/// singularity. A plain viewer given the mixed OBJ of `write_obj()` splits each quad into two
/// triangles and loses the vortex of index +1; this file keeps it, up to the resolution `k`.
///
/// Three files are written: `path` (the OBJ: `mtllib`, `usemtl`, `v`, `vt`, `f v/vt`; the mesh's
/// vertices first in the order of the vertex index map, then the new samples; `vt` values
/// de-duplicated), the material file (`path` with `.mtl` in place of its extension, `map_Kd` the
/// texture), and the texture (`path` with `_grid.png` in place of its extension): one cell of
/// the unit grid, 256 × 256 pixels, which the viewer repeats (`(u, v)` are written unscaled).
/// The triangles along the outer edge `(a_k, a_{k+1})` of a quad meet its neighbouring triangle
/// in a T-junction (the edge is straight, and the map is linear along it).
///
/// \tparam PolygonMesh a model of `FaceListGraph` and `HalfedgeListGraph`
/// \tparam UVMap a `ReadablePropertyMap` from halfedges to a 2D point, as for `evaluate_uv()`
/// \param path the OBJ file; the three files are written completely or not at all
/// \param pm the mesh: triangles and the degenerate quads of `parameterize_with_quad_stars()`
/// \param uv the corner texture coordinates of every face
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `pm`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `vertex_descriptor` as key and
///                    `Kernel::Point_3` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, pm)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{a property map associating to each vertex of `pm` a unique index
///                           between `0` and `num_vertices(pm) - 1`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `vertex_descriptor` as key and
///                    `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map}
///     \cgalParamExtra{the mesh's `v` lines are written in the order of this index}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::tessellation_level}
///     \cgalParamDescription{the number `k` of rows and columns of cells into which each degenerate
///                           quad is divided: `2k²` triangles per quad}
///     \cgalParamType{`int`, 1 to 1024}
///     \cgalParamDefault{8}
///     \cgalParamExtra{a level out of 1..1024, or one that would write more than 1 GiB (estimated
///                     before writing), is refused (`Invalid_input`)}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the paths and sizes written
/// \throws Invalid_input for a tessellation level outside 1..1024 or one that would write more
///         than 1 GiB (estimated before writing), a face that is neither a
///         triangle nor a degenerate quad, a texture coordinate that is not finite, or a file
///         that cannot be written
template <class PolygonMesh, class UVMap, class NamedParameters = CGAL::parameters::Default_named_parameters>
Tessellated_obj_report write_tessellated_obj(const std::string& path, const PolygonMesh& pm, const UVMap& uv,
                                             const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const char* who = "write_tessellated_obj()";
  const int k = choose_parameter(get_parameter(np, internal_np::tessellation_level), 8);
  if(k < 1 || k > 1024) throw Invalid_input(std::string(who) + ": the tessellation level must be 1 to 1024, not " + std::to_string(k));
  internal::check_faces_and_uv(pm, uv, who);
  internal::check_tessellated_size(pm, k, who);
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point), get_const_property_map(CGAL::vertex_point, pm));
  const auto vim = CGAL::get_initialized_vertex_index_map(pm, np);

  Tessellated_obj_report report;
  report.obj = path;
  std::tie(report.mtl, report.texture) = internal::tessellated_companions(path);

  internal::Output_file obj(path, who);
  std::ostream& out = obj.stream();
  out.precision(17);
  out << "# QuadCover parameterization: triangles, and each degenerate quad as " << k << " x " << k
      << " bilinear cells\nmtllib " << internal::file_name_of(report.mtl) << "\nusemtl quad_cover_grid\n";

  // Vertices: the mesh's, then the samples of the quads (shared where they coincide exactly).
  internal::Tessellated_obj_lines lines(out, report);
  const std::vector<std::size_t> obj_index = internal::write_mesh_vertices(lines, pm, vpm, vim);
  std::size_t number = 0;
  for(auto f : faces(pm))
  {
    const auto t = internal::face_triangle(pm, f, number++, who);
    if(t.is_quad())
    {
      ++report.quads;
      internal::write_quad_cells(lines, pm, uv, vpm, f, t, k);
    }
    else
      for(auto h : t.corner) lines.corner(obj_index[get(vim, target(h, pm))], internal::uv_at(uv, h));
  }
  lines.write_triangles();

  internal::write_grid_material(report, who);
  obj.commit();
  return report;
}

} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_IO_WRITE_TESSELLATED_OBJ_H
