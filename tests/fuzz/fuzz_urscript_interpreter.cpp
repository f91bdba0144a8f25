// SPDX-License-Identifier: Apache-2.0
// The URScript interpreter (the UR3 emulator's program runner) on the emulated controller and
// world: each input is a program sent as the secondary server sends it (startProgram), then run
// for at most kCycles controller cycles (2 s of world time), the heartbeat register advancing as a
// client's would. A program may run forever in world time (a streaming loop does); within one
// cycle the interpreter's own statement budget must end it. Refusals name a line; a runtime error
// ends the program with a message; anything else (a crash, a sanitizer report, a hang) is a finding.
#include "FuzzSupport.h"

#include "emulators/ur3/EmulatedUrController.h"
#include "emulators/ur3/EmulatedWorld.h"

#include <QCoreApplication>
#include <QString>

#include <cstdlib>
#include <memory>
#include <string>

namespace {

using namespace snapid::emulators;

constexpr int kCycles = 250;
constexpr int kHeartbeatRegister = 24; // the streaming program's heartbeat input (UrScriptProgram.h)

void quiet(QtMsgType, const QMessageLogContext&, const QString&) {}

bool namesALine(const std::string& message) { return message.rfind("line ", 0) == 0; }

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    qInstallMessageHandler(quiet); // the emulator logs every refusal and stopl
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    EmulatedWorld world;
    EmulatedUrControllerSettings settings;
    settings.poweredOnAtStart = true;
    EmulatedUrController controller(world, settings, Ur3FaultInjection{});
    QString endReason;
    bool ended = false;
    QObject::connect(&controller.interpreter(), &UrScriptInterpreter::programEnded,
                     [&](const QString&, const QString& reason) { ended = true; endReason = reason; });

    const std::string refusal = controller.startProgram(std::string(snapid::fuzz::text(data, size)));
    if (!refusal.empty()) {
        if (!namesALine(refusal)) std::abort();
        return 0;
    }
    for (int c = 0; c < kCycles && controller.interpreter().isRunning(); ++c) {
        controller.registers().setInputInt(kHeartbeatRegister, c, world.time_s());
        world.stepCycles(1);
    }
    // A runtime error names the program and a line.
    if (ended && endReason.startsWith(QStringLiteral("URScript runtime error")) && !endReason.contains(QStringLiteral(", line ")))
        std::abort();
    return 0;
}
