// SPDX-License-Identifier: Apache-2.0
// The part supply and the female fixture of the cell: what a campaign needs besides the arm and
// the sensor (a new part between trials, whether the part seated).
#pragma once

#include <cstdint>

namespace snapid::cell {

/// Implemented by the virtual cell (a new simulated part, its seated state) and, on the real cell,
/// by the operator's confirmation or a gripper/fixture routine. Calls block.
class CellFixture {
public:
    virtual ~CellFixture() = default;

    /// Removes the assembled part and puts a new male part in the gripper, the arm at its reset
    /// pose above the fixture. `trialSeed` seeds everything random in a simulated trial.
    virtual void resetPart(std::uint64_t trialSeed) = 0;
    /// True when the male part is fully snapped in and seated.
    virtual bool partSeated() const = 0;
};

} // namespace snapid::cell
