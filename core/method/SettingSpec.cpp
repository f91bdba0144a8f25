// SPDX-License-Identifier: Apache-2.0
#include "method/SettingSpec.h"

#include "method/MessageCatalogue.h"

#include <charconv>
#include <cmath>

namespace snapid {

bool NumberRange::contains(double value) const {
    const bool aboveMin = minOpen ? value > min : value >= min;
    const bool belowMax = maxOpen ? value < max : value <= max;
    return aboveMin && belowMax;
}

std::string shortNumberText(double value) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, 6);
    return std::string(buffer, result.ptr);
}

namespace {

std::string withUnit(std::string text, std::string_view unit) {
    return unit.empty() ? text : text + " " + std::string(unit);
}

std::string lowerBound(const NumberRange& r) { return std::string(r.minOpen ? "> " : ">= ") + shortNumberText(r.min); }
std::string upperBound(const NumberRange& r) { return std::string(r.maxOpen ? "< " : "<= ") + shortNumberText(r.max); }

} // namespace

std::string rangeText(const NumberRange& r, std::string_view unit) {
    const bool hasMin = std::isfinite(r.min);
    const bool hasMax = std::isfinite(r.max);
    if (hasMin && hasMax)
        return withUnit(std::string(r.minOpen ? "(" : "[") + shortNumberText(r.min) + ", " + shortNumberText(r.max) +
                            (r.maxOpen ? ")" : "]"),
                        unit);
    if (hasMin) return withUnit(lowerBound(r), unit);
    if (hasMax) return withUnit(upperBound(r), unit);
    return withUnit("any value", unit);
}

std::string rangeRequirement(const NumberRange& r, bool integer) {
    const bool hasMin = std::isfinite(r.min);
    const bool hasMax = std::isfinite(r.max);
    if (hasMin && hasMax) {
        if (integer && !r.minOpen && !r.maxOpen)
            return formatMessage("json.integerFromTo", {shortNumberText(r.min), shortNumberText(r.max)});
        return formatMessage(integer ? "json.integerIn" : "json.numberIn", {rangeText(r)});
    }
    const char* bounded = integer ? "json.integerBound" : "json.numberBound";
    if (hasMin) return formatMessage(bounded, {lowerBound(r)});
    if (hasMax) return formatMessage(bounded, {upperBound(r)});
    return formatMessage(integer ? "json.anInteger" : "json.aNumber");
}

std::string settingProblem(const SettingInfo& info, double value) {
    if (info.range.contains(value) && (!info.integer || value == std::trunc(value))) return {};
    return formatMessage("json.expected", {rangeRequirement(info.range, info.integer), shortNumberText(value)});
}

std::string settingHelp(const SettingInfo& info, std::optional<double> fallback) {
    const std::string unit = *info.unit ? std::string(" ") + info.unit : std::string();
    std::string line = std::string(info.help) + " (" + rangeText(info.range, info.unit);
    if (fallback) line += ", default " + shortNumberText(*fallback) + unit;
    return line + ")";
}

} // namespace snapid
