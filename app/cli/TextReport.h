// SPDX-License-Identifier: Apache-2.0
// Plain-text tables of the CLI: trees, success rates, confusion matrices, the paper's tables.
#pragma once

#include "method/Evaluation.h"
#include "method/Model.h"

#include <ostream>

namespace snapid::cli {

void printTree(std::ostream& out, const PhaseModel& phase);
void printRates(std::ostream& out, const SuccessRates& rates);
void printConfusion(std::ostream& out, const ConfusionMatrix& confusion, const char* title);
void printPerOffset(std::ostream& out, const std::vector<OffsetRow>& rows);
std::string percent(int num, int den);
std::string statesText(const std::vector<int>& states);

} // namespace snapid::cli
