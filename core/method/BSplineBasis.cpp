// SPDX-License-Identifier: Apache-2.0
#include "method/BSplineBasis.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace snapid {

namespace {

// 4-point Gauss-Legendre on [-1, 1]: exact for polynomials up to degree 7. On one knot interval a
// product of two cubics has degree 6 and a product of two curvatures (piecewise linear) degree 2,
// so J and R come out exact, not approximated.
constexpr std::array<double, 4> kGaussNodes = {-0.8611363115940526, -0.3399810435848563,
                                               0.3399810435848563, 0.8611363115940526};
constexpr std::array<double, 4> kGaussWeights = {0.3478548451374538, 0.6521451548625461,
                                                 0.6521451548625461, 0.3478548451374538};

} // namespace

BSplineBasis::BSplineBasis(int basisSize, double domainEndSeconds)
    : _size(basisSize), _domainEnd(domainEndSeconds) {
    if (basisSize < kDegree + 1)
        throw std::invalid_argument("BSplineBasis: a cubic basis needs at least 4 functions, got " +
                                    std::to_string(basisSize));
    if (!std::isfinite(domainEndSeconds) || domainEndSeconds <= 0.0)
        throw std::invalid_argument("BSplineBasis: domain end must be finite and > 0 s, got " +
                                    std::to_string(domainEndSeconds));
    // Clamped knot vector: 4 knots at 0, basisSize - 4 uniform interior knots, 4 knots at T.
    const int intervalCount = basisSize - kDegree;
    _knots.assign(static_cast<size_t>(basisSize + kDegree + 1), 0.0);
    for (int m = 1; m < intervalCount; ++m)
        _knots[static_cast<size_t>(kDegree + m)] = domainEndSeconds * m / intervalCount;
    for (int m = 0; m <= kDegree; ++m) _knots[static_cast<size_t>(basisSize + m)] = domainEndSeconds;
}

int BSplineBasis::spanOf(double t) const {
    const int intervalCount = _size - kDegree;
    const double h = _domainEnd / intervalCount;
    const int interval = std::clamp(static_cast<int>(std::floor(t / h)), 0, intervalCount - 1);
    return kDegree + interval;
}

void BSplineBasis::localValues(double t, int span, int derivative, double* out) const {
    // Cox-de Boor recursion up to degree 3 - derivative, then the derivative recurrence
    // D B_{i,q+1} = (q+1) [B_{i,q} / (u_{i+q+1} - u_i) - B_{i+1,q} / (u_{i+q+2} - u_{i+1})] applied
    // `derivative` times (it is linear, so it carries derivatives of the lower degree along).
    const double* u = _knots.data();
    const int lowDegree = kDegree - derivative;
    std::array<double, kDegree + 1> values{};
    std::array<double, kDegree + 1> left{};
    std::array<double, kDegree + 1> right{};
    values[0] = 1.0;
    for (int j = 1; j <= lowDegree; ++j) {
        left[j] = t - u[span + 1 - j];
        right[j] = u[span + j] - t;
        double saved = 0.0;
        for (int r = 0; r < j; ++r) {
            const double temp = values[r] / (right[r + 1] + left[j - r]);
            values[r] = saved + right[r + 1] * temp;
            saved = left[j - r] * temp;
        }
        values[j] = saved;
    }
    for (int q = lowDegree; q < kDegree; ++q) {
        std::array<double, kDegree + 1> raised{};
        for (int r = 0; r <= q + 1; ++r) {
            const int i = span - q - 1 + r;
            const double a = r >= 1 ? values[r - 1] : 0.0;
            const double b = r <= q ? values[r] : 0.0;
            const double da = u[i + q + 1] - u[i];
            const double db = u[i + q + 2] - u[i + 1];
            raised[r] = (q + 1) * ((da > 0.0 ? a / da : 0.0) - (db > 0.0 ? b / db : 0.0));
        }
        values = raised;
    }
    std::copy(values.begin(), values.end(), out);
}

Eigen::MatrixXd BSplineBasis::evaluate(const Eigen::Ref<const Eigen::VectorXd>& tSeconds,
                                       int derivative) const {
    if (derivative < 0 || derivative > 2)
        throw std::invalid_argument("BSplineBasis::evaluate: derivative order must be 0, 1 or 2, got " +
                                    std::to_string(derivative));
    Eigen::MatrixXd result = Eigen::MatrixXd::Zero(tSeconds.size(), _size);
    std::array<double, kDegree + 1> local{};
    for (Eigen::Index row = 0; row < tSeconds.size(); ++row) {
        const double t = std::clamp(tSeconds[row], 0.0, _domainEnd);
        const int span = spanOf(t);
        localValues(t, span, derivative, local.data());
        for (int r = 0; r <= kDegree; ++r) result(row, span - kDegree + r) = local[r];
    }
    return result;
}

Eigen::MatrixXd BSplineBasis::integrateProducts(int derivative) const {
    Eigen::MatrixXd result = Eigen::MatrixXd::Zero(_size, _size);
    std::array<double, kDegree + 1> local{};
    const int intervalCount = _size - kDegree;
    for (int interval = 0; interval < intervalCount; ++interval) {
        const int span = kDegree + interval;
        const double a = _knots[static_cast<size_t>(span)];
        const double b = _knots[static_cast<size_t>(span + 1)];
        const double halfWidth = 0.5 * (b - a);
        const double centre = 0.5 * (a + b);
        for (size_t g = 0; g < kGaussNodes.size(); ++g) {
            localValues(centre + halfWidth * kGaussNodes[g], span, derivative, local.data());
            const double w = halfWidth * kGaussWeights[g];
            for (int r = 0; r <= kDegree; ++r)
                for (int s = 0; s <= kDegree; ++s)
                    result(span - kDegree + r, span - kDegree + s) += w * local[r] * local[s];
        }
    }
    return result;
}

Eigen::MatrixXd BSplineBasis::gram() const { return integrateProducts(0); }

Eigen::MatrixXd BSplineBasis::roughness() const { return integrateProducts(2); }

} // namespace snapid
