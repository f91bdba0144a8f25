// SPDX-License-Identifier: Apache-2.0
#include "cellconfig/CellDescription.h"
#include "cellconfig/WorkspaceReach.h"

#include "cell/SettingsJson.h"
#include "method/Error.h"
#include "method/JsonField.h"

namespace snapid::cell {

namespace {

using nlohmann::json;
using snapid::JsonField;

constexpr const char* kFormat = "snapid-cell";
constexpr int kVersion = 1;

int port(const JsonField& f, const std::string& key, int fallback) {
    const int p = f.integer(key, fallback);
    if (p < 1 || p > 65535) f.fail(key, formatMessage("cell.port", {std::to_string(p)}));
    return p;
}

double positive(const JsonField& f, const std::string& key, double fallback) {
    const double v = f.number(key, fallback);
    if (!(v > 0.0)) f.fail(key, formatMessage("json.positive"));
    return v;
}

Eigen::Vector3d vector3(const JsonField& f, const std::string& key, const Eigen::Vector3d& fallback) {
    if (!f.has(key)) return fallback;
    const json& v = f.member(key).value();
    if (!v.is_array() || v.size() != 3) f.fail(key, formatMessage("cell.vector3"));
    Eigen::Vector3d out;
    for (int i = 0; i < 3; ++i) {
        if (!v[static_cast<size_t>(i)].is_number()) f.fail(key, formatMessage("cell.vector3"));
        out[i] = v[static_cast<size_t>(i)].get<double>();
    }
    return out;
}

std::string nonEmptyText(const JsonField& f, const std::string& key, const std::string& fallback) {
    const std::string s = f.text(key, fallback);
    if (s.empty()) f.fail(key, formatMessage("json.notEmpty"));
    return s;
}

RobotConnection robotFromJson(JsonField f) {
    RobotConnection r;
    r.host = nonEmptyText(f, "host", r.host);
    r.rtdePort = port(f, "rtdePort", r.rtdePort);
    r.secondaryPort = port(f, "secondaryPort", r.secondaryPort);
    r.dashboardPort = port(f, "dashboardPort", r.dashboardPort);
    r.rtdeFrequency_Hz = f.number("rtdeFrequency_Hz", r.rtdeFrequency_Hz);
    if (r.rtdeFrequency_Hz < 0.0 || r.rtdeFrequency_Hz > 500.0)
        f.fail("rtdeFrequency_Hz", formatMessage("cell.rtdeFrequency"));
    r.connectTimeout_ms = positive(f, "connectTimeout_ms", r.connectTimeout_ms);
    f.rejectUnknownKeys();
    return r;
}

SensorConnection sensorFromJson(JsonField f) {
    SensorConnection s;
    const std::string link = f.text("link");
    if (link == "serial") {
        s.link = SensorLink::Serial;
        s.serialPort = nonEmptyText(f, "serialPort", s.serialPort);
        s.slaveId = f.integer("slaveId", s.slaveId);
        if (s.slaveId < 1 || s.slaveId > 247) f.fail("slaveId", formatMessage("cell.slaveId"));
        s.baudRate = f.integer("baudRate", s.baudRate);
        if (s.baudRate <= 0) f.fail("baudRate", formatMessage("json.positive"));
    } else if (link == "urcap") {
        s.link = SensorLink::Urcap;
        s.host = f.text("host", s.host);
        s.port = port(f, "port", s.port);
    } else {
        f.fail("link", formatMessage("cell.link", {link}));
    }
    f.rejectUnknownKeys();
    return s;
}

CellGeometry geometryFromJson(JsonField f) {
    CellGeometry g;
    g.startTcpInBase_mm = vector3(f, "startTcpInBase_mm", g.startTcpInBase_mm);
    g.toolOffset_mm = vector3(f, "toolOffset_mm", g.toolOffset_mm);
    g.retreatHeight_mm = positive(f, "retreatHeight_mm", g.retreatHeight_mm);
    f.rejectUnknownKeys();
    return g;
}

json vectorJson(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

} // namespace

std::string_view cellKindKey(CellKind kind) { return kind == CellKind::Virtual ? "virtual" : "ur3"; }

std::string_view sensorLinkKey(SensorLink link) { return link == SensorLink::Serial ? "serial" : "urcap"; }

CellDescription virtualCellDescription() { return CellDescription{}; }

CellDescription cellDescriptionFromJson(const json& document, const std::string& where,
                                        const std::filesystem::path& baseFolder) {
    JsonField root(document, where);
    if (root.text("format") != kFormat) root.fail("format", formatMessage("json.mustBeQuoted", {kFormat}));
    if (root.integer("version") != kVersion) root.fail("version", formatMessage("json.mustBe", {std::to_string(kVersion)}));

    CellDescription cell;
    const std::string kind = root.text("kind");
    if (kind == "virtual") cell.kind = CellKind::Virtual;
    else if (kind == "ur3") cell.kind = CellKind::Ur3;
    else root.fail("kind", formatMessage("cell.kind", {kind}));
    cell.name = root.text("name", kind);

    if (root.has("part")) {
        cell.partFile = root.text("part");
        if (cell.partFile.is_relative()) cell.partFile = baseFolder / cell.partFile;
        cell.part = loadPartDescription(cell.partFile);
    }
    if (cell.kind == CellKind::Ur3) {
        cell.robot = robotFromJson(root.object("robot"));
        cell.sensor = sensorFromJson(root.object("sensor"));
        cell.safety = SafetyLimits{};
    } else {
        if (root.has("robot")) root.fail("robot", formatMessage("cell.virtualRobot"));
        if (root.has("sensor")) root.fail("sensor", formatMessage("cell.virtualSensor"));
    }
    if (root.has("geometry")) cell.geometry = geometryFromJson(root.object("geometry"));
    if (root.has("procedure"))
        cell.procedure = procedureSettingsFromJson(root.object("procedure"), cell.procedure, false);
    if (root.has("safety")) cell.safety = safetyLimitsFromJson(root.object("safety"), cell.safety, false);
    root.rejectUnknownKeys();
    checkWorkspaceReach(cell, where);
    return cell;
}

CellDescription loadCellDescription(const std::filesystem::path& file) {
    const json document = snapid::readJsonFile(file, formatMessage("file.cellDescription"));
    CellDescription cell = cellDescriptionFromJson(document, file.string(), file.parent_path());
    cell.file = file;
    return cell;
}

json cellDescriptionJson(const CellDescription& cell) {
    json j = {{"format", kFormat}, {"version", kVersion}, {"name", cell.name}, {"kind", cellKindKey(cell.kind)}};
    if (!cell.partFile.empty()) j["part"] = cell.partFile.string();
    if (cell.kind == CellKind::Ur3) {
        const RobotConnection& r = cell.robot;
        j["robot"] = {{"host", r.host},
                      {"rtdePort", r.rtdePort},
                      {"secondaryPort", r.secondaryPort},
                      {"dashboardPort", r.dashboardPort},
                      {"rtdeFrequency_Hz", r.rtdeFrequency_Hz},
                      {"connectTimeout_ms", r.connectTimeout_ms}};
        const SensorConnection& s = cell.sensor;
        if (s.link == SensorLink::Serial)
            j["sensor"] = {{"link", "serial"}, {"serialPort", s.serialPort}, {"slaveId", s.slaveId}, {"baudRate", s.baudRate}};
        else
            j["sensor"] = {{"link", "urcap"}, {"host", s.host}, {"port", s.port}};
    }
    j["geometry"] = {{"startTcpInBase_mm", vectorJson(cell.geometry.startTcpInBase_mm)},
                     {"toolOffset_mm", vectorJson(cell.geometry.toolOffset_mm)},
                     {"retreatHeight_mm", cell.geometry.retreatHeight_mm}};
    j["procedure"] = procedureSettingsJson(cell.procedure);
    j["safety"] = safetyLimitsJson(cell.safety);
    return j;
}

CellDescription cellDescriptionFromArgument(const std::string& argument) {
    if (argument == "virtual") return virtualCellDescription();
    return loadCellDescription(argument);
}

CellLayout cellLayoutFor(const CellDescription& cell) {
    CellLayout layout;
    layout.startTcpInBase_m = cell.geometry.startTcpInBase_mm / 1000.0;
    layout.toolOffset_m = cell.geometry.toolOffset_mm / 1000.0;
    layout.retreatHeight_mm = cell.geometry.retreatHeight_mm;
    return layout;
}

} // namespace snapid::cell
