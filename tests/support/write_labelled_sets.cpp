// SPDX-License-Identifier: Apache-2.0
// Writes the synthetic labelled sets of LabelledSets.h as dataset folders (train and held-out
// pairs), for measurements outside the test suites (sklearn_reference.py, docs/method.md):
//   write_labelled_sets OUTDIR [REPLICA]
// REPLICA (default 0, the sets of the docs and tests) adds 1000 x REPLICA to every set's seed:
// fresh sets of the same shapes, to decide on without touching the reported ones.
// OUTDIR/<set>/train and OUTDIR/<set>/valid, and OUTDIR/<set>/settings.txt with the option the
// command line needs for the shape (--t-span: the whole profile; the 100 Hz grid interpolates it).
// For the ladders it also prints the Bayes rule's success on the held-out trials (the realised
// optimum of that draw, beside the expected one).
#include "LabelledSets.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <tuple>

using namespace snapid;
using namespace snapid::testing;
namespace fs = std::filesystem;

namespace {

LabelledSetShape heldOutShape(LabelledSetShape shape, int validPerState) {
    shape.trialsPerState = validPerState;
    shape.seed += 1;
    return shape;
}

void writePair(const fs::path& root, const char* name, LabelledSetShape shape, int validPerState,
               const std::function<Dataset(const LabelledSetShape&)>& make) {
    const fs::path folder = root / name;
    saveDataset(make(shape), folder / "train");
    saveDataset(make(heldOutShape(shape, validPerState)), folder / "valid");
    std::ofstream(folder / "settings.txt") << "--t-span " << shapeDurationSeconds(shape) << "\n";
    std::printf("%s: %zu states, %d samples, %d + %d trials per state\n", folder.c_str(), shape.states.size(),
                shape.samples, shape.trialsPerState, validPerState);
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 2 && argc != 3) {
        std::fprintf(stderr, "usage: write_labelled_sets OUTDIR [REPLICA]\n");
        return 2;
    }
    const fs::path root = argv[1];
    const uint64_t replica = argc == 3 ? std::strtoull(argv[2], nullptr, 10) : 0;
    const uint64_t offset = 1000 * replica;
    // The sets of tst_labelled_data (same seeds), and a 5-state one of 15 samples.
    writePair(root, "separable-3", {{2, 5, 7}, 30, 15, 50.0, 11 + offset}, 100, separableSet);
    const LabelledSetShape ladder3{{1, 3, 8}, 40, 20, 50.0, 21 + offset};
    const LabelledSetShape ladder5{{1, 2, 4, 6, 9}, 30, 15, 50.0, 31 + offset};
    const auto validPerState = [](const LabelledSetShape& s) { return s.states.size() == 3 ? 200 : 100; };
    writePair(root, "ladder-3", ladder3, validPerState(ladder3), [](const LabelledSetShape& s) { return ladderSet(s, 2.5); });
    writePair(root, "ladder-5", ladder5, validPerState(ladder5), [](const LabelledSetShape& s) { return ladderSet(s, 3.0); });
    std::printf("Bayes-optimal: ladder-3 %.4f, ladder-5 %.4f\n", ladderBayesRate(3, 2.5), ladderBayesRate(5, 3.0));
    for (const auto& [name, shape, separation] :
         {std::tuple{"ladder-3", ladder3, 2.5}, std::tuple{"ladder-5", ladder5, 3.0}}) {
        const LabelledSetShape valid = heldOutShape(shape, validPerState(shape));
        int right = 0;
        const Dataset d = ladderSet(valid, separation);
        for (const Trial& t : d.trials) right += ladderBayesState(valid, separation, t.phase(Phase::Assembly)) == *t.state;
        std::printf("the Bayes rule on %s/valid: %.1f %%\n", name, 100.0 * right / double(d.trials.size()));
    }
    return 0;
}
