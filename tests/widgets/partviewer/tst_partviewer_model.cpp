// SPDX-License-Identifier: Apache-2.0
// The part viewer's plain classes: URDF parsing and FK against Ur3Kinematics, mesh path rules,
// mesh loading, the part meshes, the cell placement, the camera. No display needed.
#include "partviewer/CellPlacement.h"
#include "partviewer/MeshLoader.h"
#include "partviewer/MeshPathResolver.h"
#include "partviewer/OrbitCamera.h"
#include "partviewer/PartMeshes.h"
#include "partviewer/PartViewerScene.h"
#include "partviewer/UrdfRobotModel.h"

#include "cell/Ur3Kinematics.h"

#include <QTemporaryDir>
#include <QTest>

#include <fstream>
#include <numbers>

using namespace snapid::widgets::partviewer;
namespace fs = std::filesystem;

namespace {

const fs::path kUr3 = fs::path(SNAPID_RESOURCES_DIR) / "robots/ur3/ur3.urdf";

void writeFile(const fs::path& path, const std::string& text) {
    fs::create_directories(path.parent_path());
    std::ofstream(path) << text;
}

// One ASCII STL triangle and a two-triangle OBJ square: what the tests load through assimp.
const std::string kStl = "solid t\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n"
                         "   vertex 0 1 0\n  endloop\n endfacet\nendsolid t\n";
const std::string kObj = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n";

std::string urdfWithMeshes(const std::vector<std::string>& meshes) {
    std::string s = "<?xml version=\"1.0\"?>\n<robot name=\"t\">\n<link name=\"base_link\">\n"
                    "<visual><geometry><box size=\"0.1 0.2 0.3\"/></geometry></visual>\n";
    for (const auto& m : meshes) s += "<visual><geometry><mesh filename=\"" + m + "\"/></geometry></visual>\n";
    return s + "</link>\n</robot>\n";
}

} // namespace

class TestPartViewerModel : public QObject {
    Q_OBJECT
private slots:
    void shippedUr3Parses() {
        const auto robot = UrdfRobotModel::load(kUr3);
        QCOMPARE(robot.name(), std::string("ur3"));
        QCOMPARE(robot.rootLink(), std::string("base_link"));
        QCOMPARE(robot.armJoints(), (std::vector<std::string>{"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                                               "wrist_1_joint", "wrist_2_joint", "wrist_3_joint"}));
        QCOMPARE(robot.toolLink(), std::string("tool0"));
        QVERIFY2(robot.warnings().empty(), robot.warnings().empty() ? "" : robot.warnings().front().c_str());
        const bool hasMesh = std::any_of(robot.visuals().begin(), robot.visuals().end(), [](const UrdfVisual& v) {
            return v.description.starts_with("mesh") && v.description.ends_with("base.stl") && v.mesh->triangleCount() > 100;
        });
        QVERIFY2(hasMesh, "the base link's STL mesh is loaded");
        QVERIFY(robot.visuals().size() >= 10);
    }

    void forwardKinematicsMatchesUr3Kinematics() {
        const auto robot = UrdfRobotModel::load(kUr3);
        const snapid::cell::Ur3Kinematics dh;
        const std::vector<snapid::cell::JointAngles> cases{
            {0, 0, 0, 0, 0, 0},
            {0.0, -1.5707963, 1.5707963, -1.5707963, -1.5707963, 0.0},
            {0.3, -1.2, 1.1, -1.4, -1.6, 0.7},
            {-2.5, 0.4, -2.2, 3.0, 1.1, -4.0},
            {1.0, 1.0, 1.0, 1.0, 1.0, 1.0}};
        for (const auto& q : cases) {
            const auto poses = robot.linkPoses(q);
            const Eigen::Isometry3d urdf = poses.at("tool0");
            const Eigen::Isometry3d expected = dh.forward(q);
            QVERIFY2((urdf.translation() - expected.translation()).norm() < 1e-9, "flange position");
            QVERIFY2((urdf.linear() - expected.linear()).norm() < 1e-9, "flange orientation");
        }
    }

    void meshFilesLoadThroughAssimp() {
        QTemporaryDir dir;
        const fs::path root = dir.path().toStdString();
        writeFile(root / "t.stl", kStl);
        writeFile(root / "s.obj", kObj);
        const auto stl = MeshLoader::load(root / "t.stl");
        QVERIFY2(stl.mesh, stl.error.c_str());
        QCOMPARE(stl.mesh->triangleCount(), std::size_t(1));
        const auto obj = MeshLoader::load(root / "s.obj");
        QVERIFY2(obj.mesh, obj.error.c_str());
        QCOMPARE(obj.mesh->triangleCount(), std::size_t(2));
        const auto missing = MeshLoader::load(root / "nope.ply");
        QVERIFY(!missing.mesh);
        QVERIFY(missing.error.find("nope.ply") != std::string::npos);
    }

    void packageUrisResolveThroughRosPackagePath() {
        QTemporaryDir dir;
        const fs::path root = dir.path().toStdString();
        writeFile(root / "ws/src/my_pkg/package.xml", "<package><name>my_pkg</name></package>");
        writeFile(root / "ws/src/my_pkg/meshes/a.stl", kStl);
        writeFile(root / "deep/a/b/deep_pkg/package.xml", "<package/>");
        writeFile(root / "deep/a/b/deep_pkg/m.stl", kStl);
        const MeshPathResolver resolver(root / "elsewhere", (root / "ws/src").string() + ":" + (root / "deep").string());
        const auto found = resolver.resolve("package://my_pkg/meshes/a.stl");
        QVERIFY2(found.file, found.error.c_str());
        QCOMPARE(fs::canonical(*found.file), fs::canonical(root / "ws/src/my_pkg/meshes/a.stl"));
        const auto deep = resolver.resolve("package://deep_pkg/m.stl");
        QVERIFY2(deep.file, deep.error.c_str());
        // The package exists but not the file: the message names the file.
        const auto noFile = resolver.resolve("package://my_pkg/meshes/missing.stl");
        QVERIFY(!noFile.file);
        QVERIFY(noFile.error.find("meshes/missing.stl") != std::string::npos);
        const auto noPackage = resolver.resolve("package://ghost_pkg/x.stl");
        QVERIFY(!noPackage.file);
        QVERIFY(noPackage.error.find("ghost_pkg") != std::string::npos);
    }

    void packageUrisResolveByFolderAboveTheUrdf() {
        QTemporaryDir dir;
        const fs::path root = dir.path().toStdString();
        // The URDF inside its own package (an ancestor called NAME) ...
        writeFile(root / "above/robot_pkg/meshes/b.obj", kObj);
        const MeshPathResolver inside(root / "above/robot_pkg/urdf", std::string());
        const auto a = inside.resolve("package://robot_pkg/meshes/b.obj");
        QVERIFY2(a.file, a.error.c_str());
        // ... or beside it (an ancestor holding a folder NAME).
        writeFile(root / "ws/meshes_pkg/c.stl", kStl);
        const MeshPathResolver beside(root / "ws/robot/urdf", std::string());
        const auto b = beside.resolve("package://meshes_pkg/c.stl");
        QVERIFY2(b.file, b.error.c_str());
    }

    void relativeAndAbsolutePaths() {
        QTemporaryDir dir;
        const fs::path root = dir.path().toStdString();
        writeFile(root / "r/meshes/x.stl", kStl);
        const MeshPathResolver resolver(root / "r", std::string());
        QVERIFY(resolver.resolve("meshes/x.stl").file);
        QVERIFY(resolver.resolve((root / "r/meshes/x.stl").string()).file);
        QVERIFY(resolver.resolve("file://" + (root / "r/meshes/x.stl").string()).file);
        const auto missing = resolver.resolve("meshes/y.stl");
        QVERIFY(!missing.file);
        QVERIFY(missing.error.find("meshes/y.stl") != std::string::npos);
    }

    void urdfWithAMissingMeshLoadsTheRestAndNamesIt() {
        QTemporaryDir dir;
        const fs::path root = dir.path().toStdString();
        writeFile(root / "pkg/meshes/a.stl", kStl);
        writeFile(root / "pkg/urdf/meshes/s.obj", kObj);
        writeFile(root / "pkg/urdf/r.urdf", urdfWithMeshes({"package://pkg/meshes/a.stl", "meshes/s.obj", "meshes/gone.stl"}));
        const auto robot = UrdfRobotModel::load(root / "pkg/urdf/r.urdf", std::string());
        QCOMPARE(robot.visuals().size(), std::size_t(3)); // the box, the STL, the OBJ
        const auto& w = robot.warnings();
        const auto named = std::count_if(w.begin(), w.end(), [](const std::string& m) {
            return m.find("meshes/gone.stl") != std::string::npos && m.find("base_link") != std::string::npos;
        });
        QCOMPARE(named, 1);
    }

    void invalidUrdfThrowsNamingTheFile() {
        QTemporaryDir dir;
        const fs::path bad = fs::path(dir.path().toStdString()) / "bad.urdf";
        writeFile(bad, "<robot name=\"x\"><link name=\"a\"/><joint name=\"j\" type=\"revolute\"></robot>");
        try {
            UrdfRobotModel::load(bad);
            QFAIL("no exception");
        } catch (const UrdfError& e) {
            QVERIFY(std::string(e.what()).find("bad.urdf") != std::string::npos);
        }
        QVERIFY_THROWS_EXCEPTION(UrdfError, UrdfRobotModel::load(fs::path(dir.path().toStdString()) / "none.urdf"));
    }

    void partMeshesFollowTheDescription() {
        const auto part = snapid::cell::PartDescription::fourHookBox();
        const PartMeshes m = partMeshes(part);
        QCOMPARE(m.hooks.size(), part.hooks.size());
        // The +x hook's catch reaches undercut beyond the latch wall; its tip hangs below the body.
        const Bounds hook = m.hooks[0].mesh.bounds();
        QVERIFY(std::abs(hook.max.x() - (part.hooks[0].x_mm + part.hook.undercut_mm)) < 1e-4);
        QVERIFY(std::abs(hook.max.z() - part.hook.tipBelowBody_mm) < 1e-4);
        QVERIFY(std::abs(hook.min.z() - (part.hook.tipBelowBody_mm - part.hook.beamLength_mm)) < 1e-4);
        const Bounds body = m.maleBody.bounds();
        QVERIFY(std::abs(body.max.z()) < 1e-6);                               // bottom face at z = 0
        QVERIFY(std::abs(body.min.z() + part.body.plugHeight_mm) < 1e-6);     // top at the plug height
        const Bounds female = m.female.bounds();
        QVERIFY(female.min.z() > -1e-6 && std::abs(female.max.z() - m.femaleDepth_mm) < 1e-6);
        QVERIFY(female.max.x() > part.body.length_x_mm / 2 + part.female.bodyClearance_mm);
        // A different part gives different meshes: generated, not shipped.
        auto wider = part;
        wider.body.length_x_mm += 10.0;
        QVERIFY(partMeshes(wider).maleBody.bounds().max.x() > body.max.x() + 4.9);
    }

    void robotTcpSitsAtTheMalePart() {
        const CellPlacement placement;
        auto robot = std::make_shared<const UrdfRobotModel>(UrdfRobotModel::load(kUr3));
        PartViewerScene scene(placement);
        scene.setRobot(robot);
        for (const snapid::cell::PoseOffset& offset :
             {snapid::cell::PoseOffset{}, snapid::cell::PoseOffset{3.0, 0.0, 0.0, 0.0, 6.0}}) {
            const auto pose = placement.startPose(offset);
            scene.setPartPose(pose);
            const Eigen::Vector3d tcp = scene.flangeInBase() * placement.toolOffset_m();
            QVERIFY2((tcp - placement.partInBase(pose).translation()).norm() < 1e-6, "TCP at the part");
        }
        // The nominal start pose is straight below the cell's start TCP, tool pointing down.
        const auto nominal = placement.partInBase(placement.startPose());
        QVERIFY(nominal.linear().col(2).isApprox(-Eigen::Vector3d::UnitZ()));
        QVERIFY((nominal.translation() - placement.settings().layout.startTcpInBase_m).norm() < 1e-9);
    }

    void sceneOverlaysToggle() {
        PartViewerScene scene;
        const auto all = scene.drawItems().size();
        OverlayToggles t = scene.toggles();
        t.ghost = false;
        scene.setToggles(t);
        QVERIFY(scene.drawItems().size() < all);
        QVERIFY(!scene.forceLabel());
        scene.setMeasuredWrench(std::array<double, 6>{3.0, 0.0, 4.0, 0, 0, 0});
        QVERIFY(scene.forceLabel());
        QCOMPARE(scene.forceLabel()->magnitude_N, 5.0);
        t.force = false;
        scene.setToggles(t);
        QVERIFY(!scene.forceLabel());
        std::vector<snapid::cell::HookContactState> hooks(4);
        hooks[1].phase = snapid::cell::HookPhase::Latched;
        scene.setHookStates(hooks);
        const auto items = scene.drawItems();
        const auto latched = std::count_if(items.begin(), items.end(), [](const DrawItem& i) {
            return i.rgba.isApprox(hookPhaseColor(snapid::cell::HookPhase::Latched));
        });
        QCOMPARE(latched, 1);
    }

    // The target offset's ghost: the male body and its hooks at the target's start pose, in the
    // target colour, whatever the ghost toggle; the close-up's bounds take it in.
    void targetGhostAtTheTargetPose() {
        PartViewerScene scene;
        auto countTarget = [&] {
            const auto items = scene.drawItems();
            return std::count_if(items.begin(), items.end(),
                                 [](const DrawItem& i) { return i.rgba.isApprox(targetGhostColor()); });
        };
        QCOMPARE(countTarget(), 0);
        QVERIFY(!targetGhostColor().head<3>().isApprox(nominalGhostColor().head<3>()));
        QVERIFY(targetGhostColor().w() < 1.0f); // translucent, drawn after the opaque meshes
        const snapid::cell::PoseOffset offset{.dx_mm = 25.0, .dtheta_z_deg = 10.0};
        const auto target = scene.placement().startPose(offset);
        const Bounds before = scene.partsBounds();
        scene.setTargetPose(target);
        const auto hooks = static_cast<long>(scene.placement().part().hooks.size());
        QCOMPARE(countTarget(), 1 + hooks);
        OverlayToggles t = scene.toggles();
        t.ghost = false;
        scene.setToggles(t);
        QCOMPARE(countTarget(), 1 + hooks);
        // The body's model matrix puts its origin at the target part frame.
        const auto items = scene.drawItems();
        const auto body = std::find_if(items.begin(), items.end(),
                                       [](const DrawItem& i) { return i.rgba.isApprox(targetGhostColor()); });
        const Eigen::Vector3d origin = body->model.col(3).head<3>().cast<double>();
        QVERIFY((origin - scene.placement().partInBase(target).translation()).norm() < 1e-6);
        QVERIFY(scene.partsBounds().max.x() > before.max.x() + 0.01 || scene.partsBounds().min.x() < before.min.x() - 0.01 ||
                scene.partsBounds().max.y() > before.max.y() + 0.01 || scene.partsBounds().min.y() < before.min.y() - 0.01);
        scene.setTargetPose(std::nullopt);
        QCOMPARE(countTarget(), 0);
    }

    void cameraFitsAndClipsFromTheBounds() {
        OrbitCamera c;
        c.setPreset(ViewPreset::Iso);
        const Eigen::Vector3d centre(0.3, -0.1, 0.1);
        c.fit(centre, 0.03, 1.5);
        QVERIFY(c.distance_m < 0.15);
        const auto [n, f] = c.clipRange(centre, 0.03);
        QVERIFY(n > 0.0 && n <= c.distance_m - 0.03 + 1e-12 && f >= c.distance_m + 0.03);
        // A big scene around a close-up keeps the near plane at a usable fraction of the distance.
        const auto [n2, f2] = c.clipRange(Eigen::Vector3d::Zero(), 1.0);
        QVERIFY(n2 >= c.distance_m / 200.0 - 1e-12 && f2 > 1.0);
        const Eigen::Vector3d before = c.target;
        c.pan(100, 0, 600);
        QVERIFY((c.target - before).norm() > 1e-4);
        const double d = c.distance_m;
        c.zoom(1);
        QVERIFY(c.distance_m < d);
    }
};

QTEST_GUILESS_MAIN(TestPartViewerModel)
#include "tst_partviewer_model.moc"
