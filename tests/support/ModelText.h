// SPDX-License-Identifier: Apache-2.0
// A model's JSON without the fields that differ between two runs of the same training (its
// duration and creation time): what "the same model" means in the determinism tests.
#pragma once

#include "method/Model.h"

#include <string>

namespace snapid::testing {

/// modelToJson(model) dumped, with metadata.trainingSeconds and createdUtc cleared.
std::string modelTextWithoutTimes(const Model& model);

} // namespace snapid::testing
