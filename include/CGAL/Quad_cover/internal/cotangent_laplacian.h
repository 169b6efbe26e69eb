// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_INTERNAL_COTANGENT_LAPLACIAN_H
#define CGAL_QUAD_COVER_INTERNAL_COTANGENT_LAPLACIAN_H

// The cotangent Laplacian and the lumped vertex areas of a triangle mesh, for the heat method and
// the smoothing of scalar functions. Assembled straight into compressed storage: column j holds
// j and the neighbours of j, sorted, so no triplet list is built and sorted (on a million-face
// mesh that list costs as much time as the factorization's symbolic analysis).

#include <CGAL/Quad_cover/internal/geometry.h>
#include <CGAL/Quad_cover/internal/sparse_solver.h>

#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <vector>

namespace CGAL {
namespace Quad_cover {
namespace internal {

struct Cotangent_laplacian
{
  /// `L_ij = −½ (cot α_ij + cot β_ij)`, `L_ii = −Σ_j L_ij` (positive semi-definite on a Delaunay
  /// mesh); both triangles stored, rows sorted in every column, the pattern of the vertex
  /// adjacency plus the whole diagonal.
  Sparse_matrix L;
  std::vector<int> diagonal;  ///< per column, the position of its diagonal entry in `L.valuePtr()`
  Eigen::VectorXd mass;       ///< a third of the area of the faces around each vertex (0: isolated)
  double mean_edge = 0;       ///< the mean edge length over the faces' sides

  /// The position of the entry (i, j) in `L.valuePtr()` (it must be in the pattern).
  int position(int i, int j) const
  {
    const int* rows = L.innerIndexPtr();
    return int(std::lower_bound(rows + L.outerIndexPtr()[j], rows + L.outerIndexPtr()[j + 1], i) - rows);
  }
};

/// The Laplacian of the faces' `basis` (per face index; the corners of face `f` in the order
/// `halfedge(f)`: source, target, target of next), the vertices numbered by `vim`.
template <class TM, class VIM, class FIM>
Cotangent_laplacian cotangent_laplacian(const TM& tm, const VIM& vim, const FIM& fim, const std::vector<Face_basis>& basis)
{
  const int nv = int(num_vertices(tm));
  Cotangent_laplacian C;
  C.L.resize(nv, nv);
  int* outer = C.L.outerIndexPtr();
  outer[0] = 0;
  std::vector<int> degree(std::size_t(nv), 0);
  for(auto v : vertices(tm))
    if(halfedge(v, tm) != boost::graph_traits<TM>::null_halfedge())
      for(auto h : CGAL::halfedges_around_target(halfedge(v, tm), tm)) { (void)h; ++degree[std::size_t(get(vim, v))]; }
  for(int j = 0; j < nv; ++j) outer[j + 1] = outer[j] + 1 + degree[std::size_t(j)];
  C.L.resizeNonZeros(outer[nv]);
  int* rows = C.L.innerIndexPtr();
  for(auto v : vertices(tm))
  {
    const int j = int(get(vim, v));
    int* out = rows + outer[j];
    *out++ = j;
    if(halfedge(v, tm) != boost::graph_traits<TM>::null_halfedge())
      for(auto h : CGAL::halfedges_around_target(halfedge(v, tm), tm)) *out++ = int(get(vim, source(h, tm)));
  }
  // sorted, and each neighbour once (two edges may join the same two vertices), compacted
  int written = 0;
  for(int j = 0; j < nv; ++j)
  {
    int* begin = rows + outer[j];
    int* end = rows + outer[j + 1];
    std::sort(begin, end);
    end = std::unique(begin, end);
    outer[j] = written;
    for(int* r = begin; r != end; ++r) rows[written++] = *r;
  }
  outer[nv] = written;
  C.L.resizeNonZeros(written);
  std::fill(C.L.valuePtr(), C.L.valuePtr() + outer[nv], 0.0);
  C.diagonal.resize(std::size_t(nv));
  for(int j = 0; j < nv; ++j) C.diagonal[std::size_t(j)] = C.position(j, j);

  C.mass = Eigen::VectorXd::Zero(nv);
  double* value = C.L.valuePtr();
  double edge_sum = 0;
  for(auto f : faces(tm))
  {
    const std::size_t fi = get(fim, f);
    const auto h = halfedge(f, tm);
    const int c[3] = {int(get(vim, source(h, tm))), int(get(vim, target(h, tm))), int(get(vim, target(next(h, tm), tm)))};
    const Face_basis& B = basis[fi];
    for(int k = 0; k < 3; ++k)
    {
      const Vec3 a = B.p[(k + 1) % 3] - B.p[k], b = B.p[(k + 2) % 3] - B.p[k];
      const double w = 0.5 * a.dot(b) / a.cross(b).norm(); // ½ cot of the corner k
      const int i = c[(k + 1) % 3], j = c[(k + 2) % 3];
      value[C.position(i, j)] -= w;
      value[C.position(j, i)] -= w;
      value[C.diagonal[std::size_t(i)]] += w;
      value[C.diagonal[std::size_t(j)]] += w;
      C.mass[c[k]] += B.area / 3;
      edge_sum += a.norm();
    }
  }
  C.mean_edge = basis.empty() ? 0.0 : edge_sum / (3.0 * double(basis.size()));
  return C;
}

} // namespace internal
} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_INTERNAL_COTANGENT_LAPLACIAN_H
