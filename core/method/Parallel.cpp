// SPDX-License-Identifier: Apache-2.0
#include "method/Parallel.h"

#include "method/Error.h"

#include <algorithm>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace snapid {

int resolveThreadCount(int requested) {
    if (requested > 0) return requested;
    const unsigned hw = std::thread::hardware_concurrency();
    return hw == 0 ? 1 : static_cast<int>(hw);
}

void parallelFor(int count, int threads, const std::function<void(int)>& body,
                 const std::atomic<bool>* cancel) {
    if (count <= 0) return;
    const int workers = std::min(resolveThreadCount(threads), count);
    std::atomic<int> next{0};
    std::atomic<bool> failed{false};
    std::exception_ptr firstError;
    std::mutex errorMutex;

    auto work = [&] {
        // Dynamic scheduling: candidate splits differ a lot in cost, so static chunks would idle.
        for (;;) {
            if (failed.load(std::memory_order_relaxed)) return;
            if (cancel && cancel->load(std::memory_order_relaxed)) return;
            const int i = next.fetch_add(1, std::memory_order_relaxed);
            if (i >= count) return;
            try {
                body(i);
            } catch (...) {
                std::lock_guard lock(errorMutex);
                if (!firstError) firstError = std::current_exception();
                failed = true;
                return;
            }
        }
    };

    if (workers <= 1) {
        work();
    } else {
        std::vector<std::thread> pool;
        pool.reserve(static_cast<size_t>(workers - 1));
        for (int w = 1; w < workers; ++w) pool.emplace_back(work);
        work();
        for (auto& t : pool) t.join();
    }
    if (firstError) std::rethrow_exception(firstError);
    if (cancel && cancel->load()) throw Cancelled();
}

} // namespace snapid
