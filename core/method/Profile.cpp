// SPDX-License-Identifier: Apache-2.0
#include "method/Profile.h"
#include "method/NumberText.h"

#include "method/Error.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace snapid {

namespace {

// A profile that ends a hair before t_span (clock rounding of the recorder) still covers the grid.
constexpr double kEndToleranceSeconds = 1e-9;

std::string formatSeconds(double seconds, int decimals) { return fixedNumberText(seconds, decimals); }

// "ends at 1.73 s, shorter than t_span 2.00 s"; more decimals when two decimals would print the
// same number for both (a profile that misses t_span by a millisecond).
std::string describeShortfall(double endSeconds, double tSpanSeconds) {
    int decimals = 2;
    while (decimals < 9 && formatSeconds(endSeconds, decimals) == formatSeconds(tSpanSeconds, decimals))
        ++decimals;
    return "profile ends at " + formatSeconds(endSeconds, decimals) + " s, shorter than t_span " +
           formatSeconds(tSpanSeconds, decimals) + " s";
}

} // namespace

void Profile::append(double tSeconds, const std::array<double, kChannelCount>& wrench) {
    t.push_back(tSeconds);
    for (int c = 0; c < kChannelCount; ++c) channels[c].push_back(wrench[c]);
}

void Profile::reserve(size_t n) {
    t.reserve(n);
    for (auto& channel : channels) channel.reserve(n);
}

int gridPointCount(double tSpanSeconds, double rateHz) {
    if (!std::isfinite(tSpanSeconds) || tSpanSeconds < 0.0)
        throw std::invalid_argument("gridPointCount: t_span must be a finite value >= 0 s, got " +
                                    std::to_string(tSpanSeconds));
    if (!std::isfinite(rateHz) || rateHz <= 0.0)
        throw std::invalid_argument("gridPointCount: rate must be a finite value > 0 Hz, got " +
                                    std::to_string(rateHz));
    return static_cast<int>(std::lround(tSpanSeconds * rateHz)) + 1;
}

Eigen::MatrixXd resampleProfile(const Profile& profile, double tSpanSeconds, double rateHz,
                                const std::string& where) {
    const int gridSize = gridPointCount(tSpanSeconds, rateHz);
    const size_t sampleCount = profile.size();
    if (sampleCount < 2)
        throw DataError(where + ": profile has " + std::to_string(sampleCount) +
                        (sampleCount == 1 ? " sample" : " samples") +
                        ", at least 2 are needed to resample onto t_span " +
                        formatSeconds(tSpanSeconds, 2) + " s");
    for (int c = 0; c < kChannelCount; ++c)
        if (profile.channels[c].size() != sampleCount)
            throw DataError(where + ": channel " + std::string(channelInfo(c).label) + " has " +
                            std::to_string(profile.channels[c].size()) + " samples, the time column " +
                            std::to_string(sampleCount));
    const double endSeconds = profile.t.back();
    if (!(endSeconds >= tSpanSeconds - kEndToleranceSeconds))
        throw DataError(where + ": " + describeShortfall(endSeconds, tSpanSeconds) + " (" +
                        std::to_string(sampleCount) + " samples)");

    // One forward pass over the samples serves all six channels: grid times increase, so the
    // bracketing segment [t_j, t_j+1] only moves forward. Sampling may be irregular (jitter); the
    // weight is computed per grid point from the actual time stamps. Before the first sample the
    // first value is held; a grid point past the last sample (t_span within the tolerance, or the
    // rounding of gridPointCount) holds the last value.
    Eigen::MatrixXd grid(gridSize, kChannelCount);
    const double* t = profile.t.data();
    const size_t lastSegment = sampleCount - 2;
    size_t j = 0;
    for (int k = 0; k < gridSize; ++k) {
        const double tk = static_cast<double>(k) / rateHz;
        while (j < lastSegment && t[j + 1] <= tk) {
            if (!(t[j + 1] > t[j]))
                throw DataError(where + ": time stamps not strictly increasing at sample " +
                                std::to_string(j + 1) + " (t = " + std::to_string(t[j + 1]) + " s)");
            ++j;
        }
        const double span = t[j + 1] - t[j];
        if (!(span > 0.0))
            throw DataError(where + ": time stamps not strictly increasing at sample " +
                            std::to_string(j + 1) + " (t = " + std::to_string(t[j + 1]) + " s)");
        double weight = (tk - t[j]) / span;
        if (weight < 0.0) weight = 0.0;
        if (weight > 1.0) weight = 1.0;
        for (int c = 0; c < kChannelCount; ++c) {
            const double* y = profile.channels[c].data();
            grid(k, c) = y[j] + weight * (y[j + 1] - y[j]);
        }
    }
    return grid;
}

} // namespace snapid
