// SPDX-License-Identifier: Apache-2.0
// The motion phases of one trial: the assembly motion and the two probing moves.
#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace snapid {

enum class Phase { Assembly = 0, ProbePx, ProbeNx };

constexpr std::array<Phase, 3> kAllPhases{Phase::Assembly, Phase::ProbePx, Phase::ProbeNx};

/// The key used in dataset.json, file names and model JSON: "assembly", "probe_px", "probe_nx".
std::string_view phaseKey(Phase phase);

/// The phase named by `key`, or nothing when the key is unknown.
std::optional<Phase> phaseFromKey(std::string_view key);

} // namespace snapid
