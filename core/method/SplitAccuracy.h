// SPDX-License-Identifier: Apache-2.0
// Eq. (1) of the paper, read as the probability-weighted balanced accuracy, and the hard one.
#pragma once

#include <vector>

namespace snapid {

struct SplitAccuracy {
    double eq1 = 0.0;      ///< 1/2 [mean over C of P(C|x) + mean over the rest of P(rest|x)]
    double balanced = 0.0; ///< 1/2 [TPR + TNR] with the prediction sign(decision value)
};

/// `labels` +1 (in C) / -1 (the rest); `probabilityC` P(C|x) and `decision` the signed decision
/// value, both of held-out samples. A side with no samples counts as 1 (nothing to get wrong).
SplitAccuracy splitAccuracy(const std::vector<int>& labels, const std::vector<double>& probabilityC,
                            const std::vector<double>& decision);

} // namespace snapid
