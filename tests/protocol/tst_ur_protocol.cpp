// SPDX-License-Identifier: Apache-2.0
// UR wire protocols: RTDE packages and framing, dashboard replies, generated URScript and its parser.
#include "protocol/ur/DashboardProtocol.h"
#include "protocol/ur/RtdeProtocol.h"
#include "protocol/ur/UrScriptProgram.h"
#include "protocol/ur/UrScriptSubset.h"

#include <QTest>

#include <fstream>
#include <iterator>
#include <string>

using namespace snapid::protocol;

namespace {
RtdeBytes bytes(std::initializer_list<int> list) {
    RtdeBytes out;
    for (int b : list) out.push_back(static_cast<std::uint8_t>(b));
    return out;
}
void appendAscii(RtdeBytes& out, std::string_view s) { out.insert(out.end(), s.begin(), s.end()); }

template <typename F>
std::string errorOf(F&& f) {
    try {
        f();
    } catch (const std::exception& e) {
        return e.what();
    }
    return {};
}

// Statements of `body` (recursively) calling `function`.
int countCalls(const std::vector<UrScriptStatement>& body, std::string_view function) {
    int n = 0;
    for (const UrScriptStatement& s : body) {
        if (s.kind == UrScriptStatement::Kind::Call && s.expression.name == function) ++n;
        n += countCalls(s.body, function) + countCalls(s.elseBody, function);
        for (const UrScriptBranch& b : s.branches) n += countCalls(b.body, function);
    }
    return n;
}
} // namespace

class TestUrProtocol : public QObject {
    Q_OBJECT
private slots:
    // Hand-computed from docs/protocols.md §1.1-1.3: size (incl. header) big-endian, type letter,
    // payload.
    void rtdeRequestsAreByteExact() {
        QCOMPARE(encodeRequestProtocolVersion(2), bytes({0x00, 0x05, 'V', 0x00, 0x02}));
        QCOMPARE(encodeGetUrControlVersionRequest(), bytes({0x00, 0x03, 'v'}));
        QCOMPARE(encodeStartRequest(), bytes({0x00, 0x03, 'S'}));
        QCOMPARE(encodePauseRequest(), bytes({0x00, 0x03, 'P'}));
        // 125.0 = 0x405F400000000000; 3 + 8 + 9 = 20 bytes.
        RtdeBytes outputsV2 = bytes({0x00, 0x14, 'O', 0x40, 0x5F, 0x40, 0, 0, 0, 0, 0});
        appendAscii(outputsV2, "timestamp");
        QCOMPARE(encodeSetupOutputsRequest(2, 125.0, {"timestamp"}), outputsV2);
        RtdeBytes outputsV1 = bytes({0x00, 0x0C, 'O'});
        appendAscii(outputsV1, "timestamp");
        QCOMPARE(encodeSetupOutputsRequest(1, 125.0, {"timestamp"}), outputsV1);
        RtdeBytes inputs = bytes({0x00, 0x31, 'I'});  // 3 + 21 + 1 + 24 = 49
        appendAscii(inputs, "input_int_register_24,input_double_register_24");
        QCOMPARE(encodeSetupInputsRequest({"input_int_register_24", "input_double_register_24"}), inputs);
        // v2 text message "hi" from "me" at WARNING: 3 + 1 + 2 + 1 + 2 + 1 = 10 bytes.
        QCOMPARE(encodeTextMessage(2, {"hi", "me", RtdeMessageLevel::Warning}),
                 bytes({0x00, 0x0A, 'M', 2, 'h', 'i', 2, 'm', 'e', 2}));
        QCOMPARE(encodeTextMessage(1, {"hi", "", RtdeMessageLevel::Error}),
                 bytes({0x00, 0x06, 'M', 1, 'h', 'i'}));
        // Input data: recipe 1, INT32 -2, DOUBLE 0.5 (0x3FE0000000000000): 3 + 1 + 4 + 8 = 16.
        const RtdeRecipe recipe{1, {"input_int_register_24", "input_double_register_24"},
                                {RtdeType::Int32, RtdeType::Double}};
        QCOMPARE(encodeDataPackage(2, RtdeDataDirection::ClientToRobot, recipe, {std::int32_t{-2}, 0.5}),
                 bytes({0x00, 0x10, 'U', 1, 0xFF, 0xFF, 0xFF, 0xFE, 0x3F, 0xE0, 0, 0, 0, 0, 0, 0}));
        // v1 output data carries no recipe id.
        QCOMPARE(encodeDataPackage(1, RtdeDataDirection::RobotToClient, recipe, {std::int32_t{1}, 0.0}),
                 bytes({0x00, 0x0F, 'U', 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0}));
    }
    void rtdeRepliesDecode() {
        // 3.15.7.106331: 106331 = 0x00019F5B.
        const RtdeBytes version = bytes({0x00, 0x13, 'v', 0, 0, 0, 3, 0, 0, 0, 15, 0, 0, 0, 7, 0, 1, 0x9F, 0x5B});
        const UrControlVersion v = decodeUrControlVersionReply(decodeRtdePackage(version));
        QCOMPARE(v, (UrControlVersion{3, 15, 7, 106331}));
        QCOMPARE(v.text(), std::string("3.15.7.106331"));
        QCOMPARE(v.maxOutputFrequency_Hz(), 125.0);
        QCOMPARE((UrControlVersion{5, 11, 0, 0}).maxOutputFrequency_Hz(), 500.0);
        QCOMPARE(encodeUrControlVersionReply(v), version);
        QVERIFY(decodeAcceptedReply(decodeRtdePackage(bytes({0, 4, 'V', 1})), RtdePackageType::RequestProtocolVersion));
        QVERIFY(!decodeAcceptedReply(decodeRtdePackage(bytes({0, 4, 'S', 0})), RtdePackageType::Start));
        QVERIFY(errorOf([] { decodeAcceptedReply(decodeRtdePackage(bytes({0, 4, 'S', 1})), RtdePackageType::Pause); })
                    .find("RTDE_CONTROL_PACKAGE_PAUSE") != std::string::npos);
        QCOMPARE(rtdeFallbackProtocolVersion(2), std::optional<std::uint16_t>(1));
        QCOMPARE(rtdeFallbackProtocolVersion(1), std::optional<std::uint16_t>());
        QCOMPARE(decodeRequestProtocolVersion(decodeRtdePackage(encodeRequestProtocolVersion(2))), std::uint16_t{2});
        const RtdeOutputSetupRequest request =
            decodeSetupOutputsRequest(decodeRtdePackage(encodeSetupOutputsRequest(2, 500.0, {"timestamp", "actual_q"})), 2);
        QCOMPARE(request.frequency_Hz, 500.0);
        QCOMPARE(request.names, (std::vector<std::string>{"timestamp", "actual_q"}));
        QCOMPARE(decodeSetupInputsRequest(decodeRtdePackage(encodeSetupInputsRequest({"a", "b"}))),
                 (std::vector<std::string>{"a", "b"}));
    }
    void outputRecipeReplyBuildsTheRecipe() {
        RtdeBytes wire = bytes({0x00, 0x19, 'O', 7});
        appendAscii(wire, "DOUBLE,VECTOR6D,INT32");  // 3 + 1 + 21 = 25
        const RtdeSetupReply reply = decodeSetupReply(decodeRtdePackage(wire), RtdePackageType::SetupOutputs, 2);
        QCOMPARE(reply.recipeId, std::uint8_t{7});
        QCOMPARE(encodeSetupReply(RtdePackageType::SetupOutputs, 2, reply), wire);
        const std::vector<std::string> names{"timestamp", "actual_TCP_pose", "robot_mode"};
        const RtdeRecipeSetupResult result = interpretSetupReply(RtdePackageType::SetupOutputs, names, reply);
        QVERIFY(result.ok());
        QCOMPARE(result.recipe->id, std::uint8_t{7});
        QCOMPARE(result.recipe->types, (std::vector<RtdeType>{RtdeType::Double, RtdeType::Vector6d, RtdeType::Int32}));
        QCOMPARE(result.recipe->indexOf("robot_mode"), std::optional<std::size_t>(2));
        QCOMPARE(result.recipe->valueBytes(), std::size_t{60});
        QVERIFY(result.errorText().empty());
        // v1 output replies have no recipe id: the first byte is a type letter.
        RtdeBytes v1 = bytes({0x00, 0x09, 'O'});
        appendAscii(v1, "DOUBLE");
        const RtdeSetupReply replyV1 = decodeSetupReply(decodeRtdePackage(v1), RtdePackageType::SetupOutputs, 1);
        QCOMPARE(replyV1.typeNames, std::vector<std::string>{"DOUBLE"});
    }
    void notFoundAndInUseAreRefusalsNotCrashes() {
        const std::vector<std::string> names{"input_int_register_24", "input_double_register_99",
                                             "input_double_register_24"};
        const RtdeRecipeSetupResult r = interpretSetupReply(
            RtdePackageType::SetupInputs, names, {0, {"IN_USE", "NOT_FOUND", "DOUBLE"}});
        QVERIFY(!r.ok());
        QCOMPARE(r.inUse, std::vector<std::string>{"input_int_register_24"});
        QCOMPARE(r.notFound, std::vector<std::string>{"input_double_register_99"});
        QVERIFY(r.errorText().find("input_int_register_24") != std::string::npos);
        QVERIFY(r.errorText().find("in use") != std::string::npos);
        QVERIFY(r.errorText().find("input_double_register_99") != std::string::npos);
        // A type the protocol does not know, or a count mismatch, is a protocol error.
        QVERIFY(errorOf([&] { interpretSetupReply(RtdePackageType::SetupInputs, names, {1, {"INT32", "DOUBLE", "STRING"}}); })
                    .find("unknown type 'STRING' for 'input_double_register_24'") != std::string::npos);
        QVERIFY(errorOf([&] { interpretSetupReply(RtdePackageType::SetupInputs, names, {1, {"INT32"}}); })
                    .find("1 types for 3 names") != std::string::npos);
    }
    void everyTypeRoundTrips() {
        const std::vector<RtdeValue> values{
            true, std::uint8_t{200}, std::uint32_t{0xDEADBEEF}, std::uint64_t{0x0123456789ABCDEFull},
            std::int32_t{-123456}, -1.25e-7, std::array<double, 3>{1.5, -2.5, 3.0},
            std::array<double, 6>{0.1, 0.2, 0.3, -0.4, 0.5, 3.14159},
            std::array<std::int32_t, 6>{-1, 2, -3, 4, -5, 2147483647},
            std::array<std::uint32_t, 6>{1, 2, 3, 4, 5, 4294967295u}};
        RtdeRecipe recipe;
        recipe.id = 3;
        for (std::size_t i = 0; i < values.size(); ++i) {
            const RtdeType t = rtdeTypeOf(values[i]);
            QCOMPARE(static_cast<std::size_t>(t), i);
            QCOMPARE(rtdeTypeFromName(rtdeTypeName(t)), std::optional<RtdeType>(t));
            QCOMPARE(rtdeTypeOf(rtdeZeroValue(t)), t);
            recipe.names.push_back("field" + std::to_string(i));
            recipe.types.push_back(t);
        }
        QCOMPARE(recipe.valueBytes(), std::size_t{1 + 1 + 4 + 8 + 4 + 8 + 24 + 48 + 24 + 24});
        for (std::uint16_t version : {1, 2})
            for (auto direction : {RtdeDataDirection::RobotToClient, RtdeDataDirection::ClientToRobot}) {
                const RtdeBytes wire = encodeDataPackage(version, direction, recipe, values);
                const RtdeDataPackage back = decodeDataPackage(decodeRtdePackage(wire), version, direction, recipe);
                QCOMPARE(back.recipeId, std::uint8_t{3});
                QVERIFY(back.values == values);
            }
        // A value of the wrong type names the field.
        std::vector<RtdeValue> wrong = values;
        wrong[4] = 1.0;
        QVERIFY(errorOf([&] { encodeDataPackage(2, RtdeDataDirection::ClientToRobot, recipe, wrong); })
                    .find("'field4' is INT32, value is DOUBLE") != std::string::npos);
        // A data package for another recipe or of the wrong length is refused.
        RtdeRecipe other = recipe;
        other.id = 4;
        const RtdePackage p = decodeRtdePackage(encodeDataPackage(2, RtdeDataDirection::RobotToClient, recipe, values));
        QCOMPARE(rtdeDataPackageRecipeId(p), std::uint8_t{3});
        QVERIFY(errorOf([&] { decodeDataPackage(p, 2, RtdeDataDirection::RobotToClient, other); })
                    .find("recipe id 3, expected 4") != std::string::npos);
        QVERIFY(!errorOf([&] { decodeDataPackage(p, 1, RtdeDataDirection::RobotToClient, recipe); }).empty());
        // Text messages round-trip in both versions.
        const RtdeTextMessage m{"protective stop", "Controller", RtdeMessageLevel::Error};
        QCOMPARE(decodeTextMessage(decodeRtdePackage(encodeTextMessage(2, m)), 2), m);
        QCOMPARE(decodeTextMessage(decodeRtdePackage(encodeTextMessage(1, m)), 1),
                 (RtdeTextMessage{"protective stop", "", RtdeMessageLevel::Error}));
    }
    void frameReaderHandlesEveryChunkBoundary() {
        RtdeBytes stream;
        std::vector<RtdeBytes> packages{encodeRequestProtocolVersion(2), encodeStartRequest(),
                                        encodeTextMessage(2, {"hello", "me", RtdeMessageLevel::Info}),
                                        encodeSetupOutputsRequest(2, 125.0, {"timestamp", "actual_q"})};
        for (const RtdeBytes& p : packages) stream.insert(stream.end(), p.begin(), p.end());
        // Split the stream into two chunks at every position, and also feed it byte by byte.
        for (std::size_t cut = 0; cut <= stream.size(); ++cut) {
            RtdeFrameReader reader;
            std::vector<RtdeBytes> got;
            reader.feed(std::span(stream).first(cut));
            while (auto p = reader.next()) got.push_back(encodeRtdePackage(*p));
            reader.feed(std::span(stream).subspan(cut));
            while (auto p = reader.next()) got.push_back(encodeRtdePackage(*p));
            QCOMPARE(got, packages);
            QCOMPARE(reader.bufferedBytes(), std::size_t{0});
        }
        RtdeFrameReader reader;
        std::size_t count = 0;
        for (std::uint8_t b : stream) {
            reader.feed(std::span(&b, 1));
            while (reader.next()) ++count;
        }
        QCOMPARE(count, packages.size());
    }
    void frameReaderRejectsImpossibleSizes() {
        RtdeFrameReader reader;
        reader.feed(encodeStartRequest());
        QVERIFY(reader.next().has_value());
        reader.feed(bytes({0x00, 0x02, 'U'}));
        QVERIFY(errorOf([&] { reader.next(); }).find("at byte 3: package size 2 is smaller than the 3-byte header") !=
                std::string::npos);
        QVERIFY(reader.failed());
        QVERIFY(!errorOf([&] { reader.next(); }).empty());
        reader.reset();
        reader.feed(bytes({0x00, 0x05, 'x', 0, 0}));
        QVERIFY(errorOf([&] { reader.next(); }).find("unknown type 0x78") != std::string::npos);
        QVERIFY(!errorOf([] { decodeRtdePackage(bytes({0x00, 0x09, 'S'})); }).empty());
    }

    void dashboardRequestLines() {
        QCOMPARE(dashboardRequestLine(DashboardCommand::PowerOn), std::string("power on\n"));
        QCOMPARE(dashboardRequestLine(DashboardCommand::BrakeRelease), std::string("brake release\n"));
        QCOMPARE(dashboardRequestLine(DashboardCommand::ProgramState), std::string("programState\n"));
        QCOMPARE(dashboardRequestLine(DashboardCommand::UnlockProtectiveStop), std::string("unlock protective stop\n"));
        QCOMPARE(parseDashboardRequestLine("close safety popup\r\n"),
                 std::optional<DashboardCommand>(DashboardCommand::CloseSafetyPopup));
        QCOMPARE(parseDashboardRequestLine("servoj"), std::optional<DashboardCommand>());
        QVERIFY(isDashboardGreeting("Connected: Universal Robots Dashboard Server\n"));
    }
    void dashboardRepliesParse() {
        QVERIFY(parseDashboardActionReply(DashboardCommand::PowerOn, "Powering on\n").succeeded);
        QVERIFY(parseDashboardActionReply(DashboardCommand::BrakeRelease, "Brake releasing").succeeded);
        QVERIFY(parseDashboardActionReply(DashboardCommand::Play, "Starting program").succeeded);
        QVERIFY(parseDashboardActionReply(DashboardCommand::Stop, "Stopped\r\n").succeeded);
        QVERIFY(parseDashboardActionReply(DashboardCommand::ClosePopup, "closing popup").succeeded);
        QVERIFY(parseDashboardActionReply(DashboardCommand::UnlockProtectiveStop, "Protective stop releasing").succeeded);
        const DashboardActionReply failed = parseDashboardActionReply(DashboardCommand::Play, "Failed to execute: play");
        QVERIFY(!failed.succeeded);
        QCOMPARE(failed.replyLine, std::string("Failed to execute: play"));
        QCOMPARE(parseRobotModeReply("Robotmode: RUNNING\n"), UrRobotMode::Running);
        QCOMPARE(parseRobotModeReply("Robotmode: POWER_OFF"), UrRobotMode::PowerOff);
        QCOMPARE(parseSafetyModeReply("Safetymode: PROTECTIVE_STOP"), UrSafetyMode::ProtectiveStop);
        QCOMPARE(parseSafetyStatusReply("Safetystatus: NORMAL"), UrSafetyMode::Normal);
        const DashboardProgramState ps = parseProgramStateReply("PLAYING snapid_stream.urp");
        QCOMPARE(ps.state, DashboardProgramRunState::Playing);
        QCOMPARE(ps.programName, std::string("snapid_stream.urp"));
        QCOMPARE(parseProgramStateReply("STOPPED").state, DashboardProgramRunState::Stopped);
        QCOMPARE(parsePolyscopeVersionReply("URSoftware 3.15.7.106331 (Mar 03 2023)"), std::string("3.15.7.106331"));
        QCOMPARE(parseRobotModelReply("UR3"), std::string("UR3"));
        // Server-side formatting parses back.
        QCOMPARE(parseRobotModeReply(formatRobotModeReply(UrRobotMode::Idle)), UrRobotMode::Idle);
        QCOMPARE(parseSafetyStatusReply(formatSafetyStatusReply(UrSafetyMode::Fault)), UrSafetyMode::Fault);
        QCOMPARE(parseProgramStateReply(formatProgramStateReply({DashboardProgramRunState::Paused, "x.urp"})).state,
                 DashboardProgramRunState::Paused);
    }
    void dashboardUnexpectedRepliesAreClearErrors() {
        QCOMPARE(errorOf([] { parseDashboardActionReply(DashboardCommand::PowerOn, "could not understand: 'power on'"); }),
                 std::string("dashboard 'power on': unexpected reply \"could not understand: 'power on'\" (expected "
                             "\"Powering on\" or \"Failed to execute: power on\")"));
        QVERIFY(errorOf([] { parseRobotModeReply("Robotmode: FLYING"); }).find("dashboard 'robotmode'") != std::string::npos);
        QVERIFY(errorOf([] { parseRobotModeReply("Safetymode: NORMAL"); }).find("Robotmode:") != std::string::npos);
        QVERIFY(errorOf([] { parseSafetyModeReply("Safetymode: "); }).find("safetymode") != std::string::npos);
        QVERIFY(errorOf([] { parseProgramStateReply("RUNNING x"); }).find("programState") != std::string::npos);
        QVERIFY(!errorOf([] { parseDashboardActionReply(DashboardCommand::RobotMode, "Robotmode: IDLE"); }).empty());
        QVERIFY(!errorOf([] { parseRobotModelReply("Disconnected"); }).empty());
    }

    void moveProgramsAreWellFormed() {
        const std::string movel = makeLinearMoveProgram(
            "snapid_approach", "approach", {{0.1, -0.2, 0.3, 0.0, 3.14, 0.0}}, {0.5, 0.05, 0.0});
        QCOMPARE(movel, std::string("def snapid_approach():\n  # approach\n"
                                    "  movel(p[0.1, -0.2, 0.3, 0.0, 3.14, 0.0], a=0.5, v=0.05, r=0.0)\nend\n"));
        const UrScriptParsedProgram parsed = parseUrScriptSubset(movel);
        QCOMPARE(parsed.name, std::string("snapid_approach"));
        QCOMPARE(parsed.body.size(), std::size_t{1});
        QCOMPARE(parsed.body[0].expression.operands[0].kind, UrScriptExpression::Kind::Pose);
        QCOMPARE(parsed.body[0].expression.argumentNames[1], std::string("a"));
        const std::string movej = makeJointMoveProgram("snapid_home", "home\nsecond line",
                                                       {{0, -1.5707963267948966, 0, -1.5, 0, 0}});
        QVERIFY(movej.find("  # second line\n") != std::string::npos);
        QCOMPARE(parseUrScriptSubset(movej).body[0].expression.name, std::string("movej"));
        QVERIFY(!errorOf([] { makeLinearMoveProgram("1bad", "", {{}}); }).empty());
    }
    void watchdogProgramParsesAndStopsOnAStaleHeartbeat() {
        for (UrStreamingMode mode : {UrStreamingMode::Speeds, UrStreamingMode::Targets}) {
            UrStreamingProgramSettings settings;
            settings.mode = mode;
            const std::string text = makeStreamingProgram(settings);
            QVERIFY(text.rfind("def snapid_stream():\n  # ", 0) == 0);
            const UrScriptParsedProgram p = parseUrScriptSubset(text);
            // Exactly one loop; inside it the heartbeat is compared, staleness accumulates per
            // cycle, and the watchdog branch (stale_s > 0.1) calls stopl and ends the loop.
            const auto loop = std::find_if(p.body.begin(), p.body.end(),
                                           [](const auto& s) { return s.kind == UrScriptStatement::Kind::While; });
            QVERIFY(loop != p.body.end());
            QCOMPARE(loop->expression.name, std::string("running"));
            const UrScriptStatement& beat = loop->body[0];
            QCOMPARE(beat.target, std::string("beat"));
            QCOMPARE(beat.expression.name, std::string("read_input_integer_register"));
            QCOMPARE(beat.expression.operands[0].number, 24.0);
            const UrScriptStatement& watchdog = loop->body[2];
            QCOMPARE(watchdog.kind, UrScriptStatement::Kind::If);
            const UrScriptExpression& condition = watchdog.branches[0].condition;
            QCOMPARE(condition.name, std::string(">"));
            QCOMPARE(condition.operands[0].name, std::string("stale_s"));
            QCOMPARE(condition.operands[1].number, 0.1);
            QCOMPARE(watchdog.branches[0].body[0].expression.name, std::string("stopl"));
            QCOMPARE(watchdog.branches[0].body[2].target, std::string("running"));
            QCOMPARE(watchdog.branches[0].body[2].expression.boolean, false);
            QCOMPARE(countCalls(p.body, "stopl"), 2);  // watchdog and host-requested finish
            QCOMPARE(countCalls(p.body, mode == UrStreamingMode::Speeds ? "speedl" : "movel"), 1);
            QVERIFY(text.find("stale_s = stale_s + 0.008") != std::string::npos);
        }
        QCOMPARE(streamingInputRecipeNames().front(), std::string("input_int_register_24"));
        QCOMPARE(streamingInputRecipeNames().back(), std::string("input_double_register_29"));
        QCOMPARE(streamingStatusOutputName(), std::string("output_int_register_24"));
        UrStreamingProgramSettings bad;
        bad.watchdog_s = 0.004;
        QVERIFY(errorOf([&] { makeStreamingProgram(bad); }).find("shorter than one cycle") != std::string::npos);
    }
    void parserErrorsNameTheLine() {
        auto lineOf = [](std::string_view text) {
            try {
                parseUrScriptSubset(text);
            } catch (const UrScriptSyntaxError& e) {
                return e.line();
            }
            return 0;
        };
        QCOMPARE(lineOf("def a():\n  x = 1\n  servoj([0,0,0,0,0,0])\nend\n"), 3);
        // The while's 'end' closes the loop, so the program's own 'end' is missing: named at 'def'.
        QCOMPARE(lineOf("def a():\n  while x > 1:\n    sleep(0.1)\nend\n"), 1);
        QCOMPARE(lineOf("def a():\n  x = 1\n  if x:\n    sleep(0.1)\n"), 3);
        QCOMPARE(lineOf("def a():\n  sleep(0.1, 2)\nend\n"), 2);
        QCOMPARE(lineOf("def a():\n  if x == :\n  end\nend\n"), 2);
        QCOMPARE(lineOf("def a():\n  movel(p[1, 2, 3])\nend\n"), 2);
        QCOMPARE(lineOf("  def a():\n  sleep(1)\nend\n"), 1);
        QCOMPARE(lineOf("def a():\n  x = 1 $ 2\nend\n"), 2);
        const std::string message = errorOf([] { parseUrScriptSubset("def a():\n\n  servoj(1)\nend\n"); });
        QCOMPARE(message, std::string("line 3: function 'servoj' is not in the SnapID URScript subset"));
        // Operator precedence: 1 + 2 * 3 parses as 1 + (2 * 3); not binds looser than ==.
        const UrScriptParsedProgram p = parseUrScriptSubset("def a():\n  x = 1 + 2 * 3\n  y = not x == 7\nend\n");
        QCOMPARE(p.body[0].expression.name, std::string("+"));
        QCOMPARE(p.body[0].expression.operands[1].name, std::string("*"));
        QCOMPARE(p.body[1].expression.name, std::string("not"));
        QCOMPARE(p.body[1].expression.operands[0].name, std::string("=="));
    }
    // The fuzz target's regression inputs (tests/fuzz/regressions/urscript): 10,000 nested lists,
    // parentheses, unary minus or not, 2,000 nested whiles, a 20,000-term sum. Each overflowed the
    // stack (of the parser, the interpreter or the tree's destructor); now a syntax error names the line.
    void deepNestingIsRefusedNamingTheLine_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<int>("line");
        QTest::newRow("lists") << "deep-list" << 2;
        QTest::newRow("parentheses") << "deep-parentheses" << 2;
        QTest::newRow("unary minus") << "deep-unary-minus" << 2;
        QTest::newRow("not") << "deep-not" << 2;
        QTest::newRow("while blocks") << "deep-while" << 101;
        QTest::newRow("operator chain") << "long-chain" << 2;
    }
    void deepNestingIsRefusedNamingTheLine() {
        QFETCH(QString, file);
        QFETCH(int, line);
        std::ifstream in(SNAPID_FUZZ_REGRESSIONS "/urscript/" + file.toStdString() + ".script", std::ios::binary);
        QVERIFY(in);
        const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        try {
            parseUrScriptSubset(text);
            QFAIL("parsed");
        } catch (const UrScriptSyntaxError& e) {
            QVERIFY2(std::string(e.what()).find("nested deeper than 100 levels") != std::string::npos, e.what());
            QCOMPARE(e.line(), line);
        }
    }
    void nestingUpToTheLimitParses() {
        const int levels = kUrScriptMaxNesting - 2; // the def's block and the outer expression count too
        const std::string list = std::string(size_t(levels), '[') + "1" + std::string(size_t(levels), ']');
        const UrScriptParsedProgram p = parseUrScriptSubset("def a():\n  x = " + list + "\nend\n");
        QCOMPARE(p.body.size(), size_t(1));
        QVERIFY(!errorOf([] { parseUrScriptSubset("def a():\n  x = " + std::string(2u << 20, ' ') + "1\nend\n"); })
                     .empty());
    }
};

QTEST_APPLESS_MAIN(TestUrProtocol)
#include "tst_ur_protocol.moc"
