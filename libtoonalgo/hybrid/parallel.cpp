#include "toonalgo/hybrid/parallel.h"

#include <algorithm>
#include <cstdlib>
#include <thread>
#include <vector>

namespace toonalgo {

int hybridThreads()
{
    if (const char* env = std::getenv("TOONALGO_THREADS")) {
        const int n = std::atoi(env);
        if (n >= 1) return std::min(n, 64);
    }
    return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

void parallelChunks(int n, const std::function<void(int, int, int)>& fn)
{
    const int threads = std::max(1, std::min(hybridThreads(), n / 2048 + 1));
    if (threads == 1) {
        fn(0, 0, n);
        return;
    }
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) {
        const int begin = static_cast<int>(static_cast<long long>(n) * t / threads);
        const int end = static_cast<int>(static_cast<long long>(n) * (t + 1) / threads);
        pool.emplace_back(fn, t, begin, end);
    }
    for (auto& th : pool) th.join();
}

}  // namespace toonalgo
