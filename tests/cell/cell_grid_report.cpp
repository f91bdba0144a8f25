// SPDX-License-Identifier: Apache-2.0
// Runs the paper-sized campaign on the virtual cell (the 9 x 9 grid of +-2 mm / +-2 deg in 0.5
// steps plus 50 repeats = 131 trials), times it and prints per-state statistics of the assembly
// phase. `--dump DIR` writes every trial's phases as CSV (t,fx,fy,fz,tx,ty,tz) for plotting.
#include "VirtualTrialRun.h"
#include "method/State.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

using namespace snapid::cell;

namespace {

struct Stats {
    int n = 0;
    double sum = 0.0, sumSq = 0.0;
    void add(double v) { ++n; sum += v; sumSq += v * v; }
    double mean() const { return n ? sum / n : 0.0; }
    double sd() const { return n > 1 ? std::sqrt(std::max(0.0, (sumSq - sum * sum / n) / (n - 1))) : 0.0; }
};

double meanOf(const std::vector<double>& v) {
    double s = 0.0;
    for (double x : v) s += x;
    return v.empty() ? 0.0 : s / v.size();
}

void writeCsv(const std::filesystem::path& file, const snapid::Profile& p) {
    std::ofstream out(file);
    out << "t,fx,fy,fz,tx,ty,tz\n";
    for (size_t i = 0; i < p.size(); ++i) {
        out << p.t[i];
        for (int c = 0; c < 6; ++c) out << ',' << p.channels[c][i];
        out << '\n';
    }
}

} // namespace

int main(int argc, char** argv) {
    std::string dump;
    bool probing = true;
    std::uint64_t seed = 1;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--dump") && i + 1 < argc) dump = argv[++i];
        else if (!std::strcmp(argv[i], "--no-probing")) probing = false;
        else if (!std::strcmp(argv[i], "--seed") && i + 1 < argc) seed = std::stoull(argv[++i]);
        else { std::fprintf(stderr, "usage: %s [--dump DIR] [--no-probing] [--seed N]\n", argv[0]); return 2; }
    }

    std::vector<PoseOffset> plan;
    for (int ix = -4; ix <= 4; ++ix)
        for (int it = -4; it <= 4; ++it) plan.push_back({0.5 * ix, 0.0, 0.0, 0.0, 0.5 * it});
    for (int k = 0; plan.size() < 131; ++k) plan.push_back(plan[(k * 37) % 81]); // 50 repeats

    VirtualCell cell;
    TrialProcedureSettings settings;
    settings.probing = probing;
    if (!dump.empty()) std::filesystem::create_directories(dump);

    std::map<int, Stats> peak, fx, tz, ty, count;
    std::map<int, int> successes;
    int unlabelled = 0;
    const auto start = std::chrono::steady_clock::now();
    std::vector<VirtualTrialRun> trials;
    for (size_t i = 0; i < plan.size(); ++i) {
        char id[32];
        std::snprintf(id, sizeof id, "p%03zu", i + 1);
        trials.push_back(runVirtualTrial(cell, id, plan[i], mixSeed(seed, i), settings));
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    for (const auto& run : trials) {
        const RecordedTrial& r = run.recorded;
        if (!r.trial.state) { ++unlabelled; continue; }
        const int s = *r.trial.state;
        const auto& a = r.trial.phases.at(snapid::Phase::Assembly);
        peak[s].add(r.assemblyPeakFz_N);
        fx[s].add(meanOf(a.channels[0]));
        ty[s].add(meanOf(a.channels[4]));
        tz[s].add(meanOf(a.channels[5]));
        if (r.seated) ++successes[s];
        if (!dump.empty()) {
            for (const auto& [phase, profile] : r.trial.phases)
                writeCsv(std::filesystem::path(dump) / (r.trial.id + "_" + std::string(snapid::phaseKey(phase)) + ".csv"), profile);
            if (!r.completion.empty())
                writeCsv(std::filesystem::path(dump) / (r.trial.id + "_completion.csv"), r.completion);
        }
    }
    if (!dump.empty()) {
        std::ofstream index(std::filesystem::path(dump) / "trials.csv");
        index << "id,dx_mm,dtheta_z_deg,state,outcome,assembly_peak_fz,peak_fz,jammed,snap_s\n";
        for (const auto& run : trials) {
            const RecordedTrial& r = run.recorded;
            index << r.trial.id << ',' << r.offset.dx_mm << ',' << r.offset.dtheta_z_deg << ','
                  << (r.trial.state ? *r.trial.state : 0) << ',' << *r.trial.outcome << ','
                  << r.assemblyPeakFz_N << ',' << r.peakFz_N << ','
                  << run.jammed << ',' << (run.snap_s ? *run.snap_s : -1.0) << '\n';
        }
    }

    std::printf("%zu trials (%s) simulated in %.2f s\n", trials.size(), probing ? "with probing" : "assembly only", seconds);
    std::printf("state  n  success  peakFz[N] mean+-sd   meanFx[N] mean+-sd  meanTy[Nm] mean+-sd  meanTz[Nm] mean+-sd\n");
    for (const auto& [s, st] : peak)
        std::printf("%-5d %3d  %3d     %7.1f +- %5.1f   %6.2f +- %5.2f   %7.3f +- %6.3f   %7.4f +- %6.4f\n", s, st.n,
                    successes[s], st.mean(), st.sd(), fx[s].mean(), fx[s].sd(), ty[s].mean(), ty[s].sd(),
                    tz[s].mean(), tz[s].sd());
    if (unlabelled) std::printf("unlabelled: %d\n", unlabelled);
    return 0;
}
