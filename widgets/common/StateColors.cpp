#include "common/StateColors.h"

#include "method/State.h"

#include <array>

namespace snapid::widgets {

QColor stateColor(std::optional<int> state) {
    // Success is green, the eight errors take distinct hues (dx sign groups stay apart in hue).
    static const std::array<QColor, 9> palette = {
        QColor(0x2c, 0xa0, 0x2c), // 1 success
        QColor(0x1f, 0x77, 0xb4), // 2
        QColor(0xff, 0x7f, 0x0e), // 3
        QColor(0xd6, 0x27, 0x28), // 4
        QColor(0x94, 0x67, 0xbd), // 5
        QColor(0x8c, 0x56, 0x4b), // 6
        QColor(0xe3, 0x77, 0xc2), // 7
        QColor(0x17, 0xbe, 0xcf), // 8
        QColor(0xbc, 0xbd, 0x22), // 9
    };
    if (!state || !snapid::isValidState(*state)) return QColor(0x7f, 0x7f, 0x7f);
    return palette[static_cast<std::size_t>(*state - 1)];
}

} // namespace snapid::widgets
