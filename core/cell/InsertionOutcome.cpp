// SPDX-License-Identifier: Apache-2.0
#include "cell/InsertionOutcome.h"
#include "method/NumberText.h"

#include "method/Channel.h"

#include <cmath>
#include <cstdio>

namespace snapid::cell {

namespace {

// Outcome texts are shown, logged and stored: '.' whatever the locale.
std::string format(const char* pattern, double a, double b) { return snapid::formatNumbers(pattern, a, b); }

} // namespace

InsertionOutcome classifyInsertion(const snapid::Profile& insertion, const InsertionOutcomeSettings& s) {
    InsertionOutcome result;
    const size_t n = insertion.size();
    if (n < 2) {
        result.reason = "no insertion recorded";
        return result;
    }
    const auto& fx = insertion.channels[0];
    const auto& fy = insertion.channels[1];
    const auto& fz = insertion.channels[2];

    // Where the motion ran into the force limit (the procedure stops every contact move there).
    const double jam_N = s.jamFraction * s.forceLimit_N;
    size_t limitAt = n;
    for (size_t i = 0; i < n; ++i) {
        if (std::sqrt(fx[i] * fx[i] + fy[i] * fy[i] + fz[i] * fz[i]) >= jam_N) {
            limitAt = i;
            break;
        }
    }

    // The snap: a peak of |Fz| followed, within the window, by a fall of dropFraction of it. Only
    // before the limit: once seated, the part is pressed against the fixture's floor and the
    // force may climb to the limit, which is no jam.
    double bestDrop_N = 0.0;
    double bestPeak_N = 0.0;
    double peak_N = 0.0;
    for (size_t j = 0; j < limitAt; ++j) {
        const double p = std::abs(fz[j]);
        peak_N = std::max(peak_N, p);
        if (p < s.minPeak_N) continue;
        double lowest = p;
        for (size_t k = j + 1; k < n && insertion.t[k] - insertion.t[j] <= s.dropWindow_s; ++k)
            lowest = std::min(lowest, std::abs(fz[k]));
        if (p - lowest > bestDrop_N) {
            bestDrop_N = p - lowest;
            bestPeak_N = p;
        }
    }
    for (size_t i = limitAt; i < n; ++i) peak_N = std::max(peak_N, std::abs(fz[i]));
    result.peakFz_N = peak_N;
    result.drop_N = bestDrop_N;

    if (bestPeak_N > 0.0 && bestDrop_N >= s.dropFraction * bestPeak_N) {
        result.seated = true;
        result.reason = format("snap-through: Fz fell by %.0f N from a peak of %.0f N", bestDrop_N, bestPeak_N);
    } else if (limitAt < n) {
        result.seated = false;
        result.reason = format("jam: the force reached %.0f N (limit %.0f N) with no snap before", jam_N, s.forceLimit_N);
    } else if (peak_N < s.minPeak_N) {
        result.reason = format("unclear: hardly any contact (peak Fz %.1f N, below %.0f N)", peak_N, s.minPeak_N);
    } else {
        result.reason = format("unclear: no snap and no jam (peak Fz %.0f N, largest fall %.0f N)", peak_N, bestDrop_N);
    }
    return result;
}

} // namespace snapid::cell
