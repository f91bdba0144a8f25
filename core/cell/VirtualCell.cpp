// SPDX-License-Identifier: Apache-2.0
#include "cell/VirtualCell.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <thread>

namespace snapid::cell {

namespace {

double rad(double deg) { return deg * std::numbers::pi / 180.0; }

MoveOptions moveOptions(const MotionSpeed& s) {
    MoveOptions o;
    o.speed_mm_s = s.speed_mm_s;
    o.accel_mm_s2 = s.accel_mm_s2;
    o.angularSpeed_deg_s = s.angularSpeed_deg_s;
    o.angularAccel_deg_s2 = s.angularAccel_deg_s2;
    o.stopForce_N = 0.0; // the cell checks every stop condition itself (onSample)
    return o;
}

// Keeps simulated time in step with the wall clock from the start of one blocking call. The
// world does not advance between calls, so a pause of the caller is not caught up afterwards.
class Pacer {
public:
    Pacer() : _start(std::chrono::steady_clock::now()) {}
    void wait(double simulated_s, double timeScale) {
        const auto due = _start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                      std::chrono::duration<double>(simulated_s / timeScale));
        std::this_thread::sleep_until(due);
    }

private:
    std::chrono::steady_clock::time_point _start;
};

double norm3(const std::array<double, 6>& w, int first) {
    return std::sqrt(w[first] * w[first] + w[first + 1] * w[first + 1] + w[first + 2] * w[first + 2]);
}

} // namespace

std::string_view moveEndKey(MoveEnd end) {
    switch (end) {
    case MoveEnd::Completed: return "completed";
    case MoveEnd::ForceLimit: return "force-limit";
    case MoveEnd::TorqueLimit: return "torque-limit";
    case MoveEnd::TimeLimit: return "time-limit";
    case MoveEnd::Stopped: return "stopped";
    }
    return "completed";
}

// ---- VirtualCell ----

VirtualCell::VirtualCell(const PartDescription& part, const VirtualCellSettings& settings,
                         const VirtualCellOptions& options)
    : _pristine(part, settings), _world(_pristine), _pacing(options.pacing), _timeScale(options.timeScale),
      _chunkSteps(std::max(1, options.chunkSteps)),
      _safeArm(_arm, _sensor, SafetyEnvelope(options.safety, _pristine.startPose({}))) {
    if (!(options.timeScale > 0.0)) throw std::invalid_argument("virtual cell: timeScale must be > 0");
    attachCallback();
}

void VirtualCell::attachCallback() {
    _world.setSampleCallback([this](const protocol::SensorSample& s) { onSample(s); });
}

void VirtualCell::setPacing(Pacing pacing, double timeScale) {
    if (!(timeScale > 0.0)) throw std::invalid_argument("virtual cell: timeScale must be > 0");
    _timeScale = timeScale;
    _pacing = pacing;
}

void VirtualCell::resetPart(std::uint64_t trialSeed) {
    std::lock_guard<std::recursive_mutex> lock(_mutex);
    // A fresh world (clock at 0) rather than the running one: sample times, drift and the
    // relative phase times are then the same floating-point numbers wherever the trial runs.
    _world = _pristine;
    attachCallback();
    _world.resetPart(trialSeed);
}

bool VirtualCell::partSeated() const {
    std::lock_guard<std::recursive_mutex> lock(_mutex);
    return _world.seated();
}

void VirtualCell::onSample(const protocol::SensorSample& sample) {
    for (const auto& entry : _subscribers) entry.second(sample);
    // The same rule as the world's own force stop (VirtualCellWorld::stepOnce): every sample at
    // or over the limit while the tool moves (re)starts the deceleration.
    if (!_world.isMoving()) return;
    if (_activeStop.force_N > 0.0 && norm3(sample.wrench, 0) >= _activeStop.force_N) {
        _world.stopMotion();
        if (_moveEnd == MoveEnd::Completed) _moveEnd = MoveEnd::ForceLimit;
    } else if (_activeStop.torque_Nm > 0.0 && norm3(sample.wrench, 3) >= _activeStop.torque_Nm) {
        _world.stopMotion();
        if (_moveEnd == MoveEnd::Completed) _moveEnd = MoveEnd::TorqueLimit;
    }
}

MoveReport VirtualCell::runMotion(const TaskPose& target, const MotionSpeed& speed, const StopCondition& stop) {
    std::unique_lock<std::recursive_mutex> lock(_mutex);
    try {
        _world.startMove(target, moveOptions(speed));
    } catch (const MotionError& e) {
        throw ArmError(e.what());
    }
    const double dt = _world.settings().physicsStep_s;
    _stopRequested = false;
    _activeStop = stop;
    _moveEnd = MoveEnd::Completed;
    const std::int64_t limit = stop.maxDuration_s > 0.0 ? std::llround(stop.maxDuration_s / dt) : -1;
    std::int64_t steps = 0;
    Pacer pacer;
    while (_world.isMoving()) {
        if (steps == limit) {
            _world.stopMotion();
            if (_moveEnd == MoveEnd::Completed) _moveEnd = MoveEnd::TimeLimit;
        }
        if (_stopRequested.exchange(false)) {
            _world.stopMotion();
            if (_moveEnd == MoveEnd::Completed) _moveEnd = MoveEnd::Stopped;
        }
        _world.advanceUntilStopped(dt); // one step
        ++steps;
        if (steps % _chunkSteps == 0 && _pacing.load(std::memory_order_relaxed) == Pacing::RealTime) {
            lock.unlock();
            pacer.wait(static_cast<double>(steps) * dt, _timeScale.load(std::memory_order_relaxed));
            lock.lock();
        }
    }
    _activeStop = StopCondition{};
    return {_moveEnd, static_cast<double>(steps) * dt};
}

void VirtualCell::runSteps(std::int64_t steps) {
    std::unique_lock<std::recursive_mutex> lock(_mutex);
    const double dt = _world.settings().physicsStep_s;
    Pacer pacer;
    for (std::int64_t done = 0; done < steps;) {
        const std::int64_t chunk = std::min<std::int64_t>(_chunkSteps, steps - done);
        for (std::int64_t i = 0; i < chunk; ++i) _world.advance(dt); // one step each
        done += chunk;
        if (_pacing.load(std::memory_order_relaxed) == Pacing::RealTime && done < steps) {
            lock.unlock();
            pacer.wait(static_cast<double>(done) * dt, _timeScale.load(std::memory_order_relaxed));
            lock.lock();
        }
    }
    if (_pacing.load(std::memory_order_relaxed) == Pacing::RealTime && steps > 0) {
        lock.unlock();
        pacer.wait(static_cast<double>(steps) * dt, _timeScale.load(std::memory_order_relaxed));
    }
}

// ---- VirtualRobotArm ----

MoveReport VirtualRobotArm::moveToStartPose(const PoseOffset& offset, const MotionSpeed& speed) {
    TaskPose target;
    {
        std::lock_guard<std::recursive_mutex> lock(_cell._mutex);
        target = _cell._world.startPose(offset);
    }
    return _cell.runMotion(target, speed, {});
}

MoveReport VirtualRobotArm::moveRelative(const RelativeMove& d, const MotionSpeed& speed, const StopCondition& stop) {
    TaskPose target;
    {
        std::lock_guard<std::recursive_mutex> lock(_cell._mutex);
        target = _cell._world.tcpPose();
    }
    target.position_mm += Eigen::Vector3d(d.dx_mm, d.dy_mm, d.dz_mm);
    if (d.dtheta_x_deg != 0.0 || d.dtheta_y_deg != 0.0 || d.dtheta_z_deg != 0.0) {
        // About the TCP, in the task frame: the position stays, the orientation turns.
        const Eigen::Matrix3d r = (Eigen::AngleAxisd(rad(d.dtheta_z_deg), Eigen::Vector3d::UnitZ()) *
                                   Eigen::AngleAxisd(rad(d.dtheta_y_deg), Eigen::Vector3d::UnitY()) *
                                   Eigen::AngleAxisd(rad(d.dtheta_x_deg), Eigen::Vector3d::UnitX()))
                                      .toRotationMatrix();
        target.rotation = r * target.rotation;
    }
    return _cell.runMotion(target, speed, stop);
}

void VirtualRobotArm::hold(double seconds) {
    if (!(seconds > 0.0)) return;
    std::int64_t steps = 0;
    {
        std::lock_guard<std::recursive_mutex> lock(_cell._mutex);
        steps = std::llround(seconds / _cell._world.settings().physicsStep_s);
    }
    _cell.runSteps(steps);
}

void VirtualRobotArm::stop() { _cell._stopRequested = true; }

TaskPose VirtualRobotArm::tcpPose() const {
    std::lock_guard<std::recursive_mutex> lock(_cell._mutex);
    return _cell._world.tcpPose();
}

std::array<double, 6> VirtualRobotArm::jointAngles() const {
    std::lock_guard<std::recursive_mutex> lock(_cell._mutex);
    return _cell._world.jointAngles();
}

// ---- VirtualForceSensor ----

void VirtualForceSensor::zero() {
    std::lock_guard<std::recursive_mutex> lock(_cell._mutex);
    _cell._world.zeroSensor();
}

ForceSensor::Subscription VirtualForceSensor::subscribe(SampleCallback callback) {
    std::lock_guard<std::recursive_mutex> lock(_cell._mutex);
    const Subscription id = _cell._nextSubscription++;
    _cell._subscribers.emplace_back(id, std::move(callback));
    return id;
}

void VirtualForceSensor::unsubscribe(Subscription subscription) {
    std::lock_guard<std::recursive_mutex> lock(_cell._mutex);
    auto& s = _cell._subscribers;
    s.erase(std::remove_if(s.begin(), s.end(), [&](const auto& e) { return e.first == subscription; }), s.end());
}

double VirtualForceSensor::now_s() const {
    std::lock_guard<std::recursive_mutex> lock(_cell._mutex);
    return _cell._world.time_s();
}

double VirtualForceSensor::sampleAge_s() const {
    std::lock_guard<std::recursive_mutex> lock(_cell._mutex); // one world: its clock restarts at resetPart
    return _cell._world.time_s() - _cell._world.lastSample().t_s;
}

protocol::SensorSample VirtualForceSensor::lastSample() const {
    std::lock_guard<std::recursive_mutex> lock(_cell._mutex);
    return _cell._world.lastSample();
}

} // namespace snapid::cell
