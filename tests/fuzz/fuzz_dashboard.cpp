// SPDX-License-Identifier: Apache-2.0
// The dashboard protocol (docs/protocols.md §3): each input line parsed as the emulator parses a
// request and as the client parses each command's reply. Refusals are DashboardReplyError.
#include "FuzzSupport.h"

#include "protocol/ur/DashboardProtocol.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace snapid::protocol;
    std::string_view rest = snapid::fuzz::text(data, size);
    while (!rest.empty()) {
        const auto end = rest.find('\n');
        const std::string_view line = rest.substr(0, end);
        rest = end == std::string_view::npos ? std::string_view() : rest.substr(end + 1);

        if (const auto command = parseDashboardRequestLine(line))
            if (!parseDashboardRequestLine(dashboardRequestLine(*command))) std::abort();
        (void)isDashboardGreeting(line);
        for (int c = 0; c <= static_cast<int>(DashboardCommand::GetRobotModel); ++c) {
            const auto command = static_cast<DashboardCommand>(c);
            try {
                if (isDashboardActionCommand(command)) (void)parseDashboardActionReply(command, line);
            } catch (const DashboardReplyError&) {
            }
        }
        try { (void)parseRobotModeReply(line); } catch (const DashboardReplyError&) {}
        try { (void)parseSafetyModeReply(line); } catch (const DashboardReplyError&) {}
        try { (void)parseSafetyStatusReply(line); } catch (const DashboardReplyError&) {}
        try {
            const DashboardProgramState state = parseProgramStateReply(line);
            if (parseProgramStateReply(formatProgramStateReply(state)).state != state.state) std::abort();
        } catch (const DashboardReplyError&) {}
        try { (void)parsePolyscopeVersionReply(line); } catch (const DashboardReplyError&) {}
        try { (void)parseRobotModelReply(line); } catch (const DashboardReplyError&) {}
    }
    return 0;
}
