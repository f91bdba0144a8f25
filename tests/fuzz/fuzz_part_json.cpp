// SPDX-License-Identifier: Apache-2.0
// Part description (formats.md "Part description"): the JSON reader and every geometry rule. A
// part that loads writes the same document back.
#include "FuzzSupport.h"

#include "cell/PartDescription.h"
#include "method/Error.h"
#include "method/JsonField.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace snapid;
    cell::PartDescription part;
    try {
        part = cell::partDescriptionFromJson(parseJsonText(std::string(fuzz::text(data, size)), "part.json"), "part.json");
    } catch (const DataError&) {
        return 0;
    }
    const nlohmann::json written = cell::partDescriptionJson(part);
    if (cell::partDescriptionJson(cell::partDescriptionFromJson(written, "again")) != written) std::abort();
    return 0;
}
