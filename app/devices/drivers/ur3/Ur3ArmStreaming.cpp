// SPDX-License-Identifier: Apache-2.0
// Ur3Arm's streamed relative move (insertion and probing): one constant tool twist sent with a
// heartbeat every RTDE cycle to the watchdog-guarded streaming program, ended by the host.
#include "drivers/ur3/Ur3Arm.h"

#include "cell/SafetyEnvelope.h"
#include "protocol/ur/UrScriptProgram.h"

#include <Eigen/Geometry>

#include <chrono>
#include <cmath>
#include <numbers>

namespace snapid::ur3 {

using namespace snapid::cell;
using namespace snapid::protocol;
using Clock = std::chrono::steady_clock;

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kAtRest_m_s = 1e-4;

Clock::duration seconds(double s) { return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s)); }

/// The move from `from` to `target` as one constant twist (the robot holds a speed; changing it
/// every cycle would make it jerk) and how far along it a pose is.
struct StreamedTwist {
    TaskPose from;
    Eigen::Vector3d d_mm = Eigen::Vector3d::Zero();
    Eigen::AngleAxisd turn;
    double duration_s = 0.0;
    double speed_mm_s = 0.0;
    std::array<double, 6> twist{}; ///< the flange's speed in the base frame: m/s, rad/s

    /// 0 at the start, 1 at the target (along the translation, or the turn when there is none).
    double progress(const TaskPose& now) const {
        if (d_mm.norm() > 1e-6) return (now.position_mm - from.position_mm).dot(d_mm) / d_mm.squaredNorm();
        return Eigen::AngleAxisd(now.rotation * from.rotation.transpose()).angle() / turn.angle();
    }
};

StreamedTwist planTwist(const Ur3CellGeometry& geometry, const TaskPose& from, const TaskPose& target, const MotionSpeed& speed) {
    StreamedTwist p;
    p.from = from;
    p.d_mm = target.position_mm - from.position_mm;
    p.turn = Eigen::AngleAxisd(target.rotation * from.rotation.transpose());
    const double angle_deg = p.turn.angle() / kDegToRad;
    p.duration_s = std::max(p.d_mm.norm() / speed.speed_mm_s, angle_deg / speed.angularSpeed_deg_s);
    if (!(p.duration_s > 1e-6)) return p;
    const Eigen::Vector3d vTask_mm_s = p.d_mm / p.duration_s;
    const Eigen::Vector3d wTask_rad_s = p.turn.axis() * p.turn.angle() / p.duration_s;
    p.speed_mm_s = vTask_mm_s.norm();
    const Eigen::Matrix3d r = geometry.taskInBase().linear();
    const Eigen::Isometry3d flange = geometry.controllerTcpInBase(from);
    const Eigen::Isometry3d tcp = flange * geometry.toolInControllerTcp();
    const Eigen::Vector3d w = r * wTask_rad_s;
    const Eigen::Vector3d vFlange = r * vTask_mm_s / 1000.0 + w.cross(flange.translation() - tcp.translation());
    p.twist = {vFlange.x(), vFlange.y(), vFlange.z(), w.x(), w.y(), w.z()};
    return p;
}

double norm3(const std::array<double, 6>& v, std::size_t first) {
    return std::sqrt(v[first] * v[first] + v[first + 1] * v[first + 1] + v[first + 2] * v[first + 2]);
}

/// Why the host ends the move now, if it does: a stop, a limit of `stop`, or the target near
/// enough that finishing now stops on it (`remaining_s` of travel left at speed).
std::optional<MoveEnd> hostEnding(bool stopRequested, const StopCondition& stop, const std::optional<SensorSample>& sample,
                                  double elapsed_s, double remaining_s, double finishLead_s) {
    const auto& f = sample ? sample->wrench : std::array<double, 6>{}; // no sensor: no stop asked
    if (stopRequested) return MoveEnd::Stopped;
    if (stop.force_N > 0.0 && norm3(f, 0) >= stop.force_N) return MoveEnd::ForceLimit;
    if (stop.torque_Nm > 0.0 && norm3(f, 3) >= stop.torque_Nm) return MoveEnd::TorqueLimit;
    if (stop.maxDuration_s > 0.0 && elapsed_s >= stop.maxDuration_s) return MoveEnd::TimeLimit;
    if (remaining_s <= finishLead_s) return MoveEnd::Completed;
    return std::nullopt;
}

} // namespace

UrStreamingProgramSettings Ur3Arm::streamingProgramSettings(const MotionSpeed& speed) const {
    UrStreamingProgramSettings ps;
    ps.mode = UrStreamingMode::Speeds;
    ps.heartbeatIntRegister = _settings.heartbeatInputRegister;
    ps.commandIntRegister = _settings.commandInputRegister;
    ps.firstDoubleRegister = _settings.firstDoubleInputRegister;
    ps.statusOutputIntRegister = _settings.statusOutputRegister;
    ps.watchdog_s = _settings.watchdog_s;
    ps.cycle_s = controllerCycle_s();
    ps.acceleration_m_s2 = speed.accel_mm_s2 / 1000.0;
    ps.stopDeceleration_m_s2 = _settings.stopDeceleration_m_s2;
    return ps;
}

void Ur3Arm::beat(std::int32_t command, const std::array<double, 6>& twist) {
    {
        std::lock_guard<std::mutex> lock(_mutex);
        ++_stream.heartbeat;
        _stream.command = command;
        _stream.twist = twist;
    }
    pushInputs();
}

void Ur3Arm::armStream(std::uint64_t& seq, const char* what) {
    // Arm the stream (command "run", zero twist) and see the robot hold "run" before the program
    // starts: a "finish" left by the previous move would end this one at once.
    {
        std::lock_guard<std::mutex> lock(_mutex);
        _stream.active = true;
        _stream.command = kUrStreamingCommandRun;
        _stream.twist = {};
    }
    const auto cmdReg = static_cast<std::size_t>(_settings.commandInputRegister);
    const auto armDeadline = Clock::now() + seconds(_settings.replyTimeout_s);
    for (;;) {
        beat(kUrStreamingCommandRun, {});
        const Ur3RobotState s = nextState(seq, what);
        if (s.inputInt[cmdReg] == kUrStreamingCommandRun) break;
        if (Clock::now() > armDeadline) throw ArmError("the robot did not take SnapID's RTDE inputs (input registers in use?)");
    }
}

MoveReport Ur3Arm::moveRelative(const RelativeMove& delta, const MotionSpeed& speed, const StopCondition& stop) {
    const char* what = "the streamed move";
    requireReady(what);
    if (!(speed.speed_mm_s > 0.0) || !(speed.accel_mm_s2 > 0.0) || !(speed.angularSpeed_deg_s > 0.0))
        throw ArmError("relative move: speeds and acceleration must be > 0");
    if (!_sensor && (stop.force_N > 0.0 || stop.torque_Nm > 0.0))
        throw ArmError("relative move: a force or torque stop needs a sensor, and this arm has none");
    _stopRequested = false;
    const TaskPose from = tcpPose();
    const StreamedTwist plan = planTwist(_geometry, from, SafetyEnvelope::relativeTarget(from, delta), speed);
    if (!(plan.duration_s > 1e-6)) return {MoveEnd::Completed, 0.0};
    const std::int32_t sequence = nextProgramSequence();
    const std::string program = withSequenceMarkers(makeStreamingProgram(streamingProgramSettings(speed)), sequence);

    struct StreamGuard { // the heartbeat stops with this call, whatever the exit
        Ur3Arm& arm;
        ~StreamGuard() {
            std::lock_guard<std::mutex> lock(arm._mutex);
            arm._stream.active = false;
        }
    } guard{*this};
    std::uint64_t seq = currentSeq();
    armStream(seq, what);
    sendProgram(program);

    const double hostPeriod_s = 1.0 / std::max(_frequency_Hz, 1.0);
    // Stop when the remaining time at speed is below the reaction (1.5 host cycles) plus the
    // stopping time equivalent v / (2 a).
    const double finishLead_s = 1.5 * hostPeriod_s + (plan.speed_mm_s / 1000.0) / (2.0 * _settings.stopDeceleration_m_s2);
    const auto startDeadline = Clock::now() + seconds(_settings.programStartTimeout_s);
    const auto finishDeadline = Clock::now() + seconds(_settings.programStartTimeout_s + 3.0 * plan.duration_s + 10.0);
    std::optional<double> started_s;
    std::optional<MoveEnd> ending;
    try {
        for (;;) {
            const Ur3RobotState s = nextState(seq, what);
            checkSafety(s, what);
            const std::optional<SensorSample> sample = freshSample(what); // every RTDE cycle
            const auto reg = [&](int r) { return s.outputInt[static_cast<std::size_t>(r)]; };
            const bool running = reg(_settings.startedOutputRegister) == sequence &&
                                 reg(_settings.statusOutputRegister) == static_cast<int>(UrStreamingStatus::Running);
            const bool ended = reg(_settings.startedOutputRegister) == sequence && reg(_settings.endedOutputRegister) == sequence;
            if (!started_s && (running || ended)) started_s = s.timestamp_s;
            if (ended) {
                if (reg(_settings.statusOutputRegister) == static_cast<int>(UrStreamingStatus::WatchdogStopped))
                    throw ArmError(tr("the robot's watchdog stopped %1: SnapID's heartbeat was older than %2 ms (the host or the network stalled)")
                                       .arg(what).arg(std::lround(_settings.watchdog_s * 1000.0)).toStdString());
                if (!ending) throw ArmError(tr("the motion program ended unexpectedly during %1%2").arg(what)
                                                .arg(robotMessageSuffix())
                                                .toStdString());
                if (s.linearSpeed_m_s() < kAtRest_m_s) return {*ending, s.timestamp_s - *started_s};
                beat(kUrStreamingCommandFinish, {});
                continue;
            }
            if (!started_s) {
                if (Clock::now() > startDeadline)
                    throw ArmError(tr("the robot did not start the streaming program within %1 s%2")
                                       .arg(_settings.programStartTimeout_s)
                                       .arg(robotMessageSuffix())
                                       .toStdString());
                beat(kUrStreamingCommandRun, {});
                continue;
            }
            if (!ending)
                ending = hostEnding(_stopRequested, stop, sample, s.timestamp_s - *started_s,
                                    (1.0 - plan.progress(_geometry.taskPose(s.actualTcpPose))) * plan.duration_s, finishLead_s);
            if (Clock::now() > finishDeadline) throw ArmError(tr("%1 did not end in time").arg(what).toStdString());
            beat(ending ? kUrStreamingCommandFinish : kUrStreamingCommandRun, ending ? std::array<double, 6>{} : plan.twist);
        }
    } catch (const ArmError&) {
        if (isConnected()) sendStopProgram();
        throw;
    }
}

} // namespace snapid::ur3
