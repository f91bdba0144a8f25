// SPDX-License-Identifier: Apache-2.0
// The operator's part supply on a real cell, asked on the terminal: a new part before each trial,
// and whether it seated (CellConnectOptions::askForNewPart / askPartSeated).
#pragma once

#include "cellconfig/CellConnection.h"

namespace snapid::cli {

/// Sets the two prompts of `options`; `command` prefixes them ("collect: place a new part ...").
void useTerminalPartSupply(snapid::cell::CellConnectOptions& options, const char* command);

} // namespace snapid::cli
