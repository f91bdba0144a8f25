// SPDX-License-Identifier: Apache-2.0
// CRC-16/Modbus, the checksum of Modbus RTU frames and of the FT300 stream frames.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace snapid::protocol {

/// CRC-16/Modbus of `bytes`: initial value 0xFFFF, reflected polynomial 0xA001, no final xor
/// (check value of "123456789" is 0x4B37).
std::uint16_t crc16Modbus(std::span<const std::uint8_t> bytes);

/// Appends the CRC of `frame` to it, low byte first, as Modbus RTU and the FT300 stream send it.
void appendCrc16Modbus(std::vector<std::uint8_t>& frame);

/// True when the last two bytes of `frameWithCrc` (low byte first) are the CRC of the bytes
/// before them. False for frames shorter than 3 bytes.
bool hasValidCrc16Modbus(std::span<const std::uint8_t> frameWithCrc);

/// The CRC carried in the last two bytes of `frameWithCrc` (low byte first); 0 when shorter than 2.
std::uint16_t storedCrc16Modbus(std::span<const std::uint8_t> frameWithCrc);

} // namespace snapid::protocol
