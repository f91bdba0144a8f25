// SPDX-License-Identifier: Apache-2.0
// Writes the synthetic labelled sets of LabelledSets.h as dataset folders (train and held-out
// pairs), for measurements outside the test suites (sklearn_reference.py, docs/method.md):
//   write_labelled_sets OUTDIR
// OUTDIR/<set>/train and OUTDIR/<set>/valid, and OUTDIR/<set>/settings.txt with the option the
// command line needs for the shape (--t-span: the whole profile; the 100 Hz grid interpolates it).
#include "LabelledSets.h"

#include <cstdio>
#include <fstream>
#include <functional>

using namespace snapid;
using namespace snapid::testing;
namespace fs = std::filesystem;

namespace {

void writePair(const fs::path& root, const char* name, LabelledSetShape shape, int validPerState,
               const std::function<Dataset(const LabelledSetShape&)>& make) {
    const fs::path folder = root / name;
    saveDataset(make(shape), folder / "train");
    LabelledSetShape valid = shape;
    valid.trialsPerState = validPerState;
    valid.seed = shape.seed + 1;
    saveDataset(make(valid), folder / "valid");
    std::ofstream(folder / "settings.txt") << "--t-span " << shapeDurationSeconds(shape) << "\n";
    std::printf("%s: %zu states, %d samples, %d + %d trials per state\n", folder.c_str(), shape.states.size(),
                shape.samples, shape.trialsPerState, validPerState);
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: write_labelled_sets OUTDIR\n");
        return 2;
    }
    const fs::path root = argv[1];
    // The sets of tst_labelled_data (same seeds), and a 5-state one of 15 samples.
    writePair(root, "separable-3", {{2, 5, 7}, 30, 15, 50.0, 11}, 100, separableSet);
    writePair(root, "ladder-3", {{1, 3, 8}, 40, 20, 50.0, 21}, 200,
              [](const LabelledSetShape& s) { return ladderSet(s, 2.5); });
    writePair(root, "ladder-5", {{1, 2, 4, 6, 9}, 30, 15, 50.0, 31}, 100,
              [](const LabelledSetShape& s) { return ladderSet(s, 3.0); });
    std::printf("Bayes-optimal: ladder-3 %.4f, ladder-5 %.4f\n", ladderBayesRate(3, 2.5), ladderBayesRate(5, 3.0));
    return 0;
}
