// SPDX-License-Identifier: Apache-2.0
// Lookups in a table of (enum value, controller spelling) pairs, for the UR mode enums.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <utility>

namespace snapid::protocol::ur_names {

template <typename Enum, std::size_t N>
using Table = std::array<std::pair<Enum, std::string_view>, N>;

template <typename Enum, std::size_t N>
std::string_view nameOf(const Table<Enum, N>& table, Enum value) {
    for (const auto& [e, name] : table)
        if (e == value) return name;
    return "UNKNOWN";
}

template <typename Enum, std::size_t N>
std::optional<Enum> fromName(const Table<Enum, N>& table, std::string_view name) {
    for (const auto& [e, n] : table)
        if (n == name) return e;
    return std::nullopt;
}

template <typename Enum, std::size_t N, typename Value>
std::optional<Enum> fromValue(const Table<Enum, N>& table, Value value) {
    for (const auto& [e, n] : table)
        if (static_cast<Value>(e) == value) return e;
    return std::nullopt;
}

} // namespace snapid::protocol::ur_names
