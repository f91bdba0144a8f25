// SPDX-License-Identifier: Apache-2.0
// A numeric setting described once: its allowed range, how the range reads ("(0, 300) N") and
// the message for a value outside it. The tables built on it (trainingSettingSpecs, the acceptance
// gate's, the cell's safetyLimitSpecs) feed the file readers, the CLI's options and --help and the
// Studio's spin boxes, so none of them states a limit of its own.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace snapid {

/// An interval of allowed values; an open end excludes the bound itself.
struct NumberRange {
    double min = -std::numeric_limits<double>::infinity();
    double max = std::numeric_limits<double>::infinity();
    bool minOpen = false;
    bool maxOpen = false;

    bool contains(double value) const;
};

/// A number for messages and help: "%g" ("0", "0.5", "1e+04"), whatever the locale.
std::string shortNumberText(double value);
/// "(0, 300) N", "[20, 1000] ms", "> 0 s", ">= 2" (an unbounded end is left out).
std::string rangeText(const NumberRange& range, std::string_view unit = {});
/// What a reader expects: "a number > 0", "an integer >= 2", "a number in [0, 1]",
/// "an integer in 1..10".
std::string rangeRequirement(const NumberRange& range, bool integer);

/// One numeric setting as the user meets it.
struct SettingInfo {
    const char* key;    ///< path in its JSON object (model file, project.json): "fpca.components"
    const char* option; ///< the CLI option without "--" ("components"), nullptr: none
    const char* unit;   ///< "s", "Hz", "" (a count, a factor or a fraction)
    NumberRange range;  ///< the allowed values
    bool integer;       ///< whole numbers only
    double spinMax;     ///< top of a spin box when range.max is unbounded (a typical largest value)
    const char* help;   ///< one line: what the setting does
};

/// Empty when `value` is allowed, else "expected a number > 0, got 0".
std::string settingProblem(const SettingInfo& info, double value);
/// The CLI's --help line: "HELP (RANGE, default VALUE)", e.g. "... (> 0 s, default 2 s)";
/// without a default for a setting left to an automatic choice.
std::string settingHelp(const SettingInfo& info, std::optional<double> fallback);

/// A setting of the struct `Settings`: its description and where its value lives. The default is
/// the value in a default-constructed `Settings`.
template <class Settings>
struct SettingSpec {
    SettingInfo info;
    /// The value; nullopt for an optional setting left to its automatic choice.
    std::optional<double> (*get)(const Settings& settings);
    void (*set)(Settings& settings, double value);

    std::optional<double> fallback() const {
        static const Settings defaults;
        return get(defaults);
    }
};

/// The spec of `key` in `specs`, or nullptr.
template <class Settings>
const SettingSpec<Settings>* findSetting(const std::vector<SettingSpec<Settings>>& specs, std::string_view key) {
    for (const auto& spec : specs)
        if (key == spec.info.key) return &spec;
    return nullptr;
}

} // namespace snapid
