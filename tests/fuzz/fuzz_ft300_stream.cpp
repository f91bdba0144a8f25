// SPDX-License-Identifier: Apache-2.0
// The FT300's binary stream (docs/protocols.md §6.4): the parser must give the same samples and
// counters whether the bytes come whole or cut into chunks (sizes taken from the input's first
// byte), and every sample is finite.
#include "FuzzSupport.h"

#include "protocol/ft300/Ft300StreamParser.h"

#include <cmath>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace snapid::protocol;
    if (size == 0) return 0;
    const std::size_t chunk = 1 + data[0] % 23;
    const auto stream = snapid::fuzz::bytes(data + 1, size - 1);

    Ft300StreamParser whole;
    const auto all = whole.feed(stream, 1.0);
    Ft300StreamParser cut;
    std::vector<SensorSample> pieces;
    for (std::size_t at = 0; at < stream.size(); at += chunk) {
        const auto got = cut.feed(stream.subspan(at, std::min(chunk, stream.size() - at)), 1.0);
        pieces.insert(pieces.end(), got.begin(), got.end());
    }
    if (pieces.size() != all.size() || cut.counters().frames != whole.counters().frames ||
        cut.counters().crcErrors != whole.counters().crcErrors || cut.pendingBytes() != whole.pendingBytes())
        std::abort();
    for (std::size_t i = 0; i < all.size(); ++i) {
        if (all[i].wrench != pieces[i].wrench || all[i].saturated != pieces[i].saturated) std::abort();
        for (double v : all[i].wrench)
            if (!std::isfinite(v)) std::abort();
    }
    if (whole.pendingBytes() >= 2 * kFt300FrameSize_bytes) std::abort(); // the buffer stays bounded
    return 0;
}
