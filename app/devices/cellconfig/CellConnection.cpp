// SPDX-License-Identifier: Apache-2.0
#include "cellconfig/CellConnection.h"

#include "protocol/ur/UrRobotMode.h"
#include "protocol/ur/UrRuntimeState.h"
#include "protocol/ur/UrSafetyMode.h"
#include "cell/VirtualCell.h"
#include "cellconfig/EmulatedPartSupply.h"
#include "drivers/ft300/Ft300SerialSensor.h"
#include "drivers/ft300/UrcapStreamSensor.h"
#include "drivers/ur3/Ur3Arm.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

namespace snapid::cell {

namespace {

std::string formatWrench(const protocol::SensorSample& s) {
    char line[160];
    std::snprintf(line, sizeof line, "Fx %+.2f Fy %+.2f Fz %+.2f N, Tx %+.3f Ty %+.3f Tz %+.3f N m", s.wrench[0],
                  s.wrench[1], s.wrench[2], s.wrench[3], s.wrench[4], s.wrench[5]);
    return line;
}

class VirtualConnection final : public CellConnection {
public:
    explicit VirtualConnection(const CellDescription& d) : CellConnection(d), _cell(d.part, settingsFor(d), optionsFor(d)) {}

    CellDevices devices() override { return _cell.devices(); }
    SafeRobotArm& safeArm() override { return _cell.safeArm(); }
    std::vector<std::string> describe() override {
        _cell.resetPart(1);
        _cell.sensor().zero();
        _cell.arm().hold(0.05);
        return {"robot: virtual UR3 (in-process virtual cell, " + _description.part.name + ")",
                "sensor: virtual FT300, 100 Hz", "zeroed wrench: " + formatWrench(_cell.sensor().lastSample())};
    }

private:
    static VirtualCellSettings settingsFor(const CellDescription& d) {
        VirtualCellSettings s;
        s.layout = cellLayoutFor(d);
        return s;
    }
    static VirtualCellOptions optionsFor(const CellDescription& d) {
        VirtualCellOptions o;
        o.safety = d.safety;
        return o;
    }
    VirtualCell _cell;
};

/// The operator supplies parts on a real cell; without a way to ask, a campaign cannot run.
class OperatorPartSupply final : public CellFixture {
public:
    explicit OperatorPartSupply(const CellConnectOptions& o) : _ask(o.askForNewPart), _seated(o.askPartSeated) {}
    void resetPart(std::uint64_t seed) override {
        if (!_ask) throw ArmError("this cell has no part supply: the operator must place each part (interactive use)");
        _ask(seed);
    }
    bool partSeated() const override {
        if (!_seated) throw ArmError("this cell cannot tell whether the part seated: the operator must confirm it");
        return _seated();
    }

private:
    std::function<void(std::uint64_t)> _ask;
    std::function<bool()> _seated;
};

/// The emulator's part supply, and after each new part a wait until the robot's state stream
/// shows the arm at the reset pose: the dashboard reply can overtake the RTDE package, and the
/// safety envelope must judge the next move from where the arm really is.
class EmulatorPartSupply final : public CellFixture {
public:
    EmulatorPartSupply(std::unique_ptr<EmulatedPartSupply> supply, const RobotArm& arm, TaskPose nominalStart,
                       double retreatHeight_mm)
        : _supply(std::move(supply)), _arm(arm), _start(nominalStart), _retreat_mm(retreatHeight_mm) {}
    void resetPart(std::uint64_t seed) override {
        _supply->resetPart(seed);
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
        while (_arm.tcpPose().position_mm.z() > _start.position_mm.z() - 0.5 * _retreat_mm) {
            if (std::chrono::steady_clock::now() > deadline)
                throw ArmError("emulator: the arm did not report the reset pose within 2 s of a new part");
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        }
    }
    bool partSeated() const override { return _supply->partSeated(); }

private:
    std::unique_ptr<EmulatedPartSupply> _supply;
    const RobotArm& _arm;
    TaskPose _start;
    double _retreat_mm;
};

template <class Sensor>
void waitForStream(Sensor& sensor, double timeout_s, const std::string& what) {
    // The drivers connect on their own I/O threads; poll their thread-safe state at 10 ms.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (sensor.state() != snapid::ft300::SensorLinkState::Streaming) {
        if (sensor.state() == snapid::ft300::SensorLinkState::Failed)
            throw ArmError(sensor.lastError().toStdString());
        if (std::chrono::steady_clock::now() > deadline) {
            const std::string last = sensor.lastError().toStdString();
            throw ArmError(what + ": no samples within " + std::to_string(static_cast<int>(timeout_s)) + " s" +
                           (last.empty() ? std::string() : " (" + last + ")"));
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
}

class Ur3Connection final : public CellConnection {
public:
    Ur3Connection(const CellDescription& d, const CellConnectOptions& options) : CellConnection(d) {
        const SensorConnection& s = d.sensor;
        if (s.link == SensorLink::Urcap) {
            snapid::ft300::UrcapStreamSettings u;
            u.host = QString::fromStdString(s.host.empty() ? d.robot.host : s.host);
            u.port = static_cast<quint16>(s.port);
            u.stallTimeout_ms = static_cast<int>(d.safety.watchdogTimeout_ms); // one limit for every detector
            auto sensor = std::make_unique<snapid::ft300::UrcapStreamSensor>(u);
            sensor->start();
            waitForStream(*sensor, options.sensorTimeout_s,
                          "FT300 via URCap at " + u.host.toStdString() + ":" + std::to_string(s.port));
            _sensorLine = "sensor: FT300 via the URCap stream at " + u.host.toStdString() + ":" + std::to_string(s.port) +
                          " (device info is not available over the URCap stream)";
            _urcap = std::move(sensor);
            _sensor = _urcap.get();
        } else {
            snapid::ft300::Ft300SerialSettings f;
            f.portName = QString::fromStdString(s.serialPort);
            f.baudRate = s.baudRate;
            f.slaveId = static_cast<std::uint8_t>(s.slaveId);
            f.stallTimeout_ms = static_cast<int>(d.safety.watchdogTimeout_ms);
            auto sensor = std::make_unique<snapid::ft300::Ft300SerialSensor>(f);
            sensor->start();
            waitForStream(*sensor, options.sensorTimeout_s, "FT300 on " + s.serialPort);
            _sensorLine = "sensor: FT300 on " + s.serialPort + ", " + sensor->deviceInfo().describe().toStdString();
            _serial = std::move(sensor);
            _sensor = _serial.get();
        }

        snapid::ur3::Ur3ConnectionSettings c;
        c.host = QString::fromStdString(d.robot.host);
        c.rtdePort = static_cast<quint16>(d.robot.rtdePort);
        c.secondaryPort = static_cast<quint16>(d.robot.secondaryPort);
        c.dashboardPort = static_cast<quint16>(d.robot.dashboardPort);
        c.rtdeFrequency_Hz = d.robot.rtdeFrequency_Hz;
        c.connectTimeout_s = d.robot.connectTimeout_ms / 1000.0;
        c.watchdog_s = d.safety.watchdogTimeout_ms / 1000.0;
        c.sensorTimeout_s = d.safety.watchdogTimeout_ms / 1000.0;
        const auto geometry = snapid::ur3::Ur3CellGeometry::fromCellLayout(cellLayoutFor(d));
        _arm = std::make_unique<snapid::ur3::Ur3Arm>(c, geometry, _sensor);
        _arm->connectToRobot();
        if (options.powerOn) _arm->powerOnAndReleaseBrakes();
        _safeArm = std::make_unique<SafeRobotArm>(*_arm, *_sensor, SafetyEnvelope(d.safety, geometry.nominalStart()));
        // Every fault a driver's own thread sees latches through the one path, at once, also
        // between motions (the CLI's main thread runs no event loop during a run).
        const FaultHandler latch = [arm = _safeArm.get()](SafetyStopCause cause, const std::string& what) {
            arm->reportFault(cause, what);
        };
        _arm->setFaultHandler(latch);
        if (_urcap) _urcap->setFaultHandler(latch);
        if (_serial) _serial->setFaultHandler(latch);

        // The SnapID emulator supplies parts over its dashboard; a real controller does not know
        // the command, and the operator supplies them.
        auto emulated = std::make_unique<EmulatedPartSupply>(c.host, d.robot.dashboardPort, d.robot.connectTimeout_ms);
        try {
            emulated->partSeated();
            _fixture = std::make_unique<EmulatorPartSupply>(std::move(emulated), *_arm, geometry.nominalStart(),
                                                            d.geometry.retreatHeight_mm);
            _emulated = true;
        } catch (const ArmError&) {
            _fixture = std::make_unique<OperatorPartSupply>(options);
        }
    }

    ~Ur3Connection() override {
        if (_urcap) _urcap->setFaultHandler({});
        if (_serial) _serial->setFaultHandler({});
        if (_arm) _arm->setFaultHandler({});
        _safeArm.reset();
        _arm.reset();
        if (_serial) _serial->stop();
        if (_urcap) _urcap->stop();
    }

    CellDevices devices() override { return {*_safeArm, *_sensor, *_fixture}; }
    SafeRobotArm& safeArm() override { return *_safeArm; }

    CellConnectionStatus status() const override {
        const snapid::ur3::Ur3Status s = _arm->status();
        CellConnectionStatus c;
        c.connected = s.connected;
        c.robot = (s.robotModel.isEmpty() ? std::string("UR") : s.robotModel.toStdString()) + " at " +
                  _description.robot.host + (_emulated ? " (SnapID emulator)" : "");
        c.robotMode = protocol::urRobotModeName(s.robotMode);
        c.safetyMode = protocol::urSafetyModeName(static_cast<protocol::UrSafetyMode>(s.safetyMode));
        return c;
    }

    std::vector<std::string> describe() override {
        const snapid::ur3::Ur3Status s = _arm->status();
        std::vector<std::string> lines;
        lines.push_back("robot: " + (s.robotModel.isEmpty() ? std::string("UR (model not reported)") : s.robotModel.toStdString()) +
                        " at " + _description.robot.host + (_emulated ? " (SnapID emulator)" : ""));
        lines.push_back("software: " + s.softwareVersion.toStdString() + ", controller " + s.controllerVersion.toStdString() +
                        ", RTDE v" + std::to_string(s.rtdeProtocolVersion) + " at " +
                        std::to_string(static_cast<int>(std::lround(s.rtdeFrequency_Hz))) + " Hz");
        lines.push_back("modes: robot " + std::string(protocol::urRobotModeName(s.robotMode)) + ", safety " +
                        std::string(protocol::urSafetyModeName(static_cast<protocol::UrSafetyMode>(s.safetyMode))) + ", program " +
                        std::string(protocol::urRuntimeStateName(s.runtimeState)));
        lines.push_back(_sensorLine);
        _sensor->zero();
        std::this_thread::sleep_for(std::chrono::milliseconds(50)); // a few samples after the tare
        lines.push_back("zeroed wrench: " + formatWrench(_sensor->lastSample()));
        return lines;
    }

private:
    std::unique_ptr<snapid::ft300::UrcapStreamSensor> _urcap;
    std::unique_ptr<snapid::ft300::Ft300SerialSensor> _serial;
    ForceSensor* _sensor = nullptr;
    std::string _sensorLine;
    std::unique_ptr<snapid::ur3::Ur3Arm> _arm;
    std::unique_ptr<SafeRobotArm> _safeArm;
    std::unique_ptr<CellFixture> _fixture;
    bool _emulated = false;
};

} // namespace

std::unique_ptr<CellConnection> connectCell(const CellDescription& cell, const CellConnectOptions& options) {
    if (cell.kind == CellKind::Virtual) return std::make_unique<VirtualConnection>(cell);
    return std::make_unique<Ur3Connection>(cell, options);
}

} // namespace snapid::cell
