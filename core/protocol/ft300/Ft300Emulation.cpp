// SPDX-License-Identifier: Apache-2.0
// FT300 emulation (docs/protocols.md §6.2-6.4). Choices the sources leave open, made here:
// - unmapped registers answer IllegalDataAddress (a real unit's behaviour there is not documented);
// - the stream stops after a run of 50 consecutive 0xFF, the length the Robotiq driver sends, so a
//   driver that jams too briefly fails against the emulator;
// - while streaming the sensor answers no Modbus request (manual: it stops polling-mode replies).
#include "protocol/ft300/Ft300Emulation.h"

#include "protocol/ft300/Crc16Modbus.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace snapid::protocol {

namespace {
constexpr std::uint16_t kMaxReadRegisters = 125;

std::int16_t toCounts(double value, double countsPerUnit) {
    const double counts = std::round(value * countsPerUnit);
    const double clamped = std::clamp(counts, double(std::numeric_limits<std::int16_t>::min()),
                                      double(std::numeric_limits<std::int16_t>::max()));
    return static_cast<std::int16_t>(clamped);
}

std::int16_t channelCounts(const std::array<double, 6>& wrench, int channel) {
    return toCounts(wrench[channel],
                    channel < 3 ? kFt300ForceCounts_per_N : kFt300TorqueCounts_per_Nm);
}

std::uint16_t asciiPair(const std::string& text, std::size_t at) {
    const auto charAt = [&](std::size_t i) {
        return i < text.size() ? static_cast<std::uint8_t>(text[i]) : 0u;
    };
    return static_cast<std::uint16_t>((charAt(at) << 8) | charAt(at + 1));
}
} // namespace

std::array<std::uint8_t, kFt300FrameSize_bytes>
encodeFt300Frame(const std::array<double, 6>& wrench_N_Nm) {
    std::array<std::uint8_t, kFt300FrameSize_bytes> frame{};
    frame[0] = kFt300FrameHeader0;
    frame[1] = kFt300FrameHeader1;
    for (int c = 0; c < 6; ++c) {
        const auto counts = static_cast<std::uint16_t>(channelCounts(wrench_N_Nm, c));
        frame[2 + 2 * c] = static_cast<std::uint8_t>(counts & 0xFF);
        frame[3 + 2 * c] = static_cast<std::uint8_t>(counts >> 8);
    }
    const std::uint16_t crc =
        crc16Modbus(std::span<const std::uint8_t>(frame.data(), kFt300FrameSize_bytes - 2));
    frame[14] = static_cast<std::uint8_t>(crc & 0xFF);
    frame[15] = static_cast<std::uint8_t>(crc >> 8);
    return frame;
}

// ---------------------------------------------------------------------------------------------
Ft300RegisterMap::Ft300RegisterMap(const Ft300Identity& identity, std::uint8_t slave)
    : _slave(slave) {
    for (std::uint16_t r = 0; r < 6; ++r)
        _registers[ft300::kRegisterForceX + r] = 0;
    for (std::uint16_t r = 0; r < 3; ++r)
        _registers[ft300::kRegisterAccelerationX + r] = 0;
    _registers[ft300::kRegisterOutputSelect] = 0;
    const std::string& fw = identity.firmwarePrefix;
    _registers[ft300::kRegisterFirmware] = asciiPair(fw, 0);
    _registers[ft300::kRegisterFirmware + 1] = static_cast<std::uint16_t>(
        ((fw.size() > 2 ? static_cast<std::uint8_t>(fw[2]) : 0u) << 8) | identity.firmwareMajor);
    _registers[ft300::kRegisterFirmware + 2] =
        static_cast<std::uint16_t>((identity.firmwareMinor << 8) | identity.firmwarePatch);
    const std::string& sn = identity.serialPrefix;
    _registers[ft300::kRegisterSerialNumber] = asciiPair(sn, 0);
    _registers[ft300::kRegisterSerialNumber + 1] =
        static_cast<std::uint16_t>((sn.size() > 2 ? static_cast<std::uint8_t>(sn[2]) : 0u) << 8);
    _registers[ft300::kRegisterSerialNumber + 2] =
        static_cast<std::uint16_t>(identity.serialNumber & 0xFFFF);
    _registers[ft300::kRegisterSerialNumber + 3] =
        static_cast<std::uint16_t>(identity.serialNumber >> 16);
    _registers[ft300::kRegisterProductionYear] = identity.productionYear;
}

void Ft300RegisterMap::setWrench(const std::array<double, 6>& wrench_N_Nm) {
    for (int c = 0; c < 6; ++c)
        _registers[static_cast<std::uint16_t>(ft300::kRegisterForceX + c)] =
            static_cast<std::uint16_t>(channelCounts(wrench_N_Nm, c));
}

std::uint16_t Ft300RegisterMap::holdingRegister(std::uint16_t address) const {
    const auto it = _registers.find(address);
    if (it == _registers.end())
        throw std::out_of_range("Ft300RegisterMap: register " + std::to_string(address) +
                                " is not mapped");
    return it->second;
}

std::vector<std::uint8_t> Ft300RegisterMap::answer(const ModbusRequest& request) {
    if (request.slave != _slave)
        return {};
    const auto fail = [&](ModbusException code) {
        return encodeExceptionReply(_slave, request.function, code);
    };
    switch (static_cast<ModbusFunction>(request.function)) {
    case ModbusFunction::ReadHoldingRegisters: {
        if (request.count == 0 || request.count > kMaxReadRegisters)
            return fail(ModbusException::IllegalDataValue);
        std::vector<std::uint16_t> values;
        for (std::uint32_t a = request.address; a < std::uint32_t(request.address) + request.count;
             ++a) {
            const auto it = _registers.find(static_cast<std::uint16_t>(a));
            if (a > 0xFFFF || it == _registers.end())
                return fail(ModbusException::IllegalDataAddress);
            values.push_back(it->second);
        }
        return encodeReadHoldingRegistersReply(_slave, values);
    }
    case ModbusFunction::WriteSingleRegister:
    case ModbusFunction::WriteMultipleRegisters:
        if (request.values.empty() || request.values.size() != request.count)
            return fail(ModbusException::IllegalDataValue);
        if (request.address != ft300::kRegisterOutputSelect || request.count != 1)
            return fail(ModbusException::IllegalDataAddress);
        _registers[ft300::kRegisterOutputSelect] = request.values[0];
        return encodeWriteEchoReply(request);
    }
    return fail(ModbusException::IllegalFunction);
}

// ---------------------------------------------------------------------------------------------
void Ft300FrameEncoder::injectGarbage(std::span<const std::uint8_t> bytes) {
    _pendingGarbage.insert(_pendingGarbage.end(), bytes.begin(), bytes.end());
}

void Ft300FrameEncoder::setPeriodicGarbage(int period, std::vector<std::uint8_t> garbage) {
    _garbagePeriod = period;
    _garbagePhase = 0;
    _periodicGarbage = std::move(garbage);
}

std::vector<std::uint8_t> Ft300FrameEncoder::nextFrame(const std::array<double, 6>& wrench_N_Nm) {
    if (_stalled)
        return {};
    std::vector<std::uint8_t> out = std::move(_pendingGarbage);
    _pendingGarbage.clear();
    if (_garbagePeriod > 0 && _garbagePhase++ % _garbagePeriod == 0)
        out.insert(out.end(), _periodicGarbage.begin(), _periodicGarbage.end());

    std::array<double, 6> reading = wrench_N_Nm;
    for (int c = 0; c < 6; ++c) {
        const double limit = c < 3 ? _range.force_N : _range.torque_Nm;
        reading[c] = _saturated ? (reading[c] < 0.0 ? -limit : limit)
                                : std::clamp(reading[c], -limit, limit);
    }
    auto frame = encodeFt300Frame(reading);
    bool corrupt = false;
    if (_badCrcFramesLeft > 0) {
        --_badCrcFramesLeft;
        corrupt = true;
    }
    if (_badCrcPeriod > 0 && _badCrcPhase++ % _badCrcPeriod == 0)
        corrupt = true;
    if (corrupt)
        frame[14] ^= 0x5A; // any flip breaks the CRC; the header stays intact on purpose

    out.insert(out.end(), frame.begin(), frame.end());
    ++_framesSent;
    return out;
}

// ---------------------------------------------------------------------------------------------
Ft300EmulatedSensor::Ft300EmulatedSensor(const Ft300Identity& identity, std::uint8_t slave,
                                         std::size_t jamRunToStop_bytes)
    : _registers(identity, slave), _jamRunToStop_bytes(jamRunToStop_bytes) {}

std::vector<std::uint8_t> Ft300EmulatedSensor::receive(std::span<const std::uint8_t> bytes) {
    std::vector<std::uint8_t> out;
    if (_streaming) {
        for (const std::uint8_t byte : bytes) {
            _jamRun_bytes = byte == ft300::kJamByte ? _jamRun_bytes + 1 : 0;
            if (_jamRun_bytes >= _jamRunToStop_bytes) {
                _streaming = false;
                _jamRun_bytes = 0;
                _requestBuffer.clear();
                _registers.clearStreamRequest();
                // the rest of this write is the tail of the jam: nothing to answer
                return out;
            }
        }
        return out;
    }

    _requestBuffer.insert(_requestBuffer.end(), bytes.begin(), bytes.end());
    for (;;) {
        // Without RTU silence timing, framing is by content: skip bytes that cannot start a
        // request for this slave (jam bytes, line noise).
        const auto start =
            std::find(_requestBuffer.begin(), _requestBuffer.end(), _registers.slave());
        _requestBuffer.erase(_requestBuffer.begin(), start);
        const ModbusRequestFrame parsed = parseModbusRequest(_requestBuffer);
        if (parsed.status == ModbusDecodeStatus::Incomplete)
            break;
        if (parsed.status != ModbusDecodeStatus::Ok) {
            _requestBuffer.erase(_requestBuffer.begin()); // a slave ignores a corrupted frame
            continue;
        }
        _requestBuffer.erase(_requestBuffer.begin(),
                             _requestBuffer.begin() +
                                 static_cast<std::ptrdiff_t>(parsed.length_bytes));
        const auto reply = _registers.answer(parsed.request);
        out.insert(out.end(), reply.begin(), reply.end());
        if (_registers.streamRequested()) {
            _streaming = true;
            _jamRun_bytes = 0;
            _requestBuffer.clear(); // the sensor stops listening for requests
            break;
        }
    }
    return out;
}

std::vector<std::uint8_t> Ft300EmulatedSensor::tick(const std::array<double, 6>& wrench_N_Nm) {
    _registers.setWrench(wrench_N_Nm);
    if (!_streaming)
        return {};
    return _encoder.nextFrame(wrench_N_Nm);
}

} // namespace snapid::protocol
