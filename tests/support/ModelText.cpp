// SPDX-License-Identifier: Apache-2.0
#include "ModelText.h"

#include "method/ModelFormat.h"

namespace snapid::testing {

std::string modelTextWithoutTimes(const Model& model) {
    Model copy = model;
    copy.metadata.trainingSeconds = 0;
    copy.metadata.createdUtc.clear();
    return modelToJson(copy).dump();
}

} // namespace snapid::testing
