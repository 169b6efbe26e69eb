// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_IO_WRITE_TEXTURE_SVG_H
#define CGAL_QUAD_COVER_IO_WRITE_TEXTURE_SVG_H

/// \file IO/write_texture_svg.h
/// An SVG drawing of the texture domain: every face at its corner values `(u, v)` (paper fig. 9).

#include <CGAL/Quad_cover/errors.h>
#include <CGAL/Quad_cover/parameters.h>
#include <CGAL/Quad_cover/internal/output_faces.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Quad_cover {

/// \ingroup PkgQuadCoverIO
/// What `write_texture_svg()` drew.
struct Texture_svg_report
{
  double width = 0;               ///< the drawing's width in SVG user units (pixels)
  double height = 0;              ///< the drawing's height in SVG user units
  std::size_t polygons = 0;       ///< one per face
  std::size_t quads = 0;          ///< of which degenerate quads (shaded)
  std::size_t cut_edges = 0;      ///< halfedges drawn as cut (each side of a seam once)
  std::size_t singularities = 0;  ///< singularities marked
  std::size_t grid_lines = 0;     ///< integer grid lines drawn (every `grid_step`-th)
  double grid_step = 1;           ///< 1, or a larger integer when the domain spans more than 400 units
};

namespace internal {

// The drawing's frame: the box of the corner values with a margin of 2 %, scaled to fit the
// size, `v` upwards; the drawing's width and height go into the report.
struct Svg_frame
{
  double umin = 0, umax = 0, vmin = 0, vmax = 0, scale = 1;
  double X(double u) const { return (u - umin) * scale; }
  double Y(double v) const { return (vmax - v) * scale; }
};

template <class PolygonMesh, class UVMap>
Svg_frame svg_frame(const PolygonMesh& pm, const UVMap& uv, const std::array<int, 2>& size, Texture_svg_report& report)
{
  double umin = std::numeric_limits<double>::max(), umax = -umin, vmin = umin, vmax = -umin;
  for(auto f : faces(pm))
    for(auto h : CGAL::halfedges_around_face(halfedge(f, pm), pm))
    {
      const Point2d t = uv_at(uv, h);
      umin = (std::min)(umin, t[0]); umax = (std::max)(umax, t[0]); vmin = (std::min)(vmin, t[1]); vmax = (std::max)(vmax, t[1]);
    }
  const double span = (std::max)({umax - umin, vmax - vmin, 1e-12});
  umin -= 0.02 * span; umax += 0.02 * span; vmin -= 0.02 * span; vmax += 0.02 * span;
  const double du = (std::max)(umax - umin, 1e-12), dv = (std::max)(vmax - vmin, 1e-12);
  const double scale = (std::min)(size[0] / du, size[1] / dv);
  report.width = du * scale;
  report.height = dv * scale;
  return {umin, umax, vmin, vmax, scale};
}

inline void write_svg_header(std::ostream& out, const Texture_svg_report& report, const std::array<int, 2>& size, std::size_t face_count)
{
  const double line = (std::max)(0.3, (std::min)(1.0, 2000.0 / std::sqrt(double(face_count) + 1) / 40)); // stroke width
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << report.width << "\" height=\"" << report.height
      << "\" viewBox=\"0 0 " << report.width << ' ' << report.height << "\">\n"
      << "<title>QuadCover texture domain</title>\n"
      << "<style>polygon{stroke:#777;stroke-width:" << line << ";stroke-linejoin:round}"
      << " .t{fill:#fff} .q{fill:#aaa} .cut{stroke:#d01010;stroke-width:" << 2.5 * line << "}"
      << " .border{stroke:#000;stroke-width:" << 2 * line << "} .grid{stroke:#1f4fbf;stroke-width:" << line
      << ";stroke-opacity:0.7} .sing{stroke:#000;stroke-width:" << line << "} text{font-family:sans-serif;font-size:"
      << (std::max)(8.0, (std::min)(size[0], size[1]) / 60.0) << "px}</style>\n";
  out << "<rect width=\"" << report.width << "\" height=\"" << report.height << "\" fill=\"#f4f4f4\"/>\n";
}

// Every face as one polygon at its corner values, the quads shaded.
template <class PolygonMesh, class UVMap>
void write_svg_faces(std::ostream& out, const PolygonMesh& pm, const UVMap& uv, const Svg_frame& frame, Texture_svg_report& report)
{
  out << "<g id=\"faces\">\n";
  for(auto f : faces(pm))
  {
    std::size_t degree = 0;
    out << "<polygon points=\"";
    for(auto h : CGAL::halfedges_around_face(halfedge(f, pm), pm))
    {
      const Point2d t = uv_at(uv, h);
      out << (degree++ ? " " : "") << frame.X(t[0]) << ',' << frame.Y(t[1]);
    }
    const bool quad = degree == 4;
    report.quads += quad;
    ++report.polygons;
    out << "\" class=\"" << (quad ? 'q' : 't') << "\"/>\n";
  }
  out << "</g>\n";
}

// The integer grid lines u ∈ Z, v ∈ Z across the drawing.
inline void write_svg_grid(std::ostream& out, const Svg_frame& frame, Texture_svg_report& report)
{
  out << "<g id=\"grid\" class=\"grid\">\n";
  const double range = (std::max)(frame.umax - frame.umin, frame.vmax - frame.vmin);
  // At most about 400 lines per direction, whatever the range (steps and positions in double:
  // the coordinates may exceed any integer type).
  report.grid_step = (std::max)(1.0, std::ceil(range / 400));
  const double s = report.grid_step;
  const double u0 = std::ceil(frame.umin / s), v0 = std::ceil(frame.vmin / s);
  for(double k = 0; k <= 401 && (u0 + k) * s <= frame.umax; ++k, ++report.grid_lines)
    out << "<line x1=\"" << frame.X((u0 + k) * s) << "\" y1=\"0\" x2=\"" << frame.X((u0 + k) * s) << "\" y2=\"" << report.height << "\"/>\n";
  for(double k = 0; k <= 401 && (v0 + k) * s <= frame.vmax; ++k, ++report.grid_lines)
    out << "<line x1=\"0\" y1=\"" << frame.Y((v0 + k) * s) << "\" x2=\"" << report.width << "\" y2=\"" << frame.Y((v0 + k) * s) << "\"/>\n";
  out << "</g>\n";
}

// The cut edges, both images of each, and the border edges.
template <class PolygonMesh, class UVMap>
void write_svg_cut_edges(std::ostream& out, const PolygonMesh& pm, const UVMap& uv, const Svg_frame& frame, Texture_svg_report& report)
{
  out << "<g id=\"cut\">\n";
  for(auto h : halfedges(pm))
  {
    if(is_border(h, pm)) continue;
    const bool border = is_border(opposite(h, pm), pm);
    if(!border && !is_seam(pm, uv, h)) continue;
    report.cut_edges += !border;
    const Point2d a = uv_at(uv, prev(h, pm)), b = uv_at(uv, h);
    out << "<line x1=\"" << frame.X(a[0]) << "\" y1=\"" << frame.Y(a[1]) << "\" x2=\"" << frame.X(b[0]) << "\" y2=\"" << frame.Y(b[1])
        << "\" class=\"" << (border ? "border" : "cut") << "\"/>\n";
  }
  out << "</g>\n";
}

// Each singularity of the map as a dot at each of its images, labelled with its index (a star
// once).
template <class PolygonMesh, class UVMap, class NamedParameters>
void write_svg_singularities(std::ostream& out, const PolygonMesh& pm, const UVMap& uv, const NamedParameters& np, const Svg_frame& frame,
                             const std::array<int, 2>& size, Texture_svg_report& report)
{
  out << "<g id=\"singularities\">\n";
  const double r = (std::max)(3.0, (std::min)(size[0], size[1]) / 150.0);
  for(const Map_singularity& m : map_singularities(pm, uv, np))
  {
    ++report.singularities;
    const char* fill = m.quarter_index < 0 ? "#2050e0" : (m.quarter_index % 4 == 0 ? "#e01010" : "#f0a000");
    const std::string label = index_label(m.quarter_index);
    for(std::size_t i = 0; i < m.uv.size(); ++i)
    {
      out << "<circle cx=\"" << frame.X(m.uv[i][0]) << "\" cy=\"" << frame.Y(m.uv[i][1]) << "\" r=\"" << r << "\" fill=\"" << fill
          << "\" class=\"sing\"/>\n";
      if(i == 0 || !m.star)
        out << "<text x=\"" << frame.X(m.uv[i][0]) + 1.3 * r << "\" y=\"" << frame.Y(m.uv[i][1]) - 1.3 * r << "\">" << label << "</text>\n";
    }
  }
  out << "</g>\n";
}

} // namespace internal

/// \ingroup PkgQuadCoverIO
/// Draws the texture domain of the map into the SVG file `path` (paper fig. 9): every face as
/// one `<polygon>` at its corner values `(u, v)`, as the solve laid it out (each chart in its
/// own place, `v` upwards); the degenerate quads of the stars shaded grey; the cut edges in red,
/// both images of each (a halfedge is a cut edge when the faces on its two sides do not share
/// their corner values, i.e. its transition `J^r x + d` of eq. (1) is not the identity); border
/// edges in black; the integer grid lines `u ∈ Z`, `v ∈ Z` in blue; and, unless
/// `parameters::mark_singularities(false)`, each singularity of the map as a dot labelled with
/// its index, at each of its images.
///
/// The singularities are read off the texture coordinates alone: an interior vertex has index
/// `1 − Σθ / 2π` over the texture angles `θ` of its corners (a cone of index 1/4 has angle 3π/2,
/// a saddle 4π); a quad star has index `1 + Σ_k (π − θ(q_k) − θ(q_{k+1})) / 2π` over the texture
/// angles of its quads at their inner corners, the turning of the inner loop of the `q`'s
/// (index 1 when they lie on one straight segment, the image of the vortex's centre: paper
/// fig. 6). Both are rounded to quarters. Angles are signed, so a fold (a flipped triangle) is
/// counted as such: the vertices around folds get marks of their own, as in the classic map of
/// a sphere with the height field, whose thousands of folds near the poles give as many marks.
///
/// \tparam PolygonMesh a model of `FaceListGraph` and `HalfedgeListGraph`
/// \tparam UVMap a `ReadablePropertyMap` from halfedges to a 2D point, as for `evaluate_uv()`
/// \param path the SVG file; written completely or not at all
/// \param pm the mesh: triangles and the degenerate quads of `parameterize_with_quad_stars()`
/// \param uv the corner texture coordinates of every face
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `pm`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `vertex_descriptor` as key and
///                    `Kernel::Point_3` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, pm)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{a property map associating to each vertex of `pm` a unique index
///                           between `0` and `num_vertices(pm) - 1`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `vertex_descriptor` as key and
///                    `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map}
///   \cgalParamNEnd
///   \cgalParamNBegin{face_index_map}
///     \cgalParamDescription{a property map associating to each face of `pm` a unique index
///                           between `0` and `num_faces(pm) - 1`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `face_descriptor` as key and
///                    `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::image_size}
///     \cgalParamDescription{the largest width and height of the drawing, in SVG user units
///                           (pixels): the texture domain is scaled to fit this box, keeping its
///                           aspect ratio (`Texture_svg_report::width`, `height` give the result)}
///     \cgalParamType{`std::array<int, 2>`, each 1 to 16384}
///     \cgalParamDefault{1000 × 1000}
///     \cgalParamExtra{a size out of 1..16384 is refused (`Invalid_input`)}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::mark_singularities}
///     \cgalParamDescription{whether each singularity of the map is drawn as a dot labelled with its
///                           index, at each of its images}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns what was drawn
/// \throws Invalid_input for an empty mesh, a size outside 1..16384, a face that is neither a
///         triangle nor a degenerate quad of a star, a texture coordinate that is not finite, or
///         a file that cannot be written
template <class PolygonMesh, class UVMap, class NamedParameters = CGAL::parameters::Default_named_parameters>
Texture_svg_report write_texture_svg(const std::string& path, const PolygonMesh& pm, const UVMap& uv,
                                     const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const char* who = "write_texture_svg()";
  const std::array<int, 2> size = choose_parameter(get_parameter(np, internal_np::image_size), std::array<int, 2>{{1000, 1000}});
  const bool marks = choose_parameter(get_parameter(np, internal_np::mark_singularities), true);
  if(size[0] < 1 || size[1] < 1 || size[0] > 16384 || size[1] > 16384)
    throw Invalid_input(std::string(who) + ": the drawing size must be 1 to 16384 in each direction, not " +
                        std::to_string(size[0]) + " x " + std::to_string(size[1]));
  if(num_faces(pm) == 0) throw Invalid_input(std::string(who) + ": the mesh has no faces");
  internal::check_faces_and_uv(pm, uv, who);

  Texture_svg_report report;
  const internal::Svg_frame frame = internal::svg_frame(pm, uv, size, report);
  internal::Output_file file(path, who);
  std::ostream& out = file.stream();
  out.setf(std::ios::fixed);
  out.precision(3);
  internal::write_svg_header(out, report, size, num_faces(pm));
  internal::write_svg_faces(out, pm, uv, frame, report);
  internal::write_svg_grid(out, frame, report);
  internal::write_svg_cut_edges(out, pm, uv, frame, report);
  if(marks) internal::write_svg_singularities(out, pm, uv, np, frame, size, report);
  out << "</svg>\n";
  file.commit();
  return report;
}

} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_IO_WRITE_TEXTURE_SVG_H
