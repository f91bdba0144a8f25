// SPDX-License-Identifier: Apache-2.0
// FT300 stream decoding (docs/protocols.md §6.4).
//
// Resynchronisation: the stream has no gaps we can see through a serial port, so the only framing
// cue is the 0x20 0x4E header plus the CRC. The parser keeps the buffer aligned on a header: bytes
// before a header are discarded one at a time; a candidate whose CRC fails drops only its first
// byte, so a real frame starting inside the 16 rejected bytes (a header hidden in garbage, a
// truncated frame) is still found. The Robotiq C driver instead keeps only the newest valid frame
// per read; we deliver every frame, because the identification wants the full 100 Hz profile.
#include "protocol/ft300/Ft300StreamParser.h"

#include "protocol/ft300/Crc16Modbus.h"

#include <algorithm>

namespace snapid::protocol {

namespace {
std::int16_t littleEndianInt16(std::uint8_t low, std::uint8_t high) {
    return static_cast<std::int16_t>(static_cast<std::uint16_t>(low | (high << 8)));
}
} // namespace

std::array<double, 6>
Ft300StreamParser::decodeChannels(std::span<const std::uint8_t, kFt300FrameSize_bytes> frame) {
    std::array<double, 6> wrench{};
    for (int c = 0; c < 6; ++c) {
        const double counts = littleEndianInt16(frame[2 + 2 * c], frame[3 + 2 * c]);
        wrench[c] = counts / (c < 3 ? kFt300ForceCounts_per_N : kFt300TorqueCounts_per_Nm);
    }
    return wrench;
}

void Ft300StreamParser::discardFront(std::size_t count) {
    if (count == 0)
        return;
    if (!_discarding) {
        ++_counters.resyncs;
        _discarding = true;
    }
    _counters.garbageBytes += count;
    _buffer.erase(_buffer.begin(), _buffer.begin() + static_cast<std::ptrdiff_t>(count));
}

std::vector<SensorSample> Ft300StreamParser::feed(std::span<const std::uint8_t> chunk,
                                                  double decodeTime_s) {
    _buffer.insert(_buffer.end(), chunk.begin(), chunk.end());
    std::vector<SensorSample> samples;
    for (;;) {
        // Align on the next header; a lone trailing 0x20 may be the start of one.
        std::size_t headerAt = 0;
        while (headerAt < _buffer.size()) {
            if (_buffer[headerAt] == kFt300FrameHeader0 &&
                (headerAt + 1 == _buffer.size() || _buffer[headerAt + 1] == kFt300FrameHeader1))
                break;
            ++headerAt;
        }
        discardFront(headerAt);
        if (_buffer.size() < kFt300FrameSize_bytes)
            break;

        const std::span<const std::uint8_t, kFt300FrameSize_bytes> frame(_buffer.data(),
                                                                         kFt300FrameSize_bytes);
        if (!hasValidCrc16Modbus(frame)) {
            ++_counters.crcErrors;
            discardFront(1);
            continue;
        }
        SensorSample sample;
        sample.t_s = decodeTime_s;
        sample.wrench = decodeChannels(frame);
        sample.saturated = _range.saturates(sample.wrench);
        samples.push_back(sample);
        ++_counters.frames;
        _discarding = false;
        _buffer.erase(_buffer.begin(), _buffer.begin() + kFt300FrameSize_bytes);
    }
    return samples;
}

void Ft300StreamParser::reset() {
    _buffer.clear();
    _counters = {};
    _discarding = false;
}

} // namespace snapid::protocol
