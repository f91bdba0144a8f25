// SPDX-License-Identifier: Apache-2.0
// The virtual cell as one synchronous physical world: UR3 tool motion, wrist compliance, snap-fit
// contact, FT300 samples. Deterministic for a seed; steps at a fixed physics step.
#pragma once

#include "cell/Ft300Model.h"
#include "cell/GaussianSource.h"
#include "cell/LinearMove.h"
#include "cell/PartDescription.h"
#include "cell/SnapFitContact.h"
#include "cell/TaskFrame.h"
#include "cell/Ur3Kinematics.h"
#include "cell/WristCompliance.h"

#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <vector>

namespace snapid::cell {

/// A motion the robot cannot make (out of reach, joint limit, bad parameters).
class MotionError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Where things are. Task frame = female frame: origin at the centre of the opening on the rim,
/// x/y as the nominal tool frame, z down (the insertion direction); it is the tool frame at the
/// nominal start pose, tool z pointing down in the base frame.
struct CellLayout {
    Eigen::Vector3d startTcpInBase_m{0.30, -0.10, 0.10}; ///< TCP at the nominal start pose
    double startHeight_mm = 3.3;      ///< part's bottom face above the rim at the start pose
    double retreatHeight_mm = 10.0;   ///< the reset pose is this far above the start pose
    Eigen::Vector3d toolOffset_m{0.0, 0.0, 0.20}; ///< TCP (part bottom centre) in the flange frame
    JointAngles homeJoints{0.0, -1.5707963267948966, 1.5707963267948966, -1.5707963267948966,
                           -1.5707963267948966, 0.0}; ///< picks the IK branch at reset
};

/// Bounds for tool moves; requested speeds and accelerations are capped to them.
struct RobotMotionLimits {
    double maxToolSpeed_mm_s = 250.0;
    double maxToolAccel_mm_s2 = 1500.0;
    double maxToolAngularSpeed_deg_s = 90.0;
    double maxToolAngularAccel_deg_s2 = 360.0;
    int pathCheckPoints = 8; ///< IK is checked at this many points along each move
};

/// Per-trial scatter (one draw per resetPart): what makes two trials at one offset differ.
struct TrialVariationSettings {
    double startRepeatability_mm = 0.03;  ///< sigma of the robot's start position (x, y): UR3 +-0.1 mm
    double startRepeatability_deg = 0.03; ///< sigma of the robot's start yaw
    /// sigma of the part's place in the gripper along the fingers (x); the parallel gripper centres
    /// the helper part along its closing axis (y), which is therefore far more repeatable
    double graspOffsetX_mm = 0.15;
    double graspOffsetY_mm = 0.03;
    double graspYaw_deg = 0.10;
    /// sigma of the female's place in the vise: along the jaws (x) and across them (y, set by the
    /// fixed jaw), and its yaw
    double fixtureOffsetX_mm = 0.08;
    double fixtureOffsetY_mm = 0.03;
    double fixtureYaw_deg = 0.08;
    double frictionRelative = 0.10;       ///< sigma of mu / mu_nominal (part to part, surface state)
    double modulusRelative = 0.08;        ///< sigma of E / E_nominal (moulding, humidity)
    double contactStiffnessRelative = 0.15; ///< sigma of the rim / wall / seat contact stiffnesses
};

struct VirtualCellSettings {
    ComplianceSettings compliance;
    Ft300Settings sensor;
    CellLayout layout;
    RobotMotionLimits motion;
    Ur3DhParameters dh;
    JointLimits jointLimits;
    TrialVariationSettings variation;
    double physicsStep_s = 0.001;
    double frictionSpeed_mm_s = 1.0; ///< friction is regularised over +- this sliding speed
    int frictionIterations = 3;      ///< Newton passes on the implicit friction per step in contact
};

struct MoveOptions {
    double speed_mm_s = 10.0;
    double accel_mm_s2 = 100.0;
    double angularSpeed_deg_s = 20.0;
    double angularAccel_deg_s2 = 100.0;
    double stopForce_N = 0.0; ///< > 0: stop when the zeroed |F| of a sensor sample reaches this
};

struct MoveResult {
    bool stoppedOnForce = false;
    double duration_s = 0.0;
};

/// Wrench the tool applies to the environment, at the FT300 origin, in the sensor frame:
/// Fx Fy Fz (N), Tx Ty Tz (N m). +Fz while pushing in the insertion direction.
using Wrench = std::array<double, 6>;

class VirtualCellWorld {
public:
    using SampleCallback = std::function<void(const protocol::SensorSample&)>;

    explicit VirtualCellWorld(const PartDescription& part, const VirtualCellSettings& settings = {});

    const PartDescription& part() const { return _part; }
    const VirtualCellSettings& settings() const { return _settings; }

    /// Receives every sensor sample (100 Hz) while the world advances. One listener; pass {} to clear.
    void setSampleCallback(SampleCallback callback) { _callback = std::move(callback); }
    const SampleCallback& sampleCallback() const { return _callback; }

    /// A new part in the gripper, robot at the retreat pose above the nominal start pose, compliance
    /// at rest, sensor re-biased; draws this trial's variation. Everything random in the trial
    /// follows from `trialSeed`.
    void resetPart(std::uint64_t trialSeed);

    // ---- motion primitives (blocking: the physics runs until the motion ends) ----
    /// Linear move to the start pose with `offset` (rotation about the part's bottom centre).
    MoveResult moveToStartPose(const PoseOffset& offset, const MoveOptions& options);
    /// Linear move to an absolute task pose.
    MoveResult moveTo(const TaskPose& target, const MoveOptions& options);
    /// Relative linear move of the tool in the task frame (mm).
    MoveResult moveRelative(const Eigen::Vector3d& delta_mm, const MoveOptions& options);
    /// Holds still for `seconds`.
    void dwell(double seconds) { advance(seconds); }
    /// Software zero of the sensor on its last sample.
    void zeroSensor() { _sensor.zero(); }

    // ---- stepping API (for a paced GUI or a runner that stops a motion midway) ----
    void startMove(const TaskPose& target, const MoveOptions& options);
    void startRelativeMove(const Eigen::Vector3d& delta_mm, const MoveOptions& options);
    /// Decelerates the current motion to rest (at the robot's maximum tool deceleration).
    void stopMotion();
    bool isMoving() const;
    /// Runs the physics for `seconds` (rounded to whole steps).
    void advance(double seconds);
    /// Runs until the current motion has ended, or `timeout_s` passed.
    void advanceUntilStopped(double timeout_s = 60.0);

    // ---- accessors ----
    double time_s() const { return static_cast<double>(_step) * _settings.physicsStep_s; }
    /// Commanded tool (TCP) pose in the task frame.
    const TaskPose& tcpPose() const { return _tcp; }
    /// TCP pose in the robot base frame (m).
    Eigen::Isometry3d tcpInBase() const;
    /// Task (female) frame in the robot base frame (m): for the viewer.
    const Eigen::Isometry3d& taskInBase() const { return _taskInBase; }
    /// Joint angles for the current TCP pose (closed-form IK, branch nearest the previous joints).
    JointAngles jointAngles() const;
    /// Where the part actually is (tool pose + grasp error + compliance), female frame.
    PartPlacement partPlacement() const;
    /// Per-hook contact states at the current instant.
    const std::vector<HookContactState>& hookStates() const;
    /// Noise-free wrench at the sensor (see Wrench).
    Wrench trueWrench() const;
    /// Last sensor sample.
    const protocol::SensorSample& lastSample() const { return _lastSample; }
    const WristCompliance& compliance() const { return _compliance; }
    const SnapFitContact& contact() const { return _contact; }

    // ---- outcome ----
    bool allHooksSnapped() const;
    /// All hooks snapped and the seat face on the rim.
    bool seated() const;
    /// A hook or plug corner rested on the rim at some time since resetPart.
    bool jammedSinceReset() const { return _jammedSinceReset; }
    /// World time of the first contact / of all hooks snapping since resetPart (nothing if not yet).
    std::optional<double> firstContactTime_s() const { return _firstContactTime; }
    std::optional<double> snapTime_s() const { return _snapTime; }

    /// The start pose for an offset, in the task frame.
    TaskPose startPose(const PoseOffset& offset) const;
    /// The retreat pose (reset pose) in the task frame.
    TaskPose retreatPose() const;

private:
    void stepOnce();
    void checkPath(const LinearToolMove& move);
    Eigen::Isometry3d flangeInBase(const TaskPose& tcp) const;
    void refreshContact() const;

    PartDescription _part;
    VirtualCellSettings _settings;
    Ur3Kinematics _kinematics;
    SnapFitContact _contact;
    WristCompliance _compliance;
    Ft300Model _sensor;
    SampleCallback _callback;
    Eigen::Isometry3d _taskInBase = Eigen::Isometry3d::Identity();

    std::int64_t _step = 0;
    int _stepsPerSample = 10;
    TaskPose _tcp;
    std::optional<LinearToolMove> _move;
    double _moveTime = 0.0;
    double _stopForce = 0.0;
    bool _stoppedOnForce = false;

    // per-trial
    Eigen::Vector3d _graspOffset_mm = Eigen::Vector3d::Zero();
    double _graspYaw_rad = 0.0;
    bool _jammedSinceReset = false;
    std::optional<double> _firstContactTime;
    std::optional<double> _snapTime;

    protocol::SensorSample _lastSample;
    mutable ContactResult _lastContact;
    mutable bool _contactFresh = false;
    mutable JointAngles _joints{};
};

} // namespace snapid::cell
