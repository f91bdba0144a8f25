// SPDX-License-Identifier: Apache-2.0
// A setting whose value is one of a few keys (the fPCA form, the split selection scheme),
// described once: the model file's reader, the CLI's options, their --help lines and messages,
// and the Studio's combo boxes take the keys and the default from it.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace snapid {

struct ChoiceSettingInfo {
    const char* key;                       ///< path in its JSON object: "fpca.method"
    const char* option;                    ///< the CLI option without "--": "fpca"
    std::vector<std::string_view> choices; ///< every allowed key, in the order shown
    std::string_view fallback;             ///< the default key
    const char* help;                      ///< one line: what the setting does

    bool accepts(std::string_view value) const;
};

/// The choices joined by `separator`: "bspline|discrete" (an option's argument).
std::string choicesText(const ChoiceSettingInfo& info, std::string_view separator);
/// The CLI's --help line: "HELP (default KEY)".
std::string choiceHelp(const ChoiceSettingInfo& info);
/// Empty when `value` is a choice, else "expected one of bspline, discrete, got \"wavelet\"".
std::string choiceProblem(const ChoiceSettingInfo& info, std::string_view value);

} // namespace snapid
