// SPDX-License-Identifier: Apache-2.0
// The UR3 emulator's dashboard server side (docs/protocols.md §3): each input line is a request the
// server answers (DashboardServer::reply, the emulator-only `snapid ...` commands included) on the
// emulated controller, which then runs 10 controller cycles (power-on and brake-release take 25).
// Lines from `def ...` to `end` are a program, started as the secondary server starts it, so
// `play` and `stop` have something to act on. Every reply is one line; `quit` ends the session.
#include "FuzzSupport.h"

#include "emulators/ur3/DashboardServer.h"
#include "emulators/ur3/EmulatedUrController.h"
#include "emulators/ur3/EmulatedWorld.h"

#include <QCoreApplication>

#include <cstdlib>
#include <string>

namespace {

using namespace snapid::emulators;

constexpr int kCyclesPerLine = 10;

void quiet(QtMsgType, const QMessageLogContext&, const QString&) {}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    qInstallMessageHandler(quiet);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    EmulatedWorld world;
    EmulatedUrController controller(world, EmulatedUrControllerSettings{}, Ur3FaultInjection{});
    DashboardServer server(controller, DashboardServerSettings{});
    std::string_view rest = snapid::fuzz::text(data, size);
    std::string program;
    while (!rest.empty()) {
        const auto end = rest.find('\n');
        const std::string line(rest.substr(0, end == std::string_view::npos ? rest.size() : end + 1));
        rest = end == std::string_view::npos ? std::string_view() : rest.substr(end + 1);

        if (!program.empty() || line.rfind("def ", 0) == 0) {
            program += line;
            if (line.rfind("end", 0) == 0 && line.find_first_not_of("end\r\n") == std::string::npos) {
                (void)controller.startProgram(program);
                program.clear();
            }
            continue;
        }
        bool close = false;
        const std::string answer = server.reply(line, close);
        if (answer.empty() || answer.find('\n') != std::string::npos) std::abort();
        if (close) break;
        world.stepCycles(kCyclesPerLine);
    }
    return 0;
}
