// SPDX-License-Identifier: Apache-2.0
// COLLADA placement: a DAE mesh lands where the same geometry as STL does, whatever its <up_axis>
// (ignored, as RViz does), its <unit> (applied) and its nested node transforms (applied), both
// through MeshLoader and as a URDF visual. The DAE files are written here as small XML.
#include "partviewer/MeshLoader.h"
#include "partviewer/UrdfRobotModel.h"

#include <QTemporaryDir>
#include <QTest>

#include <array>
#include <fstream>
#include <sstream>

using namespace snapid::widgets::partviewer;
namespace fs = std::filesystem;

namespace {

using Triangle = std::array<Eigen::Vector3f, 3>;

// An irregular tetrahedron away from the origin (metres): any rotation or shift shows.
const std::vector<Eigen::Vector3f> kCorners = {
    {0.05f, 0.01f, 0.02f}, {0.09f, 0.01f, 0.02f}, {0.05f, 0.04f, 0.02f}, {0.05f, 0.01f, 0.08f}};
const std::vector<std::array<int, 3>> kFaces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

void writeFile(const fs::path& path, const std::string& text) {
    fs::create_directories(path.parent_path());
    std::ofstream(path) << text;
}

std::string stlOf(const std::vector<Eigen::Vector3f>& corners) {
    std::ostringstream s;
    s.imbue(std::locale::classic());
    s << "solid t\n";
    for (const auto& f : kFaces) {
        s << " facet normal 0 0 0\n  outer loop\n";
        for (int i : f) s << "   vertex " << corners[i].x() << ' ' << corners[i].y() << ' ' << corners[i].z() << '\n';
        s << "  endloop\n endfacet\n";
    }
    return s.str() + "endsolid t\n";
}

// A COLLADA file holding the tetrahedron with `corners` in file units, inside one node per entry
// of `nodeTransforms` (outermost first; each entry is the node's transform elements).
std::string colladaOf(const std::string& upAxis, double metresPerUnit, const std::vector<Eigen::Vector3f>& corners,
                      const std::vector<std::string>& nodeTransforms) {
    std::ostringstream s;
    s.imbue(std::locale::classic());
    s << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
         "<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">\n"
      << "<asset><unit name=\"u\" meter=\"" << metresPerUnit << "\"/><up_axis>" << upAxis << "</up_axis></asset>\n"
      << "<library_geometries><geometry id=\"g\"><mesh><source id=\"p\"><float_array id=\"pa\" count=\""
      << 3 * corners.size() << "\">";
    for (const auto& c : corners) s << c.x() << ' ' << c.y() << ' ' << c.z() << ' ';
    s << "</float_array><technique_common><accessor source=\"#pa\" count=\"" << corners.size()
      << "\" stride=\"3\"><param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/>"
         "<param name=\"Z\" type=\"float\"/></accessor></technique_common></source>"
         "<vertices id=\"v\"><input semantic=\"POSITION\" source=\"#p\"/></vertices><triangles count=\""
      << kFaces.size() << "\"><input semantic=\"VERTEX\" source=\"#v\" offset=\"0\"/><p>";
    for (const auto& f : kFaces) s << f[0] << ' ' << f[1] << ' ' << f[2] << ' ';
    s << "</p></triangles></mesh></geometry></library_geometries>\n"
         "<library_visual_scenes><visual_scene id=\"scene\">";
    for (std::size_t i = 0; i < nodeTransforms.size(); ++i) s << "<node id=\"n" << i << "\">" << nodeTransforms[i];
    s << "<instance_geometry url=\"#g\"/>";
    for (std::size_t i = 0; i < nodeTransforms.size(); ++i) s << "</node>";
    s << "</visual_scene></library_visual_scenes><scene><instance_visual_scene url=\"#scene\"/></scene></COLLADA>\n";
    return s.str();
}

std::vector<Triangle> trianglesOf(const TriangleMesh& mesh, const Eigen::Affine3f& placement = Eigen::Affine3f::Identity()) {
    std::vector<Triangle> out;
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        Triangle tri;
        for (int k = 0; k < 3; ++k) tri[k] = placement * mesh.positions[mesh.indices[3 * t + k]];
        out.push_back(tri);
    }
    return out;
}

bool sameTriangle(const Triangle& a, const Triangle& b, float tolerance) {
    for (const auto& p : a) {
        bool found = false;
        for (const auto& q : b) found = found || (p - q).norm() < tolerance;
        if (!found) return false;
    }
    return true;
}

// Every triangle of one mesh has its twin in the other (same corners within 1 µm).
QString compareTriangles(const std::vector<Triangle>& dae, const std::vector<Triangle>& stl) {
    if (dae.size() != stl.size()) return QString("%1 triangles against %2").arg(dae.size()).arg(stl.size());
    for (const auto& t : dae) {
        bool found = false;
        for (const auto& u : stl) found = found || sameTriangle(t, u, 1e-6f);
        if (!found)
            return QString("DAE triangle (%1 %2 %3) ... is not in the STL")
                .arg(t[0].x(), 0, 'g', 6).arg(t[0].y(), 0, 'g', 6).arg(t[0].z(), 0, 'g', 6);
    }
    return {};
}

std::vector<Eigen::Vector3f> transformed(const std::vector<Eigen::Vector3f>& corners, const Eigen::Affine3f& t) {
    std::vector<Eigen::Vector3f> out;
    for (const auto& c : corners) out.push_back(t * c);
    return out;
}

std::shared_ptr<const TriangleMesh> load(const fs::path& file) {
    const auto result = MeshLoader::load(file);
    if (!result.mesh) qWarning("%s", result.error.c_str());
    return result.mesh;
}

} // namespace

class TestPartViewerCollada : public QObject {
    Q_OBJECT
private slots:
    void upAxisIsIgnoredAsRvizDoes_data() {
        QTest::addColumn<QString>("upAxis");
        QTest::newRow("Z_UP") << "Z_UP";
        QTest::newRow("Y_UP") << "Y_UP";
        QTest::newRow("X_UP") << "X_UP";
    }
    void upAxisIsIgnoredAsRvizDoes() {
        QFETCH(QString, upAxis);
        QTemporaryDir dir;
        const fs::path root = dir.path().toStdString();
        writeFile(root / "t.dae", colladaOf(upAxis.toStdString(), 1.0, kCorners, {}));
        writeFile(root / "t.stl", stlOf(kCorners));
        const auto dae = load(root / "t.dae");
        const auto stl = load(root / "t.stl");
        QVERIFY(dae && stl);
        const QString difference = compareTriangles(trianglesOf(*dae), trianglesOf(*stl));
        QVERIFY2(difference.isEmpty(), qPrintable(difference));
    }

    void unitIsAppliedOnce() {
        QTemporaryDir dir;
        const fs::path root = dir.path().toStdString();
        // The same tetrahedron in millimetres and in inches, against the STL in metres.
        const Eigen::Affine3f toMillimetres(Eigen::Scaling(1000.0f));
        writeFile(root / "mm.dae", colladaOf("Z_UP", 0.001, transformed(kCorners, toMillimetres), {}));
        const Eigen::Affine3f toInches(Eigen::Scaling(float(1.0 / 0.0254)));
        writeFile(root / "in.dae", colladaOf("Y_UP", 0.0254, transformed(kCorners, toInches), {}));
        writeFile(root / "t.stl", stlOf(kCorners));
        const auto stl = load(root / "t.stl");
        QVERIFY(stl);
        for (const char* name : {"mm.dae", "in.dae"}) {
            const auto dae = load(root / name);
            QVERIFY(dae);
            const QString difference = compareTriangles(trianglesOf(*dae), trianglesOf(*stl));
            QVERIFY2(difference.isEmpty(), qPrintable(QString(name) + ": " + difference));
        }
    }

    void nestedNodeTransformsAreApplied() {
        QTemporaryDir dir;
        const fs::path root = dir.path().toStdString();
        // Outer node: a shift of 120 mm along x; inner node: a COLLADA <matrix> (row-major) turning
        // 90 degrees about x and shifting 30 mm along z; then a <rotate> of 90 degrees about z.
        const std::vector<std::string> nodes = {"<translate>120 0 0</translate>",
                                                "<matrix>1 0 0 0  0 0 -1 0  0 1 0 30  0 0 0 1</matrix>"
                                                "<rotate>0 0 1 90</rotate>"};
        const Eigen::Affine3f outer(Eigen::Translation3f(120, 0, 0));
        Eigen::Affine3f inner = Eigen::Translation3f(0, 0, 30) * Eigen::AngleAxisf(float(M_PI / 2), Eigen::Vector3f::UnitX());
        inner = inner * Eigen::AngleAxisf(float(M_PI / 2), Eigen::Vector3f::UnitZ());
        const Eigen::Affine3f millimetres(Eigen::Scaling(1000.0f));
        const auto fileCorners = transformed(kCorners, millimetres);
        writeFile(root / "nested.dae", colladaOf("Z_UP", 0.001, fileCorners, nodes));
        const Eigen::Affine3f placed = Eigen::Scaling(0.001f) * outer * inner;
        writeFile(root / "placed.stl", stlOf(transformed(fileCorners, placed)));
        const auto dae = load(root / "nested.dae");
        const auto stl = load(root / "placed.stl");
        QVERIFY(dae && stl);
        const QString difference = compareTriangles(trianglesOf(*dae), trianglesOf(*stl));
        QVERIFY2(difference.isEmpty(), qPrintable(difference));
    }

    // As a ROS description mixes them: the visual a Z_UP DAE in its own unit, the collision-style
    // STL in millimetres with the URDF's scale; both visuals of one link at one origin.
    void urdfVisualsOfDaeAndStlCoincide() {
        QTemporaryDir dir;
        const fs::path root = dir.path().toStdString();
        const Eigen::Affine3f millimetres(Eigen::Scaling(1000.0f));
        writeFile(root / "pkg/meshes/visual/link.dae",
                  colladaOf("Z_UP", 0.001, transformed(kCorners, millimetres), {"<translate>0 0 0</translate>"}));
        writeFile(root / "pkg/meshes/collision/link.stl", stlOf(transformed(kCorners, millimetres)));
        const std::string origin = "<origin xyz=\"0 0 0.1519\" rpy=\"0 0 3.14159265\"/>";
        writeFile(root / "pkg/urdf/r.urdf",
                  "<?xml version=\"1.0\"?>\n<robot name=\"r\"><link name=\"base_link\">"
                  "<visual>" + origin + "<geometry><mesh filename=\"package://pkg/meshes/visual/link.dae\"/></geometry></visual>"
                  "<visual>" + origin + "<geometry><mesh filename=\"package://pkg/meshes/collision/link.stl\" "
                  "scale=\"0.001 0.001 0.001\"/></geometry></visual></link></robot>\n");
        const auto robot = UrdfRobotModel::load(root / "pkg/urdf/r.urdf", root.string());
        QCOMPARE(robot.visuals().size(), std::size_t(2));
        for (const auto& warning : robot.warnings()) QVERIFY2(warning.find("mesh") == std::string::npos, warning.c_str());
        const auto placedTriangles = [](const UrdfVisual& v) {
            return trianglesOf(*v.mesh, Eigen::Affine3f(v.origin.cast<float>()));
        };
        const QString difference = compareTriangles(placedTriangles(robot.visuals()[0]), placedTriangles(robot.visuals()[1]));
        QVERIFY2(difference.isEmpty(), qPrintable(difference));
        // And in metres where the URDF puts it: the highest corner 0.1519 + 0.08 above the link.
        QVERIFY(std::abs(robot.visuals()[0].mesh->bounds().max.z() - 0.08) < 1e-6);
    }
};

QTEST_GUILESS_MAIN(TestPartViewerCollada)
#include "tst_partviewer_collada.moc"
