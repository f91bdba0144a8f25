// SPDX-License-Identifier: Apache-2.0
// The offsets a campaign visits: the paper's grid, seeded random offsets, or a user's CSV list.
#pragma once

#include "cell/TaskFrame.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace snapid::cell {

/// method.md: dx and dtheta_z each in [-range, range] in steps (the paper: +-2 at 0.5, 81 patterns).
struct GridPlanSettings {
    double rangeX_mm = 2.0;
    double rangeTheta_deg = 2.0;
    double stepX_mm = 0.5;
    double stepTheta_deg = 0.5;
};

/// The most offsets a plan may list (grid, random or CSV; the paper's grid has 81). Larger plans
/// are refused before anything is allocated.
constexpr std::size_t kMaxPlanOffsets = 100000;

/// The grid k*step for |k*step| <= range, dx outer, dtheta_z inner, both ascending.
/// Throws std::invalid_argument for a step <= 0, a negative or non-finite range, or a grid of
/// more than kMaxPlanOffsets offsets.
std::vector<PoseOffset> gridOffsets(const GridPlanSettings& settings = {});

/// `count` (1..kMaxPlanOffsets) offsets uniform in [-rangeX, rangeX] x [-rangeTheta, rangeTheta], from `seed`
/// (the same offsets on every standard library).
std::vector<PoseOffset> randomOffsets(int count, double rangeX_mm, double rangeTheta_deg, std::uint64_t seed);

/// A CSV list of offsets: a header naming the columns (dx_mm and dtheta_z_deg required; dy_mm,
/// dtheta_x_deg, dtheta_y_deg optional), one offset per line; '#' lines and blank lines are
/// skipped. Throws snapid::DataError "FILE:LINE: what" (or "FILE: what" when it cannot be read
/// or lists nothing); a line longer than 4096 bytes or more than kMaxPlanOffsets offsets is refused.
std::vector<PoseOffset> loadOffsetCsv(const std::filesystem::path& file);

} // namespace snapid::cell
