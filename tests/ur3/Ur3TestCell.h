// SPDX-License-Identifier: Apache-2.0
// Test support: an emulated UR3 on its own thread, the test-only sensor over its world, and a
// Ur3Arm connected to it with the virtual cell's geometry.
#pragma once

#include "EmulatedWorldForceSensor.h"
#include "EmulatorThread.h"
#include "drivers/ur3/Ur3Arm.h"

#include <memory>

struct Ur3TestCell {
    explicit Ur3TestCell(snapid::emulators::Ur3EmulatorSettings settings = {}, bool poweredOn = true) {
        settings.rtdePort = settings.dashboardPort = settings.secondaryPort = 0;
        settings.controller.poweredOnAtStart = poweredOn;
        emulator = std::make_unique<EmulatorThread>(settings);
        sensor = std::make_unique<EmulatedWorldForceSensor>(emulator->emulator().world());
        connection.rtdePort = emulator->emulator().rtdePort();
        connection.dashboardPort = emulator->emulator().dashboardPort();
        connection.secondaryPort = emulator->emulator().secondaryPort();
        // 250 ms instead of the default 100 ms: the test machine is shared and a test must not fail
        // because another process took the CPU for a tenth of a second (tst_ur3_motion checks the
        // 100 ms bound itself).
        connection.watchdog_s = 0.25;
        geometry = snapid::ur3::Ur3CellGeometry::fromCellLayout(settings.world.cell.layout);
        arm = std::make_unique<snapid::ur3::Ur3Arm>(connection, geometry, sensor.get());
    }
    ~Ur3TestCell() {
        arm.reset();    // before the sensor it subscribed to
        sensor.reset(); // before the world it listens to
        emulator.reset();
    }

    snapid::emulators::Ur3Emulator& emu() { return emulator->emulator(); }
    snapid::cell::TaskPose worldPose() {
        return emu().world().inspect([](const snapid::cell::VirtualCellWorld& w) { return w.tcpPose(); });
    }
    bool worldMoving() {
        return emu().world().inspect([](const snapid::cell::VirtualCellWorld& w) { return w.isMoving(); });
    }

    std::unique_ptr<EmulatorThread> emulator;
    std::unique_ptr<EmulatedWorldForceSensor> sensor;
    snapid::ur3::Ur3ConnectionSettings connection;
    snapid::ur3::Ur3CellGeometry geometry;
    std::unique_ptr<snapid::ur3::Ur3Arm> arm;
};
