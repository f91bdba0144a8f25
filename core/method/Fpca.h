// SPDX-License-Identifier: Apache-2.0
// Functional PCA of one force/torque component (Ramsay & Silverman), B-spline or discretised.
#pragma once

#include <Eigen/Core>

namespace snapid {

enum class FpcaMethod {
    BSpline,  ///< smooth each curve with a penalised cubic B-spline basis, fPCA in coefficient space
    Discrete, ///< discretised form with trapezoid quadrature weights on the uniform grid
};

struct FpcaSettings {
    FpcaMethod method = FpcaMethod::BSpline;
    int components = 2;              ///< p: scores kept per component
    int basisSize = 20;              ///< B-spline basis functions over [0, t_span] (BSpline only)
    /// lambda on the integrated squared 2nd derivative (BSpline only), in the smoother
    /// c = (Phi'Phi + lambda R)^-1 Phi' y, which sums the residuals over grid points: its effect
    /// scales with the grid spacing (cutoff near (lambda dt)^-1/4 rad/s) and not with the units
    /// of the curves. 1e-4 at 100 Hz: about 5 Hz, degrees of freedom 20 -> 17 for a 20-function
    /// basis on 2 s (1e-6 changed nothing beyond the basis itself).
    double roughnessPenalty = 1e-4;
};

/// A fitted fPCA on a uniform grid of n points with spacing dtSeconds starting at t = 0.
/// Scores of a curve x (n values on the grid) are projection * (x - mean).
struct FpcaFit {
    double dtSeconds = 0.0;
    Eigen::VectorXd mean;            ///< n: mean of the training curves on the grid
    Eigen::MatrixXd eigenfunctions;  ///< n x p: the harmonics evaluated on the grid
    Eigen::VectorXd eigenvalues;     ///< p: variances of the scores (divisor N)
    Eigen::VectorXd explainedRatio;  ///< p: eigenvalue / total variance
    Eigen::MatrixXd projection;      ///< p x n: linear map from centred grid values to scores

    int gridSize() const { return static_cast<int>(mean.size()); }
    int componentCount() const { return static_cast<int>(eigenvalues.size()); }
    /// Scores (p) of one curve (n values).
    Eigen::VectorXd scores(const Eigen::Ref<const Eigen::VectorXd>& curve) const;
    /// Scores (N x p) of curves given as rows (N x n).
    Eigen::MatrixXd scoresOfRows(const Eigen::Ref<const Eigen::MatrixXd>& curves) const;
};

/// Fits fPCA to the rows of `curves` (N curves x n grid points, spacing dtSeconds).
/// Sign rule (reproducible results): each eigenfunction is flipped so that its integral over the
/// grid is positive; when that integral is negligible (below 1e-8 of the function's L1 norm), so
/// that its value of largest magnitude is positive.
/// Throws std::invalid_argument for fewer than 2 curves, p < 1 or p > min(N-1, n), or a basis
/// size outside [4, n]; also for p > basis size (BSpline), a negative or non-finite penalty, a
/// grid spacing that is not > 0, or a value that is not finite.
FpcaFit fitFpca(const Eigen::Ref<const Eigen::MatrixXd>& curves, double dtSeconds,
                const FpcaSettings& settings);

} // namespace snapid
