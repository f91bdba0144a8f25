// SPDX-License-Identifier: Apache-2.0
// UR dashboard server protocol: one ASCII line per command and per reply (docs/protocols.md §3).
#include "protocol/ur/DashboardProtocol.h"

#include <array>
#include <cctype>

namespace snapid::protocol {
namespace {

struct CommandInfo {
    DashboardCommand command;
    std::string_view text;
    std::string_view successReply;  // empty: a query whose reply carries a value
};

constexpr std::array<CommandInfo, 14> kCommands{{
    {DashboardCommand::PowerOn, "power on", "Powering on"},
    {DashboardCommand::PowerOff, "power off", "Powering off"},
    {DashboardCommand::BrakeRelease, "brake release", "Brake releasing"},
    {DashboardCommand::Play, "play", "Starting program"},
    {DashboardCommand::Stop, "stop", "Stopped"},
    {DashboardCommand::RobotMode, "robotmode", ""},
    {DashboardCommand::SafetyMode, "safetymode", ""},
    {DashboardCommand::SafetyStatus, "safetystatus", ""},
    {DashboardCommand::ProgramState, "programState", ""},
    {DashboardCommand::ClosePopup, "close popup", "closing popup"},
    {DashboardCommand::CloseSafetyPopup, "close safety popup", "closing safety popup"},
    {DashboardCommand::UnlockProtectiveStop, "unlock protective stop", "Protective stop releasing"},
    {DashboardCommand::PolyscopeVersion, "PolyscopeVersion", ""},
    {DashboardCommand::GetRobotModel, "get robot model", ""},
}};

const CommandInfo& infoOf(DashboardCommand command) {
    for (const CommandInfo& info : kCommands)
        if (info.command == command) return info;
    throw DashboardReplyError("dashboard: unknown command");
}

std::string_view trimmed(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
    return s;
}

bool equalsIgnoringCase(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(a[i])) !=
            std::tolower(static_cast<unsigned char>(b[i])))
            return false;
    return true;
}

bool startsWithIgnoringCase(std::string_view s, std::string_view prefix) {
    return s.size() >= prefix.size() && equalsIgnoringCase(s.substr(0, prefix.size()), prefix);
}

[[noreturn]] void unexpected(std::string_view command, std::string_view line, std::string_view expected) {
    throw DashboardReplyError("dashboard '" + std::string(command) + "': unexpected reply \"" +
                              std::string(line) + "\" (expected " + std::string(expected) + ")");
}

// "<Prefix>: <VALUE>" -> VALUE, upper-cased for the enum lookup.
std::string valueAfterPrefix(std::string_view command, std::string_view line, std::string_view prefix) {
    const std::string_view reply = trimmed(line);
    if (!startsWithIgnoringCase(reply, prefix))
        unexpected(command, reply, "\"" + std::string(prefix) + " <MODE>\"");
    std::string value(trimmed(reply.substr(prefix.size())));
    for (char& c : value) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return value;
}

UrSafetyMode parseSafety(std::string_view command, std::string_view line, std::string_view prefix) {
    const std::string value = valueAfterPrefix(command, line, prefix);
    if (const auto mode = urSafetyModeFromName(value)) return *mode;
    unexpected(command, trimmed(line), "a safety mode such as NORMAL or PROTECTIVE_STOP");
}

} // namespace

std::string_view dashboardCommandText(DashboardCommand command) { return infoOf(command).text; }

std::string dashboardRequestLine(DashboardCommand command) {
    return std::string(dashboardCommandText(command)) + '\n';
}

std::optional<DashboardCommand> parseDashboardRequestLine(std::string_view line) {
    const std::string_view text = trimmed(line);
    for (const CommandInfo& info : kCommands)
        if (equalsIgnoringCase(text, info.text)) return info.command;
    return std::nullopt;
}

bool isDashboardGreeting(std::string_view line) {
    return startsWithIgnoringCase(trimmed(line), "Connected: Universal Robots Dashboard Server");
}

std::string_view dashboardSuccessReply(DashboardCommand command) { return infoOf(command).successReply; }

bool isDashboardActionCommand(DashboardCommand command) { return !infoOf(command).successReply.empty(); }

DashboardActionReply parseDashboardActionReply(DashboardCommand command, std::string_view line) {
    const CommandInfo& info = infoOf(command);
    if (info.successReply.empty())
        throw DashboardReplyError("dashboard '" + std::string(info.text) +
                                  "' is a query, not an action command");
    const std::string_view reply = trimmed(line);
    if (equalsIgnoringCase(reply, info.successReply)) return {true, std::string(reply)};
    // "Failed to execute: play" is the documented refusal (docs/protocols.md §3); other commands
    // may answer the same way on newer controllers, so it is accepted for all of them.
    if (startsWithIgnoringCase(reply, "Failed to execute")) return {false, std::string(reply)};
    unexpected(info.text, reply, "\"" + std::string(info.successReply) + "\" or \"Failed to execute: " +
                                     std::string(info.text) + "\"");
}

UrRobotMode parseRobotModeReply(std::string_view line) {
    const std::string value = valueAfterPrefix("robotmode", line, "Robotmode:");
    if (const auto mode = urRobotModeFromName(value)) return *mode;
    unexpected("robotmode", trimmed(line), "a robot mode such as POWER_OFF, IDLE or RUNNING");
}

UrSafetyMode parseSafetyModeReply(std::string_view line) {
    return parseSafety("safetymode", line, "Safetymode:");
}

UrSafetyMode parseSafetyStatusReply(std::string_view line) {
    return parseSafety("safetystatus", line, "Safetystatus:");
}

DashboardProgramState parseProgramStateReply(std::string_view line) {
    const std::string_view reply = trimmed(line);
    const std::size_t space = reply.find(' ');
    const std::string_view word = reply.substr(0, space);
    DashboardProgramState state;
    if (equalsIgnoringCase(word, "STOPPED")) state.state = DashboardProgramRunState::Stopped;
    else if (equalsIgnoringCase(word, "PLAYING")) state.state = DashboardProgramRunState::Playing;
    else if (equalsIgnoringCase(word, "PAUSED")) state.state = DashboardProgramRunState::Paused;
    else unexpected("programState", reply, "\"STOPPED|PLAYING|PAUSED <program>\"");
    if (space != std::string_view::npos) state.programName = std::string(trimmed(reply.substr(space)));
    return state;
}

std::string parsePolyscopeVersionReply(std::string_view line) {
    // URCL takes the text between the first space and " (" (docs/protocols.md §3, inferred format).
    const std::string_view reply = trimmed(line);
    const std::size_t space = reply.find(' ');
    if (!startsWithIgnoringCase(reply, "URSoftware") || space == std::string_view::npos)
        unexpected("PolyscopeVersion", reply, "\"URSoftware <version> (<date>)\"");
    std::string_view version = reply.substr(space + 1);
    if (const std::size_t paren = version.find(" ("); paren != std::string_view::npos)
        version = version.substr(0, paren);
    version = trimmed(version);
    if (version.empty() || !std::isdigit(static_cast<unsigned char>(version.front())))
        unexpected("PolyscopeVersion", reply, "\"URSoftware <version> (<date>)\"");
    return std::string(version);
}

std::string parseRobotModelReply(std::string_view line) {
    const std::string_view reply = trimmed(line);
    if (reply.size() < 3 || !startsWithIgnoringCase(reply, "UR") ||
        !std::isdigit(static_cast<unsigned char>(reply[2])) ||
        reply.find(' ') != std::string_view::npos)
        unexpected("get robot model", reply, "a model such as \"UR3\"");
    return std::string(reply);
}

std::string formatRobotModeReply(UrRobotMode mode) {
    return "Robotmode: " + std::string(urRobotModeName(mode));
}
std::string formatSafetyModeReply(UrSafetyMode mode) {
    return "Safetymode: " + std::string(urSafetyModeName(mode));
}
std::string formatSafetyStatusReply(UrSafetyMode mode) {
    return "Safetystatus: " + std::string(urSafetyModeName(mode));
}
std::string formatProgramStateReply(const DashboardProgramState& state) {
    std::string word = state.state == DashboardProgramRunState::Stopped   ? "STOPPED"
                       : state.state == DashboardProgramRunState::Playing ? "PLAYING"
                                                                          : "PAUSED";
    return state.programName.empty() ? word : word + ' ' + state.programName;
}

} // namespace snapid::protocol
