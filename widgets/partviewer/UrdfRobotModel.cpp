// SPDX-License-Identifier: Apache-2.0
#include "partviewer/UrdfRobotModel.h"

#include "partviewer/MeshLoader.h"
#include "partviewer/MeshPathResolver.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <functional>
#include <mutex>
#include <sstream>

namespace snapid::widgets::partviewer {

namespace fs = std::filesystem;

namespace {

// urdfdom reports parse errors through console_bridge; collect them for the exception's message.
class CollectingOutput final : public console_bridge::OutputHandler {
public:
    void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
        if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages.push_back(text);
    }
    std::vector<std::string> messages;
};

std::mutex& parserMutex() { // console_bridge's handler is process-global
    static std::mutex m;
    return m;
}

Eigen::Isometry3d toEigen(const urdf::Pose& pose) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                     .normalized()
                     .toRotationMatrix();
    t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
    return t;
}

UrdfJointType toType(int type) {
    switch (type) {
    case urdf::Joint::FIXED: return UrdfJointType::Fixed;
    case urdf::Joint::REVOLUTE: return UrdfJointType::Revolute;
    case urdf::Joint::CONTINUOUS: return UrdfJointType::Continuous;
    case urdf::Joint::PRISMATIC: return UrdfJointType::Prismatic;
    default: return UrdfJointType::Other;
    }
}

std::string number(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

} // namespace

UrdfRobotModel UrdfRobotModel::load(const fs::path& urdfFile, const std::optional<std::string>& rosPackagePath) {
    std::error_code ec;
    if (!fs::is_regular_file(urdfFile, ec)) throw UrdfError(urdfFile.string() + ": no such URDF file");

    urdf::ModelInterfaceSharedPtr parsed;
    CollectingOutput output;
    {
        std::lock_guard lock(parserMutex());
        console_bridge::useOutputHandler(&output);
        parsed = urdf::parseURDFFile(urdfFile.string());
        console_bridge::restorePreviousOutputHandler();
    }
    if (!parsed || !parsed->getRoot()) {
        std::string why = output.messages.empty() ? "not a valid URDF" : output.messages.front();
        throw UrdfError(urdfFile.string() + ": cannot parse the URDF: " + why);
    }

    UrdfRobotModel model;
    model._file = urdfFile;
    model._name = parsed->getName();
    model._root = parsed->getRoot()->name;
    const MeshPathResolver resolver(urdfFile.parent_path(), rosPackagePath);
    std::map<fs::path, MeshLoadResult> meshCache; // a file named by several visuals is read once

    auto addVisual = [&](const urdf::Link& link, const urdf::Visual& visual) {
        UrdfVisual out;
        out.link = link.name;
        out.origin = toEigen(visual.origin);
        urdf::MaterialConstSharedPtr material = visual.material;
        if (!material && !visual.material_name.empty()) material = parsed->getMaterial(visual.material_name);
        if (material)
            out.rgba = Eigen::Vector4f(material->color.r, material->color.g, material->color.b, material->color.a);
        const auto& geometry = visual.geometry;
        if (!geometry) return;
        switch (geometry->type) {
        case urdf::Geometry::BOX: {
            const auto& box = static_cast<const urdf::Box&>(*geometry);
            out.mesh = std::make_shared<TriangleMesh>(
                makeBox(Eigen::Vector3f(float(box.dim.x), float(box.dim.y), float(box.dim.z))));
            out.description = "box " + number(box.dim.x) + " x " + number(box.dim.y) + " x " + number(box.dim.z);
            break;
        }
        case urdf::Geometry::CYLINDER: {
            const auto& cylinder = static_cast<const urdf::Cylinder&>(*geometry);
            out.mesh = std::make_shared<TriangleMesh>(makeCylinder(float(cylinder.radius), float(cylinder.length)));
            out.description = "cylinder r " + number(cylinder.radius) + " l " + number(cylinder.length);
            break;
        }
        case urdf::Geometry::SPHERE: {
            const auto& sphere = static_cast<const urdf::Sphere&>(*geometry);
            out.mesh = std::make_shared<TriangleMesh>(makeSphere(float(sphere.radius)));
            out.description = "sphere r " + number(sphere.radius);
            break;
        }
        case urdf::Geometry::MESH: {
            const auto& meshRef = static_cast<const urdf::Mesh&>(*geometry);
            const ResolvedMeshPath where = resolver.resolve(meshRef.filename);
            if (!where.file) {
                model._warnings.push_back(urdfFile.string() + ": link '" + link.name + "': " + where.error);
                return;
            }
            auto cached = meshCache.find(*where.file);
            if (cached == meshCache.end()) cached = meshCache.emplace(*where.file, MeshLoader::load(*where.file)).first;
            if (!cached->second.mesh) {
                model._warnings.push_back(urdfFile.string() + ": link '" + link.name + "': " + cached->second.error);
                return;
            }
            const Eigen::Vector3f scale(float(meshRef.scale.x), float(meshRef.scale.y), float(meshRef.scale.z));
            if (scale.isApprox(Eigen::Vector3f::Ones())) {
                out.mesh = cached->second.mesh;
            } else {
                auto scaled = std::make_shared<TriangleMesh>();
                scaled->append(*cached->second.mesh, Eigen::Affine3f(Eigen::Scaling(scale)));
                out.mesh = std::move(scaled);
            }
            out.description = "mesh " + where.file->string();
            break;
        }
        default: return;
        }
        model._visuals.push_back(std::move(out));
    };

    std::function<void(const urdf::Link&)> walk = [&](const urdf::Link& link) {
        model._links.push_back(link.name);
        for (const auto& visual : link.visual_array)
            if (visual) addVisual(link, *visual);
        if (link.visual_array.empty() && link.visual) addVisual(link, *link.visual);
        for (const auto& joint : link.child_joints) {
            UrdfJoint j;
            j.name = joint->name;
            j.type = toType(joint->type);
            j.parentLink = joint->parent_link_name;
            j.childLink = joint->child_link_name;
            j.origin = toEigen(joint->parent_to_joint_origin_transform);
            const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
            j.axis = axis.norm() > 0.0 ? axis.normalized() : Eigen::Vector3d::UnitX();
            model._joints.push_back(j);
            if (const auto child = parsed->getLink(joint->child_link_name)) walk(*child);
        }
    };
    walk(*parsed->getRoot());

    // The arm joints: UR names (any prefix) when all six are there, else the first six movable ones.
    static const std::array<std::string, 6> urNames{"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                                    "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};
    for (const auto& suffix : urNames)
        for (const auto& j : model._joints)
            if (j.movable() && j.name.ends_with(suffix)) {
                model._armJoints.push_back(j.name);
                break;
            }
    if (model._armJoints.size() != urNames.size()) {
        model._armJoints.clear();
        for (const auto& j : model._joints)
            if (j.movable() && model._armJoints.size() < 6) model._armJoints.push_back(j.name);
    }
    if (model._armJoints.size() < 6)
        model._warnings.push_back(urdfFile.string() + ": only " + std::to_string(model._armJoints.size()) +
                                  " movable joints; the arm angles beyond them are ignored");

    for (const char* name : {"tool0", "flange"})
        if (parsed->getLink(name)) {
            model._toolLink = name;
            break;
        }
    if (model._toolLink.empty()) {
        for (const auto& j : model._joints)
            if (!model._armJoints.empty() && j.name == model._armJoints.back()) model._toolLink = j.childLink;
        if (model._toolLink.empty()) model._toolLink = model._root;
    }
    return model;
}

LinkPoses UrdfRobotModel::linkPoses(const JointPositions& positions) const {
    LinkPoses poses;
    poses[_root] = Eigen::Isometry3d::Identity();
    // _joints is depth first, so every parent's pose is known before its children.
    for (const auto& j : _joints) {
        const auto parent = poses.find(j.parentLink);
        const Eigen::Isometry3d parentPose = parent == poses.end() ? Eigen::Isometry3d::Identity() : parent->second;
        Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
        const auto q = positions.find(j.name);
        const double value = q == positions.end() ? 0.0 : q->second;
        if (j.type == UrdfJointType::Revolute || j.type == UrdfJointType::Continuous)
            motion.linear() = Eigen::AngleAxisd(value, j.axis).toRotationMatrix();
        else if (j.type == UrdfJointType::Prismatic)
            motion.translation() = value * j.axis;
        poses[j.childLink] = parentPose * j.origin * motion;
    }
    return poses;
}

JointPositions UrdfRobotModel::armPositions(const std::array<double, 6>& armAngles) const {
    JointPositions positions;
    for (std::size_t i = 0; i < _armJoints.size() && i < armAngles.size(); ++i) positions[_armJoints[i]] = armAngles[i];
    return positions;
}

LinkPoses UrdfRobotModel::linkPoses(const std::array<double, 6>& armAngles) const {
    return linkPoses(armPositions(armAngles));
}

Bounds UrdfRobotModel::bounds(const LinkPoses& poses) const {
    Bounds b;
    for (const auto& v : _visuals) {
        const auto pose = poses.find(v.link);
        if (pose == poses.end() || !v.mesh) continue;
        const Eigen::Isometry3d t = pose->second * v.origin;
        const Bounds local = v.mesh->bounds();
        for (int corner = 0; corner < 8; ++corner) {
            const Eigen::Vector3d c((corner & 1) ? local.max.x() : local.min.x(), (corner & 2) ? local.max.y() : local.min.y(),
                                    (corner & 4) ? local.max.z() : local.min.z());
            b.add(t * c);
        }
    }
    return b;
}

} // namespace snapid::widgets::partviewer
