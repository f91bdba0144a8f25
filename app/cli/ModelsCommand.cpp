// SPDX-License-Identifier: Apache-2.0
// snapid models: the project's model registry from the command line (list, active, deploy with
// validation and the acceptance gate, rollback), for line PCs and scripts.
#include "CommandLine.h"
#include "Commands.h"
#include "Options.h"
#include "TextReport.h"

#include "project/AcceptanceGate.h"
#include "project/ModelRegistry.h"
#include "project/ModelValidation.h"
#include "project/Project.h"
#include "project/ProjectSettings.h"

#include "method/Dataset.h"
#include "method/Error.h"
#include "method/ModelFormat.h"

#include <cstdio>
#include <filesystem>
#include <iostream>

namespace snapid::cli {

namespace {

namespace fs = std::filesystem;
using project::AcceptanceGate;
using project::ModelRegistry;
using project::Project;
using project::RegistryEntry;

std::string successText(const ModelRegistry& registry, const RegistryEntry& entry) {
    const auto rate =
        project::reportSummary(entry.report, (registry.versionFolder(entry.version) / "entry.json").string()).successRate;
    if (!rate) return "-";
    char text[32];
    std::snprintf(text, sizeof text, "%.1f %%", 100.0 * *rate);
    return text;
}

int listVersions(const Project& project, bool json) {
    const ModelRegistry registry(project);
    const auto entries = registry.entries();
    const auto active = registry.activeVersion();
    if (json) {
        nlohmann::json out = {{"models_folder", registry.folder().string()},
                              {"active_version", active ? nlohmann::json(*active) : nlohmann::json(nullptr)},
                              {"versions", nlohmann::json::array()}};
        for (const RegistryEntry& e : entries) {
            nlohmann::json j = project::registryEntryJson(e);
            j["name"] = ModelRegistry::versionName(e.version);
            j["active"] = active && *active == e.version;
            j["model_file"] = registry.modelFile(e.version).string();
            out["versions"].push_back(std::move(j));
        }
        std::cout << out.dump(2) << "\n";
        return kExitOk;
    }
    if (entries.empty()) {
        std::cout << "no model deployed yet in " << registry.folder().string() << "\n";
        const std::string legacy = project.activeModel();
        if (!legacy.empty())
            std::cout << "active model from before the registry: " << legacy << " ("
                      << project.modelFile(legacy).string() << ")\n";
        return kExitOk;
    }
    char line[512];
    std::snprintf(line, sizeof line, "  %-8s %-21s %-9s %-8s %-8s  %s\n", "version", "deployed (UTC)", "source",
                  "success", "dataset", "note");
    std::cout << line;
    for (const RegistryEntry& e : entries) {
        const bool isActive = active && *active == e.version;
        std::snprintf(line, sizeof line, "%c %-8s %-21s %-9s %-8s %-8s  %s\n", isActive ? '*' : ' ',
                      ModelRegistry::versionName(e.version).c_str(), e.deployedAt.c_str(), e.source.c_str(),
                      successText(registry, e).c_str(), e.datasetDigest.empty() ? "-" : e.datasetDigest.substr(0, 8).c_str(),
                      e.note.c_str());
        std::cout << line;
    }
    std::cout << (active ? "* active: " + ModelRegistry::versionName(*active) : std::string("no active version"))
              << "\n";
    return kExitOk;
}

int printActive(const Project& project, bool json) {
    const ModelRegistry registry(project);
    const auto active = registry.activeVersion(); // a bad registry.json is reported here
    const std::string name = active ? ModelRegistry::versionName(*active) : project.activeModel();
    if (name.empty()) {
        std::cerr << "snapid models: no active model in " << project.folder().string() << "\n";
        return kExitDataError;
    }
    if (json) {
        nlohmann::json out = {{"version", name}, {"model_file", project.modelFile(name).string()}};
        out["entry"] = active ? project::registryEntryJson(registry.entry(*active)) : nlohmann::json(nullptr);
        std::cout << out.dump(2) << "\n";
    } else {
        std::cout << name << "\n";
    }
    return kExitOk;
}

/// A dataset named on the command line: a folder path, or the name of one of the project's datasets.
Dataset loadNamedDataset(const Project& project, const std::string& nameOrPath) {
    if (fs::is_directory(nameOrPath)) return loadDataset(nameOrPath);
    if (fs::is_directory(project.datasetFolder(nameOrPath))) return loadDataset(project.datasetFolder(nameOrPath));
    throw DataError(nameOrPath + ": no such dataset folder (nor a dataset of the project under " +
                    project.datasetsFolder().string() + ")");
}

/// The gate deploy applies: the project's (project.json settings.acceptance_gate, as the Studio
/// saves it), each bound replaced by its option when given. `fromProject` tells whether the project
/// set any bound the options did not replace.
AcceptanceGate deployGate(const Project& project, const CommandLine& cl, bool& fromProject) {
    std::vector<std::string> problems;
    project::ProjectSettings settings = project::loadProjectSettings(project.settings(), &problems);
    for (const std::string& problem : problems)
        std::cerr << "snapid models: note: " << project.file().string() << ": " << problem << "\n";
    const project::ProjectSettings defaults;
    fromProject = false;
    for (const char* key : {"acceptance_gate.min_validation_success", "acceptance_gate.node_floor"}) {
        const project::ProjectSettingSpec& spec = project::projectSettingSpec(key);
        if (cl.has(spec.info.option)) spec.set(settings, settingOptionValue(cl, spec.info));
        else if (*spec.get(settings) != *spec.get(defaults)) fromProject = true;
    }
    return settings.gate;
}

int deployModel(const Project& project, const CommandLine& cl) {
    if (cl.positionalCount() < 2) throw UsageError("'snapid models deploy' takes MODEL (a model file)");
    const std::string modelPath = cl.positional(1);
    const Model model = loadModel(modelPath); // names the file and field of a bad model
    bool gateFromProject = false;
    const AcceptanceGate gate = deployGate(project, cl, gateFromProject);
    const bool force = cl.has("force");
    RegistryEntry info;
    info.note = cl.value("note");
    info.source = cl.value("source", "imported");
    if (!project::isKnownModelSource(info.source))
        throw UsageError("option --source: '" + info.source + "' is not trained, edited or imported");

    TrainingControl control;
    control.threads = threadsFrom(cl);
    project::ValidationOptions options;
    options.identify = identifySettingsFrom(cl);
    options.onFold = [](int fold, int folds) { std::fprintf(stderr, "validating: fold %d of %d\n", fold + 1, folds); };

    std::optional<Dataset> validation;
    std::optional<Dataset> training;
    if (cl.has("validate")) {
        validation = loadNamedDataset(project, cl.value("validate"));
    } else if (cl.has("training")) {
        training = loadNamedDataset(project, cl.value("training"));
    } else if (!project.activeDataset().empty()) {
        training = project.loadActiveDataset();
    }
    if (!validation && !training) {
        if (!force) {
            std::cerr << "snapid models: deploy refused: nothing to validate " << modelPath
                      << " on (give --validate DATASET or --training DATASET, set the project's active "
                         "dataset, or --force to deploy it unvalidated)\n";
            return kExitRefused;
        }
        std::cerr << "snapid models: deploying " << modelPath << " unvalidated (--force)\n";
    } else {
        if (training && !model.metadata.datasetDigest.empty() && datasetDigest(*training) != model.metadata.datasetDigest)
            std::cerr << "snapid models: note: " << modelPath << " was trained on other data than dataset '"
                      << training->name << "'; cross-validation retrains on '" << training->name << "'\n";
        const Dataset empty;
        const project::ModelValidation result = project::validateModel(
            model, training ? *training : empty, validation ? &*validation : nullptr, model.settings, control, options);
        const project::GateVerdict verdict = project::checkGate(result, gate);
        info.report = project::validationReportJson(result, gate, verdict);
        std::cout << "validation: " << result.method << "\n";
        printRates(std::cout, result.report.rates);
        char line[160];
        std::snprintf(line, sizeof line, "acceptance gate: success >= %.1f %%, every node >= %.1f %%: %s\n",
                      100.0 * gate.minValidationSuccess, 100.0 * gate.nodeFloor, verdict.passed ? "passed" : "FAILED");
        std::cout << line;
        for (const std::string& reason : verdict.reasons) std::cout << "  - " << reason << "\n";
        if (!verdict.passed) {
            if (!force) {
                const size_t more = verdict.reasons.size() - 1;
                std::cerr << "snapid models: deploy refused: " << modelPath << " fails the acceptance gate"
                          << (gateFromProject ? " of " + project.file().string() + " (settings.acceptance_gate)" : "")
                          << ": "
                          << verdict.reasons.front()
                          << (more ? " (and " + std::to_string(more) + " more reason(s), above)" : std::string())
                          << "; --force deploys it anyway\n";
                return kExitRefused;
            }
            std::cerr << "snapid models: deploying " << modelPath << " although it fails the gate (--force)\n";
        }
    }
    ModelRegistry registry(project);
    const auto previous = registry.activeVersion();
    const int version = registry.deploy(model, info);
    std::cout << "deployed " << ModelRegistry::versionName(version) << " (active"
              << (previous ? ", was " + ModelRegistry::versionName(*previous) : std::string()) << "): "
              << registry.modelFile(version).string() << "\n";
    return kExitOk;
}

/// The option of a gate bound; the default the project's gate replaces is the core's.
OptionSpec gateOption(const char* key, const char* argument) {
    const project::ProjectSettingSpec& spec = project::projectSettingSpec(key);
    return {spec.info.option, argument,
            "deploy: " + settingHelp(spec.info, spec.fallback()) + ", unless project.json sets it"};
}

int rollback(const Project& project, const CommandLine& cl) {
    if (cl.positionalCount() < 2) throw UsageError("'snapid models rollback' takes VERSION (e.g. v0001 or 1)");
    const auto version = ModelRegistry::parseVersion(cl.positional(1));
    if (!version) throw UsageError("'" + cl.positional(1) + "' is not a model version (e.g. v0001 or 1)");
    ModelRegistry registry(project);
    const auto previous = registry.activeVersion();
    registry.activate(*version);
    std::cout << "active: " << ModelRegistry::versionName(*version)
              << (previous ? " (was " + ModelRegistry::versionName(*previous) + ")" : std::string()) << "\n";
    return kExitOk;
}

} // namespace

int modelsCommand(int argc, char** argv) {
    CommandLine cl("models", "--project DIR list | active | deploy MODEL | rollback VERSION [options]",
                   "The project's model registry (DIR/models): every deployed model versioned\n"
                   "(v0001, v0002, ...) with its settings, dataset digest, validation report and\n"
                   "note; one is active (the Studio and 'run' use it).\n"
                   "  list              the versions: date, source, validation success, dataset\n"
                   "                    digest, note; * marks the active one\n"
                   "  active            print the active version\n"
                   "  deploy MODEL      validate MODEL (on --validate DATASET, else by k-fold\n"
                   "                    cross-validation on --training DATASET or the project's\n"
                   "                    active dataset, retraining with the model's settings),\n"
                   "                    check the acceptance gate, then store it as the next\n"
                   "                    version and make it active, atomically\n"
                   "  rollback VERSION  make an existing version active again (v0001 or 1)\n"
                   "Exit status 3: deploy refused (the gate failed or nothing to validate on).",
                   {"ACTION", "[ARG]"},
                   std::vector<OptionSpec>{
                       {"project", "DIR", "the project folder (required)"},
                       {"note", "TEXT", "deploy: a note kept with the version"},
                       {"source", "S", "deploy: trained, edited or imported (default imported)"},
                       {"validate", "DATASET", "deploy: validate on this dataset (a folder or a project dataset name)"},
                       {"training", "DATASET", "deploy: cross-validate on this dataset (default: the active one)"},
                       gateOption("acceptance_gate.min_validation_success", "X"),
                       gateOption("acceptance_gate.node_floor", "Y"),
                       {"force", "", "deploy even when the gate fails or nothing validates the model"},
                       {"threads", "N", "worker threads (default: all cores; results do not depend on it)"},
                       {"json", "", "list, active: print JSON"}} +
                       identifyOptions());
    if (!cl.parse(argc, argv, 2)) {
        std::cout << cl.help();
        return kExitOk;
    }
    if (!cl.has("project")) throw UsageError("--project DIR is required");
    const std::string action = cl.positional(0);
    const bool takesArgument = action == "deploy" || action == "rollback";
    if (action != "list" && action != "active" && !takesArgument)
        throw UsageError("unknown action '" + action + "' (list, active, deploy MODEL or rollback VERSION)");
    if (!takesArgument && cl.positionalCount() > 1)
        throw UsageError("'snapid models " + action + "' takes no argument, got '" + cl.positional(1) + "'");
    const Project project = Project::open(cl.value("project"));
    if (action == "list") return listVersions(project, cl.has("json"));
    if (action == "active") return printActive(project, cl.has("json"));
    if (action == "deploy") return deployModel(project, cl);
    return rollback(project, cl);
}

} // namespace snapid::cli
