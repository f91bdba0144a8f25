// Crash-safe file writes: write a temporary beside the target, flush it to disk, rename.
#pragma once

#include <filesystem>
#include <string_view>

namespace snapid {

/// Replaces `file` with `content` atomically (readers see the old or the new file, never a mix).
/// Throws std::runtime_error naming the file when the write fails.
void writeFileAtomically(const std::filesystem::path& file, std::string_view content);

} // namespace snapid
