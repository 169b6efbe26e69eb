// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_QUAD_COVER_IO_READ_TRIANGLE_MESH_H
#define CGAL_QUAD_COVER_IO_READ_TRIANGLE_MESH_H

/// \file IO/read_triangle_mesh.h
/// Reading a triangle mesh file (OFF, OBJ, PLY, STL, ... by extension) with errors that name
/// the line or the element; vertex and face order are those of the file.

#include <CGAL/Quad_cover/errors.h>
#include <CGAL/Quad_cover/internal/mesh_file_front_end.h>

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <array>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Quad_cover {

/// \ingroup PkgQuadCoverRef
/// Reads the polygon mesh in `path` into `pm`, keeping the file's vertex and face order (so
/// that face `i` of a field file is face `i` of the mesh).
///
/// ASCII OFF (`OFF`, `COFF`, `NOFF`, `STOFF`, ...) and OBJ files are read by the package's own
/// strict readers: every number must parse whole, indices must be integers naming an existing
/// vertex, and the OFF counts must match the records (a vertex or face line may end with at
/// most 4 more numbers, a color). PLY headers are checked line by line before CGAL's reader
/// reads the file. Counts declared in an OFF or PLY header are checked against the file size
/// before anything is allocated. Other formats (STL, OFF BINARY, ...) go to CGAL's readers.
/// \tparam PolygonMesh a model of `MutableFaceGraph`, default constructible and move assignable
/// \throws Invalid_input "PATH, line N: what is wrong" for a malformed OFF, OBJ or PLY file;
///         otherwise if the file cannot be opened or parsed, is empty, has a face that is not
///         a triangle (named by its index in the file), or is not a 2-manifold oriented surface
///         (non-manifold edge or vertex, inconsistent orientation); `pm` is then unchanged.
///         Degenerate faces, isolated vertices and non-finite points are left to the checks of
///         the algorithms, which name them with the same indices.
template <class PolygonMesh>
void read_triangle_mesh(const std::string& path, PolygonMesh& pm)
{
  using Point = typename boost::property_traits<
    typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::type>::value_type;
  if(!std::ifstream(path))
    throw Invalid_input("cannot open the mesh file '" + path + "'");
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  const std::string ext = internal::lower_case_extension(path);
  bool read = false;
  if(ext == "off")
    read = internal::read_OFF_soup(path, points, polygons); // false for the variants CGAL reads
  else if(ext == "obj")
  {
    internal::read_OBJ_soup(path, points, polygons);
    read = true;
  }
  else if(ext == "ply")
    internal::check_PLY_header(path);
  if(!read && !CGAL::IO::read_polygon_soup(path, points, polygons))
    throw Invalid_input("cannot read '" + path + "' as a mesh (unknown extension or malformed file)");
  if(polygons.empty())
    throw Invalid_input("the mesh '" + path + "' is empty (it has no face)");
  for(std::size_t i = 0; i < polygons.size(); ++i)
  {
    if(polygons[i].size() != 3)
      throw Invalid_input("face " + std::to_string(i) + " of '" + path + "' is not a triangle (" +
                          std::to_string(polygons[i].size()) + " corners)");
    for(std::size_t v : polygons[i])
      if(v >= points.size())
        throw Invalid_input("face " + std::to_string(i) + " of '" + path + "' refers to a missing vertex");
  }
  if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polygons))
    throw Invalid_input("'" + path + "' is not a 2-manifold oriented surface (non-manifold edge or vertex, "
                        "inconsistent orientation, or a face that repeats a vertex)");
  PolygonMesh tmp;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, tmp);
  pm = std::move(tmp);
}

} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_IO_READ_TRIANGLE_MESH_H
