// SPDX-License-Identifier: Apache-2.0
// Scans the paper's training and validation plans for numerical chatter in the contact model:
// phases whose force jumps by more than 25 N between consecutive 100 Hz samples more than twice.
// Usage: contact_chatter_report [friction iterations]
#include "cell/CellTrial.h"
#include "cell/PaperCampaigns.h"
#include "cell/VirtualCell.h"
#include <chrono>
#include <cstdio>
#include <cmath>
#include <cstdlib>
using namespace snapid::cell;
int main(int argc, char** argv) {
    auto plan = paperTrainingPlan(50, 1); auto v = paperValidationPlan(5, 2); plan.insert(plan.end(), v.begin(), v.end());
    VirtualCellSettings s;
    if (argc > 1) s.frictionIterations = atoi(argv[1]);
    VirtualCell cell(PartDescription::fourHookBox(), s);
    int bad = 0; auto t0 = std::chrono::steady_clock::now();
    for (const auto& p : plan) {
        auto t = runTrial(cell.devices(), p.id, p.offset, p.seed);
        for (auto& [ph, pr] : t.trial.phases) {
            int spikes = 0;
            for (size_t i = 1; i < pr.size(); ++i) for (int c = 0; c < 3; ++c) if (std::abs(pr.channels[c][i] - pr.channels[c][i-1]) > 25) ++spikes;
            if (spikes > 2) { ++bad; printf("  %s %s (%.2f, %.2f) spikes %d\n", p.id.c_str(), std::string(snapid::phaseKey(ph)).c_str(), p.offset.dx_mm, p.offset.dtheta_z_deg, spikes); }
        }
    }
    printf("iterations %d: %d bad phases of %zu trials, %.2f s\n", s.frictionIterations, bad, plan.size(), std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
}
