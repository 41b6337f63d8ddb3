// toonalgo/hybrid/parallel.h — splitting a loop over the machine's cores (std::thread, no pool).
#pragma once

#include <functional>

namespace toonalgo {

// Threads the hybrid toolset uses: hardware concurrency (at least 1), or TOONALGO_THREADS when set.
int hybridThreads();
// Calls fn(part, begin, end) for contiguous chunks of [0, n), one per thread, and waits; part < hybridThreads().
void parallelChunks(int n, const std::function<void(int part, int begin, int end)>& fn);

}  // namespace toonalgo
