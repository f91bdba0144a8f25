// SPDX-License-Identifier: Apache-2.0
// Seeded, platform-independent sample orderings and stratified folds.
#include "method/Folds.h"

#include <algorithm>
#include <limits>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>

namespace snapid {

namespace {

// Uniform integer in [0, range) from mt19937_64 by rejection: drop the lowest
// (2^64 mod range) raw values so that every residue is equally likely, then take the remainder.
// std::uniform_int_distribution is not used because libstdc++, libc++ and MSVC implement it
// differently; mt19937_64's raw output sequence is fixed by the C++ standard, so this draw gives
// the same folds everywhere (and the pinned permutation in tst_folds guards that).
uint64_t boundedDraw(std::mt19937_64& engine, uint64_t range)
{
    const uint64_t rejectBelow = (uint64_t{0} - range) % range; // == 2^64 mod range
    for (;;) {
        const uint64_t raw = engine();
        if (raw >= rejectBelow)
            return raw % range;
    }
}

// Fisher-Yates (Durstenfeld) shuffle from the back: position i swaps with a uniform j in [0, i].
void shuffleInPlace(std::vector<int>& values, std::mt19937_64& engine)
{
    for (std::size_t i = values.size(); i > 1; --i) {
        const auto j = static_cast<std::size_t>(boundedDraw(engine, i));
        std::swap(values[i - 1], values[j]);
    }
}

} // namespace

std::vector<int> seededPermutation(int n, uint64_t seed)
{
    if (n < 0)
        throw std::invalid_argument("seededPermutation: negative sample count " + std::to_string(n));
    std::vector<int> order(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i)
        order[static_cast<std::size_t>(i)] = i;
    std::mt19937_64 engine(seed);
    shuffleInPlace(order, engine);
    return order;
}

// Classes are visited in ascending class value; one engine seeded with `seed` shuffles them in
// that order (so two classes of equal size do not get the same shuffle). The deal position runs
// on across classes: if class 0 ends at fold 2, class 1 starts at fold 3. Fold sizes therefore
// differ by at most one, and within each class the counts per fold differ by at most one.
std::vector<int> stratifiedFolds(const std::vector<int>& classes, int k, uint64_t seed)
{
    const int n = static_cast<int>(classes.size());
    const int foldCount = std::max(2, std::min(k, n));

    std::map<int, std::vector<int>> samplesOfClass;
    for (int i = 0; i < n; ++i)
        samplesOfClass[classes[static_cast<std::size_t>(i)]].push_back(i);

    std::mt19937_64 engine(seed);
    std::vector<int> fold(static_cast<std::size_t>(n), 0);
    int dealPosition = 0;
    for (auto& [classValue, samples] : samplesOfClass) {
        shuffleInPlace(samples, engine);
        for (int sample : samples) {
            fold[static_cast<std::size_t>(sample)] = dealPosition % foldCount;
            ++dealPosition;
        }
    }
    return fold;
}

} // namespace snapid
