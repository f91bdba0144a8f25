// SPDX-License-Identifier: Apache-2.0
// CRC-16/Modbus, bitwise. Rules from docs/protocols.md §6.3: init 0xFFFF, reflected polynomial
// 0xA001, appended low byte first. The frames are at most a few hundred bytes at 100 Hz, so a
// table-driven version would buy nothing measurable.
#include "protocol/ft300/Crc16Modbus.h"

namespace snapid::protocol {

namespace {
constexpr std::uint16_t kInitialValue = 0xFFFF;
constexpr std::uint16_t kReflectedPolynomial = 0xA001;
} // namespace

std::uint16_t crc16Modbus(std::span<const std::uint8_t> bytes) {
    std::uint16_t crc = kInitialValue;
    for (const std::uint8_t byte : bytes) {
        crc ^= byte;
        for (int bit = 0; bit < 8; ++bit)
            crc = (crc & 1u) ? static_cast<std::uint16_t>((crc >> 1) ^ kReflectedPolynomial)
                             : static_cast<std::uint16_t>(crc >> 1);
    }
    return crc;
}

void appendCrc16Modbus(std::vector<std::uint8_t>& frame) {
    const std::uint16_t crc = crc16Modbus(frame);
    frame.push_back(static_cast<std::uint8_t>(crc & 0xFF));
    frame.push_back(static_cast<std::uint8_t>(crc >> 8));
}

std::uint16_t storedCrc16Modbus(std::span<const std::uint8_t> frameWithCrc) {
    const std::size_t n = frameWithCrc.size();
    if (n < 2)
        return 0;
    return static_cast<std::uint16_t>(frameWithCrc[n - 2] | (frameWithCrc[n - 1] << 8));
}

bool hasValidCrc16Modbus(std::span<const std::uint8_t> frameWithCrc) {
    if (frameWithCrc.size() < 3)
        return false;
    return crc16Modbus(frameWithCrc.first(frameWithCrc.size() - 2)) ==
           storedCrc16Modbus(frameWithCrc);
}

} // namespace snapid::protocol
