// SPDX-License-Identifier: Apache-2.0
// One deployed model version of the registry: what models/vNNNN/entry.json holds.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>

namespace snapid::project {

struct RegistryEntry {
    int version = 0;            ///< 1, 2, 3 ... (the folder models/v0001, ...)
    std::string deployedAt;     ///< ISO 8601 UTC
    std::string note;
    std::string source;         ///< "trained", "edited" (tree editor) or "imported"
    std::string datasetDigest;  ///< SHA-256 (hex) of the training dataset's content, or ""
    nlohmann::json settings;    ///< the TrainingSettings JSON (as in the model file)
    nlohmann::json report;      ///< validation summary (validationReportJson), or null
};

/// What an entry's validation report records at a glance, each when present.
struct ReportSummary {
    std::optional<double> successRate; ///< report.success_rate (0..1)
    std::optional<std::string> method; ///< report.method
};

/// Reads a report (validationReportJson's object, or null); `file` names it in errors
/// ("FILE: report.success_rate: expected a number, got \"high\"").
ReportSummary reportSummary(const nlohmann::json& report, const std::string& file);

/// entry.json's format name and version.
inline constexpr const char* kRegistryEntryFormat = "snapid-model-entry";
inline constexpr int kRegistryEntryFormatVersion = 1;

/// True for the sources an entry may name.
bool isKnownModelSource(const std::string& source);

/// The entry.json document.
nlohmann::json registryEntryJson(const RegistryEntry& entry);

/// Reads an entry document; `file` names it in errors ("FILE: source: ...").
RegistryEntry registryEntryFromJson(const nlohmann::json& document, const std::string& file);

/// Reads and checks models/vNNNN/entry.json. Throws snapid::DataError naming the file and field.
RegistryEntry readRegistryEntry(const std::filesystem::path& file);

} // namespace snapid::project
