// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_INTERNAL_FILL_DIRECTIONS_H
#define CGAL_QUAD_COVER_INTERNAL_FILL_DIRECTIONS_H

// Fills faces without a direction from their neighbours, front by front (O(#faces)): an
// unfilled face next to filled ones gets the mean of their unit directions projected to its
// plane; for symmetry order N > 1 the mean of their N-th powers (face_connection.h), so that
// directions that differ by a multiple of 2π/N count as one. A region that gets no direction
// from its neighbours gets the gradient of the coordinate most tangent to it.

#include <CGAL/Quad_cover/errors.h>
#include <CGAL/Quad_cover/internal/face_connection.h>
#include <CGAL/Quad_cover/internal/geometry.h>
#include <CGAL/Quad_cover/internal/mesh_checks.h>

#include <cmath>
#include <vector>

namespace CGAL {
namespace Quad_cover {
namespace internal {

/// What `fill_missing_directions()` did.
struct Filled_directions
{
  std::size_t faces = 0;      // faces that had no direction of their own
  std::size_t regions = 0;    // regions that got no direction from their neighbours (given a height field)
};

/// The faces of a mesh with their directions `dir` (zero where none) while they are filled:
/// `has[i]` is 0 for a face without a direction, 1 for one with, 2 for one taken in the current
/// layer of the front.
template <class TM, class FIM>
struct Direction_fill
{
  using face_descriptor = typename boost::graph_traits<TM>::face_descriptor;
  const TM& tm;
  const FIM& fim;
  const std::vector<Face_basis>& basis;
  std::vector<Vec3>& dir;
  int N;
  std::vector<face_descriptor> face_of; ///< by face index
  std::vector<char> has;

  Direction_fill(const TM& tm, const FIM& fim, const std::vector<Face_basis>& basis, std::vector<Vec3>& dir, int N)
    : tm(tm), fim(fim), basis(basis), dir(dir), N(N), face_of(num_faces(tm)), has(dir.size())
  {
    for(face_descriptor f : faces(tm)) face_of[get(fim, f)] = f;
    for(std::size_t i = 0; i < dir.size(); ++i) has[i] = dir[i].squaredNorm() > 0;
  }

  template <class Visit>
  void neighbours(std::size_t i, Visit&& visit) const
  {
    for(auto h : CGAL::halfedges_around_face(halfedge(face_of[i], tm), tm))
      if(!is_border(opposite(h, tm), tm))
        visit(std::size_t(get(fim, face(opposite(h, tm), tm))));
  }

  /// The mean of the filled neighbours' directions projected to face `i` (of their N-th powers
  /// for N > 1), or the first of them where the mean vanishes; zero (below 1e-6) if every
  /// neighbour's direction is normal to the face.
  Vec3 from_neighbours(std::size_t i) const
  {
    Vec3 sum = Vec3::Zero(), first = Vec3::Zero();
    Complex power = 0;
    neighbours(i, [&](std::size_t j) {
      if(!has[j]) return;
      const Vec3 d = basis[i].project(dir[j]);
      if(first.squaredNorm() == 0) first = d;
      sum += d;
      if(d.norm() > 0) power += power_of(basis[i], d, N);
    });
    if(N > 1) sum = std::abs(power) < 1e-6 ? Vec3::Zero() : direction_of(basis[i], power, N);
    if(sum.norm() < 1e-6) sum = first;
    return sum;
  }

  /// Front by front from the faces that have a direction. A face whose filled neighbours all
  /// point along its normal stays empty until the regions below, or with `last_resort` gets its
  /// own reference direction.
  void propagate(bool last_resort)
  {
    std::vector<std::size_t> front;
    for(std::size_t i = 0; i < dir.size(); ++i)
      if(!has[i]) neighbours(i, [&](std::size_t j) { if(has[j]) front.push_back(i); });
    while(!front.empty())
    {
      std::vector<std::pair<std::size_t, Vec3>> layer;
      for(std::size_t i : front)
      {
        if(has[i]) continue;
        Vec3 sum = from_neighbours(i);
        if(sum.norm() < 1e-6) // every neighbour's direction is normal to this face
        {
          if(!last_resort) continue;
          sum = basis[i].e;
        }
        layer.emplace_back(i, sum.normalized());
        has[i] = 2; // taken in this layer; becomes a source for the next one
      }
      std::vector<std::size_t> next_front;
      for(const auto& id : layer)
      {
        dir[id.first] = id.second;
        neighbours(id.first, [&](std::size_t j) { if(!has[j]) next_front.push_back(j); });
      }
      front.swap(next_front);
    }
  }

  /// The region of faces without a direction around `seed`, marked in `in_region`.
  std::vector<std::size_t> empty_region(std::size_t seed, std::vector<char>& in_region) const
  {
    std::vector<std::size_t> region(1, seed);
    in_region[seed] = 1;
    for(std::size_t k = 0; k < region.size(); ++k)
      neighbours(region[k], [&](std::size_t j) {
        if(!has[j] && !in_region[j]) { in_region[j] = 1; region.push_back(j); }
      });
    return region;
  }

  /// What is left are regions (whole components, or flat parts across the directions around
  /// them) that get no direction from their neighbours: the axis whose projection is largest on
  /// the region (area weighted), the gradient of that coordinate, on the faces not normal to it.
  /// Returns the number of regions.
  std::size_t fill_regions_along_axes()
  {
    std::size_t regions = 0;
    std::vector<char> in_region(dir.size(), 0);
    for(std::size_t seed = 0; seed < dir.size(); ++seed)
    {
      if(has[seed] || in_region[seed]) continue;
      const std::vector<std::size_t> region = empty_region(seed, in_region);
      Vec3 weight = Vec3::Zero();
      for(std::size_t i : region)
        for(int a = 0; a < 3; ++a) weight[a] += basis[i].area * basis[i].project(Vec3::Unit(a)).squaredNorm();
      int axis = 0;
      weight.maxCoeff(&axis);
      for(std::size_t i : region)
      {
        const Vec3 d = basis[i].project(Vec3::Unit(axis));
        if(d.norm() > 1e-6) { has[i] = 1; dir[i] = d.normalized(); }
      }
      ++regions;
    }
    return regions;
  }
};

/// `dir[i]` is the unit direction of the face of index i, or zero where it has none.
/// `basis[i]` its face basis, `N` the symmetry order. A connected region of faces without a
/// direction that get none from their neighbours (a component of a flat or umbilic surface or
/// of a constant function; a flat part across the directions around it, as the top of a gear in
/// a height field along its axis) gets the gradient of the coordinate most tangent to it: on a
/// flat region a constant field.
template <class TM, class FIM>
Filled_directions fill_missing_directions(const TM& tm, const FIM& fim, const std::vector<Face_basis>& basis,
                                          std::vector<Vec3>& dir, int N = 1)
{
  Direction_fill<TM, FIM> fill(tm, fim, basis, dir, N);
  Filled_directions filled;
  for(char h : fill.has)
    if(!h) ++filled.faces;
  fill.propagate(false);
  // Then the regions, and the front again for the faces normal to their axis.
  filled.regions = fill.fill_regions_along_axes();
  if(filled.regions > 0) fill.propagate(true);
  for(std::size_t i = 0; i < dir.size(); ++i)
    if(dir[i].squaredNorm() == 0 || !std::isfinite(dir[i].squaredNorm()))
      throw Numerical_failure(name("face", fill.face_of[i], fim) + ": no direction could be given to it");
  return filled;
}

} // namespace internal
} // namespace Quad_cover
} // namespace CGAL

#endif
