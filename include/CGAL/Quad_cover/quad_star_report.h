// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_QUAD_STAR_REPORT_H
#define CGAL_QUAD_COVER_QUAD_STAR_REPORT_H

/// \file quad_star_report.h
/// What `parameterize_with_quad_stars()` reports: the stars it built and the solve around them.

#include <CGAL/Quad_cover/cut_graph.h>
#include <CGAL/Quad_cover/parameterize.h>
#include <CGAL/Quad_cover/quad_star_checks.h>

#include <array>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Quad_cover {

/// \ingroup PkgQuadCoverParameterization
/// One vertex of positive integral index and the degenerate quad star that replaced it.
struct Quad_star
{
  std::size_t vertex = 0;  ///< the centre `p`: its position in the input's `vertices()` range
  int index = 0;           ///< `ind(p)`, in 1, 2, …
  std::size_t valence = 0; ///< the number of quads `Q_k` (the valence of `p`, after refinement)
  /// The transition accumulated once around the star, `x ↦ J^r x + period`, is the monodromy of
  /// the map around `p`: `r` is 0 for an integral index, and `period` is the vortex's period
  /// (for the height field of a sphere, `(0, 2πk)`), integral once the gaps are rounded.
  int monodromy_rotation = 0;
  std::array<double, 2> period{{0, 0}}; ///< see `monodromy_rotation`
  /// whether the star was refined first (its ring touched the border, a singular vertex or
  /// another star): its spokes were split at their midpoints, which are the outer corners of
  /// its quads (twice when two centres were neighbours)
  bool refined = false;
};

/// \ingroup PkgQuadCoverParameterization
/// What `parameterize_with_quad_stars()` produced.
template <class VertexDescriptor, class HalfedgeDescriptor>
struct Quad_star_parameterization_report
{
  /// The solve of the cut-open mesh, with its singularities and cut paths expressed on the
  /// input mesh (the stars' centres, spokes and refinement do not occur in them): its
  /// singularities and `stars` together are exactly the input field's, less the cone pairs of
  /// `cancelled_cone_pairs` (`parameters::cone_cancellation_distance()`). `flipped_faces` counts
  /// the output's triangles only (the quads are judged by `check`), and `flipped_face_indices`
  /// gives the input faces they lie in; `flipped_faces_before_stiffening` counts the triangles
  /// of the cut-open mesh; `untangle` counts triangles and quad corners.
  Parameterization_report<VertexDescriptor, HalfedgeDescriptor> parameterization;
  std::vector<Quad_star> stars; ///< one per resolved vertex, in vertex order
  /// the cut graph of the cut-open mesh: each star's hole is one more boundary loop
  Cut_graph_report cut_graph;
  Quad_star_check_report check; ///< the exact checks of every star in the output
  std::size_t refined_stars = 0;        ///< stars refined before they were cut open
  std::size_t refinement_vertices = 0;  ///< vertices added by the refinement (spoke midpoints)
};

} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_QUAD_STAR_REPORT_H
