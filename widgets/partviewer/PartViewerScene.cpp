// SPDX-License-Identifier: Apache-2.0
#include "partviewer/PartViewerScene.h"

#include <algorithm>
#include <cmath>

namespace snapid::widgets::partviewer {

namespace {

constexpr double kMm = 0.001;
const Eigen::Vector4f kMaleColor{0.93f, 0.62f, 0.25f, 1.0f};
const Eigen::Vector4f kHookColor{0.84f, 0.52f, 0.18f, 1.0f};
const Eigen::Vector4f kGhostColor{0.45f, 0.70f, 0.98f, 0.28f};
const Eigen::Vector4f kTargetGhostColor{0.18f, 0.82f, 0.42f, 0.34f};
const Eigen::Vector4f kFemaleColor{0.58f, 0.61f, 0.66f, 1.0f};
const Eigen::Vector4f kFixtureColor{0.33f, 0.35f, 0.39f, 1.0f};
const Eigen::Vector4f kSensorColor{0.20f, 0.21f, 0.23f, 1.0f};
const Eigen::Vector4f kGripperColor{0.12f, 0.12f, 0.13f, 1.0f};
const Eigen::Vector4f kFingerColor{0.55f, 0.56f, 0.58f, 1.0f};
const Eigen::Vector4f kPathColor{0.10f, 0.38f, 0.92f, 1.0f};
const Eigen::Vector4f kForceColor{0.86f, 0.08f, 0.10f, 1.0f};
const Eigen::Vector4f kGridColor{0.72f, 0.74f, 0.78f, 1.0f};
constexpr double kGridHalf_m = 0.6;
constexpr double kGridStep_m = 0.1;
constexpr double kFt300Radius_m = 0.0375; // FT 300 housing: 75 mm across, 37.5 mm high
constexpr double kFt300Height_m = 0.0375;
constexpr double kGripperHeight_m = 0.08;
constexpr double kFixtureMargin_m = 0.01;
constexpr double kWaypointRadius_m = 0.0007;
constexpr double kMinPartsRadius_m = 0.03;

const std::shared_ptr<const TriangleMesh>& unitBox() {
    static const auto m = std::make_shared<const TriangleMesh>(makeBox(Eigen::Vector3f::Ones()));
    return m;
}
const std::shared_ptr<const TriangleMesh>& unitCylinder() {
    static const auto m = std::make_shared<const TriangleMesh>(makeCylinder(1.0f, 1.0f, 24));
    return m;
}
const std::shared_ptr<const TriangleMesh>& unitCone() {
    static const auto m = std::make_shared<const TriangleMesh>(makeCone(1.0f, 1.0f, 24));
    return m;
}
const std::shared_ptr<const TriangleMesh>& unitSphere() {
    static const auto m = std::make_shared<const TriangleMesh>(makeSphere(1.0f, 8, 16));
    return m;
}

Eigen::Matrix4f model(const Eigen::Isometry3d& pose, const Eigen::Vector3d& scale = Eigen::Vector3d::Ones()) {
    Eigen::Affine3d a = pose * Eigen::Scaling(scale);
    return a.matrix().cast<float>();
}

Eigen::Isometry3d translation(const Eigen::Vector3d& t) {
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.translation() = t;
    return p;
}

Bounds transformed(const Bounds& local, const Eigen::Affine3d& t) {
    Bounds b;
    if (local.empty()) return b;
    for (int c = 0; c < 8; ++c)
        b.add(t * Eigen::Vector3d((c & 1) ? local.max.x() : local.min.x(), (c & 2) ? local.max.y() : local.min.y(),
                                  (c & 4) ? local.max.z() : local.min.z()));
    return b;
}

} // namespace

Eigen::Vector4f nominalGhostColor() { return kGhostColor; }
Eigen::Vector4f targetGhostColor() { return kTargetGhostColor; }

Eigen::Vector4f hookPhaseColor(snapid::cell::HookPhase phase) {
    using snapid::cell::HookPhase;
    switch (phase) {
    case HookPhase::Free: return {0.62f, 0.62f, 0.64f, 1.0f};
    case HookPhase::Entering: return {0.98f, 0.84f, 0.10f, 1.0f};
    case HookPhase::Sliding: return {0.98f, 0.50f, 0.05f, 1.0f};
    case HookPhase::Releasing: return {0.85f, 0.20f, 0.85f, 1.0f};
    case HookPhase::Latched: return {0.15f, 0.70f, 0.25f, 1.0f};
    case HookPhase::OnRim: return {0.90f, 0.10f, 0.10f, 1.0f};
    }
    return {0.62f, 0.62f, 0.64f, 1.0f};
}

PartViewerScene::PartViewerScene(const CellPlacement& placement) : _placement(placement) {
    rebuildParts();
    _partPose = _placement.startPose();
    _joints = _placement.settings().layout.homeJoints;
    followPartWithRobot();
}

void PartViewerScene::setPlacement(const CellPlacement& placement) {
    _placement = placement;
    rebuildParts();
    followPartWithRobot();
}

void PartViewerScene::rebuildParts() {
    _parts = partMeshes(_placement.part());
    _maleBody = std::make_shared<const TriangleMesh>(_parts.maleBody);
    _female = std::make_shared<const TriangleMesh>(_parts.female);
    _hookMeshes.clear();
    for (const auto& h : _parts.hooks) _hookMeshes.push_back(std::make_shared<const TriangleMesh>(h.mesh));
}

void PartViewerScene::setRobot(std::shared_ptr<const UrdfRobotModel> robot) {
    _robot = std::move(robot);
    if (_jointsFromCell)
        setJointAngles(_joints);
    else
        followPartWithRobot();
}

void PartViewerScene::setJointAngles(const std::array<double, 6>& q) {
    _jointsFromCell = true;
    _joints = q;
    if (_robot) _linkPoses = _robot->linkPoses(q);
}

void PartViewerScene::setPartPose(const snapid::cell::TaskPose& pose) {
    _partPose = pose;
    followPartWithRobot();
}

void PartViewerScene::followPartWithRobot() {
    if (_jointsFromCell) return;
    if (const auto q = _placement.jointAnglesFor(_partPose, _joints)) _joints = *q;
    if (_robot) _linkPoses = _robot->linkPoses(_joints);
}

Eigen::Isometry3d PartViewerScene::flangeInBase() const {
    if (!_robot) return _placement.flangeInBase(_partPose);
    // ROS-Industrial URDFs carry the controller's base frame as link "base": measure from it.
    Eigen::Isometry3d reference = Eigen::Isometry3d::Identity();
    if (const auto base = _linkPoses.find("base"); base != _linkPoses.end()) reference = base->second.inverse();
    const auto tool = _linkPoses.find(_robot->toolLink());
    return tool == _linkPoses.end() ? _placement.flangeInBase(_partPose) : Eigen::Isometry3d(reference * tool->second);
}

void PartViewerScene::addMale(std::vector<DrawItem>& items, const Eigen::Isometry3d& partInBase,
                              const std::optional<Eigen::Vector4f>& ghostColor) const {
    const Eigen::Vector3d mm = Eigen::Vector3d::Constant(kMm);
    const bool ghost = ghostColor.has_value();
    items.push_back({_maleBody, model(partInBase, mm), ghost ? *ghostColor : kMaleColor, false});
    for (std::size_t i = 0; i < _hookMeshes.size(); ++i) {
        const HookMesh& hook = _parts.hooks[i];
        Eigen::Vector4f color = ghost ? *ghostColor : kHookColor;
        Eigen::Isometry3d bend = Eigen::Isometry3d::Identity();
        if (!ghost && i < _hookStates.size()) {
            const auto& state = _hookStates[i];
            if (_toggles.hooks) color = hookPhaseColor(state.phase);
            // The arm bends about its root: the tip moves inward by the deflection.
            const Eigen::Vector3d tangent = Eigen::Vector3d::UnitZ().cross(hook.normal);
            const double angle = std::atan2(state.deflection_mm, hook.beamLength_mm);
            bend = translation(hook.root_mm) * Eigen::AngleAxisd(angle, -tangent) * translation(-hook.root_mm);
        }
        const Eigen::Affine3d m = partInBase * Eigen::Scaling(kMm) * bend;
        items.push_back({_hookMeshes[i], m.matrix().cast<float>(), color, false});
    }
}

void PartViewerScene::addTool(std::vector<DrawItem>& items, const Eigen::Isometry3d& flange) const {
    const Eigen::Vector3d tcp = _placement.toolOffset_m();
    items.push_back({unitCylinder(), model(flange * translation({0, 0, 0.5 * kFt300Height_m}),
                                           {kFt300Radius_m, kFt300Radius_m, kFt300Height_m}),
                     kSensorColor, false});
    const double bodyTop = kFt300Height_m, bodyBottom = kFt300Height_m + kGripperHeight_m;
    const double gripHalf = _parts.gripHalfWidth_mm * kMm;
    items.push_back({unitBox(), model(flange * translation({tcp.x(), tcp.y(), 0.5 * (bodyTop + bodyBottom)}),
                                      {0.05, 2.0 * gripHalf + 0.02, kGripperHeight_m}),
                     kGripperColor, false});
    const double fingerBottom = tcp.z() - _parts.gripBottom_mm * kMm;
    if (fingerBottom > bodyBottom) {
        for (const double side : {-1.0, 1.0}) {
            const double y = tcp.y() + side * (gripHalf + 0.003);
            items.push_back({unitBox(), model(flange * translation({tcp.x(), y, 0.5 * (bodyBottom + fingerBottom)}),
                                              {0.016, 0.006, fingerBottom - bodyBottom}),
                             kFingerColor, false});
        }
    }
}

void PartViewerScene::addArrow(std::vector<DrawItem>& items, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                               double radius, const Eigen::Vector4f& rgba, bool onTop) const {
    const Eigen::Vector3d d = to - from;
    const double length = d.norm();
    if (length <= 1e-9) return;
    const Eigen::Vector3d dir = d / length;
    const double head = std::min(0.35 * length, 7.0 * radius);
    Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
    frame.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), dir).toRotationMatrix();
    frame.translation() = from;
    const double shaft = length - head;
    items.push_back({unitCylinder(), model(frame * translation({0, 0, 0.5 * shaft}), {radius, radius, shaft}), rgba, onTop});
    items.push_back({unitCone(), model(frame * translation({0, 0, shaft}), {2.4 * radius, 2.4 * radius, head}), rgba, onTop});
}

std::vector<DrawItem> PartViewerScene::drawItems() const {
    std::vector<DrawItem> items;
    const Eigen::Isometry3d task = _placement.taskInBase();
    const Eigen::Vector3d mm = Eigen::Vector3d::Constant(kMm);

    // Robot links at the forward kinematics of the current joints.
    if (_robot) {
        Eigen::Isometry3d reference = Eigen::Isometry3d::Identity();
        if (const auto base = _linkPoses.find("base"); base != _linkPoses.end()) reference = base->second.inverse();
        for (const auto& v : _robot->visuals()) {
            const auto pose = _linkPoses.find(v.link);
            if (pose == _linkPoses.end() || !v.mesh) continue;
            items.push_back({v.mesh, model(reference * pose->second * v.origin), v.rgba, false});
        }
    }
    addTool(items, flangeInBase());

    // Female on its fixture, the male part at its pose.
    items.push_back({_female, model(task, mm), kFemaleColor, false});
    const Eigen::Vector3d femaleBottom = task * Eigen::Vector3d(0, 0, _parts.femaleDepth_mm * kMm);
    if (femaleBottom.z() > 0.0) {
        const Bounds f = transformed(_female->bounds(), Eigen::Affine3d(task) * Eigen::Scaling(kMm));
        const Eigen::Vector3d size = f.max - f.min + Eigen::Vector3d::Constant(2.0 * kFixtureMargin_m);
        items.push_back({unitBox(),
                         model(translation({f.centre().x(), f.centre().y(), 0.5 * femaleBottom.z()}),
                               {size.x(), size.y(), femaleBottom.z()}),
                         kFixtureColor, false});
    }
    const Eigen::Isometry3d part = _placement.partInBase(_partPose);
    addMale(items, part, std::nullopt);

    if (_toggles.axes) {
        const double baseLength = 0.12, baseRadius = 0.002;
        const Eigen::Vector3d o = Eigen::Vector3d::Zero();
        addArrow(items, o, {baseLength, 0, 0}, baseRadius, {0.85f, 0.15f, 0.15f, 1.0f}, false);
        addArrow(items, o, {0, baseLength, 0}, baseRadius, {0.15f, 0.65f, 0.20f, 1.0f}, false);
        addArrow(items, o, {0, 0, baseLength}, baseRadius, {0.15f, 0.30f, 0.90f, 1.0f}, false);
        const double taskLength = 0.03, taskRadius = 0.0006;
        const Eigen::Vector3d t0 = task.translation();
        addArrow(items, t0, t0 + taskLength * task.linear().col(0), taskRadius, {0.85f, 0.15f, 0.15f, 1.0f}, false);
        addArrow(items, t0, t0 + taskLength * task.linear().col(1), taskRadius, {0.15f, 0.65f, 0.20f, 1.0f}, false);
        addArrow(items, t0, t0 + taskLength * task.linear().col(2), taskRadius, {0.15f, 0.30f, 0.90f, 1.0f}, false);
    }
    if (_toggles.path)
        for (const auto& waypoint : _path) {
            const Eigen::Vector3d p = task * (waypoint.position_mm * kMm);
            items.push_back({unitSphere(), model(translation(p), Eigen::Vector3d::Constant(kWaypointRadius_m)), kPathColor, false});
        }
    // Translucent last (the renderer draws them after the opaque ones).
    if (_toggles.ghost) addMale(items, _placement.partInBase(_placement.startPose()), kGhostColor);
    if (_targetPose) addMale(items, _placement.partInBase(*_targetPose), kTargetGhostColor);
    if (const auto label = forceLabel())
        addArrow(items, part.translation(), label->tip_m, 0.0008, kForceColor, true);
    return items;
}

std::optional<ForceLabel> PartViewerScene::forceLabel() const {
    if (!_toggles.force || !_wrench) return std::nullopt;
    const Eigen::Vector3d f_tool((*_wrench)[0], (*_wrench)[1], (*_wrench)[2]);
    const double magnitude = f_tool.norm();
    if (!(magnitude > 0.0)) return std::nullopt;
    const Eigen::Isometry3d part = _placement.partInBase(_partPose);
    // The sensor is mounted square on the flange: its frame is the tool frame.
    const Eigen::Vector3d f_base = part.linear() * f_tool;
    const double length_m = std::max(magnitude * _forceScale_mm_per_N * kMm, 0.002);
    return ForceLabel{part.translation() + length_m * f_base / magnitude, magnitude};
}

std::vector<LineBatch> PartViewerScene::lines() const {
    std::vector<LineBatch> out;
    if (_toggles.grid) {
        LineBatch grid;
        grid.rgba = kGridColor;
        const int n = static_cast<int>(std::lround(kGridHalf_m / kGridStep_m));
        for (int i = -n; i <= n; ++i) {
            const float v = float(i * kGridStep_m), h = float(kGridHalf_m);
            grid.vertices.insert(grid.vertices.end(), {{v, -h, 0.0f}, {v, h, 0.0f}, {-h, v, 0.0f}, {h, v, 0.0f}});
        }
        out.push_back(std::move(grid));
    }
    if (_toggles.path && _path.size() >= 2) {
        LineBatch path;
        path.rgba = kPathColor;
        path.strip = true;
        for (const auto& waypoint : _path)
            path.vertices.push_back((_placement.taskInBase() * (waypoint.position_mm * kMm)).cast<float>());
        out.push_back(std::move(path));
    }
    return out;
}

Bounds PartViewerScene::partsBounds() const {
    Bounds b;
    const Eigen::Affine3d toMetres(Eigen::Scaling(kMm));
    b.add(transformed(_female->bounds(), _placement.taskInBase() * toMetres));
    b.add(transformed(_maleBody->bounds(), _placement.partInBase(_partPose) * toMetres));
    if (_toggles.ghost) b.add(transformed(_maleBody->bounds(), _placement.partInBase(_placement.startPose()) * toMetres));
    if (_targetPose) b.add(transformed(_maleBody->bounds(), _placement.partInBase(*_targetPose) * toMetres));
    if (b.radius() < kMinPartsRadius_m) {
        const Eigen::Vector3d c = b.centre();
        b.add(c + Eigen::Vector3d::Constant(kMinPartsRadius_m / std::sqrt(3.0)));
        b.add(c - Eigen::Vector3d::Constant(kMinPartsRadius_m / std::sqrt(3.0)));
    }
    return b;
}

Bounds PartViewerScene::bounds() const {
    Bounds b = partsBounds();
    if (_robot) {
        Eigen::Isometry3d reference = Eigen::Isometry3d::Identity();
        if (const auto base = _linkPoses.find("base"); base != _linkPoses.end()) reference = base->second.inverse();
        LinkPoses poses;
        for (const auto& [link, pose] : _linkPoses) poses[link] = reference * pose;
        b.add(_robot->bounds(poses));
    }
    b.add(flangeInBase().translation());
    b.add(Eigen::Vector3d::Zero()); // the fixture stands on the floor
    return b;
}

Bounds PartViewerScene::drawnBounds() const {
    Bounds b = bounds();
    if (_toggles.grid) {
        b.add(Eigen::Vector3d(-kGridHalf_m, -kGridHalf_m, 0.0));
        b.add(Eigen::Vector3d(kGridHalf_m, kGridHalf_m, 0.0));
    }
    if (const auto label = forceLabel()) b.add(label->tip_m);
    for (const auto& waypoint : _path) b.add(_placement.taskInBase() * (waypoint.position_mm * kMm));
    return b;
}

} // namespace snapid::widgets::partviewer
