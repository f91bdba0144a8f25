// SPDX-License-Identifier: Apache-2.0
#include "method/BuildInfo.h"

// SNAPID_GIT_REVISION is defined for this file only: it changes at every configure, and a
// definition on the whole target would recompile everything that includes the core.
namespace snapid {

std::string gitRevision() { return SNAPID_GIT_REVISION; }

std::string snapidVersionString() {
    std::string v = SNAPID_VERSION;
    const std::string rev = gitRevision();
    if (!rev.empty()) v += " (" + rev + ")";
    return v;
}

} // namespace snapid
