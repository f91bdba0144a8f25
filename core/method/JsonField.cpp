// SPDX-License-Identifier: Apache-2.0
#include "method/JsonField.h"

#include <algorithm>
#include <fstream>
#include <iterator>

namespace snapid {

std::string jsonNumberText(double d) {
    if (std::isnan(d)) return "nan";
    if (std::isinf(d)) return d > 0 ? "inf" : "-inf";
    if (d == std::trunc(d) && std::abs(d) < 1e15) return std::to_string(static_cast<long long>(d));
    return nlohmann::json(d).dump();
}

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
        throw DataError(formatMessage("json.tooDeep", {file, lineAndColumn(text, at), std::to_string(kMaxJsonDepth)}));
    try {
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        // nlohmann's byte is the 1-based position of the last character read.
        // Catalogue messages with the library's detail as their technical tail.
        const std::string what = e.what(), where = lineAndColumn(text, e.byte == 0 ? 0 : e.byte - 1);
        constexpr std::string_view kSyntax = "syntax error ";
        const auto detail = what.find(kSyntax);
        if (detail == std::string::npos) throw DataError(formatMessage("json.parseError", {file, where, what}));
        throw DataError(formatMessage("json.syntaxError", {file, where, what.substr(detail + kSyntax.size())}));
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
        throw DataError(formatMessage("json.invalid", {file + position, what}));
    }
}

nlohmann::json readJsonFile(const std::filesystem::path& file, const std::string& what) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw DataError(formatMessage("json.cannotOpen", {file.string(), what}));
    std::error_code ec;
    if (const auto size = std::filesystem::file_size(file, ec); !ec && size > kMaxJsonFileBytes)
        throw DataError(formatMessage("json.tooLarge", {file.string(), what, std::to_string(size >> 20),
                                                        std::to_string(kMaxJsonFileBytes >> 20)}));
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw DataError(formatMessage("json.cannotRead", {file.string(), what}));
    return parseJsonText(text, file.string());
}

std::string JsonField::typeName() const {
    switch (_value->type()) {
    case nlohmann::json::value_t::object: return formatMessage("json.typeObject");
    case nlohmann::json::value_t::array: return formatMessage("json.typeArray");
    case nlohmann::json::value_t::string: return formatMessage("json.typeString");
    case nlohmann::json::value_t::boolean: return formatMessage("json.typeBoolean");
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
    case nlohmann::json::value_t::number_float: return formatMessage("json.typeNumber");
    default: return _value->type_name(); // null (a value, not a word), binary, discarded
    }
}

void JsonField::requireFormat(const std::string& format, int version) const {
    const JsonField f = member("format");
    if (f.text() != format) f.fail(formatMessage("json.format", {format, f.describe()}));
    const JsonField v = member("version");
    if (!v.value().is_number_integer() || v.integer() != version)
        v.fail(formatMessage("json.version", {std::to_string(version), v.describe()}));
}

void JsonField::rejectUnknownKeys() const {
    requireObject();
    for (auto it = _value->begin(); it != _value->end(); ++it)
        if (std::find(_read.begin(), _read.end(), &*it) == _read.end())
            fail(it.key(), formatMessage("json.notKnown"));
}

double JsonField::numberAbove(double low) const {
    const double d = number();
    if (!(d > low)) fail(formatMessage("json.above", {jsonNumberText(low), jsonNumberText(d)}));
    return d;
}

double JsonField::numberAtLeast(double low) const {
    const double d = number();
    if (!(d >= low)) fail(formatMessage("json.atLeast", {jsonNumberText(low), jsonNumberText(d)}));
    return d;
}

double JsonField::fraction() const {
    const double d = number();
    if (!(d >= 0.0 && d <= 1.0)) fail(formatMessage("json.fraction", {jsonNumberText(d)}));
    return d;
}

int JsonField::integer() const {
    if (!_value->is_number_integer()) fail(formatMessage("json.expectedInteger", {describe()}));
    if (_value->is_number_unsigned()) {
        const auto u = _value->get<std::uint64_t>();
        if (u > static_cast<std::uint64_t>(std::numeric_limits<int>::max()))
            fail(formatMessage("json.outOfRange", {_value->dump()}));
        return static_cast<int>(u);
    }
    const auto i = _value->get<std::int64_t>();
    if (i < std::numeric_limits<int>::min() || i > std::numeric_limits<int>::max())
        fail(formatMessage("json.outOfRange", {_value->dump()}));
    return static_cast<int>(i);
}

int JsonField::integerIn(int low, int high) const {
    const std::string range = std::to_string(low) + ".." + std::to_string(high);
    if (!_value->is_number_integer() ||
        (_value->is_number_unsigned() ? _value->get<std::uint64_t>() > std::uint64_t(high)
                                      : _value->get<std::int64_t>() > high || _value->get<std::int64_t>() < low))
        fail(formatMessage("json.expectedIntegerIn", {range, describe()}));
    const int i = integer();
    if (i < low || i > high) fail(formatMessage("json.expectedIntegerIn", {range, std::to_string(i)}));
    return i;
}

int JsonField::integerAtLeast(int low) const {
    const int i = integer();
    if (i < low) fail(formatMessage("json.integerAtLeast", {std::to_string(low), std::to_string(i)}));
    return i;
}

std::uint64_t JsonField::unsignedInteger() const {
    if (!_value->is_number_unsigned())
        fail(formatMessage("json.expectedIntegerIn",
                           {"0.." + std::to_string(std::numeric_limits<std::uint64_t>::max()), describe()}));
    return _value->get<std::uint64_t>();
}

bool JsonField::boolean() const {
    if (!_value->is_boolean()) fail(formatMessage("json.expectedBoolean", {describe()}));
    return _value->get<bool>();
}

void JsonField::requireSize(size_t expected, std::string_view itemsId, std::string_view why) const {
    const size_t n = arraySize();
    if (n == expected) return;
    const std::string items = formatMessage(itemsId);
    if (why.empty()) fail(formatMessage("json.size", {std::to_string(expected), items, std::to_string(n)}));
    fail(formatMessage("json.sizeWhy", {std::to_string(expected), items, std::string(why), std::to_string(n)}));
}

Eigen::VectorXd JsonField::numbers(std::optional<size_t> expected, std::string_view why) const {
    if (expected) requireSize(*expected, "json.numbers", why);
    arraySize();
    const auto& items = _value->get_ref<const nlohmann::json::array_t&>();
    Eigen::VectorXd v(static_cast<Eigen::Index>(items.size()));
    for (size_t i = 0; i < items.size(); ++i) {
        const nlohmann::json& item = items[i];
        // Fast path: element paths are only built for a failing element.
        if (item.is_number_float()) {
            const double d = item.get<double>();
            if (std::isfinite(d)) {
                v[static_cast<Eigen::Index>(i)] = d;
                continue;
            }
        }
        v[static_cast<Eigen::Index>(i)] = element(i).number();
    }
    return v;
}

Eigen::MatrixXd JsonField::rowsOf(size_t rows, std::string_view rowsWhy, size_t cols, std::string_view colsWhy) const {
    requireSize(rows, "json.arrays", rowsWhy);
    Eigen::MatrixXd m(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
    for (size_t r = 0; r < rows; ++r)
        m.row(static_cast<Eigen::Index>(r)) = element(r).numbers(cols, colsWhy).transpose();
    return m;
}

} // namespace snapid
