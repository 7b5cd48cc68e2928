// Splits [0, count) into one contiguous range per hardware thread and runs fn(begin, end)
// on each, for loops over cells or faces whose iterations are independent.
#pragma once

#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace facetray::mesh {

// How many ranges parallelFor(count, ...) uses: at most one per hardware thread, and none
// smaller than minPerRange items (threads are not worth starting for a few cells).
inline size_t parallelRanges(size_t count, size_t minPerRange = 16384) {
    const size_t threads = std::max(1u, std::thread::hardware_concurrency());
    return std::max<size_t>(1, std::min(threads, count / minPerRange));
}

template <typename Fn>
void parallelFor(size_t count, Fn&& fn, size_t minPerRange = 16384) {
    const size_t ranges = parallelRanges(count, minPerRange);
    if (ranges == 1) {
        fn(size_t(0), count, size_t(0));
        return;
    }
    std::vector<std::thread> workers;
    for (size_t r = 1; r < ranges; ++r) workers.emplace_back([&, r] { fn(count * r / ranges, count * (r + 1) / ranges, r); });
    fn(size_t(0), count / ranges, size_t(0));
    for (std::thread& w : workers) w.join();
}

}  // namespace facetray::mesh
