// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_MESH_REPAIR_H
#define CGAL_QUAD_COVER_MESH_REPAIR_H

/// \file mesh_repair.h
/// From a polygon soup as meshes come in the wild (scans, STL soups, polygon meshes, several
/// components) to a triangle mesh the package accepts, with CGAL's repair functions, and a
/// report of what was repaired.

#include <CGAL/Quad_cover/errors.h>

#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/stitch_borders.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Quad_cover {

/// \ingroup PkgQuadCoverIO
/// What `repair_polygon_soup_into_triangle_mesh()` changed, by kind, and where each vertex of
/// the repaired mesh comes from.
struct Mesh_repair_report
{
  std::size_t input_points = 0;               ///< points of the soup as given
  std::size_t input_polygons = 0;             ///< polygons of the soup as given
  std::size_t duplicate_points_merged = 0;    ///< points equal to an earlier point, merged with it (used or not)
  std::size_t repeated_corners_removed = 0;   ///< polygons that repeated a corner, simplified
  std::size_t degenerate_polygons_removed = 0;///< polygons with fewer than 3 distinct corners (after merging)
  std::size_t pinched_polygons_split = 0;     ///< polygons through a corner twice (not in a row), split there into loops
  std::size_t duplicate_polygons_removed = 0; ///< polygons on the same corners as another one
  std::size_t isolated_points_removed = 0;    ///< points that no polygon uses
  std::size_t non_manifold_edges = 0;         ///< edges in more than two polygons, cut apart by orienting
  std::size_t polygons_reoriented = 0;        ///< polygons reversed to orient their component
  std::size_t vertices_duplicated = 0;        ///< points added to separate non-manifold vertices
  std::size_t polygons_triangulated = 0;      ///< non-triangle faces divided into triangles
  std::size_t borders_stitched = 0;           ///< pairs of border edges with equal points, stitched
  std::size_t degenerate_faces_removed = 0;   ///< faces with collinear corners removed (by collapses and flips)
  std::size_t output_vertices = 0;            ///< vertices of the repaired mesh
  std::size_t output_faces = 0;               ///< faces of the repaired mesh
  /// per vertex of the repaired mesh (in its index order): the index of the input point with
  /// the same coordinates (the first one if several), or `none` for a new point
  std::vector<std::size_t> input_point;
  /// the value of `input_point` for a vertex that is not at an input point
  static constexpr std::size_t none = std::numeric_limits<std::size_t>::max();

  /// whether anything was changed (isolated points and duplicates included)
  bool changed() const
  {
    return duplicate_points_merged + repeated_corners_removed + degenerate_polygons_removed + pinched_polygons_split +
           duplicate_polygons_removed +
           isolated_points_removed + non_manifold_edges + polygons_reoriented + vertices_duplicated +
           polygons_triangulated + borders_stitched + degenerate_faces_removed != 0;
  }
};

namespace internal {

/// Throws `Invalid_input` for the first corner of `polygons` (in order) that names a point that
/// does not exist or a point with a non-finite coordinate.
template <class Point>
void check_polygon_soup(const std::vector<Point>& points, const std::vector<std::vector<std::size_t>>& polygons)
{
  for(std::size_t f = 0; f < polygons.size(); ++f)
    for(std::size_t v : polygons[f])
    {
      if(v >= points.size())
        throw Invalid_input("face " + std::to_string(f) + " refers to point " + std::to_string(v) + ", which does not exist");
      const Point& p = points[v];
      if(!(std::isfinite(CGAL::to_double(p.x())) && std::isfinite(CGAL::to_double(p.y())) && std::isfinite(CGAL::to_double(p.z()))))
        throw Invalid_input("point " + std::to_string(v) + " (used by face " + std::to_string(f) + ") has a non-finite coordinate");
    }
}

/// The input points by their coordinates, to tell where each vertex of the repaired mesh comes
/// from (`Mesh_repair_report::input_point`).
template <class Point>
class Input_points
{
public:
  explicit Input_points(const std::vector<Point>& points)
  {
    for(std::size_t i = 0; i < points.size(); ++i) first_at_.emplace(key(points[i]), i);
  }

  /// the index of the first input point at `p`, or `Mesh_repair_report::none`
  std::size_t index_of(const Point& p) const
  {
    const auto it = first_at_.find(key(p));
    return it == first_at_.end() ? Mesh_repair_report::none : it->second;
  }

private:
  using Key = std::array<double, 3>;
  static Key key(const Point& p) { return Key{{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}}; }
  std::map<Key, std::size_t> first_at_; // input point index by coordinates (its first occurrence)
};

/// Appends the loops of the polygon `Q` (without repeated consecutive corners) to `kept`. A
/// polygon through a corner twice is pinched there: split it into its loops (each without
/// repeated corners; loops of fewer than 3 corners are dropped). The later PMP functions require
/// polygons with distinct corners. Returns whether `Q` was pinched.
inline bool split_pinched_polygon(std::vector<std::size_t> Q, std::vector<std::vector<std::size_t>>& kept)
{
  std::vector<std::vector<std::size_t>> todo(1, std::move(Q));
  bool pinched = false;
  while(!todo.empty())
  {
    std::vector<std::size_t> L = std::move(todo.back());
    todo.pop_back();
    std::map<std::size_t, std::size_t> at;
    std::size_t i = 0, j = 0;
    for(std::size_t k = 0; k < L.size() && j == 0; ++k)
    {
      const auto it = at.emplace(L[k], k);
      if(!it.second) { i = it.first->second; j = k; }
    }
    if(j == 0) { if(L.size() >= 3) kept.push_back(std::move(L)); continue; }
    pinched = true;
    std::vector<std::size_t> a(L.begin() + std::ptrdiff_t(i), L.begin() + std::ptrdiff_t(j)), b(L.begin() + std::ptrdiff_t(j), L.end());
    b.insert(b.end(), L.begin(), L.begin() + std::ptrdiff_t(i));
    todo.push_back(std::move(a));
    todo.push_back(std::move(b));
  }
  return pinched;
}

/// Removes repeated consecutive corners, drops the polygons of fewer than 3 corners and splits
/// the pinched ones (`split_pinched_polygon()`), counted in `R`.
inline void simplify_polygons(std::vector<std::vector<std::size_t>>& polygons, Mesh_repair_report& R)
{
  std::vector<std::vector<std::size_t>> kept;
  kept.reserve(polygons.size());
  for(auto& P : polygons)
  {
    std::vector<std::size_t> Q;
    for(std::size_t k = 0; k < P.size(); ++k)
      if(P[k] != P[(k + 1) % P.size()]) Q.push_back(P[k]);
    if(Q.size() != P.size()) ++R.repeated_corners_removed;
    if(Q.size() < 3) { ++R.degenerate_polygons_removed; continue; }
    if(split_pinched_polygon(std::move(Q), kept)) ++R.pinched_polygons_split;
  }
  polygons.swap(kept);
  R.repeated_corners_removed -= R.degenerate_polygons_removed;
}

/// Counts what `orient_polygon_soup()` does: the non-manifold edges (each once) and the
/// reversed polygons.
struct Orientation_counting_visitor : public CGAL::Polygon_mesh_processing::Default_orientation_visitor
{
  Mesh_repair_report* r;
  std::set<std::pair<std::size_t, std::size_t>>* edges;
  // called once per polygon on the edge
  void non_manifold_edge(std::size_t a, std::size_t b, std::size_t) { edges->insert({(std::min)(a, b), (std::max)(a, b)}); }
  void polygon_orientation_reversed(std::size_t) { ++r->polygons_reoriented; }
};

/// Step 1, on the soup (see `repair_polygon_soup_into_triangle_mesh()`), counted in `R`.
template <class Point>
void repair_soup(std::vector<Point>& points, std::vector<std::vector<std::size_t>>& polygons, Mesh_repair_report& R)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  R.duplicate_points_merged = PMP::merge_duplicate_points_in_polygon_soup(points, polygons);
  simplify_polygons(polygons, R);
  if(polygons.empty()) throw Invalid_input("nothing is left of the mesh after removing its degenerate faces");
  R.duplicate_polygons_removed = PMP::merge_duplicate_polygons_in_polygon_soup(points, polygons);
  R.isolated_points_removed = PMP::remove_isolated_points_in_polygon_soup(points, polygons);
  PMP::repair_polygon_soup(points, polygons); // anything the steps above left
  if(polygons.empty()) throw Invalid_input("nothing is left of the mesh after removing its degenerate and duplicate faces");

  Orientation_counting_visitor visitor;
  std::set<std::pair<std::size_t, std::size_t>> non_manifold_edges;
  visitor.r = &R;
  visitor.edges = &non_manifold_edges;
  const std::size_t before = points.size();
  PMP::orient_polygon_soup(points, polygons, CGAL::parameters::visitor(visitor));
  if(!PMP::is_polygon_soup_a_polygon_mesh(polygons))
    throw Invalid_input("the repair cannot orient the polygons into a 2-manifold surface");
  R.non_manifold_edges = non_manifold_edges.size();
  R.vertices_duplicated = points.size() - before;
}

/// Step 2, on the mesh `W` (see `repair_polygon_soup_into_triangle_mesh()`), counted in `R`.
template <class Mesh>
void repair_mesh(Mesh& W, Mesh_repair_report& R)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  for(auto f : faces(W)) R.polygons_triangulated += CGAL::is_triangle(halfedge(f, W), W) ? 0 : 1;
  if(R.polygons_triangulated != 0 && !PMP::triangulate_faces(W))
    throw Invalid_input("a polygon of the mesh cannot be divided into triangles");
  R.borders_stitched = PMP::stitch_borders(W);
  const std::size_t faces_before = num_faces(W);
  if(!PMP::remove_degenerate_faces(W))
    throw Invalid_input("the repair cannot remove every degenerate face (collinear corners) of the mesh");
  W.collect_garbage();
  R.degenerate_faces_removed = faces_before - num_faces(W);
  R.vertices_duplicated += PMP::duplicate_non_manifold_vertices(W);
  PMP::remove_isolated_vertices(W);
  W.collect_garbage();
  if(faces(W).empty()) throw Invalid_input("nothing is left of the mesh after the repair");
}

/// `W` into the caller's mesh type `pm` through a soup, so that vertices and faces keep their
/// order; `R.input_point` from `input`. `pm` is unchanged if this throws.
template <class Point, class PolygonMesh>
void copy_repaired_mesh(const CGAL::Surface_mesh<Point>& W, const Input_points<Point>& input, Mesh_repair_report& R,
                        PolygonMesh& pm)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  for(auto v : vertices(W))
  {
    points.push_back(W.point(v));
    R.input_point.push_back(input.index_of(W.point(v)));
  }
  for(auto f : faces(W))
  {
    polygons.emplace_back();
    for(auto v : CGAL::vertices_around_face(halfedge(f, W), W)) polygons.back().push_back(std::size_t(v));
  }
  if(!PMP::is_polygon_soup_a_polygon_mesh(polygons) || !CGAL::is_triangle_mesh(W))
    throw Invalid_input("the repair cannot make a 2-manifold triangle mesh of the polygons");
  PolygonMesh out;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, out);
  R.output_vertices = num_vertices(out);
  R.output_faces = num_faces(out);
  pm = std::move(out);
}

} // namespace internal

/// \ingroup PkgQuadCoverIO
/// Repairs the polygon soup (`points`, `polygons`) into the triangle mesh `pm`, with CGAL's
/// Polygon Mesh Processing functions in this order:
/// 1. on the soup: `merge_duplicate_points_in_polygon_soup()` (exactly equal points), repeated
///    consecutive corners removed, polygons of fewer than 3 corners dropped and pinched polygons
///    (through a corner twice) split into their loops, `merge_duplicate_polygons_in_polygon_soup()`,
///    `remove_isolated_points_in_polygon_soup()`, `repair_polygon_soup()` (whatever the steps
///    before left), `orient_polygon_soup()` (orients each component, cuts non-manifold edges and
///    vertices apart by duplicating points);
/// 2. `polygon_soup_to_polygon_mesh()`, then on the mesh: `triangulate_faces()`,
///    `stitch_borders()`, `remove_degenerate_faces()`, `duplicate_non_manifold_vertices()`,
///    `remove_isolated_vertices()`.
///
/// Every step is counted in the returned report. The geometry is not otherwise changed:
/// slivers (almost degenerate faces) are kept, and no hole is filled. A soup that is already
/// a valid triangle mesh comes out with the same vertices and faces in the same order.
///
/// \tparam Point a 3D point type (`Kernel::Point_3`); the vertex points of `pm` are assigned from it
/// \tparam PolygonMesh a model of `MutableFaceGraph`, default constructible and move assignable
///
/// \param points the points of the soup
/// \param polygons the polygons of the soup, each as indices into `points`
/// \param pm receives the repaired mesh; its previous content is replaced
/// \returns what the repair changed, and the input point of each vertex of `pm`
/// \throws Invalid_input if a point used by a polygon has a non-finite coordinate, a polygon
///         names a point that does not exist, nothing is left after the repair, or a step fails
///         (a face that cannot be triangulated, a degeneracy that cannot be removed, polygons
///         that cannot be oriented into a 2-manifold surface); `pm` is then unchanged
template <class Point, class PolygonMesh>
Mesh_repair_report repair_polygon_soup_into_triangle_mesh(std::vector<Point> points,
                                                          std::vector<std::vector<std::size_t>> polygons,
                                                          PolygonMesh& pm)
{
  Mesh_repair_report R;
  R.input_points = points.size();
  R.input_polygons = polygons.size();
  internal::check_polygon_soup(points, polygons);
  const internal::Input_points<Point> input(points);

  // 1. The soup.
  internal::repair_soup(points, polygons, R);

  // 2. The mesh.
  CGAL::Surface_mesh<Point> W;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, W);
  internal::repair_mesh(W, R);

  // Into the caller's mesh type.
  internal::copy_repaired_mesh(W, input, R, pm);
  return R;
}

} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_MESH_REPAIR_H
