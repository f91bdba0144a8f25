// SPDX-License-Identifier: Apache-2.0
// Decoder of the Robotiq URCap's TCP text stream (port 63351): "( Fx , Fy , Fz , Mx , My , Mz )"
// tuples with no line ends, cut anywhere by TCP.
#pragma once

#include "protocol/ft300/Ft300Range.h"
#include "protocol/SensorSample.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace snapid::protocol {

/// Port of the URCap's stream server on the robot (docs/protocols.md §6.9).
inline constexpr std::uint16_t kUrcapStreamPort = 63351;

/// What the parser has seen since construction or reset().
struct UrcapStreamCounters {
    std::uint64_t tuples = 0; ///< well-formed tuples decoded
    std::uint64_t malformed =
        0; ///< '(' ... ')' spans that were not six numbers, or overlong/unclosed ones
    std::uint64_t garbageBytes = 0; ///< non-blank bytes outside any tuple
};

/// Feed it text chunks cut anywhere; it returns the samples of every complete tuple.
class UrcapStreamParser {
public:
    /// A tuple longer than this without ')' is dropped as malformed (a real one is ~70 chars).
    static constexpr std::size_t kMaxTupleLength_chars = 256;

    explicit UrcapStreamParser(const Ft300Range& range = {}) : _range(range) {}

    /// Appends `chunk`; every tuple completed by it becomes a sample stamped `decodeTime_s`, in
    /// N and N m as sent (the URCap has already subtracted its SET ZRO offset).
    std::vector<SensorSample> feed(std::string_view chunk, double decodeTime_s);

    const UrcapStreamCounters& counters() const { return _counters; }
    /// The last malformed span and why, for the error line ("tuple '( 1 , x )': field 2 ...").
    const std::string& lastError() const { return _lastError; }
    void reset();

    /// Parses the inside of one tuple (text between '(' and ')'): six comma-separated decimal
    /// numbers with optional blanks; empty when it is not that.
    static std::optional<std::array<double, 6>> parseTupleBody(std::string_view body,
                                                               std::string* why = nullptr);

private:
    void malformed(std::string_view span, const std::string& why);

    Ft300Range _range;
    std::string _tuple; ///< text after an open '(' awaiting ')'
    bool _inTuple = false;
    UrcapStreamCounters _counters;
    std::string _lastError;
};

} // namespace snapid::protocol
