// SPDX-License-Identifier: Apache-2.0
#include "cell/InsertionOutcome.h"
#include "method/MessageCatalogue.h"
#include "method/NumberText.h"

#include "method/Channel.h"

#include <cmath>

namespace snapid::cell {

namespace {

// Outcome texts are shown, logged and stored: '.' whatever the locale; catalogue messages, so
// the collection wizard shows them in the user's language.
std::string reason(const char* id, double a, int decimalsA, double b) {
    return snapid::formatMessage(id, {snapid::fixedNumberText(a, decimalsA), snapid::fixedNumberText(b, 0)});
}

} // namespace

InsertionOutcome classifyInsertion(const snapid::Profile& insertion, const InsertionOutcomeSettings& s) {
    InsertionOutcome result;
    const size_t n = insertion.size();
    if (n < 2) {
        result.reason = snapid::formatMessage("outcome.noInsertion");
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
        result.reason = reason("outcome.snapThrough", bestDrop_N, 0, bestPeak_N);
    } else if (limitAt < n) {
        result.seated = false;
        result.reason = reason("outcome.jam", jam_N, 0, s.forceLimit_N);
    } else if (peak_N < s.minPeak_N) {
        result.reason = reason("outcome.noContact", peak_N, 1, s.minPeak_N);
    } else {
        result.reason = reason("outcome.unclear", peak_N, 0, bestDrop_N);
    }
    return result;
}

} // namespace snapid::cell
