// SPDX-License-Identifier: Apache-2.0
#include "method/Fpca.h"

#include "method/BSplineBasis.h"
#include "method/LargestEigenpairs.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace snapid {

namespace {

// An eigenvalue below this fraction of the total variance is treated as zero: its eigenvector
// cannot be recovered from the Gram side (division by sqrt(rho)), see topEigenpairs.
constexpr double kNegligibleEigenvalueRatio = 1e-12;
// Sign rule of Fpca.h: the integral decides unless it is below this fraction of the L1 norm.
constexpr double kNegligibleIntegralRatio = 1e-8;
// Deviations from the mean below this many ulps of the largest value are rounding, not signal.
constexpr double kRoundingSlack = 64.0;

// The p largest eigenpairs of A'A / N for A (N x n), where N is A's row count.
// R&S 8.4.1 / 8.4.3: the eigenvectors of A'A are the right singular vectors of A. When N < n the
// N x N Gram side A A' / N is the smaller problem: its eigenvectors v give u = A' v / sqrt(N rho).
// That is ill-defined for rho ~ 0 (curves that span fewer than p directions), so then we solve
// the n x n side directly, where every eigenvector is well-defined.
Eigenpairs topEigenpairs(const Eigen::MatrixXd& a, int p, double totalVariance) {
    const Eigen::Index rows = a.rows();
    const Eigen::Index cols = a.cols();
    const double divisor = static_cast<double>(rows);
    const double floor = kNegligibleEigenvalueRatio * totalVariance;
    if (rows < cols && totalVariance > 0.0) {
        Eigen::MatrixXd gram(rows, rows);
        gram.noalias() = a * a.transpose() / divisor;
        Eigenpairs pairs = largestEigenpairs(gram, p);
        if (pairs.values.minCoeff() > floor) {
            Eigenpairs result{pairs.values, Eigen::MatrixXd(cols, p)};
            for (int m = 0; m < p; ++m)
                result.vectors.col(m) = a.transpose() * pairs.vectors.col(m) / std::sqrt(divisor * pairs.values[m]);
            return result;
        }
    }
    Eigen::MatrixXd covariance(cols, cols);
    covariance.noalias() = a.transpose() * a / divisor;
    Eigenpairs result = largestEigenpairs(covariance, p);
    result.values = result.values.cwiseMax(0.0);
    return result;
}

void validate(const Eigen::Ref<const Eigen::MatrixXd>& curves, double dtSeconds,
              const FpcaSettings& settings) {
    const Eigen::Index curveCount = curves.rows();
    const Eigen::Index gridSize = curves.cols();
    if (curveCount < 2)
        throw std::invalid_argument("fitFpca: needs at least 2 curves, got " + std::to_string(curveCount));
    if (gridSize < 2)
        throw std::invalid_argument("fitFpca: needs at least 2 grid points, got " + std::to_string(gridSize));
    if (!std::isfinite(dtSeconds) || dtSeconds <= 0.0)
        throw std::invalid_argument("fitFpca: grid spacing must be finite and > 0 s, got " +
                                    std::to_string(dtSeconds));
    const Eigen::Index available = std::min(curveCount - 1, gridSize);
    if (settings.components < 1 || settings.components > available)
        throw std::invalid_argument("fitFpca: " + std::to_string(settings.components) +
                                    " components requested, " + std::to_string(curveCount) +
                                    " curves on " + std::to_string(gridSize) +
                                    " grid points allow 1 to " + std::to_string(available));
    if (settings.method == FpcaMethod::BSpline) {
        if (settings.basisSize < 4 || settings.basisSize > gridSize)
            throw std::invalid_argument("fitFpca: B-spline basis size " + std::to_string(settings.basisSize) +
                                        " outside [4, " + std::to_string(gridSize) + "] (grid points)");
        if (settings.components > settings.basisSize)
            throw std::invalid_argument("fitFpca: " + std::to_string(settings.components) +
                                        " components requested from a B-spline basis of " +
                                        std::to_string(settings.basisSize) + " functions");
        if (!std::isfinite(settings.roughnessPenalty) || settings.roughnessPenalty < 0.0)
            throw std::invalid_argument("fitFpca: roughness penalty must be finite and >= 0, got " +
                                        std::to_string(settings.roughnessPenalty));
    }
    if (!curves.allFinite()) {
        for (Eigen::Index i = 0; i < curveCount; ++i)
            for (Eigen::Index j = 0; j < gridSize; ++j)
                if (!std::isfinite(curves(i, j)))
                    throw std::invalid_argument("fitFpca: curve " + std::to_string(i) + ", grid point " +
                                                std::to_string(j) + " is not finite");
    }
}

double trapezoid(const Eigen::Ref<const Eigen::VectorXd>& values, double dtSeconds) {
    const Eigen::Index n = values.size();
    return dtSeconds * (values.sum() - 0.5 * (values[0] + values[n - 1]));
}

// Sign rule of Fpca.h. An eigenvector's sign is arbitrary (solver-dependent); pinning it makes
// scores comparable between folds, runs and machines. R fda flips on the coefficient sum; we use
// the integral of the harmonic, which means the same for both forms.
void applySignRule(FpcaFit& fit) {
    for (int m = 0; m < fit.eigenfunctions.cols(); ++m) {
        const auto xi = fit.eigenfunctions.col(m);
        const double integral = trapezoid(xi, fit.dtSeconds);
        const double l1 = trapezoid(xi.cwiseAbs(), fit.dtSeconds);
        bool flip = false;
        if (std::abs(integral) >= kNegligibleIntegralRatio * l1) {
            flip = integral < 0.0;
        } else {
            Eigen::Index largest = 0;
            xi.cwiseAbs().maxCoeff(&largest);
            flip = xi[largest] < 0.0;
        }
        if (flip) {
            fit.eigenfunctions.col(m) *= -1.0;
            fit.projection.row(m) *= -1.0;
        }
    }
}

// Variance at the rounding level of the curves' values (identical curves, a constant channel) is
// no variance: report zero eigenvalues and ratios rather than ratios of rounding noise.
void setExplainedRatio(FpcaFit& fit, double totalVariance, double roundingVariance) {
    if (totalVariance > roundingVariance) {
        fit.explainedRatio = fit.eigenvalues / totalVariance;
    } else {
        fit.eigenvalues.setZero();
        fit.explainedRatio = Eigen::VectorXd::Zero(fit.eigenvalues.size());
    }
}

// Discretised form (Ramsay & Silverman, Functional Data Analysis, 2nd ed., 8.4.1, 8.4.3). With trapezoid weights W the
// functional eigenproblem int v(s,t) xi(t) dt = rho xi(s) becomes N^-1 W^1/2 X'X W^1/2 u = rho u,
// xi = W^-1/2 u (so that xi'W xi = 1, unit L2 norm), scores = X_c W xi.
void fitDiscrete(Eigen::MatrixXd& centred, int p, double roundingVariance, FpcaFit& fit) {
    const Eigen::Index n = centred.cols();
    Eigen::VectorXd weights = Eigen::VectorXd::Constant(n, fit.dtSeconds);
    weights[0] = weights[n - 1] = 0.5 * fit.dtSeconds;
    const Eigen::VectorXd sqrtWeights = weights.cwiseSqrt();
    Eigen::MatrixXd& weighted = centred; // weighted in place: one N x n buffer less per fit
    weighted *= sqrtWeights.asDiagonal();
    // Sum of all eigenvalues = trace(A'A) / N, no full spectrum needed.
    const double totalVariance = weighted.squaredNorm() / static_cast<double>(weighted.rows());
    const Eigenpairs pairs = topEigenpairs(weighted, p, totalVariance);
    fit.eigenvalues = pairs.values;
    fit.eigenfunctions = sqrtWeights.cwiseInverse().asDiagonal() * pairs.vectors;
    // Score = int xi x = x' W xi = (W^1/2 u)' x.
    fit.projection = (sqrtWeights.asDiagonal() * pairs.vectors).transpose();
    setExplainedRatio(fit, totalVariance, roundingVariance);
}

// B-spline form (R&S ch. 5 smoothing, then 8.4.2 fPCA in coefficient space).
// Each curve is smoothed by penalised least squares c = (Phi'Phi + lambda R)^-1 Phi' y = S y. With
// J = L L' (Cholesky), the eigenproblem N^-1 L' C'C L u = rho u gives b = L^-T u, so that
// b'J b = 1 (unit L2 norm) and xi = phi' b; scores = int xi x_smoothed = b' J c = b' J S x.
// S is linear, so centring the raw curves with the raw grid mean and then smoothing equals
// centring the coefficients with the mean coefficients.
void fitBSpline(const Eigen::MatrixXd& centred, const FpcaSettings& settings, double roundingVariance,
                FpcaFit& fit) {
    const Eigen::Index n = centred.cols();
    const Eigen::VectorXd grid = Eigen::VectorXd::LinSpaced(n, 0.0, fit.dtSeconds * static_cast<double>(n - 1));
    const BSplineBasis basis(settings.basisSize, grid[n - 1]);
    const Eigen::MatrixXd phi = basis.evaluate(grid);
    const Eigen::MatrixXd gram = basis.gram();

    Eigen::MatrixXd normal = Eigen::MatrixXd::Zero(basis.size(), basis.size());
    normal.selfadjointView<Eigen::Lower>().rankUpdate(phi.transpose());
    normal.triangularView<Eigen::StrictlyUpper>() = normal.transpose();
    if (settings.roughnessPenalty > 0.0) normal += settings.roughnessPenalty * basis.roughness();
    const Eigen::LLT<Eigen::MatrixXd> normalFactor(normal);
    if (normalFactor.info() != Eigen::Success)
        throw std::invalid_argument("fitFpca: B-spline smoothing is singular for basis size " +
                                    std::to_string(settings.basisSize) + " on " + std::to_string(n) +
                                    " grid points; use a smaller basis or a roughness penalty > 0");
    const Eigen::MatrixXd smoother = normalFactor.solve(phi.transpose()); // K x n
    const Eigen::MatrixXd coefficients = centred * smoother.transpose();   // N x K, centred

    const Eigen::LLT<Eigen::MatrixXd> gramFactor(gram);
    if (gramFactor.info() != Eigen::Success)
        throw std::runtime_error("fitFpca: the B-spline Gram matrix is not positive definite");
    const Eigen::MatrixXd lower = gramFactor.matrixL();
    const Eigen::MatrixXd scaled = coefficients * lower; // rows: (L' c_i)'
    const double totalVariance = scaled.squaredNorm() / static_cast<double>(centred.rows());
    const Eigenpairs pairs = topEigenpairs(scaled, settings.components, totalVariance);

    const Eigen::MatrixXd harmonicCoefficients =
        lower.transpose().triangularView<Eigen::Upper>().solve(pairs.vectors); // b = L^-T u
    fit.eigenvalues = pairs.values;
    fit.eigenfunctions = phi * harmonicCoefficients;
    fit.projection = harmonicCoefficients.transpose() * gram * smoother;
    setExplainedRatio(fit, totalVariance, roundingVariance);
}

} // namespace

Eigen::VectorXd FpcaFit::scores(const Eigen::Ref<const Eigen::VectorXd>& curve) const {
    if (curve.size() != mean.size())
        throw std::invalid_argument("FpcaFit::scores: curve has " + std::to_string(curve.size()) +
                                    " grid points, the fit " + std::to_string(mean.size()));
    return projection * (curve - mean);
}

Eigen::MatrixXd FpcaFit::scoresOfRows(const Eigen::Ref<const Eigen::MatrixXd>& curves) const {
    if (curves.cols() != mean.size())
        throw std::invalid_argument("FpcaFit::scoresOfRows: curves have " + std::to_string(curves.cols()) +
                                    " grid points, the fit " + std::to_string(mean.size()));
    return (curves.rowwise() - mean.transpose()) * projection.transpose();
}

FpcaFit fitFpca(const Eigen::Ref<const Eigen::MatrixXd>& curves, double dtSeconds,
                const FpcaSettings& settings) {
    validate(curves, dtSeconds, settings);
    FpcaFit fit;
    fit.dtSeconds = dtSeconds;
    fit.mean = curves.colwise().mean().transpose();
    Eigen::MatrixXd centred = curves.rowwise() - fit.mean.transpose();
    const double roundingLevel = kRoundingSlack * std::numeric_limits<double>::epsilon() * curves.cwiseAbs().maxCoeff();
    const double roundingVariance = roundingLevel * roundingLevel * dtSeconds * static_cast<double>(curves.cols());
    if (settings.method == FpcaMethod::Discrete)
        fitDiscrete(centred, settings.components, roundingVariance, fit);
    else
        fitBSpline(centred, settings, roundingVariance, fit);
    applySignRule(fit);
    return fit;
}

} // namespace snapid
