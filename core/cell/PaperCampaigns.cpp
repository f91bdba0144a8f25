// SPDX-License-Identifier: Apache-2.0
#include "cell/PaperCampaigns.h"

#include "cell/GaussianSource.h"

#include <cstdio>
#include <random>

namespace snapid::cell {

namespace {

std::string trialId(const char* prefix, int index) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%s%03d", prefix, index);
    return buf;
}

} // namespace

std::vector<PlannedTrial> paperTrainingPlan(int repeats, std::uint64_t seed) {
    std::vector<PoseOffset> grid;
    for (int ix = -4; ix <= 4; ++ix)
        for (int it = -4; it <= 4; ++it) grid.push_back({0.5 * ix, 0.0, 0.0, 0.0, 0.5 * it});
    std::vector<PlannedTrial> plan;
    for (const auto& o : grid) plan.push_back({trialId("t", static_cast<int>(plan.size()) + 1), o, 0});
    std::mt19937_64 rng(seed);
    for (int r = 0; r < repeats; ++r) {
        // Our own bounded draw: the same repeats with every standard library.
        const auto pick = static_cast<size_t>(rng() % grid.size());
        plan.push_back({trialId("t", static_cast<int>(plan.size()) + 1), grid[pick], 0});
    }
    for (size_t i = 0; i < plan.size(); ++i) plan[i].seed = mixSeed(seed, i + 1);
    return plan;
}

std::vector<PlannedTrial> paperValidationPlan(int perPattern, std::uint64_t seed) {
    // Table 5 of the paper: (dx mm, dtheta_z deg).
    const double patterns[][2] = {
        {-0.25, -0.25}, {-0.5, 0.5}, {-0.5, 0.0}, {0.25, -0.25}, {0.5, 0.5}, {0.5, 0.0}, {0.0, -0.5},
        {0.0, 0.5}, {0.0, 0.0},                                   // state 1
        {2.0, 0.0}, {-2.0, 0.0}, {0.0, 2.0}, {0.0, -2.0},         // states 2..5
        {1.5, 1.5}, {1.5, -1.5}, {-1.5, 1.5}, {-1.5, -1.5},       // states 6..9
    };
    std::vector<PlannedTrial> plan;
    for (const auto& p : patterns)
        for (int k = 0; k < perPattern; ++k) {
            PlannedTrial t;
            t.id = trialId("v", static_cast<int>(plan.size()) + 1);
            t.offset = {p[0], 0.0, 0.0, 0.0, p[1]};
            t.seed = mixSeed(seed, plan.size() + 1);
            plan.push_back(t);
        }
    return plan;
}

} // namespace snapid::cell
