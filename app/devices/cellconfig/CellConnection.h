// SPDX-License-Identifier: Apache-2.0
// The devices of a described cell, connected and owned together: the virtual cell, or a UR3
// (real or emulated) with its FT300, every motion behind the one safety envelope.
#pragma once

#include "cell/CellTrial.h"
#include "cell/SafeRobotArm.h"
#include "cell/VirtualCellWorld.h"
#include "cellconfig/CellDescription.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace snapid::cell {

struct CellConnectOptions {
    /// Power on and release the brakes after connecting (an explicit user action: a flag the user
    /// gives, never a default).
    bool powerOn = false;
    /// How long the sensor may take to stream its first samples.
    double sensorTimeout_s = 5.0;
    /// The part supply of a real cell: asks the operator for a new part (seed for the record) and
    /// whether the part seated. Unset on a real cell: resetPart/partSeated throw ArmError.
    std::function<void(std::uint64_t trialSeed)> askForNewPart;
    std::function<bool()> askPartSeated;
};

/// What a status bar shows of a connected cell, as plain strings (empty: not reported).
struct CellConnectionStatus {
    bool connected = true;
    std::string robot;      ///< "UR3 at 10.0.0.2 (SnapID emulator)", "virtual UR3"
    std::string robotMode;  ///< "RUNNING", "POWER_OFF", ... (the controller's names)
    std::string safetyMode; ///< "NORMAL", "PROTECTIVE_STOP", ...
};

/// One connected cell. devices() hands the runners the arm behind the safety envelope.
class CellConnection {
public:
    virtual ~CellConnection() = default;
    virtual CellDevices devices() = 0;
    virtual SafeRobotArm& safeArm() = 0;
    /// What `snapid devices` prints: robot model, software version, modes, sensor identity and
    /// link, the safety limits' source; one line each.
    virtual std::vector<std::string> describe() = 0;
    /// The robot's connection, model and modes now; cheap and callable from any thread.
    virtual CellConnectionStatus status() const { return {true, "virtual UR3", {}, {}}; }
    const CellDescription& description() const { return _description; }

protected:
    explicit CellConnection(CellDescription description) : _description(std::move(description)) {}
    CellDescription _description;
};

/// Connects the cell's devices. Throws ArmError with one line a user understands naming the device
/// and what failed (host unreachable, port busy, not a UR controller, no FT300 reply, ...).
std::unique_ptr<CellConnection> connectCell(const CellDescription& cell, const CellConnectOptions& options = {});

} // namespace snapid::cell
