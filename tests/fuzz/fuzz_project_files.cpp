// SPDX-License-Identifier: Apache-2.0
// The project folder's JSON files (formats.md "Model registry", project.json): the first byte of
// the input picks the file (0: project.json, 1: models/registry.json, 2: a registry entry.json),
// the rest is its text, read by the project's own readers from a scratch project folder.
#include "FuzzSupport.h"

#include "method/Error.h"
#include "project/ModelRegistry.h"
#include "project/Project.h"
#include "project/RegistryEntry.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace snapid;
    if (size == 0) return 0;
    const auto folder = fuzz::scratchFolder() / "project";
    const std::string_view content = fuzz::text(data + 1, size - 1);
    try {
        switch (data[0] % 3) {
        case 0:
            fuzz::writeFile(folder / "project.json", content);
            (void)project::Project::open(folder);
            break;
        case 1: {
            fuzz::writeFile(folder / "models" / "registry.json", content);
            const project::ModelRegistry registry(folder / "models");
            (void)registry.activeVersion();
            (void)registry.history();
            break;
        }
        default:
            fuzz::writeFile(folder / "entry.json", content);
            (void)project::readRegistryEntry(folder / "entry.json");
        }
    } catch (const DataError&) {
    }
    return 0;
}
