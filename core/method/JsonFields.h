// SPDX-License-Identifier: Apache-2.0
// Reading one JSON object of a settings or description file field by field, with errors that name
// the file and the field ("FILE: field robot.host: must be a string") and typo detection.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <set>
#include <string>

namespace snapid {

/// The deepest nesting of arrays and objects any SnapID JSON file may have (the formats use at
/// most 6 levels; user extras may add some). Deeper documents are refused before a value is built,
/// because copying and comparing nlohmann values recurse once per level.
constexpr int kMaxJsonDepth = 64;
/// The largest JSON file readJsonFile reads (a dataset.json of 10^5 trials is about 20 MB).
constexpr std::uintmax_t kMaxJsonFileBytes = std::uintmax_t(256) << 20;

/// Parses a JSON document; a syntax error throws DataError "FILE:LINE:COLUMN: JSON syntax error ...",
/// like a compiler's (the format every SnapID file error uses), and so does nesting deeper than
/// kMaxJsonDepth ("FILE:LINE:COLUMN: JSON nesting deeper than 64 levels").
nlohmann::json parseJsonText(const std::string& text, const std::string& file);
/// Reads and parses a whole file; `what` names it in the open error ("the model file"). A file
/// larger than kMaxJsonFileBytes is refused before it is read.
nlohmann::json readJsonFile(const std::filesystem::path& file, const std::string& what);

/// A reader of one JSON object. `where` names the file (and, for nested objects, the reader
/// carries the field path). Required getters throw snapid::DataError when the key is missing or
/// mistyped; the getters with a fallback return it when the key is absent (but still reject a
/// mistyped value). rejectUnknownKeys() throws for every key no getter asked for, so a misspelt
/// setting fails loudly instead of being ignored.
class JsonFields {
public:
    /// Throws DataError when `object` is not a JSON object.
    JsonFields(const nlohmann::json& object, std::string where, std::string path = {});

    bool has(const std::string& key) const;

    double number(const std::string& key);
    double number(const std::string& key, double fallback);
    int integer(const std::string& key);
    int integer(const std::string& key, int fallback);
    bool boolean(const std::string& key);
    bool boolean(const std::string& key, bool fallback);
    /// An integer in 0..2^64-1 (seeds).
    std::uint64_t unsignedInteger(const std::string& key);
    std::string text(const std::string& key);
    std::string text(const std::string& key, const std::string& fallback);
    /// The raw value of a required key (marked as read).
    const nlohmann::json& value(const std::string& key);
    /// A reader of the nested object `key` (required).
    JsonFields object(const std::string& key);

    /// Checks the document's "format" and "version" keys: "format" must be `format` and "version"
    /// exactly `version` (DataError naming the field otherwise).
    void requireFormat(const std::string& format, int version);

    /// Throws DataError naming the first key of the object that no getter read.
    void rejectUnknownKeys() const;
    /// Throws DataError "WHERE: field PATH.KEY: WHAT".
    [[noreturn]] void fail(const std::string& key, const std::string& what) const;
    /// "PATH.KEY" (or "KEY" at the top level).
    std::string fieldName(const std::string& key) const;
    const std::string& where() const { return _where; }

private:
    const nlohmann::json* find(const std::string& key);

    const nlohmann::json& _object;
    std::string _where;
    std::string _path;
    std::set<std::string> _read;
};

} // namespace snapid
