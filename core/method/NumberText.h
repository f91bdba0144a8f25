// SPDX-License-Identifier: Apache-2.0
// Numbers in files and streams, whatever the process locale (a Qt program runs under the user's,
// where printf and strtod write and read "1,83"): std::to_chars / std::from_chars.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace snapid {

/// `value` with `decimals` digits after a '.', as printf("%.*f") does in the C locale.
std::string fixedNumberText(double value, int decimals);

/// printf(pattern, a, b) in the C locale for the patterns messages and plan steps use: each
/// "%f", "%.Nf" or "%+.Nf" takes the next value, "%%" is '%'; anything else is copied as it is.
std::string formatNumbers(std::string_view pattern, double a, double b = 0.0);

/// The finite number that is the whole of `text` (an optional leading '+' allowed, as people and
/// spreadsheets write it); nothing for anything else, "1,5" included.
std::optional<double> parseNumberText(std::string_view text);

} // namespace snapid
