// SPDX-License-Identifier: Apache-2.0
// URScript generation (docs/protocols.md §2.2, §4): programs start with `def name():` in column 1,
// indent every body line and close with `end`; units are m, rad, s.
#include "protocol/ur/UrScriptProgram.h"

#include <charconv>
#include <stdexcept>

namespace snapid::protocol {
namespace {

void requireProgramName(std::string_view name) {
    auto isStart = [](char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; };
    auto isBody = [&](char c) { return isStart(c) || (c >= '0' && c <= '9'); };
    bool ok = !name.empty() && isStart(name[0]);
    for (char c : name) ok = ok && isBody(c);
    if (!ok)
        throw std::invalid_argument("URScript program name '" + std::string(name) +
                                    "' must match ^[A-Za-z_][A-Za-z0-9_]*$");
}

void requirePositive(double value, std::string_view what) {
    if (!(value > 0.0))
        throw std::invalid_argument("URScript streaming program: " + std::string(what) + " = " +
                                    std::to_string(value) + " must be positive");
}

// Header comment lines, each prefixed "  # "; newlines in `purpose` start new comment lines.
std::string headerComment(std::string_view purpose) {
    std::string out;
    std::size_t start = 0;
    while (start <= purpose.size()) {
        const std::size_t end = purpose.find('\n', start);
        const std::string_view line = purpose.substr(start, end == std::string_view::npos ? purpose.npos : end - start);
        out += "  # " + std::string(line) + '\n';
        if (end == std::string_view::npos) break;
        start = end + 1;
    }
    return out;
}

std::string poseLiteral(const UrScriptPose& p) {
    return "p[" + urScriptNumber(p.x_m) + ", " + urScriptNumber(p.y_m) + ", " + urScriptNumber(p.z_m) +
           ", " + urScriptNumber(p.rx_rad) + ", " + urScriptNumber(p.ry_rad) + ", " +
           urScriptNumber(p.rz_rad) + "]";
}

std::string intRegister(int r) { return std::to_string(r); }

} // namespace

std::string urScriptNumber(double value) {
    char buffer[64];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
    std::string text(buffer, end);
    if (text.find_first_of(".en") == std::string::npos) text += ".0";
    return text;
}

std::string makeLinearMoveProgram(std::string_view programName, std::string_view purpose,
                                  const std::vector<UrScriptPose>& waypoints,
                                  const UrLinearMotion& motion) {
    requireProgramName(programName);
    if (waypoints.empty()) throw std::invalid_argument("URScript movel program: no waypoint");
    std::string s = "def " + std::string(programName) + "():\n" + headerComment(purpose);
    for (const UrScriptPose& p : waypoints)
        s += "  movel(" + poseLiteral(p) + ", a=" + urScriptNumber(motion.acceleration_m_s2) +
             ", v=" + urScriptNumber(motion.speed_m_s) + ", r=" + urScriptNumber(motion.blendRadius_m) +
             ")\n";
    return s + "end\n";
}

std::string makeJointMoveProgram(std::string_view programName, std::string_view purpose,
                                 const std::vector<std::array<double, 6>>& jointTargets_rad,
                                 const UrJointMotion& motion) {
    requireProgramName(programName);
    if (jointTargets_rad.empty()) throw std::invalid_argument("URScript movej program: no target");
    std::string s = "def " + std::string(programName) + "():\n" + headerComment(purpose);
    for (const auto& q : jointTargets_rad) {
        s += "  movej([";
        for (std::size_t i = 0; i < q.size(); ++i) s += (i ? ", " : "") + urScriptNumber(q[i]);
        s += "], a=" + urScriptNumber(motion.acceleration_rad_s2) + ", v=" +
             urScriptNumber(motion.speed_rad_s) + ", r=" + urScriptNumber(motion.blendRadius_m) + ")\n";
    }
    return s + "end\n";
}

std::string makeStreamingProgram(const UrStreamingProgramSettings& st) {
    requireProgramName(st.programName);
    for (int r : {st.heartbeatIntRegister, st.commandIntRegister, st.statusOutputIntRegister})
        if (r < 0 || r > 47)
            throw std::invalid_argument("URScript streaming program: int register " +
                                        std::to_string(r) + " is outside 0..47");
    if (st.heartbeatIntRegister == st.commandIntRegister)
        throw std::invalid_argument("URScript streaming program: heartbeat and command share register " +
                                    std::to_string(st.heartbeatIntRegister));
    if (st.firstDoubleRegister < 0 || st.firstDoubleRegister + 5 > 47)
        throw std::invalid_argument("URScript streaming program: double registers " +
                                    std::to_string(st.firstDoubleRegister) + "..+5 are outside 0..47");
    requirePositive(st.watchdog_s, "watchdog_s");
    requirePositive(st.cycle_s, "cycle_s");
    requirePositive(st.acceleration_m_s2, "acceleration_m_s2");
    requirePositive(st.speed_m_s, "speed_m_s");
    requirePositive(st.stopDeceleration_m_s2, "stopDeceleration_m_s2");
    if (st.watchdog_s < st.cycle_s)
        throw std::invalid_argument("URScript streaming program: watchdog " + urScriptNumber(st.watchdog_s) +
                                    " s is shorter than one cycle " + urScriptNumber(st.cycle_s) + " s");

    // URScript has no wall clock, so staleness is counted in loop cycles: every pass of the loop
    // blocks for exactly one cycle (speedl/movel with t = cycle), hence stale_s grows by cycle_s
    // per pass without a fresh heartbeat. The arm is stopped with stopl and the program ends, so
    // motion never resumes without the host sending a new program (issue 4, safety envelope).
    const std::string hb = intRegister(st.heartbeatIntRegister);
    const std::string cmd = intRegister(st.commandIntRegister);
    const std::string status = intRegister(st.statusOutputIntRegister);
    std::string reg[6];
    for (int i = 0; i < 6; ++i)
        reg[i] = "read_input_float_register(" + std::to_string(st.firstDoubleRegister + i) + ")";
    const std::string six = reg[0] + ", " + reg[1] + ", " + reg[2] + ", " + reg[3] + ", " + reg[4] + ", " + reg[5];
    const std::string stop = "      stopl(" + urScriptNumber(st.stopDeceleration_m_s2) + ")\n";

    std::string s = "def " + st.programName + "():\n" + headerComment(st.purpose);
    s += "  # Mode: " + std::string(st.mode == UrStreamingMode::Speeds ? "speeds (speedl)" : "targets (movel)") +
         "; inputs: heartbeat int " + hb + ", command int " + cmd + " (0 run, 1 finish), doubles " +
         std::to_string(st.firstDoubleRegister) + ".." + std::to_string(st.firstDoubleRegister + 5) + "\n";
    s += "  # Watchdog: stopl and end when the heartbeat has not changed for " + urScriptNumber(st.watchdog_s) +
         " s; status in output int " + status + " (1 running, 2 watchdog stop, 3 finished)\n";
    s += "  write_output_integer_register(" + status + ", 1)\n";
    s += "  last_beat = read_input_integer_register(" + hb + ")\n";
    s += "  stale_s = 0.0\n";
    s += "  running = True\n";
    s += "  while running:\n";
    s += "    beat = read_input_integer_register(" + hb + ")\n";
    s += "    if beat != last_beat:\n";
    s += "      last_beat = beat\n";
    s += "      stale_s = 0.0\n";
    s += "    else:\n";
    s += "      stale_s = stale_s + " + urScriptNumber(st.cycle_s) + "\n";
    s += "    end\n";
    s += "    if stale_s > " + urScriptNumber(st.watchdog_s) + ":\n";
    s += stop;
    s += "      write_output_integer_register(" + status + ", 2)\n";
    s += "      running = False\n";
    s += "    elif read_input_integer_register(" + cmd + ") == " + std::to_string(kUrStreamingCommandFinish) + ":\n";
    s += stop;
    s += "      write_output_integer_register(" + status + ", 3)\n";
    s += "      running = False\n";
    s += "    else:\n";
    if (st.mode == UrStreamingMode::Speeds)
        s += "      speedl([" + six + "], " + urScriptNumber(st.acceleration_m_s2) + ", " +
             urScriptNumber(st.cycle_s) + ")\n";
    else
        s += "      movel(p[" + six + "], a=" + urScriptNumber(st.acceleration_m_s2) + ", v=" +
             urScriptNumber(st.speed_m_s) + ", t=" + urScriptNumber(st.cycle_s) + ")\n";
    s += "    end\n";
    s += "  end\n";
    s += "end\n";
    return s;
}

std::vector<std::string> streamingInputRecipeNames(const UrStreamingProgramSettings& st) {
    std::vector<std::string> names{"input_int_register_" + std::to_string(st.heartbeatIntRegister),
                                   "input_int_register_" + std::to_string(st.commandIntRegister)};
    for (int i = 0; i < 6; ++i)
        names.push_back("input_double_register_" + std::to_string(st.firstDoubleRegister + i));
    return names;
}

std::string streamingStatusOutputName(const UrStreamingProgramSettings& st) {
    return "output_int_register_" + std::to_string(st.statusOutputIntRegister);
}

} // namespace snapid::protocol
