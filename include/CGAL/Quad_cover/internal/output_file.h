// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_INTERNAL_OUTPUT_FILE_H
#define CGAL_QUAD_COVER_INTERNAL_OUTPUT_FILE_H

// Every output file of the package is written one way:
// - the path is followed through symbolic links: the file written is the link's target (created
//   if it does not exist), the link stays;
// - an existing directory is an error;
// - an existing special file (a device, a pipe) is written directly, never replaced;
// - anything else is written to a temporary next to the file, flushed, checked and renamed over
//   it: a failed write (full disk, I/O error) leaves the old file or nothing, never a partial one,
//   and is an error.

#include <CGAL/Quad_cover/errors.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace CGAL {
namespace Quad_cover {
namespace internal {

// Where the content of `path` goes (see the file comment); `direct`: a special file.
// \throws Invalid_input for a directory or a link that cannot be resolved.
inline std::string output_target(const std::string& path, const std::string& who, bool& direct)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path p(path);
  const fs::file_status link = fs::symlink_status(p, ec);
  const fs::file_status st = fs::status(p, ec);
  if(fs::is_directory(st)) throw Invalid_input(who + ": cannot write '" + path + "': it is a directory");
  direct = fs::exists(st) && !fs::is_regular_file(st);
  if(!fs::is_symlink(link)) return path;
  // a link to a file that does not exist yet: that file is created
  const fs::path target = fs::exists(st) ? fs::canonical(p, ec) : fs::weakly_canonical(p.parent_path() / fs::read_symlink(p, ec), ec);
  if(ec || fs::is_symlink(fs::symlink_status(target)))
    throw Invalid_input(who + ": cannot resolve the symbolic link '" + path + "'");
  return target.string();
}

class Output_file
{
public:
  Output_file(const std::string& path, const std::string& who, std::ios::openmode mode = std::ios::out)
    : path_(path), who_(who)
  {
    target_ = output_target(path, who, direct_);
    tmp_ = direct_ ? target_ : target_ + ".part";
    out_.open(tmp_, mode | std::ios::trunc);
    if(!out_) throw Invalid_input(who_ + ": cannot write '" + path_ + "'");
  }
  Output_file(const Output_file&) = delete;
  Output_file& operator=(const Output_file&) = delete;
  ~Output_file()
  {
    if(done_) return;
    out_.close();
    if(!direct_) std::remove(tmp_.c_str());
  }
  std::ostream& stream() { return out_; }
  // Completes the file; \throws Invalid_input if any write failed.
  void commit()
  {
    out_.flush();
    const bool written = bool(out_);
    out_.close();
    if(!written || !out_ || (!direct_ && std::rename(tmp_.c_str(), target_.c_str()) != 0))
    {
      if(!direct_) std::remove(tmp_.c_str());
      done_ = true;
      throw Invalid_input(who_ + ": cannot write '" + path_ + "' (a write failed: full disk or I/O error)");
    }
    done_ = true;
  }

private:
  std::string path_, who_, target_, tmp_;
  bool direct_ = false, done_ = false;
  std::ofstream out_;
};

// Fails early, before any work, if `path` cannot be written: a directory, a broken link, a
// folder that does not exist or is not writable.
inline void check_output_path(const std::string& path)
{
  bool direct = false;
  const std::string target = output_target(path, "output", direct);
  if(direct)
  {
    std::ofstream probe(target, std::ios::app);
    if(!probe) throw Invalid_input("cannot write '" + path + "'");
    return;
  }
  const std::string tmp = target + ".part";
  {
    std::ofstream probe(tmp);
    if(!probe) throw Invalid_input("cannot write '" + path + "'");
  }
  std::remove(tmp.c_str());
}

} // namespace internal
} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_INTERNAL_OUTPUT_FILE_H
