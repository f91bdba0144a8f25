// SPDX-License-Identifier: Apache-2.0
// The dataset folder's layout (formats.md, "Dataset folder") as reading (DatasetRead.cpp) and
// writing (Dataset.cpp) share it: names, the CSV columns, the state range and text helpers.
// Internal to snapid_method.
#pragma once

#include "method/Channel.h"

#include <array>
#include <filesystem>
#include <string>
#include <string_view>

namespace snapid::datasetfolder {

constexpr std::string_view kFormatName = "snapid-dataset";
constexpr int kFormatVersion = 1;
constexpr const char* kDatasetFile = "dataset.json";
constexpr const char* kTrialsFolder = "trials";
constexpr int kCsvColumnCount = 1 + kChannelCount;
constexpr std::array<std::string_view, kCsvColumnCount> kCsvColumns{"t",  "fx", "fy", "fz",
                                                                    "tx", "ty", "tz"};
constexpr std::string_view kCsvHeader = "t,fx,fy,fz,tx,ty,tz";
constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";
constexpr int kMinState = 1;
constexpr int kMaxState = 9;

/// `text` without leading and trailing blanks and tabs.
std::string_view trimmed(std::string_view text);
/// "\"text\"" for messages.
std::string inQuotes(std::string_view text);
/// A number for messages: shortest round-trip form.
std::string numberText(double value);
/// The whole file; DataError naming it when it cannot be read.
std::string readFileText(const std::filesystem::path& file);
/// Why `path` may not be a phase file path inside the dataset folder, or empty when it may.
std::string relativePathProblem(const std::string& path);
std::string normalisedRelativePath(const std::string& path);
/// Where the fallback swap keeps the previous version of `folder` for a moment.
std::filesystem::path previousVersionPath(const std::filesystem::path& folder);

} // namespace snapid::datasetfolder
