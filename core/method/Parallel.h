// SPDX-License-Identifier: Apache-2.0
// A small parallel-for over indices on std::thread, with cancellation and exception transport.
#pragma once

#include <atomic>
#include <functional>

namespace snapid {

/// Number of worker threads to use for `requested` (0 or less: all hardware threads).
int resolveThreadCount(int requested);

/// Calls body(i) for i in [0, count) on `threads` threads. Each index runs exactly once; results
/// are deterministic when body writes only to slot i. The first exception thrown by a body is
/// rethrown here after all workers stop; `cancel` (may be null) stops the loop early and throws
/// Cancelled.
void parallelFor(int count, int threads, const std::function<void(int)>& body,
                 const std::atomic<bool>* cancel = nullptr);

} // namespace snapid
