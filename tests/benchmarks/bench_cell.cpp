// SPDX-License-Identifier: Apache-2.0
// The virtual cell's speed: the paper-sized campaign in fast mode (target < 5 s) and the CPU use of
// paced mode at real time (target < 5 % of one core). Figures: docs/performance.md.
#include "cell/Campaign.h"
#include "cell/CellTrial.h"
#include "cell/OffsetPlan.h"
#include "cell/VirtualCell.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <unistd.h>

using namespace snapid::cell;
namespace fs = std::filesystem;

namespace {

CampaignPlan paperPlan() {
    CampaignSettings s;
    s.patterns = gridOffsets(); // 81 patterns
    s.totalTrials = 131;        // with 50 repeats, both probing phases
    return makeCampaignPlan(s, PartDescription::fourHookBox());
}

double processCpuSeconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec + t.tv_nsec * 1e-9;
}

// The 131 trials written as a dataset folder (atomic appends, campaign.json), as `snapid simulate`.
void BM_PaperCampaignToDataset(benchmark::State& state) {
    const CampaignPlan plan = paperPlan();
    const fs::path folder = fs::temp_directory_path() / ("snapid-bench-cell-" + std::to_string(getpid()));
    for (auto _ : state) {
        fs::remove_all(folder);
        VirtualCell cell;
        const CampaignResult r = runCampaign({cell.arm(), cell.sensor(), cell.fixture()}, folder, plan);
        benchmark::DoNotOptimize(r.written);
    }
    fs::remove_all(folder);
    state.counters["trials"] = static_cast<double>(plan.trials.size());
}
BENCHMARK(BM_PaperCampaignToDataset)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

// The same trials in memory only: the physics and the procedure on the interfaces.
void BM_PaperCampaignInMemory(benchmark::State& state) {
    const CampaignPlan plan = paperPlan();
    for (auto _ : state) {
        VirtualCell cell;
        for (const auto& t : plan.trials)
            benchmark::DoNotOptimize(runTrial({cell.arm(), cell.sensor(), cell.fixture()}, t.id, t.offset, t.seed, plan.procedure));
    }
}
BENCHMARK(BM_PaperCampaignInMemory)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

// Paced at real time: one probing trial's first 4 s (approach, settle, assembly, back-off, part of
// probe_px); reports the process CPU time per wall-clock second.
void BM_PacedRealTimeCpu(benchmark::State& state) {
    double cpu = 0.0, wall = 0.0;
    for (auto _ : state) {
        VirtualCellOptions options;
        options.pacing = Pacing::RealTime;
        VirtualCell cell(PartDescription::fourHookBox(), {}, options);
        const double cpu0 = processCpuSeconds();
        const auto wall0 = std::chrono::steady_clock::now();
        cell.resetPart(1);
        PoseOffset o;
        o.dx_mm = 1.0;
        cell.arm().moveToStartPose(o, {});
        cell.arm().hold(0.2);
        cell.sensor().zero();
        RelativeMove down;
        down.dz_mm = 6.0;
        MotionSpeed speed;
        speed.speed_mm_s = 3.0;
        speed.accel_mm_s2 = 30.0;
        StopCondition stop;
        stop.maxDuration_s = 2.0;
        stop.force_N = 150.0;
        cell.arm().moveRelative(down, speed, stop);
        RelativeMove px;
        px.dx_mm = 2.0;
        cell.arm().moveRelative(px, speed);
        cpu += processCpuSeconds() - cpu0;
        wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    }
    state.counters["cpu_percent"] = 100.0 * cpu / wall;
    state.counters["wall_s"] = wall / static_cast<double>(state.iterations());
}
BENCHMARK(BM_PacedRealTimeCpu)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

} // namespace

BENCHMARK_MAIN();
