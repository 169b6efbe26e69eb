// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_INTERNAL_GEOMETRY_H
#define CGAL_QUAD_COVER_INTERNAL_GEOMETRY_H

// Double-precision face frames, angles and gradients shared by the stages. All floating-point
// geometry of the package goes through here; exact predicates live in mesh_checks.h.

#include <CGAL/Quad_cover/internal/parallel_for.h>

#include <CGAL/number_utils.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Quad_cover {
namespace internal {

using Vec3 = Eigen::Vector3d;

template <class P>
Vec3 to_vec3(const P& p)
{ return Vec3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())); }

/// wraps an angle to (−π, π].
inline double wrap_angle(double a)
{
  const double two_pi = 2 * CGAL_PI;
  a = std::fmod(a, two_pi);
  if(a <= -CGAL_PI) a += two_pi;
  else if(a > CGAL_PI) a -= two_pi;
  return a;
}

/// The frame of a face (DESIGN §1): unit normal n, reference tangent e (direction of the face's
/// own halfedge `halfedge(f, g)`), b = J e = n × e; plus the face's corners in the order
/// source(h), target(h), target(next(h)) and its area.
struct Face_basis
{
  Vec3 n, e, b;
  std::array<Vec3, 3> p;
  double area = 0;

  double angle_of(const Vec3& d) const { return std::atan2(d.dot(b), d.dot(e)); }
  Vec3 project(const Vec3& d) const { return d - d.dot(n) * n; }
  Vec3 rotate(const Vec3& d) const { return n.cross(d); } // J, +90° about n
};

/// The basis of the triangle (p0, p1, p2), with e along p0 → p1.
inline Face_basis triangle_basis(const Vec3& p0, const Vec3& p1, const Vec3& p2)
{
  Face_basis B;
  B.p = {p0, p1, p2};
  const Vec3 c = (p1 - p0).cross(p2 - p0);
  const double len = c.stableNorm(); // no underflow on tiny faces
  B.area = 0.5 * len;
  B.n = c / len;
  B.e = (p1 - p0) / (p1 - p0).stableNorm();
  B.b = B.n.cross(B.e);
  return B;
}

template <class TM, class VPM>
Face_basis face_basis(typename boost::graph_traits<TM>::face_descriptor f, const TM& tm, const VPM& vpm)
{
  const auto h = halfedge(f, tm);
  return triangle_basis(to_vec3(get(vpm, source(h, tm))), to_vec3(get(vpm, target(h, tm))),
                    to_vec3(get(vpm, target(next(h, tm), tm))));
}

/// The basis of every face, by face index, computed on the machine's cores (each face by one
/// call, so the result does not depend on the thread count).
template <class TM, class VPM, class FIM>
std::vector<Face_basis> face_bases(const TM& tm, const VPM& vpm, const FIM& fim)
{
  std::vector<Face_basis> basis(num_faces(tm));
  const std::vector<typename boost::graph_traits<TM>::face_descriptor> all(faces(tm).begin(), faces(tm).end());
  parallel_for(all.size(), 4096, [&](std::size_t first, std::size_t last, std::size_t) {
    for(std::size_t i = first; i < last; ++i) basis[get(fim, all[i])] = face_basis(all[i], tm, vpm);
  });
  return basis;
}

/// The gradient of the linear interpolant of (f0, f1, f2) on the corners of `B`:
/// ∇f = Σ_i f_i (n × e_i) / (2A), e_i the edge opposite corner i, counter-clockwise.
inline Vec3 gradient(const Face_basis& B, const std::array<double, 3>& f)
{
  Vec3 g = Vec3::Zero();
  for(int i = 0; i < 3; ++i)
    g += f[i] * B.n.cross(B.p[(i + 2) % 3] - B.p[(i + 1) % 3]);
  return g / (2 * B.area);
}

/// Transport angle κ_ij across the edge of `h`, from face(h) = i to face(opposite(h)) = j:
/// angle of the edge vector in j's basis minus its angle in i's basis, wrapped to (−π, π].
/// It is evaluated once per edge, on the halfedge of smaller index, and negated for the other
/// one, so that κ_ji = −κ_ij exactly (κ = ±π is common: when both faces take the shared edge
/// as reference direction). `basis_of(f)` returns the Face_basis of face f. (Not
/// `halfedge(edge(h))`: on Surface_mesh that gives back h itself.)
template <class TM, class VPM, class HIM, class BasisOf>
double transport_angle(typename boost::graph_traits<TM>::halfedge_descriptor h, const TM& tm, const VPM& vpm,
                       const HIM& him, const BasisOf& basis_of)
{
  const auto o = opposite(h, tm);
  const auto c = get(him, h) < get(him, o) ? h : o;
  const Vec3 d = to_vec3(get(vpm, target(c, tm))) - to_vec3(get(vpm, source(c, tm)));
  const double kappa = wrap_angle(basis_of(face(opposite(c, tm), tm)).angle_of(d) - basis_of(face(c, tm)).angle_of(d));
  return c == h ? kappa : -kappa;
}

/// The angle of the corner of face(h) at target(h).
template <class TM, class VPM>
double corner_angle(typename boost::graph_traits<TM>::halfedge_descriptor h, const TM& tm, const VPM& vpm)
{
  const Vec3 v = to_vec3(get(vpm, target(h, tm)));
  const Vec3 a = to_vec3(get(vpm, source(h, tm))) - v;
  const Vec3 b = to_vec3(get(vpm, target(next(h, tm), tm))) - v;
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

} // namespace internal
} // namespace Quad_cover
} // namespace CGAL

#endif
