// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_IO_FRAME_FIELD_FILE_H
#define CGAL_QUAD_COVER_IO_FRAME_FIELD_FILE_H

/// \file IO/frame_field_file.h
/// The text format of per-face frame fields: one line per face, in the mesh's face order, with
/// three numbers (`K0`; `K1 = n × K0`) or six (`K0 K1`). Blank lines and everything after `#`
/// are ignored.

#include <CGAL/Quad_cover/errors.h>
#include <CGAL/Quad_cover/internal/mesh_file_front_end.h>

#include <CGAL/number_utils.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Quad_cover {

/// \ingroup PkgQuadCoverIO
/// The vectors of a frame-field file: `k0[i]` for face `i`, and `k1[i]` when the file gives six
/// numbers per line (then `k1` has one entry per face; otherwise it is empty).
///
/// \tparam Vector_3 a 3D vector type constructible from three `double` (`Kernel::Vector_3`)
template <class Vector_3>
struct Frame_field_file
{
  std::vector<Vector_3> k0; ///< first frame vector per face
  std::vector<Vector_3> k1; ///< second frame vector per face, or empty
};

/// \ingroup PkgQuadCoverIO
/// Reads a frame-field file from `in`.
/// Numbers are read whole with `strtod` (subnormal and hexadecimal numbers included); a line may
/// hold at most 16 MiB. The number of lines is not checked against a mesh here:
/// `frames_from_vectors()` does it.
///
/// \tparam Vector_3 a 3D vector type constructible from three `double` (`Kernel::Vector_3`)
/// \param in the stream read from, up to its end
/// \param source the name of the stream in error messages
/// \returns the vectors of every field line, in order
/// \throws Invalid_input naming the line when a line does not hold 3 or 6 finite numbers, when
///         lines of 3 and of 6 numbers are mixed, or when a line is too long
template <class Vector_3>
Frame_field_file<Vector_3> read_frame_field(std::istream& in, const std::string& source = "field file")
{
  Frame_field_file<Vector_3> out;
  std::string line;
  std::size_t line_no = 0;
  int width = 0;
  bool too_long = false;
  auto error = [&](const std::string& what) {
    return Invalid_input(source + ", line " + std::to_string(line_no) + ": " + what);
  };
  while(internal::read_bounded_line(in, line, too_long))
  {
    ++line_no;
    if(too_long) throw error(internal::line_too_long());
    const auto hash = line.find('#');
    if(hash != std::string::npos) line.erase(hash);
    std::istringstream s(line);
    std::vector<double> x;
    std::string token;
    while(s >> token)
    {
      double v = 0;
      if(!internal::parse_real(token, v) || !std::isfinite(v))
        throw error("'" + internal::shown(token) + "' is not a finite number");
      if(x.size() == 6) throw error("expected 3 or 6 numbers, found more than 6");
      x.push_back(v);
    }
    if(x.empty()) continue;
    if(x.size() != 3 && x.size() != 6)
      throw error("expected 3 or 6 numbers, found " + std::to_string(x.size()));
    if(width != 0 && int(x.size()) != width)
      throw error("lines of 3 and of 6 numbers are mixed (the first field line has " + std::to_string(width) + ")");
    width = int(x.size());
    out.k0.emplace_back(x[0], x[1], x[2]);
    if(width == 6) out.k1.emplace_back(x[3], x[4], x[5]);
  }
  return out;
}

/// \ingroup PkgQuadCoverIO
/// Reads the frame-field file `path`, as the overload that reads a stream.
///
/// \tparam Vector_3 a 3D vector type constructible from three `double` (`Kernel::Vector_3`)
/// \param path the file; error messages name it
/// \returns the vectors of every field line, in order
/// \throws Invalid_input if it cannot be opened, is a directory or a read fails, or as the
///         overload that reads a stream
template <class Vector_3>
Frame_field_file<Vector_3> read_frame_field(const std::string& path)
{
  internal::check_input_file(path, "field");
  std::ifstream in(path);
  if(!in) throw Invalid_input("cannot open the field file '" + path + "'");
  try
  {
    return read_frame_field<Vector_3>(in, path);
  }
  catch(const std::ios_base::failure& e) // a read that fails (EIO, a file that cannot be read)
  {
    throw Invalid_input(internal::read_failure(path, "field", e));
  }
}

/// \ingroup PkgQuadCoverIO
/// Scales every vector of `field` by one common factor so that the longest has length 1: the
/// lengths' ratios, which act as sizing, are kept, while their unit (a file may give them in any)
/// no longer multiplies the grid density. Vectors shorter than the longest by more than the range
/// of `double` become zero (and are then refused by `frames_from_vectors()`). Non-finite
/// components are left as they are.
///
/// \tparam Vector_3 as for `Frame_field_file`
/// \param field the vectors, scaled in place (nothing changes when all are zero or not finite)
template <class Vector_3>
void scale_to_longest_unit(Frame_field_file<Vector_3>& field)
{
  double longest = 0;
  int e = 0; // a power of two first, so that neither the length nor its inverse overflows
  for(int pass = 0; pass < 2; ++pass)
  {
    longest = 0;
    for(const auto* list : {&field.k0, &field.k1})
      for(const Vector_3& v : *list)
      {
        const double x[3] = {std::ldexp(CGAL::to_double(v.x()), -e), std::ldexp(CGAL::to_double(v.y()), -e),
                             std::ldexp(CGAL::to_double(v.z()), -e)};
        const double m = (std::max)({std::abs(x[0]), std::abs(x[1]), std::abs(x[2])});
        if(!std::isfinite(m) || m == 0) continue;
        const double l = m * std::sqrt((x[0] / m) * (x[0] / m) + (x[1] / m) * (x[1] / m) + (x[2] / m) * (x[2] / m));
        longest = (std::max)(longest, l);
      }
    if(longest == 0) return;
    if(pass == 0) e = std::ilogb(longest);
  }
  for(auto* list : {&field.k0, &field.k1})
    for(Vector_3& v : *list)
      v = Vector_3(std::ldexp(CGAL::to_double(v.x()), -e) / longest, std::ldexp(CGAL::to_double(v.y()), -e) / longest,
                   std::ldexp(CGAL::to_double(v.z()), -e) / longest);
}

/// \ingroup PkgQuadCoverIO
/// Writes the frame field `frames` of `tm` in face order (six numbers per line), in a form
/// `read_frame_field()` reads back exactly (17 significant digits).
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam FaceFrameMap a `ReadablePropertyMap` from faces to `Frame<Kernel::Vector_3>`
/// \param out the stream written to
/// \param tm the mesh, whose `faces()` order is the order of the lines
/// \param frames the frame of each face
template <class TriangleMesh, class FaceFrameMap>
void write_frame_field(std::ostream& out, const TriangleMesh& tm, const FaceFrameMap& frames)
{
  out.precision(17);
  out << "# K0 (3 numbers) K1 (3 numbers), one line per face\n";
  for(auto f : faces(tm))
  {
    const auto fr = get(frames, f);
    out << fr.k0.x() << ' ' << fr.k0.y() << ' ' << fr.k0.z() << ' ' << fr.k1.x() << ' ' << fr.k1.y() << ' '
        << fr.k1.z() << '\n';
  }
}

} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_IO_FRAME_FIELD_FILE_H
