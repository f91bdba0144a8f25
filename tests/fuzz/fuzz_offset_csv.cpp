// SPDX-License-Identifier: Apache-2.0
// The offset-plan CSV (cli.md "snapid simulate --plan FILE"): loadOffsetCsv on the input as a file.
// A plan that loads lists finite offsets, at most kMaxPlanOffsets of them.
#include "FuzzSupport.h"

#include "cell/OffsetPlan.h"
#include "method/Error.h"

#include <cmath>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace snapid;
    const auto file = fuzz::scratchFolder() / "plan.csv";
    fuzz::writeFile(file, fuzz::text(data, size));
    try {
        const auto offsets = cell::loadOffsetCsv(file);
        if (offsets.empty() || offsets.size() > cell::kMaxPlanOffsets) std::abort();
        for (const auto& o : offsets)
            if (!std::isfinite(o.dx_mm) || !std::isfinite(o.dtheta_z_deg)) std::abort();
    } catch (const DataError&) {
    }
    return 0;
}
