// SPDX-License-Identifier: Apache-2.0
// A file's bytes as a string and back, for the suites that edit the files they read
// (tst_dataset_* through DatasetFixtures.h, tst_modelformat_* through ModelFormatFixtures.h).
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace snapid::testing {

inline std::string readAll(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

/// Replaces `file` with `text` (its folder made when missing).
inline void writeText(const std::filesystem::path& file, const std::string& text) {
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
}

} // namespace snapid::testing
