// SPDX-License-Identifier: Apache-2.0
#include "method/SplitAccuracy.h"

#include <stdexcept>

namespace snapid {

// Eq. (1) is garbled in print: (sum P_TP + sum P_FP)/(TP+FN) + (sum P_FN + sum P_TN)/(FP+TN),
// halved. The Japanese text defines TP/FP as the samples classified like the truth and TN/FN as
// the others, so each numerator is the summed probability of the true side over one class and
// each denominator that class's size: the probability-weighted balanced accuracy (method.md).
SplitAccuracy splitAccuracy(const std::vector<int>& labels, const std::vector<double>& probabilityC,
                            const std::vector<double>& decision) {
    if (labels.size() != probabilityC.size() || labels.size() != decision.size())
        throw std::invalid_argument("splitAccuracy: labels, probabilities and decisions differ in size");
    double pPos = 0.0, pNeg = 0.0;
    int nPos = 0, nNeg = 0, hitPos = 0, hitNeg = 0;
    for (size_t i = 0; i < labels.size(); ++i) {
        if (labels[i] > 0) {
            ++nPos;
            pPos += probabilityC[i];
            if (decision[i] > 0) ++hitPos;
        } else {
            ++nNeg;
            pNeg += 1.0 - probabilityC[i];
            if (decision[i] <= 0) ++hitNeg;
        }
    }
    SplitAccuracy a;
    const double ePos = nPos ? pPos / nPos : 1.0;
    const double eNeg = nNeg ? pNeg / nNeg : 1.0;
    a.eq1 = 0.5 * (ePos + eNeg);
    a.balanced = 0.5 * ((nPos ? double(hitPos) / nPos : 1.0) + (nNeg ? double(hitNeg) / nNeg : 1.0));
    return a;
}

} // namespace snapid
