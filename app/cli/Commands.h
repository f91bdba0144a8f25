// SPDX-License-Identifier: Apache-2.0
// The snapid commands: each takes argv from its own name on and returns the exit status.
#pragma once

namespace snapid::cli {

constexpr int kExitOk = 0;
constexpr int kExitDataError = 1;
constexpr int kExitUsage = 2;
constexpr int kExitRefused = 3; ///< snapid models deploy: the acceptance gate refused the model

int trainCommand(int argc, char** argv);
int identifyCommand(int argc, char** argv);
int evaluateCommand(int argc, char** argv);
int inspectCommand(int argc, char** argv);
int simulateCommand(int argc, char** argv);
int runCommand(int argc, char** argv);
int demoCommand(int argc, char** argv);
int plotCommand(int argc, char** argv);
int emulateCommand(int argc, char** argv);
int devicesCommand(int argc, char** argv);
int collectCommand(int argc, char** argv);
int modelsCommand(int argc, char** argv);
int projectCommand(int argc, char** argv);
int suggestCommand(int argc, char** argv);

} // namespace snapid::cli
