// SPDX-License-Identifier: Apache-2.0
// Modbus RTU framing for the FT300 (docs/protocols.md §6.3). The RTU rules: slave id, function
// code, payload, CRC-16/Modbus low byte first; 16-bit register values travel high byte first. The
// Robotiq driver does not check the reply's slave id; we do, because a reply from another id means
// the wrong device (or settings) and the user should be told so.
#include "protocol/ft300/Ft300Modbus.h"

#include "protocol/ft300/Crc16Modbus.h"

#include <cstdio>
#include <stdexcept>

namespace snapid::protocol {

namespace {
constexpr std::uint8_t kExceptionFlag = 0x80;
constexpr std::size_t kFixedRequestSize_bytes = 8; // slave fn addr(2) count/value(2) crc(2)
constexpr std::size_t kExceptionReplySize_bytes = 5;
constexpr std::uint16_t kMaxReadRegisters = 125;  // Modbus limit for FC03
constexpr std::uint16_t kMaxWriteRegisters = 123; // Modbus limit for FC16

void putBigEndian(std::vector<std::uint8_t>& out, std::uint16_t value) {
    out.push_back(static_cast<std::uint8_t>(value >> 8));
    out.push_back(static_cast<std::uint8_t>(value & 0xFF));
}

std::uint16_t bigEndianAt(std::span<const std::uint8_t> bytes, std::size_t at) {
    return static_cast<std::uint16_t>((bytes[at] << 8) | bytes[at + 1]);
}

std::string hex2(unsigned value) {
    char text[8];
    std::snprintf(text, sizeof text, "%02X", value & 0xFFu);
    return text;
}

std::string hex4(unsigned value) {
    char text[8];
    std::snprintf(text, sizeof text, "%04X", value & 0xFFFFu);
    return text;
}

std::string crcMismatch(std::span<const std::uint8_t> frame) {
    return "CRC mismatch (frame carries 0x" + hex4(storedCrc16Modbus(frame)) + ", computed 0x" +
           hex4(crc16Modbus(frame.first(frame.size() - 2))) + ")";
}
} // namespace

std::string modbusExceptionName(std::uint8_t code) {
    switch (static_cast<ModbusException>(code)) {
    case ModbusException::IllegalFunction:
        return "illegal function";
    case ModbusException::IllegalDataAddress:
        return "illegal data address";
    case ModbusException::IllegalDataValue:
        return "illegal data value";
    case ModbusException::SlaveDeviceFailure:
        return "slave device failure";
    case ModbusException::Acknowledge:
        return "acknowledge (busy with a long command)";
    case ModbusException::SlaveDeviceBusy:
        return "slave device busy";
    }
    return "exception 0x" + hex2(code);
}

std::string ModbusRequest::describe() const {
    const std::string head = "slave " + std::to_string(slave) + ", FC" + hex2(function) + " ";
    switch (static_cast<ModbusFunction>(function)) {
    case ModbusFunction::ReadHoldingRegisters:
        return head + "read " + std::to_string(count) + " register(s) at " +
               std::to_string(address);
    case ModbusFunction::WriteSingleRegister:
        return head + "write register " + std::to_string(address);
    case ModbusFunction::WriteMultipleRegisters:
        return head + "write " + std::to_string(count) + " register(s) at " +
               std::to_string(address);
    }
    return head + "at " + std::to_string(address);
}

ModbusRequest readHoldingRegistersRequest(std::uint16_t address, std::uint16_t count,
                                          std::uint8_t slave) {
    return {
        slave, static_cast<std::uint8_t>(ModbusFunction::ReadHoldingRegisters), address, count, {}};
}

ModbusRequest writeSingleRegisterRequest(std::uint16_t address, std::uint16_t value,
                                         std::uint8_t slave) {
    return {
        slave, static_cast<std::uint8_t>(ModbusFunction::WriteSingleRegister), address, 1, {value}};
}

ModbusRequest writeMultipleRegistersRequest(std::uint16_t address,
                                            std::vector<std::uint16_t> values, std::uint8_t slave) {
    const auto count = static_cast<std::uint16_t>(values.size());
    return {slave, static_cast<std::uint8_t>(ModbusFunction::WriteMultipleRegisters), address,
            count, std::move(values)};
}

ModbusRequest ft300ReadFirmwareRequest(std::uint8_t slave) {
    return readHoldingRegistersRequest(ft300::kRegisterFirmware, ft300::kFirmwareRegisterCount,
                                       slave);
}

ModbusRequest ft300ReadSerialNumberRequest(std::uint8_t slave) {
    return readHoldingRegistersRequest(ft300::kRegisterSerialNumber,
                                       ft300::kSerialNumberRegisterCount, slave);
}

ModbusRequest ft300ReadProductionYearRequest(std::uint8_t slave) {
    return readHoldingRegistersRequest(ft300::kRegisterProductionYear, 1, slave);
}

ModbusRequest ft300StartStreamRequest(std::uint8_t slave) {
    // FC16 rather than FC06: the Robotiq driver starts the stream with FC16 (docs/protocols.md
    // §6.3).
    return writeMultipleRegistersRequest(ft300::kRegisterOutputSelect, {ft300::kOutputSelectStream},
                                         slave);
}

std::vector<std::uint8_t> ft300StreamStopJam() {
    return std::vector<std::uint8_t>(ft300::kJamSignalLength_bytes, ft300::kJamByte);
}

std::vector<std::uint8_t> encodeModbusRequest(const ModbusRequest& request) {
    std::vector<std::uint8_t> frame{request.slave, request.function};
    putBigEndian(frame, request.address);
    switch (static_cast<ModbusFunction>(request.function)) {
    case ModbusFunction::ReadHoldingRegisters:
        if (request.count == 0 || request.count > kMaxReadRegisters)
            throw std::invalid_argument("encodeModbusRequest: " + request.describe() +
                                        ": count must be 1.." + std::to_string(kMaxReadRegisters));
        putBigEndian(frame, request.count);
        break;
    case ModbusFunction::WriteSingleRegister:
        if (request.values.size() != 1)
            throw std::invalid_argument("encodeModbusRequest: " + request.describe() +
                                        ": needs exactly one value, got " +
                                        std::to_string(request.values.size()));
        putBigEndian(frame, request.values[0]);
        break;
    case ModbusFunction::WriteMultipleRegisters:
        if (request.values.empty() || request.values.size() > kMaxWriteRegisters ||
            request.count != request.values.size())
            throw std::invalid_argument(
                "encodeModbusRequest: " + request.describe() + ": count " +
                std::to_string(request.count) + " with " + std::to_string(request.values.size()) +
                " value(s); needs 1.." + std::to_string(kMaxWriteRegisters) + " and equal");
        putBigEndian(frame, request.count);
        frame.push_back(static_cast<std::uint8_t>(2 * request.values.size()));
        for (const std::uint16_t value : request.values)
            putBigEndian(frame, value);
        break;
    default:
        throw std::invalid_argument("encodeModbusRequest: " + request.describe() +
                                    ": function not supported");
    }
    appendCrc16Modbus(frame);
    return frame;
}

ModbusReply parseModbusReply(std::span<const std::uint8_t> bytes, const ModbusRequest& request) {
    ModbusReply reply;
    const std::string where = "FT300 reply to " + request.describe() + ": ";
    if (bytes.size() < 2)
        return reply;
    reply.slave = bytes[0];
    reply.function = bytes[1];

    std::size_t length = 0;
    const bool isException = reply.function == (request.function | kExceptionFlag);
    if (isException) {
        length = kExceptionReplySize_bytes;
    } else if (reply.function != request.function) {
        reply.status = ModbusDecodeStatus::Malformed;
        reply.length_bytes = 2;
        reply.error = where + "unexpected function code 0x" + hex2(reply.function);
        return reply;
    } else if (request.function ==
               static_cast<std::uint8_t>(ModbusFunction::ReadHoldingRegisters)) {
        if (bytes.size() < 3)
            return reply;
        length = 5u + bytes[2];
    } else {
        length = kFixedRequestSize_bytes; // FC06 and FC16 echo 8 bytes
    }
    if (bytes.size() < length)
        return reply;

    const auto frame = bytes.first(length);
    reply.length_bytes = length;
    if (!hasValidCrc16Modbus(frame)) {
        reply.status = ModbusDecodeStatus::BadCrc;
        reply.error = where + crcMismatch(frame);
        return reply;
    }
    if (reply.slave != request.slave) {
        reply.status = ModbusDecodeStatus::Malformed;
        reply.error = where + "answered by slave " + std::to_string(reply.slave) +
                      " (wrong device or slave id setting)";
        return reply;
    }
    if (isException) {
        reply.status = ModbusDecodeStatus::Exception;
        reply.exceptionCode = frame[2];
        reply.error = where + "device exception 0x" + hex2(frame[2]) + " (" +
                      modbusExceptionName(frame[2]) + ")";
        return reply;
    }
    if (request.function == static_cast<std::uint8_t>(ModbusFunction::ReadHoldingRegisters)) {
        const std::size_t byteCount = frame[2];
        if (byteCount != 2u * request.count) {
            reply.status = ModbusDecodeStatus::Malformed;
            reply.error = where + "carries " + std::to_string(byteCount) +
                          " data bytes, expected " + std::to_string(2u * request.count);
            return reply;
        }
        for (std::size_t i = 0; i < request.count; ++i)
            reply.registers.push_back(bigEndianAt(frame, 3 + 2 * i));
    } else {
        reply.address = bigEndianAt(frame, 2);
        reply.countOrValue = bigEndianAt(frame, 4);
        const std::uint16_t expected =
            request.function == static_cast<std::uint8_t>(ModbusFunction::WriteSingleRegister)
                ? request.values.at(0)
                : request.count;
        if (reply.address != request.address || reply.countOrValue != expected) {
            reply.status = ModbusDecodeStatus::Malformed;
            reply.error = where + "echo says address " + std::to_string(reply.address) + " / " +
                          std::to_string(reply.countOrValue) + ", expected " +
                          std::to_string(request.address) + " / " + std::to_string(expected);
            return reply;
        }
    }
    reply.status = ModbusDecodeStatus::Ok;
    return reply;
}

ModbusRequestFrame parseModbusRequest(std::span<const std::uint8_t> bytes) {
    ModbusRequestFrame parsed;
    if (bytes.size() < 2)
        return parsed;
    ModbusRequest& request = parsed.request;
    request.slave = bytes[0];
    request.function = bytes[1];

    std::size_t length = kFixedRequestSize_bytes;
    if (request.function == static_cast<std::uint8_t>(ModbusFunction::WriteMultipleRegisters)) {
        if (bytes.size() < 7)
            return parsed;
        length = 9u + bytes[6];
    }
    if (bytes.size() < length)
        return parsed;

    const auto frame = bytes.first(length);
    parsed.length_bytes = length;
    if (!hasValidCrc16Modbus(frame)) {
        parsed.status = ModbusDecodeStatus::BadCrc;
        parsed.error = "Modbus request: " + crcMismatch(frame);
        return parsed;
    }
    request.address = bigEndianAt(frame, 2);
    const std::uint16_t word = bigEndianAt(frame, 4);
    switch (static_cast<ModbusFunction>(request.function)) {
    case ModbusFunction::ReadHoldingRegisters:
        request.count = word;
        break;
    case ModbusFunction::WriteSingleRegister:
        request.count = 1;
        request.values = {word};
        break;
    case ModbusFunction::WriteMultipleRegisters:
        request.count = word;
        if (frame[6] != 2u * word) {
            parsed.status = ModbusDecodeStatus::Malformed;
            parsed.error = "Modbus request " + request.describe() + ": byte count " +
                           std::to_string(frame[6]) + " does not match " + std::to_string(word) +
                           " register(s)";
            return parsed;
        }
        for (std::size_t i = 0; i < word; ++i)
            request.values.push_back(bigEndianAt(frame, 7 + 2 * i));
        break;
    default:
        request.count = word;
        break;
    }
    parsed.status = ModbusDecodeStatus::Ok;
    return parsed;
}

std::vector<std::uint8_t>
encodeReadHoldingRegistersReply(std::uint8_t slave, std::span<const std::uint16_t> registers) {
    std::vector<std::uint8_t> frame{slave,
                                    static_cast<std::uint8_t>(ModbusFunction::ReadHoldingRegisters),
                                    static_cast<std::uint8_t>(2 * registers.size())};
    for (const std::uint16_t value : registers)
        putBigEndian(frame, value);
    appendCrc16Modbus(frame);
    return frame;
}

std::vector<std::uint8_t> encodeWriteEchoReply(const ModbusRequest& request) {
    std::vector<std::uint8_t> frame{request.slave, request.function};
    putBigEndian(frame, request.address);
    const bool single =
        request.function == static_cast<std::uint8_t>(ModbusFunction::WriteSingleRegister);
    putBigEndian(frame, single ? request.values.at(0) : request.count);
    appendCrc16Modbus(frame);
    return frame;
}

std::vector<std::uint8_t> encodeExceptionReply(std::uint8_t slave, std::uint8_t function,
                                               ModbusException code) {
    std::vector<std::uint8_t> frame{slave, static_cast<std::uint8_t>(function | kExceptionFlag),
                                    static_cast<std::uint8_t>(code)};
    appendCrc16Modbus(frame);
    return frame;
}

std::string decodeFt300Firmware(std::span<const std::uint16_t> registers) {
    if (registers.size() < ft300::kFirmwareRegisterCount)
        throw std::invalid_argument("decodeFt300Firmware: needs 3 registers (500..502), got " +
                                    std::to_string(registers.size()));
    // bytes, high byte first: c0 c1 | c2 major | minor patch
    std::string text;
    text += static_cast<char>(registers[0] >> 8);
    text += static_cast<char>(registers[0] & 0xFF);
    text += static_cast<char>(registers[1] >> 8);
    text += "-" + std::to_string(registers[1] & 0xFF) + "." + std::to_string(registers[2] >> 8) +
            "." + std::to_string(registers[2] & 0xFF);
    return text;
}

bool looksLikeFt300Firmware(std::span<const std::uint16_t> registers) {
    return !registers.empty() && (registers[0] >> 8) == 'F';
}

std::string decodeFt300SerialNumber(std::span<const std::uint16_t> registers) {
    if (registers.size() < ft300::kSerialNumberRegisterCount)
        throw std::invalid_argument("decodeFt300SerialNumber: needs 4 registers (510..513), got " +
                                    std::to_string(registers.size()));
    const std::uint32_t number = (static_cast<std::uint32_t>(registers[3]) << 16) | registers[2];
    if (number == 0)
        return "UNKNOWN";
    char text[32];
    std::snprintf(text, sizeof text, "%c%c%c-%.4lu", static_cast<char>(registers[0] >> 8),
                  static_cast<char>(registers[0] & 0xFF), static_cast<char>(registers[1] >> 8),
                  static_cast<unsigned long>(number));
    return text;
}

} // namespace snapid::protocol
