// SPDX-License-Identifier: Apache-2.0
// Reading one JSON value at a known path, with messages that name the file and the field.
#pragma once

#include "method/Error.h"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

namespace snapid {

/// A number for a message: integral values without ".0", others in shortest round-trip form.
std::string jsonNumberText(double d);

/// A JSON value and its path in the document ("phases[0].tree.nodes[3].fpca"), with typed
/// accessors that throw DataError "<where>: <path>: <what>" (`where` is usually the file). The
/// one reader of JSON values: the model file, dataset.json and the project's settings use it
/// (JsonFields adds the object-level checks of the description files on top).
class JsonField {
public:
    JsonField(const nlohmann::json& value, std::string path, const std::string& where)
        : _value(value), _path(std::move(path)), _where(where) {}

    const nlohmann::json& value() const { return _value; }
    const std::string& path() const { return _path; }
    bool isNull() const { return _value.is_null(); }
    const std::string& where() const { return _where; }
    /// The value for a message: "an object", "an array", "null", "\"text\"", "2.0".
    std::string describe() const {
        if (_value.is_object() || _value.is_array()) return std::string("an ") + _value.type_name();
        return _value.dump(); // 2.0 stays 2.0: the reason an integer was refused
    }

    [[noreturn]] void fail(const std::string& what) const {
        throw DataError(_where + ": " + (_path.empty() ? std::string("document") : _path) + ": " +
                        what);
    }
    [[noreturn]] void failAt(size_t index, const std::string& what) const {
        element(index).fail(what);
    }

    void requireObject() const {
        if (!_value.is_object()) fail("expected an object, got " + typeName());
    }
    bool has(std::string_view key) const {
        return _value.is_object() && _value.find(key) != _value.end();
    }
    JsonField member(std::string_view key) const {
        requireObject();
        const auto it = _value.find(key);
        const std::string path = _path.empty() ? std::string(key) : _path + "." + std::string(key);
        if (it == _value.end()) JsonField(_value, path, _where).fail("missing");
        return JsonField(*it, path, _where);
    }
    /// As member(key); a missing key fails "missing (expected WHAT)".
    JsonField member(std::string_view key, std::string_view expected) const {
        if (!has(key)) child(key).fail("missing (expected " + std::string(expected) + ")");
        return member(key);
    }
    /// The member `key` of an object when present.
    std::optional<JsonField> find(std::string_view key) const {
        if (!has(key)) return std::nullopt;
        return member(key);
    }
    /// A field at `key` below this one, whether or not it exists (for messages about it).
    JsonField child(std::string_view key) const {
        return JsonField(_value, _path.empty() ? std::string(key) : _path + "." + std::string(key), _where);
    }
    JsonField element(size_t index) const {
        return JsonField(_value[index], _path + "[" + std::to_string(index) + "]", _where);
    }

    size_t arraySize() const {
        if (!_value.is_array()) fail("expected an array, got " + typeName());
        return _value.size();
    }
    void requireSize(size_t expected, std::string_view items, std::string_view why) const {
        const size_t n = arraySize();
        if (n != expected)
            fail("expected " + std::to_string(expected) + " " + std::string(items) +
                 (why.empty() ? "" : " (" + std::string(why) + ")") + ", got " + std::to_string(n));
    }

    double number() const { return numberOf(_value, *this); }
    double numberAbove(double low) const {
        const double d = number();
        if (!(d > low)) fail("expected a number > " + jsonNumberText(low) + ", got " + jsonNumberText(d));
        return d;
    }
    double numberAtLeast(double low) const {
        const double d = number();
        if (!(d >= low)) fail("expected a number >= " + jsonNumberText(low) + ", got " + jsonNumberText(d));
        return d;
    }
    double fraction() const {
        const double d = number();
        if (!(d >= 0.0 && d <= 1.0)) fail("expected a number in [0, 1], got " + jsonNumberText(d));
        return d;
    }

    int integer() const {
        if (!_value.is_number_integer()) fail("expected an integer, got " + describe());
        if (_value.is_number_unsigned()) {
            const auto u = _value.get<std::uint64_t>();
            if (u > static_cast<std::uint64_t>(std::numeric_limits<int>::max()))
                fail("integer " + _value.dump() + " is out of range");
            return static_cast<int>(u);
        }
        const auto i = _value.get<std::int64_t>();
        if (i < std::numeric_limits<int>::min() || i > std::numeric_limits<int>::max())
            fail("integer " + _value.dump() + " is out of range");
        return static_cast<int>(i);
    }
    /// Any other value, an integer literal out of range or not (2.0, "1"), fails
    /// "expected an integer in LOW..HIGH, got VALUE".
    int integerIn(int low, int high) const {
        if (!_value.is_number_integer() ||
            (_value.is_number_unsigned() ? _value.get<std::uint64_t>() > std::uint64_t(high)
                                         : _value.get<std::int64_t>() > high || _value.get<std::int64_t>() < low))
            fail("expected an integer in " + std::to_string(low) + ".." + std::to_string(high) + ", got " + describe());
        const int i = integer();
        if (i < low || i > high)
            fail("expected an integer in " + std::to_string(low) + ".." + std::to_string(high) +
                 ", got " + std::to_string(i));
        return i;
    }
    int integerAtLeast(int low) const {
        const int i = integer();
        if (i < low)
            fail("expected an integer >= " + std::to_string(low) + ", got " + std::to_string(i));
        return i;
    }
    std::uint64_t unsignedInteger() const {
        if (!_value.is_number_unsigned())
            fail("expected an integer in 0.." +
                 std::to_string(std::numeric_limits<std::uint64_t>::max()) + ", got " + describe());
        return _value.get<std::uint64_t>();
    }
    bool boolean() const {
        if (!_value.is_boolean()) fail("expected true or false, got " + describe());
        return _value.get<bool>();
    }
    std::string string() const {
        if (!_value.is_string()) fail("expected a string, got " + describe());
        return _value.get<std::string>();
    }

    /// An array of finite numbers, optionally of a given length.
    Eigen::VectorXd numbers(std::optional<size_t> expected = std::nullopt,
                            std::string_view why = {}) const {
        if (expected)
            requireSize(*expected, "numbers", why);
        const auto& items = arrayItems();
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

    /// `rows` arrays of `cols` numbers each, as a rows x cols matrix.
    Eigen::MatrixXd rowsOf(size_t rows, std::string_view rowsWhy, size_t cols,
                           std::string_view colsWhy) const {
        requireSize(rows, "arrays", rowsWhy);
        Eigen::MatrixXd m(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
        for (size_t r = 0; r < rows; ++r)
            m.row(static_cast<Eigen::Index>(r)) = element(r).numbers(cols, colsWhy).transpose();
        return m;
    }

private:
    const nlohmann::json::array_t& arrayItems() const {
        arraySize();
        return _value.get_ref<const nlohmann::json::array_t&>();
    }
    std::string typeName() const { return _value.type_name(); }
    static double numberOf(const nlohmann::json& value, const JsonField& field) {
        if (!value.is_number()) field.fail("expected a number, got " + field.describe());
        const double d = value.get<double>();
        if (!std::isfinite(d)) field.fail("expected a finite number, got " + jsonNumberText(d));
        return d;
    }

    const nlohmann::json& _value;
    std::string _path;
    const std::string& _where;
};

} // namespace snapid
