// SPDX-License-Identifier: Apache-2.0
// snapid project: make a project folder from the command line (init) and describe one (info), so
// `snapid models` and the Studio share a project without the Studio making it.
#include "CommandLine.h"
#include "Commands.h"

#include "cellconfig/CellDescription.h"
#include "project/Project.h"

#include "method/Dataset.h"
#include "method/Error.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <iostream>
#include <optional>

namespace snapid::cli {

namespace {

namespace fs = std::filesystem;
using project::Project;

/// The cell as project.json keeps it: "virtual", or the description's path relative to the
/// project folder (absolute when there is no relative way). The file is read first, so a bad
/// description is refused before anything is written.
std::string projectCell(const std::string& argument, const fs::path& folder) {
    if (argument == "virtual") return argument;
    cell::loadCellDescription(argument); // throws DataError naming the file and field
    const fs::path file = fs::absolute(argument).lexically_normal();
    const fs::path relative = file.lexically_relative(fs::absolute(folder).lexically_normal());
    return relative.empty() ? file.string() : relative.string();
}

int init(const CommandLine& cl) {
    const fs::path folder = cl.positional(1);
    std::error_code ec;
    if (fs::exists(folder, ec) && !fs::is_directory(folder, ec))
        throw DataError(folder.string() + ": exists and is not a folder");
    if (fs::exists(folder / Project::kFileName, ec))
        throw DataError((folder / Project::kFileName).string() + ": already a project (use 'snapid project info')");
    const std::string cell = projectCell(cl.value("cell", "virtual"), folder);
    // Read the dataset before the project exists, so bad data leaves no half-made project.
    std::optional<Dataset> dataset;
    if (cl.has("dataset")) dataset = loadDataset(cl.value("dataset"));
    const std::string name = cl.value("name", fs::absolute(folder).lexically_normal().filename().string());

    Project project = Project::create(folder, name.empty() ? "project" : name);
    project.setCell(cell);
    if (dataset) {
        const std::string datasetName = dataset->name.empty() ? "dataset" : dataset->name;
        project.saveDataset(*dataset, datasetName);
        project.setActiveDataset(datasetName);
    }
    project.save();
    std::cout << "created project '" << project.name() << "' in " << project.folder().string() << " (cell "
              << project.cell() << (dataset ? ", dataset " + project.activeDataset() : std::string()) << ")\n";
    return kExitOk;
}

nlohmann::json infoJson(const Project& project) {
    nlohmann::json datasets = nlohmann::json::array();
    for (const std::string& name : project.datasetNames()) {
        const Dataset d = loadDataset(project.datasetFolder(name));
        int labelled = 0;
        for (const Trial& t : d.trials) labelled += t.state.has_value();
        datasets.push_back({{"name", name},
                            {"trials", d.trials.size()},
                            {"labelled", labelled},
                            {"excluded", project.excludedTrials(name).size()}});
    }
    return {{"folder", project.folder().string()},   {"name", project.name()},
            {"cell", project.cell()},                {"active_dataset", project.activeDataset()},
            {"datasets", datasets},                  {"models", project.modelVersions()},
            {"active_model", project.activeModel()}};
}

int info(const CommandLine& cl) {
    const Project project = Project::open(cl.positional(1));
    const nlohmann::json i = infoJson(project);
    if (cl.has("json")) {
        std::cout << i.dump(2) << "\n";
        return kExitOk;
    }
    const auto orNone = [](const std::string& s) { return s.empty() ? std::string("(none)") : s; };
    std::cout << "project:  " << project.name() << " (" << project.folder().string() << ")\n"
              << "cell:     " << project.cell() << "\n"
              << "datasets: " << i["datasets"].size() << " (active: " << orNone(project.activeDataset()) << ")\n";
    for (const auto& d : i["datasets"])
        std::cout << "  " << d["name"].get<std::string>() << ": " << d["trials"] << " trials, " << d["labelled"]
                  << " labelled, " << d["excluded"] << " excluded\n";
    std::cout << "models:   " << i["models"].size() << " (active: " << orNone(project.activeModel()) << ")\n";
    return kExitOk;
}

} // namespace

int projectCommand(int argc, char** argv) {
    CommandLine cl("project", "init DIR [--cell FILE] [--dataset DIR] | info DIR [--json]",
                   "A project folder, as the Studio makes it: project.json, datasets/ and the\n"
                   "model registry models/ ('snapid models --project DIR' works on it).\n"
                   "  init DIR   create DIR (it may exist, but hold no project.json) with the\n"
                   "             cell of --cell (default virtual) and, with --dataset, a copy of\n"
                   "             that dataset folder as the project's active dataset\n"
                   "  info DIR   the project's name, cell, datasets (trials, labelled, excluded)\n"
                   "             and models with the active one",
                   {"ACTION", "DIR"},
                   std::vector<OptionSpec>{
                       {"cell", "FILE", "init: 'virtual' or a cell description (kept relative to DIR)"},
                       {"dataset", "DIR", "init: a dataset folder to copy in as the active dataset"},
                       {"name", "NAME", "init: the project's name (default: DIR's folder name)"},
                       {"json", "", "info: print JSON"}});
    if (!cl.parse(argc, argv, 2)) {
        std::cout << cl.help();
        return kExitOk;
    }
    const std::string action = cl.positional(0);
    if (action == "init") return init(cl);
    if (action != "info") throw UsageError("unknown action '" + action + "' (init DIR or info DIR)");
    for (const char* option : {"cell", "dataset", "name"})
        if (cl.has(option)) throw UsageError(std::string("option --") + option + " is for 'snapid project init'");
    return info(cl);
}

} // namespace snapid::cli
