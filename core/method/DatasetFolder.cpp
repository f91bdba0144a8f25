// SPDX-License-Identifier: Apache-2.0
#include "method/DatasetFolder.h"

#include "method/Error.h"
#include "method/MessageCatalogue.h"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <system_error>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace snapid::datasetfolder {

namespace fs = std::filesystem;

std::string_view trimmed(std::string_view text) {
    const auto isSpace = [](char c) { return c == ' ' || c == '\t'; };
    while (!text.empty() && isSpace(text.front())) text.remove_prefix(1);
    while (!text.empty() && isSpace(text.back())) text.remove_suffix(1);
    return text;
}

std::string inQuotes(std::string_view text) {
    constexpr size_t kMaxShown = 60;
    if (text.size() > kMaxShown) return "\"" + std::string(text.substr(0, kMaxShown)) + "...\"";
    return "\"" + std::string(text) + "\"";
}

/// Shortest text that reads back as exactly `value` (std::to_chars without a format).
std::string numberText(double value) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

std::string readFileText(const fs::path& file) {
    const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        const std::string error = systemErrorText(errno); // before anything else can change errno
        throw DataError(formatMessage("data.cannotOpen", {file.string(), error}));
    }
    std::string text;
    struct stat info {};
    if (::fstat(fd, &info) == 0 && info.st_size > 0) text.reserve(size_t(info.st_size));
    char chunk[1 << 16];
    for (;;) {
        const ssize_t got = ::read(fd, chunk, sizeof chunk);
        if (got < 0 && errno == EINTR) continue;
        if (got < 0) {
            const int error = errno;
            ::close(fd);
            throw DataError(formatMessage("data.cannotRead", {file.string(), systemErrorText(error)}));
        }
        if (got == 0) break;
        text.append(chunk, size_t(got));
    }
    ::close(fd);
    return text;
}

std::string relativePathProblem(const std::string& path) {
    if (path.empty()) return formatMessage("path.empty");
    if (path.find('\0') != std::string::npos) return formatMessage("path.nul");
    const fs::path p(path);
    if (p.has_root_directory() || p.has_root_name())
        return formatMessage("path.absolute", {inQuotes(path)});
    const fs::path normal = p.lexically_normal();
    if (!normal.empty() && *normal.begin() == "..")
        return formatMessage("path.leaves", {inQuotes(path)});
    if (!normal.has_filename() || normal == "." || normal.filename() == "..")
        return formatMessage("path.notAFile", {inQuotes(path)});
    if (normal == kDatasetFile) return formatMessage("path.datasetJson", {inQuotes(path)});
    return {};
}

std::string normalisedRelativePath(const std::string& path) {
    return fs::path(path).lexically_normal().generic_string();
}

fs::path previousVersionPath(const fs::path& folder) {
    return folder.parent_path() / (folder.filename().string() + ".snapid-previous");
}

} // namespace snapid::datasetfolder
