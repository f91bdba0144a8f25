// SPDX-License-Identifier: Apache-2.0
// The taught start pose of a collection campaign: the translation from the nominal start pose
// (task frame) that the operator jogged to and taught in the wizard's cell check. Stored in the
// project's settings, once as the project's last taught pose and once per campaign (its dataset
// name), so that a resume runs its trials from the pose the campaign started with.
#pragma once

#include "cell/SafetyEnvelope.h"
#include "cell/TaskFrame.h"

#include <QString>

#include <optional>
#include <string>
#include <vector>

namespace snapid::project {
class Project;
}

namespace snapid::studio {

struct StartPoseShift {
    double dx_mm = 0.0;
    double dy_mm = 0.0;
    double dz_mm = 0.0; ///< > 0: lower (z points down, the insertion direction)

    bool isNominal() const { return dx_mm == 0.0 && dy_mm == 0.0 && dz_mm == 0.0; }
    bool operator==(const StartPoseShift&) const = default;
};

/// "nominal" or "x +0.20 mm, y 0.00 mm, z 0.00 mm from the nominal", for the pages and the log.
QString startPoseShiftText(const StartPoseShift& shift);

/// The shift the tool is at: its pose (task frame) relative to the nominal start pose (the safety
/// envelope's), in the nominal start pose's axes, rounded to 0.01 mm. Empty when the tool is
/// rotated more than `maxRotation_deg` from the nominal orientation (a taught pose is a translation).
std::optional<StartPoseShift> shiftOfPose(const snapid::cell::TaskPose& tcp, const snapid::cell::TaskPose& nominalStart,
                                          double maxRotation_deg = 0.1);

/// The envelope's verdict on every start pose the campaign would move to: each of `offsets` from
/// the shifted start pose (the reason names the limit when one is outside the workspace box).
snapid::cell::SafetyVerdict startPoseShiftVerdict(const snapid::cell::SafetyLimits& limits, const StartPoseShift& shift,
                                                  const std::vector<snapid::cell::PoseOffset>& offsets);

/// The project's last taught shift (settings.collection.start_pose_shift); nominal when none.
StartPoseShift taughtStartPoseShift(const snapid::project::Project& project);
void setTaughtStartPoseShift(snapid::project::Project& project, const StartPoseShift& shift);
/// The shift a campaign runs with (settings.collection.campaign_start_pose_shifts.DATASET); empty
/// when the campaign has none recorded (it runs from the nominal start pose then).
std::optional<StartPoseShift> campaignStartPoseShift(const snapid::project::Project& project, const std::string& dataset);
void setCampaignStartPoseShift(snapid::project::Project& project, const std::string& dataset, const StartPoseShift& shift);

} // namespace snapid::studio
