// SPDX-License-Identifier: Apache-2.0
// The URScript subset (docs/protocols.md §2.2/§4): the parser the emulator runs on every program it
// receives. Refusals are UrScriptSyntaxError naming a line inside the text.
#include "FuzzSupport.h"

#include "protocol/ur/UrScriptSubset.h"

#include <algorithm>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace snapid::protocol;
    const std::string_view text = snapid::fuzz::text(data, size);
    try {
        (void)parseUrScriptSubset(text);
    } catch (const UrScriptSyntaxError& e) {
        const auto lines = 1 + std::count(text.begin(), text.end(), '\n');
        if (e.line() < 1 || e.line() > lines) std::abort();
    }
    return 0;
}
