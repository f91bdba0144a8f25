// SPDX-License-Identifier: Apache-2.0
#include "SyntheticData.h"
#include <string>
using namespace snapid;
using namespace snapid::testing;
int main(int, char** argv) {
    SyntheticSpec spec;                 // 9 states, 2.2 s assembly, 1.1 s probing
    spec.trialsPerState = 6;
    spec.amplitudeJitter = {0.4, 0.4, 1.0, 0.01, 0.015, 0.015};
    saveDataset(syntheticDataset(spec), std::string(argv[1]) + "/train");
    spec.trialsPerState = 2;
    spec.seed = 99;
    Dataset valid = syntheticDataset(spec);
    valid.trials.back().state.reset();  // one unlabelled trial
    saveDataset(valid, std::string(argv[1]) + "/valid");
}
