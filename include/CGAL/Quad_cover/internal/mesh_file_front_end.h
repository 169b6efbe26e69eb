// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_INTERNAL_MESH_FILE_FRONT_END_H
#define CGAL_QUAD_COVER_INTERNAL_MESH_FILE_FRONT_END_H

// Strict readers for OFF, OBJ, PLY and STL polygon soups (ASCII and binary). Every fault is an
// Invalid_input "PATH, line N: what is wrong" (a byte for binary files), every record a header
// declares must be in the file and nothing may follow them, and no count declared in a file is
// used to allocate more than the file can hold.

#include <CGAL/Quad_cover/errors.h>

#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <ios>
#include <istream>
#include <map>
#include <string>
#include <system_error>
#include <vector>

namespace CGAL {
namespace Quad_cover {
namespace internal {

// The smallest records of an ASCII OFF file, "0 0 0\n" and "3 0 1 2\n": a declared count is
// checked against the file size with them before anything is allocated.
constexpr std::uintmax_t min_OFF_vertex_bytes = 6;
constexpr std::uintmax_t min_OFF_face_bytes = 8;
// The longest line a text mesh or field file may have (a polygon of about a million corners):
// a longer one, or a file without line ends such as /dev/zero, is refused before it fills memory.
constexpr std::size_t max_line_bytes = std::size_t(1) << 24;
// Numbers tolerated after the coordinates of a vertex or the indices of a face: a color (1, 3
// or 4 numbers, as in COFF files, which CGAL's OFF reader also accepts).
constexpr std::size_t max_OFF_color_numbers = 4;

/// The extension of `path` in lower case ("" if it has none), as CGAL's readers dispatch on it.
inline std::string lower_case_extension(const std::string& path)
{
  const std::size_t dot = path.rfind('.');
  if(dot == std::string::npos || path.find('/', dot) != std::string::npos) return std::string();
  std::string ext = path.substr(dot + 1);
  for(char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

/// The size of the file in bytes (0 if it is not a regular, seekable file).
inline std::uintmax_t file_size(const std::string& path)
{
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  const std::streamoff n = in ? std::streamoff(in.tellg()) : std::streamoff(-1);
  return n < 0 ? 0 : std::uintmax_t(n);
}

/// Refuses, before it is opened, an input file that cannot hold data: a directory. (A file that
/// does not exist is refused when it cannot be opened; a device such as /dev/zero is read.)
inline void check_input_file(const std::string& path, const std::string& what)
{
  std::error_code ec;
  if(std::filesystem::is_directory(std::filesystem::status(path, ec)))
    throw Invalid_input("the " + what + " file '" + path + "' is a directory, not a file");
  if(!std::ifstream(path)) throw Invalid_input("cannot open the " + what + " file '" + path + "'");
}

/// The message for a read that failed once the file was open (an I/O error, a file such as
/// /proc/self/mem that cannot be read as a stream).
inline std::string read_failure(const std::string& path, const std::string& what, const std::ios_base::failure& e)
{
  return "cannot read the " + what + " file '" + path + "': a read failed (" + e.code().message() + ")";
}

/// A token of the file as a message shows it: at most 40 bytes, bytes that are not printable
/// ASCII (and the backslash) escaped as \xHH, so that the message stays one readable line.
inline std::string shown(const std::string& token)
{
  static const char* hex = "0123456789abcdef";
  std::string s;
  for(std::size_t i = 0; i < token.size() && i < 40; ++i)
  {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    if(c >= 0x20 && c < 0x7f && c != '\\') s += char(c);
    else { s += "\\x"; s += hex[c >> 4]; s += hex[c & 15]; }
  }
  if(token.size() > 40) s += "...";
  return s;
}

/// Reads one line of `in` into `line` without its end (LF; a CR before it stays), reading at
/// most `max_line_bytes` bytes. Returns false at the end of the input; sets `too_long` (and
/// returns true) when the line is longer.
inline bool read_bounded_line(std::istream& in, std::string& line, bool& too_long)
{
  line.clear();
  too_long = false;
  std::streambuf* buf = in.rdbuf();
  if(buf == nullptr || !in.good()) return false;
  for(;;)
  {
    const int c = buf->sbumpc();
    if(c == std::char_traits<char>::eof())
    {
      in.setstate(std::ios::eofbit);
      return !line.empty();
    }
    if(c == '\n') return true;
    if(line.size() == max_line_bytes) { too_long = true; return true; }
    line += char(c);
  }
}

/// The error for a line longer than `max_line_bytes`.
inline std::string line_too_long()
{
  return "the line is longer than " + std::to_string(max_line_bytes >> 20) + " MiB (is it a text file?)";
}

/// Parses the whole token as a real number with strtod (which accepts inf and nan: non-finite
/// points are left to the checks of the algorithms).
inline bool parse_real(const std::string& token, double& x)
{
  const char* begin = token.c_str();
  char* end = nullptr;
  x = std::strtod(begin, &end);
  return !token.empty() && end == begin + token.size();
}

enum class Integer_token { ok, not_integer, too_large };

/// Parses the whole token as a decimal integer with an optional sign; `too_large` when its
/// magnitude exceeds 10^18 (more than any file can count).
inline Integer_token parse_integer(const std::string& token, long long& value)
{
  std::size_t i = (!token.empty() && (token[0] == '-' || token[0] == '+')) ? 1 : 0;
  if(i == token.size()) return Integer_token::not_integer;
  const bool negative = token[0] == '-';
  unsigned long long magnitude = 0;
  bool too_large = false;
  for(; i < token.size(); ++i)
  {
    if(token[i] < '0' || token[i] > '9') return Integer_token::not_integer;
    if(magnitude > 100000000000000000ULL) too_large = true; // stays above 10^18 from here on
    else magnitude = 10 * magnitude + unsigned(token[i] - '0');
  }
  if(too_large || magnitude > 1000000000000000000ULL) return Integer_token::too_large;
  value = negative ? -static_cast<long long>(magnitude) : static_cast<long long>(magnitude);
  return Integer_token::ok;
}

/// The lines of a text file, numbered from 1, split into whitespace-separated tokens. The line
/// end (LF or CRLF) is dropped, and so is everything after `#` when `hash_comments` is set.
class Text_lines
{
public:
  Text_lines(const std::string& path, bool hash_comments)
    : path_(path), in_(path, std::ios::binary), hash_comments_(hash_comments)
  {}

  /// Reads the next line; false at the end of the file.
  bool next_line()
  {
    tokens_.clear();
    bool too_long = false;
    if(!read_bounded_line(in_, line_, too_long)) return false;
    ++number_;
    if(too_long) throw error(line_too_long());
    split();
    return true;
  }

  /// Reads the next line that has a token (skipping blank and comment lines); false at the end.
  bool next_content_line()
  {
    while(next_line())
      if(!tokens_.empty()) return true;
    return false;
  }

  const std::vector<std::string>& tokens() const { return tokens_; }
  std::size_t number() const { return number_; }
  /// The byte offset after the last line read.
  std::uintmax_t offset() { return std::uintmax_t(std::streamoff(in_.tellg())); }
  /// The error "PATH, line N: what" for the last line read.
  Invalid_input error(const std::string& what) const { return error_at(number_, what); }
  Invalid_input error_at(std::size_t line, const std::string& what) const
  { return Invalid_input(path_ + ", line " + std::to_string(line) + ": " + what); }

private:
  void split()
  {
    std::string token;
    for(char c : line_)
    {
      if(hash_comments_ && c == '#') break;
      if(std::isspace(static_cast<unsigned char>(c)))
      {
        if(!token.empty()) tokens_.push_back(token);
        token.clear();
      }
      else token += c;
    }
    if(!token.empty()) tokens_.push_back(token);
  }

  std::string path_;
  std::ifstream in_;
  bool hash_comments_;
  std::string line_;
  std::vector<std::string> tokens_;
  std::size_t number_ = 0;
};

// ------------------------------------------------------------------------------------------
// OFF

/// The numbers a vertex line may hold after its coordinates, from the header keyword
/// `[ST][C][N]OFF`: a color always (CGAL ignores it unless the header says C), 3 more for
/// normals (N) and 3 more for texture coordinates (ST). `binary_floats` is what a vertex holds
/// in an `OFF BINARY` file: 3 coordinates, 3 for N, 4 (RGBA) for C, 2 for ST. Throws for the
/// variants that are no surface meshes or that the package does not read (homogeneous `4OFF`,
/// `nOFF`, `SKEL`), and if it is no OFF header at all.
inline void OFF_vertex_extras(const Text_lines& lines, const std::string& keyword, std::size_t& extras,
                              std::size_t& binary_floats)
{
  std::size_t j = 0;
  extras = max_OFF_color_numbers;
  binary_floats = 3;
  if(keyword.compare(0, 2, "ST") == 0) { extras += 3; binary_floats += 2; j += 2; }
  if(j < keyword.size() && keyword[j] == 'C') { binary_floats += 4; ++j; }
  if(j < keyword.size() && keyword[j] == 'N') { extras += 3; binary_floats += 3; ++j; }
  const std::string rest = keyword.substr(j);
  if(rest == "4OFF" || rest == "nOFF" || rest == "4nOFF" || rest == "SKEL")
    throw lines.error("'" + shown(keyword) + "' files (homogeneous, n-dimensional or skeleton) are not read; "
                      "write the mesh as OFF, OBJ or PLY");
  if(rest != "OFF")
    throw lines.error("'" + shown(keyword) + "' is not an OFF header (OFF, COFF, NOFF, CNOFF, STOFF, ...)");
}

/// Reads the binary part of an `OFF BINARY` file from byte `offset` (Geomview's format:
/// big-endian int32 counts nv nf ne, float32 vertices of `vertex_floats` numbers, faces as an
/// int32 size, the int32 indices, an int32 color count and that many float32). Counts are
/// checked against the file size before anything is allocated.
template <class Point>
void read_binary_OFF(const std::string& path, std::uintmax_t offset, std::size_t vertex_floats,
                     std::vector<Point>& points, std::vector<std::vector<std::size_t>>& polygons)
{
  std::ifstream in(path, std::ios::binary);
  in.seekg(std::streamoff(offset));
  std::uintmax_t at = offset;
  auto fault = [&](const std::string& what) { return Invalid_input(path + ", byte " + std::to_string(at) + ": " + what); };
  auto word = [&](const char* what) {
    unsigned char b[4];
    if(!in.read(reinterpret_cast<char*>(b), 4)) throw fault(std::string("the file ends before ") + what);
    at += 4;
    return (std::uint32_t(b[0]) << 24) | (std::uint32_t(b[1]) << 16) | (std::uint32_t(b[2]) << 8) | std::uint32_t(b[3]);
  };
  auto count = [&](const char* what) {
    const std::uint32_t u = word(what);
    if(u > 0x7fffffffu) throw fault(std::string("the ") + what + " is negative");
    return std::uintmax_t(u);
  };
  const std::uintmax_t nv = count("vertex count"), nf = count("face count");
  count("edge count");
  const std::uintmax_t bytes = file_size(path), left = bytes > at ? bytes - at : 0;
  const std::uintmax_t vertex_bytes = 4 * vertex_floats, min_face_bytes = 12; // size, one index, color count
  if(nv > left / vertex_bytes || nf > (left - nv * vertex_bytes) / min_face_bytes)
    throw fault("the header declares " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
                " faces, but the " + std::to_string(left) + " bytes left in the file cannot hold them");
  std::vector<Point> pts;
  pts.reserve(std::size_t(nv));
  for(std::uintmax_t i = 0; i < nv; ++i)
  {
    float x[3] = {0, 0, 0};
    for(std::size_t k = 0; k < vertex_floats; ++k)
    {
      const std::uint32_t u = word("the last vertex");
      float f;
      std::memcpy(&f, &u, 4);
      if(k < 3) x[k] = f;
    }
    pts.push_back(Point(x[0], x[1], x[2]));
  }
  std::vector<std::vector<std::size_t>> faces;
  faces.reserve(std::size_t(nf));
  for(std::uintmax_t f = 0; f < nf; ++f)
  {
    const std::uintmax_t k = count("a face's size");
    if(k == 0) throw fault("face " + std::to_string(f) + " has no corner");
    if(k > (bytes - at) / 4)
      throw fault("face " + std::to_string(f) + " declares " + std::to_string(k) + " corners, but the file ends before them");
    std::vector<std::size_t> face(static_cast<std::size_t>(k));
    for(std::size_t& v : face)
    {
      const std::uint32_t u = word("the last face");
      if(u >= nv) throw fault("face " + std::to_string(f) + ": vertex index " + std::to_string(std::int32_t(u)) +
                              " out of range (the file has " + std::to_string(nv) + " vertices)");
      v = std::size_t(u);
    }
    const std::uintmax_t colors = count("a face's color count");
    if(colors > 4) throw fault("face " + std::to_string(f) + " has " + std::to_string(colors) + " color numbers (at most 4)");
    for(std::uintmax_t c = 0; c < colors; ++c) word("the last face's color");
    faces.push_back(std::move(face));
  }
  if(in.peek() != std::char_traits<char>::eof()) throw fault("more data than the header declares");
  points = std::move(pts);
  polygons = std::move(faces);
}

/// Reads a count of the OFF counts line: a non-negative integer; one too large to fit is
/// returned as UINTMAX_MAX for the size check to refuse.
inline std::uintmax_t OFF_count(const Text_lines& lines, const std::string& token, const std::string& what)
{
  long long n = 0;
  const Integer_token r = parse_integer(token, n);
  if(r == Integer_token::too_large && token[0] != '-') return UINTMAX_MAX;
  if(r != Integer_token::ok || n < 0)
    throw lines.error("the " + what + " count '" + shown(token) + "' is not a non-negative integer");
  return std::uintmax_t(n);
}

/// Refuses declared counts of vertices and faces that a file of `bytes` bytes cannot hold.
inline void check_OFF_counts(const Text_lines& lines, std::uintmax_t nv, std::uintmax_t nf, std::uintmax_t bytes)
{
  const std::uintmax_t max_vertices = bytes / min_OFF_vertex_bytes;
  if(nv > max_vertices)
    throw lines.error("the header declares " + (nv == UINTMAX_MAX ? std::string("more than 10^18") : std::to_string(nv)) +
                      " vertices, but the file (" + std::to_string(bytes) + " bytes) can hold at most " +
                      std::to_string(max_vertices));
  const std::uintmax_t max_faces = (bytes - nv * min_OFF_vertex_bytes) / min_OFF_face_bytes;
  if(nf > max_faces)
    throw lines.error("the header declares " + (nf == UINTMAX_MAX ? std::string("more than 10^18") : std::to_string(nf)) +
                      " faces, but the file (" + std::to_string(bytes) + " bytes) can hold at most " +
                      std::to_string(max_faces) + " after its " + std::to_string(nv) + " vertices");
}

/// Parses the vertex line just read: 3 coordinates, then at most `extras` numbers.
template <class Point>
Point OFF_vertex(const Text_lines& lines, std::size_t extras)
{
  const std::vector<std::string>& t = lines.tokens();
  if(t.size() < 3 || t.size() > 3 + extras)
    throw lines.error("expected a vertex (3 coordinates and at most " + std::to_string(extras) +
                      " more numbers), found " + std::to_string(t.size()) + " tokens");
  double x[3] = {0, 0, 0};
  for(std::size_t i = 0; i < t.size(); ++i)
  {
    double d = 0;
    if(!parse_real(t[i], d)) throw lines.error("'" + shown(t[i]) + "' is not a number");
    if(i < 3) x[i] = d;
  }
  return Point(x[0], x[1], x[2]);
}

/// Parses the face line just read: its size k, k vertex indices in [0, nv), then at most a
/// color. The size is bounded by the tokens of the line, so it never drives an allocation.
inline std::vector<std::size_t> OFF_face(const Text_lines& lines, std::size_t nv)
{
  const std::vector<std::string>& t = lines.tokens();
  long long k = 0;
  const Integer_token r = parse_integer(t[0], k);
  if(r == Integer_token::not_integer || (r == Integer_token::ok && k <= 0) || t[0][0] == '-')
    throw lines.error("the polygon size '" + shown(t[0]) + "' is not a positive integer");
  if(r == Integer_token::too_large || std::size_t(k) > t.size() - 1)
    throw lines.error("a polygon of " + shown(t[0]) + " corners, but the line has " +
                      std::to_string(t.size() - 1) + " numbers after its size");
  const std::size_t corners = std::size_t(k);
  if(t.size() - 1 - corners > max_OFF_color_numbers)
    throw lines.error(std::to_string(t.size() - 1 - corners) + " numbers after the " + std::to_string(corners) +
                      " vertex indices (at most " + std::to_string(max_OFF_color_numbers) + ", a color, are allowed)");
  std::vector<std::size_t> face(corners);
  for(std::size_t c = 0; c < corners; ++c)
  {
    long long v = 0;
    const Integer_token ri = parse_integer(t[c + 1], v);
    if(ri == Integer_token::not_integer)
      throw lines.error("the vertex index '" + shown(t[c + 1]) + "' is not an integer");
    if(ri == Integer_token::too_large || v < 0 || std::uintmax_t(v) >= nv)
      throw lines.error("vertex index " + shown(t[c + 1]) + " out of range (the file has " + std::to_string(nv) +
                        " vertices)");
    face[c] = std::size_t(v);
  }
  for(std::size_t i = corners + 1; i < t.size(); ++i)
  {
    double d = 0;
    if(!parse_real(t[i], d)) throw lines.error("'" + shown(t[i]) + "' is not a number");
  }
  return face;
}

/// Reads an OFF file (`[ST][C][N]OFF`, counts on the header line or the next one, `#`
/// comments, blank lines, CRLF; or `[ST][C][N]OFF BINARY`) into a polygon soup in the file's
/// order. Always returns true.
/// \throws Invalid_input naming the line (the byte of a binary file) of the first fault.
template <class Point>
bool read_OFF_soup(const std::string& path, std::vector<Point>& points,
                   std::vector<std::vector<std::size_t>>& polygons)
{
  Text_lines lines(path, true);
  if(!lines.next_content_line()) throw Invalid_input(path + ": the file is empty (no OFF header)");
  std::size_t extras = 0, binary_floats = 0;
  OFF_vertex_extras(lines, lines.tokens()[0], extras, binary_floats);
  std::vector<std::string> counts(lines.tokens().begin() + 1, lines.tokens().end());
  if(!counts.empty() && counts[0] == "BINARY")
  {
    if(counts.size() != 1) throw lines.error("expected a line end after 'BINARY'");
    read_binary_OFF(path, lines.offset(), binary_floats, points, polygons);
    return true;
  }
  if(counts.empty())
  {
    if(!lines.next_content_line()) throw lines.error("the file ends before the counts line 'nv nf ne'");
    counts = lines.tokens();
  }
  if(counts.size() != 2 && counts.size() != 3)
    throw lines.error("expected the counts 'nv nf ne', found " + std::to_string(counts.size()) + " tokens");
  const std::uintmax_t nv = OFF_count(lines, counts[0], "vertex");
  const std::uintmax_t nf = OFF_count(lines, counts[1], "face");
  if(counts.size() == 3) OFF_count(lines, counts[2], "edge");
  check_OFF_counts(lines, nv, nf, file_size(path));

  std::vector<Point> pts;
  pts.reserve(std::size_t(nv));
  for(std::size_t i = 0; i < nv; ++i)
  {
    if(!lines.next_content_line())
      throw lines.error("the file ends after " + std::to_string(i) + " of the " + std::to_string(nv) +
                        " vertices the header declares");
    pts.push_back(OFF_vertex<Point>(lines, extras));
  }
  std::vector<std::vector<std::size_t>> faces;
  faces.reserve(std::size_t(nf));
  for(std::size_t f = 0; f < nf; ++f)
  {
    if(!lines.next_content_line())
      throw lines.error("the file ends after " + std::to_string(f) + " of the " + std::to_string(nf) +
                        " faces the header declares");
    faces.push_back(OFF_face(lines, std::size_t(nv)));
  }
  if(lines.next_content_line())
    throw lines.error("more faces than the header declares (" + std::to_string(nf) + ")");
  points = std::move(pts);
  polygons = std::move(faces);
  return true;
}

// ------------------------------------------------------------------------------------------
// OBJ

/// The vertex index of an OBJ face corner `i`, `i/j`, `i/j/k` or `i//k`, 0-based: positive
/// indices count from 1, negative ones back from the last vertex read (`seen` of them). An
/// index beyond `seen` may refer to a later vertex; the caller checks it at the end.
inline std::size_t OBJ_corner(const Text_lines& lines, const std::string& corner, std::size_t seen)
{
  const std::size_t slash = corner.find('/');
  const std::string index = corner.substr(0, slash);
  if(slash != std::string::npos)
  {
    // texture and normal indices: at most two more fields, integers or (the texture one) empty
    const std::string rest = corner.substr(slash + 1);
    const std::size_t slash2 = rest.find('/');
    const std::string vt = rest.substr(0, slash2), vn = slash2 == std::string::npos ? "" : rest.substr(slash2 + 1);
    long long ignored = 0;
    const bool ok = (vt.empty() || parse_integer(vt, ignored) == Integer_token::ok) &&
                    (slash2 == std::string::npos || parse_integer(vn, ignored) == Integer_token::ok) &&
                    !(vt.empty() && slash2 == std::string::npos);
    if(!ok) throw lines.error("the face corner '" + shown(corner) + "' is not i, i/j, i/j/k or i//k");
  }
  long long i = 0;
  const Integer_token r = parse_integer(index, i);
  if(r == Integer_token::not_integer)
    throw lines.error("the vertex index '" + shown(index) + "' is not an integer");
  if(r == Integer_token::too_large || i == 0 || (i < 0 && std::uintmax_t(-i) > seen))
    throw lines.error("vertex index " + shown(index) + " out of range (" + std::to_string(seen) +
                      " vertices before this line)");
  return i > 0 ? std::size_t(i - 1) : std::size_t(seen - std::size_t(-i));
}

/// A face corner whose index was beyond the vertices read so far, checked once all are read.
struct OBJ_forward_reference
{
  std::size_t line;
  std::size_t index; // 0-based
};

/// Reads the `v` and `f` lines of an OBJ file into a polygon soup in the file's order; other
/// statements (vt, vn, g, usemtl, ...) are ignored, `#` starts a comment, CRLF is accepted.
/// \throws Invalid_input naming the line of the first fault.
template <class Point>
void read_OBJ_soup(const std::string& path, std::vector<Point>& points,
                   std::vector<std::vector<std::size_t>>& polygons)
{
  Text_lines lines(path, true);
  std::vector<Point> pts;
  std::vector<std::vector<std::size_t>> faces;
  std::vector<OBJ_forward_reference> forward;
  while(lines.next_content_line())
  {
    const std::vector<std::string>& t = lines.tokens();
    if(t[0] == "v")
    {
      // x y z, then an optional w or color (CGAL's reader ignores them as well)
      if(t.size() < 4 || t.size() > 8)
        throw lines.error("expected 'v x y z' with at most 4 more numbers, found " + std::to_string(t.size() - 1) + " numbers");
      double x[3] = {0, 0, 0};
      for(std::size_t i = 1; i < t.size(); ++i)
      {
        double d = 0;
        if(!parse_real(t[i], d)) throw lines.error("'" + shown(t[i]) + "' is not a number");
        if(i <= 3) x[i - 1] = d;
      }
      pts.push_back(Point(x[0], x[1], x[2]));
    }
    else if(t[0] == "f")
    {
      std::vector<std::size_t> face;
      for(std::size_t c = 1; c < t.size(); ++c)
      {
        face.push_back(OBJ_corner(lines, t[c], pts.size()));
        if(face.back() >= pts.size()) forward.push_back({lines.number(), face.back()});
      }
      faces.push_back(std::move(face));
    }
    else
    {
      // a statement this reader does not need; bytes that no statement has mean a binary file
      for(char c : t[0])
        if(!std::isalnum(static_cast<unsigned char>(c)) && c != '_')
          throw lines.error("'" + shown(t[0]) + "' is not an OBJ statement");
    }
  }
  for(const OBJ_forward_reference& r : forward)
    if(r.index >= pts.size())
      throw lines.error_at(r.line, "vertex index " + std::to_string(r.index + 1) + " out of range (the file has " +
                                   std::to_string(pts.size()) + " vertices)");
  points = std::move(pts);
  polygons = std::move(faces);
}

// ------------------------------------------------------------------------------------------
// PLY

/// The size in bytes of a PLY scalar type that CGAL's PLY reader knows, 0 for another name.
inline std::size_t PLY_type_size(const std::string& type)
{
  if(type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if(type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if(type == "int" || type == "uint" || type == "int32" || type == "uint32" || type == "float" || type == "float32")
    return 4;
  if(type == "double" || type == "float64") return 8;
  return 0;
}

/// A `property` of a PLY header: the size of its values, and for a list that of its length.
struct PLY_property
{
  std::size_t value_bytes;
  std::size_t length_bytes; // 0 for a scalar
  bool signed_length;
  std::string type;         // of the values
  std::string name;
  std::size_t line;
};

/// An `element` of a PLY header, with the fewest bytes one of its records can take.
struct PLY_element
{
  std::string name;
  std::uintmax_t count;
  std::size_t line;
  std::uintmax_t min_bytes;
  std::vector<PLY_property> properties;
};

/// Checks the `property` line just read (scalar `property TYPE NAME` or
/// `property list SIZE_TYPE INDEX_TYPE NAME`) and adds its smallest size to `element`.
inline void add_PLY_property(const Text_lines& lines, bool ascii, PLY_element& element)
{
  const std::vector<std::string>& t = lines.tokens();
  const bool list = t.size() > 1 && t[1] == "list";
  if(t.size() != (list ? 5u : 3u))
    throw lines.error(list ? "expected 'property list SIZE_TYPE INDEX_TYPE NAME'" : "expected 'property TYPE NAME'");
  const std::size_t size = PLY_type_size(list ? t[2] : t[1]);
  if(size == 0 || (list && PLY_type_size(t[3]) == 0))
    throw lines.error("unknown property type in '" + shown(t[0] + " " + t[1] + " " + t[2]) + "'");
  if(list && (t[2] == "float" || t[2] == "float32" || t[2] == "double" || t[2] == "float64"))
    throw lines.error("the list size type '" + shown(t[2]) + "' is not an integer type");
  element.min_bytes += ascii ? 2 : size; // ASCII: a digit and a separator; binary: the (size) value
  element.properties.push_back({list ? PLY_type_size(t[3]) : size, list ? size : 0,
                                list && t[2].find('u') == std::string::npos, list ? t[3] : t[1], t.back(),
                                lines.number()});
}

/// Refuses the properties that CGAL 5.5's PLY reader reads without checking their type (it
/// then dereferences a null pointer): the coordinates of vertices must be float or double, the
/// source and target of halfedges uint, their u and v float.
inline void check_PLY_property_types(const Text_lines& lines, const std::vector<PLY_element>& elements)
{
  auto is = [](const std::string& type, std::initializer_list<const char*> names) {
    for(const char* n : names) if(type == n) return true;
    return false;
  };
  for(const PLY_element& e : elements)
    for(const PLY_property& p : e.properties)
    {
      const bool vertex = e.name == "vertex" || e.name == "vertices", halfedge = e.name == "halfedge";
      const bool coordinate = vertex && (p.name == "x" || p.name == "y" || p.name == "z");
      const bool index = halfedge && (p.name == "source" || p.name == "target");
      const bool uv = halfedge && (p.name == "u" || p.name == "v");
      const bool ok = coordinate ? p.length_bytes == 0 && is(p.type, {"float", "float32", "double", "float64"})
                    : index      ? p.length_bytes == 0 && is(p.type, {"uint", "uint32"})
                    : uv         ? p.length_bytes == 0 && is(p.type, {"float", "float32"})
                                 : true;
      if(!ok)
        throw lines.error_at(p.line, "the property '" + shown(p.name) + "' of '" + shown(e.name) + "' must be a " +
                                     (coordinate ? "float or double" : index ? "uint" : "float") + " scalar");
    }
}

/// Refuses element counts that the `data_bytes` bytes after the header cannot hold.
inline void check_PLY_counts(const Text_lines& lines, const std::vector<PLY_element>& elements,
                             std::uintmax_t data_bytes)
{
  for(const PLY_element& e : elements)
  {
    if(e.min_bytes == 0) continue;
    const std::uintmax_t possible = data_bytes / e.min_bytes;
    if(e.count > possible)
      throw lines.error_at(e.line, "the header declares " +
                                   (e.count == UINTMAX_MAX ? std::string("more than 10^18") : std::to_string(e.count)) +
                                   " '" + shown(e.name) + "' elements, but the " + std::to_string(data_bytes) +
                                   " bytes left in the file can hold at most " + std::to_string(possible));
    data_bytes -= e.count * e.min_bytes;
  }
}

/// Reads the values of PLY data one by one, as ASCII tokens (counting lines) or binary numbers.
class PLY_data
{
public:
  PLY_data(const std::string& path, std::uintmax_t offset, std::size_t header_lines, bool ascii, bool big_endian)
    : path_(path), in_(path, std::ios::binary), ascii_(ascii), big_endian_(big_endian), header_lines_(header_lines),
      at_(offset)
  { in_.seekg(std::streamoff(offset)); }

  /// "PATH, line N: what" (ASCII) or "PATH, byte N: what" (binary), at the value read last.
  Invalid_input error(const std::string& what) const
  {
    return Invalid_input(path_ + (ascii_ ? ", line " + std::to_string(header_lines_ + line_) : ", byte " + std::to_string(at_)) +
                         ": " + what);
  }

  /// Reads one value of the scalar `type` (a name PLY_type_size() knows) as a number; false at
  /// the end of the file. An integer type takes an integer token in ASCII.
  bool value(const std::string& type, double& x)
  {
    const bool integer = type != "float" && type != "float32" && type != "double" && type != "float64";
    if(ascii_)
    {
      std::string token;
      if(!next_token(token)) return false;
      long long n = 0;
      if(integer ? parse_integer(token, n) != Integer_token::ok : !parse_real(token, x))
        throw error("'" + shown(token) + "' is not " + (integer ? "an integer (the property is of type '" : "a number (the property is of type '") +
                    type + "')");
      if(integer) x = double(n);
      return true;
    }
    const std::size_t bytes = PLY_type_size(type);
    unsigned char b[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    if(!in_.read(reinterpret_cast<char*>(b), std::streamsize(bytes))) return false;
    at_ += bytes;
    std::uint64_t u = 0;
    for(std::size_t i = 0; i < bytes; ++i) u = (u << 8) | b[big_endian_ ? i : bytes - 1 - i];
    if(!integer)
    {
      if(bytes == 4) { std::uint32_t w = std::uint32_t(u); float f; std::memcpy(&f, &w, 4); x = f; }
      else std::memcpy(&x, &u, 8);
      return true;
    }
    const bool is_signed = type == "char" || type == "int8" || type == "short" || type == "int16" || type == "int" || type == "int32";
    const std::uint64_t sign = std::uint64_t(1) << (8 * bytes - 1);
    x = (is_signed && (u & sign)) ? -double(2 * sign - u) : double(u);
    return true;
  }

  /// Whether anything (but white space, in ASCII) follows the values read; `amount` receives
  /// the number of lines (ASCII) or bytes (binary) that hold it.
  bool more(std::uintmax_t& amount)
  {
    amount = 0;
    if(!ascii_)
    {
      while(in_.get() != EOF) ++amount;
      return amount > 0;
    }
    bool content = false;
    int c;
    while((c = in_.get()) != EOF)
    {
      if(!std::isspace(c) && !content) { content = true; ++amount; }
      if(c == '\n') content = false;
    }
    return amount > 0;
  }

private:
  // the next whitespace-separated token, at most 64 bytes of it kept
  bool next_token(std::string& token)
  {
    int c;
    while((c = in_.get()) != EOF && std::isspace(c))
      if(c == '\n') ++line_;
    for(; c != EOF && !std::isspace(c); c = in_.get())
      if(token.size() < 64) token += char(c);
    if(c == '\n') in_.unget();
    return !token.empty();
  }

  std::string path_;
  std::ifstream in_;
  bool ascii_, big_endian_;
  std::size_t header_lines_, line_ = 1;
  std::uintmax_t at_;
};

/// A PLY header, checked (check_PLY_header()).
struct PLY_header
{
  std::vector<PLY_element> elements;
  bool ascii = true, big_endian = false;
  std::uintmax_t offset = 0;    // of the data
  std::size_t lines = 0;        // of the header
};

/// Checks a PLY header line by line (CGAL 5.5's PLY reader crashes on a property before any
/// element and on unknown keywords): `ply`, `format ascii|binary_little_endian|binary_big_endian
/// 1.0`, then `element NAME COUNT`, `property ...`, `comment ...` and `obj_info ...` lines up to
/// `end_header`, and the declared counts against the size of the file.
/// \throws Invalid_input naming the line of the first fault.
inline PLY_header check_PLY_header(const std::string& path)
{
  Text_lines lines(path, false);
  if(!lines.next_line() || lines.tokens().size() != 1 || lines.tokens()[0] != "ply")
    throw lines.error_at(1, "expected 'ply'");
  if(!lines.next_line() || lines.tokens().size() != 3 || lines.tokens()[0] != "format" ||
     (lines.tokens()[1] != "ascii" && lines.tokens()[1] != "binary_little_endian" &&
      lines.tokens()[1] != "binary_big_endian") || lines.tokens()[2] != "1.0")
    throw lines.error_at(2, "expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
  PLY_header header;
  header.ascii = lines.tokens()[1] == "ascii";
  header.big_endian = lines.tokens()[1] == "binary_big_endian";
  std::vector<PLY_element>& elements = header.elements;
  for(;;)
  {
    if(!lines.next_line()) throw lines.error("the file ends before 'end_header'");
    const std::vector<std::string>& t = lines.tokens();
    const std::string keyword = t.empty() ? std::string() : t[0];
    if(keyword == "comment" || keyword == "obj_info") continue;
    if(keyword == "end_header" && t.size() == 1) break;
    if(keyword == "element")
    {
      long long n = 0;
      const Integer_token r = t.size() == 3 ? parse_integer(t[2], n) : Integer_token::not_integer;
      if(r == Integer_token::not_integer || t[2][0] == '-')
        throw lines.error("expected 'element NAME COUNT' with a non-negative integer COUNT");
      elements.push_back({t[1], r == Integer_token::ok ? std::uintmax_t(n) : UINTMAX_MAX, lines.number(), 0, {}});
    }
    else if(keyword == "property")
    {
      if(elements.empty()) throw lines.error("property before any element");
      add_PLY_property(lines, header.ascii, elements.back());
    }
    else
      throw lines.error("'" + shown(keyword) + "' is not a PLY header line (element, property, comment, obj_info or "
                        "end_header)");
  }
  check_PLY_property_types(lines, elements);
  const std::uintmax_t bytes = file_size(path);
  header.offset = lines.offset();
  header.lines = lines.number();
  check_PLY_counts(lines, elements, bytes > header.offset ? bytes - header.offset : 0);
  return header;
}

/// The property of `e` named `name` (the first of the names given), or -1.
inline int PLY_property_index(const PLY_element& e, std::initializer_list<const char*> names)
{
  for(const char* name : names)
    for(std::size_t i = 0; i < e.properties.size(); ++i)
      if(e.properties[i].name == name) return int(i);
  return -1;
}

/// Reads a PLY file (ASCII or binary, header checked by check_PLY_header()) into a polygon soup
/// in the file's order: the x, y, z of the `vertex` elements and the `vertex_indices` (or
/// `vertex_index`) lists of the `face` elements, of any integer type; other elements and
/// properties are read and ignored. Every record the header declares must be there, and nothing
/// may follow them.
/// \throws Invalid_input naming the line (the byte of a binary file) of the first fault.
template <class Point>
void read_PLY_soup(const std::string& path, std::vector<Point>& points, std::vector<std::vector<std::size_t>>& polygons)
{
  const PLY_header header = check_PLY_header(path);
  const std::uintmax_t bytes = file_size(path);
  PLY_data data(path, header.offset, header.lines, header.ascii, header.big_endian);
  std::vector<Point> pts;
  std::vector<std::vector<std::size_t>> faces;
  const PLY_element* last = nullptr;
  for(const PLY_element& e : header.elements)
  {
    const bool vertex = e.name == "vertex" || e.name == "vertices", face = e.name == "face" || e.name == "faces";
    const int x = PLY_property_index(e, {"x"}), y = PLY_property_index(e, {"y"}), z = PLY_property_index(e, {"z"});
    const int indices = PLY_property_index(e, {"vertex_indices", "vertex_index"});
    if(vertex && (x < 0 || y < 0 || z < 0))
      throw Invalid_input(path + ", line " + std::to_string(e.line) + ": the '" + shown(e.name) + "' element has no x, y and z properties");
    if(face && (indices < 0 || e.properties[std::size_t(indices)].length_bytes == 0))
      throw Invalid_input(path + ", line " + std::to_string(e.line) + ": the '" + shown(e.name) +
                          "' element has no list property vertex_indices (or vertex_index)");
    if(face)
    {
      const PLY_property& p = e.properties[std::size_t(indices)];
      if(p.type == "float" || p.type == "float32" || p.type == "double" || p.type == "float64")
        throw Invalid_input(path + ", line " + std::to_string(p.line) + ": the vertex indices of '" + shown(e.name) +
                            "' are of type '" + p.type + "', which is not supported (indices are of an integer type: char, "
                            "uchar, short, ushort, int or uint)");
    }
    if(vertex) pts.reserve(std::size_t(e.count));
    if(face) faces.reserve(std::size_t(e.count));
    for(std::uintmax_t r = 0; r < e.count; ++r)
    {
      double c[3] = {0, 0, 0};
      std::vector<std::size_t> corners;
      for(std::size_t k = 0; k < e.properties.size(); ++k)
      {
        const PLY_property& p = e.properties[k];
        auto ends = [&] {
          return data.error("the file ends after " + std::to_string(r) + " of the " + std::to_string(e.count) + " '" +
                            shown(e.name) + "' elements the header declares");
        };
        double v = 0;
        if(p.length_bytes == 0)
        {
          if(!data.value(p.type, v)) throw ends();
          if(vertex && int(k) == x) c[0] = v;
          if(vertex && int(k) == y) c[1] = v;
          if(vertex && int(k) == z) c[2] = v;
          continue;
        }
        // a list: its length (checked against the file before the entries are allocated), then the entries
        const std::string length_type = p.length_bytes == 1 ? (p.signed_length ? "char" : "uchar")
                                      : p.length_bytes == 2 ? (p.signed_length ? "short" : "ushort")
                                                            : (p.signed_length ? "int" : "uint");
        if(!data.value(length_type, v)) throw ends();
        if(v < 0 || v > double(bytes / (header.ascii ? 2 : p.value_bytes)))
          throw data.error(e.name + " " + std::to_string(r) + " has a list length of " + std::to_string((long long)v) +
                           ", negative or more than the file (" + std::to_string(bytes) + " bytes) can hold");
        const bool kept = face && int(k) == indices;
        const std::size_t n = std::size_t(v);
        if(kept) corners.reserve(n);
        for(std::size_t i = 0; i < n; ++i)
        {
          if(!data.value(p.type, v)) throw ends();
          if(!kept) continue;
          if(v < 0) throw data.error("face " + std::to_string(r) + ": vertex index " + std::to_string((long long)v) + " out of range");
          corners.push_back(std::size_t(v));
        }
      }
      if(vertex) pts.push_back(Point(c[0], c[1], c[2]));
      if(face) faces.push_back(std::move(corners));
    }
    if(e.count > 0) last = &e;
  }
  std::uintmax_t more = 0;
  if(data.more(more))
    throw data.error(last ? "the header declares " + std::to_string(last->count) + " '" + shown(last->name) + "' elements, but " +
                              std::to_string(more) + (header.ascii ? " more line(s)" : " more byte(s)") +
                              " follow them: more records than the header declares"
                          : "data after a header that declares no records");
  points = std::move(pts);
  polygons = std::move(faces);
}

// ------------------------------------------------------------------------------------------
// STL

/// The points of an STL file, merged when their coordinates are equal (as CGAL's STL reader
/// does), numbered in the order of their first appearance.
template <class Point>
class STL_points
{
public:
  explicit STL_points(std::vector<Point>& points) : points_(points) {}
  std::size_t index(double x, double y, double z)
  {
    const std::array<double, 3> key{{x + 0.0, y + 0.0, z + 0.0}}; // -0 and 0 are one point
    const auto it = index_.emplace(key, points_.size());
    if(it.second) points_.push_back(Point(x, y, z));
    return it.first->second;
  }

private:
  std::vector<Point>& points_;
  std::map<std::array<double, 3>, std::size_t> index_;
};

/// Reads a binary STL file: an 80-byte header, a little-endian uint32 count of triangles, and
/// 50 bytes per triangle (a normal, three points as float32, a 2-byte attribute). The file's
/// size must be that of the count.
template <class Point>
void read_binary_STL(const std::string& path, std::uintmax_t bytes, std::vector<Point>& points,
                     std::vector<std::vector<std::size_t>>& polygons)
{
  std::ifstream in(path, std::ios::binary);
  unsigned char head[84];
  in.read(reinterpret_cast<char*>(head), 84);
  const std::uintmax_t count = std::uintmax_t(head[80]) | (std::uintmax_t(head[81]) << 8) | (std::uintmax_t(head[82]) << 16) |
                               (std::uintmax_t(head[83]) << 24);
  if(bytes != 84 + 50 * count)
    throw Invalid_input(path + ": the binary STL header declares " + std::to_string(count) + " triangles (84 + 50 x " +
                        std::to_string(count) + " = " + std::to_string(84 + 50 * count) + " bytes), but the file has " +
                        std::to_string(bytes) + " bytes" +
                        (bytes >= 84 && (bytes - 84) % 50 == 0 ? " (" + std::to_string((bytes - 84) / 50) + " triangles)" : std::string()));
  std::vector<Point> pts;
  std::vector<std::vector<std::size_t>> faces;
  faces.reserve(std::size_t(count));
  STL_points<Point> merged(pts);
  for(std::uintmax_t t = 0; t < count; ++t)
  {
    unsigned char b[50];
    if(!in.read(reinterpret_cast<char*>(b), 50)) throw Invalid_input(path + ": the file ends in triangle " + std::to_string(t));
    std::vector<std::size_t> face(3);
    for(int k = 0; k < 3; ++k)
    {
      double x[3];
      for(int i = 0; i < 3; ++i)
      {
        const unsigned char* q = b + 12 + 12 * k + 4 * i;
        const std::uint32_t u = std::uint32_t(q[0]) | (std::uint32_t(q[1]) << 8) | (std::uint32_t(q[2]) << 16) | (std::uint32_t(q[3]) << 24);
        float f;
        std::memcpy(&f, &u, 4);
        x[i] = f;
        if(!std::isfinite(x[i]))
          throw Invalid_input(path + ", byte " + std::to_string(84 + 50 * t + 12 + 12 * k + 4 * i) + ": point " + std::to_string(k) +
                              " of triangle " + std::to_string(t) + " has a non-finite coordinate (" + (x[i] != x[i] ? "NaN" : "infinite") + ")");
      }
      face[std::size_t(k)] = merged.index(x[0], x[1], x[2]);
    }
    faces.push_back(std::move(face));
  }
  points = std::move(pts);
  polygons = std::move(faces);
}

/// Reads an ASCII STL file: `solid [NAME]`, facets `facet normal NX NY NZ outer loop vertex X Y
/// Z (three times) endloop endfacet`, `endsolid [NAME]`, one solid or several in a row, tokens
/// separated by any white space; nothing else may follow.
template <class Point>
void read_ASCII_STL(const std::string& path, std::vector<Point>& points, std::vector<std::vector<std::size_t>>& polygons)
{
  Text_lines lines(path, false);
  std::size_t next = 0; // the next token of the current line
  auto token = [&](const char* what) -> const std::string& {
    while(next == lines.tokens().size())
    {
      if(!lines.next_line()) throw lines.error(std::string("the file ends where ") + what + " was expected");
      next = 0;
    }
    return lines.tokens()[next++];
  };
  auto expect = [&](const char* word) {
    const std::string& t = token(word);
    if(t != word) throw lines.error(std::string("expected '") + word + "', found '" + shown(t) + "'");
  };
  auto number = [&](bool finite) {
    const std::string& t = token("a number");
    double x = 0;
    if(!parse_real(t, x)) throw lines.error("'" + shown(t) + "' is not a number");
    if(finite && !std::isfinite(x))
      throw lines.error("the coordinate '" + shown(t) + "' is not finite (" + (x != x ? "NaN" : "infinite") + ")");
    return x;
  };
  std::vector<Point> pts;
  std::vector<std::vector<std::size_t>> faces;
  STL_points<Point> merged(pts);
  bool solid = false;
  for(;;)
  {
    if(next == lines.tokens().size())
    {
      if(!lines.next_content_line()) break;
      next = 0;
    }
    const std::string& t = lines.tokens()[next++];
    if(!solid)
    {
      if(t != "solid") throw lines.error("expected 'solid', found '" + shown(t) + "'");
      solid = true;
      next = lines.tokens().size(); // the rest of the line is its name
    }
    else if(t == "endsolid")
    {
      solid = false;
      next = lines.tokens().size();
    }
    else if(t == "facet")
    {
      expect("normal");
      for(int i = 0; i < 3; ++i) number(false); // the normal is not used
      expect("outer");
      expect("loop");
      std::vector<std::size_t> face(3);
      for(std::size_t k = 0; k < 3; ++k)
      {
        expect("vertex");
        const double x = number(true), y = number(true), z = number(true);
        face[k] = merged.index(x, y, z);
      }
      const std::string& end = token("'endloop'");
      if(end == "vertex") throw lines.error("a facet with more than 3 vertices (STL holds triangles)");
      if(end != "endloop") throw lines.error("expected 'endloop', found '" + shown(end) + "'");
      expect("endfacet");
      faces.push_back(std::move(face));
    }
    else
      throw lines.error("expected 'facet' or 'endsolid', found '" + shown(t) + "'");
  }
  if(solid) throw lines.error("the file ends before 'endsolid'");
  points = std::move(pts);
  polygons = std::move(faces);
}

/// Reads an STL file, binary or ASCII, into a polygon soup: the triangles in the file's order,
/// points merged when their coordinates are equal. A file is binary when it does not start with
/// `solid`, or when its size is exactly that of the triangle count at byte 80 (binary files
/// whose header starts with `solid` exist). Non-finite coordinates are refused here: points are
/// merged by their coordinates, which NaN cannot be.
/// \throws Invalid_input naming the line (the byte of a binary file) of the first fault.
template <class Point>
void read_STL_soup(const std::string& path, std::vector<Point>& points, std::vector<std::vector<std::size_t>>& polygons)
{
  const std::uintmax_t bytes = file_size(path);
  std::ifstream in(path, std::ios::binary);
  char head[84];
  in.read(head, 84);
  const std::size_t n = std::size_t(in.gcount());
  std::size_t i = 0;
  while(i < n && std::isspace(static_cast<unsigned char>(head[i]))) ++i;
  const bool solid = n >= i + 5 && std::string(head + i, 5) == "solid" &&
                     (n == i + 5 || std::isspace(static_cast<unsigned char>(head[i + 5])));
  bool binary_size = false;
  std::uintmax_t count = 0;
  if(n == 84)
  {
    const unsigned char* c = reinterpret_cast<const unsigned char*>(head) + 80;
    count = std::uintmax_t(c[0]) | (std::uintmax_t(c[1]) << 8) | (std::uintmax_t(c[2]) << 16) | (std::uintmax_t(c[3]) << 24);
    binary_size = count > 0 && bytes == 84 + 50 * count;
  }
  if(!solid || binary_size)
  {
    if(n < 84) throw Invalid_input(path + ": a binary STL file of " + std::to_string(bytes) + " bytes, less than its 84-byte header");
    read_binary_STL(path, bytes, points, polygons);
    return;
  }
  try
  {
    read_ASCII_STL(path, points, polygons);
  }
  catch(const Invalid_input& e)
  {
    // a binary file whose header starts with "solid" (some exporters write one) and whose
    // count does not match its size: say so, with the counts
    if(n < 84 || std::memchr(head, '\0', 84) == nullptr) throw;
    throw Invalid_input(std::string(e.what()) + " (read as ASCII STL, as it starts with 'solid'; as binary STL its header declares " +
                        std::to_string(count) + " triangles, 84 + 50 x " + std::to_string(count) + " = " +
                        std::to_string(84 + 50 * count) + " bytes, but the file has " + std::to_string(bytes) + ")");
  }
}

} // namespace internal
} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_INTERNAL_MESH_FILE_FRONT_END_H
