// SPDX-License-Identifier: Apache-2.0
// Phase CSV (formats.md "Reading a phase CSV"): readPhaseCsv on the input as a file. A profile that
// loads must survive phaseCsvText and read back equal.
#include "FuzzSupport.h"

#include "method/Dataset.h"
#include "method/Error.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace snapid;
    const auto file = fuzz::scratchFolder() / "phase.csv";
    fuzz::writeFile(file, fuzz::text(data, size));
    Profile profile;
    try {
        profile = readPhaseCsv(file);
    } catch (const DataError&) {
        return 0;
    }
    fuzz::writeFile(file, phaseCsvText(profile));
    const Profile again = readPhaseCsv(file); // a DataError here is a finding: it wrote what it refuses
    if (again.t != profile.t || again.channels != profile.channels) std::abort();
    return 0;
}
