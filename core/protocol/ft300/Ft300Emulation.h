// SPDX-License-Identifier: Apache-2.0
// The FT300 as an emulator plays it, without I/O: its Modbus register map and its 100 Hz frame
// encoder with fault injection (garbage bytes, bad CRC, stall, saturation).
#pragma once

#include "protocol/ft300/Ft300Modbus.h"
#include "protocol/ft300/Ft300Range.h"
#include "protocol/ft300/Ft300StreamParser.h"

#include <array>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

namespace snapid::protocol {

/// What the emulated sensor reports about itself (registers 500..514).
struct Ft300Identity {
    std::string firmwarePrefix = "FTS"; ///< 3 ASCII chars
    std::uint8_t firmwareMajor = 3;
    std::uint8_t firmwareMinor = 0;
    std::uint8_t firmwarePatch = 2;
    std::string serialPrefix = "EMU"; ///< 3 ASCII chars
    std::uint32_t serialNumber = 42;  ///< 0 reads back as "UNKNOWN"
    std::uint16_t productionYear = 2024;
};

/// The 16-byte stream frame of `wrench_N_Nm` (Fx Fy Fz N, Mx My Mz N m): rounded to 0.01 N /
/// 0.001 N m and clamped to int16, CRC appended. No range clipping.
std::array<std::uint8_t, kFt300FrameSize_bytes>
encodeFt300Frame(const std::array<double, 6>& wrench_N_Nm);

/// The holding registers of the FT300 (docs/protocols.md §6.2) and the slave that answers them.
/// Unmapped addresses answer IllegalDataAddress; only register 410 is writable.
class Ft300RegisterMap {
public:
    explicit Ft300RegisterMap(const Ft300Identity& identity = {},
                              std::uint8_t slave = ft300::kSlaveId);

    std::uint8_t slave() const { return _slave; }
    /// Sets registers 180..185 from a wrench (N, N m), rounded and clamped to int16.
    void setWrench(const std::array<double, 6>& wrench_N_Nm);
    /// Register value; throws std::out_of_range naming the address when unmapped.
    std::uint16_t holdingRegister(std::uint16_t address) const;

    /// The reply bytes to a decoded request; empty when addressed to another slave (RTU slaves
    /// stay silent then). Exceptions: IllegalFunction for other than 03/06/10, IllegalDataAddress
    /// for unmapped or read-only targets, IllegalDataValue for counts outside 1..125.
    std::vector<std::uint8_t> answer(const ModbusRequest& request);

    /// True once 0x0200 was written to register 410 (cleared by clearStreamRequest()).
    bool streamRequested() const {
        return _registers.at(ft300::kRegisterOutputSelect) == ft300::kOutputSelectStream;
    }
    void clearStreamRequest() { _registers[ft300::kRegisterOutputSelect] = 0; }

private:
    std::uint8_t _slave;
    std::map<std::uint16_t, std::uint16_t> _registers;
};

/// Stream encoder with fault hooks. Faults are deterministic (a test or the emulator's flags
/// decide when), so runs repeat exactly.
class Ft300FrameEncoder {
public:
    explicit Ft300FrameEncoder(const Ft300Range& range = {}) : _range(range) {}

    /// The bytes to send for one 100 Hz tick: queued garbage, then the frame of `wrench_N_Nm`
    /// clipped to the rated range (the sensor saturates there). Empty while stalled.
    std::vector<std::uint8_t> nextFrame(const std::array<double, 6>& wrench_N_Nm);

    /// Sends `bytes` before the next frame.
    void injectGarbage(std::span<const std::uint8_t> bytes);
    /// The next `frames` frames carry a wrong CRC.
    void corruptNextCrcs(int frames) { _badCrcFramesLeft += frames; }
    /// Every `period` frames (from the next one), `garbage` is sent first; 0 disables.
    void setPeriodicGarbage(int period, std::vector<std::uint8_t> garbage);
    /// Every `period` frames (from the next one), the CRC is wrong; 0 disables.
    void setPeriodicBadCrc(int period) {
        _badCrcPeriod = period;
        _badCrcPhase = 0;
    }
    /// While stalled, nextFrame() sends nothing (the sensor went silent).
    void setStalled(bool stalled) { _stalled = stalled; }
    bool isStalled() const { return _stalled; }
    /// While saturated, every channel reads its full range with the sign of the true value
    /// (+ for zero): an overloaded sensor.
    void setSaturated(bool saturated) { _saturated = saturated; }

    /// Frames produced (stalled ticks excluded).
    std::uint64_t framesSent() const { return _framesSent; }

private:
    Ft300Range _range;
    std::vector<std::uint8_t> _pendingGarbage;
    std::vector<std::uint8_t> _periodicGarbage;
    int _garbagePeriod = 0;
    int _garbagePhase = 0;
    int _badCrcPeriod = 0;
    int _badCrcPhase = 0;
    int _badCrcFramesLeft = 0;
    bool _stalled = false;
    bool _saturated = false;
    std::uint64_t _framesSent = 0;
};

/// The whole emulated sensor on the serial line: Modbus slave until the stream starts, then a
/// frame source until a jam run of 0xFF stops it. Feed it what the host writes; it returns what
/// the sensor writes back.
class Ft300EmulatedSensor {
public:
    explicit Ft300EmulatedSensor(const Ft300Identity& identity = {},
                                 std::uint8_t slave = ft300::kSlaveId,
                                 std::size_t jamRunToStop_bytes = ft300::kJamSignalLength_bytes);

    /// Bytes from the host. In Modbus mode: answers every complete request (bytes that cannot
    /// start a request for this slave, and bad-CRC frames, are dropped silently as on a bus). In
    /// stream mode: ignored, except that `jamRunToStop_bytes` consecutive 0xFF stop the stream.
    std::vector<std::uint8_t> receive(std::span<const std::uint8_t> bytes);

    /// One 100 Hz tick: a frame of `wrench_N_Nm` while streaming (through the encoder's faults),
    /// else nothing. Also keeps registers 180..185 current.
    std::vector<std::uint8_t> tick(const std::array<double, 6>& wrench_N_Nm);

    bool isStreaming() const { return _streaming; }
    Ft300RegisterMap& registers() { return _registers; }
    Ft300FrameEncoder& encoder() { return _encoder; }

private:
    Ft300RegisterMap _registers;
    Ft300FrameEncoder _encoder;
    std::size_t _jamRunToStop_bytes;
    std::size_t _jamRun_bytes = 0;
    std::vector<std::uint8_t> _requestBuffer;
    bool _streaming = false;
};

} // namespace snapid::protocol
