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
// - an existing special file (a device, a pipe, a terminal) is written directly, never replaced,
//   and so is a file reached through an open descriptor (/dev/stdout, /proc/self/fd/N): it is
//   appended to, as a shell's `>>` would;
// - anything else is written to a temporary of its own next to the file (created exclusively,
//   with a name unique to the run, "FILE.part-XXXXXX"), flushed, checked and renamed over it: a
//   failed write (full disk, I/O error) leaves the old file or nothing, never a partial one, and
//   is an error. No other file is ever truncated or removed: two runs writing the same file each
//   have their own temporary, and a file of the caller named "FILE.part" is not touched.
// The temporaries being written are listed for remove_temporaries_on_signals(), which a program
// calls once to have them removed when SIGINT, SIGTERM or SIGHUP ends it.

#include <CGAL/Quad_cover/errors.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include <fcntl.h>
#include <sys/stat.h>
#if defined(_WIN32)
#include <io.h>
#include <random>
#else
#include <unistd.h>
#endif

namespace CGAL {
namespace Quad_cover {
namespace internal {

// ------------------------------------------------------------------------------------------
// The temporaries being written, for the signal handler: a fixed table of slots, each the path
// of one temporary or null. Atomic pointers are lock-free, so the handler may read them.

constexpr std::size_t max_listed_temporaries = 64;
inline std::atomic<const char*> listed_temporaries[max_listed_temporaries];

inline void list_temporary(const char* path)
{
  for(std::atomic<const char*>& slot : listed_temporaries)
  {
    const char* expected = nullptr;
    if(slot.compare_exchange_strong(expected, path)) return;
  }
  // more than 64 files written at once: this one is not removed on a signal
}

inline void unlist_temporary(const char* path)
{
  for(std::atomic<const char*>& slot : listed_temporaries)
  {
    const char* expected = path;
    if(slot.compare_exchange_strong(expected, nullptr)) return;
  }
}

// Removes the listed temporaries and ends the program with the signal's default action. Only
// async-signal-safe calls: unlink(), signal(), raise().
inline void remove_temporaries_and_reraise(int sig)
{
  for(std::atomic<const char*>& slot : listed_temporaries)
  {
    const char* path = slot.exchange(nullptr);
#if defined(_WIN32)
    if(path != nullptr) ::_unlink(path);
#else
    if(path != nullptr) ::unlink(path);
#endif
  }
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

/// Installs a handler of SIGINT, SIGTERM (and SIGHUP where it exists) that removes the
/// temporaries of the output files being written, then ends the program as the signal would
/// have. A signal the program ignores (`nohup`) stays ignored.
inline void remove_temporaries_on_signals()
{
#if defined(_WIN32)
  const int signals[] = {SIGINT, SIGTERM};
#else
  const int signals[] = {SIGINT, SIGTERM, SIGHUP};
#endif
  for(int sig : signals)
  {
    void (*previous)(int) = std::signal(sig, remove_temporaries_and_reraise);
    if(previous == SIG_IGN) std::signal(sig, SIG_IGN);
  }
}

// ------------------------------------------------------------------------------------------
// Paths

// Whether `path`, or a link on the way from it to a file, names an open descriptor of the
// process (/dev/stdout, /dev/fd/N, /proc/self/fd/N): what it reaches is the caller's to write
// into, not to replace.
inline bool through_open_descriptor(const std::string& path)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path p(path);
  for(int hop = 0; hop < 40; ++hop)
  {
    const std::string s = p.lexically_normal().string();
    if(s.compare(0, 8, "/dev/fd/") == 0 || (s.compare(0, 6, "/proc/") == 0 && s.find("/fd/") != std::string::npos))
      return true;
    if(!fs::is_symlink(fs::symlink_status(p, ec))) return false;
    const fs::path next = fs::read_symlink(p, ec);
    if(ec) return false;
    p = next.is_absolute() ? next : p.parent_path() / next;
  }
  return false;
}

// Where the content of `path` goes (see the file comment); `direct`: written in place.
// \throws Invalid_input for a directory or a link that cannot be resolved.
inline std::string output_target(const std::string& path, const std::string& who, bool& direct)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path p(path);
  const fs::file_status link = fs::symlink_status(p, ec);
  const fs::file_status st = fs::status(p, ec);
  if(fs::is_directory(st)) throw Invalid_input(who + ": cannot write '" + path + "': it is a directory");
  direct = (fs::exists(st) && !fs::is_regular_file(st)) || through_open_descriptor(path);
  if(direct || !fs::is_symlink(link)) return path; // a special file is opened through its links
  // a link to a file that does not exist yet: that file is created
  const fs::path target = fs::exists(st) ? fs::canonical(p, ec) : fs::weakly_canonical(p.parent_path() / fs::read_symlink(p, ec), ec);
  if(ec || fs::is_symlink(fs::symlink_status(target)))
    throw Invalid_input(who + ": cannot resolve the symbolic link '" + path + "'");
  return target.string();
}

// The permissions of a new file: 0666 less the process's umask, as the files opened by a stream.
inline unsigned new_file_mode()
{
#if defined(_WIN32)
  return 0666;
#else
  static const unsigned mode = [] {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    return unsigned(0666 & ~mask);
  }();
  return mode;
#endif
}

// Creates a new, empty file "TARGET.part-XXXXXX" (exclusively: an existing file is never
// opened) and returns its name; "" if the folder cannot be written.
inline std::string create_temporary(const std::string& target)
{
#if defined(_WIN32)
  std::random_device seed;
  std::mt19937_64 random(seed());
  for(int attempt = 0; attempt < 100; ++attempt)
  {
    const std::string name = target + ".part-" + std::to_string(random() % 1000000000ULL);
    if(std::FILE* f = std::fopen(name.c_str(), "wx")) { std::fclose(f); return name; }
    if(errno != EEXIST) return std::string();
  }
  return std::string();
#else
  std::string name = target + ".part-XXXXXX";
  int fd = ::mkstemp(&name[0]);
  if(fd < 0 && errno == ENAMETOOLONG) // a file name near the limit: a short one in the same folder
  {
    const std::size_t slash = target.find_last_of('/');
    name = (slash == std::string::npos ? std::string() : target.substr(0, slash + 1)) + ".quad_cover.part-XXXXXX";
    fd = ::mkstemp(&name[0]);
  }
  if(fd < 0) return std::string();
  ::fchmod(fd, mode_t(new_file_mode()));
  ::close(fd);
  return name;
#endif
}

inline void remove_file(const std::string& path)
{
  std::remove(path.c_str());
}

// ------------------------------------------------------------------------------------------

class Output_file
{
public:
  Output_file(const std::string& path, const std::string& who, std::ios::openmode mode = std::ios::out)
    : path_(path), who_(who)
  {
    target_ = output_target(path, who, direct_);
    if(direct_)
    {
      tmp_ = target_;
      out_.open(tmp_, mode | std::ios::app);
    }
    else
    {
      tmp_ = create_temporary(target_);
      if(tmp_.empty()) throw Invalid_input(who_ + ": cannot write '" + path_ + "'");
      list_temporary(tmp_.c_str());
      out_.open(tmp_, mode | std::ios::trunc); // our own new, empty file
    }
    if(!out_)
    {
      discard();
      throw Invalid_input(who_ + ": cannot write '" + path_ + "'");
    }
  }
  Output_file(const Output_file&) = delete;
  Output_file& operator=(const Output_file&) = delete;
  ~Output_file()
  {
    if(done_) return;
    out_.close();
    discard();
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
      discard();
      throw Invalid_input(who_ + ": cannot write '" + path_ + "' (a write failed: full disk or I/O error)");
    }
    if(!direct_) unlist_temporary(tmp_.c_str());
    done_ = true;
  }

private:
  // removes the temporary (never a special file written in place)
  void discard()
  {
    done_ = true;
    if(direct_ || tmp_.empty()) return;
    remove_file(tmp_);
    unlist_temporary(tmp_.c_str());
  }

  std::string path_, who_, target_, tmp_;
  bool direct_ = false, done_ = false;
  std::ofstream out_;
};

// Fails early, before any work, if `path` cannot be written: a directory, a broken link, a
// folder that does not exist or is not writable. Creates and removes a temporary of its own.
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
  const std::string tmp = create_temporary(target);
  if(tmp.empty()) throw Invalid_input("cannot write '" + path + "'");
  remove_file(tmp);
}

// ------------------------------------------------------------------------------------------
// Which file a path names, to tell whether two paths are one file.

struct File_identity
{
  bool exists = false;  // then `device` and `inode` say which file
  bool special = false; // an existing file that is not a regular one (a device, a pipe, a directory)
  unsigned long long device = 0, inode = 0;
  std::string path;     // absolute, normalized, links resolved as far as they exist
};

inline File_identity file_identity(const std::string& path)
{
  namespace fs = std::filesystem;
  File_identity id;
  std::error_code ec;
  const fs::path absolute = fs::absolute(fs::path(path), ec);
  const fs::path canonical = fs::weakly_canonical(ec ? fs::path(path) : absolute, ec);
  id.path = (ec ? absolute.lexically_normal() : canonical).string();
  struct stat st;
  if(::stat(path.c_str(), &st) == 0)
  {
    id.exists = true;
    id.special = !S_ISREG(st.st_mode);
    id.device = static_cast<unsigned long long>(st.st_dev);
    id.inode = static_cast<unsigned long long>(st.st_ino);
  }
  return id;
}

// Whether the two regular files (or paths of files to come) are one: the same file when both
// exist, else the same absolute path. Special files are never "one file" with another path here:
// they are written in place, and several outputs may go to one terminal or to /dev/null.
inline bool same_file(const File_identity& a, const File_identity& b)
{
  if(a.special || b.special) return false;
  if(a.exists && b.exists) return a.device == b.device && a.inode == b.inode;
  return a.path == b.path;
}

} // namespace internal
} // namespace Quad_cover
} // namespace CGAL

#endif // CGAL_QUAD_COVER_INTERNAL_OUTPUT_FILE_H
