// SPDX-License-Identifier: Apache-2.0
// The URCap's text stream (docs/protocols.md §6.9): "( Fx , Fy , Fz , Mx , My , Mz )" tuples cut
// anywhere. Whole and chunked (sizes from the first byte) must give the same samples and counters.
#include "FuzzSupport.h"

#include "protocol/ft300/UrcapStreamParser.h"

#include <cmath>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace snapid::protocol;
    if (size == 0) return 0;
    const std::size_t chunk = 1 + data[0] % 29;
    const std::string_view stream = snapid::fuzz::text(data + 1, size - 1);

    UrcapStreamParser whole;
    const auto all = whole.feed(stream, 1.0);
    UrcapStreamParser cut;
    std::vector<SensorSample> pieces;
    for (std::size_t at = 0; at < stream.size(); at += chunk) {
        const auto got = cut.feed(stream.substr(at, chunk), 1.0);
        pieces.insert(pieces.end(), got.begin(), got.end());
    }
    if (pieces.size() != all.size() || cut.counters().tuples != whole.counters().tuples ||
        cut.counters().malformed != whole.counters().malformed)
        std::abort();
    for (std::size_t i = 0; i < all.size(); ++i) {
        if (all[i].wrench != pieces[i].wrench) std::abort();
        for (double v : all[i].wrench)
            if (!std::isfinite(v)) std::abort();
    }
    return 0;
}
