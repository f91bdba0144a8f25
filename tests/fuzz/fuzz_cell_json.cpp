// SPDX-License-Identifier: Apache-2.0
// Cell description (formats.md "Cell description"): robot, sensor, procedure and safety limits
// from JSON. A description that loads writes a document that loads to the same description.
#include "FuzzSupport.h"

#include "cellconfig/CellDescription.h"
#include "method/Error.h"
#include "method/JsonField.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace snapid;
    const auto& folder = fuzz::scratchFolder();
    cell::CellDescription description;
    try {
        description = cell::cellDescriptionFromJson(parseJsonText(std::string(fuzz::text(data, size)), "cell.json"),
                                                    "cell.json", folder);
    } catch (const DataError&) {
        return 0;
    }
    const nlohmann::json written = cell::cellDescriptionJson(description);
    if (cell::cellDescriptionJson(cell::cellDescriptionFromJson(written, "again", folder)) != written) std::abort();
    return 0;
}
