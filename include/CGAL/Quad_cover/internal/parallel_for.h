// Copyright (c) 2026 The CGAL Quad_cover package authors.
// All rights reserved.
//
// This file is part of the CGAL Quad_cover package: QuadCover parameterization with
// singularities of positive integral index, for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The CGAL Quad_cover package authors
#ifndef CGAL_QUAD_COVER_INTERNAL_PARALLEL_FOR_H
#define CGAL_QUAD_COVER_INTERNAL_PARALLEL_FOR_H

// A loop over [0, n) in contiguous chunks on the machine's cores (std::thread). Each index is
// computed by one call whatever the thread count, so a body that writes only its own indices
// gives results independent of the number of threads. The first exception a chunk throws is
// rethrown after all chunks end.

#include <algorithm>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace CGAL {
namespace Quad_cover {
namespace internal {

/// `body(begin, end, chunk)` for chunks of [0, n) of at least `grain` indices; `chunk` < the
/// returned chunk count, for per-chunk scratch space.
template <class Body>
void parallel_for(std::size_t n, std::size_t grain, const Body& body)
{
  const std::size_t cores = (std::max)(1u, std::thread::hardware_concurrency());
  const std::size_t chunks = (std::max)(std::size_t(1), (std::min)(cores, n / (std::max)(grain, std::size_t(1))));
  if(chunks == 1)
  {
    body(std::size_t(0), n, std::size_t(0));
    return;
  }
  std::vector<std::exception_ptr> error(chunks);
  std::vector<std::thread> threads;
  threads.reserve(chunks - 1);
  auto run = [&](std::size_t c) {
    try { body(n * c / chunks, n * (c + 1) / chunks, c); }
    catch(...) { error[c] = std::current_exception(); }
  };
  for(std::size_t c = 1; c < chunks; ++c) threads.emplace_back(run, c);
  run(0);
  for(std::thread& t : threads) t.join();
  for(const std::exception_ptr& e : error)
    if(e) std::rethrow_exception(e);
}

} // namespace internal
} // namespace Quad_cover
} // namespace CGAL

#endif
