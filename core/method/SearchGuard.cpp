// SPDX-License-Identifier: Apache-2.0
#include "method/SearchGuard.h"

#include "method/NodeSearch.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <tuple>

namespace snapid::detail {

std::vector<double> eq1Shares(const std::vector<int>& labels, const std::vector<double>& probabilityC) {
    const double n = static_cast<double>(labels.size());
    const double nPos = static_cast<double>(std::count_if(labels.begin(), labels.end(), [](int y) { return y > 0; }));
    const double nNeg = n - nPos;
    // splitAccuracy counts an empty side as 1: its half of eq. (1) goes to every trial.
    const double emptySide = (nPos == 0 || nNeg == 0) ? 0.5 : 0.0;
    std::vector<double> shares(labels.size());
    for (size_t i = 0; i < labels.size(); ++i)
        shares[i] = labels[i] > 0 ? 0.5 * n * probabilityC[i] / nPos + emptySide
                                  : 0.5 * n * (1.0 - probabilityC[i]) / nNeg + emptySide;
    return shares;
}

std::vector<size_t> simplestFirst(const SearchGrid& grid) {
    std::vector<size_t> order(grid.size());
    std::iota(order.begin(), order.end(), size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        const GridPoint pa = grid.at(a), pb = grid.at(b);
        return std::tie(pa.components, pa.gamma, pa.C) < std::tie(pb.components, pb.gamma, pb.C);
    });
    return order;
}

namespace {

// A point's held-out decisions do not separate a node when they send every trial to one side
// (hard balanced accuracy 1/2 or less), though Platt's sigmoid may still rank them well by eq. (1):
// the tree walks by the decision's sign. The best point among those with the fewest such nodes.
size_t bestSeparating(const std::vector<NodeGridTable>& tables, const std::vector<double>& total) {
    constexpr double kHalf = 0.5 + 1e-9;
    std::vector<int> unseparated(total.size(), 0);
    for (const NodeGridTable& t : tables)
        for (size_t i = 0; i < t.scores.size() && i < total.size(); ++i)
            unseparated[i] += t.scores[i].balanced <= kHalf;
    const int fewest = *std::min_element(unseparated.begin(), unseparated.end());
    size_t best = total.size();
    for (size_t i = 0; i < total.size(); ++i)
        if (unseparated[i] == fewest && (best == total.size() || total[i] > total[best] * (1 + 1e-12))) best = i;
    return best;
}

} // namespace

TreePointChoice chooseTreePoint(const std::vector<NodeGridTable>& tables, const SearchGrid& grid,
                                SearchGuard guard, size_t trialCount) {
    TreePointChoice choice;
    std::vector<double> total(grid.size(), 0.0);
    for (const NodeGridTable& t : tables)
        for (size_t i = 0; i < t.scores.size() && i < total.size(); ++i)
            total[i] += static_cast<double>(t.rows.size()) * t.scores[i].eq1;
    for (size_t i = 1; i < total.size(); ++i)
        if (total[i] > total[choice.best] * (1 + 1e-12)) choice.best = i;
    choice.chosen = choice.best;
    if (guard == SearchGuard::Separating) {
        choice.chosen = bestSeparating(tables, total);
        return choice;
    }
    if (guard == SearchGuard::None || tables.empty()) return choice;

    // Each trial's shares summed over the nodes it reached, per point.
    const auto perTrial = [&](size_t point) {
        std::vector<double> sum(trialCount, 0.0);
        for (const NodeGridTable& t : tables)
            if (point < t.shares.size() && t.shares[point].size() == t.rows.size())
                for (size_t k = 0; k < t.rows.size(); ++k) sum[static_cast<size_t>(t.rows[k])] += t.shares[point][k];
        return sum;
    };
    std::vector<bool> reached(trialCount, false);
    for (const NodeGridTable& t : tables)
        for (int r : t.rows) reached[static_cast<size_t>(r)] = true;
    const double n = static_cast<double>(std::count(reached.begin(), reached.end(), true));
    if (n < 2) return choice;
    // The points the guard may step back to, simplest first: every point, or (OneSeScores) for
    // each p below the best's the best point of that p.
    std::vector<size_t> candidates = simplestFirst(grid);
    if (guard == SearchGuard::OneSeScores) {
        std::vector<size_t> bestOfP;
        for (size_t point : candidates) {
            const int p = grid.at(point).components;
            if (!bestOfP.empty() && grid.at(bestOfP.back()).components == p) {
                if (total[point] > total[bestOfP.back()] * (1 + 1e-12)) bestOfP.back() = point;
            } else {
                bestOfP.push_back(point);
            }
        }
        candidates = std::move(bestOfP);
    }
    const std::vector<double> best = perTrial(choice.best);
    const int bestP = grid.at(choice.best).components;
    for (size_t point : candidates) {
        if (point == choice.best || (guard == SearchGuard::OneSeScores && grid.at(point).components >= bestP)) break;
        const std::vector<double> other = perTrial(point);
        double mean = 0.0;
        for (size_t r = 0; r < trialCount; ++r)
            if (reached[r]) mean += best[r] - other[r];
        mean /= n;
        double squares = 0.0;
        for (size_t r = 0; r < trialCount; ++r)
            if (reached[r]) squares += (best[r] - other[r] - mean) * (best[r] - other[r] - mean);
        const double standardError = std::sqrt(n * squares / (n - 1)); // of the summed difference
        if (total[choice.best] - total[point] <= standardError) {
            choice.chosen = point;
            break;
        }
    }
    return choice;
}

} // namespace snapid::detail
