// SPDX-License-Identifier: Apache-2.0
// Carrying out a run's plan on the cell: only from the pose it was made at, and ended as stopped
// by the Studio's Stop, however the safe arm reports the stopped motion; the same recovery loop
// as `snapid run`.
#pragma once

#include "cell/RecoveryRunner.h"
#include "cell/TaskFrame.h"

#include <QString>

#include <atomic>
#include <functional>

namespace snapid::studio::run {

/// How far the arm may be from the pose a plan was made at when the plan starts: a plan is a
/// sequence of relative moves, so from anywhere else it goes somewhere else.
inline constexpr double kPlanPoseTolerance_mm = 0.5;
inline constexpr double kPlanPoseTolerance_deg = 0.5;

/// Empty when `now` is within the tolerance of `decision`, else why run `runId`'s plan is refused.
QString planPoseRefusal(const QString& runId, const snapid::cell::TaskPose& decision, const snapid::cell::TaskPose& now);

/// recoverFrom (the recovery loop of `snapid run`: the plan, then up to maxRetries insertions
/// identified again), where the user's Stop ends the run as Stopped however it reaches the loop:
/// MoveEnd::Stopped from the arm, a SafetyStop while `cancel` is set (the Stop's latch ending the
/// motion) or snapid::Cancelled during an identification; the interrupted step is recorded with
/// MoveEnd::Stopped. Any other error is thrown on.
snapid::cell::RecoveryRun recoverUntilStopped(const snapid::cell::CellDevices& devices, const snapid::Model& model,
                                              const snapid::cell::IdentifiedInsertion& insertion,
                                              const snapid::cell::RecoveryRunSettings& settings,
                                              const std::function<void(const snapid::cell::RecoveryStep&)>& onStep,
                                              const std::atomic<bool>& cancel);

} // namespace snapid::studio::run
