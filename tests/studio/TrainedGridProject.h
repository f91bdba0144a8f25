// SPDX-License-Identifier: Apache-2.0
// A project holding the paper's 9 x 9 grid once (every state's neighbourhood) as its active dataset
// "train" and a model trained on it with the default settings as its active model "v1": what the
// Studio suites that run, lay out or stop a trial open. Trains in a few seconds.
#pragma once

#include "cell/BatchSimulation.h"
#include "cell/PaperCampaigns.h"
#include "method/ModelFormat.h"
#include "method/Trainer.h"
#include "project/Project.h"

#include <string>

namespace snapid::test {

inline void createTrainedGridProject(const std::string& folder, const std::string& name) {
    const snapid::Dataset dataset = snapid::cell::simulatePlan(snapid::cell::paperTrainingPlan(0, 3), "grid");
    auto project = snapid::project::Project::create(folder, name);
    project.saveDataset(dataset, "train");
    project.setActiveDataset("train");
    snapid::saveModel(snapid::trainModel(dataset, snapid::TrainingSettings{}), project.modelFile("v1"));
    project.setActiveModel("v1");
    project.save();
}

} // namespace snapid::test
