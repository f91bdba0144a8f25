// SPDX-License-Identifier: Apache-2.0
#include "cell/RecoveryBelief.h"

#include "method/State.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace snapid::cell {

namespace {

std::vector<double> axis(double range, double step) {
    const int half = static_cast<int>(std::floor(range / step + 1e-9));
    std::vector<double> values;
    for (int i = -half; i <= half; ++i) values.push_back(i * step);
    return values;
}

int mostProbableOf(const snapid::StateDistribution& p, int preferred) {
    int best = snapid::isValidState(preferred) ? preferred : 1;
    for (int s = 1; s <= snapid::kStateCount; ++s)
        if (p[static_cast<size_t>(s - 1)] > p[static_cast<size_t>(best - 1)]) best = s;
    return best;
}

snapid::Offset shifted(const snapid::Offset& start, const snapid::Offset& correction) {
    snapid::Offset o = start;
    o.dx_mm += correction.dx_mm;
    o.dtheta_z_deg += correction.dtheta_z_deg;
    return o;
}

} // namespace

RecoveryBelief::RecoveryBelief(const RecoveryBeliefSettings& settings) : _settings(settings) {
    if (!(settings.resolution > 0.0) || !(settings.rangeX_mm >= 0.0) || !(settings.rangeThetaZ_deg >= 0.0) ||
        !(settings.likelihoodFloor > 0.0))
        throw std::invalid_argument("recovery belief: the range must not be negative, the resolution and floor positive");
    std::array<int, snapid::kStateCount> perState{};
    for (double dx : axis(settings.rangeX_mm, settings.resolution))
        for (double dth : axis(settings.rangeThetaZ_deg, settings.resolution)) {
            Cell c;
            c.start.dx_mm = dx;
            c.start.dtheta_z_deg = dth;
            ++perState[static_cast<size_t>(offsetDirectionState(c.start, settings.deadZone) - 1)];
            _cells.push_back(c);
        }
    for (Cell& c : _cells)
        c.weight = 1.0 / perState[static_cast<size_t>(offsetDirectionState(c.start, settings.deadZone) - 1)];
}

void RecoveryBelief::observe(const snapid::StateDistribution& states, const snapid::Offset& correction) {
    double total = 0.0;
    for (Cell& c : _cells) {
        const int s = offsetDirectionState(shifted(c.start, correction), _settings.deadZone);
        c.weight *= std::max(_settings.likelihoodFloor, states[static_cast<size_t>(s - 1)]);
        total += c.weight;
    }
    if (total > 0.0)
        for (Cell& c : _cells) c.weight /= total;
}

snapid::StateDistribution RecoveryBelief::statesAt(const snapid::Offset& correction) const {
    snapid::StateDistribution out{};
    double total = 0.0;
    for (const Cell& c : _cells) {
        out[static_cast<size_t>(offsetDirectionState(shifted(c.start, correction), _settings.deadZone) - 1)] += c.weight;
        total += c.weight;
    }
    if (total > 0.0)
        for (double& p : out) p /= total;
    return out;
}

int RecoveryBelief::mostProbableState(const snapid::Offset& correction, int preferred) const {
    return mostProbableOf(statesAt(correction), preferred);
}

int RecoveryBelief::mostProbableError(const snapid::Offset& correction, int preferred) const {
    snapid::StateDistribution p = statesAt(correction);
    p[static_cast<size_t>(snapid::kSuccessState - 1)] = -1.0;
    return mostProbableOf(p, preferred);
}

} // namespace snapid::cell
