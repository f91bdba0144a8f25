// SPDX-License-Identifier: Apache-2.0
// What the 3-D part viewer shows, as plain data: robot, tool, parts and overlays turned into
// meshes with transforms and colours (no OpenGL here, so it is testable anywhere).
#pragma once

#include "partviewer/CellPlacement.h"
#include "partviewer/PartMeshes.h"
#include "partviewer/TriangleMesh.h"
#include "partviewer/UrdfRobotModel.h"

#include "cell/SnapFitContact.h"
#include "cell/TaskFrame.h"

#include <Eigen/Geometry>

#include <array>
#include <memory>
#include <optional>
#include <vector>

namespace snapid::widgets::partviewer {

/// The overlays, each of which the user can switch off.
struct OverlayToggles {
    bool ghost = true;  ///< the male part at the nominal start pose, translucent
    bool path = true;   ///< the planned recovery path with its waypoints
    bool force = true;  ///< the measured force as an arrow at the TCP, with its magnitude
    bool hooks = true;  ///< hooks coloured by their contact phase
    bool axes = true;   ///< base and task frame axes
    bool grid = true;   ///< the floor grid
};

/// One mesh to draw: model matrix (mesh units to base-frame metres) and colour.
struct DrawItem {
    std::shared_ptr<const TriangleMesh> mesh;
    Eigen::Matrix4f model = Eigen::Matrix4f::Identity();
    Eigen::Vector4f rgba{1, 1, 1, 1};
    bool onTop = false; ///< drawn after everything without the depth test (the force arrow)
};

/// Line vertices in the base frame (metres), drawn unlit.
struct LineBatch {
    std::vector<Eigen::Vector3f> vertices;
    Eigen::Vector4f rgba{0, 0, 0, 1};
    bool strip = false; ///< a polyline; otherwise pairs of vertices
};

/// The force label: where the arrow ends (base frame, m) and the magnitude.
struct ForceLabel {
    Eigen::Vector3d tip_m = Eigen::Vector3d::Zero();
    double magnitude_N = 0.0;
};

/// The translucent colours of the two ghosts: the nominal start pose (blue) and the target offset's
/// start pose (green, the next trial a guided collection asks for).
Eigen::Vector4f nominalGhostColor();
Eigen::Vector4f targetGhostColor();

/// The colour of a hook's contact phase (free grey, entering yellow, sliding orange, releasing
/// magenta, latched green, on the rim red).
Eigen::Vector4f hookPhaseColor(snapid::cell::HookPhase phase);

class PartViewerScene {
public:
    explicit PartViewerScene(const CellPlacement& placement = CellPlacement());

    void setPlacement(const CellPlacement& placement);
    const CellPlacement& placement() const { return _placement; }
    void setRobot(std::shared_ptr<const UrdfRobotModel> robot);
    const std::shared_ptr<const UrdfRobotModel>& robot() const { return _robot; }

    /// Arm joint angles (rad, base .. wrist 3). Until the first call the robot follows the part by
    /// inverse kinematics, so a viewer with only an offset still shows the TCP at the part.
    void setJointAngles(const std::array<double, 6>& q);
    const std::array<double, 6>& jointAngles() const { return _joints; }
    bool jointAnglesFromCell() const { return _jointsFromCell; }
    /// The male part (TCP) pose in the task frame.
    void setPartPose(const snapid::cell::TaskPose& pose);
    const snapid::cell::TaskPose& partPose() const { return _partPose; }
    /// The male part's target pose: a ghost in targetGhostColor(), shown while set whatever the ghost
    /// toggle (whoever sets it clears it with nullopt).
    void setTargetPose(const std::optional<snapid::cell::TaskPose>& pose) { _targetPose = pose; }
    const std::optional<snapid::cell::TaskPose>& targetPose() const { return _targetPose; }
    void setRecoveryPath(std::vector<snapid::cell::TaskPose> path) { _path = std::move(path); }
    /// Wrench at the sensor, sensor (= tool) frame: Fx Fy Fz (N), Tx Ty Tz (N m).
    void setMeasuredWrench(const std::optional<std::array<double, 6>>& wrench) { _wrench = wrench; }
    const std::optional<std::array<double, 6>>& measuredWrench() const { return _wrench; }
    void setHookStates(std::vector<snapid::cell::HookContactState> states) { _hookStates = std::move(states); }
    const std::vector<snapid::cell::HookContactState>& hookStates() const { return _hookStates; }
    void setToggles(const OverlayToggles& toggles) { _toggles = toggles; }
    const OverlayToggles& toggles() const { return _toggles; }
    /// Length of the force arrow per newton (mm/N).
    void setForceScale(double mm_per_N) { _forceScale_mm_per_N = mm_per_N; }
    double forceScale() const { return _forceScale_mm_per_N; }

    /// Opaque meshes, then translucent ones (drawn after, without depth writes), then on-top ones.
    std::vector<DrawItem> drawItems() const;
    std::vector<LineBatch> lines() const;
    std::optional<ForceLabel> forceLabel() const;

    /// The robot, tool and fixture (what "fit" frames).
    Bounds bounds() const;
    /// Everything drawn, the floor grid included (for the clip planes).
    Bounds drawnBounds() const;
    /// The two parts and the ghost (the close-up frames this).
    Bounds partsBounds() const;

    /// The flange in the base frame: from the robot's forward kinematics, or from the part pose
    /// when no robot is loaded.
    Eigen::Isometry3d flangeInBase() const;

private:
    void rebuildParts();
    void followPartWithRobot();
    /// `ghostColor`: the live part when empty, a ghost (hooks undeflected, one colour) otherwise.
    void addMale(std::vector<DrawItem>& items, const Eigen::Isometry3d& partInBase,
                 const std::optional<Eigen::Vector4f>& ghostColor) const;
    void addTool(std::vector<DrawItem>& items, const Eigen::Isometry3d& flange) const;
    void addArrow(std::vector<DrawItem>& items, const Eigen::Vector3d& from, const Eigen::Vector3d& to, double radius_m,
                  const Eigen::Vector4f& rgba, bool onTop) const;

    CellPlacement _placement;
    PartMeshes _parts;
    std::shared_ptr<const TriangleMesh> _maleBody, _female;
    std::vector<std::shared_ptr<const TriangleMesh>> _hookMeshes;
    std::shared_ptr<const UrdfRobotModel> _robot;
    LinkPoses _linkPoses;
    std::array<double, 6> _joints{};
    bool _jointsFromCell = false;
    snapid::cell::TaskPose _partPose;
    std::optional<snapid::cell::TaskPose> _targetPose;
    std::vector<snapid::cell::TaskPose> _path;
    std::optional<std::array<double, 6>> _wrench;
    std::vector<snapid::cell::HookContactState> _hookStates;
    OverlayToggles _toggles;
    double _forceScale_mm_per_N = 0.5;
};

} // namespace snapid::widgets::partviewer
