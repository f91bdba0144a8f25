// SPDX-License-Identifier: Apache-2.0
// Hand-made trials and datasets for the views' tests: labelled rows without profiles, for
// tables, filters and snapshots, where only ids, offsets and states matter.
#pragma once

#include "method/Dataset.h"

#include <optional>
#include <string>
#include <vector>

namespace snapid::testing {

/// A trial with an id, an offset (mm, deg) and a state (unlabelled when empty); the outcome is
/// "success" for state 1 and "failure" otherwise. No phase profiles.
Trial labelledTrial(const std::string& id, double dx_mm = 0.0, double dtheta_z_deg = 0.0,
                    std::optional<int> state = 1);

/// A dataset named `name` holding `trials`.
Dataset datasetOf(const std::string& name, std::vector<Trial> trials);

} // namespace snapid::testing
