// SPDX-License-Identifier: Apache-2.0
#include "cell/VirtualCellWorld.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace snapid::cell {

namespace {

double rad(double deg) { return deg * std::numbers::pi / 180.0; }

// While the lowest point of the part is this far above the rim nothing can touch: skip contacts.
constexpr double kContactMargin_mm = 0.5;

std::string describe(const TaskPose& p) {
    std::ostringstream s;
    s << "(" << p.position_mm.x() << ", " << p.position_mm.y() << ", " << p.position_mm.z() << ") mm";
    return s.str();
}

} // namespace

VirtualCellWorld::VirtualCellWorld(const PartDescription& part, const VirtualCellSettings& settings)
    : _part(part),
      _settings(settings),
      _kinematics(settings.dh, settings.jointLimits),
      _contact((validatePartDescription(part, "part description"), part)),
      _compliance(settings.compliance),
      _sensor(settings.sensor) {
    const double dt = settings.physicsStep_s;
    if (!(dt > 0.0) || !(settings.sensor.rate_Hz > 0.0))
        throw std::invalid_argument("virtual cell: physics step and sensor rate must be > 0");
    const double ratio = 1.0 / (settings.sensor.rate_Hz * dt);
    _stepsPerSample = static_cast<int>(std::lround(ratio));
    if (_stepsPerSample < 1 || std::abs(ratio - _stepsPerSample) > 1e-6)
        throw std::invalid_argument("virtual cell: the sensor period must be a whole number of physics steps");
    if (!(settings.frictionSpeed_mm_s > 0.0))
        throw std::invalid_argument("virtual cell: frictionSpeed_mm_s must be > 0");

    // Task frame: tool frame of the nominal start pose (tool z pointing down the base z).
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
    r(1, 1) = -1.0;
    r(2, 2) = -1.0;
    _taskInBase.linear() = r;
    _taskInBase.translation() = settings.layout.startTcpInBase_m - Eigen::Vector3d(0.0, 0.0, settings.layout.startHeight_mm / 1000.0);
    resetPart(0);
}

TaskPose VirtualCellWorld::startPose(const PoseOffset& o) const {
    TaskPose p;
    p.rotation = (Eigen::AngleAxisd(rad(o.dtheta_z_deg), Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(rad(o.dtheta_y_deg), Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(rad(o.dtheta_x_deg), Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
    p.position_mm = Eigen::Vector3d(o.dx_mm, o.dy_mm, -_settings.layout.startHeight_mm);
    return p;
}

TaskPose VirtualCellWorld::retreatPose() const {
    TaskPose p;
    p.position_mm = Eigen::Vector3d(0.0, 0.0, -_settings.layout.startHeight_mm - _settings.layout.retreatHeight_mm);
    return p;
}

void VirtualCellWorld::resetPart(std::uint64_t trialSeed) {
    GaussianSource random(mixSeed(trialSeed, 1));
    const TrialVariationSettings& v = _settings.variation;
    ContactVariation variation;
    variation.frictionScale = std::max(0.2, 1.0 + random.normal(0.0, v.frictionRelative));
    variation.modulusScale = std::max(0.2, 1.0 + random.normal(0.0, v.modulusRelative));
    // Where the part really sits relative to the female: grasp error, the robot's repeatability at
    // the start pose and the female's place in the vise. All three move the whole trajectory of the
    // trial relative to the latches, so they add up (independent Gaussians: the sigmas add in
    // quadrature). The fixture's share is folded into the part's placement; for these sub-degree
    // yaws that differs from rotating the female about its own centre by far below a micrometre.
    const double sx = std::hypot(std::hypot(v.graspOffsetX_mm, v.startRepeatability_mm), v.fixtureOffsetX_mm);
    const double sy = std::hypot(std::hypot(v.graspOffsetY_mm, v.startRepeatability_mm), v.fixtureOffsetY_mm);
    const double syaw = std::hypot(std::hypot(v.graspYaw_deg, v.startRepeatability_deg), v.fixtureYaw_deg);
    _graspOffset_mm = Eigen::Vector3d(random.normal(0.0, sx), random.normal(0.0, sy), 0.0);
    _graspYaw_rad = rad(random.normal(0.0, syaw));
    variation.contactStiffnessScale = std::max(0.2, 1.0 + random.normal(0.0, v.contactStiffnessRelative));

    // Start the trial on the sensor's sample grid, so a trial's samples do not depend on what the
    // world did before (the clock itself keeps running).
    _step = (_step + _stepsPerSample - 1) / _stepsPerSample * _stepsPerSample;
    _contact = SnapFitContact(_part, variation);
    _compliance.reset();
    _move.reset();
    _moveTime = 0.0;
    _stopForce = 0.0;
    _stoppedOnForce = false;
    _tcp = retreatPose();
    _sensor.newTrial(mixSeed(trialSeed, 2), time_s());
    _lastSample = protocol::SensorSample{};
    _lastSample.t_s = time_s();
    _jammedSinceReset = false;
    _firstContactTime.reset();
    _snapTime.reset();
    _contactFresh = false;

    const auto joints = _kinematics.inverseNearest(flangeInBase(_tcp), _settings.layout.homeJoints);
    if (!joints) throw MotionError("virtual cell: the retreat pose " + describe(_tcp) + " is out of the UR3's reach");
    _joints = *joints;
}

Eigen::Isometry3d VirtualCellWorld::tcpInBase() const {
    Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();
    tcp.linear() = _tcp.rotation;
    tcp.translation() = _tcp.position_mm / 1000.0;
    return _taskInBase * tcp;
}

Eigen::Isometry3d VirtualCellWorld::flangeInBase(const TaskPose& tcpPose) const {
    Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();
    tcp.linear() = tcpPose.rotation;
    tcp.translation() = tcpPose.position_mm / 1000.0;
    Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
    tool.translation() = _settings.layout.toolOffset_m;
    return _taskInBase * tcp * tool.inverse();
}

JointAngles VirtualCellWorld::jointAngles() const {
    if (const auto q = _kinematics.inverseNearest(flangeInBase(_tcp), _joints)) _joints = *q;
    return _joints;
}

void VirtualCellWorld::checkPath(const LinearToolMove& move) {
    JointAngles q = _joints;
    const int n = std::max(1, _settings.motion.pathCheckPoints);
    for (int k = 0; k <= n; ++k) {
        const TaskPose p = move.pose(move.duration() * k / n);
        const auto next = _kinematics.inverseNearest(flangeInBase(p), q);
        if (!next)
            throw MotionError("virtual cell: the move to " + describe(move.to()) + " passes " + describe(p) +
                              ", outside the UR3's reach or joint limits");
        q = *next;
    }
}

void VirtualCellWorld::startMove(const TaskPose& target, const MoveOptions& o) {
    if (_move) throw MotionError("virtual cell: a motion is already running");
    if (!(o.speed_mm_s > 0.0) || !(o.accel_mm_s2 > 0.0) || !(o.angularSpeed_deg_s > 0.0) ||
        !(o.angularAccel_deg_s2 > 0.0))
        throw MotionError("virtual cell: move speeds and accelerations must be > 0");
    const RobotMotionLimits& lim = _settings.motion;
    LinearToolMove move(_tcp, target, std::min(o.speed_mm_s, lim.maxToolSpeed_mm_s),
                        std::min(o.accel_mm_s2, lim.maxToolAccel_mm_s2),
                        rad(std::min(o.angularSpeed_deg_s, lim.maxToolAngularSpeed_deg_s)),
                        rad(std::min(o.angularAccel_deg_s2, lim.maxToolAngularAccel_deg_s2)));
    checkPath(move);
    _move = move;
    _moveTime = 0.0;
    _stopForce = o.stopForce_N;
    _stoppedOnForce = false;
}

void VirtualCellWorld::startRelativeMove(const Eigen::Vector3d& delta_mm, const MoveOptions& o) {
    TaskPose target = _tcp;
    target.position_mm += delta_mm;
    startMove(target, o);
}

void VirtualCellWorld::stopMotion() {
    if (_move) _move->stopAt(_moveTime, _settings.motion.maxToolAccel_mm_s2);
}

bool VirtualCellWorld::isMoving() const { return _move.has_value(); }

MoveResult VirtualCellWorld::moveTo(const TaskPose& target, const MoveOptions& o) {
    const double t0 = time_s();
    startMove(target, o);
    advanceUntilStopped();
    return {_stoppedOnForce, time_s() - t0};
}

MoveResult VirtualCellWorld::moveRelative(const Eigen::Vector3d& delta_mm, const MoveOptions& o) {
    TaskPose target = _tcp;
    target.position_mm += delta_mm;
    return moveTo(target, o);
}

MoveResult VirtualCellWorld::moveToStartPose(const PoseOffset& offset, const MoveOptions& o) {
    return moveTo(startPose(offset), o);
}

void VirtualCellWorld::advance(double seconds) {
    const auto n = static_cast<std::int64_t>(std::llround(seconds / _settings.physicsStep_s));
    for (std::int64_t i = 0; i < n; ++i) stepOnce();
}

void VirtualCellWorld::advanceUntilStopped(double timeout_s) {
    const auto limit = static_cast<std::int64_t>(std::llround(timeout_s / _settings.physicsStep_s));
    for (std::int64_t i = 0; i < limit && _move; ++i) stepOnce();
}

PartPlacement VirtualCellWorld::partPlacement() const {
    const Eigen::Matrix3d rotation =
        _tcp.rotation * Eigen::AngleAxisd(_graspYaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return _compliance.placement(rotation, _tcp.position_mm + _tcp.rotation * _graspOffset_mm);
}

void VirtualCellWorld::refreshContact() const {
    if (_contactFresh) return;
    _contact.evaluate(partPlacement(), _tcp.rotation * _compliance.partVelocity_mm_s(),
                      _tcp.rotation * _compliance.angularRate_rad_s(), _compliance.centre_mm(),
                      _settings.frictionSpeed_mm_s, _lastContact);
    _contactFresh = true;
}

const std::vector<HookContactState>& VirtualCellWorld::hookStates() const {
    refreshContact();
    return _lastContact.hooks;
}

bool VirtualCellWorld::allHooksSnapped() const {
    refreshContact();
    return _lastContact.allSnapped;
}

bool VirtualCellWorld::seated() const {
    refreshContact();
    return _lastContact.allSnapped && _lastContact.seatContact;
}

Wrench VirtualCellWorld::trueWrench() const {
    const auto w = _compliance.transmittedWrench();
    const Eigen::Vector3d force(w[0], w[1], w[2]);
    const Eigen::Vector3d momentCentre(w[3], w[4], w[5]);
    // Moment about the sensor origin s from the one about the compliance centre c:
    // M_s = M_c + (c - s) x F, with both on the tool z axis.
    const Eigen::Vector3d centreFromSensor(0.0, 0.0, _part.sensorAbovePart_mm - _settings.compliance.centreAbovePart_mm);
    const Eigen::Vector3d momentSensor = momentCentre + centreFromSensor.cross(force);
    // The unit carries the contact wrench on the part; the tool applies its opposite.
    return {-force.x(), -force.y(), -force.z(),
            -momentSensor.x() / 1000.0, -momentSensor.y() / 1000.0, -momentSensor.z() / 1000.0};
}

void VirtualCellWorld::stepOnce() {
    const double dt = _settings.physicsStep_s;
    Eigen::Vector3d toolVelocity = Eigen::Vector3d::Zero();
    if (_move) {
        _moveTime += dt;
        if (_moveTime >= _move->duration()) {
            _tcp = _move->pose(_move->duration());
            _move.reset();
        } else {
            _tcp = _move->pose(_moveTime);
            toolVelocity = _move->velocity_mm_s(_moveTime);
        }
    }
    const Eigen::Vector3d toolVelocityTool = _tcp.rotation.transpose() * toolVelocity;
    const PartPlacement placement = partPlacement();
    if (_contact.lowestDepth_mm(placement) > -kContactMargin_mm) {
        // Friction depends on the velocity at the end of the step: evaluate, solve, and evaluate
        // again at the velocity found (Newton on the implicit friction).
        WristCompliance::Vector6 guess = _compliance.velocity();
        WristCompliance::Vector6 increment;
        double slideForce = 0.0;
        const int passes = std::max(1, _settings.frictionIterations);
        for (int pass = 0; pass < passes; ++pass) {
            _contact.evaluate(placement, _tcp.rotation * guess.head<3>(), _tcp.rotation * guess.tail<3>(),
                              _compliance.centre_mm(), _settings.frictionSpeed_mm_s, _lastContact);
            increment = _compliance.solveStep(_lastContact, dt, toolVelocityTool, guess, &slideForce);
            const WristCompliance::Vector6 next = _compliance.velocityAfter(increment, dt, toolVelocityTool);
            // Friction only changes where the sliding velocity does: once the new velocity agrees
            // with the one the friction was evaluated at, another pass would change nothing.
            const double change = (next.head<3>() - guess.head<3>()).cwiseAbs().maxCoeff();
            guess = next;
            if (!_lastContact.anyContact || change < 0.05 * _settings.frictionSpeed_mm_s) break;
        }
        _contact.commit(_lastContact);
        _compliance.apply(increment, dt, toolVelocityTool, slideForce);
        const double now = time_s() + dt;
        if (_lastContact.anyContact && !_firstContactTime) _firstContactTime = now;
        if (_lastContact.anyOnRim) _jammedSinceReset = true;
        if (_lastContact.allSnapped && !_snapTime) _snapTime = now;
    } else {
        _contact.resetModes();
        _compliance.relax(dt, toolVelocityTool);
    }
    _contactFresh = false;
    ++_step;

    if (_step % _stepsPerSample == 0) {
        _lastSample = _sensor.read(trueWrench(), time_s());
        if (_callback) _callback(_lastSample);
        if (_move && _stopForce > 0.0) {
            const auto& f = _lastSample.wrench;
            if (std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]) >= _stopForce) {
                stopMotion();
                _stoppedOnForce = true;
            }
        }
    }
}

} // namespace snapid::cell
