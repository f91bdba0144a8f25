// SPDX-License-Identifier: Apache-2.0
#include "method/NodeSearch.h"

#include "method/KernelSvmSolver.h"
#include "method/Parallel.h"
#include "method/SearchGuard.h"

#include <algorithm>
#include <set>

namespace snapid::detail {

GridPoint SearchGrid::at(size_t i) const {
    const size_t g = i % gamma.size();
    const size_t c = (i / gamma.size()) % C.size();
    const size_t p = i / (gamma.size() * C.size());
    return {components[p], C[c], gamma[g]};
}

namespace {

template <typename T> std::vector<T> sortedUnique(std::vector<T> v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    return v;
}

} // namespace

SearchGrid searchGrid(const TrainingSettings& settings, int maxComponents) {
    SearchGrid grid;
    for (int p : settings.searchComponents) grid.components.push_back(std::clamp(p, 1, std::max(1, maxComponents)));
    // Scope global: every node scores the phase's one fPCA, whose p is the setting's.
    if (settings.scope == FpcaScope::Global) grid.components = {std::clamp(settings.fpca.components, 1, std::max(1, maxComponents))};
    grid.components = sortedUnique(grid.components);
    grid.C = sortedUnique(settings.svm.gridC);
    grid.gamma = sortedUnique(settings.svm.gridGamma);
    if (grid.components.empty()) grid.components = {std::clamp(settings.fpca.components, 1, std::max(1, maxComponents))};
    if (grid.C.empty()) grid.C = {settings.svm.C};
    if (grid.gamma.empty()) grid.gamma = {settings.svm.gamma};
    return grid;
}

std::vector<std::vector<SplitCandidate>> scoreGrid(const NodeContext& ctx, const std::vector<int>& foldOf,
                                                   int foldCount,
                                                   const std::vector<SplitCandidate>& candidates,
                                                   const SearchGrid& grid, GridShares* shares) {
    std::vector<int> components;
    {
        std::set<int> s;
        for (const auto& c : candidates) s.insert(c.component);
        components.assign(s.begin(), s.end());
    }
    // One fPCA per fold and component at the largest p; smaller p use its leading scores (the
    // standardiser works column by column, so truncating standardised scores is exact).
    TrainingSettings widest = ctx.settings;
    widest.fpca.components = grid.components.back();
    const NodeContext wide{ctx.data, widest, ctx.control, ctx.rows, ctx.nodeId, false};
    const std::vector<FoldFeatures> folds = prepareFolds(wide, foldOf, foldCount, components);

    std::vector<std::vector<int>> labels;
    for (const auto& c : candidates) labels.push_back(labelsFor(ctx.data, ctx.rows, c.positiveStates));
    std::vector<std::vector<SplitCandidate>> out(candidates.size(), std::vector<SplitCandidate>(grid.size()));
    if (shares) shares->assign(candidates.size(), std::vector<std::vector<double>>(grid.size()));

    // One job per (component, p, gamma): its fold kernels serve every candidate and C.
    const size_t perComponent = grid.components.size() * grid.gamma.size();
    const int jobs = static_cast<int>(components.size() * perComponent);
    parallelFor(jobs, ctx.control.threads, [&](int job) {
        const int j = components[static_cast<size_t>(job) / perComponent];
        const size_t pi = (static_cast<size_t>(job) % perComponent) / grid.gamma.size();
        const size_t gi = static_cast<size_t>(job) % grid.gamma.size();
        const int p = grid.components[pi];
        const double gamma = grid.gamma[gi];
        std::vector<Eigen::MatrixXd> kTrain(folds.size()), kTest(folds.size());
        for (size_t k = 0; k < folds.size(); ++k) {
            const auto& f = folds[k];
            if (f.testPos.empty()) continue;
            const Eigen::MatrixXd X = f.train[static_cast<size_t>(j)].leftCols(p);
            kTrain[k] = rbfKernelMatrix(X, X, gamma);
            kTest[k] = rbfKernelMatrix(f.test[static_cast<size_t>(j)].leftCols(p), X, gamma);
        }
        KernelSvmWorkspace work;
        std::vector<double> values;
        for (size_t c = 0; c < candidates.size(); ++c) {
            if (candidates[c].component != j) continue;
            std::vector<std::vector<double>> previous(folds.size()); // alpha at the last C
            for (size_t ci = 0; ci < grid.C.size(); ++ci) {
                std::vector<double> decisions(ctx.rows.size(), 0.0);
                for (size_t k = 0; k < folds.size(); ++k) {
                    const auto& f = folds[k];
                    if (f.testPos.empty()) continue;
                    std::vector<int> y;
                    for (int pos : f.trainPos) y.push_back(labels[c][static_cast<size_t>(pos)]);
                    if (std::all_of(y.begin(), y.end(), [&](int v) { return v == y.front(); })) {
                        for (int pos : f.testPos) decisions[static_cast<size_t>(pos)] = y.empty() ? 0.0 : y.front();
                        continue;
                    }
                    const KernelSvmSolution sol = solveKernelSvm(kTrain[k], y, grid.C[ci], work, 1e-3,
                                                                 previous[k].empty() ? nullptr : &previous[k]);
                    kernelSvmDecisions(kTest[k], y, sol, values);
                    for (size_t t = 0; t < f.testPos.size(); ++t)
                        decisions[static_cast<size_t>(f.testPos[t])] = values[t];
                    previous[k] = sol.alpha;
                }
                std::vector<double> probabilities;
                SplitCandidate scored = scoreDecisions(j, labels[c], decisions, shares ? &probabilities : nullptr);
                scored.positiveStates = candidates[c].positiveStates;
                // Every (candidate, point) slot belongs to one job: no two jobs write the same.
                if (shares) (*shares)[c][grid.index(pi, ci, gi)] = eq1Shares(labels[c], probabilities);
                out[c][grid.index(pi, ci, gi)] = std::move(scored);
            }
        }
    }, ctx.control.cancel);
    return out;
}

std::vector<std::vector<SplitCandidate>> scoreGridRepeated(const NodeContext& ctx,
                                                           const std::function<std::vector<int>(int)>& foldsOf,
                                                           int repeats, int foldCount,
                                                           const std::vector<SplitCandidate>& candidates,
                                                           const SearchGrid& grid, GridShares* shares) {
    auto scores = scoreGrid(ctx, foldsOf(0), foldCount, candidates, grid, shares);
    for (int r = 1; r < repeats; ++r) {
        GridShares more;
        const auto next = scoreGrid(ctx, foldsOf(r), foldCount, candidates, grid, shares ? &more : nullptr);
        for (size_t c = 0; c < scores.size(); ++c)
            for (size_t i = 0; i < scores[c].size(); ++i) {
                scores[c][i].eq1 += next[c][i].eq1;
                scores[c][i].balanced += next[c][i].balanced;
                if (shares)
                    for (size_t k = 0; k < (*shares)[c][i].size(); ++k) (*shares)[c][i][k] += more[c][i][k];
            }
    }
    if (repeats > 1)
        for (size_t c = 0; c < scores.size(); ++c)
            for (size_t i = 0; i < scores[c].size(); ++i) {
                scores[c][i].eq1 /= repeats;
                scores[c][i].balanced /= repeats;
                if (shares)
                    for (double& v : (*shares)[c][i]) v /= repeats;
            }
    return scores;
}

SearchChoice bestOfGrid(const std::vector<std::vector<SplitCandidate>>& scores) {
    constexpr double kTie = 1e-12;
    SearchChoice best;
    const SplitCandidate* top = nullptr;
    for (size_t c = 0; c < scores.size(); ++c)
        for (size_t i = 0; i < scores[c].size(); ++i) {
            const SplitCandidate& s = scores[c][i];
            const bool better = !top || s.eq1 > top->eq1 + kTie ||
                                (s.eq1 > top->eq1 - kTie && s.balanced > top->balanced + kTie);
            if (better) {
                top = &s;
                best = {c, i};
            }
        }
    return best;
}

} // namespace snapid::detail
