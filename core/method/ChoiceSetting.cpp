// SPDX-License-Identifier: Apache-2.0
#include "method/ChoiceSetting.h"

#include "method/MessageCatalogue.h"

#include <algorithm>

namespace snapid {

bool ChoiceSettingInfo::accepts(std::string_view value) const {
    return std::find(choices.begin(), choices.end(), value) != choices.end();
}

std::string choicesText(const ChoiceSettingInfo& info, std::string_view separator) {
    std::string text;
    for (std::string_view choice : info.choices) {
        if (!text.empty()) text += separator;
        text += choice;
    }
    return text;
}

std::string choiceHelp(const ChoiceSettingInfo& info) {
    return std::string(info.help) + " (default " + std::string(info.fallback) + ")";
}

std::string choiceProblem(const ChoiceSettingInfo& info, std::string_view value) {
    if (info.accepts(value)) return {};
    return formatMessage("json.expectedOneOf", {choicesText(info, ", "), std::string(value)});
}

} // namespace snapid
