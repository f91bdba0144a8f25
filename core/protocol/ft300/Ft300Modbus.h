// SPDX-License-Identifier: Apache-2.0
// Modbus RTU frames SnapID exchanges with the FT300: FC03 reads, FC06/FC16 writes, exceptions,
// the FT300 register map and the stream-stop jam sequence.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace snapid::protocol {

/// FT300 serial defaults and register map (docs/protocols.md §6.1, §6.2).
namespace ft300 {
inline constexpr std::uint8_t kSlaveId = 9;
inline constexpr int kBaudRate = 19200; ///< 8N1
inline constexpr std::uint16_t kRegisterForceX =
    180; ///< 180..185: Fx Fy Fz (N x 100) Mx My Mz (N m x 1000)
inline constexpr std::uint16_t kRegisterAccelerationX = 190; ///< 190..192: g x 1000
inline constexpr std::uint16_t kRegisterOutputSelect = 410;
inline constexpr std::uint16_t kOutputSelectStream =
    0x0200;                                             ///< written to 410: start the 100 Hz stream
inline constexpr std::uint16_t kRegisterFirmware = 500; ///< 3 registers
inline constexpr std::uint16_t kFirmwareRegisterCount = 3;
inline constexpr std::uint16_t kRegisterSerialNumber = 510; ///< 4 registers
inline constexpr std::uint16_t kSerialNumberRegisterCount = 4;
inline constexpr std::uint16_t kRegisterProductionYear = 514;
inline constexpr std::size_t kJamSignalLength_bytes = 50; ///< 0xFF bytes that stop the stream
inline constexpr std::uint8_t kJamByte = 0xFF;
} // namespace ft300

/// Modbus function codes SnapID uses.
enum class ModbusFunction : std::uint8_t {
    ReadHoldingRegisters = 0x03,
    WriteSingleRegister = 0x06,
    WriteMultipleRegisters = 0x10,
};

/// Modbus exception codes (the byte after function | 0x80).
enum class ModbusException : std::uint8_t {
    IllegalFunction = 0x01,
    IllegalDataAddress = 0x02,
    IllegalDataValue = 0x03,
    SlaveDeviceFailure = 0x04,
    Acknowledge = 0x05,
    SlaveDeviceBusy = 0x06,
};

/// "illegal data address" etc.; "exception 0xNN" for a code outside the standard set.
std::string modbusExceptionName(std::uint8_t code);

/// One request. `count` is the register count (FC03, FC16); FC06 writes values[0]; FC16 writes all
/// `values` (count == values.size()).
struct ModbusRequest {
    std::uint8_t slave = ft300::kSlaveId;
    std::uint8_t function = 0;
    std::uint16_t address = 0;
    std::uint16_t count = 0;
    std::vector<std::uint16_t> values;

    /// "slave 9, FC03 read 3 registers at 500" -- the "where" of an error message.
    std::string describe() const;
};

ModbusRequest readHoldingRegistersRequest(std::uint16_t address, std::uint16_t count,
                                          std::uint8_t slave = ft300::kSlaveId);
ModbusRequest writeSingleRegisterRequest(std::uint16_t address, std::uint16_t value,
                                         std::uint8_t slave = ft300::kSlaveId);
ModbusRequest writeMultipleRegistersRequest(std::uint16_t address,
                                            std::vector<std::uint16_t> values,
                                            std::uint8_t slave = ft300::kSlaveId);

/// The FT300 requests of the connection sequence (docs/protocols.md §6.3).
ModbusRequest
ft300ReadFirmwareRequest(std::uint8_t slave = ft300::kSlaveId); ///< 09 03 01 F4 00 03 ..
ModbusRequest
ft300ReadSerialNumberRequest(std::uint8_t slave = ft300::kSlaveId); ///< 09 03 01 FE 00 04 ..
ModbusRequest
ft300ReadProductionYearRequest(std::uint8_t slave = ft300::kSlaveId); ///< 09 03 02 02 00 01 ..
ModbusRequest ft300StartStreamRequest(std::uint8_t slave = ft300::kSlaveId); ///< FC16 0x0200 -> 410
/// 50 x 0xFF: the documented stream stop; the driver repeats it until the line goes quiet.
std::vector<std::uint8_t> ft300StreamStopJam();

/// The RTU frame of `request` with its CRC. Throws std::invalid_argument naming the request when
/// it cannot be encoded (unknown function, FC16 count != values.size(), FC06 without a value).
std::vector<std::uint8_t> encodeModbusRequest(const ModbusRequest& request);

/// Outcome of decoding the front of a receive buffer.
enum class ModbusDecodeStatus {
    Incomplete, ///< more bytes needed; nothing consumed
    Ok,
    Exception, ///< a well-formed exception reply (replies only)
    BadCrc,
    Malformed, ///< wrong slave, function, byte count or echo; `error` says which
};

/// A decoded reply. `length_bytes` is the size of the frame examined at the front of the buffer
/// (0 when Incomplete).
struct ModbusReply {
    ModbusDecodeStatus status = ModbusDecodeStatus::Incomplete;
    std::size_t length_bytes = 0;
    std::uint8_t slave = 0;
    std::uint8_t function = 0;
    std::uint8_t exceptionCode = 0;
    std::vector<std::uint16_t> registers; ///< FC03 data
    std::uint16_t address = 0;            ///< FC06/FC16 echo
    std::uint16_t countOrValue = 0;       ///< FC16 echo: count; FC06 echo: value
    std::string error; ///< empty when Ok; else what went wrong and for which request
};

/// Decodes the reply to `request` at the front of `bytes` (a slave answers one request at a time,
/// so the expected length follows from the request: FC03 5 + 2 x count, FC06/FC16 8, exception 5).
ModbusReply parseModbusReply(std::span<const std::uint8_t> bytes, const ModbusRequest& request);

/// A decoded request (emulator side). `length_bytes` as in ModbusReply. A function code other than
/// 03/06/10 is framed as 8 bytes (the size of every fixed-size request) so the slave can answer
/// IllegalFunction.
struct ModbusRequestFrame {
    ModbusDecodeStatus status = ModbusDecodeStatus::Incomplete;
    std::size_t length_bytes = 0;
    ModbusRequest request;
    std::string error;
};

ModbusRequestFrame parseModbusRequest(std::span<const std::uint8_t> bytes);

/// Reply encoders (emulator side), CRC appended.
std::vector<std::uint8_t> encodeReadHoldingRegistersReply(std::uint8_t slave,
                                                          std::span<const std::uint16_t> registers);
std::vector<std::uint8_t> encodeWriteEchoReply(const ModbusRequest& request);
std::vector<std::uint8_t> encodeExceptionReply(std::uint8_t slave, std::uint8_t function,
                                               ModbusException code);

/// Firmware registers 500..502 -> "FTS-1.2.3" (3 ASCII chars, then 3 numbers; docs/protocols.md
/// §6.2).
std::string decodeFt300Firmware(std::span<const std::uint16_t> registers);
/// The driver's device probe: the high byte of register 500 is 'F'.
bool looksLikeFt300Firmware(std::span<const std::uint16_t> registers);
/// Serial registers 510..513 -> "ABC-0042" (number = reg513 << 16 | reg512, at least 4 digits);
/// "UNKNOWN" when the number is 0.
std::string decodeFt300SerialNumber(std::span<const std::uint16_t> registers);

} // namespace snapid::protocol
