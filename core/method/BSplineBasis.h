// SPDX-License-Identifier: Apache-2.0
// Cubic B-spline basis with clamped uniform knots on [0, T]: values, derivatives, Gram and penalty.
#pragma once

#include <Eigen/Core>

#include <vector>

namespace snapid {

/// Cubic (order 4) B-spline basis of `size()` functions on [0, domainEnd] with uniform interior
/// knots and the end knots repeated four times (clamped), so the first and last functions are 1
/// at the ends of the domain.
class BSplineBasis {
public:
    /// Throws std::invalid_argument for basisSize < 4 or a domain end that is not finite and > 0.
    BSplineBasis(int basisSize, double domainEndSeconds);

    int size() const { return _size; }
    double domainEnd() const { return _domainEnd; }

    /// Values (derivative 0), slopes (1) or curvatures (2) of every basis function at each time:
    /// one row per time, one column per function. Times outside the domain are clamped onto it.
    Eigen::MatrixXd evaluate(const Eigen::Ref<const Eigen::VectorXd>& tSeconds, int derivative = 0) const;

    /// Gram matrix J_kl = integral of phi_k phi_l over the domain (exact).
    Eigen::MatrixXd gram() const;

    /// Roughness matrix R_kl = integral of D2 phi_k D2 phi_l over the domain (exact).
    Eigen::MatrixXd roughness() const;

private:
    static constexpr int kDegree = 3;
    int spanOf(double t) const;
    /// The kDegree + 1 functions that are nonzero at t (indices span-3 .. span), derivative order d.
    void localValues(double t, int span, int derivative, double* out) const;
    Eigen::MatrixXd integrateProducts(int derivative) const;

    int _size;
    double _domainEnd;
    std::vector<double> _knots;
};

} // namespace snapid
