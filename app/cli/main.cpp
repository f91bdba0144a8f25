// SPDX-License-Identifier: Apache-2.0
// snapid: the command-line twin of SnapID Studio.
#include "CommandLine.h"
#include "Commands.h"

#include "method/AllocatorTuning.h"
#include "method/BuildInfo.h"
#include "method/Error.h"

#include <cstring>
#include <iostream>
#include <string>

using namespace snapid::cli;

namespace {

struct CommandEntry {
    const char* name;
    int (*run)(int, char**);
    const char* summary;
};

const CommandEntry kCommands[] = {
    {"train", trainCommand, "train a model (one decision tree per phase) from a dataset folder"},
    {"identify", identifyCommand, "identify the state of every trial of a dataset with a model"},
    {"evaluate", evaluateCommand, "the paper's Tables 1-5 for a training and a validation dataset"},
    {"inspect", inspectCommand, "summarise a model file, or write its trees as Graphviz"},
    {"suggest", suggestCommand, "offsets worth collecting next: where a model is least sure of a dataset"},
    {"simulate", simulateCommand, "a data-collection campaign on the virtual cell, written as a dataset (resumable)"},
    {"collect", collectCommand, "the campaign of simulate on a described cell (real or emulated UR3 + FT300)"},
    {"devices", devicesCommand, "connect to a described cell and print its robot, sensor and one zeroed wrench"},
    {"run", runCommand, "one assembly with identification and recovery on a cell, step by step"},
    {"project", projectCommand, "make a project folder (init) or describe one (info), for models and the Studio"},
    {"models", modelsCommand, "the project's model registry: list, active, deploy (validated, gated), rollback"},
    {"plot", plotCommand, "PNG figures: profiles by state, a node's fPCA scores and decision regions"},
    {"emulate", emulateCommand, "wire-level UR3 and FT300 emulators on this machine, driven by the virtual cell"},
    {"demo", demoCommand, "the paper's experiment on the virtual cell, with the paper's figures beside"},
};

void printUsage(std::ostream& out) {
    out << "Usage: snapid COMMAND [options]\n\n"
           "Identifies snap-fit assembly errors from force/torque profiles before they happen\n"
           "(fPCA scores and a decision tree of probabilistic SVMs) and plans the recovery.\n\n"
           "Commands:\n";
    for (const auto& c : kCommands) {
        std::string name = c.name;
        out << "  " << name << std::string(12 - name.size(), ' ') << c.summary << "\n";
    }
    out << "\nOptions:\n  --help      show this help and exit\n  --version   show the version and exit\n\n"
           "'snapid COMMAND --help' describes a command. Exit status: 0 success, 1 bad data,\n"
           "2 bad usage, 3 refused (models deploy: the acceptance gate).\n";
}

} // namespace

int main(int argc, char** argv) {
    snapid::tuneAllocatorForTraining();
    if (argc < 2) {
        printUsage(std::cerr);
        return kExitUsage;
    }
    const std::string first = argv[1];
    if (first == "--help" || first == "-h" || first == "help") {
        printUsage(std::cout);
        return kExitOk;
    }
    if (first == "--version") {
        std::cout << "snapid " << snapid::snapidVersionString() << "\n";
        return kExitOk;
    }
    for (const auto& c : kCommands) {
        if (first != c.name) continue;
        try {
            return c.run(argc, argv);
        } catch (const UsageError& e) {
            std::cerr << "snapid " << c.name << ": " << e.what() << "\n";
            return kExitUsage;
        } catch (const snapid::Cancelled&) {
            std::cerr << "snapid " << c.name << ": cancelled\n";
            return kExitDataError;
        } catch (const std::exception& e) {
            std::cerr << "snapid " << c.name << ": " << e.what() << "\n";
            return kExitDataError;
        }
    }
    std::cerr << "snapid: unknown command '" << first << "' (see 'snapid --help')\n";
    return kExitUsage;
}
