// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_INTERNAL_SOUP_FAULTS_H
#define CGAL_QUAD_COVER_INTERNAL_SOUP_FAULTS_H

// Why a polygon soup is not a 2-manifold oriented triangle mesh, in words: the first offending
// element of the first kind of fault found, and how many more elements have that fault
// ("vertex 17 is non-manifold (its faces form 2 fans); 421 more"). O(n log n).

#include <algorithm>
#include <array>
#include <cstddef>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Quad_cover {
namespace internal {

inline std::string and_more(std::size_t more, const char* what)
{
  return more == 0 ? std::string() : "; " + std::to_string(more) + " more " + what;
}

/// The first face of `polygons` that repeats a corner, as a sentence, or "".
template <class PolygonRange>
std::string repeated_corner_fault(const PolygonRange& polygons)
{
  const std::size_t nf = polygons.size();
  std::size_t first = nf, count = 0;
  for(std::size_t f = 0; f < nf; ++f)
  {
    const auto& p = polygons[f];
    if(p[0] == p[1] || p[1] == p[2] || p[0] == p[2]) { if(count++ == 0) first = f; }
  }
  if(count)
    return "face " + std::to_string(first) + " repeats a vertex" + and_more(count - 1, "faces repeat a vertex");
  return std::string();
}

/// The first edge of `polygons` in more than two faces, else the first that two faces use in
/// the same direction, as a sentence, or "".
template <class PolygonRange>
std::string edge_fault(const PolygonRange& polygons)
{
  const std::size_t nf = polygons.size();
  // directed edges (from, to, face), sorted by the undirected edge
  struct Directed { std::size_t lo, hi, face; bool forward; };
  std::vector<Directed> E;
  E.reserve(3 * nf);
  for(std::size_t f = 0; f < nf; ++f)
    for(int k = 0; k < 3; ++k)
    {
      const std::size_t a = polygons[f][k], b = polygons[f][(k + 1) % 3];
      E.push_back({(std::min)(a, b), (std::max)(a, b), f, a < b});
    }
  std::sort(E.begin(), E.end(), [](const Directed& x, const Directed& y) {
    return x.lo != y.lo ? x.lo < y.lo : (x.hi != y.hi ? x.hi < y.hi : x.face < y.face);
  });
  std::string many, same;
  std::size_t many_count = 0, same_count = 0;
  for(std::size_t i = 0; i < E.size();)
  {
    std::size_t j = i;
    while(j < E.size() && E[j].lo == E[i].lo && E[j].hi == E[i].hi) ++j;
    auto edge = [&] { return "edge " + std::to_string(E[i].lo) + "-" + std::to_string(E[i].hi); };
    if(j - i > 2)
    {
      if(many_count++ == 0)
      {
        many = edge() + " is non-manifold (it is in " + std::to_string(j - i) + " faces: ";
        for(std::size_t k = i; k < j && k < i + 4; ++k) many += (k > i ? ", " : "") + std::to_string(E[k].face);
        many += j - i > 4 ? ", ...)" : ")";
      }
    }
    else if(j - i == 2 && E[i].forward == E[i + 1].forward)
    {
      if(same_count++ == 0)
        same = "faces " + std::to_string(E[i].face) + " and " + std::to_string(E[i + 1].face) +
               " are oriented inconsistently (both use " + edge() + " in the same direction)";
    }
    i = j;
  }
  if(many_count) return many + and_more(many_count - 1, "non-manifold edges");
  if(same_count) return same + and_more(same_count - 1, "edges between inconsistently oriented faces");
  return std::string();
}

/// The number of fans of the faces around one vertex, given their link edges `[first, last)`
/// (`a`, `b`: the next and previous corners): the components of the link. `link` and `parent`
/// are work space.
template <class CornerIterator>
std::size_t fan_count(CornerIterator first, CornerIterator last, std::vector<std::size_t>& link,
                      std::vector<std::size_t>& parent)
{
  link.clear();
  for(auto c = first; c != last; ++c) { link.push_back(c->a); link.push_back(c->b); }
  std::sort(link.begin(), link.end());
  link.erase(std::unique(link.begin(), link.end()), link.end());
  parent.resize(link.size());
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  auto root = [&](std::size_t x) { while(parent[x] != x) x = parent[x] = parent[parent[x]]; return x; };
  auto id = [&](std::size_t v) { return std::size_t(std::lower_bound(link.begin(), link.end(), v) - link.begin()); };
  std::size_t fans = link.size();
  for(auto c = first; c != last; ++c)
  {
    const std::size_t x = root(id(c->a)), y = root(id(c->b));
    if(x != y) { parent[x] = y; --fans; }
  }
  return fans;
}

/// The first vertex of `polygons` whose faces form several fans, as a sentence, or "".
template <class PolygonRange>
std::string fan_fault(std::size_t num_points, const PolygonRange& polygons)
{
  const std::size_t nf = polygons.size();
  // Fans: around each vertex, the link edges (next, previous corner) of its faces; the faces
  // form one fan when the link is connected.
  struct Corner { std::size_t v, a, b; };
  std::vector<Corner> C;
  C.reserve(3 * nf);
  for(std::size_t f = 0; f < nf; ++f)
    for(int k = 0; k < 3; ++k) C.push_back({polygons[f][k], polygons[f][(k + 1) % 3], polygons[f][(k + 2) % 3]});
  std::sort(C.begin(), C.end(), [](const Corner& x, const Corner& y) { return x.v < y.v; });
  std::size_t first = num_points, first_fans = 0, count = 0;
  std::vector<std::size_t> link, parent;
  for(std::size_t i = 0; i < C.size();)
  {
    std::size_t j = i;
    while(j < C.size() && C[j].v == C[i].v) ++j;
    const std::size_t fans = fan_count(C.begin() + std::ptrdiff_t(i), C.begin() + std::ptrdiff_t(j), link, parent);
    if(fans > 1 && count++ == 0) { first = C[i].v; first_fans = fans; }
    i = j;
  }
  if(count)
    return "vertex " + std::to_string(first) + " is non-manifold (its faces form " + std::to_string(first_fans) +
           " fans)" + and_more(count - 1, "non-manifold vertices");
  return std::string();
}

/// The first fault of `polygons` (triangles, indices in range) as a sentence, or "" if the soup
/// is a 2-manifold oriented mesh. Checked in order: a face repeating a vertex, an edge in more
/// than two faces, an edge that two faces use in the same direction, a vertex whose faces form
/// several fans.
template <class PolygonRange>
std::string soup_fault(std::size_t num_points, const PolygonRange& polygons)
{
  std::string fault = repeated_corner_fault(polygons);
  if(fault.empty()) fault = edge_fault(polygons);
  if(fault.empty()) fault = fan_fault(num_points, polygons);
  return fault;
}

} // namespace internal
} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_INTERNAL_SOUP_FAULTS_H
