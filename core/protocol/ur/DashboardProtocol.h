// SPDX-License-Identifier: Apache-2.0
// UR dashboard server protocol (port 29999): the request lines SnapID sends and typed replies.
#pragma once

#include "protocol/ur/UrRobotMode.h"
#include "protocol/ur/UrRuntimeState.h"
#include "protocol/ur/UrSafetyMode.h"

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace snapid::protocol {

/// A dashboard reply that is neither the documented success nor the documented failure; the
/// message names the command, quotes the reply and says what was expected.
class DashboardReplyError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// The dashboard commands SnapID sends (docs/protocols.md §3).
enum class DashboardCommand {
    PowerOn,
    PowerOff,
    BrakeRelease,
    Play,
    Stop,
    RobotMode,
    SafetyMode,
    SafetyStatus,
    ProgramState,
    ClosePopup,
    CloseSafetyPopup,
    UnlockProtectiveStop,  ///< only on an explicit user action, never automatically
    PolyscopeVersion,
    GetRobotModel,
};

/// The command text ("power on", "programState").
std::string_view dashboardCommandText(DashboardCommand command);
/// The request line: command text + '\n'.
std::string dashboardRequestLine(DashboardCommand command);
/// Server side: the command of a received line (trailing "\r\n" ignored), nullopt if unknown.
std::optional<DashboardCommand> parseDashboardRequestLine(std::string_view line);

/// The greeting the server sends on connect.
inline constexpr std::string_view kDashboardGreeting = "Connected: Universal Robots Dashboard Server";
bool isDashboardGreeting(std::string_view line);

/// The success reply of an action command ("Powering on"), empty for query commands.
std::string_view dashboardSuccessReply(DashboardCommand command);
/// True for commands whose reply is a success/failure acknowledgement rather than a value.
bool isDashboardActionCommand(DashboardCommand command);

/// Reply to an action command: succeeded, or the documented "Failed to execute: <cmd>".
struct DashboardActionReply {
    bool succeeded = false;
    std::string replyLine;
};

/// Replies are compared ignoring case and trailing whitespace (controller versions differ in
/// capitalisation). Throws DashboardReplyError for any other reply or a query command.
DashboardActionReply parseDashboardActionReply(DashboardCommand command, std::string_view line);

/// "Robotmode: RUNNING" -> Running.
UrRobotMode parseRobotModeReply(std::string_view line);
/// "Safetymode: PROTECTIVE_STOP" -> ProtectiveStop.
UrSafetyMode parseSafetyModeReply(std::string_view line);
/// "Safetystatus: NORMAL" -> Normal.
UrSafetyMode parseSafetyStatusReply(std::string_view line);

enum class DashboardProgramRunState { Stopped, Playing, Paused };

struct DashboardProgramState {
    DashboardProgramRunState state = DashboardProgramRunState::Stopped;
    std::string programName;  ///< may be empty ("STOPPED" with nothing loaded)
};

/// "PLAYING snapid_insert.urp" -> {Playing, "snapid_insert.urp"}.
DashboardProgramState parseProgramStateReply(std::string_view line);
/// "URSoftware 3.15.7.106331 (Mar 03 2023)" -> "3.15.7.106331".
std::string parsePolyscopeVersionReply(std::string_view line);
/// "UR3" (also "UR3e"); throws unless the reply starts with "UR" and a digit.
std::string parseRobotModelReply(std::string_view line);

/// Server side: reply lines (without '\n') for the query commands.
std::string formatRobotModeReply(UrRobotMode mode);
std::string formatSafetyModeReply(UrSafetyMode mode);
std::string formatSafetyStatusReply(UrSafetyMode mode);
std::string formatProgramStateReply(const DashboardProgramState& state);

} // namespace snapid::protocol
