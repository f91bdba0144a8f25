// SPDX-License-Identifier: Apache-2.0
// Process-wide allocator settings for training: applications call this once at start-up.
#pragma once

namespace snapid {

/// Training allocates and frees thousands of large numeric buffers (fold kernels, curve copies,
/// fPCA work matrices of 0.1-2 MB). glibc maps each buffer above 128 KB with mmap and returns it
/// on free, so every reuse page-faults: on a 393-trial training that was over half of the CPU
/// time. This keeps such buffers in the heap (mmap threshold 32 MB, trim threshold 512 MB).
/// Safe to call more than once; a no-op where the C library has no such settings.
void tuneAllocatorForTraining();

} // namespace snapid
