// SPDX-License-Identifier: Apache-2.0
#include "OperatorPrompts.h"

#include <cstdio>
#include <iostream>
#include <string>

namespace snapid::cli {

namespace {

std::string answer() {
    std::string line;
    if (!std::getline(std::cin, line)) throw snapid::cell::ArmError("no operator input (stdin closed)");
    return line;
}

} // namespace

void useTerminalPartSupply(snapid::cell::CellConnectOptions& options, const char* command) {
    const std::string name = command;
    options.askForNewPart = [name](std::uint64_t seed) {
        std::fprintf(stderr, "%s: place a new part (trial seed %llu) and press Enter\n", name.c_str(),
                     static_cast<unsigned long long>(seed));
        answer();
    };
    options.askPartSeated = [name] {
        std::fprintf(stderr, "%s: did the part seat? [y/n] ", name.c_str());
        const std::string line = answer();
        return !line.empty() && (line[0] == 'y' || line[0] == 'Y');
    };
}

} // namespace snapid::cli
