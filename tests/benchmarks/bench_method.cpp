// SPDX-License-Identifier: Apache-2.0
// Speed of the identification core: training (131 and 393 trials, 9 states, both probing
// phases, t_span 2.0 s, p = 2, 5-fold selection), identification of one trial, model load.
#include "SyntheticData.h"

#include "cell/BatchSimulation.h"
#include "cell/PaperCampaigns.h"

#include "method/AllocatorTuning.h"
#include "method/Identifier.h"
#include "method/ModelFormat.h"
#include "method/Trainer.h"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>

using namespace snapid;
using namespace snapid::testing;

namespace {

// 131 trials like the paper's training set: 9 states, 14 or 15 trials each.
Dataset paperSized(int repeats) {
    SyntheticSpec spec;
    spec.trialsPerState = 15 * repeats;
    Dataset d = syntheticDataset(spec);
    d.trials.resize(static_cast<size_t>(131 * repeats));
    return d;
}

const Dataset& dataset(int repeats) {
    static std::map<int, Dataset> cache;
    auto it = cache.find(repeats);
    if (it == cache.end()) it = cache.emplace(repeats, paperSized(repeats)).first;
    return it->second;
}

void BM_TrainModel(benchmark::State& state) {
    const Dataset& d = dataset(static_cast<int>(state.range(0)));
    TrainingSettings s;
    TrainingControl c;
    c.threads = static_cast<int>(state.range(1));
    for (auto _ : state) benchmark::DoNotOptimize(trainModel(d, s, c));
    state.counters["trials"] = static_cast<double>(d.trials.size());
}
// Time is wall clock; CPU is the whole process's (every thread), the figure to compare on a shared
// machine, where wall time depends on the other load.
BENCHMARK(BM_TrainModel)->Args({1, 2})->Args({1, 1})->Args({3, 2})->Unit(benchmark::kMillisecond)
    ->UseRealTime()->MeasureProcessCPUTime()->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);

// The virtual cell's paper-sized campaign (131 trials with both probing phases), `repeats` times
// with fresh seeds (3: the 393-trial set of 131 patterns x 3).
const Dataset& virtualCampaign(int repeats) {
    static std::map<int, Dataset> cache;
    auto it = cache.find(repeats);
    if (it == cache.end()) {
        std::vector<cell::PlannedTrial> plan;
        for (int r = 0; r < repeats; ++r) {
            auto part = cell::paperTrainingPlan(50, 1 + static_cast<uint64_t>(r));
            for (auto& t : part) t.id += "r" + std::to_string(r);
            plan.insert(plan.end(), part.begin(), part.end());
        }
        it = cache.emplace(repeats, cell::simulatePlan(plan, "bench")).first;
    }
    return it->second;
}

// Args: repeats (1: 131 trials, 3: 393), threads, search (1: the default self-calibrating
// training, 0: --no-search, the fixed settings).
void BM_TrainVirtualCell(benchmark::State& state) {
    const Dataset& d = virtualCampaign(static_cast<int>(state.range(0)));
    TrainingSettings s;
    s.search = state.range(2) != 0;
    TrainingControl c;
    c.threads = static_cast<int>(state.range(1));
    for (auto _ : state) benchmark::DoNotOptimize(trainModel(d, s, c));
    state.counters["trials"] = static_cast<double>(d.trials.size());
}
BENCHMARK(BM_TrainVirtualCell)->Args({1, 2, 1})->Args({3, 2, 1})->Args({1, 2, 0})->Args({3, 2, 0})
    ->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime()->Iterations(1)->Repetitions(3)
    ->ReportAggregatesOnly(true);

const Model& trainedModel() {
    static const Model m = trainModel(dataset(1), TrainingSettings{});
    return m;
}

void BM_IdentifyOneTrialAssembly(benchmark::State& state) {
    const Model& m = trainedModel();
    const PhaseModel& pm = *m.phase(Phase::Assembly);
    const Profile& profile = dataset(1).trials[7].phase(Phase::Assembly);
    for (auto _ : state) benchmark::DoNotOptimize(identifyPhase(pm, profile, "bench"));
}
BENCHMARK(BM_IdentifyOneTrialAssembly)->Unit(benchmark::kMicrosecond);

// A whole recorded trial on the virtual cell's self-calibrated model: the three trees walked with
// their state distributions, the model's chosen rule (fused when probed).
void BM_IdentifyOneTrialAllPhases(benchmark::State& state) {
    static const Model m = trainModel(virtualCampaign(1), TrainingSettings{});
    const Trial& trial = virtualCampaign(1).trials[7];
    for (auto _ : state) benchmark::DoNotOptimize(identifyTrial(m, trial.phases, IdentifySettings{}, "bench"));
}
BENCHMARK(BM_IdentifyOneTrialAllPhases)->Unit(benchmark::kMicrosecond);

void BM_LoadModel(benchmark::State& state) {
    const auto file = std::filesystem::temp_directory_path() / "snapid_bench_model.json";
    saveModel(trainedModel(), file);
    for (auto _ : state) benchmark::DoNotOptimize(loadModel(file));
    state.counters["bytes"] = static_cast<double>(std::filesystem::file_size(file));
    std::filesystem::remove(file);
}
BENCHMARK(BM_LoadModel)->Unit(benchmark::kMillisecond);

} // namespace

// The benchmark runs as the applications do: with the allocator tuned for training.
int main(int argc, char** argv) {
    snapid::tuneAllocatorForTraining();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
