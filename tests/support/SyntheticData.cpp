// SPDX-License-Identifier: Apache-2.0
#include "SyntheticData.h"

#include "method/State.h"

#include <cmath>
#include <random>

namespace snapid::testing {

namespace {

// Our own normal draw (Box-Muller) so the data are the same with every standard library.
struct Rng {
    std::mt19937_64 engine;
    explicit Rng(uint64_t seed) : engine(seed) {}
    double uniform() { return (static_cast<double>(engine() >> 11) + 0.5) * (1.0 / 9007199254740992.0); }
    double normal() {
        const double u1 = uniform(), u2 = uniform();
        return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
    }
};

// Each channel has its own shape so that fPCA has something to find: a rising ramp (Fz), a
// bump (lateral forces) and a late bump (torques).
double shape(int channel, double t, double duration) {
    const double x = t / duration;
    switch (channel) {
    case 2: return x * x;
    case 0: case 1: return std::exp(-std::pow((x - 0.6) / 0.2, 2));
    default: return std::exp(-std::pow((x - 0.8) / 0.15, 2));
    }
}

Profile makeProfile(const std::array<double, 6>& amplitude, double duration, const SyntheticSpec& spec,
                    Rng& rng) {
    Profile p;
    const int n = static_cast<int>(std::round(duration * spec.rateHz)) + 1;
    p.reserve(static_cast<size_t>(n));
    // Each trial's amplitude varies relatively and absolutely, so classes overlap a little as
    // real trials do.
    std::array<double, 6> amp;
    for (int c = 0; c < 6; ++c)
        amp[static_cast<size_t>(c)] = amplitude[static_cast<size_t>(c)] * (1.0 + spec.amplitudeSpread * rng.normal()) +
                                      spec.amplitudeJitter[static_cast<size_t>(c)] * rng.normal();
    double last = -1.0;
    for (int k = 0; k < n; ++k) {
        double t = k / spec.rateHz + (k == 0 || k == n - 1 ? 0.0 : spec.jitterSeconds * (2 * rng.uniform() - 1));
        if (t <= last) t = last + 1e-6;
        last = t;
        std::array<double, 6> w;
        for (int c = 0; c < 6; ++c)
            w[static_cast<size_t>(c)] = amp[static_cast<size_t>(c)] * shape(c, t, duration) +
                                        spec.noise[static_cast<size_t>(c)] * rng.normal();
        p.append(t, w);
    }
    return p;
}

} // namespace

std::array<double, 6> paperLikeAmplitudes(int state) {
    const double sx = stateDxSign(state), st = stateDthetaSign(state);
    const double fail = state == kSuccessState ? 0.0 : 1.0;
    return {2.0 * sx + 0.4 * st, 1.5 * st, 12.0 + 5.0 * fail, 0.04 * st, 0.08 * sx, 0.06 * st + 0.02 * sx};
}

Dataset syntheticDataset(const SyntheticSpec& spec, const Amplitudes& assembly, const Amplitudes& probe) {
    Dataset d;
    d.name = "synthetic";
    d.created = "2026-12-14T00:00:00Z";
    d.sampleRateHz = spec.rateHz;
    Rng rng(spec.seed);
    int counter = 0;
    for (int rep = 0; rep < spec.trialsPerState; ++rep) {
        for (int state : spec.states) {
            Trial t;
            char id[32];
            std::snprintf(id, sizeof id, "s%d_%03d", state, counter++);
            t.id = id;
            t.state = state;
            t.offset = Offset{1.5 * stateDxSign(state), 1.5 * stateDthetaSign(state)};
            t.outcome = state == kSuccessState ? "success" : "failure";
            t.phases[Phase::Assembly] = makeProfile(assembly(state), spec.durationSeconds, spec, rng);
            if (spec.probing) {
                auto px = probe(state);
                auto nx = px;
                nx[0] = -nx[0]; // probing in -x mirrors the lateral force
                t.phases[Phase::ProbePx] = makeProfile(px, spec.probeDurationSeconds, spec, rng);
                t.phases[Phase::ProbeNx] = makeProfile(nx, spec.probeDurationSeconds, spec, rng);
            }
            for (const auto& [phase, profile] : t.phases)
                t.phaseFiles[phase] = "trials/" + t.id + "_" + std::string(phaseKey(phase)) + ".csv";
            d.trials.push_back(std::move(t));
        }
    }
    return d;
}

} // namespace snapid::testing
