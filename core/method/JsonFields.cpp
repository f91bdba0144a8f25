// SPDX-License-Identifier: Apache-2.0
#include "method/JsonFields.h"

#include "method/Error.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>

namespace snapid {

namespace {

/// "LINE:COLUMN" of a 0-based byte offset.
std::string lineAndColumn(const std::string& text, size_t offset) {
    offset = std::min(offset, text.size());
    const auto lineStart = text.rfind('\n', offset == 0 ? std::string::npos : offset - 1);
    const size_t line = 1 + static_cast<size_t>(std::count(text.begin(),
                                                           text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
    const size_t column = lineStart == std::string::npos ? offset + 1 : offset - lineStart;
    return std::to_string(line) + ":" + std::to_string(column);
}

/// Byte offset of the bracket that opens level kMaxJsonDepth + 1, or npos. Strings are skipped
/// (a bracket inside one is text); syntax errors are left to the parser.
size_t tooDeepAt(const std::string& text) {
    int depth = 0;
    bool inString = false;
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (inString) {
            if (c == '\\') ++i;
            else if (c == '"') inString = false;
        } else if (c == '"') {
            inString = true;
        } else if (c == '[' || c == '{') {
            if (++depth > kMaxJsonDepth) return i;
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
    return std::string::npos;
}

} // namespace

nlohmann::json parseJsonText(const std::string& text, const std::string& file) {
    if (const size_t at = tooDeepAt(text); at != std::string::npos)
        throw DataError(file + ":" + lineAndColumn(text, at) + ": JSON nesting deeper than " +
                        std::to_string(kMaxJsonDepth) + " levels");
    try {
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        // nlohmann's byte is the 1-based position of the last character read.
        const std::string what = e.what();
        const auto detail = what.find("syntax error");
        throw DataError(file + ":" + lineAndColumn(text, e.byte == 0 ? 0 : e.byte - 1) + ": JSON " +
                        (detail == std::string::npos ? what : what.substr(detail)));
    } catch (const nlohmann::json::exception& e) {
        // Number overflow (1e999) and the like: no position in the exception, so find the token.
        const std::string what = e.what();
        std::string position;
        const auto open = what.find('\'');
        const auto close = what.rfind('\'');
        if (open != std::string::npos && close > open + 1) {
            const auto at = text.find(what.substr(open + 1, close - open - 1));
            if (at != std::string::npos) position = ":" + lineAndColumn(text, at);
        }
        throw DataError(file + position + ": invalid JSON: " + what);
    }
}

nlohmann::json readJsonFile(const std::filesystem::path& file, const std::string& what) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw DataError(file.string() + ": cannot open " + what);
    std::error_code ec;
    if (const auto size = std::filesystem::file_size(file, ec); !ec && size > kMaxJsonFileBytes)
        throw DataError(file.string() + ": " + what + " is " + std::to_string(size >> 20) +
                        " MiB, more than the " + std::to_string(kMaxJsonFileBytes >> 20) + " MiB a SnapID JSON file may have");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw DataError(file.string() + ": cannot read " + what);
    return parseJsonText(text, file.string());
}

JsonFields::JsonFields(const nlohmann::json& object, std::string where, std::string path)
    : _object(object), _where(std::move(where)), _path(std::move(path)) {
    if (!_object.is_object()) {
        if (_path.empty()) throw DataError(_where + ": the document must be a JSON object");
        throw DataError(_where + ": field " + _path + ": must be an object");
    }
}

bool JsonFields::has(const std::string& key) const { return _object.contains(key); }

std::string JsonFields::fieldName(const std::string& key) const {
    return _path.empty() ? key : _path + "." + key;
}

void JsonFields::fail(const std::string& key, const std::string& what) const {
    throw DataError(_where + ": field " + fieldName(key) + ": " + what);
}

const nlohmann::json* JsonFields::find(const std::string& key) {
    const auto it = _object.find(key);
    if (it == _object.end()) return nullptr;
    _read.insert(key);
    return &*it;
}

const nlohmann::json& JsonFields::value(const std::string& key) {
    const nlohmann::json* v = find(key);
    if (!v) fail(key, "is missing");
    return *v;
}

double JsonFields::number(const std::string& key) {
    const nlohmann::json& v = value(key);
    if (!v.is_number()) fail(key, "must be a number");
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(key, "must be finite");
    return d;
}

double JsonFields::number(const std::string& key, double fallback) {
    return has(key) ? number(key) : fallback;
}

int JsonFields::integer(const std::string& key) {
    const nlohmann::json& v = value(key);
    if (!v.is_number_integer()) fail(key, "must be an integer");
    const auto i = v.get<long long>();
    if (i < std::numeric_limits<int>::min() || i > std::numeric_limits<int>::max())
        fail(key, "is out of range");
    return static_cast<int>(i);
}

int JsonFields::integer(const std::string& key, int fallback) {
    return has(key) ? integer(key) : fallback;
}

std::uint64_t JsonFields::unsignedInteger(const std::string& key) {
    const nlohmann::json& v = value(key);
    if (!v.is_number_unsigned())
        fail(key, "must be an integer in 0.." + std::to_string(std::numeric_limits<std::uint64_t>::max()));
    return v.get<std::uint64_t>();
}

void JsonFields::requireFormat(const std::string& format, int version) {
    if (text("format") != format) fail("format", "expected \"" + format + "\"");
    if (integer("version") != version) fail("version", "only version " + std::to_string(version) + " is known");
}

bool JsonFields::boolean(const std::string& key) {
    const nlohmann::json& v = value(key);
    if (!v.is_boolean()) fail(key, "must be true or false");
    return v.get<bool>();
}

bool JsonFields::boolean(const std::string& key, bool fallback) {
    return has(key) ? boolean(key) : fallback;
}

std::string JsonFields::text(const std::string& key) {
    const nlohmann::json& v = value(key);
    if (!v.is_string()) fail(key, "must be a string");
    return v.get<std::string>();
}

std::string JsonFields::text(const std::string& key, const std::string& fallback) {
    return has(key) ? text(key) : fallback;
}

JsonFields JsonFields::object(const std::string& key) {
    return JsonFields(value(key), _where, fieldName(key));
}

void JsonFields::rejectUnknownKeys() const {
    for (auto it = _object.begin(); it != _object.end(); ++it)
        if (!_read.count(it.key())) fail(it.key(), "is not a known field (misspelt?)");
}

} // namespace snapid
