// SPDX-License-Identifier: Apache-2.0
// snapid devices: connect to a described cell and say what is there (robot, software, modes,
// sensor, one zeroed wrench), or exactly why not.
#include "Commands.h"
#include "CommandLine.h"

#include "cellconfig/CellConnection.h"

#include <QCoreApplication>

#include <iostream>

namespace snapid::cli {

int devicesCommand(int argc, char** argv) {
    CommandLine cl("devices", "--cell FILE|virtual [options]",
                   "Connects to the cell's robot and sensor and prints the robot model, software version,\n"
                   "robot, safety and program modes, the sensor's identity and one zeroed wrench. Nothing\n"
                   "moves. A failure says which device and why (host unreachable, port busy, not a UR\n"
                   "controller, no reply from the FT300, ...) and exits with status 1.",
                   {},
                   {{"cell", "FILE", "the cell description (resources/cells/*.json), or virtual (default)"},
                    {"power-on", "", "also power the arm on and release its brakes (an explicit user action)"}});
    if (!cl.parse(argc, argv, 2)) {
        std::cout << cl.help();
        return kExitOk;
    }
    int qtArgc = 1;
    QCoreApplication app(qtArgc, argv);
    keepCNumericLocale();
    const snapid::cell::CellDescription cell = snapid::cell::cellDescriptionFromArgument(cl.value("cell", "virtual"));
    snapid::cell::CellConnectOptions options;
    options.powerOn = cl.has("power-on");
    const auto connection = snapid::cell::connectCell(cell, options);
    std::cout << "cell: " << cell.name << " (" << snapid::cell::cellKindKey(cell.kind) << ")\n";
    for (const std::string& line : connection->describe()) std::cout << "  " << line << "\n";
    std::cout << "  safety: abort at " << cell.safety.abortForce_N << " N / " << cell.safety.abortTorque_Nm
              << " N m, insertion <= " << cell.safety.maxInsertionSpeed_mm_s << " mm/s, watchdog "
              << cell.safety.watchdogTimeout_ms << " ms\n";
    return kExitOk;
}

} // namespace snapid::cli
