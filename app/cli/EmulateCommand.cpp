// SPDX-License-Identifier: Apache-2.0
// snapid emulate: the wire-level UR3 and FT300 emulators, driven by the virtual cell, so that the
// real drivers (and `snapid devices/collect/run --cell`) can be rehearsed without hardware.
#include "Commands.h"
#include "CommandLine.h"
#include "Options.h"

#include "cell/PartDescription.h"
#include "emulators/cell/EmulatedCell.h"
#include "emulators/ft300/Ft300PtyEmulator.h"
#include "emulators/ft300/Ft300ReadingSource.h"
#include "emulators/ft300/Ft300TcpEmulator.h"

#include <QCoreApplication>
#include <QHostAddress>
#include <QSocketNotifier>
#include <QTimer>

#include <csignal>
#include <cstdio>
#include <iostream>
#include <sys/socket.h>
#include <unistd.h>

namespace snapid::cli {

using namespace snapid::emulators;

namespace {

// SIGINT/SIGTERM end the event loop through a socket pair: a signal handler may only write().
int gSignalSockets[2] = {-1, -1};

void onSignal(int) {
    const char byte = 1;
    [[maybe_unused]] const auto n = ::write(gSignalSockets[0], &byte, 1);
}

/// Runs the event loop until a signal or, with --for, the given time; returns the exit status.
int runUntilStopped(QCoreApplication& app, const CommandLine& cl) {
    if (::socketpair(AF_UNIX, SOCK_STREAM, 0, gSignalSockets) != 0) throw std::runtime_error("socketpair failed");
    QSocketNotifier notifier(gSignalSockets[1], QSocketNotifier::Read);
    QObject::connect(&notifier, &QSocketNotifier::activated, &app, [&app] { app.quit(); });
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    if (const auto seconds = cl.optionalNumber("for")) {
        if (*seconds <= 0.0) throw UsageError("option --for: must be > 0 seconds");
        QTimer::singleShot(static_cast<int>(*seconds * 1000.0), &app, [&app] { app.quit(); });
    }
    std::cout << "ready (Ctrl+C stops)" << std::endl;
    const int status = app.exec();
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    return status;
}

quint16 portOption(const CommandLine& cl, const std::string& name, int fallback) {
    const int port = cl.integer(name, fallback);
    if (port < 0 || port > 65535) throw UsageError("option --" + name + ": must be a port in 0..65535 (0: any free port)");
    return static_cast<quint16>(port);
}

QString bindOption(const CommandLine& cl) {
    const QString address = QString::fromStdString(cl.value("bind", "127.0.0.1"));
    if (QHostAddress(address).isNull()) throw UsageError("option --bind: '" + address.toStdString() + "' is not an IP address");
    if (!QHostAddress(address).isLoopback())
        std::cout << "warning: listening on " << address.toStdString()
                  << ", reachable from the network (the default is loopback only)\n";
    return address;
}

std::vector<OptionSpec> sensorFaultOptions(const std::string& prefix) {
    return {{prefix + "drop-after", "S", "sensor fault: drop the stream (close the client / hang up the pty) after S s"},
            {prefix + "latency", "MS", "sensor fault: delay every frame and reply by MS ms"},
            {prefix + "garbage-every", "N", "sensor fault: line noise before every N-th frame"},
            {prefix + "bad-crc-every", "N", "sensor fault: a wrong CRC (TCP: a bad tuple) every N-th frame"},
            {prefix + "stall-after", "S", "sensor fault: the stream goes silent after S s"},
            {prefix + "saturate", "", "sensor fault: every channel reads its full range"},
            {prefix + "faults-after", "S", "sensor fault: the saturation, bad CRCs and line noise start S s into the stream"}};
}

Ft300EmulatorFaults sensorFaultsFrom(const CommandLine& cl, const std::string& prefix) {
    Ft300EmulatorFaults f;
    f.dropAfter_s = cl.number(prefix + "drop-after", 0.0);
    f.latency_ms = cl.integer(prefix + "latency", 0);
    f.garbageEveryFrames = cl.integer(prefix + "garbage-every", 0);
    f.badCrcEveryFrames = cl.integer(prefix + "bad-crc-every", 0);
    f.stallAfter_s = cl.number(prefix + "stall-after", 0.0);
    f.saturated = cl.has(prefix + "saturate");
    f.faultsAfter_s = cl.number(prefix + "faults-after", 0.0);
    if (f.latency_ms < 0 || f.garbageEveryFrames < 0 || f.badCrcEveryFrames < 0 || f.faultsAfter_s < 0.0)
        throw UsageError("sensor fault options must not be negative");
    return f;
}

int emulateUr3(int argc, char** argv) {
    CommandLine cl("emulate ur3", "[options]",
                   "An emulated UR3 controller on this machine: RTDE (30004), the secondary interface running\n"
                   "the URScript SnapID sends (30002), the dashboard server (29999), and the FT300 as the\n"
                   "Robotiq URCap streams it (63351), all moving and reading one virtual cell. Binds to\n"
                   "127.0.0.1 unless --bind says otherwise. Runs until Ctrl+C (or --for S). Point a cell\n"
                   "description at it (resources/cells/emulated.json) to rehearse `snapid devices`,\n"
                   "`collect` and `run` without hardware.",
                   {},
                   std::vector<OptionSpec>{
                       {"bind", "ADDR", "listen on this address (default 127.0.0.1, loopback only)"},
                       {"rtde", "PORT", "RTDE port (default 30004; 0: any free port)"},
                       {"secondary", "PORT", "secondary interface port (default 30002)"},
                       {"dashboard", "PORT", "dashboard server port (default 29999)"},
                       {"urcap", "PORT", "FT300 URCap stream port (default 63351)"},
                       {"ft300-pty", "", "also the FT300 on a pseudo-terminal (Modbus RTU + binary stream); prints its path"},
                       {"e-series", "", "an e-Series controller (software 5.x, 500 Hz) instead of a CB3 (3.x, 125 Hz)"},
                       {"powered-on", "", "start powered on with brakes released (default: powered off, as a real arm)"},
                       {"part", "FILE", "the part description (default: the built-in four-hook box)"},
                       {"seed", "S", "seed of the first virtual part (default 1)"},
                       {"time-scale", "X", "simulated seconds per wall-clock second (default 1)"},
                       {"drop-after", "S", "fault: close every robot connection S s after the first RTDE client"},
                       {"latency", "MS", "fault: delay every RTDE package and dashboard reply by MS ms"},
                       {"protective-stop-after", "S", "fault: protective stop during a streamed motion, S s after the first started"},
                       {"protective-stop-above", "N", "fault: protective stop when |Fz| exceeds N newtons"},
                       {"stall-rtde-after", "S", "fault: RTDE data stops S s after a client starts streaming"},
                       {"emergency-stop-after", "S", "fault: emergency stop during a streamed motion, S s after the first started"},
                       {"for", "S", "stop after S seconds (scripts, tests)"}} +
                       sensorFaultOptions("sensor-"));
    if (!cl.parse(argc, argv, 3)) {
        std::cout << cl.help();
        return kExitOk;
    }
    EmulatedCellSettings s;
    s.robot.bindAddress = bindOption(cl);
    s.robot.rtdePort = portOption(cl, "rtde", 30004);
    s.robot.secondaryPort = portOption(cl, "secondary", 30002);
    s.robot.dashboardPort = portOption(cl, "dashboard", 29999);
    s.urcapPort = portOption(cl, "urcap", 63351);
    s.serialPty = cl.has("ft300-pty");
    if (cl.has("e-series")) {
        s.robot.controllerVersion = {5, 12, 6, 1102099};
        s.robot.polyscopeVersionReply = "URSoftware 5.12.6.1102099 (Feb 21 2023)";
        s.robot.robotModel = "UR3";
    }
    s.robot.controller.poweredOnAtStart = cl.has("powered-on");
    if (cl.has("part")) s.robot.world.part = snapid::cell::loadPartDescription(cl.value("part"));
    s.robot.world.trialSeed = cl.unsignedInteger("seed", 1);
    s.robot.world.timeScale = cl.number("time-scale", 1.0);
    if (!(s.robot.world.timeScale > 0.0 && s.robot.world.timeScale <= 20.0))
        throw UsageError("option --time-scale: must be in (0, 20]");
    s.robot.faults.dropConnectionAfter_s = cl.number("drop-after", 0.0);
    s.robot.faults.latency_ms = cl.number("latency", 0.0);
    s.robot.faults.protectiveStopAfterStreaming_s = cl.number("protective-stop-after", 0.0);
    s.robot.faults.protectiveStopAboveFz_N = cl.number("protective-stop-above", 0.0);
    s.robot.faults.stallRtdeAfter_s = cl.number("stall-rtde-after", 0.0);
    s.robot.faults.emergencyStopAfterStreaming_s = cl.number("emergency-stop-after", 0.0);
    s.sensorFaults = sensorFaultsFrom(cl, "sensor-");

    int qtArgc = 1;
    QCoreApplication app(qtArgc, argv);
    keepCNumericLocale();
    EmulatedCell cell(s);
    cell.start();
    std::cout << "snapid emulate ur3: UR3 " << (cl.has("e-series") ? "e-Series" : "CB3") << " controller "
              << s.robot.controllerVersion.text() << "\n";
    for (const QString& line : cell.endpoints()) std::cout << "  " << line.toStdString() << "\n";
    return runUntilStopped(app, cl);
}

std::array<double, 6> parseLoad(const std::string& text) {
    std::array<double, 6> w{};
    size_t start = 0;
    for (int i = 0; i < 6; ++i) {
        const size_t comma = text.find(',', start);
        if ((comma == std::string::npos) != (i == 5))
            throw UsageError("option --load: expected FX,FY,FZ,TX,TY,TZ (N, N m), got '" + text + "'");
        w[static_cast<size_t>(i)] = parseNumber(text.substr(start, comma == std::string::npos ? comma : comma - start), "load");
        start = comma + 1;
    }
    return w;
}

int emulateFt300(int argc, char** argv) {
    CommandLine cl("emulate ft300", "(--pty | --tcp PORT) [options]",
                   "An emulated Robotiq FT300 on this machine, at rest (the virtual sensor's bias, drift and\n"
                   "noise) or under a constant --load: on a pseudo-terminal (Modbus RTU registers and the\n"
                   "100 Hz binary stream; the path is printed) or as the URCap's text stream on TCP (bound to\n"
                   "127.0.0.1 unless --bind). For a sensor that feels the robot's contact, use\n"
                   "`snapid emulate ur3` (its URCap stream, and --ft300-pty). Runs until Ctrl+C (or --for S).",
                   {},
                   std::vector<OptionSpec>{
                       {"pty", "", "the serial FT300 on a pseudo-terminal"},
                       {"tcp", "PORT", "the URCap text stream on TCP PORT (0: any free port)"},
                       {"bind", "ADDR", "TCP: listen on this address (default 127.0.0.1, loopback only)"},
                       {"load", "FX,FY,FZ,TX,TY,TZ", "a constant reading (N, N m) instead of the resting sensor"},
                       {"silent", "", "pty: never answer Modbus (rehearses a wrong wiring or baud rate)"},
                       {"seed", "S", "seed of the resting sensor's noise (default 1)"},
                       {"for", "S", "stop after S seconds (scripts, tests)"}} +
                       sensorFaultOptions(""));
    if (!cl.parse(argc, argv, 3)) {
        std::cout << cl.help();
        return kExitOk;
    }
    if (cl.has("pty") == cl.has("tcp")) throw UsageError("give exactly one of --pty and --tcp PORT");
    const std::uint64_t seed = cl.unsignedInteger("seed", 1);
    const Ft300ReadingSource source = cl.has("load") ? constantFt300Source(parseLoad(cl.value("load")))
                                                     : restingFt300Source(seed);
    const Ft300EmulatorFaults faults = sensorFaultsFrom(cl, "");

    int qtArgc = 1;
    QCoreApplication app(qtArgc, argv);
    keepCNumericLocale();
    if (cl.has("pty")) {
        Ft300PtyEmulatorSettings s;
        s.faults = faults;
        s.answerModbus = !cl.has("silent");
        s.seed = seed;
        Ft300PtyEmulator emulator(s);
        emulator.setSource(source);
        if (!emulator.start()) throw std::runtime_error(emulator.errorString().toStdString());
        std::cout << "snapid emulate ft300: " << emulator.description().toStdString() << "\n"
                  << "pty " << emulator.slavePath().toStdString() << "\n";
        return runUntilStopped(app, cl);
    }
    Ft300TcpEmulatorSettings s;
    s.bindAddress = QHostAddress(bindOption(cl));
    s.port = portOption(cl, "tcp", 63351);
    s.faults = faults;
    s.seed = seed;
    Ft300TcpEmulator emulator(s);
    emulator.setSource(source);
    if (!emulator.start()) throw std::runtime_error(emulator.errorString().toStdString());
    std::cout << "snapid emulate ft300: " << emulator.description().toStdString() << "\n";
    return runUntilStopped(app, cl);
}

} // namespace

int emulateCommand(int argc, char** argv) {
    const std::string device = argc > 2 ? argv[2] : "";
    if (device == "ur3") return emulateUr3(argc, argv);
    if (device == "ft300") return emulateFt300(argc, argv);
    if (device == "--help" || device == "-h") {
        std::cout << "Usage: snapid emulate ur3|ft300 [options]\n\n"
                     "Wire-level emulators of the cell's devices, driven by the virtual cell, on this machine:\n"
                     "  ur3     the UR3 controller (RTDE, URScript, dashboard) and the FT300 it carries\n"
                     "  ft300   an FT300 alone (pseudo-terminal or URCap TCP stream)\n\n"
                     "'snapid emulate ur3 --help' and 'snapid emulate ft300 --help' list the options.\n";
        return kExitOk;
    }
    throw UsageError(device.empty() ? "which device? 'snapid emulate ur3' or 'snapid emulate ft300'"
                                    : "unknown device '" + device + "' (ur3 or ft300)");
}

} // namespace snapid::cli
