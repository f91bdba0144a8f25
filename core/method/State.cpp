// SPDX-License-Identifier: Apache-2.0
#include "method/State.h"

#include <stdexcept>

namespace snapid {

bool isValidState(int state) { return state >= 1 && state <= kStateCount; }

int stateDxSign(int state) {
    switch (state) {
    case 2: case 6: case 7: return +1;
    case 3: case 8: case 9: return -1;
    default: return 0;
    }
}

int stateDthetaSign(int state) {
    switch (state) {
    case 4: case 6: case 8: return +1;
    case 5: case 7: case 9: return -1;
    default: return 0;
    }
}

int stateFromSigns(int dxSign, int dthetaSign) {
    for (int s = 1; s <= kStateCount; ++s)
        if (stateDxSign(s) == dxSign && stateDthetaSign(s) == dthetaSign) return s;
    throw std::invalid_argument("no state has these offset signs");
}

std::string stateDescription(int state) {
    if (!isValidState(state)) return "unknown state " + std::to_string(state);
    if (state == kSuccessState) return "success";
    std::string words;
    const int sx = stateDxSign(state);
    const int st = stateDthetaSign(state);
    if (sx != 0) words += sx > 0 ? "dx > 0" : "dx < 0";
    if (st != 0) {
        if (!words.empty()) words += ", ";
        words += st > 0 ? "d\u03b8z > 0" : "d\u03b8z < 0";
    }
    return words;
}

std::string stateLabel(int state) {
    return "(" + std::to_string(state) + ") " + stateDescription(state);
}

} // namespace snapid
