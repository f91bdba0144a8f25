// SPDX-License-Identifier: Apache-2.0
// A 6-axis force/torque profile of one phase and its resampling onto a uniform grid.
#pragma once

#include "method/Channel.h"

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace snapid {

/// Samples of one phase: time since the start of the phase's motion (s, strictly increasing)
/// and the six channels (N, N m) in the order Fx Fy Fz Tx Ty Tz.
struct Profile {
    std::vector<double> t;
    std::array<std::vector<double>, kChannelCount> channels;

    size_t size() const { return t.size(); }
    bool empty() const { return t.empty(); }
    double durationSeconds() const { return t.empty() ? 0.0 : t.back(); }
    void append(double tSeconds, const std::array<double, kChannelCount>& wrench);
    void reserve(size_t n);
};

/// Number of grid points on [0, tSpan] at rateHz: round(tSpan * rate) + 1.
int gridPointCount(double tSpanSeconds, double rateHz);

/// Linear resampling of `profile` onto the uniform grid of [0, tSpan] at rateHz; the result has
/// gridPointCount() rows and one column per channel. Before the first sample the first value is
/// held. Throws DataError naming `where` (e.g. "trial p001, phase assembly") when the profile ends
/// before tSpan or has fewer than two samples.
Eigen::MatrixXd resampleProfile(const Profile& profile, double tSpanSeconds, double rateHz,
                                const std::string& where);

} // namespace snapid
