// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_INTERNAL_PNG_IMAGE_H
#define CGAL_QUAD_COVER_INTERNAL_PNG_IMAGE_H

// An 8-bit RGB image and its PNG encoding through Boost.GIL's PNG I/O (libpng underneath).

#include <CGAL/Quad_cover/errors.h>
#include <CGAL/Quad_cover/internal/output_faces.h>

#include <boost/gil.hpp>
#include <boost/gil/extension/io/png.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Quad_cover {
namespace internal {

struct Rgb_image
{
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb; // row-major, top row first
  Rgb_image(int w, int h, std::uint8_t fill = 255) : width(w), height(h), rgb(std::size_t(w) * std::size_t(h) * 3, fill) {}
  std::uint8_t* at(int x, int y) { return &rgb[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 3]; }
};

inline void write_png(const std::string& path, Rgb_image& image, const char* who)
{
  Output_file file(path, who, std::ios::out | std::ios::binary);
  try
  {
    auto view = boost::gil::interleaved_view(std::size_t(image.width), std::size_t(image.height),
                                             reinterpret_cast<boost::gil::rgb8_pixel_t*>(image.rgb.data()),
                                             std::ptrdiff_t(image.width) * 3);
    boost::gil::write_view(file.stream(), view, boost::gil::png_tag());
  }
  catch(const std::exception& e)
  {
    throw Invalid_input(std::string(who) + ": cannot write '" + path + "': " + e.what());
  }
  file.commit();
}

// One cell of the unit grid as a repeatable texture (for OBJ viewers): white with dark lines
// along its borders, half of each line on either side, so that tiles join into the grid Z².
inline void write_grid_texture(const std::string& path, int size, const char* who)
{
  Rgb_image image(size, size);
  const int half_line = (std::max)(1, size / 64);
  for(int y = 0; y < size; ++y)
    for(int x = 0; x < size; ++x)
    {
      const bool line = x < half_line || x >= size - half_line || y < half_line || y >= size - half_line;
      std::uint8_t* p = image.at(x, y);
      if(line) { p[0] = 40; p[1] = 60; p[2] = 140; }
      else if((x < size / 2) != (y < size / 2)) { p[0] = p[1] = p[2] = 235; }
    }
  write_png(path, image, who);
}

} // namespace internal
} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_INTERNAL_PNG_IMAGE_H
