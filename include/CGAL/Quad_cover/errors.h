// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_ERRORS_H
#define CGAL_QUAD_COVER_ERRORS_H

#include <stdexcept>
#include <string>

namespace CGAL {
namespace Quad_cover {

/// \ingroup PkgQuadCoverErrors
/// Thrown when the input (mesh, frame field, matchings, file, option) cannot be used.
/// The message names the offending element (face, vertex, edge, line) by its index.
/// The caller's mesh and property maps are left unchanged when it is thrown.
class Invalid_input : public std::runtime_error
{
public:
  /// constructs the error with its message; `repairable`: the fault is one that
  /// `repair_polygon_soup_into_triangle_mesh()` removes (a non-triangle, degenerate or
  /// repeated face, a non-manifold or inconsistently oriented element, a duplicate vertex).
  explicit Invalid_input(const std::string& what, bool repairable = false)
    : std::runtime_error(what), repairable_(repairable) {}
  /// whether `repair_polygon_soup_into_triangle_mesh()` would remove the fault.
  bool repairable() const { return repairable_; }

private:
  bool repairable_;
};

/// \ingroup PkgQuadCoverErrors
/// Thrown when a floating-point computation does not give a usable result
/// (a non-finite value, an index that is not close to an integer, a failed factorization).
/// The caller's property maps are left unchanged when it is thrown.
class Numerical_failure : public std::runtime_error
{
public:
  /// constructs the error with its message.
  explicit Numerical_failure(const std::string& what) : std::runtime_error(what) {}
};

} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_ERRORS_H
