// SPDX-License-Identifier: Apache-2.0
// The paper's trial procedure on the device interfaces (approach, zero, assembly, probing,
// completion, outcome): the same code drives the virtual cell now and the real cell later. Its
// motions are TrialProcedure.h's, which online identification (RecoveryExecution.h) runs too.
#pragma once

#include "cell/CellFixture.h"
#include "cell/ForceSensor.h"
#include "cell/RobotArm.h"
#include "cell/TrialProcedure.h"
#include "method/Dataset.h"

#include <atomic>
#include <cstdint>
#include <string>

namespace snapid::cell {

/// The three device faces of one cell, and who hears the recorded phases begin (optional).
struct CellDevices {
    RobotArm& arm;
    ForceSensor& sensor;
    CellFixture& fixture;
    PhaseStarted phaseStarted = {};
};

struct RecordedTrial {
    snapid::Trial trial;             ///< id, offset, state, outcome and the recorded phases
    PoseOffset offset;               ///< the full commanded offset
    std::uint64_t seed = 0;
    double assemblyPeakFz_N = 0.0;   ///< max Fz in the recorded assembly phase
    double peakFz_N = 0.0;           ///< max Fz from the zero to the end of the trial
    bool seated = false;
    bool completionStoppedOnForce = false;
    snapid::Profile completion;      ///< the completing insertion (with probing)
    double assemblyStart_s = 0.0;    ///< ForceSensor::now_s() at the start of the assembly motion
};

/// Runs one trial of the paper's procedure (docs/virtual-cell.md "Trial procedure") on `devices`:
/// resetPart(seed), start pose, settle, zero; the assembly motion (with probing stopped at
/// assemblyStop_s, else to the end of the insertion, force limit forceLimit_N); with probing
/// probe_px and probe_nx and the completing insertion; the outcome from
/// CellFixture::partSeated(). The one implementation of the procedure: campaigns, batch
/// simulation, the physics tests and the reports all run it. Throws snapid::Cancelled when
/// `cancel` is set (checked between motions) or the arm reports MoveEnd::Stopped; ArmError from
/// the arm.
RecordedTrial runTrial(const CellDevices& devices, const std::string& id, const PoseOffset& offset,
                       std::uint64_t seed, const TrialProcedureSettings& settings = {},
                       const std::atomic<bool>* cancel = nullptr);

} // namespace snapid::cell
