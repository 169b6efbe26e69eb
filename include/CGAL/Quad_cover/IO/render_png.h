// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_IO_RENDER_PNG_H
#define CGAL_QUAD_COVER_IO_RENDER_PNG_H

/// \file IO/render_png.h
/// A PNG picture of the surface with a texture in (u, v): linear on triangles, bilinear on the
/// degenerate quads (paper figs. 1, 7 and 10). Needs libpng (link `PNG::PNG`).

#include <CGAL/Quad_cover/errors.h>
#include <CGAL/Quad_cover/evaluate.h>
#include <CGAL/Quad_cover/parameters.h>
#include <CGAL/Quad_cover/internal/mesh_checks.h>
#include <CGAL/Quad_cover/internal/output_faces.h>
#include <CGAL/Quad_cover/internal/png_image.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Quad_cover {

/// \ingroup PkgQuadCoverIO
/// The texture of `render_png()` (named parameter `parameters::texture_pattern()`), a function
/// of `(u, v)` with period 1 or 2 in each.
enum class Texture_pattern
{
  checker_grid, ///< checker of the unit cells `[i, i+1] × [j, j+1]` (two tones) with the integer grid lines drawn over it
  checker,      ///< the checker alone
  grid          ///< the integer grid lines `u ∈ Z`, `v ∈ Z` on white
};

/// \ingroup PkgQuadCoverIO
/// What `render_png()` did.
struct Render_report
{
  int width = 0;                        ///< the image width in pixels
  int height = 0;                       ///< the image height in pixels
  std::array<double, 3> view{{0, 0, 0}}; ///< the unit direction from the surface towards the viewer
  std::size_t covered_pixels = 0;       ///< pixels showing the surface
  std::size_t marks = 0;                ///< singularities marked (drawn or hidden behind the surface)
  std::size_t visible_marks = 0;        ///< of these, the ones drawn (not hidden behind the surface)
  double seconds = 0;                   ///< time of the rasterization, shading and encoding
};

namespace internal {

inline std::array<double, 3> normalized(const std::array<double, 3>& a)
{
  const double n = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  return {{a[0] / n, a[1] / n, a[2] / n}};
}
inline std::array<double, 3> cross(const std::array<double, 3>& a, const std::array<double, 3>& b)
{ return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}}; }
inline double dot(const std::array<double, 3>& a, const std::array<double, 3>& b)
{ return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// The texture value at (u, v): 0 = grid line, 1 = dark cell, 2 = light cell. `line_u`, `line_v`
// are the half widths of the lines u ∈ Z, v ∈ Z in parameter units.
inline int texture_class(Texture_pattern pattern, double u, double v, double line_u, double line_v)
{
  const double fu = u - std::floor(u), fv = v - std::floor(v);
  if(pattern != Texture_pattern::checker && ((std::min)(fu, 1 - fu) < line_u || (std::min)(fv, 1 - fv) < line_v)) return 0;
  if(pattern == Texture_pattern::grid) return 2;
  return ((long long)std::floor(u) + (long long)std::floor(v)) % 2 == 0 ? 2 : 1;
}

// The options of render_png(), checked: the image size, the samples per pixel side, the texture
// and what is drawn over it.
struct Render_options
{
  std::array<int, 2> size{{800, 600}};
  int ss = 2; // samples per pixel side
  Texture_pattern pattern = Texture_pattern::checker_grid;
  bool marks = false;
  bool edges = false;
};

template <class NamedParameters>
Render_options render_options(const NamedParameters& np, const char* who)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  Render_options o;
  o.size = choose_parameter(get_parameter(np, internal_np::image_size), std::array<int, 2>{{800, 600}});
  const bool ss_given = !CGAL::parameters::is_default_parameter<NamedParameters, internal_np::supersampling_t>::value;
  o.ss = choose_parameter(get_parameter(np, internal_np::supersampling), 2);
  o.pattern = choose_parameter(get_parameter(np, internal_np::texture_pattern), Texture_pattern::checker_grid);
  o.marks = choose_parameter(get_parameter(np, internal_np::mark_singularities), false);
  o.edges = choose_parameter(get_parameter(np, internal_np::draw_edges), false);
  const std::array<int, 2>& size = o.size;
  if(size[0] < 1 || size[1] < 1 || size[0] > 16384 || size[1] > 16384)
    throw Invalid_input(std::string(who) + ": the image size must be 1 to 16384 pixels in each direction, not " +
                        std::to_string(size[0]) + " x " + std::to_string(size[1]));
  if(o.ss < 1 || o.ss > 4) throw Invalid_input(std::string(who) + ": the supersampling factor must be 1 to 4, not " + std::to_string(o.ss));
  // At most 2^27 samples (about 3.5 GiB of buffers): the default supersampling is lowered to fit.
  const double max_samples = double(1 << 27);
  if(!ss_given && double(size[0]) * size[1] * o.ss * o.ss > max_samples) o.ss = 1;
  if(double(size[0]) * size[1] * o.ss * o.ss > max_samples)
    throw Invalid_input(std::string(who) + ": " + std::to_string(size[0]) + " x " + std::to_string(size[1]) + " pixels with " +
                        std::to_string(o.ss) + " x " + std::to_string(o.ss) + " samples each exceed 2^27 samples; lower the size or the supersampling");
  return o;
}

// The orthographic view: the unit direction `eye` towards the viewer, the screen basis `right`,
// `up`, and the fit of the projected surface into the `W × H` samples.
struct Render_view
{
  std::array<double, 3> eye{{0, 0, 0}}, right{{0, 0, 0}}, up{{0, 0, 0}};
  int W = 0, H = 0;
  double extent = 0; // the larger side of the projected surface, in model units
  double scale = 1, cx = 0, cy = 0;

  // (x, y) in samples, y downwards; the depth -eye·p, smaller in front
  Point3d project(const Point3d& p) const
  {
    return {{0.5 * W + scale * (dot(p, right) - cx), 0.5 * H - scale * (dot(p, up) - cy), -dot(p, eye)}};
  }
};

// The bounding box {lo, hi} of the vertices that belong to a face (isolated ones are not drawn).
template <class PolygonMesh, class VertexPointMap>
std::array<Point3d, 2> drawn_bounding_box(const PolygonMesh& pm, const VertexPointMap& vpm, const char* who)
{
  Point3d lo{{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), std::numeric_limits<double>::max()}};
  Point3d hi{{-lo[0], -lo[1], -lo[2]}};
  for(auto v : vertices(pm))
  {
    if(is_isolated(v, pm)) continue; // belongs to no face: not drawn
    const Point3d p = point_at(vpm, v);
    if(!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw Invalid_input(std::string(who) + ": a vertex has a coordinate that is not finite");
    for(int c = 0; c < 3; ++c) { lo[c] = (std::min)(lo[c], p[c]); hi[c] = (std::max)(hi[c], p[c]); }
  }
  return {{lo, hi}};
}

// The view direction and the screen basis.
template <class NamedParameters>
void choose_view_direction(Render_view& view, const std::array<Point3d, 2>& box, const NamedParameters& np, const char* who)
{
  const Point3d& lo = box[0];
  const Point3d& hi = box[1];
  // Without a view direction: from the side of the shortest extent `a` (z on ties), tilted.
  const bool automatic_view = CGAL::parameters::is_default_parameter<NamedParameters, internal_np::view_direction_t>::value;
  int a = 2;
  for(int c : {0, 1}) if(hi[c] - lo[c] < hi[a] - lo[a] - 1e-9 * (hi[a] - lo[a])) a = c;
  std::array<double, 3> eye{{0, 0, 0}}, up_hint{{0, 0, 0}};
  if(automatic_view)
  {
    eye[a] = 1.0; eye[(a + 2) % 3] = 0.5; eye[(a + 1) % 3] = -0.45;
    up_hint[a] = 1; // the axis seen from appears vertical
  }
  else
  {
    eye = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::view_direction),
                                             std::array<double, 3>{{0, 0, 1}});
    up_hint = {{0, 0, 1}};
  }
  const double eye_norm = std::sqrt(dot(eye, eye));
  if(!std::isfinite(eye_norm) || !(eye_norm > 0)) throw Invalid_input(std::string(who) + ": the view direction must be a non-zero finite vector");
  view.eye = normalized(eye);
  // Screen basis: `right` horizontal, `up` the projection of `up_hint` (y when looking along z).
  if(!automatic_view && std::abs(view.eye[2]) > 0.9) up_hint = {{0, 1, 0}};
  view.right = normalized(cross(up_hint, view.eye));
  view.up = cross(view.eye, view.right);
}

// Fit the projected surface into the image with a margin.
template <class PolygonMesh, class VertexPointMap>
void fit_view(Render_view& view, const PolygonMesh& pm, const VertexPointMap& vpm, const Render_options& options)
{
  const int W = options.size[0] * options.ss, H = options.size[1] * options.ss;
  double xmin = std::numeric_limits<double>::max(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  for(auto v : vertices(pm))
  {
    if(is_isolated(v, pm)) continue;
    const Point3d p = point_at(vpm, v);
    const double x = dot(p, view.right), y = dot(p, view.up);
    xmin = (std::min)(xmin, x); xmax = (std::max)(xmax, x); ymin = (std::min)(ymin, y); ymax = (std::max)(ymax, y);
  }
  view.W = W;
  view.H = H;
  view.extent = (std::max)({xmax - xmin, ymax - ymin, 1e-300});
  view.scale = 0.92 * (std::min)(W / (std::max)(xmax - xmin, view.extent * 1e-6), H / (std::max)(ymax - ymin, view.extent * 1e-6));
  view.cx = 0.5 * (xmin + xmax);
  view.cy = 0.5 * (ymin + ymax);
}

// Bounding box, and the view.
template <class PolygonMesh, class VertexPointMap, class NamedParameters>
Render_view render_view(const PolygonMesh& pm, const VertexPointMap& vpm, const NamedParameters& np, const Render_options& options,
                        const char* who)
{
  Render_view view;
  choose_view_direction(view, drawn_bounding_box(pm, vpm, who), np, who);
  fit_view(view, pm, vpm, options);
  return view;
}

// Pass 1, over the faces: depth buffer of (depth, face, two barycentric coordinates), and per
// face (numbered in the order of `faces()`) its shade, grid line half widths (2 per face) and,
// with edges drawn, edge heights (3 per face, in samples).
template <class FaceDescriptor>
struct Sample_buffer
{
  static constexpr std::uint32_t no_face = std::uint32_t(-1);
  std::vector<float> depth;
  std::vector<std::uint32_t> face_of;
  std::vector<std::array<float, 2>> bary;
  std::vector<FaceDescriptor> face_list;
  std::vector<float> shade, line_width, edge_height;
};

// Grid lines about one output pixel wide: half widths in parameter units from the face's
// screen-space gradients of u and v (for a quad, of the linear map on (p, a_k, a_{k+1}) with
// p at the middle of q_k and q_{k+1}), at most 0.2 units.
template <class PolygonMesh, class UVMap>
void push_grid_line_widths(std::vector<float>& line_width, const PolygonMesh& pm, const UVMap& uv, const Face_triangle<PolygonMesh>& t,
                           const std::array<Point3d, 3>& S, double area, int ss)
{
  Point2d T[3] = {uv_at(uv, t.corner[0]), uv_at(uv, t.corner[1]), uv_at(uv, t.corner[2])};
  if(t.is_quad())
  {
    const Point2d D = uv_at(uv, prev(t.quad_inner, pm));
    T[0] = {{0.5 * (T[0][0] + D[0]), 0.5 * (T[0][1] + D[1])}};
  }
  for(int c = 0; c < 2; ++c)
  {
    double w = 0.2;
    if(std::abs(area) > 1e-12)
    {
      const double gx = ((T[1][c] - T[0][c]) * (S[2][1] - S[0][1]) - (T[2][c] - T[0][c]) * (S[1][1] - S[0][1])) / area;
      const double gy = ((T[2][c] - T[0][c]) * (S[1][0] - S[0][0]) - (T[1][c] - T[0][c]) * (S[2][0] - S[0][0])) / area;
      w = (std::min)(0.2, 0.6 * ss * std::sqrt(gx * gx + gy * gy));
    }
    line_width.push_back(float(w));
  }
}

// The distance from vertex i to the opposite edge, so that b_i · h_i is the distance to that edge.
inline void push_edge_heights(std::vector<float>& edge_height, const std::array<Point3d, 3>& S, double area)
{
  for(int i = 0; i < 3; ++i)
  {
    const Point3d& A = S[(i + 1) % 3];
    const Point3d& B = S[(i + 2) % 3];
    const double len = std::hypot(B[0] - A[0], B[1] - A[1]);
    edge_height.push_back(len > 0 ? float(std::abs(area) / len) : 0.f);
  }
}

// The samples of the screen triangle `S` (of twice the signed area `area`) nearer than what the
// buffer holds become face `id`'s.
template <class FaceDescriptor>
void rasterize_triangle(Sample_buffer<FaceDescriptor>& buffer, const std::array<Point3d, 3>& S, double area, std::uint32_t id, int W, int H)
{
  const int x0 = (std::max)(0, int(std::floor((std::min)({S[0][0], S[1][0], S[2][0]}))));
  const int x1 = (std::min)(W - 1, int(std::ceil((std::max)({S[0][0], S[1][0], S[2][0]}))));
  const int y0 = (std::max)(0, int(std::floor((std::min)({S[0][1], S[1][1], S[2][1]}))));
  const int y1 = (std::min)(H - 1, int(std::ceil((std::max)({S[0][1], S[1][1], S[2][1]}))));
  const double inv = 1 / area;
  for(int y = y0; y <= y1; ++y)
    for(int x = x0; x <= x1; ++x)
    {
      const double px = x + 0.5, py = y + 0.5;
      // barycentric coordinates from the edge functions
      const double b0 = ((S[1][0] - px) * (S[2][1] - py) - (S[2][0] - px) * (S[1][1] - py)) * inv;
      const double b1 = ((S[2][0] - px) * (S[0][1] - py) - (S[0][0] - px) * (S[2][1] - py)) * inv;
      const double b2 = 1 - b0 - b1;
      const double eps = -1e-9;
      if(b0 < eps || b1 < eps || b2 < eps) continue;
      const float z = float(b0 * S[0][2] + b1 * S[1][2] + b2 * S[2][2]);
      const std::size_t k = std::size_t(y) * std::size_t(W) + std::size_t(x);
      if(z < buffer.depth[k])
      {
        buffer.depth[k] = z;
        buffer.face_of[k] = id;
        buffer.bary[k] = {{float(b0), float(b1)}};
      }
    }
}

template <class PolygonMesh, class UVMap, class VertexPointMap>
Sample_buffer<typename boost::graph_traits<PolygonMesh>::face_descriptor>
rasterize_faces(const PolygonMesh& pm, const UVMap& uv, const VertexPointMap& vpm, const Render_view& view, const Render_options& options,
                const char* who)
{
  const std::size_t npix = std::size_t(view.W) * std::size_t(view.H);
  Sample_buffer<typename boost::graph_traits<PolygonMesh>::face_descriptor> buffer;
  buffer.depth.assign(npix, std::numeric_limits<float>::infinity());
  buffer.face_of.assign(npix, buffer.no_face);
  buffer.bary.resize(npix);
  buffer.face_list.reserve(num_faces(pm));
  buffer.shade.reserve(num_faces(pm));
  std::size_t number = 0;
  for(auto f : faces(pm))
  {
    const auto t = face_triangle(pm, f, number++, who);
    std::array<Point3d, 3> P, S;
    for(int i = 0; i < 3; ++i) { P[i] = point_at(vpm, target(t.corner[i], pm)); S[i] = view.project(P[i]); }
    const std::array<double, 3> n = cross({{P[1][0] - P[0][0], P[1][1] - P[0][1], P[1][2] - P[0][2]}},
                                          {{P[2][0] - P[0][0], P[2][1] - P[0][1], P[2][2] - P[0][2]}});
    const double nn = std::sqrt(dot(n, n));
    const std::uint32_t id = std::uint32_t(buffer.face_list.size());
    buffer.face_list.push_back(f);
    buffer.shade.push_back(nn > 0 ? float(0.22 + 0.78 * std::abs(dot(n, view.eye)) / nn) : 0.22f);
    const double area = (S[1][0] - S[0][0]) * (S[2][1] - S[0][1]) - (S[2][0] - S[0][0]) * (S[1][1] - S[0][1]);
    push_grid_line_widths(buffer.line_width, pm, uv, t, S, area, options.ss);
    if(options.edges) push_edge_heights(buffer.edge_height, S, area);
    if(!(std::abs(area) > 1e-12)) continue; // seen edge-on
    rasterize_triangle(buffer, S, area, id, view.W, view.H);
  }
  return buffer;
}

// Pass 2, over the samples: texture (eq. of evaluate_uv(): linear or bilinear) and shading, as
// RGB floats per sample.
template <class PolygonMesh, class UVMap, class FaceDescriptor>
std::vector<float> shade_samples(const PolygonMesh& pm, const UVMap& uv, const Sample_buffer<FaceDescriptor>& buffer,
                                 const Render_options& options)
{
  const double tone[4][3] = {{40, 60, 140}, {230, 120, 60}, {250, 245, 235}, {25, 25, 25}}; // line, dark cell, light cell, mesh edge
  const std::size_t npix = buffer.face_of.size();
  std::vector<float> big(npix * 3, 255.f);
  for(std::size_t k = 0; k < npix; ++k)
  {
    const std::uint32_t f = buffer.face_of[k];
    if(f == buffer.no_face) continue;
    const double b0 = std::clamp(double(buffer.bary[k][0]), 0.0, 1.0), b1 = std::clamp(double(buffer.bary[k][1]), 0.0, 1.0);
    const std::array<double, 2> t = evaluate_uv(pm, uv, buffer.face_list[f], {{b0, b1, (std::max)(0.0, 1 - b0 - b1)}});
    int c = texture_class(options.pattern, t[0], t[1], buffer.line_width[2 * f], buffer.line_width[2 * f + 1]);
    if(options.edges)
    {
      const float* e = &buffer.edge_height[3 * std::size_t(f)];
      const double d = (std::min)({b0 * e[0], b1 * e[1], (std::max)(0.0, 1 - b0 - b1) * e[2]});
      if(d < 0.5 * options.ss) c = 3;
    }
    for(int i = 0; i < 3; ++i) big[3 * k + i] = float(tone[c][i] * buffer.shade[f]);
  }
  return big;
}

// Singularities as dots, where not hidden (the depth test with a tolerance of 1 % of the size).
template <class PolygonMesh, class UVMap, class NamedParameters>
void draw_singularity_marks(std::vector<float>& big, Render_report& report, const PolygonMesh& pm, const UVMap& uv, const NamedParameters& np,
                            const Render_view& view, const std::vector<float>& depth)
{
  const int W = view.W, H = view.H;
  const double tolerance = 0.01 * view.extent; // depths are in model units (x and y in samples)
  const int radius = (std::max)(2, (std::min)(W, H) / 110);
  for(const Map_singularity& s : map_singularities(pm, uv, np))
  {
    ++report.marks;
    const Point3d q = view.project(s.point);
    const int qx = int(std::floor(q[0])), qy = int(std::floor(q[1]));
    if(qx < 0 || qy < 0 || qx >= W || qy >= H) continue;
    // visible if nothing in a small window is clearly in front of it
    const float front = depth[std::size_t(qy) * std::size_t(W) + std::size_t(qx)];
    if(std::isfinite(front) && front < q[2] - tolerance) continue;
    ++report.visible_marks;
    const double colour[3] = {s.quarter_index < 0 ? 30.0 : 220.0, s.quarter_index < 0 ? 90.0 : (s.quarter_index % 4 == 0 ? 20.0 : 150.0),
                              s.quarter_index < 0 ? 230.0 : 20.0};
    for(int y = (std::max)(0, qy - radius); y <= (std::min)(H - 1, qy + radius); ++y)
      for(int x = (std::max)(0, qx - radius); x <= (std::min)(W - 1, qx + radius); ++x)
      {
        const int d2 = (x - qx) * (x - qx) + (y - qy) * (y - qy);
        if(d2 > radius * radius) continue;
        const bool rim = d2 > (radius - (std::max)(1, radius / 4)) * (radius - (std::max)(1, radius / 4));
        for(int i = 0; i < 3; ++i) big[3 * (std::size_t(y) * std::size_t(W) + std::size_t(x)) + i] = rim ? 0.f : float(colour[i]);
      }
  }
}

// Box filter down to the image size; counts the pixels whose first sample shows the surface.
template <class FaceDescriptor>
Rgb_image box_filter(const std::vector<float>& big, const Sample_buffer<FaceDescriptor>& buffer, const Render_options& options,
                     std::size_t& covered_pixels)
{
  const std::array<int, 2>& size = options.size;
  const int ss = options.ss, W = size[0] * ss;
  Rgb_image image(size[0], size[1]);
  for(int y = 0; y < size[1]; ++y)
    for(int x = 0; x < size[0]; ++x)
    {
      double sum[3] = {0, 0, 0};
      for(int j = 0; j < ss; ++j)
        for(int i = 0; i < ss; ++i)
        {
          const std::size_t k = std::size_t(y * ss + j) * std::size_t(W) + std::size_t(x * ss + i);
          covered_pixels += buffer.face_of[k] != buffer.no_face && i == 0 && j == 0;
          for(int c = 0; c < 3; ++c) sum[c] += big[3 * k + c];
        }
      std::uint8_t* p = image.at(x, y);
      for(int c = 0; c < 3; ++c) p[c] = std::uint8_t(std::lround(std::clamp(sum[c] / (ss * ss), 0.0, 255.0)));
    }
  return image;
}

} // namespace internal

/// \ingroup PkgQuadCoverIO
/// Renders `pm` with a texture in its map `(u, v)` into the PNG file `path`: an orthographic,
/// z-buffered view with flat two-sided Lambert shading. The texture coordinate of every pixel
/// is `evaluate_uv()` at the pixel's barycentric coordinates, so the map is linear on the
/// triangles and bilinear on the degenerate quads of the stars (each quad is rasterized as the
/// triangle `(p, a_k, a_{k+1})` it covers); a viewer that splits a quad into two triangles would
/// instead lose the vortex of index +1 (paper fig. 7). The cost is O(faces + pixels): one pass
/// over the faces into a depth buffer of face and barycentric coordinates, then one evaluation
/// per pixel sample. The image is written through Boost.GIL's PNG writer (libpng).
///
/// Without `parameters::view_direction()` the view is chosen from the bounding box: from the
/// side of its shortest extent (z on ties), tilted by about 35° towards the other two axes, so
/// that the pole of a sphere and the top of a height graph are seen obliquely.
///
/// \tparam PolygonMesh a model of `FaceListGraph` and `HalfedgeListGraph` (triangles and the
///         degenerate quads of `parameterize_with_quad_stars()`)
/// \tparam UVMap a `ReadablePropertyMap` from halfedges to a 2D point, as for `evaluate_uv()`
/// \param path the PNG file; written completely or not at all
/// \param pm the mesh
/// \param uv the corner texture coordinates of every face
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `pm`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `vertex_descriptor` as key and
///                    `Kernel::Point_3` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, pm)`}
///     \cgalParamExtra{a point that is not finite is refused (`Invalid_input`)}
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
///     \cgalParamDescription{the width and height of the image, in pixels}
///     \cgalParamType{`std::array<int, 2>`, each 1 to 16384}
///     \cgalParamDefault{800 × 600}
///     \cgalParamExtra{a size out of 1..16384 is refused (`Invalid_input`)}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::view_direction}
///     \cgalParamDescription{the direction from the surface towards the viewer (the projection is
///                           orthographic)}
///     \cgalParamType{`std::array<double, 3>`, non-zero and finite}
///     \cgalParamDefault{chosen from the bounding box, as above}
///     \cgalParamExtra{a zero or non-finite direction is refused (`Invalid_input`)}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::texture_pattern}
///     \cgalParamDescription{the texture drawn in `(u, v)`}
///     \cgalParamType{`Texture_pattern`}
///     \cgalParamDefault{`Texture_pattern::checker_grid`}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::supersampling}
///     \cgalParamDescription{the samples per pixel and direction, averaged per pixel}
///     \cgalParamType{`int`, 1 to 4}
///     \cgalParamDefault{2, lowered to 1 when the image would need more than 2<sup>27</sup>
///                       samples}
///     \cgalParamExtra{a factor out of 1..4, or more than 2<sup>27</sup> samples in all, is refused
///                     (`Invalid_input`)}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::mark_singularities}
///     \cgalParamDescription{whether every singularity of the map, read off its texture angles as in
///                           `write_texture_svg()`, is drawn as a dot: red for a positive integral
///                           index, orange for a positive fractional one, blue for a negative one}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`false`}
///   \cgalParamNEnd
///   \cgalParamNBegin{Quad_cover::parameters::draw_edges}
///     \cgalParamDescription{whether the mesh edges are drawn as dark lines about one pixel wide; a
///                           quad's edges are those of the triangle it covers, its zero-length inner
///                           edge excepted}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`false`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the report
/// \throws Invalid_input for a named parameter out of range (see above), a point that is not
///         finite, an empty mesh, a face that is neither a triangle nor a degenerate quad of a
///         star, a texture coordinate that is not finite, or a file that cannot be written
template <class PolygonMesh, class UVMap, class NamedParameters = CGAL::parameters::Default_named_parameters>
Render_report render_png(const std::string& path, const PolygonMesh& pm, const UVMap& uv,
                         const NamedParameters& np = CGAL::parameters::default_values())
{
  const auto start = std::chrono::steady_clock::now();
  const char* who = "render_png()";
  const internal::Render_options options = internal::render_options(np, who);
  if(num_faces(pm) == 0) throw Invalid_input(std::string(who) + ": the mesh has no faces");
  internal::check_faces_and_uv(pm, uv, who);
  const auto vpm = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                                      get_const_property_map(CGAL::vertex_point, pm));

  const internal::Render_view view = internal::render_view(pm, vpm, np, options, who);
  const auto samples = internal::rasterize_faces(pm, uv, vpm, view, options, who);
  std::vector<float> big = internal::shade_samples(pm, uv, samples, options);
  Render_report report;
  if(options.marks) internal::draw_singularity_marks(big, report, pm, uv, np, view, samples.depth);
  internal::Rgb_image image = internal::box_filter(big, samples, options, report.covered_pixels);
  internal::write_png(path, image, who);
  report.width = options.size[0];
  report.height = options.size[1];
  report.view = view.eye;
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_IO_RENDER_PNG_H
