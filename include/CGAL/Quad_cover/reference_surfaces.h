// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_REFERENCE_SURFACES_H
#define CGAL_QUAD_COVER_REFERENCE_SURFACES_H

/// \file reference_surfaces.h
/// The reference cases of the manual (DESIGN §7), generated in code: a sphere with a vertex at
/// each pole, a torus of revolution about z, and the graph of z = sin x · cos y.

#include <CGAL/Quad_cover/frame_field.h>

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <array>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Quad_cover {

namespace internal {

template <class PolygonMesh>
void soup_to_mesh(const std::vector<std::array<double, 3>>& pts, const std::vector<std::array<std::size_t, 3>>& tris,
                  PolygonMesh& pm)
{
  using Point = typename boost::property_traits<
    typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::type>::value_type;
  std::vector<Point> points;
  points.reserve(pts.size());
  for(const auto& p : pts) points.emplace_back(p[0], p[1], p[2]);
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, tris, pm);
}

} // namespace internal

/// \ingroup PkgQuadCoverReferenceSurfaces
/// Appends to `pm` the unit sphere made by subdividing an icosahedron `subdivisions` times
/// (each triangle into four, new vertices projected to the sphere): `20·4^subdivisions` faces,
/// with the vertices (0, 0, ±1) at the poles, both of valence 5.
/// \tparam PolygonMesh a model of `MutableFaceGraph` with an internal point map
/// \param pm receives the sphere
/// \param subdivisions the number of subdivisions, `≥ 0`
template <class PolygonMesh>
void make_icosphere(PolygonMesh& pm, int subdivisions)
{
  using P = std::array<double, 3>;
  using T = std::array<std::size_t, 3>;
  std::vector<P> v;
  // Icosahedron with a vertex at each pole: two rings of five at latitude ±atan(1/2).
  v.push_back({0, 0, 1});
  const double z = 1 / std::sqrt(5.0), rho = 2 / std::sqrt(5.0);
  for(int k = 0; k < 5; ++k) v.push_back({rho * std::cos(2 * CGAL_PI * k / 5), rho * std::sin(2 * CGAL_PI * k / 5), z});
  for(int k = 0; k < 5; ++k)
    v.push_back({rho * std::cos(2 * CGAL_PI * (k + 0.5) / 5), rho * std::sin(2 * CGAL_PI * (k + 0.5) / 5), -z});
  v.push_back({0, 0, -1});
  std::vector<T> t;
  for(std::size_t k = 0; k < 5; ++k)
  {
    const std::size_t a = 1 + k, b = 1 + (k + 1) % 5, c = 6 + k, d = 6 + (k + 1) % 5;
    t.push_back({0, a, b});
    t.push_back({a, c, b});
    t.push_back({b, c, d});
    t.push_back({c, 11, d});
  }
  for(int s = 0; s < subdivisions; ++s)
  {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> mid;
    auto midpoint = [&](std::size_t a, std::size_t b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if(it != mid.end()) return it->second;
      P m = {v[a][0] + v[b][0], v[a][1] + v[b][1], v[a][2] + v[b][2]};
      const double n = std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
      v.push_back({m[0] / n, m[1] / n, m[2] / n});
      return mid[key] = v.size() - 1;
    };
    std::vector<T> finer;
    finer.reserve(4 * t.size());
    for(const T& f : t)
    {
      const std::size_t ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
      finer.push_back({f[0], ab, ca});
      finer.push_back({ab, f[1], bc});
      finer.push_back({ca, bc, f[2]});
      finer.push_back({ab, bc, ca});
    }
    t.swap(finer);
  }
  internal::soup_to_mesh(v, t, pm);
}

/// \ingroup PkgQuadCoverReferenceSurfaces
/// Appends to `pm` the torus of revolution about the z axis with radii `R > r > 0`, as a grid of
/// `nu` × `nv` quads (around z, around the tube), each split into two triangles.
/// \tparam PolygonMesh a model of `MutableFaceGraph` with an internal point map
/// \param pm receives the torus
/// \param R the radius of the centre circle of the tube
/// \param r the radius of the tube
/// \param nu the number of quads around z
/// \param nv the number of quads around the tube
template <class PolygonMesh>
void make_torus(PolygonMesh& pm, double R, double r, std::size_t nu, std::size_t nv)
{
  std::vector<std::array<double, 3>> v;
  std::vector<std::array<std::size_t, 3>> t;
  for(std::size_t i = 0; i < nu; ++i)
    for(std::size_t j = 0; j < nv; ++j)
    {
      const double a = 2 * CGAL_PI * i / nu, b = 2 * CGAL_PI * j / nv;
      v.push_back({(R + r * std::cos(b)) * std::cos(a), (R + r * std::cos(b)) * std::sin(a), r * std::sin(b)});
    }
  auto id = [&](std::size_t i, std::size_t j) { return (i % nu) * nv + (j % nv); };
  for(std::size_t i = 0; i < nu; ++i)
    for(std::size_t j = 0; j < nv; ++j)
    {
      t.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      t.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  internal::soup_to_mesh(v, t, pm);
}

/// \ingroup PkgQuadCoverReferenceSurfaces
/// Appends to `pm` the cube [−1, 1]³, each side an `n` × `n` grid of squares split along
/// alternating diagonals: `12 n²` faces, 8 corners of valence 3 or 6, 12 sharp edges (90°).
/// \tparam PolygonMesh a model of `MutableFaceGraph` with an internal point map
/// \param pm receives the cube
/// \param n the number of squares along each edge of the cube, `≥ 1`
template <class PolygonMesh>
void make_cube(PolygonMesh& pm, std::size_t n)
{
  std::vector<std::array<double, 3>> v;
  std::vector<std::array<std::size_t, 3>> t;
  std::map<std::array<long, 3>, std::size_t> id; // shared grid points, in units of 1 / n (squares of side 2)
  auto vertex = [&](const std::array<long, 3>& g) {
    const auto it = id.find(g);
    if(it != id.end()) return it->second;
    v.push_back({double(g[0]) / double(n), double(g[1]) / double(n), double(g[2]) / double(n)});
    return id[g] = v.size() - 1;
  };
  const long m = long(n);
  for(int axis = 0; axis < 3; ++axis)
    for(long side = -1; side <= 1; side += 2)
    {
      const int a = (axis + 1) % 3, b = (axis + 2) % 3; // (a, b, axis) right-handed
      auto at = [&](long i, long j) {
        std::array<long, 3> g{};
        g[std::size_t(axis)] = side * m;
        g[std::size_t(a)] = side > 0 ? i : j;
        g[std::size_t(b)] = side > 0 ? j : i; // swapped on the negative side: the normal points out
        return vertex(g);
      };
      for(long i = -m; i < m; i += 2)
        for(long j = -m; j < m; j += 2)
        {
          const std::size_t p00 = at(i, j), p10 = at(i + 2, j), p11 = at(i + 2, j + 2), p01 = at(i, j + 2);
          if(((i + j) / 2) % 2 == 0) { t.push_back({p00, p10, p11}); t.push_back({p00, p11, p01}); }
          else { t.push_back({p00, p10, p01}); t.push_back({p10, p11, p01}); }
        }
    }
  internal::soup_to_mesh(v, t, pm);
}

/// \ingroup PkgQuadCoverReferenceSurfaces
/// Appends to `pm` the open cylinder of radius 1 about the z axis, z in [0, `height`], with
/// `nu` squares around and `nz` along, each split along a diagonal: two border circles.
/// \tparam PolygonMesh a model of `MutableFaceGraph` with an internal point map
/// \param pm receives the cylinder
/// \param height its height, `> 0`
/// \param nu the number of squares around, `≥ 3`
/// \param nz the number of squares along z, `≥ 1`
template <class PolygonMesh>
void make_open_cylinder(PolygonMesh& pm, double height, std::size_t nu, std::size_t nz)
{
  std::vector<std::array<double, 3>> v;
  std::vector<std::array<std::size_t, 3>> t;
  for(std::size_t k = 0; k <= nz; ++k)
    for(std::size_t i = 0; i < nu; ++i)
    {
      const double a = 2 * CGAL_PI * double(i) / double(nu);
      v.push_back({std::cos(a), std::sin(a), height * double(k) / double(nz)});
    }
  auto id = [&](std::size_t i, std::size_t k) { return k * nu + i % nu; };
  for(std::size_t k = 0; k < nz; ++k)
    for(std::size_t i = 0; i < nu; ++i)
    {
      t.push_back({id(i, k), id(i + 1, k), id(i + 1, k + 1)});
      t.push_back({id(i, k), id(i + 1, k + 1), id(i, k + 1)});
    }
  internal::soup_to_mesh(v, t, pm);
}

/// \ingroup PkgQuadCoverReferenceSurfaces
/// Appends to `pm` the graph of z = sin x · cos y over [0, 2π] × [−π, π], a grid with
/// `cells_per_pi` cells per length π in each direction (at least 2, even), each cell split
/// along alternating diagonals. Its interior extrema (π/2, 0) and (3π/2, 0) and saddles
/// (π, ±π/2) are vertices; the other critical points lie on the boundary.
/// \tparam PolygonMesh a model of `MutableFaceGraph` with an internal point map
/// \param pm receives the graph
/// \param cells_per_pi the number of grid cells per length π, even and at least 2
template <class PolygonMesh>
void make_sin_cos_graph(PolygonMesh& pm, std::size_t cells_per_pi)
{
  const std::size_t n = 2 * cells_per_pi; // cells per 2π
  std::vector<std::array<double, 3>> v;
  std::vector<std::array<std::size_t, 3>> t;
  for(std::size_t i = 0; i <= n; ++i)
    for(std::size_t j = 0; j <= n; ++j)
    {
      const double x = 2 * CGAL_PI * i / n, y = -CGAL_PI + 2 * CGAL_PI * j / n;
      v.push_back({x, y, std::sin(x) * std::cos(y)});
    }
  auto id = [&](std::size_t i, std::size_t j) { return i * (n + 1) + j; };
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t j = 0; j < n; ++j)
    {
      if((i + j) % 2 == 0)
      {
        t.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
        t.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      }
      else
      {
        t.push_back({id(i, j), id(i + 1, j), id(i, j + 1)});
        t.push_back({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
      }
    }
  internal::soup_to_mesh(v, t, pm);
}

/// \ingroup PkgQuadCoverFrameFields
/// The cube-projection cross field of a sphere-like surface (symmetry order 4): on each face,
/// `K0` is the tangent projection of the coordinate axis that follows, cyclically (x → y → z →
/// x), the axis closest to the face normal; `K1 = n × K0`. On a sphere centred at the origin it
/// has eight singularities of index +1/4, near the corners of the cube.
/// \tparam TriangleMesh a model of `FaceListGraph` with an internal point map
/// \tparam FaceFrameMap a `WritablePropertyMap` from faces to `Frame<Kernel::Vector_3>`
/// \param tm the mesh, a triangle mesh (see `Invalid_input` for what is rejected)
/// \param frames receives the frame of each face
/// \returns the report of `frames_from_vectors()`
/// \throws Invalid_input as `frames_from_vectors()`
template <class TriangleMesh, class FaceFrameMap>
Frame_field_report cube_projection_frame_field(const TriangleMesh& tm, FaceFrameMap frames)
{
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  using Vector_3 = typename GetGeomTraits<TriangleMesh>::type::Vector_3;
  const auto vpm = get_const_property_map(CGAL::vertex_point, tm);
  auto axis = boost::make_function_property_map<face_descriptor>([&](face_descriptor f) {
    const auto h = halfedge(f, tm);
    const internal::Vec3 a = internal::to_vec3(get(vpm, source(h, tm))), b = internal::to_vec3(get(vpm, target(h, tm))),
                         c = internal::to_vec3(get(vpm, target(next(h, tm), tm)));
    const internal::Vec3 n = (b - a).cross(c - a).cwiseAbs();
    const int i = n.x() >= n.y() && n.x() >= n.z() ? 0 : (n.y() >= n.z() ? 1 : 2);
    const int j = (i + 1) % 3;
    return Vector_3(j == 0 ? 1 : 0, j == 1 ? 1 : 0, j == 2 ? 1 : 0);
  });
  return frames_from_vectors(tm, axis, frames);
}

} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_REFERENCE_SURFACES_H
