// SPDX-License-Identifier: Apache-2.0
// The figures the paper reports (Tables 1-5), printed by `snapid demo` beside SnapID's own.
#pragma once

#include <array>

namespace snapid::cli::paper {

constexpr std::array<double, 3> kTSpans{1.8, 1.9, 2.0};
/// Table 1: eq. (1) accuracy [%] of nodes 1..8 at t_span 1.8 / 1.9 / 2.0 s.
constexpr double kNodeAccuracy[8][3] = {{95.8, 95.5, 98.0}, {94.1, 96.1, 95.9}, {95.2, 94.8, 95.5},
                                        {85.5, 91.2, 85.7}, {91.1, 90.8, 91.9}, {86.4, 86.7, 84.2},
                                        {90.5, 91.9, 89.9}, {90.5, 85.9, 83.4}};
/// Table 2: assembly motion only, success rate [%] (of 85).
constexpr double kAssemblyRate[3] = {87.1, 98.8, 97.6};
/// Table 3: additional probing only [%].
constexpr double kProbingOnlyRate = 74.1;
/// Table 4: probing after an uncertain assembly: improved, deteriorated, rate [%].
constexpr int kImproved[3] = {9, 0, 2};
constexpr int kDeteriorated[3] = {4, 0, 0};
constexpr double kCombinedRate[3] = {92.9, 98.8, 100.0};
/// Table 5 at t_span 2.0 s: state, dx mm, dtheta_z deg, assembly / probing / after-uncertain [%].
struct OffsetFigure {
    int state;
    double dx_mm, dtheta_deg;
    double assembly, probing, combined;
};
constexpr OffsetFigure kPerOffset[] = {
    {1, -0.25, -0.25, 80, 80, 100}, {1, -0.5, 0.5, 100, 100, 100}, {1, -0.5, 0, 100, 100, 100},
    {1, 0.25, -0.25, 100, 20, 100}, {1, 0.5, 0.5, 100, 100, 100},  {1, 0.5, 0, 100, 0, 100},
    {1, 0, -0.5, 100, 40, 100},     {1, 0, 0.5, 100, 80, 100},     {1, 0, 0, 100, 20, 100},
    {2, 2, 0, 100, 100, 100},       {3, -2, 0, 80, 100, 100},      {4, 0, 2, 100, 100, 100},
    {5, 0, -2, 100, 100, 100},      {6, 1.5, 1.5, 100, 100, 100},  {7, 1.5, -1.5, 100, 60, 100},
    {8, -1.5, 1.5, 100, 60, 100},   {9, -1.5, -1.5, 100, 100, 100},
};

} // namespace snapid::cli::paper
