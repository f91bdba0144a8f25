// SPDX-License-Identifier: Apache-2.0
// The one reader of JSON in SnapID: a value at a known path of a file, with typed accessors whose
// errors name the file and the field ("model.json: phases[0].tree.nodes[3].fpca: expected an
// object, got null"), fallbacks for optional keys and detection of misspelt keys.
#pragma once

#include "method/Error.h"
#include "method/MessageCatalogue.h"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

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

/// A number for a message: integral values without ".0", others in shortest round-trip form.
std::string jsonNumberText(double d);

/// A JSON value and its path in the document, read by the model file, dataset.json, the project
/// and registry files, the part, cell and campaign descriptions and the run log. Every error is a
/// DataError "<where>: <path>: <what>" (`where` is usually the file; the path is "document" at the
/// top). The keyed getters (number(key), text(key, fallback), ...) read a member of an object;
/// those with a fallback return it when the key is absent but still reject a mistyped value.
/// rejectUnknownKeys() fails for the first member no getter read, so a misspelt setting fails
/// loudly instead of being ignored.
class JsonField {
public:
    JsonField(const nlohmann::json& value, std::string where, std::string path = {})
        : _value(&value), _path(std::move(path)), _where(std::make_shared<const std::string>(std::move(where))) {}

    const nlohmann::json& value() const { return *_value; }
    const std::string& path() const { return _path; }
    bool isNull() const { return _value->is_null(); }
    const std::string& where() const { return *_where; }
    /// The value for a message: "an object", "an array", "null", "\"text\"", "2.0".
    std::string describe() const {
        if (_value->is_object()) return formatMessage("json.anObject");
        if (_value->is_array()) return formatMessage("json.anArray");
        return _value->dump(); // 2.0 stays 2.0: the reason an integer was refused
    }

    [[noreturn]] void fail(const std::string& what) const {
        throw DataError(formatMessage("json.field", {*_where, _path.empty() ? std::string("document") : _path, what}));
    }
    /// Fails for the member `key` (present or not): "<where>: <path>.<key>: <what>".
    [[noreturn]] void fail(std::string_view key, const std::string& what) const { child(key).fail(what); }
    [[noreturn]] void failAt(size_t index, const std::string& what) const { element(index).fail(what); }
    /// "PATH.KEY" (or "KEY" at the top level).
    std::string fieldName(std::string_view key) const {
        return _path.empty() ? std::string(key) : _path + "." + std::string(key);
    }

    void requireObject() const {
        if (!_value->is_object()) fail(formatMessage("json.expectedObject", {typeName()}));
    }
    bool has(std::string_view key) const { return _value->is_object() && _value->find(key) != _value->end(); }
    /// The member `key` of an object, marked as read; a missing key fails "missing".
    JsonField member(std::string_view key) const {
        requireObject();
        const auto it = _value->find(key);
        if (it == _value->end()) fail(key, formatMessage("json.missing"));
        _read.push_back(&*it);
        return JsonField(*it, _where, fieldName(key));
    }
    /// As member(key); a missing key fails "missing (expected WHAT)".
    JsonField member(std::string_view key, std::string_view expected) const {
        if (!has(key)) fail(key, formatMessage("json.missingExpected", {std::string(expected)}));
        return member(key);
    }
    /// The member `key` of an object when present (the value must be an object).
    std::optional<JsonField> find(std::string_view key) const {
        requireObject();
        if (!has(key)) return std::nullopt;
        return member(key);
    }
    /// As member(key), which must be an object.
    JsonField object(std::string_view key) const {
        JsonField f = member(key);
        f.requireObject();
        return f;
    }
    /// A field at `key` below this one, whether or not it exists (for messages about it).
    JsonField child(std::string_view key) const { return JsonField(*_value, _where, fieldName(key)); }
    /// The element `index` of an array (call arraySize() first).
    JsonField element(size_t index) const {
        return JsonField((*_value)[index], _where, _path + "[" + std::to_string(index) + "]");
    }

    /// Each element of an array, as a field ("trials[3]"); anything else fails "expected an array".
    std::vector<JsonField> elements() const {
        std::vector<JsonField> out;
        out.reserve(arraySize());
        for (size_t i = 0; i < _value->size(); ++i) out.push_back(element(i));
        return out;
    }
    size_t arraySize() const {
        if (!_value->is_array()) fail(formatMessage("json.expectedArray", {typeName()}));
        return _value->size();
    }
    /// Fails "expected N ITEMS (WHY), got M" unless the array has `expected` elements; `itemsId`
    /// is the catalogue id of what they are ("json.numbers"), `why` a catalogue text or empty.
    void requireSize(size_t expected, std::string_view itemsId, std::string_view why) const;
    /// Fails "FORMAT: expected "F", got ..." or "version: only version V is known" unless the
    /// object's "format" is `format` and its "version" exactly `version`.
    void requireFormat(const std::string& format, int version) const;
    /// Fails "<key>: not a known field (misspelt?)" for the first member no getter read.
    void rejectUnknownKeys() const;

    double number() const {
        if (!_value->is_number()) fail(formatMessage("json.expectedNumber", {describe()}));
        const double d = _value->get<double>();
        if (!std::isfinite(d)) fail(formatMessage("json.expectedFinite", {jsonNumberText(d)}));
        return d;
    }
    double numberAbove(double low) const;
    double numberAtLeast(double low) const;
    double fraction() const;
    int integer() const;
    /// Any other value, an integer literal out of range or not (2.0, "1"), fails
    /// "expected an integer in LOW..HIGH, got VALUE".
    int integerIn(int low, int high) const;
    int integerAtLeast(int low) const;
    /// An integer in 0..2^64-1 (seeds).
    std::uint64_t unsignedInteger() const;
    bool boolean() const;
    std::string text() const {
        if (!_value->is_string()) fail(formatMessage("json.expectedString", {describe()}));
        return _value->get<std::string>();
    }

    // The member `key` of an object; with a fallback, the fallback when the key is absent.
    double number(std::string_view key) const { return member(key).number(); }
    double number(std::string_view key, double fallback) const { return present(key) ? number(key) : fallback; }
    int integer(std::string_view key) const { return member(key).integer(); }
    int integer(std::string_view key, int fallback) const { return present(key) ? integer(key) : fallback; }
    std::uint64_t unsignedInteger(std::string_view key) const { return member(key).unsignedInteger(); }
    bool boolean(std::string_view key) const { return member(key).boolean(); }
    bool boolean(std::string_view key, bool fallback) const { return present(key) ? boolean(key) : fallback; }
    std::string text(std::string_view key) const { return member(key).text(); }
    std::string text(std::string_view key, const std::string& fallback) const {
        return present(key) ? text(key) : fallback;
    }

    /// An array of finite numbers, optionally of a given length.
    Eigen::VectorXd numbers(std::optional<size_t> expected = std::nullopt, std::string_view why = {}) const;
    /// `rows` arrays of `cols` numbers each, as a rows x cols matrix.
    Eigen::MatrixXd rowsOf(size_t rows, std::string_view rowsWhy, size_t cols, std::string_view colsWhy) const;

private:
    JsonField(const nlohmann::json& value, std::shared_ptr<const std::string> where, std::string path)
        : _value(&value), _path(std::move(path)), _where(std::move(where)) {}
    /// "object", "array", "string", "number", "boolean" (catalogue texts), "null".
    std::string typeName() const;
    /// has(key) for an object; anything else fails "expected an object".
    bool present(std::string_view key) const {
        requireObject();
        return has(key);
    }

    const nlohmann::json* _value;
    std::string _path;
    std::shared_ptr<const std::string> _where; // shared: a field makes many children
    mutable std::vector<const nlohmann::json*> _read; // the members read, for rejectUnknownKeys
};

} // namespace snapid
