// SPDX-License-Identifier: Apache-2.0
// The cell description: which robot and sensor a cell has, where they are, how a trial runs on it
// and the safety limits in force. A JSON file (docs/hardware.md); "virtual" is the built-in default.
#pragma once

#include "cell/PartDescription.h"
#include "cell/SafetyLimits.h"
#include "cell/TrialProcedure.h"
#include "cell/VirtualCellWorld.h"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace snapid::cell {

enum class CellKind {
    Virtual, ///< the in-process virtual cell
    Ur3,     ///< a UR3 (real or emulated) with an FT300
};

/// How SnapID reaches the UR3 controller (real, or `snapid emulate ur3` on loopback).
struct RobotConnection {
    std::string host = "127.0.0.1";
    int rtdePort = 30004;
    int secondaryPort = 30002;
    int dashboardPort = 29999;
    double rtdeFrequency_Hz = 0.0; ///< 0: the controller's rate (125 Hz CB3, 500 Hz e-Series)
    double connectTimeout_ms = 2000.0;
};

enum class SensorLink {
    Serial, ///< FT300 on a USB/RS-485 converter: Modbus RTU + the binary 100 Hz stream
    Urcap,  ///< FT300 on the UR tool flange: the Robotiq URCap's TCP stream
};

struct SensorConnection {
    SensorLink link = SensorLink::Serial;
    std::string serialPort = "/dev/ttyUSB0";
    int slaveId = 9;
    int baudRate = 19200;
    std::string host;  ///< URCap: empty means the robot's host
    int port = 63351;  ///< URCap stream port
};

/// Where the fixture is for the robot: the nominal start pose (TCP position in the base frame,
/// tool z pointing down) and the TCP in the flange frame.
struct CellGeometry {
    Eigen::Vector3d startTcpInBase_mm{300.0, -100.0, 100.0};
    Eigen::Vector3d toolOffset_mm{0.0, 0.0, 200.0};
    double retreatHeight_mm = 10.0; ///< the reset pose above the start pose
};

struct CellDescription {
    std::string name = "virtual";
    CellKind kind = CellKind::Virtual;
    std::filesystem::path partFile; ///< empty: the built-in four-hook box
    PartDescription part = PartDescription::fourHookBox();
    RobotConnection robot;           ///< Ur3 only
    SensorConnection sensor;         ///< Ur3 only
    CellGeometry geometry;
    TrialProcedureSettings procedure;
    SafetyLimits safety = virtualCellSafetyLimits();
    std::filesystem::path file;      ///< where it was read from (empty for the built-in one)
};

std::string_view cellKindKey(CellKind kind);     ///< "virtual" | "ur3"
std::string_view sensorLinkKey(SensorLink link); ///< "serial" | "urcap"

/// The built-in virtual cell (what `--cell virtual` means).
CellDescription virtualCellDescription();

/// Reads a cell description. Every field but format, version and kind may be left out (defaults
/// above; the safety limits default to the real-cell values for a UR3 cell); unknown fields,
/// mistyped values and impossible settings throw snapid::DataError naming the file and field
/// ("cell.json: robot.rtdePort: must be in 1..65535"); JSON syntax errors say FILE:LINE:COL.
/// A relative part file is taken against the description's folder.
CellDescription loadCellDescription(const std::filesystem::path& file);
/// `where` names the source in errors; `baseFolder` resolves a relative part path.
CellDescription cellDescriptionFromJson(const nlohmann::json& document, const std::string& where,
                                        const std::filesystem::path& baseFolder);
/// The whole description, every field written (a template a user can edit).
nlohmann::json cellDescriptionJson(const CellDescription& cell);

/// `--cell` argument: "virtual" or a file.
CellDescription cellDescriptionFromArgument(const std::string& argument);

/// The virtual cell's layout for a description (start pose and tool offset from its geometry).
CellLayout cellLayoutFor(const CellDescription& cell);

} // namespace snapid::cell
