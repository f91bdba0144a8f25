// SPDX-License-Identifier: Apache-2.0
// What the probing phases read, per state, on the paper's training campaign: Fz at the start of
// each probe, mean and peak Fz over it, Fx and Ty at its end (mean +- sd). The check that a jam and
// a good part differ in the probe by their lateral reaction rather than by a vertical level.
// Usage: probe_profile_report [--part FILE] (a report, not a test).
#include "cell/BatchSimulation.h"
#include "cell/PartDescription.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

using namespace snapid;
using namespace snapid::cell;

namespace {

struct Stat {
    std::vector<double> v;
    void add(double x) { v.push_back(x); }
    double mean() const { double s = 0; for (double x : v) s += x; return v.empty() ? 0 : s / v.size(); }
    double sd() const {
        if (v.size() < 2) return 0;
        const double m = mean(); double s = 0;
        for (double x : v) s += (x - m) * (x - m);
        return std::sqrt(s / (v.size() - 1));
    }
};

double meanOver(const Profile& p, int channel, double t0, double t1) {
    double s = 0; int n = 0;
    for (size_t i = 0; i < p.size(); ++i)
        if (p.t[i] >= t0 && p.t[i] <= t1) { s += p.channels[channel][i]; ++n; }
    return n ? s / n : 0.0;
}

double peak(const Profile& p, int channel) {
    double m = -1e9;
    for (double x : p.channels[channel]) m = std::max(m, x);
    return m;
}

} // namespace

int main(int argc, char** argv) {
    PartDescription part = PartDescription::fourHookBox();
    if (argc > 2 && std::string(argv[1]) == "--part") part = loadPartDescription(argv[2]);
    const Dataset train = simulatePlan(paperTrainingPlan(), "train", {}, part);
    for (Phase phase : {Phase::ProbePx, Phase::ProbeNx}) {
        std::printf("%s: state n | Fz start | Fz mean | Fz peak | Fx end | Ty end\n",
                    std::string(phaseKey(phase)).c_str());
        std::map<int, std::array<Stat, 5>> rows;
        for (const Trial& t : train.trials) {
            if (!t.state || !t.hasPhase(phase)) continue;
            const Profile& p = t.phase(phase);
            auto& r = rows[*t.state];
            r[0].add(meanOver(p, 2, 0.0, 0.05));
            r[1].add(meanOver(p, 2, 0.0, 1.1));
            r[2].add(peak(p, 2));
            r[3].add(meanOver(p, 0, 1.0, 1.1));
            r[4].add(meanOver(p, 4, 1.0, 1.1));
        }
        for (auto& [state, r] : rows) {
            std::printf("  %d %3zu |", state, r[0].v.size());
            for (auto& s : r) std::printf(" %6.2f +- %5.2f |", s.mean(), s.sd());
            std::printf("\n");
        }
    }
}
