// SPDX-License-Identifier: Apache-2.0
// Which SnapID built this binary: the release version and, from a git checkout, the revision.
#pragma once

#include <string>

namespace snapid {

/// The git revision the build was configured from ("546328e"), empty outside a checkout.
std::string gitRevision();

/// The version with the revision when known: "0.1.0 (546328e)" or "0.1.0".
std::string snapidVersionString();

} // namespace snapid
