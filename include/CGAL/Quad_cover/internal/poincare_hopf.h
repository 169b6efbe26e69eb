// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_INTERNAL_POINCARE_HOPF_H
#define CGAL_QUAD_COVER_INTERNAL_POINCARE_HOPF_H

// The Poincaré–Hopf check of a solve's singularities, per connected component (DESIGN §1):
// closed: Σ ind(v) = χ exactly (in quarters); with boundary: Σ ind(v) + Σ_v∈border τ_v = χ, with
//   τ_v = ((π − θ_v) − Σ_e ε_e) / 2π,
// θ_v the angle sum at the border vertex v, and ε_e = θ_i + κ_ij − θ_j − p_ij π/2 the turning of
// the field across each interior edge e at v (from face i to face j, counter-clockwise about v)
// that the period jump leaves (discrete Gauss–Bonnet, with the interior edges' ε cancelling).

#include <CGAL/Quad_cover/errors.h>
#include <CGAL/Quad_cover/frame_field.h>
#include <CGAL/Quad_cover/singularities.h>
#include <CGAL/Quad_cover/internal/geometry.h>

#include <boost/graph/graph_traits.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace CGAL {
namespace Quad_cover {

namespace internal {

/// The index sums of `tm`'s components; `quarter[v]` is 4·ind(v) (by vertex index) of the
/// singularities to check, `jump[h]` the period jumps (by halfedge index), `frames` the field.
template <class TM, class VPM, class FrameMap, class VIM, class FIM, class HIM>
std::vector<Component_index_sum> index_sums(const TM& tm, const VPM& vpm, const FrameMap& frames, const std::vector<int>& quarter,
                                            const std::vector<int>& jump, const VIM& vim, const FIM& fim, const HIM& him)
{
  using face_descriptor = typename boost::graph_traits<TM>::face_descriptor;
  std::vector<int> comp(num_faces(tm), -1);
  std::vector<face_descriptor> by_index(num_faces(tm));
  for(face_descriptor f : faces(tm)) by_index[get(fim, f)] = f;
  std::vector<Component_index_sum> out;
  for(face_descriptor f0 : faces(tm))
  {
    if(comp[get(fim, f0)] >= 0) continue;
    const int c = int(out.size());
    out.emplace_back();
    std::vector<face_descriptor> queue{f0};
    comp[get(fim, f0)] = c;
    for(std::size_t i = 0; i < queue.size(); ++i)
      for(auto h : CGAL::halfedges_around_face(halfedge(queue[i], tm), tm))
      {
        const auto o = opposite(h, tm);
        if(!is_border(o, tm) && comp[get(fim, face(o, tm))] < 0)
        {
          comp[get(fim, face(o, tm))] = c;
          queue.push_back(face(o, tm));
        }
      }
    out.back().faces = queue.size();
  }
  auto comp_of_vertex = [&](auto v) {
    for(auto h : CGAL::halfedges_around_target(v, tm))
      if(!is_border(h, tm)) return comp[get(fim, face(h, tm))];
    return -1;
  };
  const std::vector<Face_basis> basis = face_bases(tm, vpm, fim);
  auto basis_of = [&](auto f) -> const Face_basis& { return basis[get(fim, f)]; };
  auto theta = [&](face_descriptor f) { return basis_of(f).angle_of(basis_of(f).project(to_vec3(get(frames, f).k0))); };
  for(auto v : vertices(tm))
  {
    const int c = comp_of_vertex(v);
    if(c < 0) continue; // isolated
    Component_index_sum& C = out[std::size_t(c)];
    C.euler_characteristic += 1;
    C.quarter_index_sum += quarter[get(vim, v)];
    if(!is_border(v, tm)) continue;
    double angle = 0, turning = 0;
    for(auto h : CGAL::halfedges_around_target(v, tm))
    {
      if(is_border(h, tm)) continue;
      angle += corner_angle(h, tm, vpm);
      const auto o = opposite(h, tm); // crossing edge(h) from face(h) to face(o), counter-clockwise about v
      if(is_border(o, tm)) continue;
      const double kappa = transport_angle(h, tm, vpm, him, basis_of);
      turning += theta(face(h, tm)) + kappa - theta(face(o, tm)) - jump[get(him, h)] * CGAL_PI / 2;
    }
    C.boundary_turning += ((CGAL_PI - angle) - turning) / (2 * CGAL_PI);
  }
  for(auto e : edges(tm))
  {
    const auto h = halfedge(e, tm);
    const int c = comp[get(fim, face(is_border(h, tm) ? opposite(h, tm) : h, tm))];
    out[std::size_t(c)].euler_characteristic -= 1;
  }
  std::vector<char> seen(num_halfedges(tm), 0);
  for(auto h : halfedges(tm))
  {
    if(!is_border(h, tm) || seen[get(him, h)]) continue;
    for(auto g : CGAL::halfedges_around_face(h, tm)) seen[get(him, g)] = 1;
    out[std::size_t(comp[get(fim, face(opposite(h, tm), tm))])].boundary_loops += 1;
  }
  for(auto& C : out) C.euler_characteristic += long(C.faces);
  return out;
}

/// Throws `Numerical_failure`, naming the component, if an index sum does not hold.
inline void check_index_sums(const std::vector<Component_index_sum>& sums)
{
  for(std::size_t c = 0; c < sums.size(); ++c)
    if(!sums[c].holds())
      throw Numerical_failure("Poincaré–Hopf fails on connected component " + std::to_string(c) + " (" +
                              std::to_string(sums[c].faces) + " faces): the singularities' indices sum to " +
                              std::to_string(sums[c].quarter_index_sum / 4.0) + (sums[c].boundary_loops ? " (with border turning " + std::to_string(sums[c].boundary_turning) + ")" : std::string()) +
                              ", not to its Euler characteristic " + std::to_string(sums[c].euler_characteristic));
}

} // namespace internal
} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_INTERNAL_POINCARE_HOPF_H
