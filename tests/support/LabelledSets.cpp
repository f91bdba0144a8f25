// SPDX-License-Identifier: Apache-2.0
#include "LabelledSets.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

namespace snapid::testing {

namespace {

// Our own uniform and normal draws (Box-Muller) so the data are the same on every standard library.
class Rng {
public:
    explicit Rng(uint64_t seed) : _engine(seed) {}
    double uniform() { return (static_cast<double>(_engine() >> 11) + 0.5) * (1.0 / 9007199254740992.0); }
    double normal() {
        const double u1 = uniform(), u2 = uniform();
        return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
    }

private:
    std::mt19937_64 _engine;
};

constexpr size_t kFx = 0, kFy = 1, kFz = 2, kTz = 5;

void checkShape(const LabelledSetShape& shape) {
    if (shape.states.size() < 2 || shape.states.size() > 9) throw std::invalid_argument("labelled set: 2..9 states");
    for (int s : shape.states)
        if (s < 1 || s > 9) throw std::invalid_argument("labelled set: states are 1..9");
    if (shape.samples < 4 || shape.trialsPerState < 1 || !(shape.rateHz > 0))
        throw std::invalid_argument("labelled set: at least 4 samples, 1 trial per state and a positive rate");
}

// A bump over the profile (peak at 60 % of it), the shape every signal of these sets follows.
double bump(double t, double duration) {
    const double x = t / duration;
    return std::exp(-std::pow((x - 0.6) / 0.25, 2));
}

struct Noise {
    std::array<double, 6> sample{0.3, 0.3, 0.3, 0.01, 0.01, 0.01}; ///< white, per sample
    std::array<double, 6> amplitude{0.3, 0.3, 1.0, 0.01, 0.01, 0.03}; ///< per trial, on the bump
};

// One trial: channel c is (mean[c] + amplitude noise) * bump(t) + sample noise.
Profile makeProfile(const LabelledSetShape& shape, const std::array<double, 6>& mean, const Noise& noise, Rng& rng) {
    std::array<double, 6> amplitude;
    for (size_t c = 0; c < 6; ++c) amplitude[c] = mean[c] + noise.amplitude[c] * rng.normal();
    const double duration = shapeDurationSeconds(shape);
    Profile p;
    p.reserve(size_t(shape.samples));
    for (int k = 0; k < shape.samples; ++k) {
        const double t = k / shape.rateHz;
        std::array<double, 6> w;
        for (size_t c = 0; c < 6; ++c) w[c] = amplitude[c] * bump(t, duration) + noise.sample[c] * rng.normal();
        p.append(t, w);
    }
    return p;
}

template <typename MeanOf>
Dataset makeSet(const LabelledSetShape& shape, const char* name, const Noise& noise, MeanOf meanOf) {
    checkShape(shape);
    Dataset d;
    d.name = name;
    d.created = "2026-12-24T00:00:00Z";
    d.sampleRateHz = shape.rateHz;
    Rng rng(shape.seed);
    int counter = 0;
    for (int rep = 0; rep < shape.trialsPerState; ++rep) {
        for (size_t i = 0; i < shape.states.size(); ++i) {
            Trial t;
            char id[32];
            std::snprintf(id, sizeof id, "t%04d", counter++);
            t.id = id;
            t.state = shape.states[i];
            t.phases[Phase::Assembly] = makeProfile(shape, meanOf(int(i)), noise, rng);
            t.phaseFiles[Phase::Assembly] = "trials/" + t.id + "_assembly.csv";
            d.trials.push_back(std::move(t));
        }
    }
    return d;
}

double normalTail(double x) { return 0.5 * std::erfc(x / std::sqrt(2.0)); }

} // namespace

double shapeDurationSeconds(const LabelledSetShape& shape) { return (shape.samples - 1) / shape.rateHz; }

TrainingSettings settingsForShape(const LabelledSetShape& shape) {
    TrainingSettings s;
    s.tSpanSeconds = shapeDurationSeconds(shape);
    s.rateHz = shape.rateHz;
    s.fpca.basisSize = std::min(s.fpca.basisSize, shape.samples);
    return s;
}

Dataset separableSet(const LabelledSetShape& shape) {
    const Noise noise;
    return makeSet(shape, "separable", noise, [&](int i) {
        const auto sign = [i](int bit) { return (i >> bit) & 1 ? 1.0 : -1.0; };
        std::array<double, 6> mean{};
        mean[kFz] = 10.0 + 8.0 * noise.amplitude[kFz] * i;
        mean[kFx] = 3.0 * sign(0);
        mean[kFy] = 3.0 * sign(1);
        mean[kTz] = 0.3 * sign(2);
        return mean;
    });
}

// The ladder's Fz amplitude of rung i is kLadderBase + separation * sigma * i, sigma the standard
// deviation of the sufficient statistic: the least-squares amplitude estimate on the bump, which
// joins the trial's amplitude noise and the samples' noise projected on the bump.
constexpr double kLadderBase = 10.0;

double bumpNorm2(const LabelledSetShape& shape) {
    double sum = 0.0;
    for (int k = 0; k < shape.samples; ++k) sum += std::pow(bump(k / shape.rateHz, shapeDurationSeconds(shape)), 2);
    return sum;
}

double ladderSigma(const LabelledSetShape& shape) {
    const Noise noise;
    return std::sqrt(std::pow(noise.amplitude[kFz], 2) + std::pow(noise.sample[kFz], 2) / bumpNorm2(shape));
}

Dataset ladderSet(const LabelledSetShape& shape, double separation) {
    const double sigma = ladderSigma(shape);
    return makeSet(shape, "ladder", Noise{}, [&](int i) {
        std::array<double, 6> mean{};
        mean[kFz] = kLadderBase + separation * sigma * i;
        return mean;
    });
}

int ladderBayesState(const LabelledSetShape& shape, double separation, const Profile& profile) {
    double projection = 0.0;
    for (size_t k = 0; k < profile.size(); ++k)
        projection += profile.channels[kFz][k] * bump(profile.t[k], shapeDurationSeconds(shape));
    const double rung = (projection / bumpNorm2(shape) - kLadderBase) / (separation * ladderSigma(shape));
    const long nearest = std::clamp(std::lround(rung), 0L, static_cast<long>(shape.states.size()) - 1);
    return shape.states[static_cast<size_t>(nearest)];
}

double ladderBayesRate(int classCount, double separation) {
    return 1.0 - 2.0 * (classCount - 1) / classCount * normalTail(separation / 2.0);
}

LabelledSetShape ladderReplicaShape(uint64_t replica) { return {{1, 3, 8}, 40, 20, 50.0, 21 + 1000 * replica}; }

Dataset ladderReplicaTrain(uint64_t replica) { return ladderSet(ladderReplicaShape(replica), kLadderReplicaSeparation); }

Dataset ladderReplicaValid(uint64_t replica) {
    LabelledSetShape shape = ladderReplicaShape(replica);
    shape.trialsPerState = 200;
    shape.seed += 1;
    return ladderSet(shape, kLadderReplicaSeparation);
}

} // namespace snapid::testing
