// SPDX-License-Identifier: Apache-2.0
// Crash-safe file writes: write a temporary beside the target, flush it to disk, rename.
#pragma once

#include <filesystem>
#include <string_view>

namespace snapid {

/// Replaces `file` with `content` atomically (readers see the old or the new file, never a mix).
/// Throws std::runtime_error naming the file when the write fails.
void writeFileAtomically(const std::filesystem::path& file, std::string_view content);

/// Creates or truncates `file`, writes `content` and flushes it to disk (fsync), without the
/// atomic replace: for files inside a folder that is itself swapped in atomically, or files no
/// reader looks at yet. Throws std::runtime_error naming the file.
void writeFileAndSync(const std::filesystem::path& file, std::string_view content);

/// Creates or truncates `file` and writes `content`, without flushing it: for many files that are
/// then flushed together by syncFileSystemOf(). Throws std::runtime_error naming the file.
void writeFileUnsynced(const std::filesystem::path& file, std::string_view content);

/// Flushes every file and directory of the file system holding `path` (Linux syncfs): one journal
/// commit instead of one per file, ~30x faster than fsync-ing a thousand files one by one.
/// Throws std::runtime_error naming the path.
void syncFileSystemOf(const std::filesystem::path& path);

/// Flushes a directory's entries to disk, so that files created or renamed in it survive a crash.
/// Throws std::runtime_error naming the directory.
void syncDirectory(const std::filesystem::path& directory);

/// Swaps two existing paths in one step (Linux renameat2 RENAME_EXCHANGE). Returns false when the
/// kernel or file system cannot exchange (nothing changed then); throws std::runtime_error on any
/// other failure.
bool exchangePaths(const std::filesystem::path& a, const std::filesystem::path& b);

/// A new, unused name beside `target` for a temporary file or folder:
/// `.<name>.snapid-tmp-<pid>-<n>-<random>` in the same directory (so a rename stays on one file
/// system). Loaders never look at such names.
std::filesystem::path temporarySiblingPath(const std::filesystem::path& target);

/// Removes the temporaries (see temporarySiblingPath) in `directory` left by processes that are no
/// longer running, e.g. killed in the middle of a save. Temporaries of live processes are kept.
/// Returns how many were removed; errors are ignored (cleanup is best effort).
int removeStaleTemporaries(const std::filesystem::path& directory);

} // namespace snapid
