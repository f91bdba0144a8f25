// SPDX-License-Identifier: Apache-2.0
#include "method/TreeCalibration.h"

#include <algorithm>
#include <cmath>

namespace snapid {

namespace {

constexpr double kSmallest = 1e-12;

double logLossOf(const std::vector<StateDistribution>& predicted, const std::vector<int>& truth) {
    double sum = 0.0;
    for (size_t i = 0; i < predicted.size(); ++i)
        sum -= std::log(std::max(kSmallest, predicted[i][static_cast<size_t>(truth[i] - 1)]));
    return predicted.empty() ? 0.0 : sum / static_cast<double>(predicted.size());
}

size_t argmax(const StateDistribution& p) {
    return static_cast<size_t>(std::max_element(p.begin(), p.end()) - p.begin());
}

} // namespace

StateDistribution calibrated(const StateDistribution& raw, const std::vector<int>& states,
                             const TreeCalibration& c) {
    StateDistribution out{};
    if (states.empty()) return raw;
    // Tempering in log space, relative to the largest, so that no power underflows to 0/0.
    double largest = 0.0;
    for (int s : states) largest = std::max(largest, raw[static_cast<size_t>(s - 1)]);
    if (!(largest > 0.0)) largest = 1.0;
    double total = 0.0;
    for (int s : states) {
        const double p = raw[static_cast<size_t>(s - 1)];
        const double t = p > 0.0 ? std::exp(std::log(p / largest) / c.temperature) : 0.0;
        out[static_cast<size_t>(s - 1)] = t;
        total += t;
    }
    const double uniform = 1.0 / static_cast<double>(states.size());
    for (int s : states) {
        double& p = out[static_cast<size_t>(s - 1)];
        p = (1.0 - c.floor) * (total > 0.0 ? p / total : uniform) + c.floor * uniform;
    }
    return out;
}

Reliability reliabilityOf(const std::vector<StateDistribution>& predicted, const std::vector<int>& truth,
                          int binCount) {
    Reliability r;
    r.trials = static_cast<int>(predicted.size());
    r.bins.resize(static_cast<size_t>(std::max(1, binCount)));
    for (size_t b = 0; b < r.bins.size(); ++b) {
        r.bins[b].from = static_cast<double>(b) / static_cast<double>(r.bins.size());
        r.bins[b].to = static_cast<double>(b + 1) / static_cast<double>(r.bins.size());
    }
    for (size_t i = 0; i < predicted.size(); ++i) {
        const auto& p = predicted[i];
        const size_t truthIndex = static_cast<size_t>(truth[i] - 1);
        for (size_t s = 0; s < p.size(); ++s) {
            const double e = p[s] - (s == truthIndex ? 1.0 : 0.0);
            r.brier += e * e;
        }
        const size_t decided = argmax(p);
        const size_t b = std::min(r.bins.size() - 1, static_cast<size_t>(p[decided] * static_cast<double>(r.bins.size())));
        r.bins[b].count += 1;
        r.bins[b].meanPredicted += p[decided];
        r.bins[b].observed += decided == truthIndex ? 1.0 : 0.0;
    }
    for (auto& b : r.bins)
        if (b.count > 0) {
            b.meanPredicted /= b.count;
            b.observed /= b.count;
        }
    if (r.trials > 0) r.brier /= r.trials;
    r.logLoss = logLossOf(predicted, truth);
    return r;
}

TreeCalibration fitTreeCalibration(const std::vector<StateDistribution>& raw, const std::vector<int>& truth,
                                   const std::vector<int>& states) {
    TreeCalibration best;
    double bestLoss = 0.0;
    bool first = true;
    std::vector<StateDistribution> trial(raw.size());
    // Floors from none to a fifth; temperatures from 0.25 to 16, log-spaced around 1.
    for (double floor : {0.0, 0.001, 0.003, 0.01, 0.03, 0.1, 0.2}) {
        for (int k = -12; k <= 24; ++k) {
            const TreeCalibration c{std::pow(2.0, k / 6.0), floor};
            for (size_t i = 0; i < raw.size(); ++i) trial[i] = calibrated(raw[i], states, c);
            const double loss = logLossOf(trial, truth);
            const double change = std::abs(std::log(c.temperature)) + c.floor;
            const double bestChange = std::abs(std::log(best.temperature)) + best.floor;
            if (first || loss < bestLoss - 1e-12 || (std::abs(loss - bestLoss) <= 1e-12 && change < bestChange)) {
                best = c;
                bestLoss = loss;
                first = false;
            }
        }
    }
    return best;
}

TreeCalibrationRecord calibrateTree(const std::vector<StateDistribution>& raw, const std::vector<int>& truth,
                                    const std::vector<int>& states, int folds) {
    TreeCalibrationRecord record;
    record.folds = folds;
    record.parameters = fitTreeCalibration(raw, truth, states);
    record.before = reliabilityOf(raw, truth);
    std::vector<StateDistribution> after(raw.size());
    for (size_t i = 0; i < raw.size(); ++i) after[i] = calibrated(raw[i], states, record.parameters);
    record.after = reliabilityOf(after, truth);
    return record;
}

} // namespace snapid
