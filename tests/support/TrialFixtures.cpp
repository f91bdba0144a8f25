// SPDX-License-Identifier: Apache-2.0
#include "TrialFixtures.h"

namespace snapid::testing {

Trial labelledTrial(const std::string& id, double dx_mm, double dtheta_z_deg, std::optional<int> state) {
    Trial t;
    t.id = id;
    t.offset = Offset{dx_mm, dtheta_z_deg};
    t.state = state;
    if (state) t.outcome = *state == 1 ? "success" : "failure";
    return t;
}

Dataset datasetOf(const std::string& name, std::vector<Trial> trials) {
    Dataset d;
    d.name = name;
    d.trials = std::move(trials);
    return d;
}

} // namespace snapid::testing
