// SPDX-License-Identifier: Apache-2.0
#include "method/NumberText.h"

#include <charconv>
#include <cmath>

namespace snapid {

std::string fixedNumberText(double value, int decimals) {
    char buffer[400]; // a double's integer part has at most 309 digits
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
    return std::string(buffer, result.ptr);
}

std::string formatNumbers(std::string_view pattern, double a, double b) {
    const double values[2] = {a, b};
    int next = 0;
    std::string out;
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        if (pattern[i] != '%' || i + 1 == pattern.size()) {
            out += pattern[i];
            continue;
        }
        if (pattern[i + 1] == '%') {
            out += '%';
            ++i;
            continue;
        }
        std::size_t j = i + 1;
        const bool plus = pattern[j] == '+';
        if (plus) ++j;
        int decimals = 6;
        if (j < pattern.size() && pattern[j] == '.') {
            decimals = 0;
            for (++j; j < pattern.size() && pattern[j] >= '0' && pattern[j] <= '9'; ++j)
                decimals = 10 * decimals + (pattern[j] - '0');
        }
        if (j >= pattern.size() || pattern[j] != 'f' || next == 2) {
            out += pattern[i]; // not a conversion this knows: kept as text
            continue;
        }
        const double v = values[next++];
        if (plus && !std::signbit(v)) out += '+';
        out += fixedNumberText(v, decimals);
        i = j;
    }
    return out;
}

std::optional<double> parseNumberText(std::string_view text) {
    if (text.size() > 1 && text.front() == '+' && text[1] != '+' && text[1] != '-') text.remove_prefix(1);
    double value = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
        return std::nullopt;
    return value;
}

} // namespace snapid
