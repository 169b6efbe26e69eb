// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_H
#define CGAL_QUAD_COVER_H

/// \file Quad_cover.h
/// Umbrella header: includes every public header of the package. The PNG writers
/// (`write_tessellated_obj()`, `render_png()`) are included where libpng's header is found;
/// a program that calls them links the CMake target `CGAL::Quad_cover_png`.

#include <CGAL/Quad_cover/errors.h>
#include <CGAL/Quad_cover/parameters.h>
#include <CGAL/Quad_cover/features.h>
#include <CGAL/Quad_cover/frame_field.h>
#include <CGAL/Quad_cover/gradient_frame_field.h>
#include <CGAL/Quad_cover/curvature_frame_field.h>
#include <CGAL/Quad_cover/smooth_frame_field.h>
#include <CGAL/Quad_cover/geodesic_frame_field.h>
#include <CGAL/Quad_cover/period_jumps.h>
#include <CGAL/Quad_cover/singularities.h>
#include <CGAL/Quad_cover/cut_graph.h>
#include <CGAL/Quad_cover/parameterize.h>
#include <CGAL/Quad_cover/quad_star_checks.h>
#include <CGAL/Quad_cover/quad_star_report.h>
#include <CGAL/Quad_cover/positive_index_stars.h>
#include <CGAL/Quad_cover/evaluate.h>
#include <CGAL/Quad_cover/extract_quad_mesh.h>
#include <CGAL/Quad_cover/reference_surfaces.h>
#include <CGAL/Quad_cover/mesh_repair.h>
#include <CGAL/Quad_cover/IO/frame_field_file.h>
#include <CGAL/Quad_cover/IO/read_triangle_mesh.h>
#include <CGAL/Quad_cover/IO/write_obj.h>
#include <CGAL/Quad_cover/IO/write_texture_svg.h>
#if __has_include(<png.h>)
#include <CGAL/Quad_cover/IO/write_tessellated_obj.h>
#include <CGAL/Quad_cover/IO/render_png.h>
#endif

#endif // CGAL_QUAD_COVER_H
