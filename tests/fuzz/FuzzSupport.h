// SPDX-License-Identifier: Apache-2.0
// Shared by the fuzz targets: the input as text, a scratch folder for the file-based readers, and
// the rule every target checks: bad input is refused with the parser's own error type; any other
// exception (or a crash, or a sanitizer report) is a finding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <span>
#include <string>
#include <string_view>
#include <unistd.h>

namespace snapid::fuzz {

inline std::string_view text(const std::uint8_t* data, std::size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

inline std::span<const std::uint8_t> bytes(const std::uint8_t* data, std::size_t size) { return {data, size}; }

/// A folder of this process, removed at exit.
inline const std::filesystem::path& scratchFolder() {
    static const std::filesystem::path folder = [] {
        const char* base = std::getenv("TMPDIR");
        auto path = std::filesystem::path(base ? base : "/tmp") / ("snapid-fuzz-" + std::to_string(::getpid()));
        std::filesystem::create_directories(path);
        std::atexit([] {
            std::error_code ec;
            std::filesystem::remove_all(scratchFolder(), ec);
        });
        return path;
    }();
    return folder;
}

inline void writeFile(const std::filesystem::path& file, std::string_view content) {
    std::filesystem::create_directories(file.parent_path());
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
}

/// Splits the input at the first `separator` byte: the head selects or configures, the rest is data.
inline std::pair<std::string_view, std::string_view> splitAt(std::string_view input, char separator) {
    const auto at = input.find(separator);
    if (at == std::string_view::npos) return {{}, input};
    return {input.substr(0, at), input.substr(at + 1)};
}

} // namespace snapid::fuzz
