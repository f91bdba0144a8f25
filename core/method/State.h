// SPDX-License-Identifier: Apache-2.0
// The nine success/error states of the paper (Table 1; docs/formats.md) and their words.
#pragma once

#include <string>

namespace snapid {

constexpr int kStateCount = 9;
constexpr int kSuccessState = 1;

/// True for 1..9.
bool isValidState(int state);

/// Words for a state, e.g. "dx > 0, dθz < 0" for 7 and "success" for 1.
std::string stateDescription(int state);

/// Number and words, e.g. "(7) dx > 0, dθz < 0".
std::string stateLabel(int state);

/// Sign (-1, 0, +1) of the x offset that a state names: 2, 6, 7 give +1; 3, 8, 9 give -1.
int stateDxSign(int state);

/// Sign (-1, 0, +1) of the rotation offset about z that a state names: 4, 6, 8 give +1; 5, 7, 9 give -1.
int stateDthetaSign(int state);

/// The state with the given offset signs (the inverse of the two functions above).
int stateFromSigns(int dxSign, int dthetaSign);

} // namespace snapid
