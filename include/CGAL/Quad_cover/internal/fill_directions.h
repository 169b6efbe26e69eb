// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_QUAD_COVER_INTERNAL_FILL_DIRECTIONS_H
#define CGAL_QUAD_COVER_INTERNAL_FILL_DIRECTIONS_H

// Fills faces without a direction from their neighbours, front by front (O(#faces)): an
// unfilled face next to filled ones gets the mean of their unit directions projected to its
// plane; for symmetry order N > 1 the mean of their N-th powers (face_connection.h), so that
// directions that differ by a multiple of 2π/N count as one.

#include <CGAL/Quad_cover/errors.h>
#include <CGAL/Quad_cover/internal/face_connection.h>
#include <CGAL/Quad_cover/internal/geometry.h>
#include <CGAL/Quad_cover/internal/mesh_checks.h>

#include <vector>

namespace CGAL {
namespace Quad_cover {
namespace internal {

/// `dir[i]` is the unit direction of the face of index i, or zero where it has none.
/// `basis[i]` its face basis, `N` the symmetry order. Returns the number of faces filled.
template <class TM, class FIM>
std::size_t fill_missing_directions(const TM& tm, const FIM& fim, const std::vector<Face_basis>& basis,
                                    std::vector<Vec3>& dir, int N = 1)
{
  using face_descriptor = typename boost::graph_traits<TM>::face_descriptor;
  std::vector<face_descriptor> face_of(num_faces(tm));
  for(face_descriptor f : faces(tm)) face_of[get(fim, f)] = f;

  auto neighbours = [&](std::size_t i, auto&& visit) {
    for(auto h : CGAL::halfedges_around_face(halfedge(face_of[i], tm), tm))
      if(!is_border(opposite(h, tm), tm))
        visit(std::size_t(get(fim, face(opposite(h, tm), tm))));
  };
  std::vector<char> has(dir.size());
  std::vector<std::size_t> front;
  std::size_t missing = 0;
  for(std::size_t i = 0; i < dir.size(); ++i)
  {
    has[i] = dir[i].squaredNorm() > 0;
    if(!has[i]) ++missing;
  }
  for(std::size_t i = 0; i < dir.size(); ++i)
    if(!has[i]) neighbours(i, [&](std::size_t j) { if(has[j]) front.push_back(i); });

  std::size_t filled = 0;
  while(!front.empty())
  {
    std::vector<std::pair<std::size_t, Vec3>> layer;
    for(std::size_t i : front)
    {
      if(has[i]) continue;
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
      if(sum.norm() < 1e-6) sum = basis[i].e; // every neighbour's direction is normal to this face
      layer.emplace_back(i, sum.normalized());
      has[i] = 2; // taken in this layer; becomes a source for the next one
    }
    std::vector<std::size_t> next_front;
    for(const auto& id : layer)
    {
      dir[id.first] = id.second;
      ++filled;
      neighbours(id.first, [&](std::size_t j) { if(!has[j]) next_front.push_back(j); });
    }
    front.swap(next_front);
  }
  if(filled != missing)
    for(std::size_t i = 0; i < dir.size(); ++i)
      if(dir[i].squaredNorm() == 0)
        throw Invalid_input(name("face", face_of[i], fim) +
                            ": no face of its connected component has a direction (a constant function, or a flat or umbilic surface)");
  return filled;
}

} // namespace internal
} // namespace Quad_cover
} // namespace CGAL

#endif
