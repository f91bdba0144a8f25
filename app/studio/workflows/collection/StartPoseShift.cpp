// SPDX-License-Identifier: Apache-2.0
#include "workflows/collection/StartPoseShift.h"

#include "project/Project.h"

#include "method/Error.h"
#include "method/JsonField.h"

#include <QObject>
#include <QtGlobal>

#include <Eigen/Geometry>

#include <cmath>

namespace snapid::studio {

namespace {

constexpr const char* kGroup = "collection";
constexpr const char* kTaughtKey = "start_pose_shift";
constexpr const char* kCampaignsKey = "campaign_start_pose_shifts";
// The speed the envelope judges a start-pose target with: only its place matters here.
constexpr double kJudgedSpeed_mm_s = 5.0;

double rounded(double value_mm) { return std::round(value_mm * 100.0) / 100.0; }

nlohmann::json shiftJson(const StartPoseShift& s) { return {{"dx_mm", s.dx_mm}, {"dy_mm", s.dy_mm}, {"dz_mm", s.dz_mm}}; }

/// A stored shift (`path` in project.json's settings). Settings are free-form and hand-editable,
/// so an unreadable one counts as none; the log names the file and field
/// ("PROJECT/project.json: collection.start_pose_shift.dx_mm: expected a number, got \"1\"").
std::optional<StartPoseShift> shiftFromJson(const snapid::project::Project& project, const nlohmann::json& j,
                                            const std::string& path) {
    try {
        const snapid::JsonField field(j, project.file().string(), path);
        StartPoseShift s;
        s.dx_mm = field.number("dx_mm", 0.0);
        s.dy_mm = field.number("dy_mm", 0.0);
        s.dz_mm = field.number("dz_mm", 0.0);
        return s;
    } catch (const snapid::DataError& e) {
        qWarning("%s", e.what());
        return std::nullopt;
    }
}

const nlohmann::json* collectionSettings(const snapid::project::Project& project) {
    const auto found = project.settings().find(kGroup);
    return found != project.settings().end() && found->is_object() ? &*found : nullptr;
}

nlohmann::json& collectionSettings(snapid::project::Project& project) {
    nlohmann::json& group = project.settings()[kGroup];
    if (!group.is_object()) group = nlohmann::json::object();
    return group;
}

} // namespace

QString startPoseShiftText(const StartPoseShift& s) {
    if (s.isNominal()) return QObject::tr("nominal");
    return QObject::tr("x %1 mm, y %2 mm, z %3 mm from the nominal")
        .arg(s.dx_mm, 0, 'f', 2)
        .arg(s.dy_mm, 0, 'f', 2)
        .arg(s.dz_mm, 0, 'f', 2);
}

std::optional<StartPoseShift> shiftOfPose(const snapid::cell::TaskPose& tcp, const snapid::cell::TaskPose& nominalStart,
                                          double maxRotation_deg) {
    const double rotation_deg = Eigen::AngleAxisd(tcp.rotation * nominalStart.rotation.transpose()).angle() * 180.0 / M_PI;
    if (rotation_deg > maxRotation_deg) return std::nullopt;
    const Eigen::Vector3d d = nominalStart.rotation.transpose() * (tcp.position_mm - nominalStart.position_mm);
    return StartPoseShift{rounded(d.x()), rounded(d.y()), rounded(d.z())};
}

snapid::cell::SafetyVerdict startPoseShiftVerdict(const snapid::cell::SafetyLimits& limits, const StartPoseShift& shift,
                                                  const std::vector<snapid::cell::PoseOffset>& offsets) {
    const snapid::cell::SafetyEnvelope envelope(limits);
    snapid::cell::MoveRequest request;
    request.speed.speed_mm_s = kJudgedSpeed_mm_s;
    std::vector<snapid::cell::PoseOffset> targets = offsets;
    targets.push_back({}); // the taught pose itself
    for (snapid::cell::PoseOffset o : targets) {
        o.dx_mm += shift.dx_mm;
        o.dy_mm += shift.dy_mm;
        request.to = envelope.startPoseTarget(o);
        request.to.position_mm.z() += shift.dz_mm;
        request.from = request.to; // judged where it is, not how it is reached
        const snapid::cell::SafetyVerdict verdict = envelope.check(request);
        if (!verdict.allowed) return verdict;
    }
    return {};
}

StartPoseShift taughtStartPoseShift(const snapid::project::Project& project) {
    const nlohmann::json* group = collectionSettings(project);
    if (!group || !group->contains(kTaughtKey)) return {};
    return shiftFromJson(project, group->at(kTaughtKey), std::string(kGroup) + "." + kTaughtKey).value_or(StartPoseShift{});
}

void setTaughtStartPoseShift(snapid::project::Project& project, const StartPoseShift& shift) {
    collectionSettings(project)[kTaughtKey] = shiftJson(shift);
}

std::optional<StartPoseShift> campaignStartPoseShift(const snapid::project::Project& project, const std::string& dataset) {
    const nlohmann::json* group = collectionSettings(project);
    if (!group) return std::nullopt;
    const auto campaigns = group->find(kCampaignsKey);
    if (campaigns == group->end() || !campaigns->is_object() || !campaigns->contains(dataset)) return std::nullopt;
    return shiftFromJson(project, campaigns->at(dataset), std::string(kGroup) + "." + kCampaignsKey + "." + dataset);
}

void setCampaignStartPoseShift(snapid::project::Project& project, const std::string& dataset, const StartPoseShift& shift) {
    nlohmann::json& campaigns = collectionSettings(project)[kCampaignsKey];
    if (!campaigns.is_object()) campaigns = nlohmann::json::object();
    campaigns[dataset] = shiftJson(shift);
}

} // namespace snapid::studio
