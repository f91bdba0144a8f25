// SPDX-License-Identifier: Apache-2.0
// Writes the seed corpora (tests/fuzz/corpus/<target>/) with the project's own encoders, so every
// seed is a valid input the fuzzer mutates from: `fuzz_make_corpus DIR` (see docs/robustness.md).
#include "SyntheticData.h"

#include "protocol/ur/DashboardProtocol.h"
#include "protocol/ft300/Ft300Emulation.h"
#include "protocol/ft300/Ft300Modbus.h"
#include "cell/OffsetPlan.h"
#include "cell/PartDescription.h"
#include "protocol/ur/RtdeProtocol.h"
#include "protocol/ur/UrScriptProgram.h"
#include "cellconfig/CellDescription.h"
#include "method/Dataset.h"
#include "method/ModelFormat.h"
#include "method/Trainer.h"
#include "project/ModelRegistry.h"
#include "project/Project.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace snapid;
using namespace snapid::cell;
using namespace snapid::protocol;

namespace {

fs::path gOut;

void seed(const std::string& target, const std::string& name, const std::string& content) {
    const fs::path file = gOut / target / name;
    fs::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << content;
}
void seed(const std::string& target, const std::string& name, const std::vector<std::uint8_t>& bytes) {
    seed(target, name, std::string(bytes.begin(), bytes.end()));
}
std::string readText(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Three trials named t1 (the name fuzz_dataset_json's folder has phase files for).
Dataset smallDataset() {
    testing::SyntheticSpec spec;
    spec.states = {1, 2, 3};
    spec.trialsPerState = 4;
    spec.durationSeconds = 2.1;
    return testing::syntheticDataset(spec);
}

void files(const fs::path& scratch) {
    Dataset dataset = smallDataset();
    Profile shortProfile = dataset.trials.front().phases.at(Phase::Assembly);
    shortProfile.t.resize(20);
    for (auto& c : shortProfile.channels) c.resize(20);
    seed("phase_csv", "assembly.csv", phaseCsvText(shortProfile));

    Dataset one;
    one.name = "seed";
    Trial trial = dataset.trials.front();
    trial.id = "t1";
    trial.phaseFiles.clear();
    one.trials.push_back(trial);
    seed("dataset_json", "dataset.json", datasetJson(one).dump(2));
    trial.phases.erase(Phase::ProbePx);
    trial.phases.erase(Phase::ProbeNx);
    trial.state.reset();
    one.trials = {trial};
    seed("dataset_json", "unlabelled.json", datasetJson(one).dump());

    TrainingSettings settings;
    settings.fpca.components = 2;
    const Model model = trainModel(dataset, settings);
    seed("model_json", "model.json", modelToJson(model).dump());

    seed("part_json", "part.json", partDescriptionJson(PartDescription{}).dump(2));
    seed("cell_json", "virtual.json", cellDescriptionJson(CellDescription{}).dump(2));
    CellDescription ur3;
    ur3.kind = CellKind::Ur3;
    seed("cell_json", "ur3.json", cellDescriptionJson(ur3).dump(2));

    const fs::path folder = scratch / "project";
    project::Project p = project::Project::create(folder, "seed");
    seed("project_files", "project.json", std::string(1, '\0') + readText(folder / "project.json"));
    project::ModelRegistry registry(p);
    project::RegistryEntry entry;
    entry.note = "seed";
    registry.deploy(model, entry);
    seed("project_files", "registry.json", std::string(1, '\1') + readText(registry.registryFile()));
    for (const auto& e : fs::recursive_directory_iterator(folder / "models"))
        if (e.path().filename() == "entry.json") seed("project_files", "entry.json", std::string(1, '\2') + readText(e.path()));

    std::string csv = "# seed\ndx_mm,dtheta_z_deg\n";
    for (const PoseOffset& o : gridOffsets({1.0, 1.0, 0.5, 0.5}))
        csv += std::to_string(o.dx_mm) + "," + std::to_string(o.dtheta_z_deg) + "\n";
    seed("offset_csv", "grid.csv", csv);
    seed("offset_csv", "full.csv", "dx_mm,dy_mm,dtheta_x_deg,dtheta_y_deg,dtheta_z_deg\n0.5,0,0,0,-1\n");
}

void streams() {
    std::vector<std::uint8_t> frames{0x05}; // first byte: chunk size
    for (int i = 0; i < 6; ++i) {
        const auto f = encodeFt300Frame({1.0 * i, -2.0, 30.5, 0.1, -0.2, 0.003 * i});
        frames.insert(frames.end(), f.begin(), f.end());
    }
    seed("ft300_stream", "frames.bin", frames);
    frames.insert(frames.begin() + 9, {0x20, 0x4E, 0x00}); // a resync
    seed("ft300_stream", "resync.bin", frames);

    // The URCap's format ("( Fx , Fy , Fz , Mx , My , Mz )", docs/protocols.md §6.9), as its
    // emulator writes it.
    seed("urcap_stream", "tuples.txt", "\x07( 1.25 , -2.00 , 30.10 , 0.012 , -0.020 , 0.003 )"
                                       "( 0.00 , 0.00 , 0.00 , 0.000 , 0.000 , 0.000 )");

    Ft300RegisterMap map;
    int n = 0;
    for (const ModbusRequest& r : {ft300ReadFirmwareRequest(), ft300ReadSerialNumberRequest(),
                                   ft300ReadProductionYearRequest(), ft300StartStreamRequest()}) {
        seed("modbus", "request" + std::to_string(n) + ".bin", encodeModbusRequest(r));
        seed("modbus", "reply" + std::to_string(n++) + ".bin", map.answer(r));
    }
    seed("modbus", "exception.bin", encodeExceptionReply(9, 3, ModbusException::IllegalDataAddress));
}

void robot() {
    std::vector<std::uint8_t> client{0x03}, server{0x03};
    auto add = [](std::vector<std::uint8_t>& to, const RtdeBytes& b) { to.insert(to.end(), b.begin(), b.end()); };
    RtdeRecipe recipe;
    recipe.id = 1;
    for (int t = 0; t <= static_cast<int>(RtdeType::Vector6Uint32); ++t) {
        recipe.names.push_back("field_" + std::to_string(t));
        recipe.types.push_back(static_cast<RtdeType>(t));
    }
    std::vector<RtdeValue> values;
    for (RtdeType t : recipe.types) values.push_back(rtdeZeroValue(t));
    add(client, encodeRequestProtocolVersion(2));
    add(client, encodeGetUrControlVersionRequest());
    add(client, encodeSetupOutputsRequest(2, 125.0, {"actual_TCP_pose", "timestamp"}));
    add(client, encodeSetupInputsRequest({"input_int_register_24", "input_double_register_24"}));
    add(client, encodeStartRequest());
    add(client, encodeDataPackage(2, RtdeDataDirection::ClientToRobot, recipe, values));
    add(client, encodePauseRequest());
    seed("rtde", "client.bin", client);
    add(server, encodeAcceptedReply(RtdePackageType::RequestProtocolVersion, true));
    add(server, encodeUrControlVersionReply({3, 15, 7, 106331}));
    std::vector<std::string> types;
    for (RtdeType t : recipe.types) types.emplace_back(rtdeTypeName(t));
    add(server, encodeSetupReply(RtdePackageType::SetupOutputs, 2, {1, types}));
    add(server, encodeTextMessage(2, {"protective stop", "Controller", RtdeMessageLevel::Error}));
    add(server, encodeDataPackage(2, RtdeDataDirection::RobotToClient, recipe, values));
    seed("rtde", "server.bin", server);
    std::vector<std::uint8_t> v1{0x02};
    add(v1, encodeTextMessage(1, {"hello", "", RtdeMessageLevel::Info}));
    add(v1, encodeDataPackage(1, RtdeDataDirection::RobotToClient, recipe, values));
    seed("rtde", "v1.bin", v1);

    std::string dashboard;
    for (int c = 0; c <= static_cast<int>(DashboardCommand::GetRobotModel); ++c) {
        const auto command = static_cast<DashboardCommand>(c);
        dashboard += dashboardRequestLine(command);
        if (isDashboardActionCommand(command)) dashboard += std::string(dashboardSuccessReply(command)) + "\n";
    }
    dashboard += formatRobotModeReply(UrRobotMode::Running) + "\n" + formatSafetyModeReply(UrSafetyMode::Normal) + "\n" +
                 formatSafetyStatusReply(UrSafetyMode::ProtectiveStop) + "\n" +
                 formatProgramStateReply({DashboardProgramRunState::Playing, "snapid.urp"}) + "\n" +
                 "Connected: Universal Robots Dashboard Server\n";
    seed("dashboard", "session.txt", dashboard);

    seed("urscript", "movel.script", makeLinearMoveProgram("to_target", "seed", {{0.1, -0.2, 0.3, 0, 3.14, 0}}));
    seed("urscript", "movej.script", makeJointMoveProgram("home", "seed", {{0, -1.57, 1.57, -1.57, -1.57, 0}}));
    seed("urscript", "stream.script", makeStreamingProgram());
    UrStreamingProgramSettings targets;
    targets.mode = UrStreamingMode::Targets;
    seed("urscript", "targets.script", makeStreamingProgram(targets));

    // Programs the interpreter runs on the emulated cell: the streaming loops, a move from home,
    // and moves of the flange (tool down, 0.2 m above the virtual cell's start TCP) up and back.
    seed("urscript_interpreter", "stream.script", makeStreamingProgram());
    seed("urscript_interpreter", "targets.script", makeStreamingProgram(targets));
    seed("urscript_interpreter", "movej.script", makeJointMoveProgram("home", "seed", {{0, -1.57, 1.57, -1.57, -1.57, 0}}));
    const std::string upAndBack =
        makeLinearMoveProgram("up_and_back", "seed", {{0.30, -0.10, 0.32, 3.14159, 0, 0}, {0.30, -0.10, 0.30, 3.14159, 0, 0}});
    seed("urscript_interpreter", "movel.script", upAndBack);

    // A dashboard session on the emulator: every request, the emulator's part commands, a program
    // (as the secondary server receives it) to play and stop, then quit.
    std::string session;
    for (int c = 0; c <= static_cast<int>(DashboardCommand::GetRobotModel); ++c)
        session += dashboardRequestLine(static_cast<DashboardCommand>(c));
    // Each line runs 10 controller cycles; power-on and brake release take 25: ask the mode meanwhile.
    const std::string wait = dashboardRequestLine(DashboardCommand::RobotMode) + dashboardRequestLine(DashboardCommand::RobotMode) +
                             dashboardRequestLine(DashboardCommand::RobotMode);
    session += "running\nsnapid reset-part 7\nsnapid part-seated\n" + dashboardRequestLine(DashboardCommand::PowerOn) + wait +
               dashboardRequestLine(DashboardCommand::BrakeRelease) + wait + upAndBack +
               dashboardRequestLine(DashboardCommand::Play) + dashboardRequestLine(DashboardCommand::Stop) + "quit\n";
    seed("dashboard_server", "session.txt", session);
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: fuzz_make_corpus DIR\n");
        return 2;
    }
    gOut = argv[1];
    const fs::path scratch = fs::temp_directory_path() / "snapid-make-corpus";
    fs::remove_all(scratch);
    files(scratch);
    streams();
    robot();
    fs::remove_all(scratch);
    std::printf("seeds written to %s\n", gOut.c_str());
    return 0;
}
