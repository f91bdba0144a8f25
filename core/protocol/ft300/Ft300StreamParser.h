// SPDX-License-Identifier: Apache-2.0
// Decoder of the FT300's binary stream: 16-byte frames, resynchronising on the 0x20 0x4E header.
#pragma once

#include "protocol/ft300/Ft300Range.h"
#include "protocol/SensorSample.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace snapid::protocol {

/// Stream frame layout (docs/protocols.md §6.4): header 0x20 0x4E, Fx Fy Fz Mx My Mz as int16
/// little-endian, CRC-16/Modbus of the first 14 bytes, low byte first.
inline constexpr std::size_t kFt300FrameSize_bytes = 16;
inline constexpr std::uint8_t kFt300FrameHeader0 = 0x20;
inline constexpr std::uint8_t kFt300FrameHeader1 = 0x4E;
/// Wire scaling: Fx..Fz carry N x 100, Mx..Mz carry N m x 1000.
inline constexpr double kFt300ForceCounts_per_N = 100.0;
inline constexpr double kFt300TorqueCounts_per_Nm = 1000.0;

/// What the parser has seen since construction or reset().
struct Ft300StreamCounters {
    std::uint64_t frames = 0;    ///< valid frames decoded
    std::uint64_t crcErrors = 0; ///< 16-byte candidates starting with the header whose CRC failed
    std::uint64_t resyncs =
        0; ///< times sync was lost: runs of discarded bytes between valid frames
    std::uint64_t garbageBytes =
        0; ///< bytes discarded, i.e. not part of a valid frame (bad-CRC frames included)
};

/// Feed it byte chunks cut anywhere; it returns the samples of every complete valid frame.
class Ft300StreamParser {
public:
    explicit Ft300StreamParser(const Ft300Range& range = {}) : _range(range) {}

    /// Appends `chunk` and decodes every complete frame in the buffer. Each sample carries
    /// `decodeTime_s` (the caller's clock at decode) and `saturated` per the range. A trailing
    /// partial frame is kept for the next call.
    std::vector<SensorSample> feed(std::span<const std::uint8_t> chunk, double decodeTime_s);

    const Ft300StreamCounters& counters() const { return _counters; }
    /// Bytes held back waiting for the rest of a frame.
    std::size_t pendingBytes() const { return _buffer.size(); }
    /// Drops the buffer and clears the counters (after a reconnect).
    void reset();

    /// Decodes one 16-byte frame's six channels to N and N m (header and CRC not checked).
    static std::array<double, 6>
    decodeChannels(std::span<const std::uint8_t, kFt300FrameSize_bytes> frame);

private:
    void discardFront(std::size_t count);

    Ft300Range _range;
    std::vector<std::uint8_t> _buffer;
    Ft300StreamCounters _counters;
    bool _discarding = false;
};

} // namespace snapid::protocol
