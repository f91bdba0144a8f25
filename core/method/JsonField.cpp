// SPDX-License-Identifier: Apache-2.0
#include "method/JsonField.h"

namespace snapid {

std::string jsonNumberText(double d) {
    if (std::isnan(d)) return "nan";
    if (std::isinf(d)) return d > 0 ? "inf" : "-inf";
    if (d == std::trunc(d) && std::abs(d) < 1e15) return std::to_string(static_cast<long long>(d));
    return nlohmann::json(d).dump();
}

} // namespace snapid
