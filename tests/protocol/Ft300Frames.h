// SPDX-License-Identifier: Apache-2.0
// What the FT300 protocol suites (tst_ft300_protocol_*) share: bytes written as hex and shown as hex, the
// example frames of docs/protocols.md §6.3, §6.4 (CRCs computed by hand from the rules) and a
// wrench's stream frame.
#pragma once

#include "protocol/ft300/Ft300Emulation.h"

#include <QString>

#include <array>
#include <cctype>
#include <cstdint>
#include <vector>

namespace snapid::protocol::ft300_test {

using Bytes = std::vector<std::uint8_t>;
using Wrench = std::array<double, 6>;

inline Bytes hex(const char* text) {
    Bytes out;
    unsigned value = 0;
    int digits = 0;
    for (const char* p = text; *p; ++p) {
        if (*p == ' ')
            continue;
        value = value * 16 + static_cast<unsigned>(std::isdigit(static_cast<unsigned char>(*p))
                                                       ? *p - '0'
                                                       : (std::toupper(*p) - 'A' + 10));
        if (++digits == 2) {
            out.push_back(static_cast<std::uint8_t>(value));
            value = 0;
            digits = 0;
        }
    }
    return out;
}

inline QString show(const Bytes& bytes) {
    QString text;
    for (auto b : bytes)
        text += QString::asprintf("%02X ", b);
    return text.trimmed();
}

inline Bytes frameBytes(const Wrench& w) {
    const auto frame = encodeFt300Frame(w);
    return Bytes(frame.begin(), frame.end());
}

inline void append(Bytes& out, const Bytes& more) {
    out.insert(out.end(), more.begin(), more.end());
}

// The example frames of docs/protocols.md §6.3, §6.4 (CRCs computed by hand from the rules).
inline const char* const kReadFx = "09 03 00 B4 00 01 C5 64";
inline const char* const kReadSixChannels = "09 03 00 B4 00 06 84 A6";
inline const char* const kStartStream = "09 10 01 9A 00 01 02 02 00 CD CA";
inline const char* const kStartStreamEcho = "09 10 01 9A 00 01 21 52";
inline const char* const kFirmwareProbe = "09 03 01 F4 00 01 C5 4C";
inline const char* const kReadFirmware = "09 03 01 F4 00 03 44 8D";
inline const char* const kReadYear = "09 03 02 02 00 01 25 3A";
inline const char* const kReadSerial = "09 03 01 FE 00 04 25 4D";
inline const char* const kStreamFrameExample = "20 4E 64 00 06 FF E8 03 64 00 CE FF 00 00 8C 19";
inline const Wrench kStreamFrameExampleWrench{1.00, -2.50, 10.00, 0.100, -0.050, 0.0};

} // namespace snapid::protocol::ft300_test
