// SPDX-License-Identifier: Apache-2.0
#include "partviewer/UrdfRobotModel.h"

#include "partviewer/MeshLoader.h"
#include "partviewer/MeshPathResolver.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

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

urdf::ModelInterfaceSharedPtr parseUrdf(const fs::path& urdfFile) {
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
    return parsed;
}

/// Meshes a box, cylinder or sphere into `out`; false for any other geometry.
bool setPrimitive(UrdfVisual& out, const urdf::Geometry& geometry) {
    switch (geometry.type) {
    case urdf::Geometry::BOX: {
        const auto& box = static_cast<const urdf::Box&>(geometry);
        out.mesh =
            std::make_shared<TriangleMesh>(makeBox(Eigen::Vector3f(float(box.dim.x), float(box.dim.y), float(box.dim.z))));
        out.description = "box " + number(box.dim.x) + " x " + number(box.dim.y) + " x " + number(box.dim.z);
        return true;
    }
    case urdf::Geometry::CYLINDER: {
        const auto& cylinder = static_cast<const urdf::Cylinder&>(geometry);
        out.mesh = std::make_shared<TriangleMesh>(makeCylinder(float(cylinder.radius), float(cylinder.length)));
        out.description = "cylinder r " + number(cylinder.radius) + " l " + number(cylinder.length);
        return true;
    }
    case urdf::Geometry::SPHERE: {
        const auto& sphere = static_cast<const urdf::Sphere&>(geometry);
        out.mesh = std::make_shared<TriangleMesh>(makeSphere(float(sphere.radius)));
        out.description = "sphere r " + number(sphere.radius);
        return true;
    }
    default: return false;
    }
}

/// Builds the visuals of a URDF's links, reading a mesh file named by several visuals once.
class VisualBuilder {
public:
    VisualBuilder(const urdf::ModelInterface& parsed, const fs::path& urdfFile,
                  const std::optional<std::string>& rosPackagePath)
        : _parsed(parsed), _urdfFile(urdfFile), _resolver(urdfFile.parent_path(), rosPackagePath) {}

    /// The visual, or nothing when it has no drawable geometry; a mesh that cannot be used is
    /// named in `warnings`.
    std::optional<UrdfVisual> build(const urdf::Link& link, const urdf::Visual& visual,
                                    std::vector<std::string>& warnings) {
        UrdfVisual out;
        out.link = link.name;
        out.origin = toEigen(visual.origin);
        urdf::MaterialConstSharedPtr material = visual.material;
        if (!material && !visual.material_name.empty()) material = _parsed.getMaterial(visual.material_name);
        if (material) out.rgba = Eigen::Vector4f(material->color.r, material->color.g, material->color.b, material->color.a);
        const auto& geometry = visual.geometry;
        if (!geometry) return std::nullopt;
        if (setPrimitive(out, *geometry)) return out;
        if (geometry->type != urdf::Geometry::MESH) return std::nullopt;
        if (auto error = setMesh(out, static_cast<const urdf::Mesh&>(*geometry))) {
            warnings.push_back(_urdfFile.string() + ": link '" + link.name + "': " + *error);
            return std::nullopt;
        }
        return out;
    }

private:
    /// Resolves, loads (once per file) and scales the mesh into `out`; the error when it cannot.
    std::optional<std::string> setMesh(UrdfVisual& out, const urdf::Mesh& meshRef) {
        const ResolvedMeshPath where = _resolver.resolve(meshRef.filename);
        if (!where.file) return where.error;
        auto cached = _meshCache.find(*where.file);
        if (cached == _meshCache.end()) cached = _meshCache.emplace(*where.file, MeshLoader::load(*where.file)).first;
        if (!cached->second.mesh) return cached->second.error;
        const Eigen::Vector3f scale(float(meshRef.scale.x), float(meshRef.scale.y), float(meshRef.scale.z));
        if (scale.isApprox(Eigen::Vector3f::Ones())) {
            out.mesh = cached->second.mesh;
        } else {
            auto scaled = std::make_shared<TriangleMesh>();
            scaled->append(*cached->second.mesh, Eigen::Affine3f(Eigen::Scaling(scale)));
            out.mesh = std::move(scaled);
        }
        out.description = "mesh " + where.file->string();
        return std::nullopt;
    }

    const urdf::ModelInterface& _parsed;
    const fs::path& _urdfFile;
    const MeshPathResolver _resolver;
    std::map<fs::path, MeshLoadResult> _meshCache;
};

UrdfJoint toJoint(const urdf::Joint& joint) {
    UrdfJoint j;
    j.name = joint.name;
    j.type = toType(joint.type);
    j.parentLink = joint.parent_link_name;
    j.childLink = joint.child_link_name;
    j.origin = toEigen(joint.parent_to_joint_origin_transform);
    const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
    j.axis = axis.norm() > 0.0 ? axis.normalized() : Eigen::Vector3d::UnitX();
    return j;
}

/// The URDF's tree read depth first from one link.
struct LinkTree {
    std::vector<std::string> links;
    std::vector<UrdfJoint> joints;
    std::vector<UrdfVisual> visuals;
    std::vector<std::string> warnings;
};

void walk(const urdf::ModelInterface& parsed, const urdf::Link& link, VisualBuilder& visuals, LinkTree& tree) {
    tree.links.push_back(link.name);
    auto addVisual = [&](const urdf::Visual& visual) {
        if (auto out = visuals.build(link, visual, tree.warnings)) tree.visuals.push_back(std::move(*out));
    };
    for (const auto& visual : link.visual_array)
        if (visual) addVisual(*visual);
    if (link.visual_array.empty() && link.visual) addVisual(*link.visual);
    for (const auto& joint : link.child_joints) {
        tree.joints.push_back(toJoint(*joint));
        if (const auto child = parsed.getLink(joint->child_link_name)) walk(parsed, *child, visuals, tree);
    }
}

/// The arm joints: UR names (any prefix) when all six are there, else the first six movable ones.
std::vector<std::string> findArmJoints(const std::vector<UrdfJoint>& joints) {
    static const std::array<std::string, 6> urNames{"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                                    "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};
    std::vector<std::string> arm;
    for (const auto& suffix : urNames)
        for (const auto& j : joints)
            if (j.movable() && j.name.ends_with(suffix)) {
                arm.push_back(j.name);
                break;
            }
    if (arm.size() != urNames.size()) {
        arm.clear();
        for (const auto& j : joints)
            if (j.movable() && arm.size() < 6) arm.push_back(j.name);
    }
    return arm;
}

std::string findToolLink(const urdf::ModelInterface& parsed, const std::vector<UrdfJoint>& joints,
                         const std::vector<std::string>& armJoints, const std::string& root) {
    for (const char* name : {"tool0", "flange"})
        if (parsed.getLink(name)) return name;
    std::string tool;
    for (const auto& j : joints)
        if (!armJoints.empty() && j.name == armJoints.back()) tool = j.childLink;
    return tool.empty() ? root : tool;
}

} // namespace

UrdfRobotModel UrdfRobotModel::load(const fs::path& urdfFile, const std::optional<std::string>& rosPackagePath) {
    const urdf::ModelInterfaceSharedPtr parsed = parseUrdf(urdfFile);
    VisualBuilder visuals(*parsed, urdfFile, rosPackagePath);
    LinkTree tree;
    walk(*parsed, *parsed->getRoot(), visuals, tree);

    UrdfRobotModel model;
    model._file = urdfFile;
    model._name = parsed->getName();
    model._root = parsed->getRoot()->name;
    model._links = std::move(tree.links);
    model._joints = std::move(tree.joints);
    model._visuals = std::move(tree.visuals);
    model._warnings = std::move(tree.warnings);
    model._armJoints = findArmJoints(model._joints);
    if (model._armJoints.size() < 6)
        model._warnings.push_back(urdfFile.string() + ": only " + std::to_string(model._armJoints.size()) +
                                  " movable joints; the arm angles beyond them are ignored");
    model._toolLink = findToolLink(*parsed, model._joints, model._armJoints, model._root);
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
