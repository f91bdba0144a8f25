// SPDX-License-Identifier: Apache-2.0
#include "project/RegistryEntry.h"

#include "method/Error.h"
#include "method/JsonField.h"

#include <algorithm>

namespace snapid::project {

using nlohmann::json;

bool isKnownModelSource(const std::string& source) {
    return source == "trained" || source == "edited" || source == "imported";
}

json registryEntryJson(const RegistryEntry& entry) {
    return {{"format", kRegistryEntryFormat},
            {"format_version", kRegistryEntryFormatVersion},
            {"version", entry.version},
            {"deployed_at", entry.deployedAt},
            {"source", entry.source},
            {"note", entry.note},
            {"dataset_digest", entry.datasetDigest},
            {"model_file", "model.json"},
            {"settings", entry.settings.is_null() ? json::object() : entry.settings},
            {"report", entry.report}};
}

ReportSummary reportSummary(const json& report, const std::string& file) {
    ReportSummary summary;
    if (report.is_null()) return summary;
    const snapid::JsonField fields(report, file, "report");
    if (const auto rate = fields.find("success_rate")) summary.successRate = rate->number();
    if (const auto method = fields.find("method")) summary.method = method->text();
    return summary;
}

RegistryEntry registryEntryFromJson(const json& document, const std::string& file) {
    snapid::JsonField fields(document, file);
    if (fields.text("format") != kRegistryEntryFormat)
        fields.fail("format", snapid::formatMessage("json.expectedQuoted", {kRegistryEntryFormat}));
    const int formatVersion = fields.integer("format_version");
    if (formatVersion != kRegistryEntryFormatVersion)
        fields.fail("format_version",
                    snapid::formatMessage("json.versionNotSupported",
                                          {std::to_string(formatVersion), std::to_string(kRegistryEntryFormatVersion)}));
    RegistryEntry entry;
    entry.version = fields.integer("version");
    if (entry.version < 1) fields.fail("version", snapid::formatMessage("registry.version"));
    entry.deployedAt = fields.text("deployed_at");
    entry.source = fields.text("source");
    if (!isKnownModelSource(entry.source))
        fields.fail("source", snapid::formatMessage("registry.source", {entry.source}));
    entry.note = fields.text("note", "");
    entry.datasetDigest = fields.text("dataset_digest", "");
    const bool hex = std::all_of(entry.datasetDigest.begin(), entry.datasetDigest.end(),
                                 [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); });
    if (!entry.datasetDigest.empty() && (entry.datasetDigest.size() != 64 || !hex))
        fields.fail("dataset_digest", snapid::formatMessage("registry.digest"));
    if (fields.has("model_file") && fields.text("model_file") != "model.json")
        fields.fail("model_file", snapid::formatMessage("json.expectedQuoted", {"model.json"}));
    entry.settings = fields.has("settings") ? fields.member("settings").value() : json::object();
    if (!entry.settings.is_object()) fields.child("settings").requireObject();
    entry.report = fields.has("report") ? fields.member("report").value() : json();
    if (!entry.report.is_null() && !entry.report.is_object())
        fields.fail("report", snapid::formatMessage("registry.report", {fields.child("report").describe()}));
    reportSummary(entry.report, file); // a mistyped success rate or method fails here, naming the file
    return entry;
}

RegistryEntry readRegistryEntry(const std::filesystem::path& file) {
    return registryEntryFromJson(snapid::readJsonFile(file, snapid::formatMessage("file.registryEntry")), file.string());
}

} // namespace snapid::project
