// SPDX-License-Identifier: Apache-2.0
// A robot read from a URDF (urdfdom): links, joints, visuals with their meshes, forward kinematics.
#pragma once

#include "partviewer/TriangleMesh.h"

#include <Eigen/Geometry>

#include <array>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace snapid::widgets::partviewer {

/// A URDF that cannot be used (missing, not XML, not a valid robot); the message names the file.
class UrdfError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

enum class UrdfJointType { Fixed, Revolute, Continuous, Prismatic, Other };

struct UrdfJoint {
    std::string name;
    UrdfJointType type = UrdfJointType::Fixed;
    std::string parentLink;
    std::string childLink;
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity(); ///< child joint frame in the parent link
    Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
    bool movable() const {
        return type == UrdfJointType::Revolute || type == UrdfJointType::Continuous || type == UrdfJointType::Prismatic;
    }
};

/// One drawable visual of a link: its geometry as a triangle mesh in metres (URDF scale applied),
/// placed at `origin` in the link frame.
struct UrdfVisual {
    std::string link;
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
    std::shared_ptr<const TriangleMesh> mesh;
    Eigen::Vector4f rgba{0.7f, 0.7f, 0.72f, 1.0f};
    std::string description; ///< "box 0.1 x 0.2 x 0.3", "mesh /path/file.stl"
};

/// Joint positions by joint name (rad or m); joints not named stay at 0.
using JointPositions = std::map<std::string, double>;
/// Pose of every link in the root link's frame.
using LinkPoses = std::map<std::string, Eigen::Isometry3d>;

class UrdfRobotModel {
public:
    /// Parses `urdfFile` and builds every visual: primitives are meshed, mesh files are resolved
    /// (MeshPathResolver, with `rosPackagePath` or the environment's ROS_PACKAGE_PATH) and loaded
    /// with assimp. A visual whose mesh cannot be found or read is left out and named in
    /// warnings(); a file that is not a valid URDF throws UrdfError.
    static UrdfRobotModel load(const std::filesystem::path& urdfFile,
                               const std::optional<std::string>& rosPackagePath = std::nullopt);

    const std::filesystem::path& file() const { return _file; }
    const std::string& name() const { return _name; }
    const std::string& rootLink() const { return _root; }
    const std::vector<std::string>& links() const { return _links; }
    /// Every joint, depth first from the root link.
    const std::vector<UrdfJoint>& joints() const { return _joints; }
    const std::vector<UrdfVisual>& visuals() const { return _visuals; }
    /// One message per problem found while loading (missing or unreadable meshes, few joints).
    const std::vector<std::string>& warnings() const { return _warnings; }

    /// The joints the six arm angles drive, base .. wrist 3: the UR joint names
    /// (shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint,
    /// wrist_3_joint, with any prefix) when all six exist, otherwise the first six movable joints
    /// depth first from the root.
    const std::vector<std::string>& armJoints() const { return _armJoints; }
    /// The link the tool hangs from: "tool0", else "flange", else the child of the last arm joint.
    const std::string& toolLink() const { return _toolLink; }

    LinkPoses linkPoses(const JointPositions& positions) const;
    /// Link poses with the arm joints set to `armAngles` (see armJoints()).
    LinkPoses linkPoses(const std::array<double, 6>& armAngles) const;
    JointPositions armPositions(const std::array<double, 6>& armAngles) const;

    /// Bounds of all visuals at the given link poses (metres, root frame).
    Bounds bounds(const LinkPoses& poses) const;

private:
    std::filesystem::path _file;
    std::string _name;
    std::string _root;
    std::vector<std::string> _links;
    std::vector<UrdfJoint> _joints;
    std::vector<UrdfVisual> _visuals;
    std::vector<std::string> _warnings;
    std::vector<std::string> _armJoints;
    std::string _toolLink;
};

} // namespace snapid::widgets::partviewer
