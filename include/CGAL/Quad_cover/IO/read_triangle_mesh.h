// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_IO_READ_TRIANGLE_MESH_H
#define CGAL_QUAD_COVER_IO_READ_TRIANGLE_MESH_H

/// \file IO/read_triangle_mesh.h
/// Reading a triangle mesh file (OFF, OBJ, PLY, STL, ... by extension) with errors that name
/// the line or the element; vertex and face order are those of the file. Reading with repair.

#include <CGAL/Quad_cover/errors.h>
#include <CGAL/Quad_cover/internal/mesh_file_front_end.h>
#include <CGAL/Quad_cover/internal/soup_faults.h>
#include <CGAL/Quad_cover/mesh_repair.h>

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/number_utils.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <array>
#include <cmath>
#include <fstream>
#include <ios>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Quad_cover {
namespace internal {

// Refuses an isolated point (in no polygon) with a non-finite coordinate: the algorithms check
// the points of faces only, and it would pass into the outputs as it is.
template <class Point>
void check_isolated_points_finite(const std::string& path, const std::vector<Point>& points,
                                  const std::vector<std::vector<std::size_t>>& polygons)
{
  std::vector<std::size_t> bad;
  for(std::size_t i = 0; i < points.size(); ++i)
    if(!std::isfinite(CGAL::to_double(points[i].x())) || !std::isfinite(CGAL::to_double(points[i].y())) ||
       !std::isfinite(CGAL::to_double(points[i].z())))
      bad.push_back(i);
  if(bad.empty()) return;
  std::vector<bool> used(points.size(), false);
  for(const std::vector<std::size_t>& p : polygons)
    for(std::size_t v : p) used[v] = true;
  std::size_t count = 0, first = 0;
  for(std::size_t i = bad.size(); i-- > 0;)
    if(!used[bad[i]]) { ++count; first = bad[i]; }
  if(count != 0)
    throw Invalid_input("vertex " + std::to_string(first) + " of '" + path + "' (in no face) has a non-finite coordinate" +
                        and_more(count - 1, "isolated vertices have non-finite coordinates"), true);
}

} // namespace internal

/// \ingroup PkgQuadCoverIO
/// Reads the polygon soup in `path`: its points and its polygons (indices into `points`), in
/// the file's order, with the checks of `read_triangle_mesh()` on the file's syntax.
///
/// OFF (`OFF`, `COFF`, `NOFF`, `STOFF`, ..., ASCII or `BINARY`), OBJ, PLY (ASCII and binary)
/// and STL (ASCII and binary) files are read by the package's own strict readers: every number
/// must parse whole, indices must be integers naming an existing vertex, and the counts of an
/// OFF or PLY header (of a binary STL file) must match the records, none missing and none more
/// (a vertex or face line of an OFF file may end with at most 4 more numbers, a color). PLY
/// vertex indices may be of any integer type; other PLY elements and properties are ignored.
/// STL points are merged when their coordinates are equal, and a non-finite STL coordinate is
/// refused. Counts declared in a header are checked against the file size before anything is
/// allocated. Other formats go to CGAL's readers. Homogeneous and n-dimensional OFF (`4OFF`,
/// `nOFF`) and `SKEL` files are refused.
///
/// \tparam Point a 3D point type constructible from three coordinates (`Kernel::Point_3`)
/// \param path the file; its extension (in any case) decides the format
/// \param points receives the points, in the file's order
/// \param polygons receives the polygons, each as indices into `points`, in the file's order
/// \throws Invalid_input "PATH, line N: what is wrong" (a byte for binary files) for a malformed
///         file; otherwise if the file cannot be opened, is a directory, cannot be read or
///         parsed, or has no face
template <class Point>
void read_polygon_soup(const std::string& path, std::vector<Point>& points, std::vector<std::vector<std::size_t>>& polygons)
{
  internal::check_input_file(path, "mesh");
  points.clear();
  polygons.clear();
  const std::string ext = internal::lower_case_extension(path);
  try
  {
    if(ext == "off") internal::read_OFF_soup(path, points, polygons);
    else if(ext == "obj") internal::read_OBJ_soup(path, points, polygons);
    else if(ext == "ply") internal::read_PLY_soup(path, points, polygons);
    else if(ext == "stl") internal::read_STL_soup(path, points, polygons);
    else if(!CGAL::IO::read_polygon_soup(path, points, polygons))
      throw Invalid_input("cannot read '" + path + "' as a mesh (unknown extension or malformed file)");
  }
  catch(const std::ios_base::failure& e) // a read that fails (EIO, a file that cannot be read)
  {
    throw Invalid_input(internal::read_failure(path, "mesh", e));
  }
  if(polygons.empty())
    throw Invalid_input("the mesh '" + path + "' is empty (it has no face)");
  for(std::size_t i = 0; i < polygons.size(); ++i)
    for(std::size_t v : polygons[i])
      if(v >= points.size())
        throw Invalid_input("face " + std::to_string(i) + " of '" + path + "' refers to a missing vertex");
}

/// \ingroup PkgQuadCoverIO
/// Reads the triangle mesh in `path` into `pm`, keeping the file's vertex and face order (so
/// that face `i` of a field file is face `i` of the mesh), with the file checks of
/// `read_polygon_soup()`. Nothing is repaired: see `read_and_repair_triangle_mesh()`.
///
/// \tparam PolygonMesh a model of `MutableFaceGraph`, default constructible and move assignable
/// \param path the file, in a format that `read_polygon_soup()` reads
/// \param pm receives the mesh; its previous content is replaced
/// \throws Invalid_input as `read_polygon_soup()`, or if a face is not a triangle, or the faces
///         are not a 2-manifold oriented surface; the message names the first offending face,
///         edge or vertex by its index in the file and counts the others ("vertex 17 is
///         non-manifold (its faces form 2 fans); 421 more non-manifold vertices"), and
///         `Invalid_input::repairable()` says whether the repair removes the fault. `pm` is
///         then unchanged. An isolated vertex (in no face) with a non-finite coordinate is
///         refused, naming it (it would pass into the outputs otherwise). Degenerate faces, other
///         isolated vertices and the non-finite points of faces are left to the checks of the
///         algorithms, which name them with the same indices.
template <class PolygonMesh>
void read_triangle_mesh(const std::string& path, PolygonMesh& pm)
{
  using Point = typename boost::property_traits<
    typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::type>::value_type;
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  read_polygon_soup(path, points, polygons);
  std::size_t not_triangle = 0, first = 0;
  for(std::size_t i = polygons.size(); i-- > 0;)
    if(polygons[i].size() != 3) { ++not_triangle; first = i; }
  if(not_triangle != 0)
    throw Invalid_input("face " + std::to_string(first) + " of '" + path + "' is not a triangle (" +
                        std::to_string(polygons[first].size()) + " corners)" +
                        internal::and_more(not_triangle - 1, "faces are not triangles"), true);
  // the checks of CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh() for a
  // triangle soup (repeated corners, edges in more than two faces or twice in one direction,
  // vertices with several fans), with the first fault named; on sorted edges rather than a
  // std::set of them, for large soups
  const std::string fault = internal::soup_fault(points.size(), polygons);
  if(!fault.empty())
    throw Invalid_input("'" + path + "' is not a 2-manifold oriented surface: " + fault, true);
  internal::check_isolated_points_finite(path, points, polygons);
  PolygonMesh tmp;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, tmp);
  pm = std::move(tmp);
}

/// \ingroup PkgQuadCoverIO
/// Reads the polygon soup in `path` (as `read_polygon_soup()`) and repairs it into the
/// triangle mesh `pm` with `repair_polygon_soup_into_triangle_mesh()`: duplicate points
/// merged, degenerate, duplicate and non-triangle faces removed or divided, orientation made
/// consistent, non-manifold elements cut apart, isolated vertices removed. The report says
/// what was changed and, per vertex of `pm`, the index of the file's vertex it comes from.
///
/// \tparam PolygonMesh a model of `MutableFaceGraph`, default constructible and move assignable
/// \param path the file, in a format that `read_polygon_soup()` reads
/// \param pm receives the repaired mesh; its previous content is replaced
/// \returns what the repair changed
/// \throws Invalid_input as `read_polygon_soup()` or `repair_polygon_soup_into_triangle_mesh()`;
///         `pm` is then unchanged
template <class PolygonMesh>
Mesh_repair_report read_and_repair_triangle_mesh(const std::string& path, PolygonMesh& pm)
{
  using Point = typename boost::property_traits<
    typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::type>::value_type;
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  read_polygon_soup(path, points, polygons);
  try
  {
    return repair_polygon_soup_into_triangle_mesh(std::move(points), std::move(polygons), pm);
  }
  catch(const Invalid_input& e)
  {
    throw Invalid_input("'" + path + "': " + e.what());
  }
}

} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_IO_READ_TRIANGLE_MESH_H
